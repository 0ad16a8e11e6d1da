// Muscles and actuators inside the Simbody system: their states live in the
// State's z, their derivatives come from the Thelen model, and their forces
// act on the bodies.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/kinematics/kinematics.h"
#include "core/model/model.h"
#include "core/model/osim_reader.h"
#include "core/muscles/geometry_path.h"
#include "core/muscles/thelen2003_curves.h"
#include "support/test_paths.h"

namespace kinesim {
namespace {

// A 10 kg block on a slider along ground x, pulled toward the origin by one
// Thelen muscle and pushed by a coordinate actuator; no gravity.
std::string sliderModel(bool locked) {
  return std::string(
             R"(<OpenSimDocument Version="40000"><Model name="slider"><Ground name="ground"/>
<gravity>0 0 0</gravity>
<BodySet><objects><Body name="block"><mass>10</mass><inertia>1 1 1 0 0 0</inertia></Body></objects></BodySet>
<JointSet><objects><SliderJoint name="slide">
<socket_parent_frame>/ground</socket_parent_frame><socket_child_frame>/bodyset/block</socket_child_frame>
<coordinates><Coordinate name="x"><default_value>0.3</default_value><range>-1 1</range><locked>)") +
         (locked ? "true" : "false") + R"(</locked></Coordinate></coordinates>
</SliderJoint></objects></JointSet>
<ForceSet><objects>
<Thelen2003Muscle name="pull"><GeometryPath><PathPointSet><objects>
<PathPoint name="origin"><socket_parent_frame>/ground</socket_parent_frame><location>0 0 0</location></PathPoint>
<PathPoint name="insertion"><socket_parent_frame>/bodyset/block</socket_parent_frame><location>0 0 0</location></PathPoint>
</objects></PathPointSet></GeometryPath>
<max_isometric_force>1000</max_isometric_force><optimal_fiber_length>0.1</optimal_fiber_length>
<tendon_slack_length>0.2</tendon_slack_length><pennation_angle_at_optimal>0.1</pennation_angle_at_optimal>
</Thelen2003Muscle>
<CoordinateActuator name="push"><coordinate>x</coordinate><optimal_force>50</optimal_force></CoordinateActuator>
</objects></ForceSet></Model></OpenSimDocument>)";
}

std::unique_ptr<Model> makeSlider(bool locked) {
  OsimReadOptions o;
  o.logWarnings = false;
  return std::make_unique<Model>(parseOsim(sliderModel(locked), "slider.osim", o));
}

TEST(MuscleSystem, StatesLiveInTheSystemWithOpenSimDefaults) {
  const auto model = makeSlider(true);
  ASSERT_EQ(model->getNumActuators(), 2);
  EXPECT_EQ(model->getActuator(0).name, "pull");
  EXPECT_EQ(model->getActuator(1).name, "push");
  EXPECT_TRUE(model->isForceSimulated("pull"));
  const SimTK::State& s = model->getDefaultState();
  EXPECT_EQ(s.getNZ(), 2);
  EXPECT_DOUBLE_EQ(model->getActivation(s, 0), 0.05);
  EXPECT_DOUBLE_EQ(model->getFiberLength(s, 0), 0.1);
}

// Constant full excitation on an isometric muscle: after integration the
// tendon force is the isometric force the curves predict at that length,
// f_SE = (f_AL + f_PE) cos(phi), and activation is 1.
TEST(MuscleSystem, IsometricMuscleReachesThePredictedForce) {
  const auto model = makeSlider(true);
  model->setControlFunction([](int actuator, double) { return actuator == 0 ? 1.0 : 0.0; });
  SimTK::State s = model->getDefaultState();
  model->equilibrateMuscles(s);
  SimTK::RungeKuttaMersonIntegrator integ(model->getSystem());
  integ.setAccuracy(1e-8);
  SimTK::TimeStepper ts(model->getSystem(), integ);
  ts.initialize(s);
  ts.stepTo(1.0);
  const SimTK::State& end = integ.getState();
  EXPECT_NEAR(model->getActivation(end, 0), 1.0, 1e-6);
  Thelen2003Muscle::Dynamics dyn;
  model->calcMuscleDynamics(end, 0, dyn);
  EXPECT_NEAR(dyn.fiberVelocity, 0.0, 1e-6);
  const double predicted =
      (dyn.activeForceLengthMultiplier + dyn.passiveForceMultiplier) * dyn.cosPennationAngle * 1000;
  EXPECT_NEAR(dyn.tendonForce, predicted, 1e-3);
  EXPECT_GT(dyn.tendonForce, 300);
  // The same force predicted from the curves alone, independently of the
  // muscle model's code path: bisection on the fiber length l for
  // f_SE(l_T / l_Ts - 1) = (f_AL(l / l_o) + f_PE(l / l_o)) cos(phi), with
  // the constant-thickness pennation sin(phi) = l_o sin(phi_o) / l and the
  // tendon l_T = L - l cos(phi), L = 0.3 m (the block's x).
  const MuscleDescription& md = model->getDescription().muscles[0];
  const ThelenParameters& tp = md.thelen;
  const ThelenTendonCurve tendon = makeThelenTendonCurve(tp.fmaxTendonStrain);
  const double L = 0.3, lo = md.optimalFiberLength, h = lo * std::sin(md.pennationAngleAtOptimal);
  auto cosPhi = [&](double l) { return std::sqrt(1 - (h / l) * (h / l)); };
  auto residual = [&](double l) {
    const double tendonForce =
        calcThelenTendonForce((L - l * cosPhi(l)) / md.tendonSlackLength - 1, tendon);
    const double fiberForce =
        calcThelenActiveForceLength(l / lo, tp.kShapeActive) +
        calcThelenPassiveForceLength(l / lo, tp.fmaxMuscleStrain, tp.kShapePassive);
    return tendonForce - fiberForce * cosPhi(l);
  };
  const double slack = L - md.tendonSlackLength;
  double shortest = h * 1.0001, longest = std::sqrt(slack * slack + h * h);  // slack tendon
  ASSERT_GT(residual(shortest), 0);
  ASSERT_LT(residual(longest), 0);
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (shortest + longest);
    (residual(mid) > 0 ? shortest : longest) = mid;
  }
  const double l = 0.5 * (shortest + longest);
  const double fromCurves =
      calcThelenTendonForce((L - l * cosPhi(l)) / md.tendonSlackLength - 1, tendon) *
      md.maxIsometricForce;
  std::printf("Slider isometric force: integrated %.6f N, predicted by the curves %.6f N\n",
              dyn.tendonForce, fromCurves);
  EXPECT_NEAR(dyn.tendonForce, fromCurves, 1e-3);  // 1e-6 of F_max: accuracy 1e-8 over 1 s
  EXPECT_NEAR(model->getFiberLength(end, 0), l, 1e-7);
  // The slider stayed locked.
  EXPECT_NEAR(getCoordinateValue(*model, end, 0), 0.3, 1e-9);
}

