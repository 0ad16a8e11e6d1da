// The bad-input corpus (tests/bad_inputs/expected.tsv): every file is read
// the way the program reads it and must give the message the table expects,
// naming the file, within a deadline: never a crash, a hang, another
// exception type or a silent result.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <future>
#include <limits>
#include <set>
#include <sstream>
#include <thread>

#include "core/error.h"
#include "core/geometry/mesh.h"
#include "core/io/storage.h"
#include "core/io/trc.h"
#include "core/model/model.h"
#include "support/test_paths.h"

#if HAVE_KINESIM_TOOL_IK
#include "tools/ik/ik_settings.h"
#include "tools/ik/ik_tool.h"
#endif
#if HAVE_KINESIM_TOOL_FORWARD
#include "tools/forward/control_set.h"
#include "tools/forward/forward_settings.h"
#endif
#if HAVE_KINESIM_TOOL_ID
#include "tools/external_loads.h"
#include "tools/id/coordinate_motion.h"
#include "tools/id/id_settings.h"
#endif

namespace kinesim {
namespace {

namespace fs = std::filesystem;

struct Row {
  std::string file, reader, outcome, expected, why;
};

std::string getCorpusDir() { return test::getSourcePath("tests/bad_inputs"); }

std::vector<Row> readRows() {
  std::ifstream in(getCorpusDir() + "/expected.tsv");
  std::vector<Row> rows;
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (header) {  // the column names
      header = false;
      continue;
    }
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string field; std::getline(ss, field, '\t');) f.push_back(field);
    if (f.size() != 5) {
      ADD_FAILURE() << "expected.tsv: not 5 tab-separated fields: " << line;
      continue;
    }
    rows.push_back({f[0], f[1], f[2], f[3], f[4]});
  }
  return rows;
}

// A hang is a failure, not a test that never ends: the reader runs on its own
// thread and the whole program stops if it misses the deadline.
void runWithDeadline(const std::string& what, const std::function<void()>& f) {
  constexpr auto kDeadline = std::chrono::seconds(120);
  std::packaged_task<void()> task(f);
  std::future<void> done = task.get_future();
  std::thread(std::move(task)).detach();
  if (done.wait_for(kDeadline) == std::future_status::timeout) {
    std::fprintf(stderr, "%s: no answer after %lld s (a hang); stopping.\n", what.c_str(),
                 static_cast<long long>(kDeadline.count()));
    std::fflush(stderr);
    std::_Exit(1);
  }
  done.get();  // rethrows what the reader threw
}

const Model& getPendulum() {
  static const std::unique_ptr<Model> model =
      loadModel(test::getSourcePath("tests/data/id/pendulum.osim"));
  return *model;
}

#if HAVE_KINESIM_TOOL_IK
// Markers missing in the first and last frames are left out of those frames:
// IK solves every frame, to finite coordinates.
void checkGapsRun(const InverseKinematicsSettings& s, const InverseKinematicsResults& r) {
  const MarkerData markers = loadIKMarkers(s);
  auto missing = [&](int frame, const char* name) {
    const int m = markers.findMarker(name);
    return m >= 0 && std::isnan(markers.positions[frame][m][0]);
  };
  const int last = markers.getNumFrames() - 1;
  EXPECT_TRUE(missing(0, "R.Heel") && missing(0, "R.Thigh.Upper"));
  EXPECT_TRUE(missing(last, "R.Toe.Tip") && missing(last, "L.ASIS"));
  ASSERT_EQ(static_cast<int>(r.solution.frames.size()), markers.getNumFrames());
  for (const IKFrame& f : r.solution.frames)
    for (double q : f.coordinates) EXPECT_TRUE(std::isfinite(q)) << "frame " << f.row;
}
#endif

#if HAVE_KINESIM_TOOL_FORWARD
// Every control at and between its node times: "" if all values are finite.
std::string findNonFiniteControl(const ControlSet& set) {
  for (const Control& c : set.controls)
    for (size_t i = 0; i < c.xNodes.size(); ++i)
      for (double t :
           {c.xNodes[i].t, i + 1 < c.xNodes.size() ? 0.5 * (c.xNodes[i].t + c.xNodes[i + 1].t)
                                                   : c.xNodes[i].t + 1})
        if (!std::isfinite(c.calcValue(t)))
          return "control '" + c.name + "' is " + std::to_string(c.calcValue(t)) +
                 " at t = " + std::to_string(t);
  return "";
}
#endif

