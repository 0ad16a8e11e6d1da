// Tests of the .sto/.mot reader and writer (core/io/storage.cpp): OpenSim 4.6's
// own output files are read and written back byte for byte; each error case
// has its own test; broken input never crashes.
#include "core/io/storage.h"

#include <gtest/gtest.h>

#include <clocale>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <random>

#include "core/error.h"
#include "support/comma_locale.h"
#include "support/test_paths.h"

namespace kinesim {
namespace {

namespace fs = std::filesystem;

const char* const kIkErrors =
    "reference/leg39_ik/opensim_results/leg39_IKTool_ik_marker_errors.sto";
const char* const kIkMotion = "reference/leg39_ik/opensim_results/leg39_swing_ik.sto";
const char* const kIdLp6 = "reference/leg39_id/opensim_results/leg39_ID_lp6.sto";
const char* const kFdStates =
    "reference/leg39_fd_locked_zero/opensim_results/leg39_FD_locked_zero_states.sto";
const char* const kFdDegrees =
    "reference/leg39_fd_locked_zero/opensim_results/leg39_FD_locked_zero_states_degrees.mot";
const char* const kInitialStates = "reference/leg39_fd_locked_zero/leg39_initial_states.sto";
const char* const kCmcStates = "reference/leg39_cmc/opensim_results/leg39_CMC_states.sto";

std::string getErrorMessage(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "threw a std::exception that is not a kinesim::Error: " << e.what();
    return "";
  }
  ADD_FAILURE() << "no kinesim::Error thrown";
  return "";
}

std::string getParseError(const std::string& text, const std::string& path = "test.sto") {
  return getErrorMessage([&] { parseStorage(text, path); });
}

#define EXPECT_CONTAINS(text, needle) \
  EXPECT_NE(std::string(text).find(needle), std::string::npos) << "in: " << (text)

// A legacy file with two columns after time and `rows` rows.
std::string makeLegacy(int rows = 2, const std::string& extraHeader = "") {
  std::string s = "demo\nversion=1\nnRows=" + std::to_string(rows) +
                  "\nnColumns=3\ninDegrees=no\n" + extraHeader + "endheader\ntime\ta\tb\n";
  for (int r = 0; r < rows; ++r)
    s += std::to_string(r) + "\t" + std::to_string(r * 10) + "\t" + std::to_string(r * 100) + "\n";
  return s;
}

// ---- OpenSim's own files ----

TEST(StorageReadTest, ReadsTheIkCoordinatesFile) {
  const Table t = readStorage(test::getSharedPath(kIkMotion));
  EXPECT_EQ(t.getName(), "Coordinates");
  EXPECT_EQ(t.getNumRows(), 28);
  EXPECT_EQ(t.getNumColumns(), 14);  // time is not a column
  EXPECT_EQ(t.getLabels().front(), "pelvis_tilt");
  EXPECT_EQ(t.getLabels().back(), "mtp_angle_r");
  EXPECT_TRUE(t.isInDegrees());
  EXPECT_EQ(t.getMetadata("version"), "1");
  EXPECT_EQ(t.getMetadata("nRows"), "28");
  EXPECT_EQ(t.getMetadata("nColumns"), "15");
  EXPECT_EQ(t.getMetadata("absent", "fallback"), "fallback");
  const std::vector<std::string> description = {
      "", "Units are S.I. units (second, meters, Newtons, ...)",
      "If the header above contains a line with 'inDegrees', this indicates whether rotational "
      "values are in degrees (yes) or radians (no).",
      ""};
  EXPECT_EQ(t.getDescription(), description);
  EXPECT_EQ(t.getTime(0), -0.03333333);
  EXPECT_EQ(t.getTime(27), 0.41666667);
  EXPECT_EQ(t.getValue(0, t.findColumnIndex("knee_angle_r")), -39.77019473);
  EXPECT_EQ(t.getColumn("pelvis_ty")[0], -1.13050841);
}

TEST(StorageReadTest, ReadsInverseDynamicsOutput) {
  // The reference README: knee_angle_r_moment 3.58666179 N·m at the peak-
  // flexion frame with the 6 Hz filter, whose times are shifted by ~1e-7 s.
  const Table t = readStorage(test::getSharedPath(kIdLp6));
  EXPECT_EQ(t.getName(), "Inverse Dynamics Generalized Forces");
  EXPECT_FALSE(t.isInDegrees());
  const int row = t.findNearestRow(0.08333333);
  EXPECT_EQ(t.getTime(row), 0.0833332);
  EXPECT_EQ(t.getValue(row, t.findColumnIndex("knee_angle_r_moment")), 3.58666179);
}

TEST(StorageReadTest, ReadsHandWrittenInitialStates) {
  const Table t = readStorage(test::getSharedPath(kInitialStates));
  EXPECT_EQ(t.getName(), "leg39_initial_states");
  EXPECT_EQ(t.getNumRows(), 1);
  EXPECT_EQ(t.getNumColumns(), 28);
  EXPECT_EQ(t.getLabels()[0], "/jointset/ground_pelvis/pelvis_tilt/value");
  EXPECT_EQ(t.getValue(0, 8), -0.20716548148698796);  // full precision kept
}

TEST(StorageReadTest, ReadsTheSimmHeaderOfAStatesDegreesFile) {
  const Table t = readStorage(test::getSharedPath(kFdDegrees));
  EXPECT_EQ(t.getName(), "leg39_FD_locked_zero");
  EXPECT_TRUE(t.isInDegrees());
  EXPECT_EQ(t.getNumRows(), 379);
  EXPECT_EQ(t.getNumColumns(), 46);
  EXPECT_EQ(t.getMetadata("datacolumns"), "47");
  EXPECT_EQ(t.getMetadata("datarows"), "379");
  EXPECT_EQ(t.getMetadata("range"), "-0.033333 0.416667");
  EXPECT_EQ(t.getMetadata("otherdata"), "1");
  EXPECT_TRUE(t.getDescription().empty());  // the SIMM block is not description
  EXPECT_EQ(t.getTime(1), -0.0325566555640296);
}

TEST(StorageReadTest, RecoversOpenSimsDamagedCmcStatesHeader) {
  // CMC writes a placeholder header (nRows=0, nColumns=1, label "time") and
  // the real labels and 415 rows after it.
  test::LogCapture log;
  const Table t = readStorage(test::getSharedPath(kCmcStates));
  EXPECT_EQ(t.getNumRows(), 415);
  EXPECT_EQ(t.getNumColumns(), 46);
  EXPECT_EQ(t.getLabels()[0], "/jointset/ground_pelvis/pelvis_tilt/value");
  EXPECT_EQ(t.getTime(0), -0.00333333);
  EXPECT_TRUE(log.contains("[warn]"));
  EXPECT_TRUE(log.contains("leg39_CMC_states.sto:8: a second column-label line"));
}

// ---- Byte-for-byte writing ----

int findPrecision(const std::string& text) {
  // Digits after the point of the first number of the first data row.
  const size_t labels = text.find("\ntime");
  const size_t row = text.find('\n', labels + 1) + 1;
  const size_t point = text.find('.', row);
  const size_t tab = text.find('\t', point);
  return static_cast<int>(tab - point - 1);
}

// Found by fuzzing (fuzz/regressions/storage/): a SIMM "name" holding an
// '=' was written as the first line and read back as a header key.
TEST(StorageWriteTest, NameWithAnEqualsSignRoundTrips) {
  const Table t = parseStorage(
      "name grfDataType=double\ndatacolumns 2\ndatarows 1\nendheader\ntime\tx\n0\t1\n", "eq.mot");
  EXPECT_EQ(t.getName(), "grfDataType=double");
  const Table back = parseStorage(formatStorage(t), "back.sto");
  EXPECT_EQ(back.getName(), t.getName());
  EXPECT_EQ(back.getLabels(), t.getLabels());
}

TEST(StorageWriteTest, MarkerErrorsFileIsWrittenBackIdentically) {
  const std::string path = test::getSharedPath(kIkErrors);
  const std::string original = test::readFile(path);
  const Table t = readStorage(path);
  EXPECT_EQ(t.getName(), "Model Marker Errors from IK");
  EXPECT_EQ(t.getLabels(), (std::vector<std::string>{"total_squared_error", "marker_error_RMS",
                                                     "marker_error_max"}));
  EXPECT_EQ(formatStorage(t), original);
  const std::string out = test::makeOutputDir("storage_identical") + "/errors.sto";
  writeStorage(out, t);
  EXPECT_EQ(test::readFile(out), original);
}

TEST(StorageWriteTest, IkCoordinatesFileWithItsDescriptionIsWrittenBackIdentically) {
  const std::string original = test::readFile(test::getSharedPath(kIkMotion));
  EXPECT_EQ(formatStorage(readStorage(test::getSharedPath(kIkMotion))), original);
}

TEST(StorageWriteTest, StatesFilesAtPrecision16AndTheSimmMotAreWrittenBackIdentically) {
  StorageWriteOptions options;
  options.precision = 16;
  const std::string states = test::readFile(test::getSharedPath(kFdStates));
  EXPECT_EQ(formatStorage(readStorage(test::getSharedPath(kFdStates)), options), states);
  options.simmHeader = true;
  const std::string mot = test::readFile(test::getSharedPath(kFdDegrees));
  EXPECT_EQ(formatStorage(readStorage(test::getSharedPath(kFdDegrees)), options), mot);
}

TEST(StorageWriteTest, EveryOpenSimOutputFileIsWrittenBackIdentically) {
  int compared = 0;
  for (const auto& dir : fs::directory_iterator(test::getSharedPath("reference"))) {
    const fs::path results = dir.path() / "opensim_results";
    if (!fs::is_directory(results)) continue;
    for (const auto& file : fs::directory_iterator(results)) {
      const std::string ext = file.path().extension().string();
      if (ext != ".sto" && ext != ".mot") continue;
      const std::string name = file.path().filename().string();
      // CMC's states file has the damaged header (read by the test above),
      // which no writer would produce again.
      if (name.find("_CMC") != std::string::npos && name.find("_states.sto") != std::string::npos)
        continue;
      const std::string original = test::readFile(file.path().string());
      StorageWriteOptions options;
      options.precision = findPrecision(original);
      options.simmHeader = original.find("\n# SIMM Motion File Header:\n") != std::string::npos;
      const std::string written = formatStorage(readStorage(file.path().string()), options);
      EXPECT_EQ(written.size(), original.size()) << file.path();
      EXPECT_TRUE(written == original) << file.path();
      ++compared;
    }
  }
  EXPECT_GE(compared, 60);
}

TEST(StorageWriteTest, NumbersAreFormattedExactlyAsPrintf) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> mantissa(-1, 1);
  std::uniform_int_distribution<int> exponent(-12, 12);
  std::vector<double> values = {
      0.0,           -0.0,     0.5,         1e-9,        -1e-9,  123456789.123456789,
      1e22,          -1e300,   0.000000005, 0.000000015, 2.5e-8, std::nan(""),
      -std::nan(""), HUGE_VAL, -HUGE_VAL};
  for (int i = 0; i < 2000; ++i) values.push_back(mantissa(rng) * std::pow(10.0, exponent(rng)));
  for (int precision : {0, 3, 8, 16, 20}) {
    Table t({"v"});
    for (size_t i = 0; i < values.size(); ++i) t.appendRow(static_cast<double>(i), {values[i]});
    StorageWriteOptions options;
    options.precision = precision;
    const std::string text = formatStorage(t, options);
    std::string expected;
    char buf[512];
    for (size_t i = 0; i < values.size(); ++i) {
      std::snprintf(buf, sizeof(buf), "%*.*lf\t%*.*lf\n", 8 + precision, precision,
                    static_cast<double>(i), 8 + precision, precision, values[i]);
      expected += buf;
    }
    EXPECT_EQ(text.substr(text.find("time\tv\n") + 7), expected) << "precision " << precision;
  }
}

