#include "core/model/spatial_transform_mobilizer.h"

namespace kinesim {

namespace {
using KinematicsValue = SimTK::Value<SpatialTransformMobilizer::Kinematics>;
}

SpatialTransformMobilizer::SpatialTransformMobilizer(
    SimTK::SimbodyMatterSubsystem& matter, int numMobilities,
    const std::array<SpatialTransformAxis, 6>& axes)
    : Implementation(matter, numMobilities, numMobilities, 0),
      matter_(&matter),
      n_(numMobilities),
      axes_(axes) {}

double SpatialTransformMobilizer::evaluate(int k, const double* q, double* x) const {
  const SpatialTransformAxis& ax = axes_[k];
  if (!ax.function) return 0;
  for (size_t m = 0; m < ax.mobilities.size(); ++m) x[m] = q[ax.mobilities[m]];
  return ax.function->calcValue(x);
}

SimTK::Transform SpatialTransformMobilizer::calcMobilizerTransformFromQ(
    const SimTK::State&, int, const SimTK::Real* q) const {
  double x[6];
  double s[6];
  for (int k = 0; k < 6; ++k) s[k] = evaluate(k, q, x);
  const SimTK::Rotation R = SimTK::Rotation(s[0], axes_[0].axis) *
                            SimTK::Rotation(s[1], axes_[1].axis) *
                            SimTK::Rotation(s[2], axes_[2].axis);
  const SimTK::Vec3 p = s[3] * axes_[3].axis + s[4] * axes_[4].axis + s[5] * axes_[5].axis;
  return SimTK::Transform(R, p);
}

void SpatialTransformMobilizer::calcKinematics(const double* q, Kinematics& k,
                                               bool withSecond) const {
  double x[6];
  for (int j = 0; j < n_; ++j) k.q[j] = q[j];
  for (auto& row : k.d) row.fill(0);
  for (int a = 0; a < 6; ++a) {
    const SpatialTransformAxis& ax = axes_[a];
    k.s[a] = evaluate(a, q, x);
    if (!ax.function) continue;
    for (int m = 0; m < static_cast<int>(ax.mobilities.size()); ++m)
      k.d[a][ax.mobilities[m]] += ax.function->calcPartialDerivative(&m, 1, x);
  }
  const SimTK::Rotation R0(k.s[0], axes_[0].axis);
  const SimTK::Rotation R01 = R0 * SimTK::Rotation(k.s[1], axes_[1].axis);
  k.b[0] = SimTK::Vec3(axes_[0].axis);
  k.b[1] = R0 * SimTK::Vec3(axes_[1].axis);
  k.b[2] = R01 * SimTK::Vec3(axes_[2].axis);
  for (int j = 0; j < n_; ++j) {
    k.Hw[j] = k.b[0] * k.d[0][j] + k.b[1] * k.d[1][j] + k.b[2] * k.d[2][j];
    k.Hv[j] = SimTK::Vec3(axes_[3].axis) * k.d[3][j] + SimTK::Vec3(axes_[4].axis) * k.d[4][j] +
              SimTK::Vec3(axes_[5].axis) * k.d[5][j];
  }
  k.valid = true;
  k.secondValid = false;
  if (!withSecond) return;
  for (auto& plane : k.dd)
    for (auto& row : plane) row.fill(0);
  for (int a = 0; a < 6; ++a) {
    const SpatialTransformAxis& ax = axes_[a];
    if (!ax.function) continue;
    for (size_t m = 0; m < ax.mobilities.size(); ++m) x[m] = q[ax.mobilities[m]];
    const int na = static_cast<int>(ax.mobilities.size());
    for (int m = 0; m < na; ++m) {
      for (int p = 0; p < na; ++p) {
        const int comps[2] = {m, p};
        k.dd[a][ax.mobilities[m]][ax.mobilities[p]] +=
            ax.function->calcPartialDerivative(comps, 2, x);
      }
    }
  }
  k.secondValid = true;
}

const SpatialTransformMobilizer::Kinematics& SpatialTransformMobilizer::getKinematics(
    const SimTK::State& s, bool withSecond) const {
  Kinematics& k =
      KinematicsValue::downcast(s.updCacheEntry(matter_->getMySubsystemIndex(), cacheIndex_)).upd();
  const SimTK::Real* q = &s.getQ()[matter_->getMobilizedBody(mobod_).getFirstQIndex(s)];
  bool same = k.valid;
  for (int j = 0; same && j < n_; ++j) same = k.q[j] == q[j];
  if (!same)
    calcKinematics(q, k, withSecond);
  else if (withSecond && !k.secondValid)
    calcKinematics(q, k, true);
  return k;
}

SimTK::SpatialVec SpatialTransformMobilizer::multiplyByHMatrix(const SimTK::State& s, int nu,
                                                               const SimTK::Real* u) const {
  const Kinematics& k = getKinematics(s, false);
  SimTK::SpatialVec V(SimTK::Vec3(0), SimTK::Vec3(0));
  for (int j = 0; j < nu; ++j) {
    V[0] += k.Hw[j] * u[j];
    V[1] += k.Hv[j] * u[j];
  }
  return V;
}

void SpatialTransformMobilizer::multiplyByHTranspose(const SimTK::State& s,
                                                     const SimTK::SpatialVec& F, int nu,
                                                     SimTK::Real* f) const {
  const Kinematics& k = getKinematics(s, false);
  for (int j = 0; j < nu; ++j) f[j] = SimTK::dot(k.Hw[j], F[0]) + SimTK::dot(k.Hv[j], F[1]);
}

namespace {

// HDot columns at speeds u: the time derivative, in F, of H's columns.
void calcHDotColumns(const SpatialTransformMobilizer::Kinematics& k,
                     const std::array<SpatialTransformAxis, 6>& axes, int n, const double* u,
                     SimTK::Vec3* HDw, SimTK::Vec3* HDv) {
  double sdot[6] = {0};
  for (int a = 0; a < 6; ++a)
    for (int j = 0; j < n; ++j) sdot[a] += k.d[a][j] * u[j];
  // Axes 2 and 3 turn with the rotations before them.
  const SimTK::Vec3 w0 = k.b[0] * sdot[0];
  const SimTK::Vec3 bdot[3] = {SimTK::Vec3(0), SimTK::cross(w0, k.b[1]),
                               SimTK::cross(w0 + k.b[1] * sdot[1], k.b[2])};
  for (int j = 0; j < n; ++j) {
    double ddot[6] = {0};  // d/dt of ds_a/dq_j
    for (int a = 0; a < 6; ++a)
      for (int i = 0; i < n; ++i) ddot[a] += k.dd[a][j][i] * u[i];
    HDw[j] = SimTK::Vec3(0);
    for (int a = 0; a < 3; ++a) HDw[j] += bdot[a] * k.d[a][j] + k.b[a] * ddot[a];
    HDv[j] = SimTK::Vec3(axes[3].axis) * ddot[3] + SimTK::Vec3(axes[4].axis) * ddot[4] +
             SimTK::Vec3(axes[5].axis) * ddot[5];
  }
}

}  // namespace

SimTK::SpatialVec SpatialTransformMobilizer::multiplyByHDotMatrix(const SimTK::State& s, int nu,
                                                                  const SimTK::Real* u) const {
  const Kinematics& k = getKinematics(s, true);
  const SimTK::Real* us = &s.getU()[matter_->getMobilizedBody(mobod_).getFirstUIndex(s)];
  SimTK::Vec3 HDw[6], HDv[6];
  calcHDotColumns(k, axes_, n_, us, HDw, HDv);
  SimTK::SpatialVec A(SimTK::Vec3(0), SimTK::Vec3(0));
  for (int j = 0; j < nu; ++j) {
    A[0] += HDw[j] * u[j];
    A[1] += HDv[j] * u[j];
  }
  return A;
}

void SpatialTransformMobilizer::multiplyByHDotTranspose(const SimTK::State& s,
                                                        const SimTK::SpatialVec& F, int nu,
                                                        SimTK::Real* f) const {
  const Kinematics& k = getKinematics(s, true);
  const SimTK::Real* us = &s.getU()[matter_->getMobilizedBody(mobod_).getFirstUIndex(s)];
  SimTK::Vec3 HDw[6], HDv[6];
  calcHDotColumns(k, axes_, n_, us, HDw, HDv);
  for (int j = 0; j < nu; ++j) f[j] = SimTK::dot(HDw[j], F[0]) + SimTK::dot(HDv[j], F[1]);
}

// Like Simbody's FunctionBased mobilizer, fitting q to a transform is not
// supported (OpenSim poses models through coordinates, never this way).
void SpatialTransformMobilizer::setQToFitTransform(const SimTK::State&, const SimTK::Transform&,
                                                   int, SimTK::Real*) const {}
void SpatialTransformMobilizer::setUToFitVelocity(const SimTK::State&, const SimTK::SpatialVec&,
                                                  int, SimTK::Real*) const {}

void SpatialTransformMobilizer::realizeTopology(SimTK::State& s) const {
  cacheIndex_ = s.allocateCacheEntry(matter_->getMySubsystemIndex(), SimTK::Stage::Topology,
                                     new KinematicsValue());
}

}  // namespace kinesim