// The tension pulls the block toward the origin and the actuator pushes it:
// at the initial state x'' = (-T + control * 50) / 10.
TEST(MuscleSystem, ForcesActOnTheBodies) {
  const auto model = makeSlider(false);
  model->setControlFunction([](int actuator, double) { return actuator == 1 ? 2.0 : 0.5; });
  SimTK::State s = model->getDefaultState();
  model->equilibrateMuscles(s);
  model->getSystem().realize(s, SimTK::Stage::Acceleration);
  Thelen2003Muscle::Dynamics dyn;
  model->calcMuscleDynamics(s, 0, dyn);
  const double xdd = s.getUDot()[model->getCoordinateUIndex(0)];
  EXPECT_NEAR(xdd, (-dyn.tendonForce + 2.0 * 50) / 10, 1e-9);
  EXPECT_GT(dyn.tendonForce, 1);
  // Disabling the muscle removes its force and freezes its states.
  model->setForceEnabled(s, "pull", false);
  model->getSystem().realize(s, SimTK::Stage::Acceleration);
  EXPECT_NEAR(s.getUDot()[model->getCoordinateUIndex(0)], 2.0 * 50 / 10, 1e-12);
  EXPECT_EQ(s.getZDot()[0], 0.0);
  EXPECT_EQ(s.getZDot()[1], 0.0);
}

// leg39's muscles equilibrate at the default pose, and each muscle's fiber
// and tendon forces then agree.
TEST(MuscleSystem, Leg39MusclesEquilibrate) {
  OsimReadOptions o;
  o.findMeshes = false;
  o.logWarnings = false;
  const auto model = loadModel(test::getSourcePath("models/leg39/leg39.osim"), o);
  ASSERT_EQ(model->getNumActuators(), 9);
  SimTK::State s = model->getDefaultState();
  setCoordinateValue(*model, s, model->getDescription().findCoordinate("knee_angle_r"), -0.9);
  model->equilibrateMuscles(s);
  for (int mu = 0; mu < model->getNumMuscles(); ++mu) {
    Thelen2003Muscle::Dynamics dyn;
    model->calcMuscleDynamics(s, mu, dyn);
    EXPECT_NEAR(dyn.fiberForceAlongTendon, dyn.tendonForce,
                1e-6 * model->getDescription().muscles[mu].maxIsometricForce)
        << model->getDescription().muscles[mu].name;
  }
}

}  // namespace
}  // namespace kinesim
