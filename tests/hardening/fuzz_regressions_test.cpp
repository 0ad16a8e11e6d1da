// Replays inputs through the fuzz targets (fuzz/targets/, compiled into this
// suite) in the normal build: every input a fuzzer once broke a reader with
// (fuzz/regressions/<target>/), and every file of the bad-input corpus
// through the target of its kind. A target aborts on a finding, so a
// regression fails this suite even without the sanitizers.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "fuzz/fuzz_targets.h"
#include "support/test_paths.h"

namespace kinesim {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> listFiles(const std::string& dir) {
  std::vector<std::string> out;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file()) out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

fuzz::Outcome replay(const fuzz::Target& target, const std::string& path) {
  const std::string bytes = test::readFile(path);
  return target.run(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size());
}

// The fuzz target that reads a bad-input file ("" if none does).
std::string findTargetFor(const std::string& file) {
  const std::string name = fs::path(file).filename().string();
  const std::string ext = fs::path(file).extension().string();
  if (ext == ".trc") return "trc";
  if (ext == ".sto" || ext == ".mot") return "storage";
  if (ext == ".osim") return "osim";
  if (ext == ".vtp" || ext == ".stl" || ext == ".obj") return ext.substr(1);
  if (name.rfind("ik_", 0) == 0) return "ik_setup";
  if (name.rfind("id_", 0) == 0) return "id_setup";
  if (name.rfind("loads_", 0) == 0) return "external_loads";
  return "";
}

class FuzzRegressions : public testing::TestWithParam<fuzz::Target> {};

TEST_P(FuzzRegressions, ReplayWithoutFindings) {
  const fuzz::Target& target = GetParam();
  const std::vector<std::string> inputs =
      listFiles(test::getSourcePath(std::string("fuzz/regressions/") + target.name));
  for (const std::string& path : inputs) {
    SCOPED_TRACE(path);
    replay(target, path);
  }
  RecordProperty("inputs", static_cast<int>(inputs.size()));
}

INSTANTIATE_TEST_SUITE_P(Targets, FuzzRegressions, testing::ValuesIn(fuzz::getTargets()),
                         [](const testing::TestParamInfo<fuzz::Target>& info) {
                           return std::string(info.param.name);
                         });

TEST(FuzzTargets, BadInputCorpusHasNoFindings) {
  int replayed = 0;
  for (const std::string& path : listFiles(test::getSourcePath("tests/bad_inputs"))) {
    const fuzz::Target* target = fuzz::findTarget(findTargetFor(path));
    if (!target) continue;
    SCOPED_TRACE(path);
    replay(*target, path);
    ++replayed;
  }
  EXPECT_GE(replayed, 30);
}

// The shipped tutorial files must be accepted by their targets (the targets'
// own checks included), or the fuzzers would start from broken seeds.
TEST(FuzzTargets, ShippedFilesAreAccepted) {
  const std::pair<const char*, const char*> files[] = {
      {"trc", "data/leg39/leg39_swing.trc"},
      {"osim", "models/leg39/leg39.osim"},
      {"storage", "tests/data/io/simm_grf.mot"},
      {"stl", "tests/data/geometry/tetrahedron_binary.stl"},
      {"obj", "tests/data/geometry/cube.obj"},
      {"vtp", "tests/data/geometry/femur_r_zlib.vtp"},
  };
  for (const auto& [name, file] : files) {
    SCOPED_TRACE(file);
    const fuzz::Target* target = fuzz::findTarget(name);
    ASSERT_NE(target, nullptr);
    EXPECT_EQ(replay(*target, test::getSourcePath(file)), fuzz::Outcome::Accepted);
  }
}

}  // namespace
}  // namespace kinesim
