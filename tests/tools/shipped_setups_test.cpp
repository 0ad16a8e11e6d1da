// The setups shipped in data/leg39/ run as a user runs them, in the
// tutorial's order (IK, then ID on its result, then forward dynamics), from a
// copy of the repository's models/ and data/ so the source tree is untouched.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "core/io/storage.h"
#include "support/test_paths.h"

namespace kinesim {
namespace {

namespace fs = std::filesystem;

test::CommandResult runTool(const std::string& setup) {
  return test::runCommand(std::string(KINESIM_CMD_PATH) + " run-tool '" + setup + "'");
}

// OUT/models/leg39 and OUT/data/leg39, as in the repository.
std::string copyShippedFiles() {
  const fs::path out = test::makeOutputDir("shipped_setups");
  fs::remove_all(out / "models");
  fs::remove_all(out / "data");
  fs::create_directories(out / "models");
  fs::create_directories(out / "data");
  fs::copy(test::getSourcePath("models/leg39"), out / "models/leg39", fs::copy_options::recursive);
  fs::copy(test::getSourcePath("data/leg39"), out / "data/leg39", fs::copy_options::recursive);
  return (out / "data/leg39").string();
}

TEST(ShippedSetups, RunInTutorialOrder) {
  const std::string dir = copyShippedFiles();
  fs::remove(dir + "/leg39_swing_ik.sto");

  const test::CommandResult ik = runTool(dir + "/leg39_swing_IK_Setup.xml");
  ASSERT_EQ(ik.status, 0) << ik.output;
  const Table motion = readStorage(dir + "/leg39_swing_ik.sto");
  EXPECT_EQ(motion.getNumRows(), 28);
  EXPECT_GE(motion.findColumnIndex("knee_angle_r"), 0);

  const test::CommandResult shortIk = runTool(dir + "/leg39_swing_short_IK_Setup.xml");
  ASSERT_EQ(shortIk.status, 0) << shortIk.output;

  const test::CommandResult id = runTool(dir + "/leg39_swing_ID_Setup.xml");
  ASSERT_EQ(id.status, 0) << id.output;
  const Table torques = readStorage(dir + "/leg39_swing_ID.sto");
  EXPECT_EQ(torques.getNumRows(), motion.getNumRows());
  EXPECT_GE(torques.findColumnIndex("knee_angle_r_moment"), 0);

  // Every other setup of the folder (the forward-dynamics ones) runs too.
  int others = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name.size() < 10 || name.substr(name.size() - 10) != "_Setup.xml") continue;
    if (name.find("_IK_") != std::string::npos || name.find("_ID_") != std::string::npos) continue;
    SCOPED_TRACE(name);
    const test::CommandResult r = runTool(e.path().string());
    EXPECT_EQ(r.status, 0) << r.output;
    ++others;
  }
  std::printf("ran the IK, short IK and ID setups and %d other setup(s)\n", others);
}

}  // namespace
}  // namespace kinesim