TEST(StorageWriteTest, WritesOpenSimsLegacyLayout) {
  Table t({"q1", "q2"});
  t.setName("Demo");
  t.setInDegrees(true);
  t.setDescription({"", "A description line."});
  t.appendRow(0.0, {1.0, -2.5});
  t.appendRow(0.01, {0.123456789, 1e-10});
  const std::string expected =
      "Demo\nversion=1\nnRows=2\nnColumns=3\ninDegrees=yes\n\nA description line.\nendheader\n"
      "time\tq1\tq2\n"
      "      0.00000000\t      1.00000000\t     -2.50000000\n"
      "      0.01000000\t      0.12345679\t      0.00000000\n";
  EXPECT_EQ(formatStorage(t), expected);
  StorageWriteOptions simm;
  simm.simmHeader = true;
  simm.precision = 3;
  const std::string withSimm = formatStorage(t, simm);
  EXPECT_CONTAINS(withSimm,
                  "inDegrees=yes\n\n# SIMM Motion File Header:\nname Demo\ndatacolumns 3\n"
                  "datarows 2\notherdata 1\nrange 0.000000 0.010000\n\nA description line.\n"
                  "endheader\n");
  EXPECT_CONTAINS(withSimm, "\n      0.010\t      0.123\t      0.000\n");
  // What we write we read back, description, name and SIMM keys included.
  const Table back = parseStorage(withSimm, "back.mot");
  EXPECT_EQ(back.getName(), "Demo");
  EXPECT_EQ(back.getDescription(), t.getDescription());
  EXPECT_EQ(back.getMetadata("range"), "0.000000 0.010000");
  EXPECT_EQ(formatStorage(back, simm), withSimm);
}

