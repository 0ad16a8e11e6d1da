#include "tools/forward/independent_dynamics.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.h"

namespace kinesim {

namespace {

constexpr int kMaxIndependent = 32;  // TreeDynamics' fixed column storage

bool pathWraps(const GeometryPathDescription& path) { return !path.wraps.empty(); }

int findMuscleActuator(const Model& model, int muscle) {
  for (int a = 0; a < model.getNumActuators(); ++a) {
    const ActuatorInfo& info = model.getActuator(a);
    if (info.kind == ActuatorKind::ThelenMuscle && info.descriptionIndex == muscle) return a;
  }
  return -1;
}

}  // namespace

int solveSymmetricPositiveDefinite(int n, double* M, double* b) {
  // Cholesky M = L Lᵀ, L in the lower triangle. A pivot at rounding level
  // of the largest diagonal entry means a direction nothing resists.
  double scale = 0;
  for (int j = 0; j < n; ++j) scale = std::max(scale, std::fabs(M[j * n + j]));
  for (int j = 0; j < n; ++j) {
    double d = M[j * n + j];
    for (int k = 0; k < j; ++k) d -= M[j * n + k] * M[j * n + k];
    if (!(d > 1e-13 * scale)) return j;
    const double ljj = std::sqrt(d);
    M[j * n + j] = ljj;
    for (int i = j + 1; i < n; ++i) {
      double s = M[i * n + j];
      for (int k = 0; k < j; ++k) s -= M[i * n + k] * M[j * n + k];
      M[i * n + j] = s / ljj;
    }
  }
  for (int i = 0; i < n; ++i) {  // L y = b
    double s = b[i];
    for (int k = 0; k < i; ++k) s -= M[i * n + k] * b[k];
    b[i] = s / M[i * n + i];
  }
  for (int i = n - 1; i >= 0; --i) {  // Lᵀ x = y
    double s = b[i];
    for (int k = i + 1; k < n; ++k) s -= M[k * n + i] * b[k];
    b[i] = s / M[i * n + i];
  }
  return -1;
}

std::string IndependentDynamics::findUnsupportedReason(const Model& model) {
  const ModelDescription& m = model.getDescription();
  std::string why = CoordinateElimination::findUnsupportedReason(m);
  if (!why.empty()) return why;
  why = TreeDynamics::findUnsupportedReason(m);
  if (!why.empty()) return why;
  if (m.getNumFreeCoordinates() > kMaxIndependent)
    return "it has more than " + std::to_string(kMaxIndependent) + " free coordinates";
  for (const MuscleDescription& mu : m.muscles)
    if (pathWraps(mu.path)) return "the path of '" + mu.name + "' wraps over a wrap object";
  for (const PathActuatorDescription& pa : m.pathActuators)
    if (pathWraps(pa.path)) return "the path of '" + pa.name + "' wraps over a wrap object";
  return "";
}

IndependentDynamics::IndependentDynamics(const Model& model, const ActuatorControls* controls,
                                         const IndependentDynamicsOptions& options,
                                         const ExternalLoads* loads)
    : model_(model),
      controls_(controls),
      loads_(loads),
      layout_(model),
      elimination_(model.getDescription()),
      ni_(elimination_.getNumIndependent()),
      nm_(model.getNumMuscles()),
      nc_(model.getNumCoordinates()),
      tree_(model, elimination_.getNumIndependent(), options.useBuiltInertia),
      gravity_(model.getDescription().gravity) {
  const ModelDescription& m = model.getDescription();
  const std::string why = findUnsupportedReason(model);
  if (!why.empty())
    throw Error(m.sourcePath + ": the free-coordinate formulation cannot run this model: " + why +
                ".");
  for (int mu = 0; mu < nm_; ++mu) {
    if (!model.isMuscleSimulated(mu))
      throw Error(m.sourcePath + ": the muscle '" + m.muscles[mu].name +
                  "' is not simulated by Kinesim (" + getMuscleModelName(m.muscles[mu].model) +
                  ").");
    muscles_.push_back({mu, findMuscleActuator(model, mu), m.muscles[mu].appliesForce,
                        &model.getThelenMuscle(mu), PathEvaluator(m, m.muscles[mu].path)});
  }
  for (int a = 0; a < model.getNumActuators(); ++a) {
    const ActuatorInfo& info = model.getActuator(a);
    if (info.kind == ActuatorKind::PathActuator) {
      const PathActuatorDescription& d = m.pathActuators[info.descriptionIndex];
      if (d.appliesForce) pathActuators_.push_back({a, d.optimalForce, PathEvaluator(m, d.path)});
    } else if (info.kind == ActuatorKind::CoordinateActuator) {
      const CoordinateActuatorDescription& d = m.coordinateActuators[info.descriptionIndex];
      if (d.appliesForce) coordinateActuators_.push_back({a, d.coordinate, d.optimalForce});
    }
  }
  q_.assign(nc_, 0.0);
  qdot_.assign(nc_, 0.0);
  qddotBias_.assign(nc_, 0.0);
  C_.assign(static_cast<size_t>(nc_) * std::max(ni_, 1), 0.0);
  M_.assign(static_cast<size_t>(std::max(ni_, 1)) * std::max(ni_, 1), 0.0);
  rhs_.assign(std::max(ni_, 1), 0.0);
  controlValues_.assign(std::max(model.getNumActuators(), 1), 0.0);
}

std::string IndependentDynamics::describeSingularity() const {
  if (singular_ < 0) return "";
  const int c = elimination_.getIndependentCoordinates()[singular_];
  return "the mass matrix is singular: nothing resists the motion of " +
         model_.getDescription().coordinates[c].name +
         " (do the bodies it moves have mass and inertia?)";
}

std::string IndependentDynamics::getStatePath(int i) const {
  const ModelDescription& m = model_.getDescription();
  if (i < ni_) return m.getCoordinatePath(elimination_.getIndependentCoordinates()[i]) + "/value";
  if (i < 2 * ni_)
    return m.getCoordinatePath(elimination_.getIndependentCoordinates()[i - ni_]) + "/speed";
  const int k = i - 2 * ni_;
  return m.muscles[k / 2].getPath() + (k % 2 == 0 ? "/activation" : "/fiber_length");
}

void IndependentDynamics::calcDerivative(double t, const double* y, double* ydot) {
  const double* theta = y;
  const double* thetaDot = y + ni_;
  const double* z = y + 2 * ni_;
  double* zdot = ydot + 2 * ni_;
  double* q = q_.data();
  double* qdot = qdot_.data();
  double* C = C_.data();
  elimination_.calcCoordinates(theta, thetaDot, q, qdot, qddotBias_.data(), C);
  tree_.calcKinematics(q, qdot, qddotBias_.data(), C);
  std::fill(M_.begin(), M_.end(), 0.0);
  std::fill(rhs_.begin(), rhs_.end(), 0.0);
  double* rhs = rhs_.data();
  tree_.addInertialForces(gravity_, M_.data(), rhs);
  if (controls_) controls_->calcControls(t, controlValues_.data());

  Thelen2003Muscle::Dynamics dyn;
  for (size_t k = 0; k < muscles_.size(); ++k) {
    MuscleTerm& mt = muscles_[k];
    if (!mt.appliesForce) {
      zdot[2 * k] = zdot[2 * k + 1] = 0;
      continue;
    }
    double length, speed;
    mt.path.calcLengthAndSpeed(tree_, q, qdot, length, speed);
    const double activation = z[2 * k];
    mt.model->calcDynamics(activation, z[2 * k + 1], length, speed, dyn);
    mt.path.addForces(tree_, C, dyn.tendonForce, rhs);
    const double excitation = controls_ && mt.actuator >= 0 ? controlValues_[mt.actuator] : 0.0;
    zdot[2 * k] = mt.model->calcActivationDerivative(excitation, activation);
    zdot[2 * k + 1] = dyn.fiberVelocity;
  }
  for (PathActuatorTerm& pa : pathActuators_) {
    const double control = controls_ ? controlValues_[pa.actuator] : 0.0;
    double length, speed;
    pa.path.calcLengthAndSpeed(tree_, q, qdot, length, speed);
    pa.path.addForces(tree_, C, control * pa.optimalForce, rhs);
  }
  for (const CoordinateActuatorTerm& ca : coordinateActuators_) {
    const double force = (controls_ ? controlValues_[ca.actuator] : 0.0) * ca.optimalForce;
    for (int i = 0; i < ni_; ++i) rhs[i] += force * C[ca.coordinate * ni_ + i];
  }

  if (loads_) addExternalLoads(t, rhs);

  for (int i = 0; i < ni_; ++i) ydot[i] = thetaDot[i];
  singular_ = ni_ > 0 ? solveSymmetricPositiveDefinite(ni_, M_.data(), rhs) : -1;
  if (singular_ >= 0) std::fill(rhs, rhs + ni_, std::numeric_limits<double>::quiet_NaN());
  for (int i = 0; i < ni_; ++i) ydot[ni_ + i] = rhs[i];
}

// As ExternalLoads::addInBodyForces does with Simbody's bodies: the force
// and torque are given in force_expressed_in_body, the point in
// point_expressed_in_body (the applied body's origin if there is none).
void IndependentDynamics::addExternalLoads(double t, double* rhs) const {
  for (int k = 0; k < loads_->getNumForces(); ++k) {
    const ExternalLoadApplication& a = loads_->getApplication(k);
    const fast::Mat33& R_GF = tree_.getRotation(a.forceFrame);
    if (a.hasForce) {
      const fast::Vec3 force = R_GF * fast::Vec3(loads_->getForceAtTime(k, t));
      const fast::Vec3 x = a.hasPoint ? tree_.findStationLocation(
                                            a.pointFrame, fast::Vec3(loads_->getPointAtTime(k, t)))
                                      : tree_.getOrigin(a.body);
      tree_.addPointForce(a.body, x, force, rhs);
    }
    if (a.hasTorque)
      tree_.addBodyTorque(a.body, R_GF * fast::Vec3(loads_->getTorqueAtTime(k, t)), rhs);
  }
}

void IndependentDynamics::initializeFrom(const SimTK::State& s, double* y) {
  std::vector<double> q(nc_);
  for (int c = 0; c < nc_; ++c) q[c] = s.getQ()[model_.getCoordinateQIndex(c)];
  elimination_.setLockedValues(q);
  const std::vector<int>& ind = elimination_.getIndependentCoordinates();
  for (int i = 0; i < ni_; ++i) {
    y[i] = q[ind[i]];
    y[ni_ + i] = s.getU()[model_.getCoordinateUIndex(ind[i])];
  }
  for (int mu = 0; mu < nm_; ++mu) {
    y[2 * ni_ + 2 * mu] = model_.getActivation(s, mu);
    y[2 * ni_ + 2 * mu + 1] = model_.getFiberLength(s, mu);
  }
}

void IndependentDynamics::calcStateValues(const double* y, double* values) const {
  std::vector<double> q(nc_), qdot(nc_), bias(nc_), C(static_cast<size_t>(nc_) * std::max(ni_, 1));
  elimination_.calcCoordinates(y, y + ni_, q.data(), qdot.data(), bias.data(), C.data());
  const double* z = y + 2 * ni_;
  for (int i = 0; i < layout_.getNumStateVariables(); ++i) {
    const StateVariable& v = layout_.getVariable(i);
    switch (v.kind) {
      case StateKind::Value:
        values[i] = q[v.index];
        break;
      case StateKind::Speed:
        values[i] = qdot[v.index];
        break;
      case StateKind::Activation:
        values[i] = z[2 * v.index];
        break;
      case StateKind::FiberLength:
        values[i] = z[2 * v.index + 1];
        break;
    }
  }
}

}  // namespace kinesim
