// kinesim-cmd info and run-tool, run as a user runs them.
#include <gtest/gtest.h>

#include <string>

#include "support/test_paths.h"

namespace kinesim {
namespace {

test::CommandResult runCommand(const std::string& args) {
  return test::runCommand(std::string(KINESIM_CMD_PATH) + " " + args);
}

TEST(KinesimCmdInfo, DescribesLeg39) {
  const test::CommandResult info =
      runCommand("info " + test::getSourcePath("models/leg39/leg39.osim"));
  ASSERT_EQ(info.status, 0) << info.output;
  const std::string& o = info.output;
  EXPECT_NE(o.find("Bodies (7)"), std::string::npos) << o;
  EXPECT_NE(o.find("Joints (7)"), std::string::npos);
  EXPECT_NE(o.find("Coordinates (14)"), std::string::npos);
  EXPECT_NE(o.find("free: 6, locked: 3, coupled: 5"), std::string::npos);
  EXPECT_NE(o.find("Markers (12)"), std::string::npos);
  EXPECT_NE(o.find("Muscles (9)"), std::string::npos);
  EXPECT_NE(o.find("Meshes: 10 of 10 found"), std::string::npos);
  EXPECT_NE(o.find("OpenSim's count: 2 per coordinate + 2 per muscle): 46"), std::string::npos);
  EXPECT_NE(o.find("Independent states (2 per free coordinate + 2 per muscle): 30"),
            std::string::npos);
}

TEST(KinesimCmdInfo, MissingModelIsAClearError) {
  const test::CommandResult r = runCommand("info /nonexistent/model.osim");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.output.find("/nonexistent/model.osim: cannot open the file"), std::string::npos)
      << r.output;
}

TEST(KinesimCmdRunTool, UnknownToolIsAClearError) {
  const std::string dir = test::makeOutputDir("cmd_unknown_tool");
  test::writeFile(dir + "/setup.xml",
                  "<OpenSimDocument Version=\"40000\"><ScaleTool name=\"s\"/></OpenSimDocument>");
  const test::CommandResult r = runCommand("run-tool " + dir + "/setup.xml");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.output.find("<ScaleTool> is not a tool Kinesim can run"), std::string::npos)
      << r.output;
}

}  // namespace
}  // namespace kinesim