TEST(StorageWriteTest, WritesAtomicallyAndReplacesAnExistingFile) {
  const std::string dir = test::makeOutputDir("storage_atomic");
  const std::string path = dir + "/out.sto";
  test::writeFile(path, "old content");
  Table t({"a"});
  t.appendRow(1.0, {2.0});
  writeStorage(path, t);
  EXPECT_EQ(readStorage(path).getValue(0, 0), 2.0);
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    (void)e;
    ++files;
  }
  EXPECT_EQ(files, 1);  // no temporary file left behind
}

TEST(StorageWriteTest, RejectsTablesItCouldNotReadBack) {
  Table t({"has space"});
  EXPECT_CONTAINS(getErrorMessage([&] { formatStorage(t); }), "'has space' contains a space");
  // A vertical tab or form feed splits a label when read back too (found by
  // fuzzing: fuzz/regressions/storage/label_with_vertical_tabs.sto, a table-
  // format file whose tab-separated labels held them).
  for (const char* label : {"a\vb", "a\fb"})
    EXPECT_CONTAINS(getErrorMessage([&] { formatStorage(Table({label})); }), "contains a space")
        << label;
  Table d({"a"});
  d.setDescription({"endheader"});
  EXPECT_CONTAINS(getErrorMessage([&] { formatStorage(d); }), "would end the header");
  StorageWriteOptions bad;
  bad.precision = -1;
  EXPECT_CONTAINS(getErrorMessage([&] { formatStorage(Table({"a"}), bad); }), "precision -1");
  const std::string path = test::makeOutputDir("storage_reject") + "/x.sto";
  EXPECT_CONTAINS(getErrorMessage([&] { writeStorage(path, t); }), path + ": cannot write");
  EXPECT_FALSE(fs::exists(path));
}

