// The tool end to end on the short trial: run(settings) and the kinesim-cmd
// entry write OpenSim's files (headers byte for byte), log one line per
// frame in OpenSim's exact form and the summary, and fail clearly on
// missing inputs. Also the message formatting on OpenSim's own numbers.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "core/error.h"
#include "core/io/storage.h"
#include "support/test_paths.h"
#include "tools/ik/ik_command.h"
#include "tools/ik/ik_report.h"
#include "tools/ik/ik_results.h"
#include "tools/ik/ik_settings.h"
#include "tools/ik/ik_solver.h"
#include "tools/ik/ik_test_support.h"
#include "tools/ik/ik_tool.h"

namespace kinesim {
namespace {

// Everything up to and including the column labels line.
std::string headerOf(const std::string& text) {
  const size_t end = text.find("endheader\n");
  const size_t labelsEnd = text.find('\n', end + 10);
  return text.substr(0, labelsEnd + 1);
}

std::vector<std::string> linesOf(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream ss(text);
  for (std::string line; std::getline(ss, line);) out.push_back(line);
  return out;
}

TEST(IKReport, FrameLinesAreOpenSimsForOpenSimsNumbers) {
  // Rebuild each of OpenSim's 28 console lines from the numbers it printed.
  const std::regex line(
      R"(\[info\] (Frame (\d+) \(t = ([^)]+)\):\t total squared error = (\S+), marker error: RMS = (\S+), max = (\S+) \((\S+)\)))");
  int matched = 0;
  for (const std::string& l : linesOf(
           test::readFile(test::getSharedPath("reference/leg39_ik/opensim_results/console.log")))) {
    std::smatch m;
    if (!std::regex_match(l, m, line)) continue;
    IKFrame f;
    f.row = std::stoi(m[2]);
    f.time = std::stod(m[3]);
    f.totalSquaredError = std::stod(m[4]);
    f.rmsError = std::stod(m[5]);
    f.maxError = std::stod(m[6]);
    f.worstMarker = 1;
    EXPECT_EQ(formatIKFrameLine(f, {"R.Toe.Tip", m[7]}), m[1].str());
    ++matched;
  }
  EXPECT_EQ(matched, 28);
  IKFrame none;
  EXPECT_NE(formatIKFrameLine(none, {}).find("(none)"), std::string::npos);
}

TEST(IKReport, ElapsedTimeReadsAsOpenSimsStopwatch) {
  EXPECT_EQ(formatElapsedTime(246'400'000), "246 millisecond(s)");
  EXPECT_EQ(formatElapsedTime(2'900'000), "2 millisecond(s)");
  EXPECT_EQ(formatElapsedTime(999'999), "999 microsecond(s)");
  EXPECT_EQ(formatElapsedTime(420), "420 nanosecond(s)");
  EXPECT_EQ(formatElapsedTime(1'600'000'000), "2 second(s)");
  EXPECT_EQ(formatElapsedTime(65'000'000'000), "65 second(s) (1 minute(s), 5 second(s))");
  EXPECT_EQ(formatElapsedTime(3'725'000'000'000),
            "3725 second(s) (1 hour(s), 2 minute(s), 5 second(s))");
  EXPECT_EQ(formatIKSummaryLine(28, 246'000'000),
            "InverseKinematicsTool completed 28 frames in 246 millisecond(s).");
}

TEST(IKTool, WritesOpenSimsFilesAndMessages) {
  const std::string dir = test::copyReferenceCase("leg39_ik_short", "ik_tool_short");
  InverseKinematicsSettings settings =
      readInverseKinematicsSettings(dir + "/leg39_swing_short_IK_Setup.xml");
  settings.reportMarkerLocations = true;
  test::LogCapture log;
  const InverseKinematicsResults results = run(settings);
  writeInverseKinematicsResults(settings, results);

  // Messages: the start, one line per frame, the summary (warnings, e.g.
  // about the model's toes_r inertia, aside).
  std::vector<std::string> messages;
  for (const std::string& m : log.getMessages())
    if (m.rfind("[info] ", 0) == 0) messages.push_back(m);
  ASSERT_EQ(messages.size(), 16u) << log.getText();
  EXPECT_EQ(messages[0], "[info] Running tool leg39_IKTool.");
  const std::regex frame(
      R"(\[info\] Frame (\d+) \(t = -?[0-9.e-]+\):\t total squared error = [0-9.e-]+, marker error: RMS = [0-9.e-]+, max = [0-9.e-]+ \(R\.Heel\))");
  for (int i = 0; i < 14; ++i) {
    std::smatch m;
    ASSERT_TRUE(std::regex_match(messages[1 + i], m, frame)) << messages[1 + i];
    EXPECT_EQ(std::stoi(m[1]), i);
  }
  EXPECT_EQ(messages[1].substr(0, 30), "[info] Frame 0 (t = -0.0333333");
  EXPECT_TRUE(std::regex_match(
      messages[15],
      std::regex(
          R"(\[info\] InverseKinematicsTool completed 14 frames in \d+ (milli|micro)second\(s\)\.)")))
      << messages[15];

  // Files: OpenSim's names, headers byte for byte.
  const std::string os = test::getSharedPath("reference/leg39_ik_short/opensim_results/");
  const std::string motion = test::readFile(dir + "/leg39_swing_short_ik.sto");
  EXPECT_EQ(headerOf(motion), headerOf(test::readFile(os + "leg39_swing_short_ik.sto")));
  const std::string errors = test::readFile(dir + "/leg39_IKTool_ik_marker_errors.sto");
  EXPECT_EQ(headerOf(errors), headerOf(test::readFile(os + "leg39_IKTool_ik_marker_errors.sto")));
  const Table locations = readStorage(dir + "/leg39_IKTool_ik_model_marker_locations.sto");
  EXPECT_EQ(locations.getName(), "Model Marker Locations from IK");
  EXPECT_EQ(locations.getNumColumns(), 27);
  EXPECT_EQ(locations.getLabels()[0], "R.Thigh.Upper_tx");
  EXPECT_EQ(locations.getNumRows(), 14);
  // Every coordinate, rotational ones in degrees: the knee is flexed tens of
  // degrees, pelvis_ty about -1.13 m.
  const Table q = readStorage(dir + "/leg39_swing_short_ik.sto");
  EXPECT_LT(q.getValue(7, q.findColumnIndex("knee_angle_r")), -50);
  EXPECT_NEAR(q.getValue(7, q.findColumnIndex("pelvis_ty")), -1.12, 0.02);
  // The tables returned are the ones written.
  EXPECT_EQ(formatStorage(results.coordinates), motion);
}

TEST(IKTool, CommandRunsASetupFile) {
  const std::string dir = test::copyReferenceCase("leg39_ik_short", "ik_tool_command");
  test::LogCapture log;
  EXPECT_EQ(runInverseKinematicsFromSetup(dir + "/leg39_swing_short_IK_Setup.xml"), 0);
  EXPECT_TRUE(std::filesystem::exists(dir + "/leg39_swing_short_ik.sto"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/leg39_IKTool_ik_marker_errors.sto"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/leg39_IKTool_ik_model_marker_locations.sto"));
  EXPECT_TRUE(log.contains("Frame 13 (t = 0.183333333)")) << log.getText();
}

TEST(IKTool, WithoutReportErrorsNoErrorFileNorFrameLines) {
  const std::string dir = test::copyReferenceCase("leg39_ik_short", "ik_tool_quiet");
  InverseKinematicsSettings s =
      readInverseKinematicsSettings(dir + "/leg39_swing_short_IK_Setup.xml");
  s.reportErrors = false;
  s.resultsDirectory = "results";
  test::LogCapture log;
  writeInverseKinematicsResults(s, run(s));
  EXPECT_FALSE(log.contains("Frame 0"));
  EXPECT_TRUE(log.contains("completed 14 frames"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/results/leg39_IKTool_ik_marker_errors.sto"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/leg39_swing_short_ik.sto"));
}

TEST(IKTool, MissingInputsGiveClearErrors) {
  const std::string dir = test::copyReferenceCase("leg39_ik_short", "ik_tool_missing");
  const std::string setup = dir + "/leg39_swing_short_IK_Setup.xml";
  auto errorOf = [&](const std::function<void(InverseKinematicsSettings&)>& edit) {
    InverseKinematicsSettings s = readInverseKinematicsSettings(setup);
    edit(s);
    try {
      run(s);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const std::string model = errorOf([](auto& s) { s.modelFile = "nothere.osim"; });
  EXPECT_NE(model.find("the model_file 'nothere.osim'"), std::string::npos) << model;
  EXPECT_NE(model.find("does not exist"), std::string::npos) << model;
  EXPECT_NE(model.find(setup), std::string::npos) << model;
  const std::string markers = errorOf([](auto& s) { s.markerFile = "walk.trc"; });
  EXPECT_NE(markers.find("the marker_file 'walk.trc'"), std::string::npos) << markers;
  const std::string none = errorOf([](auto& s) { s.markerFile = ""; });
  EXPECT_NE(none.find("no marker_file is given"), std::string::npos) << none;
  const std::string sto = errorOf([](auto& s) { s.markerFile = "leg39.osim"; });
  EXPECT_NE(sto.find("is not a .trc file"), std::string::npos) << sto;
  const std::string coords = errorOf([](auto& s) { s.coordinateFile = "q.mot"; });
  EXPECT_NE(coords.find("the coordinate_file 'q.mot'"), std::string::npos) << coords;
  const std::string range = errorOf([](auto& s) { s.timeRange = {3, 4}; });
  EXPECT_NE(range.find("does not overlap the marker data"), std::string::npos) << range;
}

}  // namespace
}  // namespace kinesim
