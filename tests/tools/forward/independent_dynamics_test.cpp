// The free-coordinate equations of motion against Simbody's full system with
// its constraints: at states on the constraint manifold both must give the
// same accelerations of the free coordinates and the same muscle
// derivatives (Simbody's built inertia is used on both sides; the file's
// differs for leg39's toes_r, see tree_dynamics.h).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/kinematics/kinematics.h"
#include "forward_test_util.h"
#include "tools/forward/independent_dynamics.h"

namespace kinesim {
namespace {

struct Comparison {
  double worstAcceleration = 0;  // relative to max(1, |Simbody's|)
  double worstMuscle = 0;
};

// Random free-coordinate states around the swing's, Simbody vs ours. With
// external loads, Simbody's side adds them to its own forces
// (ExternalLoads::addInBodyForces, as inverse dynamics applies them) and
// solves its constrained accelerations with them.
Comparison compareAtRandomStates(Model& model, int samples, unsigned seed,
                                 const ActuatorControls* controls,
                                 const ExternalLoads* loads = nullptr) {
  IndependentDynamicsOptions options;
  options.useBuiltInertia = true;
  IndependentDynamics dyn(model, controls, options, loads);
  const CoordinateElimination& elim = dyn.getElimination();
  const int ni = dyn.getNumIndependent();
  const int n = dyn.getSize();
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> angle(-1.0, 0.3), speed(-5, 5), act(0.0, 1.0),
      scale(0.8, 1.2);
  model.setControlFunction(
      [controls](int a, double t) { return controls ? controls->calcControl(a, t) : 0.0; });
  Comparison c;
  std::vector<double> y(n), ydot(n);
  std::vector<double> q(model.getNumCoordinates()), qdot(q.size()), bias(q.size()),
      C(q.size() * ni);
  SimTK::State s = model.getDefaultState();
  dyn.initializeFrom(s, y.data());
  for (int k = 0; k < samples; ++k) {
    for (int i = 0; i < ni; ++i) {
      y[i] = angle(rng);
      y[ni + i] = speed(rng);
    }
    for (int mu = 0; mu < model.getNumMuscles(); ++mu) {
      y[2 * ni + 2 * mu] = act(rng);
      y[2 * ni + 2 * mu + 1] = model.getDescription().muscles[mu].optimalFiberLength * scale(rng);
    }
    const double t = 0.01 * k;
    elim.calcCoordinates(y.data(), y.data() + ni, q.data(), qdot.data(), bias.data(), C.data());
    s.setTime(t);
    for (int i = 0; i < model.getNumCoordinates(); ++i) {
      s.updQ()[model.getCoordinateQIndex(i)] = q[i];
      s.updU()[model.getCoordinateUIndex(i)] = qdot[i];
    }
    for (int mu = 0; mu < model.getNumMuscles(); ++mu) {
      model.setActivation(s, mu, y[2 * ni + 2 * mu]);
      model.setFiberLength(s, mu, y[2 * ni + 2 * mu + 1]);
    }
    model.getSystem().realize(s, SimTK::Stage::Acceleration);
    SimTK::Vector udot = s.getUDot();
    if (loads) {
      SimTK::Vector_<SimTK::SpatialVec> bodyForces =
          model.getSystem().getRigidBodyForces(s, SimTK::Stage::Dynamics);
      loads->addInBodyForces(s, bodyForces);
      SimTK::Vector_<SimTK::SpatialVec> A_GB;
      model.getMatter().calcAcceleration(
          s, model.getSystem().getMobilityForces(s, SimTK::Stage::Dynamics), bodyForces, udot,
          A_GB);
    }
    dyn.calcDerivative(t, y.data(), ydot.data());
    for (int i = 0; i < ni; ++i) {
      const int coord = elim.getIndependentCoordinates()[i];
      const double simbody = udot[model.getCoordinateUIndex(coord)];
      const double d = std::fabs(ydot[ni + i] - simbody) / std::max(1.0, std::fabs(simbody));
      EXPECT_LT(d, 1e-8) << model.getDescription().coordinates[coord].name << " sample " << k
                         << ": ours " << ydot[ni + i] << ", Simbody " << simbody;
      c.worstAcceleration = std::max(c.worstAcceleration, d);
    }
    const SimTK::Vector& zdot = s.getZDot();
    for (int mu = 0; mu < model.getNumMuscles(); ++mu) {
      // The model's z holds (a, l_M) per simulated muscle in the same order.
      for (int j = 0; j < 2; ++j) {
        const double simbody = zdot[2 * mu + j];
        const double ours = ydot[2 * ni + 2 * mu + j];
        const double d = std::fabs(ours - simbody) / std::max(1.0, std::fabs(simbody));
        EXPECT_LT(d, 1e-8) << model.getDescription().muscles[mu].name << " state " << j
                           << " sample " << k << ": ours " << ours << ", Simbody " << simbody;
        c.worstMuscle = std::max(c.worstMuscle, d);
      }
    }
  }
  return c;
}

TEST(IndependentDynamics, LockedLeg39MatchesSimbodysConstrainedSystem) {
  const auto model = test::loadLockedLeg39();
  ASSERT_EQ(IndependentDynamics::findUnsupportedReason(*model), "");
  ControlSet set;
  Control c;
  c.name = "psoas_r.excitation";
  c.xNodes = {{0.0, 0.2}, {0.5, 0.9}};
  set.controls.push_back(c);
  c.name = "tib_ant_r";
  c.xNodes = {{0.0, 0.4}};
  set.controls.push_back(c);
  ActuatorControls controls(*model, {{"test", set}});
  const Comparison cmp = compareAtRandomStates(*model, 40, 7, &controls);
  std::printf("locked leg39: worst acceleration difference %.3g, muscle derivatives %.3g\n",
              cmp.worstAcceleration, cmp.worstMuscle);
}

TEST(IndependentDynamics, FreePelvisLeg39MatchesSimbodysConstrainedSystem) {
  const auto model = test::loadFreeLeg39();
  const Comparison cmp = compareAtRandomStates(*model, 40, 11, nullptr);
  std::printf("free-pelvis leg39: worst acceleration difference %.3g, muscle derivatives %.3g\n",
              cmp.worstAcceleration, cmp.worstMuscle);
}

// External loads in all three ways of giving frames (tests/data/forward/
// leg39_loads.xml: a ground-frame force at a tibia point, a torque on the
// femur given in the calcaneus, a calcaneus-frame force at a ground point),
// against Simbody with the same loads.
TEST(IndependentDynamics, ExternalLoadsMatchSimbodyWithTheSameLoads) {
  for (const bool freePelvis : {false, true}) {
    const auto model = freePelvis ? test::loadFreeLeg39() : test::loadLockedLeg39();
    const ExternalLoads loads =
        loadExternalLoads(*model, test::getForwardDataPath("leg39_loads.xml"));
    ASSERT_EQ(loads.getNumForces(), 3);
    const Comparison cmp = compareAtRandomStates(*model, 40, 13, nullptr, &loads);
    std::printf("%s leg39 with external loads: worst acceleration difference %.3g\n",
                freePelvis ? "free-pelvis" : "locked", cmp.worstAcceleration);
  }
  // And they matter: without them the accelerations differ.
  const auto model = test::loadLockedLeg39();
  const ExternalLoads loads =
      loadExternalLoads(*model, test::getForwardDataPath("leg39_loads.xml"));
  IndependentDynamics with(*model, nullptr, {}, &loads), without(*model, nullptr);
  std::vector<double> y(with.getSize()), a(y.size()), b(y.size());
  with.initializeFrom(model->getDefaultState(), y.data());
  with.calcDerivative(0.5, y.data(), a.data());
  without.calcDerivative(0.5, y.data(), b.data());
  double largest = 0;
  for (int i = 0; i < with.getNumIndependent(); ++i)
    largest = std::max(
        largest, std::fabs(a[with.getNumIndependent() + i] - b[with.getNumIndependent() + i]));
  EXPECT_GT(largest, 1.0);  // rad/s², from tens of newtons on a leg
}

TEST(IndependentDynamics, CholeskySolvesASmallSystem) {
  double M[9] = {4, 2, 0.4, 2, 5, 1, 0.4, 1, 3};
  double b[3] = {1, 2, 3};
  ASSERT_EQ(solveSymmetricPositiveDefinite(3, M, b), -1);
  const double A[9] = {4, 2, 0.4, 2, 5, 1, 0.4, 1, 3};
  for (int i = 0; i < 3; ++i) {
    double r = 0;
    for (int k = 0; k < 3; ++k) r += A[i * 3 + k] * b[k];
    EXPECT_NEAR(r, i + 1.0, 1e-14);
  }
  double notPd[4] = {1, 2, 2, 1};
  double rhs[2] = {1, 1};
  EXPECT_EQ(solveSymmetricPositiveDefinite(2, notPd, rhs), 1);
}

}  // namespace
}  // namespace kinesim