// A name that the reader would take for a header line (the fuzz finding
// fuzz/regressions/storage/storage_name_changes_on_round_trip.mot: a SIMM
// "name version=4" line made the name "version=4", which read back as the
// version key) is refused when written; names that are not header lines,
// '=' included, come back unchanged.
TEST(StorageWriteTest, RefusesNamesThatWouldReadBackAsHeaderLines) {
  for (const char* name : {"version=4", "nRows=3", "inDegrees yes", "endheader", "name x",
                           "# SIMM Motion File Header:", " DataType = double"}) {
    Table t({"a"});
    t.setName(name);
    const std::string message = getErrorMessage([&] { formatStorage(t); });
    EXPECT_CONTAINS(message, "would be read back as a header line") << name;
    EXPECT_CONTAINS(message, "table_") << name;
  }
  for (const char* name : {"Coordinates", "a=b", "time series", "versions of it", ""}) {
    Table t({"a"});
    t.setName(name);
    t.appendRow(0.0, {1.0});
    EXPECT_EQ(parseStorage(formatStorage(t), "rt.sto").getName(), name) << name;
  }
  const Table read = parseStorage(
      "first\nname version=4\nnRows=1\nnColumns=2\nendheader\ntime\ta\n0\t1\n", "in.sto");
  EXPECT_EQ(read.getName(), "version=4");
  EXPECT_CONTAINS(getErrorMessage([&] { formatStorage(read); }), "'version=4' would be read back");
}

// ---- Formats and header rules ----