// Reads the file as the row says. Returns false if this build lacks the tool.
// For checks of what a result must be (reader control_values), `problem`
// receives what is wrong with the result.
bool readAsRowSays(const Row& row, const std::string& path, std::string& problem) {
  const std::string& r = row.reader;
  if (r == "data") return true;
  if (r == "trc") {
    readTrc(path);
  } else if (r == "storage") {
    readStorage(path);
  } else if (r == "osim") {
    loadModel(path);
  } else if (r == "mesh") {
    loadMesh(path);
  } else if (r == "id_coordinates" || r == "id_setup" || r == "external_loads") {
#if HAVE_KINESIM_TOOL_ID
    const double inf = std::numeric_limits<double>::infinity();
    if (r == "id_coordinates")
      prepareCoordinateTrajectories(getPendulum(), readStorage(path), -1, {-inf, inf}, path);
    else if (r == "id_setup")
      readInverseDynamicsSettings(path);
    else
      loadExternalLoads(getPendulum(), path);
#else
    return false;
#endif
  } else if (r == "fd_setup" || r == "control_set" || r == "control_values") {
#if HAVE_KINESIM_TOOL_FORWARD
    if (r == "fd_setup")
      readForwardSettings(path);
    else if (r == "control_set")
      readControlsFile(path);
    else
      problem = findNonFiniteControl(readControlsFile(path));
#else
    return false;
#endif
  } else if (r == "ik_setup" || r == "ik_run") {
#if HAVE_KINESIM_TOOL_IK
    const InverseKinematicsSettings s = readInverseKinematicsSettings(path);
    validateInverseKinematicsSettings(s);
    if (r == "ik_run") {
      const InverseKinematicsResults results = run(s);
      if (row.file.find("gaps") != std::string::npos) checkGapsRun(s, results);
    }
#else
    return false;
#endif
  } else {
    ADD_FAILURE() << row.file << ": unknown reader '" << r << "'";
  }
  return true;
}

class BadInput : public testing::TestWithParam<Row> {};

TEST_P(BadInput, GivesTheExpectedMessage) {
  const Row& row = GetParam();
  const std::string path = getCorpusDir() + "/" + row.file;
  ASSERT_TRUE(fs::exists(path)) << path;
  test::LogCapture log;
  std::string error, problem;
  bool ran = true;
  try {
    runWithDeadline(row.file, [&] { ran = readAsRowSays(row, path, problem); });
  } catch (const Error& e) {
    error = e.what();
  } catch (const std::exception& e) {
    FAIL() << row.file << ": threw a std::exception that is not a kinesim::Error: " << e.what();
  }
  if (!ran) GTEST_SKIP() << "the tool for reader '" << row.reader << "' is not built";

  if (row.outcome == "todo") {
    // A known problem of a tool still being written, reported to its
    // author: skipped (visibly) while it stands, passes once it is fixed.
    if (!error.empty() || !problem.empty())
      GTEST_SKIP() << row.file << ": known problem (" << row.why
                   << "): " << (error.empty() ? problem : error);
    return;
  }
  EXPECT_TRUE(problem.empty()) << row.file << ": " << problem;
  if (row.outcome == "error") {
    ASSERT_FALSE(error.empty()) << row.file << ": was accepted; expected an error containing \""
                                << row.expected << "\"";
    EXPECT_NE(error.find(row.expected), std::string::npos)
        << row.file << ": the error\n  " << error << "\nlacks \"" << row.expected << "\"";
    // The message must say which file is wrong: this one, or the file it
    // names that is (a data file, a task set); both are in this folder.
    const std::string stem = fs::path(row.file).stem().string();
    EXPECT_TRUE(error.find(stem) != std::string::npos ||
                error.find(getCorpusDir() + "/") != std::string::npos)
        << row.file << ": the error does not name the file: " << error;
  } else {
    ASSERT_TRUE(error.empty()) << row.file << ": expected to load, but: " << error;
    if (row.outcome == "warning")
      EXPECT_TRUE(log.contains(row.expected))
          << row.file << ": no warning containing \"" << row.expected << "\" in\n"
          << log.getText();
    else
      EXPECT_EQ(row.outcome, "ok") << row.file << ": unknown outcome";
  }
}

std::string makeTestName(const testing::TestParamInfo<Row>& info) {
  std::string name;
  for (char c : info.param.file) name += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  return name;
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadInput, testing::ValuesIn(readRows()), makeTestName);

// Every file of the folder has a row, and the corpus keeps its size.
TEST(BadInputCorpus, EveryFileIsListed) {
  std::set<std::string> listed;
  for (const Row& r : readRows()) listed.insert(r.file);
  int files = 0;
  for (const auto& e : fs::directory_iterator(getCorpusDir())) {
    const std::string name = e.path().filename().string();
    if (name == "expected.tsv" || e.path().extension() == ".cpp") continue;
    ++files;
    EXPECT_TRUE(listed.count(name)) << name << " has no row in expected.tsv";
  }
  EXPECT_GE(files, 30);
  for (const std::string& f : listed)
    EXPECT_TRUE(fs::exists(getCorpusDir() + "/" + f)) << "expected.tsv lists a missing file " << f;
}

}  // namespace
}  // namespace kinesim
