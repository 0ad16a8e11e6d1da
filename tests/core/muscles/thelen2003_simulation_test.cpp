// A Thelen2003Muscle integrated on its own, without Simbody: the path length
// is held fixed (isometric) and the two states (activation, fiber length)
// are stepped with fixed-step RK4, as the force element will step them.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <stdexcept>

#include "core/model/osim_reader.h"
#include "core/muscles/thelen2003_muscle.h"
#include "support/test_paths.h"

namespace kinesim {
namespace {

const MuscleDescription& leg39Muscle(const std::string& name) {
  static const ModelDescription model = [] {
    OsimReadOptions o;
    o.findMeshes = false;
    o.logWarnings = false;
    return readOsim(test::getSourcePath("models/leg39/leg39.osim"), o);
  }();
  const int i = model.findMuscle(name);
  if (i < 0) throw std::runtime_error("leg39 has no muscle " + name);
  return model.muscles[i];
}

using States = std::array<double, 2>;  // activation, fiber length

struct IsometricMuscle {
  const Thelen2003Muscle& muscle;
  double mtLength;
  double excitation;

  States calcDerivatives(const States& y) const {
    Thelen2003Muscle::Dynamics d;
    muscle.calcDynamics(y[0], y[1], mtLength, 0.0, d);
    return {muscle.calcActivationDerivative(excitation, y[0]), d.fiberVelocity};
  }