TEST(StorageReadTest, ReadsTheVersion3TableFormat) {
  const std::string text =
      "walk_ik\ninDegrees=yes\nnColumns=3\nnRows=99\nDataType=double\nversion=3\n"
      "OpenSimVersion=4.5-2024\nDataRate = 100\nendheader\n"
      "time\tleft knee\tright knee\n0.0\t1.5\t-2\n0.01\t1e-3\tNaN\n\n";
  const Table t = parseStorage(text, "v3.sto");
  EXPECT_EQ(t.getName(), "walk_ik");
  EXPECT_TRUE(t.isInDegrees());
  EXPECT_EQ(t.getMetadata("DataRate"), "100");
  EXPECT_EQ(t.getMetadata("OpenSimVersion"), "4.5-2024");
  EXPECT_EQ(t.getMetadata("DataType"), "double");
  EXPECT_EQ(t.getLabels(), (std::vector<std::string>{"left knee", "right knee"}));
  ASSERT_EQ(t.getNumRows(), 2);  // nRows is not checked in this format, as OpenSim
  EXPECT_EQ(t.getValue(1, 0), 0.001);
  EXPECT_TRUE(std::isnan(t.getValue(1, 1)));
}

TEST(StorageReadTest, ReadsMocoStyleVersion3WithoutNameLine) {
  const std::string text = test::readFile(test::getSourcePath("tests/data/io/moco_solution.sto"));
  const Table t = parseStorage(text, "moco_solution.sto");
  EXPECT_EQ(t.getName(), "");
  EXPECT_FALSE(t.isInDegrees());
  EXPECT_EQ(t.getMetadata("status"), "Solve_Succeeded");
  EXPECT_EQ(t.getNumColumns(), 5);
  EXPECT_EQ(t.getNumRows(), 3);
  EXPECT_EQ(t.getValue(2, 4), 15.0);
}

TEST(StorageReadTest, OtherDataTypesOfVersion3AreAClearError) {
  const std::string text = "markers\nDataType=Vec3\nversion=3\nendheader\ntime\tm1\n0\t1,2,3\n";
  const std::string msg = getParseError(text, "vec3.sto");
  EXPECT_CONTAINS(msg, "vec3.sto:2:");
  EXPECT_CONTAINS(msg, "DataType=Vec3 is not supported");
}

TEST(StorageReadTest, VersionlessMotIsInDegreesAsOpenSimReadsIt) {
  // A SIMM motion: no version line, "name"/"datacolumns"/"datarows"/"range".
  const std::string text = test::readFile(test::getSourcePath("tests/data/io/simm_grf.mot"));
  const Table t = parseStorage(text, "simm_grf.mot");
  EXPECT_EQ(t.getName(), "subject01_walk1_grf");
  EXPECT_TRUE(t.isInDegrees());
  EXPECT_EQ(t.getNumRows(), 3);
  EXPECT_EQ(t.getNumColumns(), 9);
  EXPECT_EQ(t.getLabels()[0], "ground_force_vx");
  EXPECT_EQ(t.getValue(2, 1), 705.5);
  // Even when it says otherwise; a .sto or a version-1 .mot keeps its flag.
  const std::string radians = "m\nnr=1\nnc=2\ninDegrees=no\nendheader\ntime x\n0 1\n";
  EXPECT_TRUE(parseStorage(radians, "a.mot").isInDegrees());
  EXPECT_FALSE(parseStorage(radians, "a.sto").isInDegrees());
  EXPECT_FALSE(
      parseStorage("m\nversion=1\nnr=1\nnc=2\nendheader\ntime x\n0 1\n", "a.MOT").isInDegrees());
  EXPECT_TRUE(
      parseStorage("m\nnr=1\nnc=2\nAngles are in degrees.\nendheader\ntime x\n0 1\n", "a.sto")
          .isInDegrees());
  EXPECT_EQ(parseStorage(radians, "a.sto").getMetadata("inDegrees"), "no");
}

TEST(StorageReadTest, SimmMotionWithoutTimeColumnTakesTimesFromItsRange) {
  // OpenSim numbers the rows and then spreads them over the range (from 0; we
  // start at the range's start, as SIMM means it).
  const std::string text =
      "name gait\ndatacolumns 2\ndatarows 3\nrange 1.0 2.0\nendheader\n"
      "hip knee\n10 20\n11 21\n12 22\n";
  const Table t = parseStorage(text, "notime.mot");
  EXPECT_EQ(t.getLabels(), (std::vector<std::string>{"hip", "knee"}));
  EXPECT_EQ(t.getTimes(), (std::vector<double>{1.0, 1.5, 2.0}));
  EXPECT_EQ(t.getValue(2, 1), 22.0);
}

