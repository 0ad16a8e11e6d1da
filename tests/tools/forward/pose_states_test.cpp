// Initial states from a pose or from a time of a motion (the FD dialog's
// "current pose" and "loaded motion at" choices): the table holds the pose's
// values and speeds, a motion's speeds are its central differences, and a
// run from such a table starts where a run from the same row in a file does.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "core/io/storage.h"
#include "forward_test_util.h"
#include "tools/forward/forward_dynamics.h"
#include "tools/forward/initial_state.h"
#include "tools/forward/pose_states.h"
#include "tools/forward/state_layout.h"

namespace kinesim {
namespace {

const std::string kHip = "/jointset/hip_r/hip_angle_r/value";
const std::string kKnee = "/jointset/knee_r/knee_angle_r/value";
const std::string kKneeSpeed = "/jointset/knee_r/knee_angle_r/speed";

TEST(PoseStates, APoseGivesItsValuesAndSpeedsInRadians) {
  const auto model = test::loadLockedLeg39();
  SimTK::State s = model->getDefaultState();
  const int knee = model->getDescription().findCoordinate("knee_angle_r");
  ASSERT_GE(knee, 0);
  s.updQ()[model->getCoordinateQIndex(knee)] = -0.7;
  s.updU()[model->getCoordinateUIndex(knee)] = 1.5;
  const Table t = makeStatesTableFromPose(*model, s, 0.125);
  ASSERT_EQ(t.getNumRows(), 1);
  EXPECT_EQ(t.getTime(0), 0.125);
  EXPECT_FALSE(t.isInDegrees());
  EXPECT_EQ(t.getNumColumns(), 2 * model->getNumCoordinates());  // no muscle columns
  EXPECT_EQ(t.getValue(0, t.findColumnIndex(kKnee)), -0.7);
  EXPECT_EQ(t.getValue(0, t.findColumnIndex(kKneeSpeed)), 1.5);

  // makeInitialState reads it as it reads a file row.
  const StateLayout layout(*model);
  const InitialState init = makeInitialState(*model, layout, &t, "the current pose", 0.125, false);
  EXPECT_EQ(init.time, 0.125);
  EXPECT_EQ(layout.getValues(init.state)[layout.findPath(kKnee)], -0.7);
  EXPECT_EQ(layout.getValues(init.state)[layout.findPath(kKneeSpeed)], 1.5);
}

// A motion in degrees whose knee is a quadratic of time: the central
// difference of its rows is the exact derivative inside, one-sided at the ends.
Table makeQuadraticKneeMotion() {
  Table m({"hip_angle_r", "knee_angle_r"});
  m.setName("quadratic");
  m.setInDegrees(true);
  for (int i = 0; i <= 10; ++i) {
    const double t = 0.1 + 0.01 * i;
    m.appendRow(t, {10.0, -20.0 - 300.0 * (t - 0.1) + 1000.0 * (t - 0.1) * (t - 0.1)});
  }
  return m;
}

TEST(PoseStates, AMotionGivesItsPoseAndCentralDifferenceSpeeds) {
  const auto model = test::loadLockedLeg39();
  const Table motion = makeQuadraticKneeMotion();
  const double deg = SimTK::Pi / 180;
  // At a row inside: value exact, speed = -300 + 2000 (t - 0.1) deg/s.
  Table t = makeStatesTableFromMotion(*model, motion, "quadratic.mot", 0.15);
  EXPECT_EQ(t.getTime(0), 0.15);
  EXPECT_NEAR(t.getValue(0, t.findColumnIndex(kKnee)), (-20 - 15 + 2.5) * deg, 1e-12);
  EXPECT_NEAR(t.getValue(0, t.findColumnIndex(kKneeSpeed)), (-300 + 100) * deg, 1e-9);
  EXPECT_NEAR(t.getValue(0, t.findColumnIndex(kHip)), 10 * deg, 1e-12);
  EXPECT_NEAR(t.getValue(0, t.findColumnIndex("/jointset/hip_r/hip_angle_r/speed")), 0, 1e-9);
  // At the first row the difference is one-sided: (q(0.11) - q(0.1)) / 0.01.
  t = makeStatesTableFromMotion(*model, motion, "quadratic.mot", 0.1);
  EXPECT_NEAR(t.getValue(0, t.findColumnIndex(kKneeSpeed)), (-3 + 0.1) / 0.01 * deg, 1e-9);
  // A time outside the motion is held at its end.
  t = makeStatesTableFromMotion(*model, motion, "quadratic.mot", 5.0);
  EXPECT_EQ(t.getTime(0), 0.2);
  EXPECT_NEAR(t.getValue(0, t.findColumnIndex(kKnee)), (-20 - 30 + 10) * deg, 1e-12);
}

std::string getMessage(const Model& model, const Table& motion, const std::string& name) {
  try {
    makeStatesTableFromMotion(model, motion, name, 0);
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(PoseStates, AMotionOfAnotherModelIsRefusedWithItsName) {
  const auto model = test::loadLockedLeg39();
  Table other({"elbow_flexion"});
  other.appendRow(0, {1.0});
  EXPECT_NE(getMessage(*model, other, "arm.mot")
                .find("arm.mot: the motion drives none of the model's coordinates"),
            std::string::npos);
  EXPECT_NE(
      getMessage(*model, Table({"knee_angle_r"}), "e.mot").find("e.mot: the motion has no rows"),
      std::string::npos);
}

// A run given the table in memory starts and continues exactly as a run
// whose states file holds the same row.
TEST(PoseStates, ARunFromATableInMemoryEqualsARunFromTheSameFile) {
  const std::string dir = test::makeOutputDir("pose_states_run");
  const auto model = test::loadLockedLeg39();
  // A pose that satisfies the couplers (as the viewer's always does): the
  // state of a one-row motion.
  Table motion({"hip_angle_r", "knee_angle_r"});
  motion.appendRow(0.0, {0.4, -0.9});
  const Table pose = makeStatesTableFromMotion(*model, motion, "pose.mot", 0.0);
  StorageWriteOptions exact;
  exact.precision = 20;  // the file holds the same doubles as the table
  writeStorage(dir + "/pose.sto", pose, exact);

  ForwardSettings file;
  file.modelFile = test::getReferencePath("leg39_fd_locked_zero", "leg39_locked_pelvis.osim");
  file.finalTime = 0.05;
  file.resultsDirectory = dir;
  file.statesFile = dir + "/pose.sto";
  ForwardSettings memory = file;
  memory.statesFile = "does-not-exist.sto";  // not read when a table is given
  memory.initialStates = std::make_shared<const Table>(pose);
  memory.initialStatesSource = "the current pose";
  test::LogCapture log;
  const ForwardResults a = run(file);
  const ForwardResults b = run(memory);
  EXPECT_TRUE(log.contains("Starting from the current pose.")) << log.getText();
  EXPECT_EQ(formatStorage(a.states), formatStorage(b.states));
  EXPECT_NEAR(b.states.getValue(0, b.states.findColumnIndex(kKnee)), -0.9, 1e-9);
  EXPECT_NEAR(b.states.getValue(0, b.states.findColumnIndex(kHip)), 0.4, 1e-9);
}

}  // namespace
}  // namespace kinesim
