// Inverse dynamics with known answers on a one-link pendulum
// (tests/data/id/pendulum.osim): a 2 kg arm on a pin, mass center 0.5 m out,
// 0.53 kg m^2 about the pin. At angle q from horizontal, holding it takes
//   tau = I q'' + m g L cos q
// and external loads subtract their moments about the pin.
#include <gtest/gtest.h>

#include <cmath>

#include "core/io/storage.h"
#include "id_test_util.h"
#include "support/test_paths.h"
#include "tools/id/inverse_dynamics.h"

namespace kinesim {
namespace {

using test::kGravity;
using test::kPendulumComDistance;
using test::kPendulumInertiaAboutPin;
using test::kPendulumMass;

TEST(IdPendulum, StaticPoseNeedsTheGravityMoment) {
  const auto model = test::loadPendulum();
  const double q0 = 30 * M_PI / 180;
  const Table motion = test::makeSwingMotion([&](double) { return q0; }, 0, 0.1, 11, true);
  InverseDynamicsSettings s = test::makePendulumSettings(".");
  const InverseDynamicsResults r = run(s, *model, motion);
  ASSERT_EQ(r.generalizedForces.getLabels(), std::vector<std::string>{"swing_moment"});
  ASSERT_EQ(r.generalizedForces.getNumRows(), 11);
  const double expected = kPendulumMass * kGravity * kPendulumComDistance * std::cos(q0);
  for (int row = 0; row < 11; ++row)
    EXPECT_NEAR(r.generalizedForces.getValue(row, 0), expected, 1e-9) << row;
  EXPECT_EQ(r.generalizedForces.getName(), "Inverse Dynamics Generalized Forces");
  EXPECT_FALSE(r.generalizedForces.isInDegrees());
}

TEST(IdPendulum, StaticPoseHoldingKnownExternalLoads) {
  // The loads of pendulum_loads.xml at 30 deg: "push" (0, 10 + 4t, 0) N at 1 m
  // along the arm and a 2 N m torque, both in ground; "tip" 5 N perpendicular
  // to the arm at 1 m, given in the arm's frame.
  const auto model = test::loadPendulum();
  const double q0 = 30 * M_PI / 180;
  const Table motion = test::makeSwingMotion([&](double) { return q0; }, 0, 0.1, 11, true);
  InverseDynamicsSettings s = test::makePendulumSettings(".");
  s.externalLoadsFile = test::getIdDataPath("pendulum_loads.xml");
  test::LogCapture log;
  const InverseDynamicsResults r = run(s, *model, motion);
  EXPECT_TRUE(log.contains("External loads: 2 force(s)")) << log.getText();
  double worst = 0;
  for (int row = 0; row < r.generalizedForces.getNumRows(); ++row) {
    const double t = r.generalizedForces.getTime(row);
    const double push = (10 + 4 * t) * 1.0 * std::cos(q0);
    const double expected =
        kPendulumMass * kGravity * kPendulumComDistance * std::cos(q0) - push - 2 - 5;
    const double got = r.generalizedForces.getValue(row, 0);
    worst = std::max(worst, std::fabs(got - expected));
    EXPECT_NEAR(got, expected, 1e-8) << "t = " << t;
  }
  std::printf("pendulum holding known loads: largest error %.3g N m\n", worst);
}

TEST(IdPendulum, SwingingMatchesTheEquationOfMotion) {
  // q = 0.8 sin(2 pi 0.5 t), sampled at 200 Hz; the quintic spline's
  // derivatives carry the accelerations.
  const auto model = test::loadPendulum();
  const double a = 0.8, w = 2 * M_PI * 0.5;
  auto q = [&](double t) { return a * std::sin(w * t); };
  const Table motion = test::makeSwingMotion(q, 0, 0.005, 401, false);
  InverseDynamicsSettings s = test::makePendulumSettings(".");
  s.timeRange = {0.5, 1.5};  // away from the spline's natural ends
  const InverseDynamicsResults r = run(s, *model, motion);
  ASSERT_EQ(r.generalizedForces.getNumRows(), 201);
  double worst = 0;
  for (int row = 0; row < r.generalizedForces.getNumRows(); ++row) {
    const double t = r.generalizedForces.getTime(row);
    const double qddot = -a * w * w * std::sin(w * t);
    const double expected = kPendulumInertiaAboutPin * qddot +
                            kPendulumMass * kGravity * kPendulumComDistance * std::cos(q(t));
    worst = std::max(worst, std::fabs(r.generalizedForces.getValue(row, 0) - expected));
  }
  EXPECT_LT(worst, 1e-6);
  std::printf("swinging pendulum: largest error %.3g N m (peak about 11 N m)\n", worst);
}

TEST(IdPendulum, MissingCoordinateStaysAtItsDefault) {
  // A motion without a "swing" column: the arm stays at its default 0.1 rad.
  const auto model = test::loadPendulum();
  const Table motion = test::makeSwingMotion([](double) { return 0.0; }, 0, 0.1, 8, false, "other");
  InverseDynamicsSettings s = test::makePendulumSettings(".");
  test::LogCapture log;
  const InverseDynamicsResults r = run(s, *model, motion);
  EXPECT_TRUE(log.contains("no column for coordinate 'swing'")) << log.getText();
  EXPECT_TRUE(log.contains("column 'other' is not a coordinate")) << log.getText();
  EXPECT_NEAR(r.generalizedForces.getValue(0, 0),
              kPendulumMass * kGravity * kPendulumComDistance * std::cos(0.1), 1e-12);
}

TEST(IdPendulum, BodyForcesAtTheShoulderBalanceTheMoment) {
  // A pin passes only its moment: the equivalent spatial force at the joint
  // is that moment about z, with no force.
  const auto model = test::loadPendulum();
  const double q0 = 0.3;
  const Table motion = test::makeSwingMotion([&](double) { return q0; }, 0, 0.1, 8, false);
  InverseDynamicsSettings s = test::makePendulumSettings(".");
  s.jointsToReportBodyForces = {"All"};
  const InverseDynamicsResults r = run(s, *model, motion);
  const std::vector<std::string> labels = {"shoulder_arm_FX", "shoulder_arm_FY", "shoulder_arm_FZ",
                                           "shoulder_arm_MX", "shoulder_arm_MY", "shoulder_arm_MZ"};
  ASSERT_EQ(r.bodyForces.getLabels(), labels);
  const double tau = r.generalizedForces.getValue(0, 0);
  for (int k = 0; k < 5; ++k) EXPECT_NEAR(r.bodyForces.getValue(0, k), 0, 1e-12) << k;
  EXPECT_NEAR(r.bodyForces.getValue(0, 5), tau, 1e-12);
}

TEST(IdPendulum, CancelStopsTheRun) {
  const auto model = test::loadPendulum();
  const Table motion = test::makeSwingMotion([](double) { return 0.2; }, 0, 0.1, 20, false);
  InverseDynamicsSettings s = test::makePendulumSettings(".");
  int calls = 0;
  auto progress = [&](double, const std::string&) { return ++calls < 5; };
  EXPECT_THROW(run(s, *model, motion, progress), Cancelled);
  EXPECT_EQ(calls, 5);
}

}  // namespace
}  // namespace kinesim