TEST(StorageReadTest, AcceptsLegacyKeyAliasesAndSpacesAndCrlf) {
  const std::string text =
      "demo\r\nversion=1\r\nnr=2\r\nnc=3\r\nendheader\r\n\r\n  time   a  b\r\n0 1 2\r\n  1\t3 4  "
      "\r\n";
  const Table t = parseStorage(text, "alias.sto");
  EXPECT_EQ(t.getNumRows(), 2);
  EXPECT_EQ(t.getValue(1, 1), 4.0);
  const Table u = parseStorage("x\ndatarows 1\ndatacolumns=2\nversion=1\nendheader\ntime y\n5 6",
                               "aliases.sto");  // no newline at the end
  EXPECT_EQ(u.getValue(0, 0), 6.0);
}

TEST(StorageReadTest, ReadsNaNInfinityAndNegativeZero) {
  const std::string text =
      "special\nversion=1\nnRows=1\nnColumns=9\nendheader\n"
      "time\ta\tb\tc\td\te\tf\tg\th\n"
      "0\tnan\tNaN\t-nan\tinf\tInfinity\t-Infinity\t-0\t+1.5\n";
  const Table t = parseStorage(text, "special.sto");
  EXPECT_TRUE(std::isnan(t.getValue(0, 0)));
  EXPECT_TRUE(std::isnan(t.getValue(0, 1)));
  EXPECT_TRUE(std::isnan(t.getValue(0, 2)));
  EXPECT_EQ(t.getValue(0, 3), HUGE_VAL);
  EXPECT_EQ(t.getValue(0, 4), HUGE_VAL);
  EXPECT_EQ(t.getValue(0, 5), -HUGE_VAL);
  EXPECT_EQ(t.getValue(0, 6), 0.0);
  EXPECT_TRUE(std::signbit(t.getValue(0, 6)));
  EXPECT_EQ(t.getValue(0, 7), 1.5);
  // And they are written as printf writes them.
  const std::string written = formatStorage(t);
  EXPECT_CONTAINS(written, "\t             nan\t             nan\t            -nan\t");
  EXPECT_CONTAINS(written,
                  "\t             inf\t             inf\t            -inf\t     -0.00000000");
}

// ---- One test per error ----

TEST(StorageErrorTest, EmptyFile) {
  EXPECT_CONTAINS(getParseError("", "e.sto"), "e.sto: the file is empty");
  EXPECT_CONTAINS(getParseError("\n  \r\n\t", "e.sto"), "e.sto: the file is empty");
  EXPECT_CONTAINS(getErrorMessage([] { readStorage("/nonexistent/x.sto"); }), "/nonexistent/x.sto");
}

TEST(StorageErrorTest, MissingEndheader) {
  std::string text = makeLegacy();
  text.erase(text.find("endheader\n"), 10);
  const std::string msg = getParseError(text, "noend.sto");
  EXPECT_CONTAINS(msg, "noend.sto:8:");  // the last line
  EXPECT_CONTAINS(msg, "without an 'endheader' line");
  EXPECT_CONTAINS(msg, "Line 6 looks like the column labels");
}

TEST(StorageErrorTest, TruncatedFiles) {
  const std::string text = makeLegacy();
  std::string msg = getParseError(text.substr(0, text.find("inDegrees")), "cut.sto");
  EXPECT_CONTAINS(msg, "cut.sto:4:");
  EXPECT_CONTAINS(msg, "truncated");
  msg = getParseError(text.substr(0, text.find("time")), "cut.sto");
  EXPECT_CONTAINS(msg, "cut.sto:6: the file ends after 'endheader' (line 6) without column labels");
  msg = getParseError(text.substr(0, text.size() - 5), "cut.sto");
  EXPECT_CONTAINS(msg, "cut.sto:9: this row has 2 values but 3 were expected");
  msg = getParseError(text.substr(0, text.find("1\t10")), "cut.sto");
  EXPECT_CONTAINS(msg, "the file ends after 1 data rows but nRows (line 3) says 2");
  EXPECT_CONTAINS(msg, "truncated");
}

