// Thelen2003Muscle: properties and their checks, activation dynamics, the
// constant-thickness pennation model, and the muscle at a state (equilibrium
// of forces, geometry, velocities and stiffnesses, the minimum-length clamp).
#include "core/muscles/thelen2003_muscle.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <stdexcept>

#include "core/error.h"
#include "core/model/osim_reader.h"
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

double centralDifference(const std::function<double(double)>& f, double x, double h) {
  return (f(x + h) - f(x - h)) / (2 * h);
}

std::string errorOf(const MuscleDescription& d) {
  try {
    Thelen2003Muscle m(d);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

void expectOpenSimDefaults(const Thelen2003Muscle& m) {
  const ThelenParameters& p = m.getParameters();
  EXPECT_EQ(p.fmaxTendonStrain, 0.04);
  EXPECT_EQ(p.fmaxMuscleStrain, 0.6);
  EXPECT_EQ(p.kShapeActive, 0.45);
  EXPECT_EQ(p.kShapePassive, 5.0);
  EXPECT_EQ(p.af, 0.25);
  EXPECT_EQ(p.flen, 1.4);
  EXPECT_EQ(p.fvLinearExtrapThreshold, 0.95);
  EXPECT_EQ(p.activationTimeConstant, 0.015);
  EXPECT_EQ(p.deactivationTimeConstant, 0.050);
  EXPECT_EQ(m.getMinimumActivation(), 0.01);
  EXPECT_NEAR(m.getMaximumPennationAngle(), std::acos(0.1), 1e-16);
  EXPECT_NEAR(m.getTendonCurve().toeStrain, 0.0243446, 5e-8);
  EXPECT_NEAR(m.getTendonCurve().linearStiffness, 42.7968, 5e-5);
  EXPECT_EQ(m.getMaxIsometricForce(), 1000);
  EXPECT_EQ(m.getOptimalFiberLength(), 0.1);
  EXPECT_EQ(m.getTendonSlackLength(), 0.2);
  EXPECT_EQ(m.getMaxContractionVelocity(), 10);
  EXPECT_EQ(m.getPennationAngleAtOptimal(), 0);
}

TEST(Thelen2003Muscle, UsesOpenSimDefaultsWhenTheFileSetsNoThelenProperty) {
  MuscleDescription d;
  d.name = "plain";
  expectOpenSimDefaults(Thelen2003Muscle(d));

  // The same through the reader: a muscle element with only its path.
  const std::string text = R"(<?xml version="1.0"?>
<OpenSimDocument Version="40000"><Model name="m"><Ground name="ground"/>
<BodySet><objects>
<Body name="a"><mass>1</mass><mass_center>0 0 0</mass_center><inertia>1 1 1 0 0 0</inertia></Body>
</objects></BodySet>
<JointSet><objects><PinJoint name="j">
<socket_parent_frame>/ground</socket_parent_frame><socket_child_frame>/bodyset/a</socket_child_frame>
<coordinates><Coordinate name="q"/></coordinates></PinJoint></objects></JointSet>
<ForceSet><objects><Thelen2003Muscle name="m1"><GeometryPath><PathPointSet><objects>
<PathPoint name="p1"><socket_parent_frame>/ground</socket_parent_frame><location>0 0.3 0</location></PathPoint>
<PathPoint name="p2"><socket_parent_frame>/bodyset/a</socket_parent_frame><location>0 0 0</location></PathPoint>
</objects></PathPointSet></GeometryPath></Thelen2003Muscle></objects></ForceSet>
</Model></OpenSimDocument>)";
  OsimReadOptions o;
  o.logWarnings = false;
  o.findMeshes = false;
  const ModelDescription model = parseOsim(text, "defaults.osim", o);
  ASSERT_EQ(model.muscles.size(), 1u);
  const Thelen2003Muscle m(model.muscles[0]);
  EXPECT_EQ(m.getName(), "m1");
  expectOpenSimDefaults(m);
}

TEST(Thelen2003Muscle, RefusesPropertiesOpenSimRefuses) {
  struct Case {
    std::function<void(MuscleDescription&)> change;
    std::string expected;
  };
  const std::vector<Case> cases = {
      {[](MuscleDescription& d) { d.thelen.flen = 1.0; }, "Flen must be greater than 1"},
      {// leg39's 1/Flen is 0.556
       [](MuscleDescription& d) { d.thelen.fvLinearExtrapThreshold = 0.5; },
       "fv_linear_extrap_threshold"},
      {[](MuscleDescription& d) { d.thelen.fmaxTendonStrain = 0; }, "FmaxTendonStrain"},
      {[](MuscleDescription& d) { d.thelen.fmaxMuscleStrain = -1; }, "FmaxMuscleStrain"},
      {[](MuscleDescription& d) { d.thelen.kShapeActive = 0; }, "KshapeActive"},
      {[](MuscleDescription& d) { d.thelen.kShapePassive = 0; }, "KshapePassive"},
      {[](MuscleDescription& d) { d.thelen.af = 0; }, "Af must be"},
      {[](MuscleDescription& d) { d.thelen.activationTimeConstant = 0; },
       "activation_time_constant"},
      {[](MuscleDescription& d) { d.thelen.deactivationTimeConstant = 0; },
       "deactivation_time_constant"},
      {[](MuscleDescription& d) { d.thelen.minimumActivation = 0.005; }, "minimum_activation"},
      {[](MuscleDescription& d) { d.minControl = 0.001; }, "min_control 0.001 is below"},
      {[](MuscleDescription& d) { d.pennationAngleAtOptimal = SimTK::Pi / 2; },
       "pennation_angle_at_optimal"},
      {[](MuscleDescription& d) { d.thelen.maximumPennationAngle = 2; }, "maximum_pennation_angle"},
      {[](MuscleDescription& d) { d.ignoreTendonCompliance = true; }, "ignore_tendon_compliance"},
      {[](MuscleDescription& d) { d.model = MuscleModel::Millard2012Equilibrium; },
       "not a Thelen2003Muscle"},
      {[](MuscleDescription& d) { d.tendonSlackLength = 0; }, "tendon_slack_length"},
  };
  for (const Case& c : cases) {
    MuscleDescription d = leg39Muscle("soleus_r");
    c.change(d);
    const std::string e = errorOf(d);
    EXPECT_NE(e.find("Thelen2003Muscle 'soleus_r': "), std::string::npos)
        << c.expected << ": " << e;
    EXPECT_NE(e.find(c.expected), std::string::npos) << c.expected << ": " << e;
  }
  EXPECT_EQ(errorOf(leg39Muscle("soleus_r")), "");
}

TEST(Thelen2003Muscle, ActivationDynamicsUseActivationDependentTimeConstants) {
  const Thelen2003Muscle m(leg39Muscle("soleus_r"));  // tau_a 0.01, tau_d 0.04
  const double ta = 0.01, td = 0.04;
  // Rising: tau = tau_a (0.5 + 1.5 a); falling: tau = tau_d / (0.5 + 1.5 a).
  EXPECT_NEAR(m.calcActivationDerivative(1, 0.5), 0.5 / (ta * 1.25), 1e-12);
  EXPECT_NEAR(m.calcActivationDerivative(0.2, 0.1), 0.1 / (ta * 0.65), 1e-12);
  EXPECT_NEAR(m.calcActivationDerivative(0, 0.5), -0.5 / (td / 1.25), 1e-12);
  EXPECT_NEAR(m.calcActivationDerivative(0.3, 0.8), -0.5 / (td / 1.7), 1e-12);
  EXPECT_EQ(m.calcActivationDerivative(0.4, 0.4), 0.0);
  // The activation is clamped to [0.01, 1]: below the floor it counts as
  // 0.01, so zero excitation keeps driving it down at a constant rate.
  const double floorRate = -0.01 / (td / (0.5 + 1.5 * 0.01));
  EXPECT_NEAR(m.calcActivationDerivative(0, 0.005), floorRate, 1e-15);
  EXPECT_NEAR(m.calcActivationDerivative(0, -0.2), floorRate, 1e-15);
  EXPECT_NEAR(m.calcActivationDerivative(1, 1.3), 0.0, 1e-15);
  // The excitation is not clamped.
  EXPECT_NEAR(m.calcActivationDerivative(1.5, 1.0), 0.5 / (ta * 2.0), 1e-12);
  EXPECT_EQ(m.clampActivation(-1), 0.01);
  EXPECT_EQ(m.clampActivation(0.3), 0.3);
  EXPECT_EQ(m.clampActivation(2), 1.0);
}

TEST(Thelen2003Muscle, PennatedFiberKeepsItsThicknessAndStopsAtMaximumPennation) {
  const Thelen2003Muscle m(leg39Muscle("soleus_r"));
  const double lo = 0.092647, h = lo * std::sin(0.43633231);
  EXPECT_NEAR(m.getParallelogramHeight(), h, 1e-15);
  // sin(acos 0.1) = 0.994987437 (opensim-reference.md section 9).
  EXPECT_NEAR(m.getMinimumFiberLength(), h / 0.994987437, 1e-11);
  EXPECT_NEAR(m.getMinimumFiberLengthAlongTendon(), m.getMinimumFiberLength() * 0.1, 1e-15);
  EXPECT_NEAR(m.calcPennationAngle(lo), 0.43633231, 1e-15);  // phi_o at optimal
  const double lmin = m.getMinimumFiberLength();
  for (double l = lmin * 1.0001; l < 3 * lo; l *= 1.05) {
    const double phi = m.calcPennationAngle(l);
    EXPECT_NEAR(l * std::sin(phi), h, 1e-15) << l;  // constant thickness
    EXPECT_LT(phi, m.getMaximumPennationAngle());
    // Fiber length back from the path and tendon lengths.
    const double ml = 0.3;
    EXPECT_NEAR(m.calcFiberLength(ml, ml - l * std::cos(phi)), l, 1e-14) << l;
  }
  EXPECT_EQ(m.calcPennationAngle(lmin), m.getMaximumPennationAngle());
  EXPECT_EQ(m.calcPennationAngle(0.5 * lmin), m.getMaximumPennationAngle());
  EXPECT_EQ(m.clampFiberLength(0.5 * lmin), lmin);
  EXPECT_EQ(m.clampFiberLength(2 * lmin), 2 * lmin);
  // Spans shorter than the minimum along the tendon give the minimum length.
  EXPECT_EQ(m.calcFiberLength(0.3, 0.3 - 0.5 * m.getMinimumFiberLengthAlongTendon()), lmin);
}

TEST(Thelen2003Muscle, UnpennatedFiberHasNoAngleAndNoMinimumLength) {
  const Thelen2003Muscle m(leg39Muscle("bifemlh_r"));  // phi_o = 0
  EXPECT_EQ(m.getParallelogramHeight(), 0.0);
  EXPECT_EQ(m.getMinimumFiberLength(), 0.0);  // not 1% of l_o
  EXPECT_EQ(m.getMinimumFiberLengthAlongTendon(), 0.0);
  for (double l : {0.0, 0.01, 0.12823851, 0.3}) EXPECT_EQ(m.calcPennationAngle(l), 0.0);
  EXPECT_EQ(m.calcFiberLength(0.5, 0.4), 0.5 - 0.4);
  // Only a zero maximum pennation angle gives the 1% floor.
  MuscleDescription d = leg39Muscle("soleus_r");
  d.thelen.maximumPennationAngle = 0;
  EXPECT_NEAR(Thelen2003Muscle(d).getMinimumFiberLength(), 0.01 * d.optimalFiberLength, 1e-17);
}

// A pennated muscle at a state where every curve and term is active: fiber
// above optimal (passive force), tendon in its linear region, lengthening.
struct StatePoint {
  std::string muscle;
  double a, normFiberLength, tendonStrain, mtSpeed;
};

class Thelen2003DynamicsAt : public ::testing::TestWithParam<StatePoint> {};

TEST_P(Thelen2003DynamicsAt, ForcesBalanceAndGeometryHolds) {
  const StatePoint p = GetParam();
  const MuscleDescription& desc = leg39Muscle(p.muscle);
  const Thelen2003Muscle m(desc);
  const double lo = desc.optimalFiberLength, lts = desc.tendonSlackLength;
  const double fo = desc.maxIsometricForce;
  const double l = p.normFiberLength * lo;
  const double phi = m.calcPennationAngle(l);
  const double ml = lts * (1 + p.tendonStrain) + l * std::cos(phi);
  Thelen2003Muscle::Dynamics d;
  m.calcDynamics(p.a, l, ml, p.mtSpeed, d);

  EXPECT_FALSE(d.fiberClamped);
  EXPECT_EQ(d.activation, p.a);
  EXPECT_EQ(d.fiberLength, l);
  EXPECT_EQ(d.pennationAngle, phi);
  EXPECT_NEAR(d.tendonLength + d.fiberLength * d.cosPennationAngle, ml, 1e-15);
  EXPECT_NEAR(d.tendonStrain, p.tendonStrain, 1e-13);
  EXPECT_NEAR(d.fiberLengthAlongTendon, l * std::cos(phi), 1e-16);

  // The curves, and the equilibrium (a f_AL f_V + f_PE) cos(phi) = f_SE.
  const ThelenParameters& t = desc.thelen;
  const double fal = calcThelenActiveForceLength(p.normFiberLength, t.kShapeActive);
  const double fpe =
      calcThelenPassiveForceLength(p.normFiberLength, t.fmaxMuscleStrain, t.kShapePassive);
  const double fse =
      calcThelenTendonForce(d.tendonStrain, makeThelenTendonCurve(t.fmaxTendonStrain));
  EXPECT_NEAR(d.activeForceLengthMultiplier, fal, 1e-14);
  EXPECT_NEAR(d.passiveForceMultiplier, fpe, 1e-14);
  EXPECT_NEAR(d.tendonForceMultiplier, fse, 1e-14);
  EXPECT_EQ(d.normTendonForce, d.tendonForceMultiplier);
  EXPECT_NEAR(d.tendonForce, fse * fo, 1e-9);
  EXPECT_NEAR((p.a * fal * d.forceVelocityMultiplier + fpe) * std::cos(phi), fse, 1e-13);
  EXPECT_NEAR(d.fiberForceAlongTendon, d.tendonForce, 1e-9);
  EXPECT_NEAR(d.fiberForce, d.activeFiberForce + d.passiveFiberForce, 1e-9);
  EXPECT_NEAR(d.activeFiberForce, p.a * fal * d.forceVelocityMultiplier * fo, 1e-9);
  EXPECT_NEAR(d.passiveFiberForce, fpe * fo, 1e-12);
  EXPECT_NEAR(d.normFiberForce, d.fiberForce / fo, 1e-15);
  EXPECT_NEAR(d.activeFiberForceAlongTendon, d.activeFiberForce * std::cos(phi), 1e-9);
  EXPECT_NEAR(d.passiveFiberForceAlongTendon, d.passiveFiberForce * std::cos(phi), 1e-9);

  // The fiber velocity is the force-velocity relation at that force.
  const double vN = calcThelenNormFiberVelocity(p.a, fal, p.a * fal * d.forceVelocityMultiplier,
                                                m.getForceVelocityCurve());
  EXPECT_NEAR(d.normFiberVelocity, vN, 1e-13);
  EXPECT_NEAR(d.fiberVelocity, vN * desc.maxContractionVelocity * lo, 1e-12);
  EXPECT_NEAR(d.normTendonVelocity, d.tendonVelocity / lts, 1e-14);

  // Velocities are the time derivatives of the lengths when the fiber length
  // moves at fiberVelocity and the path at mtSpeed.
  const double v = d.fiberVelocity, dt = 1e-6;
  auto lengthsAt = [&](double time, Thelen2003Muscle::Dynamics& out) {
    m.calcDynamics(p.a, l + v * time, ml + p.mtSpeed * time, p.mtSpeed, out);
  };
  Thelen2003Muscle::Dynamics plus, minus;
  lengthsAt(dt, plus);
  lengthsAt(-dt, minus);
  const double tolV = 1e-7 * (1 + std::abs(v));
  EXPECT_NEAR(d.pennationAngularVelocity, (plus.pennationAngle - minus.pennationAngle) / (2 * dt),
              tolV);
  EXPECT_NEAR(d.fiberVelocityAlongTendon,
              (plus.fiberLengthAlongTendon - minus.fiberLengthAlongTendon) / (2 * dt), tolV);
  EXPECT_NEAR(d.tendonVelocity, (plus.tendonLength - minus.tendonLength) / (2 * dt), tolV);

  // Stiffnesses: fiber force at fixed a and f_V against fiber length, the
  // same along the tendon, tendon force against tendon length.
  const double fv = d.forceVelocityMultiplier;
  auto fiberForce = [&](double len) {
    const double n = len / lo;
    return (p.a * calcThelenActiveForceLength(n, t.kShapeActive) * fv +
            calcThelenPassiveForceLength(n, t.fmaxMuscleStrain, t.kShapePassive)) *
           fo;
  };
  auto fiberForceAlongTendon = [&](double len) {
    return fiberForce(len) * std::cos(m.calcPennationAngle(len));
  };
  const double hl = 1e-7 * lo;
  const double stiffnessFloor = 1e-3 * fo / lo;  // for stiffnesses near 0
  EXPECT_NEAR(d.fiberStiffness, centralDifference(fiberForce, l, hl),
              1e-5 * (std::abs(d.fiberStiffness) + stiffnessFloor));
  // d(F cos phi)/d(l cos phi) = d(F cos phi)/dl * dl/d(l cos phi), and
  // dl/d(l cos phi) = cos(phi) for constant thickness.
  EXPECT_NEAR(d.fiberStiffnessAlongTendon,
              centralDifference(fiberForceAlongTendon, l, hl) * std::cos(phi),
              1e-5 * (std::abs(d.fiberStiffnessAlongTendon) + stiffnessFloor));
  const ThelenTendonCurve tc = makeThelenTendonCurve(t.fmaxTendonStrain);
  auto tendonForce = [&](double lt) { return calcThelenTendonForce(lt / lts - 1, tc) * fo; };
  EXPECT_NEAR(d.tendonStiffness, centralDifference(tendonForce, d.tendonLength, 1e-7 * lts),
              1e-5 * d.tendonStiffness);
  EXPECT_NEAR(d.muscleStiffness,
              d.fiberStiffnessAlongTendon * d.tendonStiffness /
                  (d.fiberStiffnessAlongTendon + d.tendonStiffness),
              1e-9 * std::abs(d.muscleStiffness));

  // Powers with OpenSim's signs.
  EXPECT_NEAR(d.fiberActivePower, -d.activeFiberForce * d.fiberVelocity, 1e-9);
  EXPECT_NEAR(d.fiberPassivePower, -d.passiveFiberForce * d.fiberVelocity, 1e-9);
  EXPECT_NEAR(d.tendonPower, -d.tendonForce * d.tendonVelocity, 1e-9);
  EXPECT_NEAR(d.musclePower, -d.tendonForce * p.mtSpeed, 1e-9);
}

INSTANTIATE_TEST_SUITE_P(
    Thelen2003Muscle, Thelen2003DynamicsAt,
    ::testing::Values(StatePoint{"soleus_r", 0.4, 1.1, 0.03, 0.2},       // lengthening, passive
                      StatePoint{"soleus_r", 0.8, 0.9, 0.025, -0.3},     // shortening
                      StatePoint{"med_gas_r", 0.05, 1.2, 0.01, 0.0},     // toe region
                      StatePoint{"bifemlh_r", 1.0, 1.05, 0.04, 0.5},     // unpennated, fast
                      StatePoint{"vas_int_r", 0.3, 0.7, 0.005, -0.1}));  // short fiber

TEST(Thelen2003Muscle, ReportsTheClampedActivation) {
  const Thelen2003Muscle m(leg39Muscle("tib_ant_r"));
  Thelen2003Muscle::Dynamics d;
  m.calcDynamics(-0.2, 0.11, 0.36, 0, d);
  EXPECT_EQ(d.activation, 0.01);
  EXPECT_NEAR(d.activeFiberForce,
              0.01 * d.activeForceLengthMultiplier * d.forceVelocityMultiplier * 1759, 1e-9);
}

TEST(Thelen2003Muscle, FiberAtItsMinimumLengthCannotShortenFurther) {
  const MuscleDescription& desc = leg39Muscle("soleus_r");
  const Thelen2003Muscle m(desc);
  const double lmin = m.getMinimumFiberLength();
  // State below the minimum, tendon slack: the fiber would shorten.
  Thelen2003Muscle::Dynamics d;
  m.calcDynamics(0.5, 0.8 * lmin, desc.tendonSlackLength, -0.2, d);
  EXPECT_TRUE(d.fiberClamped);
  EXPECT_EQ(d.fiberLength, lmin);
  EXPECT_EQ(d.pennationAngle, m.getMaximumPennationAngle());
  EXPECT_EQ(d.fiberVelocity, 0.0);
  EXPECT_EQ(d.normFiberVelocity, 0.0);
  EXPECT_EQ(d.pennationAngularVelocity, 0.0);
  EXPECT_EQ(d.fiberVelocityAlongTendon, 0.0);
  EXPECT_EQ(d.tendonVelocity, -0.2);
  EXPECT_EQ(d.forceVelocityMultiplier, 1.0);
  EXPECT_EQ(d.activeFiberForce, 0.0);
  EXPECT_EQ(d.fiberForce, 0.0);
  EXPECT_EQ(d.fiberStiffness, 0.0);
  EXPECT_EQ(d.tendonForce, 0.0);  // slack tendon

  // At the minimum but pulled hard by the tendon: it lengthens, not clamped.
  const double ml = desc.tendonSlackLength * 1.03 + lmin * 0.1;
  m.calcDynamics(0.5, lmin, ml, 0, d);
  EXPECT_FALSE(d.fiberClamped);
  EXPECT_GT(d.fiberVelocity, 0);
  EXPECT_GT(d.fiberForce, 0);

  // Unpennated fibers stop at zero length.
  const Thelen2003Muscle straight(leg39Muscle("bifemlh_r"));
  straight.calcDynamics(0.5, -0.01, 0.38, -0.1, d);
  EXPECT_TRUE(d.fiberClamped);
  EXPECT_EQ(d.fiberLength, 0.0);
  EXPECT_EQ(d.fiberVelocity, 0.0);
}

TEST(Thelen2003Muscle, PotentialEnergiesAsOpenSimReportsThem) {
  const MuscleDescription& desc = leg39Muscle("soleus_r");
  const Thelen2003Muscle m(desc);
  const double l = 1.3 * desc.optimalFiberLength;
  const double cosPhi = std::cos(m.calcPennationAngle(l));
  Thelen2003Muscle::PotentialEnergy e;
  // The tendon energy's derivative along the path (fiber length fixed) is
  // the tendon force.
  const double ml = desc.tendonSlackLength * 1.02 + l * cosPhi;
  auto tendonEnergy = [&](double x) {
    Thelen2003Muscle::PotentialEnergy pe;
    m.calcPotentialEnergy(l, x, pe);
    return pe.tendon;
  };
  Thelen2003Muscle::Dynamics d;
  m.calcDynamics(0.5, l, ml, 0, d);
  EXPECT_NEAR(centralDifference(tendonEnergy, ml, 1e-7), d.tendonForce, 1e-4);
  // OpenSim evaluates the passive energy at the fiber length in metres, so a
  // fiber shorter than 1 m stores none, though its passive force is not 0.
  m.calcPotentialEnergy(l, ml, e);
  EXPECT_GT(d.passiveFiberForce, 0);
  EXPECT_EQ(e.fiber, 0.0);
  EXPECT_EQ(e.muscle, e.tendon);
  // A fiber longer than 1 m: the energy at l_M = 1.2 (not at l_M / l_o = 1.5).
  MuscleDescription longFiber = desc;
  longFiber.optimalFiberLength = 0.8;
  longFiber.pennationAngleAtOptimal = 0;
  const Thelen2003Muscle lm(longFiber);
  lm.calcPotentialEnergy(1.2, 3.0, e);
  const double fo = desc.maxIsometricForce;
  EXPECT_GT(e.fiber, 0);
  EXPECT_NEAR(e.fiber, fo * 0.8 * calcThelenPassiveFiberEnergy(1.2, 0.6, 4), 1e-9);
  EXPECT_GT(fo * 0.8 * calcThelenPassiveFiberEnergy(1.5, 0.6, 4), 2 * e.fiber);
}

}  // namespace
}  // namespace kinesim
