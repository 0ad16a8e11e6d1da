// Whole tool runs through kinesim-cmd, as a user starts them:
// - a 100,000-frame .trc goes through IK with a peak memory set by what the
//   data need (the file's text, the positions, the results), not more;
// - a run killed midway (kill -9) leaves the outputs of the previous run
//   byte-identical and no temporary file behind;
// - the same inputs give byte-identical outputs in separate processes and
//   in repeated runs within one process.
#include <gtest/gtest.h>

#include <signal.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "core/io/storage.h"
#include "hardening/child_process.h"
#include "hardening/tool_inputs.h"
#include "support/test_paths.h"

#if HAVE_KINESIM_TOOL_IK
#include "tools/ik/ik_settings.h"
#include "tools/ik/ik_tool.h"
#endif
#if HAVE_KINESIM_TOOL_ID
#include "tools/id/id_settings.h"
#include "tools/id/inverse_dynamics.h"
#endif

namespace kinesim {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> listFolder(const std::string& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

bool isTemporaryName(const std::string& name) { return name.find(".tmp") != std::string::npos; }

test::ChildResult runTool(const std::string& setup, const std::string& log) {
  return test::runChild({test::getKinesimCmdPath(), "run-tool", setup}, log);
}

#if HAVE_KINESIM_TOOL_IK

TEST(ToolResources, HundredThousandFrameIKStaysWithinWhatTheDataNeed) {
  constexpr int kFrames = 100000;
  const std::string dir = test::makeOutputDir("hardening_ik_100k");
  const size_t trcBytes = test::writeLongSwingTrc(dir + "/long.trc", kFrames);
  test::writeLeg39IKSetup(dir + "/setup.xml", dir + "/long.trc", "long");
  // The same run on the 28-frame file: the memory of the program and model.
  test::writeLeg39IKSetup(dir + "/short_setup.xml",
                          test::getSourcePath("data/leg39/leg39_swing.trc"), "short");
  const test::ChildResult base = runTool(dir + "/short_setup.xml", dir + "/short.log");
  ASSERT_EQ(base.exitCode, 0) << test::readFile(dir + "/short.log");

  const test::ChildResult r = runTool(dir + "/setup.xml", dir + "/long.log");
  ASSERT_EQ(r.exitCode, 0) << dir + "/long.log";
  const Table motion = readStorage(dir + "/long_ik.sto");
  EXPECT_EQ(motion.getNumRows(), kFrames);

  // What the data need, held at once at the worst moment: the file's text
  // while it is parsed, the positions (41 markers x 3 doubles a frame, in
  // one vector per frame), the solution (coordinates and the 9 markers in
  // use, a frame), and the output text of the motion while it is written.
  const double frames = kFrames;
  const double positions = frames * (41 * 24 + 64);
  const double solution = frames * (15 * 8 + 9 * 24 + 3 * 64 + 128);
  const double output = frames * 16 * 17 * 2;
  const double dataKiB = (trcBytes + positions + solution + output) / 1024;
  const double growthKiB = static_cast<double>(r.maxRssKiB - base.maxRssKiB);
  std::printf(
      "IK of %d frames: %.1f s, peak RSS %.1f MiB (28 frames: %.1f MiB); .trc %.1f MiB; "
      "estimated data %.1f MiB\n",
      kFrames, r.seconds, r.maxRssKiB / 1024.0, base.maxRssKiB / 1024.0, trcBytes / 1048576.0,
      dataKiB / 1024);
  RecordProperty("peak_rss_kib", static_cast<int>(r.maxRssKiB));
  RecordProperty("seconds", static_cast<int>(r.seconds));
  // 1.5x the estimate: allocator slack, never a copy of the whole data.
  EXPECT_LT(growthKiB, 1.5 * dataKiB) << "the run holds more than its data need";
}

TEST(ToolOutputs, KillingARunLeavesThePreviousOutputsIntact) {
  const std::string dir = test::makeOutputDir("hardening_kill");
  const std::string markers = dir + "/markers.trc";
  test::writeLongSwingTrc(markers, 56);
  test::writeLeg39IKSetup(dir + "/setup.xml", markers, "walk");
  ASSERT_EQ(runTool(dir + "/setup.xml", dir + "/first.log").exitCode, 0);
  const std::string motion = test::readFile(dir + "/walk_ik.sto");
  const std::string errors = test::readFile(dir + "/walk_ik_marker_errors.sto");

  // The same setup on a long recording, killed once it has solved some
  // frames: it dies before or while writing, and must leave the earlier
  // files as they were.
  test::writeLongSwingTrc(markers, 20000);
  {
    test::RunningChild child({test::getKinesimCmdPath(), "run-tool", dir + "/setup.xml"});
    std::string line;
    int frames = 0;
    while (frames < 200 && child.readLine(line))
      if (line.find("Frame ") != std::string::npos) ++frames;
    ASSERT_EQ(frames, 200) << "the run ended early: " << line;
    child.kill(SIGKILL);
    EXPECT_EQ(child.wait().signal, SIGKILL);
  }
  EXPECT_EQ(test::readFile(dir + "/walk_ik.sto"), motion);
  EXPECT_EQ(test::readFile(dir + "/walk_ik_marker_errors.sto"), errors);
  for (const std::string& name : listFolder(dir))
    EXPECT_FALSE(isTemporaryName(name)) << "a temporary file was left: " << name;
}

// A temporary file left by a run killed while writing (it has the dead
// process's id in its name) is never read and never in the way.
TEST(ToolOutputs, StaleTemporaryFilesAreIgnored) {
  const std::string dir = test::makeOutputDir("hardening_stale_tmp");
  test::writeLeg39IKSetup(dir + "/setup.xml", test::getSourcePath("data/leg39/leg39_swing.trc"),
                          "walk");
  test::writeFile(dir + "/.walk_ik.sto.tmp999999_0", "half a file");
  ASSERT_EQ(runTool(dir + "/setup.xml", dir + "/run.log").exitCode, 0);
  EXPECT_EQ(readStorage(dir + "/walk_ik.sto").getNumRows(), 28);
  EXPECT_EQ(test::readFile(dir + "/.walk_ik.sto.tmp999999_0"), "half a file");
}

TEST(Determinism, IKInSeparateProcessesGivesIdenticalBytes) {
  std::string outputs[2][2];
  for (int run = 0; run < 2; ++run) {
    const std::string dir = test::makeOutputDir("hardening_ik_det_" + std::to_string(run));
    test::writeLeg39IKSetup(dir + "/setup.xml", test::getSourcePath("data/leg39/leg39_swing.trc"),
                            "walk");
    ASSERT_EQ(runTool(dir + "/setup.xml", dir + "/run.log").exitCode, 0);
    outputs[run][0] = test::readFile(dir + "/walk_ik.sto");
    outputs[run][1] = test::readFile(dir + "/walk_ik_marker_errors.sto");
  }
  EXPECT_EQ(outputs[0][0], outputs[1][0]);
  EXPECT_EQ(outputs[0][1], outputs[1][1]);
  EXPECT_FALSE(outputs[0][0].empty());
}

TEST(Determinism, IKRepeatedInOneProcessGivesIdenticalTables) {
  const std::string dir = test::makeOutputDir("hardening_ik_det_inproc");
  test::writeLeg39IKSetup(dir + "/setup.xml", test::getSourcePath("data/leg39/leg39_swing.trc"),
                          "walk");
  const InverseKinematicsSettings s = readInverseKinematicsSettings(dir + "/setup.xml");
  const InverseKinematicsResults a = run(s);
  const InverseKinematicsResults b = run(s);
  EXPECT_EQ(formatStorage(a.coordinates), formatStorage(b.coordinates));
  EXPECT_EQ(formatStorage(a.markerErrors), formatStorage(b.markerErrors));
}

#endif  // HAVE_KINESIM_TOOL_IK

#if HAVE_KINESIM_TOOL_ID

TEST(Determinism, IDInSeparateProcessesGivesIdenticalBytes) {
  std::string outputs[2];
  for (int run = 0; run < 2; ++run) {
    const std::string dir = test::makeOutputDir("hardening_id_det_" + std::to_string(run));
    test::writePendulumIDSetup(dir + "/setup.xml", "pendulum");
    ASSERT_EQ(runTool(dir + "/setup.xml", dir + "/run.log").exitCode, 0)
        << test::readFile(dir + "/run.log");
    outputs[run] = test::readFile(dir + "/pendulum_id.sto");
  }
  EXPECT_EQ(outputs[0], outputs[1]);
  EXPECT_FALSE(outputs[0].empty());
}

TEST(Determinism, IDRepeatedInOneProcessGivesIdenticalTables) {
  const std::string dir = test::makeOutputDir("hardening_id_det_inproc");
  test::writePendulumIDSetup(dir + "/setup.xml", "pendulum");
  const InverseDynamicsSettings s = readInverseDynamicsSettings(dir + "/setup.xml");
  EXPECT_EQ(formatStorage(run(s).generalizedForces), formatStorage(run(s).generalizedForces));
}

#endif  // HAVE_KINESIM_TOOL_ID

}  // namespace
}  // namespace kinesim
