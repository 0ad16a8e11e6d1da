// The IK objective on leg39: the value is OpenSim's formula term by term,
// the Jacobian and the second-order term match finite differences, missing
// markers drop out of the sum and the total weight, and with Infinity the
// couplers and locks hold exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/io/trc.h"
#include "core/kinematics/kinematics.h"
#include "core/model/model.h"
#include "core/model/osim_reader.h"
#include "support/test_paths.h"
#include "tools/ik/ik_objective.h"
#include "tools/ik/ik_problem.h"

namespace kinesim {
namespace {

struct Fixture {
  std::unique_ptr<Model> model;
  MarkerData markers;
  std::vector<IKTask> tasks;
  Fixture() {
    OsimReadOptions o;
    o.findMeshes = false;
    o.logWarnings = false;
    model = loadModel(test::getSourcePath("models/leg39/leg39.osim"), o);
    markers = readTrc(test::getSourcePath("data/leg39/leg39_swing.trc"));
    const char* names[5] = {"R.Thigh.Upper", "R.Thigh.Rear", "R.Shank.Front", "R.Heel",
                            "R.Toe.Tip"};
    const double weights[5] = {1, 2, 1, 0.5, 10};
    for (int i = 0; i < 5; ++i) {
      IKTask t;
      t.name = names[i];
      t.weight = weights[i];
      tasks.push_back(t);
    }
    IKTask hip;
    hip.type = IKTaskType::Coordinate;
    hip.name = "hip_angle_r";
    hip.weight = 0.3;
    hip.valueType = IKCoordinateValueType::ManualValue;
    hip.value = 0.2;
    tasks.push_back(hip);
  }
  InverseKinematicsProblem problem(double constraintWeight) const {
    return buildInverseKinematicsProblem(*model, markers, nullptr, tasks, constraintWeight, "t");
  }
  std::vector<SimTK::Vec3> observed(const InverseKinematicsProblem& p, int row) const {
    std::vector<SimTK::Vec3> o;
    for (const IKMarkerGoal& g : p.markers) {
      const Vec3d& v = markers.positions[row][g.fileColumn];
      o.emplace_back(v[0], v[1], v[2]);
    }
    return o;
  }
  // A pose near the data: pelvis lowered to the markers, knee bent.
  std::vector<double> pose(double jitter) const {
    const ModelDescription& m = model->getDescription();
    std::vector<double> q(m.coordinates.size(), 0.0);
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-jitter, jitter);
    for (double& v : q) v = u(rng);
    q[m.findCoordinate("pelvis_ty")] -= 1.13;
    q[m.findCoordinate("knee_angle_r")] -= 0.8;
    return q;
  }
};

double calcObjectiveFromResiduals(InverseKinematicsObjective& f, const std::vector<double>& x) {
  std::vector<double> r(f.getNumResiduals());
  f.calcResiduals(x.data(), r.data(), nullptr);
  double s = 0;
  for (double v : r) s += v * v;
  return 0.5 * s;
}

TEST(IKObjective, IsOpenSimsObjectiveTermByTerm) {
  const Fixture fx;
  const double wc = 20;
  const InverseKinematicsProblem p = fx.problem(wc);
  InverseKinematicsObjective f(*fx.model, p);
  const int row = 5;
  const std::vector<SimTK::Vec3> obs = fx.observed(p, row);
  f.setFrame(fx.markers.times[row], fx.markers.times[row], obs.data());
  const std::vector<double> q = fx.pose(0.05);

  // By hand, with Simbody doing the kinematics.
  SimTK::State s = fx.model->getDefaultState();
  setCoordinateValuesRaw(*fx.model, s, q);
  double markerSum = 0, totalWeight = 0;
  for (size_t k = 0; k < p.markers.size(); ++k) {
    const SimTK::Vec3 e =
        calcMarkerLocationInGround(*fx.model, s, p.markers[k].modelMarker) - obs[k];
    markerSum += p.markers[k].weight * e.normSqr();
    totalWeight += p.markers[k].weight;
  }
  const ModelDescription& m = fx.model->getDescription();
  const double hip = q[m.findCoordinate("hip_angle_r")] - 0.2;
  double constraintSum = 0;
  for (const CouplerDescription& cp : m.couplers) {
    const double x = q[cp.independentCoordinates[0]];
    const double c = cp.scaleFactor * cp.function->calcValue(&x) - q[cp.dependentCoordinate];
    constraintSum += c * c;
  }
  for (const char* locked : {"pelvis_tilt", "subtalar_angle_r", "mtp_angle_r"}) {
    const double c = q[m.findCoordinate(locked)];  // locked at 0, no task
    constraintSum += c * c;
  }
  const double expected =
      markerSum / (2 * totalWeight) + 0.3 * 0.5 * hip * hip + wc * 0.5 * constraintSum;
  std::vector<double> qq = q;
  EXPECT_NEAR(f.calcObjectiveAtCoordinates(qq.data()), expected, 1e-14 * expected);
  // The residual form is the same number (finite weight: x is q).
  std::vector<double> x(f.getNumVariables());
  f.extractVariables(q.data(), x.data());
  EXPECT_EQ(f.getNumVariables(), 14);
  EXPECT_NEAR(calcObjectiveFromResiduals(f, x), expected, 1e-14 * expected);
  EXPECT_EQ(f.calcConstraintErrors(qq.data()).size(), 8u);
}

TEST(IKObjective, JacobianAndSecondOrderTermMatchDifferences) {
  const Fixture fx;
  for (double wc : {20.0, SimTK::Infinity}) {
    const InverseKinematicsProblem p = fx.problem(wc);
    InverseKinematicsObjective f(*fx.model, p);
    const std::vector<SimTK::Vec3> obs = fx.observed(p, 9);
    f.setFrame(fx.markers.times[9], fx.markers.times[9], obs.data());
    const int n = f.getNumVariables(), m = f.getNumResiduals();
    EXPECT_EQ(n, std::isinf(wc) ? 6 : 14);
    std::vector<double> x(n), r(m), J(m * n), rp(m), rm(m);
    f.extractVariables(fx.pose(0.1).data(), x.data());
    auto gradient = [&](const std::vector<double>& at) {
      std::vector<double> rr(m), JJ(m * n), g(n, 0.0);
      f.calcResiduals(at.data(), rr.data(), JJ.data());
      for (int i = 0; i < m; ++i)
        for (int j = 0; j < n; ++j) g[j] += JJ[i * n + j] * rr[i];
      return g;
    };
    // Jacobian.
    f.calcResiduals(x.data(), r.data(), J.data());
    for (int j = 0; j < n; ++j) {
      std::vector<double> xp = x, xm = x;
      const double h = 1e-6;
      xp[j] += h;
      xm[j] -= h;
      f.calcResiduals(xp.data(), rp.data(), nullptr);
      f.calcResiduals(xm.data(), rm.data(), nullptr);
      for (int i = 0; i < m; ++i)
        EXPECT_NEAR(J[i * n + j], (rp[i] - rm[i]) / (2 * h), 1e-8) << "r" << i << " x" << j;
    }
    // Hessian = JᵀJ + second-order term, against differences of the gradient.
    f.calcResiduals(x.data(), r.data(), J.data());
    std::vector<double> H(n * n, 0.0);
    for (int i = 0; i < m; ++i)
      for (int a = 0; a < n; ++a)
        for (int b = 0; b < n; ++b) H[a * n + b] += J[i * n + a] * J[i * n + b];
    ASSERT_TRUE(f.addSecondOrderTerm(H.data()));
    for (int b = 0; b < n; ++b) {
      std::vector<double> xp = x, xm = x;
      const double h = 1e-6;
      xp[b] += h;
      xm[b] -= h;
      const std::vector<double> gp = gradient(xp), gm = gradient(xm);
      for (int a = 0; a < n; ++a) {
        const double ref = (gp[a] - gm[a]) / (2 * h);
        EXPECT_NEAR(H[a * n + b], ref, 1e-7 * std::max(1.0, std::fabs(ref)))
            << "weight " << wc << " H" << a << b;
      }
    }
  }
}

TEST(IKObjective, MissingMarkersDropOutOfTheSumAndTheTotalWeight) {
  const Fixture fx;
  const InverseKinematicsProblem p = fx.problem(20);
  InverseKinematicsObjective f(*fx.model, p);
  std::vector<SimTK::Vec3> obs = fx.observed(p, 3);
  std::vector<double> q = fx.pose(0.02);
  // Marker term alone: with weight-0 constraints and no coordinate tasks.
  std::vector<IKTask> markersOnly(fx.tasks.begin(), fx.tasks.begin() + 5);
  const InverseKinematicsProblem pm =
      buildInverseKinematicsProblem(*fx.model, fx.markers, nullptr, markersOnly, 0, "t");
  InverseKinematicsObjective g(*fx.model, pm);
  obs[3] = SimTK::Vec3(SimTK::NaN);  // R.Heel, weight 0.5, not observed
  g.setFrame(0, 0, obs.data());
  EXPECT_EQ(g.getNumObservedMarkers(), 4);
  SimTK::State s = fx.model->getDefaultState();
  setCoordinateValuesRaw(*fx.model, s, q);
  double sum = 0, total = 0;
  for (size_t k = 0; k < pm.markers.size(); ++k) {
    if (k == 3) continue;
    const SimTK::Vec3 e =
        calcMarkerLocationInGround(*fx.model, s, pm.markers[k].modelMarker) - obs[k];
    sum += pm.markers[k].weight * e.normSqr();
    total += pm.markers[k].weight;
  }
  EXPECT_NEAR(g.calcObjectiveAtCoordinates(q.data()), sum / (2 * total), 1e-15);
  // Its reported error is 0.
  std::vector<double> squared(pm.markers.size());
  g.calcMarkerErrors(q.data(), squared.data(), nullptr);
  EXPECT_EQ(squared[3], 0.0);
  EXPECT_GT(squared[2], 0.0);
}

TEST(IKObjective, InfinityHoldsCouplersAndLocksExactly) {
  const Fixture fx;
  const InverseKinematicsProblem p = fx.problem(SimTK::Infinity);
  InverseKinematicsObjective f(*fx.model, p);
  const ModelDescription& m = fx.model->getDescription();
  // The variables are the six independent coordinates.
  std::vector<std::string> names;
  for (int c : f.getVariableCoordinates()) names.push_back(m.coordinates[c].name);
  EXPECT_EQ(names, (std::vector<std::string>{"pelvis_tx", "pelvis_ty", "pelvis_tz", "hip_angle_r",
                                             "knee_angle_r", "ankle_angle_r"}));
  const std::vector<double> x = {0.03, -1.12, 0.02, 0.1, -0.9, 0.05};
  std::vector<double> q(m.coordinates.size());
  f.expandVariables(x.data(), q.data());
  for (double c : f.calcConstraintErrors(q.data())) EXPECT_LE(std::fabs(c), 1e-15);
  EXPECT_EQ(q[m.findCoordinate("subtalar_angle_r")], 0.0);
  EXPECT_EQ(q[m.findCoordinate("knee_angle_r")], -0.9);
  // Only the variables are bounded, by their ranges when clamped.
  EXPECT_EQ(f.getLowerBounds()[4], m.coordinates[m.findCoordinate("knee_angle_r")].rangeMin);
  EXPECT_TRUE(std::isinf(f.getLowerBounds()[0]));
}

}  // namespace
}  // namespace kinesim