TEST(StorageErrorTest, MissingNRowsOrNColumnsInALegacyFile) {
  std::string text = makeLegacy();
  text.erase(text.find("nRows=2\n"), 8);
  std::string msg = getParseError(text, "nr.sto");
  EXPECT_CONTAINS(msg, "nr.sto:5:");
  EXPECT_CONTAINS(msg, "no nRows line");
  text = makeLegacy();
  text.erase(text.find("nColumns=3\n"), 11);
  msg = getParseError(text, "nc.sto");
  EXPECT_CONTAINS(msg, "nc.sto:5:");
  EXPECT_CONTAINS(msg, "no nColumns line");
  EXPECT_CONTAINS(getParseError(makeLegacy(2, "nRows=lots\n"), "bad.sto"),
                  "bad.sto:6: nRows 'lots' is not a whole number");
}

TEST(StorageErrorTest, RowsWithTooFewOrTooManyValues) {
  std::string text = makeLegacy();
  text.replace(text.find("1\t10\t100"), 8, "1\t10");
  std::string msg = getParseError(text, "few.sto");
  EXPECT_CONTAINS(msg, "few.sto:9: this row has 2 values but 3 were expected (time and 2 columns");
  text = makeLegacy();
  text.replace(text.find("1\t10\t100"), 8, "1\t10\t100\t1000");
  msg = getParseError(text, "many.sto");
  EXPECT_CONTAINS(msg, "many.sto:9: this row has 4 values but 3 were expected");
}

TEST(StorageErrorTest, NonNumericValue) {
  std::string text = makeLegacy();
  text.replace(text.find("1\t10\t100"), 8, "1\t10\tx100");
  std::string msg = getParseError(text, "nan.sto");
  EXPECT_CONTAINS(msg, "nan.sto:9: the value 'x100' in column 'b' is not a number");
  text = makeLegacy();
  text.replace(text.find("1\t10\t100"), 1, "one");
  EXPECT_CONTAINS(getParseError(text, "t.sto"), "t.sto:9: the value 'one' in column 'time'");
  text = makeLegacy();
  text.replace(text.find("1\t10\t100"), 1, "nan");
  EXPECT_CONTAINS(getParseError(text, "t.sto"), "t.sto:9: the time 'nan' is not finite");
  text = makeLegacy();
  text.replace(text.find("1\t10\t100"), 8, "1\t1e999\t100");
  EXPECT_CONTAINS(getParseError(text, "big.sto"), "'1e999' in column 'a' is too large");
}

TEST(StorageErrorTest, FewerOrMoreRowsThanNRows) {
  std::string text = makeLegacy(2);
  text.replace(text.find("nRows=2"), 7, "nRows=5");
  std::string msg = getParseError(text, "rows.sto");
  EXPECT_CONTAINS(msg, "rows.sto:9: the file ends after 2 data rows but nRows (line 3) says 5");
  text.replace(text.find("nRows=5"), 7, "nRows=1");
  msg = getParseError(text, "rows.sto");
  EXPECT_CONTAINS(msg, "rows.sto:9: a data row after the 1 rows that nRows (line 3) announces");
}

TEST(StorageErrorTest, LabelLineThatDoesNotStartWithTime) {
  std::string text = makeLegacy();
  text.replace(text.find("time\ta\tb"), 8, "t\ta\tb");
  std::string msg = getParseError(text, "lab.sto");
  EXPECT_CONTAINS(msg, "lab.sto:7: the column labels must start with 'time' (found 't')");
  text = makeLegacy();
  text.replace(text.find("time\ta\tb"), 8, "a\ttime\tb");
  EXPECT_CONTAINS(getParseError(text, "lab.sto"), "'time' is column 2 of the label line");
  EXPECT_CONTAINS(getParseError("x\nversion=3\nendheader\nframe\ta\n0\t1\n", "v3.sto"),
                  "v3.sto:4: the column labels must start with 'time'");
}

TEST(StorageErrorTest, NColumnsDisagreesWithTheLabels) {
  std::string text = makeLegacy();
  text.replace(text.find("nColumns=3"), 10, "nColumns=4");
  const std::string msg = getParseError(text, "nc.sto");
  EXPECT_CONTAINS(msg, "nc.sto:7: the header says nColumns=4 (line 4) but this label line has 3");
}

// ---- Robustness ----

void expectParsesOrThrowsError(const std::string& text, const std::string& path) {
  try {
    const Table t = parseStorage(text, path);
    EXPECT_EQ(static_cast<size_t>(t.getNumRows()), t.getTimes().size());
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "unexpected exception " << e.what() << " for input of " << text.size()
                  << " bytes";
  }
}