  States step(const States& y, double h) const {
    auto add = [](const States& a, const States& b, double s) {
      return States{a[0] + s * b[0], a[1] + s * b[1]};
    };
    const States k1 = calcDerivatives(y);
    const States k2 = calcDerivatives(add(y, k1, h / 2));
    const States k3 = calcDerivatives(add(y, k2, h / 2));
    const States k4 = calcDerivatives(add(y, k3, h));
    return {y[0] + h / 6 * (k1[0] + 2 * k2[0] + 2 * k3[0] + k4[0]),
            y[1] + h / 6 * (k1[1] + 2 * k2[1] + 2 * k3[1] + k4[1])};
  }
};

// Time for da/dt = (1 - a) / (tau_a (0.5 + 1.5 a)) to go from a0 to a:
// tau_a [2 ln((1 - a0) / (1 - a)) + 1.5 (a0 - a)].
double calcRiseTime(double tauA, double a0, double a) {
  return tauA * (2 * std::log((1 - a0) / (1 - a)) + 1.5 * (a0 - a));
}

// Time for da/dt = -a (0.5 + 1.5 a) / tau_d to go from a0 down to a:
// 2 tau_d [ln(a0 / (0.5 + 1.5 a0)) - ln(a / (0.5 + 1.5 a))].
double calcFallTime(double tauD, double a0, double a) {
  return 2 * tauD * (std::log(a0 / (0.5 + 1.5 * a0)) - std::log(a / (0.5 + 1.5 * a)));
}

constexpr double kStep = 1e-5;  // fiber time constant at low activation ~5e-5 s

TEST(Thelen2003Simulation, IsometricContractionReachesTheIsometricForce) {
  const MuscleDescription& desc = leg39Muscle("soleus_r");
  const Thelen2003Muscle m(desc);
  const double ml =
      desc.tendonSlackLength + desc.optimalFiberLength * std::cos(desc.pennationAngleAtOptimal);
  const double a0 = desc.defaultActivation;  // 0.05
  const IsometricMuscle sim{m, ml, 1.0};
  States y{a0, m.calcEquilibriumFiberLength(a0, ml, 0)};
  const double l0 = y[1];

  // Activation follows its own ODE, untouched by the fiber: check it against
  // the closed-form rise time at three levels.
  const double tauA = desc.thelen.activationTimeConstant;
  int step = 0;
  for (double level : {0.5, 0.9, 0.99}) {
    const double tLevel = calcRiseTime(tauA, a0, level);
    const int n = static_cast<int>(std::floor(tLevel / kStep));
    for (; step < n; ++step) y = sim.step(y, kStep);
    const double lastStep = tLevel - n * kStep;
    const States atLevel = sim.step(y, lastStep);
    EXPECT_NEAR(atLevel[0], level, 1e-9) << "at t = " << tLevel;
  }
  // The slowest rate is near a = 1: tau = 2 tau_a.
  for (; step < 50000; ++step) y = sim.step(y, kStep);  // 0.5 s
  EXPECT_NEAR(y[0], 1.0, 1e-9);

  // Steady: the fiber has stopped and the tendon carries the isometric
  // force f_SE = (f_AL * 1 + f_PE) cos(phi) at full activation.
  Thelen2003Muscle::Dynamics d;
  m.calcDynamics(y[0], y[1], ml, 0, d);
  EXPECT_LT(std::abs(d.fiberVelocity), 1e-9);
  EXPECT_NEAR(d.forceVelocityMultiplier, 1.0, 1e-8);
  const ThelenParameters& t = desc.thelen;
  const double n = y[1] / desc.optimalFiberLength;
  const double phi = m.calcPennationAngle(y[1]);
  const double fal = calcThelenActiveForceLength(n, t.kShapeActive);
  const double fpe = calcThelenPassiveForceLength(n, t.fmaxMuscleStrain, t.kShapePassive);
  const double fse = calcThelenTendonForce((ml - y[1] * std::cos(phi)) / desc.tendonSlackLength - 1,
                                           makeThelenTendonCurve(t.fmaxTendonStrain));
  EXPECT_NEAR(fse, (fal * 1.0 + fpe) * std::cos(phi), 1e-9);
  EXPECT_NEAR(d.tendonForce, fse * desc.maxIsometricForce, 1e-9 * desc.maxIsometricForce);
  // The same state as the equilibrium solver's at full activation.
  Thelen2003Muscle::Equilibrium eq;
  EXPECT_NEAR(y[1], m.calcEquilibriumFiberLength(1.0, ml, 0, &eq), 1e-9);
  EXPECT_NEAR(d.tendonForce, eq.tendonForce, 1e-5 * desc.maxIsometricForce);
  // With a compliant tendon the fiber shortens as the force rises.
  EXPECT_LT(y[1], l0 - 0.005);
  EXPECT_GT(d.tendonForce, 0.5 * desc.maxIsometricForce);
}

TEST(Thelen2003Simulation, ZeroExcitationDrivesActivationBelowItsFloor) {
  const MuscleDescription& desc = leg39Muscle("soleus_r");
  const Thelen2003Muscle m(desc);
  const double ml = desc.tendonSlackLength * 1.01 +
                    desc.optimalFiberLength * std::cos(desc.pennationAngleAtOptimal);
  const IsometricMuscle sim{m, ml, 0.0};
  const double a0 = 0.5, tauD = desc.thelen.deactivationTimeConstant;
  States y{a0, m.calcEquilibriumFiberLength(a0, ml, 0)};
  // Above 0.01 the decay is a(0.5 + 1.5 a) / tau_d; it crosses 0.01 at:
  const double tFloor = calcFallTime(tauD, a0, 0.01);  // ~0.242 s
  const int total = 40000;                             // 0.4 s
  for (int i = 0; i < total; ++i) y = sim.step(y, kStep);
  // Below the floor the derivative uses 0.01: a falls linearly.
  const double floorRate = -0.01 * (0.5 + 1.5 * 0.01) / tauD;  // -0.12875 /s
  EXPECT_NEAR(y[0], 0.01 + floorRate * (total * kStep - tFloor), 1e-7);
  EXPECT_LT(y[0], 0.01);
  EXPECT_NEAR(m.calcActivationDerivative(0, y[0]), floorRate, 1e-14);
  // The force uses the floor, not the state.
  Thelen2003Muscle::Dynamics d;
  m.calcDynamics(y[0], y[1], ml, 0, d);
  EXPECT_EQ(d.activation, 0.01);
  EXPECT_NEAR(
      d.activeFiberForce,
      0.01 * d.activeForceLengthMultiplier * d.forceVelocityMultiplier * desc.maxIsometricForce,
      1e-9);
  EXPECT_TRUE(std::isfinite(d.tendonForce));
  EXPECT_GE(d.tendonForce, 0);
  // ... and the fiber has settled at the floor's isometric state.
  EXPECT_LT(std::abs(d.fiberVelocity), 1e-6);
  EXPECT_NEAR(y[1], m.calcEquilibriumFiberLength(0.01, ml, 0), 1e-7);
}

}  // namespace
}  // namespace kinesim
