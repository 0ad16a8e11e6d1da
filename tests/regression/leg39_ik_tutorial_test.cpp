// The tutorial's questions, answered from the files the tool writes (the
// command path, as a user runs it):
// - the subject's peak knee flexion in swing, when it occurs, and the RMS
//   marker error at that frame;
// - the weights exercise: with the toe tip's weight lowered from 100 to 1,
//   the RMS marker error at that frame changes.
// Our answers differ from OpenSim's by one frame: OpenSim stopped 0.93 degree
// short of its own objective's minimum at t = 0.1 s (leg39_ik_test.cpp shows
// why), so the converged peak is there. Both are printed.
#include <gtest/gtest.h>

#include <cmath>

#include "core/io/storage.h"
#include "support/test_paths.h"
#include "tools/ik/ik_command.h"
#include "tools/ik/ik_settings.h"
#include "tools/ik/ik_test_support.h"

namespace kinesim {
namespace {

struct Answer {
  int frame = 0;
  double time = 0, kneeDegrees = 0, rms = 0;
};

// Reads the motion and the marker errors the tool wrote.
Answer readAnswer(const std::string& motionPath, const std::string& errorsPath) {
  const Table motion = readStorage(motionPath);
  const Table errors = readStorage(errorsPath);
  EXPECT_TRUE(motion.isInDegrees());
  const int knee = motion.findColumnIndex("knee_angle_r");
  Answer a;
  for (int row = 0; row < motion.getNumRows(); ++row)
    if (motion.getValue(row, knee) < motion.getValue(a.frame, knee)) a.frame = row;
  a.time = motion.getTime(a.frame);
  a.kneeDegrees = motion.getValue(a.frame, knee);
  EXPECT_NEAR(errors.getTime(a.frame), a.time, 1e-12);
  a.rms = errors.getValue(a.frame, errors.findColumnIndex("marker_error_RMS"));
  return a;
}

double rmsAt(const std::string& errorsPath, int frame) {
  const Table errors = readStorage(errorsPath);
  return errors.getValue(frame, errors.findColumnIndex("marker_error_RMS"));
}

TEST(Leg39IKTutorial, PeakKneeFlexionAndTheToeWeightExercise) {
  const std::string dir = test::copyReferenceCase("leg39_ik", "leg39_ik_tutorial");
  ASSERT_EQ(runInverseKinematicsFromSetup(dir + "/leg39_swing_IK_Setup.xml"), 0);
  const Answer ours =
      readAnswer(dir + "/leg39_swing_ik.sto", dir + "/leg39_IKTool_ik_marker_errors.sto");
  const std::string os = test::getSharedPath("reference/leg39_ik/opensim_results/");
  const Answer opensim =
      readAnswer(os + "leg39_swing_ik.sto", os + "leg39_IKTool_ik_marker_errors.sto");

  std::printf("Peak knee flexion in swing: %.4f deg at t = %.4f s, RMS marker error there %.6f m\n",
              ours.kneeDegrees, ours.time, ours.rms);
  std::printf("  (OpenSim: %.4f deg at t = %.4f s, RMS %.6f m)\n", opensim.kneeDegrees,
              opensim.time, opensim.rms);
  EXPECT_NEAR(opensim.kneeDegrees, -58.2758, 1e-4);
  EXPECT_NEAR(opensim.time, 0.0833, 1e-4);
  EXPECT_NEAR(opensim.rms, 0.027121, 1e-6);
  EXPECT_NEAR(ours.kneeDegrees, -58.598, 0.005);
  EXPECT_NEAR(ours.time, 0.1, 1e-8);
  EXPECT_NEAR(ours.rms, 0.024427, 1e-5);
  // Within a frame and a third of a degree of OpenSim's answer; at OpenSim's
  // frame our RMS is within 1 % of OpenSim's.
  EXPECT_LE(std::fabs(ours.time - opensim.time), 1.0 / 60 + 1e-6);
  EXPECT_LT(std::fabs(ours.kneeDegrees - opensim.kneeDegrees), 0.35);
  const double oursAtOpenSimsFrame =
      rmsAt(dir + "/leg39_IKTool_ik_marker_errors.sto", opensim.frame);
  EXPECT_NEAR(oursAtOpenSimsFrame, opensim.rms, 0.01 * opensim.rms);

  // The weights exercise: R.Toe.Tip from 100 to 1, saved as a new setup.
  InverseKinematicsSettings settings =
      readInverseKinematicsSettings(dir + "/leg39_swing_IK_Setup.xml");
  settings.updTask(IKTaskType::Marker, "R.Toe.Tip")->weight = 1;
  settings.name = "leg39_IKTool_toe1";
  settings.outputMotionFile = "leg39_swing_toe1_ik.sto";
  writeInverseKinematicsSettings(dir + "/leg39_swing_toe1_IK_Setup.xml", settings);
  ASSERT_EQ(runInverseKinematicsFromSetup(dir + "/leg39_swing_toe1_IK_Setup.xml"), 0);
  const double rms100 = ours.rms;
  const double rms1 = rmsAt(dir + "/leg39_IKTool_toe1_ik_marker_errors.sto", ours.frame);
  std::printf("Toe tip weight 100: RMS %.6f m at t = %.4f s; weight 1: RMS %.6f m\n", rms100,
              ours.time, rms1);
  EXPECT_GT(std::fabs(rms1 - rms100), 1e-4);
  // With the toe no longer dominating, the fit spreads over the other
  // markers: the unweighted RMS falls.
  EXPECT_LT(rms1, rms100);
}

}  // namespace
}  // namespace kinesim