TEST(StorageRobustnessTest, EveryPrefixOfRealFiles) {
  for (const char* file : {kIkErrors, kIkMotion, kFdDegrees}) {
    const std::string text = test::readFile(test::getSharedPath(file));
    const size_t limit = text.size();
    for (size_t n = 0; n <= limit; n += (n < 2500 ? 1 : std::max<size_t>(97, limit / 400))) {
      try {
        parseStorage(text.substr(0, n), "prefix.sto");
        // Only the whole file, or one cut inside its last number, reads.
        EXPECT_GT(n, text.size() - 20) << file;
      } catch (const Error& e) {
        EXPECT_CONTAINS(e.what(), "prefix.sto");
      } catch (const std::exception& e) {
        ADD_FAILURE() << file << " prefix " << n << ": " << e.what();
      }
    }
  }
}

TEST(StorageRobustnessTest, GarbageAndMutatedInput) {
  std::mt19937 rng(99);
  std::uniform_int_distribution<int> byte(0, 255);
  for (int i = 0; i < 300; ++i) {
    std::string s(static_cast<size_t>(i * 7), '\0');
    for (char& c : s) c = static_cast<char>(byte(rng));
    expectParsesOrThrowsError(s, "garbage.sto");
    expectParsesOrThrowsError("x\nversion=1\nnRows=1\nnColumns=2\nendheader\ntime a\n" + s,
                              "garbage.mot");
    expectParsesOrThrowsError("x\nversion=3\nendheader\ntime\ta\n" + s, "garbage3.sto");
  }
  const std::string base = test::readFile(test::getSharedPath(kIkMotion));
  const char alphabet[] = "\t\n\r =0123456789.-+eEnNaIiF#time";
  std::uniform_int_distribution<size_t> pos(0, base.size() - 1);
  std::uniform_int_distribution<size_t> pick(0, sizeof(alphabet) - 2);
  for (int i = 0; i < 400; ++i) {
    std::string s = base;
    for (int k = 0; k < 1 + i % 5; ++k) s[pos(rng)] = alphabet[pick(rng)];
    expectParsesOrThrowsError(s, "mutated.sto");
  }
  for (const char* s : {"endheader", "endheader\n", "x\nendheader\ntime", "nRows=99999999999",
                        "x\nnRows=2000000000\nnColumns=2000000000\nendheader\ntime a\n0 1\n",
                        "x\nversion=999999999999\nendheader\n", "=\n=\n=\nendheader\n"})
    expectParsesOrThrowsError(s, "odd.sto");
}

// Format and parse times of this table: bench/io_bench (BM_StorageRoundTrip).
TEST(StorageLargeTableTest, HundredThousandRowsRoundTrip) {
  Table t;
  std::vector<std::string> labels;
  for (int c = 0; c < 46; ++c) labels.push_back("c" + std::to_string(c));
  t.setLabels(labels);
  t.reserveRows(100000);
  std::vector<double> row(46);
  for (int r = 0; r < 100000; ++r) {
    for (int c = 0; c < 46; ++c) row[c] = std::sin(r * 0.001 + c);
    t.appendRow(r * 0.001, row);
  }
  StorageWriteOptions options;
  options.precision = 16;
  const std::string text = formatStorage(t, options);
  const Table back = parseStorage(text, "big.sto");
  EXPECT_EQ(back.getNumRows(), 100000);
  EXPECT_EQ(back.getLabels(), labels);
  EXPECT_NEAR(back.getValue(99999, 45), t.getValue(99999, 45), 1e-16);
  EXPECT_NEAR(back.getValue(50000, 7), t.getValue(50000, 7), 1e-16);
}

TEST(StorageLocaleTest, ReadsAndWritesTheSameUnderADecimalCommaLocale) {
  const std::string original = test::readFile(test::getSharedPath(kIkMotion));
  const test::CommaLocale locale;
  KINESIM_REQUIRE_COMMA_LOCALE(locale);
  const Table t = parseStorage(original, "ik.sto");
  EXPECT_EQ(t.getTime(0), -0.03333333);
  EXPECT_EQ(formatStorage(t), original);  // "%16.8lf" would write commas here
}

}  // namespace
}  // namespace kinesim
