#include "tools/id/id_settings.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "support/test_paths.h"

namespace kinesim {
namespace {

TEST(IdSettings, ReadsOpenSimsSetup) {
  const std::string path = test::getSharedPath("reference/leg39_id/leg39_ID_lp6_Setup.xml");
  const InverseDynamicsSettings s = readInverseDynamicsSettings(path);
  EXPECT_EQ(s.name, "leg39_ID_lp6");
  EXPECT_EQ(s.resultsDirectory, ".");
  EXPECT_EQ(s.modelFile, "leg39.osim");
  EXPECT_EQ(s.coordinatesFile, "leg39_swing_ik.sto");
  EXPECT_EQ(s.externalLoadsFile, "");
  EXPECT_EQ(s.lowpassCutoffFrequency, 6);
  EXPECT_EQ(s.timeRange[0], -0.0333333);
  EXPECT_EQ(s.timeRange[1], 0.4166667);
  EXPECT_EQ(s.forcesToExclude, std::vector<std::string>{"Muscles"});
  EXPECT_EQ(s.outputGenForceFile, "leg39_ID_lp6.sto");
  // Defaults for what the file leaves out.
  EXPECT_TRUE(s.jointsToReportBodyForces.empty());
  EXPECT_EQ(s.outputBodyForcesFile, "body_forces_at_joints.sto");
  // Paths resolve against the setup's folder.
  EXPECT_EQ(s.resolvePath(s.modelFile), test::getSharedPath("reference/leg39_id/leg39.osim"));
  EXPECT_EQ(s.getGenForceOutputPath(), test::getSharedPath("reference/leg39_id/leg39_ID_lp6.sto"));
}

TEST(IdSettings, DefaultsAreOpenSims) {
  const InverseDynamicsSettings s = parseInverseDynamicsSettings(
      "<OpenSimDocument Version=\"40000\"><InverseDynamicsTool name=\"x\"/></OpenSimDocument>",
      "/tmp/setup.xml");
  EXPECT_EQ(s.lowpassCutoffFrequency, -1);
  EXPECT_TRUE(std::isinf(s.timeRange[0]) && s.timeRange[0] < 0);
  EXPECT_TRUE(std::isinf(s.timeRange[1]) && s.timeRange[1] > 0);
  EXPECT_EQ(s.outputGenForceFile, "inverse_dynamics.sto");
  EXPECT_EQ(s.resultsDirectory, "./");
  EXPECT_EQ(s.getGenForceOutputPath(), "/tmp/inverse_dynamics.sto");
}

TEST(IdSettings, OutputNameWithoutExtensionGetsSto) {
  InverseDynamicsSettings s;
  s.setupPath = "/data/run/setup.xml";
  s.resultsDirectory = "Results";
  s.outputGenForceFile = "run1_id";
  s.outputBodyForcesFile = "bodies.mot";
  EXPECT_EQ(s.getGenForceOutputPath(), "/data/run/Results/run1_id.sto");
  EXPECT_EQ(s.getBodyForcesOutputPath(), "/data/run/Results/bodies.mot");
}

TEST(IdSettings, SaveAndReadBackGivesTheSameSettings) {
  InverseDynamicsSettings s;
  s.name = "run1";
  s.modelFile = "model dir/model.osim";
  s.coordinatesFile = "ik.mot";
  s.externalLoadsFile = "grf.xml";
  s.resultsDirectory = "Results";
  s.outputGenForceFile = "run1_id.sto";
  s.outputBodyForcesFile = "run1_bodies.sto";
  s.lowpassCutoffFrequency = 6.5;
  s.timeRange = {0.1, 1.0 / 3};
  s.forcesToExclude = {"Muscles", "my_group", "spring1"};
  s.jointsToReportBodyForces = {"hip_r", "knee_r"};
  const std::string dir = test::makeOutputDir("id_settings_round_trip");
  writeInverseDynamicsSettings(dir + "/setup.xml", s);
  const InverseDynamicsSettings back = readInverseDynamicsSettings(dir + "/setup.xml");
  EXPECT_EQ(back, s);
  EXPECT_EQ(back.setupPath, dir + "/setup.xml");
  // Defaults (infinite range, no lists) survive too.
  const InverseDynamicsSettings defaults;
  writeInverseDynamicsSettings(dir + "/defaults.xml", defaults);
  EXPECT_EQ(readInverseDynamicsSettings(dir + "/defaults.xml"), defaults);
  // And so does a file OpenSim wrote.
  const InverseDynamicsSettings reference = readInverseDynamicsSettings(
      test::getSharedPath("reference/leg39_id/leg39_ID_nofilter_Setup.xml"));
  writeInverseDynamicsSettings(dir + "/nofilter.xml", reference);
  EXPECT_EQ(readInverseDynamicsSettings(dir + "/nofilter.xml"), reference);
}

std::string errorOf(const std::string& body) {
  try {
    parseInverseDynamicsSettings(
        "<OpenSimDocument Version=\"40000\">\n<InverseDynamicsTool name=\"x\">\n" + body +
            "\n</InverseDynamicsTool></OpenSimDocument>",
        "bad.xml");
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(IdSettings, ErrorsNameTheFileLineAndElement) {
  const std::string range = errorOf("<time_range>1</time_range>");
  EXPECT_NE(range.find("bad.xml:3"), std::string::npos) << range;
  EXPECT_NE(range.find("two times"), std::string::npos) << range;
  EXPECT_NE(errorOf("<time_range>2 1</time_range>").find("no later than"), std::string::npos);
  EXPECT_NE(errorOf("<lowpass_cutoff_frequency_for_coordinates>six"
                    "</lowpass_cutoff_frequency_for_coordinates>")
                .find("not a number"),
            std::string::npos);
  std::string other;
  try {
    parseInverseDynamicsSettings("<OpenSimDocument><ForwardTool/></OpenSimDocument>", "fd.xml");
  } catch (const Error& e) {
    other = e.what();
  }
  EXPECT_NE(other.find("not an inverse dynamics setup"), std::string::npos) << other;
}

TEST(IdSettings, UnknownElementsAreReported) {
  test::LogCapture log;
  parseInverseDynamicsSettings(
      "<OpenSimDocument><InverseDynamicsTool><coordinates_in_degrees>true"
      "</coordinates_in_degrees><solve_faster>1</solve_faster></InverseDynamicsTool>"
      "</OpenSimDocument>",
      "x.xml");
  EXPECT_TRUE(log.contains("<solve_faster>")) << log.getText();
  EXPECT_FALSE(log.contains("coordinates_in_degrees")) << log.getText();
}

}  // namespace
}  // namespace kinesim
