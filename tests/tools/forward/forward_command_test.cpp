// The whole command (runForwardFromSetup, what `kinesim-cmd run-tool` runs
// for a ForwardTool setup) on bad inputs, in files on disk as a user would
// have them: each failure gives a message naming the file and what is
// wrong, and results of an earlier run at the output paths are left
// byte-identical (and no temporary or partial file is left behind). A
// good run then replaces them.
#include "tools/forward/forward_command.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include "core/error.h"
#include "core/io/storage.h"
#include "forward_test_util.h"
#include "tools/forward/forward_settings.h"

namespace kinesim {
namespace {

namespace fs = std::filesystem;

const std::string kFolder = "leg39_fd_locked_psoas";
const std::string kSetup = "leg39_FD_locked_psoas_Setup.xml";
const std::string kControls = "leg39_controls_psoas.xml";
const std::string kStates = "leg39_initial_states.sto";

// Earlier results: bytes no run of ours could write (a NUL, no final
// newline), different at each path.
std::string earlierResult(const std::string& path) {
  return std::string("earlier results\0of ", 19) + fs::path(path).filename().string();
}

struct Copy {
  std::string dir;
  std::string setup;
  std::vector<std::string> outputs;
  std::set<std::string> files() const {
    std::set<std::string> names;
    for (const auto& e : fs::directory_iterator(dir)) names.insert(e.path().filename().string());
    return names;
  }
};

// The psoas reference case copied to a fresh folder, with earlier results
// at the three output paths.
Copy prepare(const std::string& name) {
  Copy c;
  c.dir = test::makeOutputDir("forward_command_" + name);
  for (const std::string& f : {kSetup, std::string("leg39_locked_pelvis.osim"), kControls, kStates})
    fs::copy_file(test::getReferencePath(kFolder, f), c.dir + "/" + f);
  c.setup = c.dir + "/" + kSetup;
  const ForwardSettings s = readForwardSettings(c.setup);
  c.outputs = {s.getStatesOutputPath(), s.getControlsOutputPath(), s.getStatesDegreesOutputPath()};
  for (const std::string& p : c.outputs) test::writeFile(p, earlierResult(p));
  return c;
}

void edit(const std::string& path, const std::string& from, const std::string& to) {
  std::string text = test::readFile(path);
  const size_t at = text.find(from);
  ASSERT_NE(at, std::string::npos) << "'" << from << "' not in " << path;
  text.replace(at, from.size(), to);
  test::writeFile(path, text);
}

// Runs the command expecting a kinesim::Error; checks that the message holds
// every `expected` text and that nothing in the folder changed.
void expectRefused(const Copy& c, const std::vector<std::string>& expected) {
  const std::set<std::string> before = c.files();
  std::string what;
  try {
    runForwardFromSetup(c.setup);
    ADD_FAILURE() << "the command succeeded";
  } catch (const Error& e) {
    what = e.what();
  }
  std::printf("  refused: %s\n", what.c_str());
  for (const std::string& text : expected)
    EXPECT_NE(what.find(text), std::string::npos) << "'" << text << "' not in: " << what;
  for (const std::string& p : c.outputs)
    EXPECT_EQ(test::readFile(p), earlierResult(p)) << p << " was written over";
  EXPECT_EQ(c.files(), before) << "files were added to or removed from " << c.dir;
}

TEST(ForwardCommand, AControlForAnUnknownMuscleIsRefused) {
  const Copy c = prepare("unknown_muscle");
  edit(c.dir + "/" + kControls, "\"psoas_r.excitation\"", "\"psoas_l.excitation\"");
  expectRefused(c, {"psoas_l.excitation", kControls});
}

TEST(ForwardCommand, ANaNExcitationIsRefused) {
  const Copy c = prepare("nan_excitation");
  edit(c.dir + "/" + kControls, "<value>1.0</value>", "<value>NaN</value>");
  expectRefused(c, {"psoas_r.excitation", "finite", kControls});
}

TEST(ForwardCommand, ANegativeTimeRangeIsRefused) {
  const Copy c = prepare("negative_range");
  edit(c.setup, "<final_time>0.41666667</final_time>", "<final_time>-0.1</final_time>");
  expectRefused(c, {kSetup, "final_time", "before <initial_time>"});
}

TEST(ForwardCommand, AnInitialStatesRowWithAMissingValueIsRefused) {
  const Copy c = prepare("states_missing_value");
  // The last value of the data row removed: 28 values under 29 labels.
  std::string text = test::readFile(c.dir + "/" + kStates);
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  text.erase(text.find_last_of('\t'));
  test::writeFile(c.dir + "/" + kStates, text + "\n");
  expectRefused(c, {kStates, "this row has 28 values but"});
}

TEST(ForwardCommand, AnInitialStatesRowWithAnExtraValueIsRefused) {
  const Copy c = prepare("states_extra_value");
  std::string text = test::readFile(c.dir + "/" + kStates);
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  test::writeFile(c.dir + "/" + kStates, text + "\t0.5\n");
  expectRefused(c, {kStates, "this row has 30 values but"});
}

TEST(ForwardCommand, AnInitialStatesHeaderDisagreeingWithItsColumnsIsRefused) {
  const Copy c = prepare("states_ncolumns");
  edit(c.dir + "/" + kStates, "nColumns=29", "nColumns=30");
  expectRefused(c, {kStates, "nColumns=30"});
}

TEST(ForwardCommand, ANaNInitialStateIsRefused) {
  const Copy c = prepare("states_nan");
  edit(c.dir + "/" + kStates, "2.4581866297033073", "nan");
  expectRefused(c, {"/jointset/hip_r/hip_angle_r/speed"});
}

// Columns missing from or unknown to the model are OpenSim's defaults and
// are ignored (section 5.4 of the reference): the run completes, says so,
// and replaces the earlier results.
TEST(ForwardCommand, MissingAndUnknownStateColumnsRunWithMessagesAndReplaceTheResults) {
  const Copy c = prepare("states_renamed_column");
  edit(c.dir + "/" + kStates, "/jointset/knee_r/knee_angle_r/speed",
       "/jointset/knee_r/knee_angle_r/sped");
  edit(c.setup, "<final_time>0.41666667</final_time>", "<final_time>0.0</final_time>");
  test::LogCapture log;
  EXPECT_EQ(runForwardFromSetup(c.setup), 0);
  EXPECT_TRUE(log.contains("/jointset/knee_r/knee_angle_r/sped")) << log.getText();
  EXPECT_TRUE(log.contains("no column for")) << log.getText();
  for (const std::string& p : c.outputs) EXPECT_NE(test::readFile(p), earlierResult(p)) << p;
  const Table states = readStorage(c.outputs[0]);
  EXPECT_DOUBLE_EQ(states.getTimes().back(), 0.0);
  for (const std::string& f : c.files()) EXPECT_EQ(f.find(".partial"), std::string::npos) << f;
}

}  // namespace
}  // namespace kinesim
