// Tests of the .trc reader and writer (core/io/trc.cpp) on OpenSim's tutorial
// files, on small hand-written files for each rule, and on broken input.
#include "core/io/trc.h"

#include <gtest/gtest.h>

#include <clocale>
#include <cmath>
#include <functional>
#include <random>

#include "core/error.h"
#include "support/comma_locale.h"
#include "support/synthetic_trc.h"
#include "support/test_paths.h"

namespace kinesim {
namespace {

const char* const kSwing = "opensim-models/Pipelines/Leg39/leg39_swing.trc";
const char* const kSwingShort = "opensim-models/Pipelines/Leg39/leg39_swing_short.trc";

// The message of the kinesim::Error that `f` throws ("" and a failure if none).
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

std::string getParseError(const std::string& text, const std::string& path = "test.trc") {
  return getErrorMessage([&] { parseTrc(text, path); });
}

#define EXPECT_CONTAINS(text, needle) \
  EXPECT_NE(std::string(text).find(needle), std::string::npos) << "in: " << (text)

// A small valid file in the layout of the reference's example (two markers).
std::string makeHeader(int numFrames = 2, int numMarkers = 2, const std::string& units = "mm") {
  std::string s = "PathFileType\t4\t(X/Y/Z)\tdemo.trc\n";
  s += "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\tOrigDataRate\tOrigDataStartFrame\t"
       "OrigNumFrames\n";
  s += "60\t60\t" + std::to_string(numFrames) + "\t" + std::to_string(numMarkers) + "\t" + units +
       "\t60\t1\t" + std::to_string(numFrames) + "\n";
  s += "Frame#\tTime\tM1\t\t\tM2\t\t\n";
  s += "\t\tX1\tY1\tZ1\tX2\tY2\tZ2\n\n";
  return s;
}

bool isMissing(const Vec3d& p) { return std::isnan(p[0]) && std::isnan(p[1]) && std::isnan(p[2]); }

TEST(TrcReadTest, ReadsTheTutorialSwingTrial) {
  const MarkerData d = readTrc(test::getSharedPath(kSwing));
  EXPECT_EQ(d.getNumFrames(), 28);
  EXPECT_EQ(d.getNumMarkers(), 41);
  EXPECT_EQ(d.markerNames.front(), "R.ASIS");
  EXPECT_EQ(d.markerNames[2], "V.Sacral");
  EXPECT_EQ(d.markerNames.back(), "Top.Head");
  EXPECT_DOUBLE_EQ(d.times.front(), -0.033333333);
  EXPECT_DOUBLE_EQ(d.times.back(), 0.416666667);
  EXPECT_EQ(d.frameNumbers.front(), 1);
  EXPECT_EQ(d.frameNumbers.back(), 28);
  EXPECT_EQ(d.fileUnits, "mm");
  EXPECT_EQ(d.unitsToMetres, 0.001);
  // Line 7: R.ASIS at (-26.4161319, -31.4134824, 132.175779) mm, converted as
  // OpenSim does (times 0.001).
  EXPECT_EQ(d.positions[0][0][0], -26.4161319 * 0.001);
  EXPECT_EQ(d.positions[0][0][1], -31.4134824 * 0.001);
  EXPECT_EQ(d.positions[0][0][2], 132.175779 * 0.001);
  EXPECT_NEAR(d.positions[27][0][0], -0.0259506722, 1e-15);
  EXPECT_EQ(d.metadata.at("NumFrames"), "28");
  EXPECT_EQ(d.metadata.at("Units"), "mm");
  EXPECT_EQ(d.metadata.at("OrigDataStartFrame"), "1");
  EXPECT_EQ(d.getDataRate(), 60.0);
  EXPECT_EQ(d.headerLine.substr(0, 44), "PathFileType\t4\t(X/Y/Z)\tsubject01_walk1.trc\t\t");
  EXPECT_EQ(d.findMarker("L.ASIS"), 1);
  EXPECT_EQ(d.findMarker("Nope"), -1);
  for (const auto& frame : d.positions)
    for (const Vec3d& p : frame) EXPECT_FALSE(std::isnan(p[0]));  // no gaps in this file
  EXPECT_EQ(d.sourcePath, test::getSharedPath(kSwing));
}

TEST(TrcReadTest, ShortTrialIsTheFirst14FramesOfTheFullOne) {
  const MarkerData full = readTrc(test::getSharedPath(kSwing));
  const MarkerData part = readTrc(test::getSharedPath(kSwingShort));
  ASSERT_EQ(part.getNumFrames(), 14);
  EXPECT_DOUBLE_EQ(part.times.back(), 0.183333333);
  for (int f = 0; f < 14; ++f) {
    EXPECT_EQ(part.times[f], full.times[f]);
    EXPECT_EQ(part.positions[f], full.positions[f]);
  }
}

TEST(TrcReadTest, CrlfLineEndingsReadTheSame) {
  const std::string text = test::readFile(test::getSharedPath(kSwing));
  std::string crlf;
  for (char c : text) crlf += (c == '\n') ? std::string("\r\n") : std::string(1, c);
  const MarkerData a = parseTrc(text, "lf.trc");
  const MarkerData b = parseTrc(crlf, "crlf.trc");
  EXPECT_EQ(a.times, b.times);
  EXPECT_EQ(a.positions, b.positions);
  EXPECT_EQ(a.markerNames, b.markerNames);
  EXPECT_EQ(a.headerLine, b.headerLine);
}

TEST(TrcReadTest, NoNewlineAtEndAndByteOrderMarkAreFine) {
  std::string text = makeHeader() + "1\t0\t1\t2\t3\t4\t5\t6\n2\t0.5\t1\t2\t3\t4\t5\t6";
  EXPECT_EQ(parseTrc(text, "a.trc").getNumFrames(), 2);
  EXPECT_EQ(parseTrc("\xEF\xBB\xBF" + text, "a.trc").getNumFrames(), 2);
}

TEST(TrcReadTest, ConvertsEachUnitSpellingToMetres) {
  const std::pair<const char*, double> cases[] = {
      {"mm", 0.001}, {"MM", 0.001}, {"millimeters", 0.001}, {"MILLIMETERS", 0.001},
      {"cm", 0.01},  {"CM", 0.01},  {"centimeters", 0.01},  {"CENTIMETERS", 0.01},
      {"m", 1.0},    {"M", 1.0},    {"meters", 1.0},        {"METERS", 1.0}};
  for (const auto& [units, scale] : cases) {
    const std::string text = makeHeader(1, 2, units) + "1\t0\t10\t20\t30\t1.5\t2.5\t-3.5\n";
    const MarkerData d = parseTrc(text, "u.trc");
    EXPECT_EQ(d.fileUnits, units);
    EXPECT_EQ(d.unitsToMetres, scale) << units;
    EXPECT_EQ(d.positions[0][0][0], 10 * scale) << units;
    EXPECT_EQ(d.positions[0][1][2], -3.5 * scale) << units;
    EXPECT_EQ(getLengthUnitScale(units, "x"), scale);
  }
}

TEST(TrcReadTest, UnknownUnitsNameTheFileAndTheUnit) {
  const std::string msg =
      getParseError(makeHeader(1, 2, "furlongs") + "1\t0\t1\t2\t3\t4\t5\t6\n", "walk.trc");
  EXPECT_CONTAINS(msg, "walk.trc:3:");
  EXPECT_CONTAINS(msg, "'furlongs'");
  EXPECT_CONTAINS(msg, "mm, cm or m");
  const std::string direct = getErrorMessage([] { getLengthUnitScale("inches", "x.trc"); });
  EXPECT_CONTAINS(direct, "x.trc");
  EXPECT_CONTAINS(direct, "'inches'");
}

TEST(TrcReadTest, SameMarkersInMetresAndCentimetresAreEqualPositions) {
  const MarkerData mm = readTrc(test::getSharedPath(kSwing));
  const std::string dir = test::makeOutputDir("trc_units");
  writeTrc(dir + "/swing_m.trc", mm, "m");
  writeTrc(dir + "/swing_cm.trc", mm, "cm");
  const MarkerData m = readTrc(dir + "/swing_m.trc");
  const MarkerData cm = readTrc(dir + "/swing_cm.trc");
  EXPECT_EQ(m.fileUnits, "m");
  EXPECT_EQ(cm.fileUnits, "cm");
  EXPECT_EQ(cm.unitsToMetres, 0.01);
  // The files really hold different numbers: 0.0264... m and 2.64... cm.
  EXPECT_NE(test::readFile(dir + "/swing_m.trc").find("\t-0.0264161319"), std::string::npos);
  EXPECT_NE(test::readFile(dir + "/swing_cm.trc").find("\t-2.64161319"), std::string::npos);
  for (int f = 0; f < mm.getNumFrames(); ++f)
    for (int k = 0; k < mm.getNumMarkers(); ++k)
      for (int c = 0; c < 3; ++c) {
        const double ref = mm.positions[f][k][c];
        EXPECT_NEAR(m.positions[f][k][c], ref, 1e-15 * std::fabs(ref) + 1e-18);
        EXPECT_NEAR(cm.positions[f][k][c], ref, 1e-15 * std::fabs(ref) + 1e-18);
      }
}

TEST(TrcMissingMarkerTest, GapInTheMiddleOfARowIsNaN) {
  // The reference's own example: M1 missing in frame 2.
  const std::string text =
      makeHeader() + "1\t0\t10.0\t20.0\t30.0\t1\t2\t3\n2\t0.016666667\t\t\t\t1.1\t2.1\t3.1\n";
  const MarkerData d = parseTrc(text, "gap.trc");
  ASSERT_EQ(d.getNumFrames(), 2);
  EXPECT_FALSE(isMissing(d.positions[0][0]));
  EXPECT_TRUE(isMissing(d.positions[1][0]));
  EXPECT_EQ(d.positions[1][1][0], 1.1 * 0.001);
}

TEST(TrcMissingMarkerTest, GapAtTheEndOfARowIsNaNEvenOneFieldShort) {
  // "...3\t\t\t": the last marker's three empty fields, of which the tab rule
  // leaves only two. OpenSim rejects this row; we read M2 as missing.
  const std::string text = makeHeader() + "1\t0\t1\t2\t3\t4\t5\t6\n2\t0.5\t1\t2\t3\t\t\t\n";
  const MarkerData d = parseTrc(text, "trailing.trc");
  ASSERT_EQ(d.getNumFrames(), 2);
  EXPECT_FALSE(isMissing(d.positions[1][0]));
  EXPECT_TRUE(isMissing(d.positions[1][1]));
  // OpenSim's writer puts a tab after every value, so its gap has all three.
  const MarkerData e = parseTrc(
      makeHeader() + "1\t0\t1\t2\t3\t4\t5\t6\t\n2\t0.5\t1\t2\t3\t\t\t\t\n", "trailing2.trc");
  EXPECT_TRUE(isMissing(e.positions[1][1]));
  EXPECT_FALSE(isMissing(e.positions[0][1]));
}

TEST(TrcMissingMarkerTest, NaNTextOrAnyEmptyComponentMakesTheWholeMarkerMissing) {
  const std::string text = makeHeader(4, 2) +
                           "1\t0\tNaN\tNaN\tNaN\t4\t5\t6\n"
                           "2\t1\t1\tnan\t3\t4\t5\t6\n"
                           "3\t2\t1\t2\t3\t4\t\t6\n"
                           "4\t3\t-nan\t2\t3\t4\t5\tNAN\n";
  const MarkerData d = parseTrc(text, "nan.trc");
  EXPECT_TRUE(isMissing(d.positions[0][0]));
  EXPECT_FALSE(isMissing(d.positions[0][1]));
  EXPECT_TRUE(isMissing(d.positions[1][0]));
  EXPECT_FALSE(isMissing(d.positions[2][0]));
  EXPECT_TRUE(isMissing(d.positions[2][1]));
  EXPECT_TRUE(isMissing(d.positions[3][0]));
  EXPECT_TRUE(isMissing(d.positions[3][1]));
}

TEST(TrcMissingMarkerTest, MissingMarkersRoundTripAsEmptyFields) {
  const std::string text = makeHeader(3, 2) +
                           "1\t0\t\t\t\t4\t5\t6\n"
                           "2\t1\t1\t2\t3\t\t\t\n"
                           "3\t2\t1\t2\t3\t4\t5\t6\n";
  const MarkerData d = parseTrc(text, "gaps.trc");
  const std::string path = test::makeOutputDir("trc_gaps") + "/gaps.trc";
  writeTrc(path, d, "mm");
  const std::string written = test::readFile(path);
  EXPECT_NE(written.find("\n1\t0\t\t\t\t4\t5\t6\t\n"), std::string::npos) << written;
  EXPECT_NE(written.find("\n2\t1\t1\t2\t3\t\t\t\t\n"), std::string::npos) << written;
  const MarkerData back = readTrc(path);
  EXPECT_TRUE(isMissing(back.positions[0][0]));
  EXPECT_TRUE(isMissing(back.positions[1][1]));
  EXPECT_EQ(back.positions[2], d.positions[2]);
}

TEST(TrcWriteTest, RoundTripsTheTutorialFile) {
  const MarkerData d = readTrc(test::getSharedPath(kSwing));
  const std::string path = test::makeOutputDir("trc_roundtrip") + "/swing.trc";
  writeTrc(path, d);  // mm, as the original
  const MarkerData back = readTrc(path);
  EXPECT_EQ(back.markerNames, d.markerNames);
  EXPECT_EQ(back.times, d.times);
  EXPECT_EQ(back.headerLine, d.headerLine);
  EXPECT_EQ(back.metadata, d.metadata);  // all 8 values as in the original
  ASSERT_EQ(back.getNumFrames(), d.getNumFrames());
  for (int f = 0; f < d.getNumFrames(); ++f)
    for (int k = 0; k < d.getNumMarkers(); ++k)
      for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(back.positions[f][k][c], d.positions[f][k][c],
                    1e-15 * std::fabs(d.positions[f][k][c]));
}

TEST(TrcWriteTest, WritesOpenSimsLayout) {
  MarkerData d;
  d.markerNames = {"A", "B"};
  d.times = {0.0, 0.01};
  d.positions = {{Vec3d{0.001, 0.002, 0.003}, Vec3d{1, 2, 3}},
                 {Vec3d{0.5, -0.25, 0}, Vec3d{0.125, 0, -1}}};
  d.metadata["DataRate"] = "100";
  const std::string path = test::makeOutputDir("trc_layout") + "/layout.trc";
  writeTrc(path, d, "mm");
  const std::string expected =
      "PathFileType\t4\t(X/Y/Z)\tlayout.trc\n"
      "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\tOrigDataRate\tOrigDataStartFrame\t"
      "OrigNumFrames\n"
      "100\t100\t2\t2\tmm\t100\t0\t2\n"
      "Frame#\tTime\tA\t\t\tB\t\t\t\n"
      "\t\tX1\tY1\tZ1\tX2\tY2\tZ2\t\n"
      "\n"
      "1\t0\t1\t2\t3\t1000\t2000\t3000\t\n"
      "2\t0.01\t500\t-250\t0\t125\t0\t-1000\t\n";
  EXPECT_EQ(test::readFile(path), expected);
}

TEST(TrcWriteTest, DerivesDataRateAndRejectsBadInput) {
  MarkerData d;
  d.markerNames = {"A"};
  d.times = {0.0, 0.5, 1.0};
  d.positions.assign(3, {Vec3d{0, 0, 0}});
  const std::string dir = test::makeOutputDir("trc_write_errors");
  writeTrc(dir + "/rate.trc", d, "m");
  EXPECT_EQ(readTrc(dir + "/rate.trc").getDataRate(), 2.0);
  EXPECT_CONTAINS(getErrorMessage([&] { writeTrc(dir + "/u.trc", d, "feet"); }), "'feet'");
  MarkerData bad = d;
  bad.positions[1].clear();
  EXPECT_CONTAINS(getErrorMessage([&] { writeTrc(dir + "/b.trc", bad, "m"); }), "frame 2");
  bad = d;
  bad.markerNames = {"has space"};
  EXPECT_CONTAINS(getErrorMessage([&] { writeTrc(dir + "/c.trc", bad, "m"); }), "marker name");
}

// ---- One test per error ----

TEST(TrcErrorTest, EmptyFile) {
  EXPECT_CONTAINS(getParseError("", "empty.trc"), "empty.trc: the file is empty");
  EXPECT_CONTAINS(getParseError("\n \n\t\n", "blank.trc"), "blank.trc: the file is empty");
  EXPECT_CONTAINS(getErrorMessage([] { readTrc("/nonexistent/dir/x.trc"); }),
                  "/nonexistent/dir/x.trc");
}

// Found by fuzzing (fuzz/regressions/trc/): a zero byte inside a marker name
// was kept, and writeTrc then wrote a file readTrc refuses.
TEST(TrcErrorTest, ZeroByteIsRefusedWithItsLine) {
  std::string text = makeHeader();
  text[text.find("M1") + 1] = '\0';
  const std::string msg = getParseError(text, "zero.trc");
  EXPECT_CONTAINS(msg, "zero.trc:4:");
  EXPECT_CONTAINS(msg, "zero byte");
}

TEST(TrcErrorTest, FirstLineIsNotPathFileType) {
  const std::string msg = getParseError("Hello\tworld\n", "bad.trc");
  EXPECT_CONTAINS(msg, "bad.trc:1:");
  EXPECT_CONTAINS(msg, "PathFileType");
  EXPECT_CONTAINS(msg, "'Hello'");
}

TEST(TrcErrorTest, WrongHeaderKeys) {
  std::string text = makeHeader();
  text.replace(text.find("NumFrames"), 9, "NumFrame");
  const std::string msg = getParseError(text, "keys.trc");
  EXPECT_CONTAINS(msg, "keys.trc:2:");
  EXPECT_CONTAINS(msg, "header key 3 is 'NumFrame', expected 'NumFrames'");
  std::string fewer = makeHeader();
  fewer.replace(fewer.find("\tOrigNumFrames"), 14, "");
  EXPECT_CONTAINS(getParseError(fewer, "keys.trc"), "found 7 fields");
}

TEST(TrcErrorTest, ValueCountDiffersFromKeyCount) {
  std::string text = makeHeader();
  text.replace(text.find("\t60\t1\t2\n"), 8, "\t60\t1\n");
  const std::string msg = getParseError(text, "values.trc");
  EXPECT_CONTAINS(msg, "values.trc:3:");
  EXPECT_CONTAINS(msg, "found 7 values for the 8 header keys");
}

TEST(TrcErrorTest, NumMarkersDisagreesWithTheNameLine) {
  const std::string msg = getParseError(makeHeader(2, 3), "nm.trc");
  EXPECT_CONTAINS(msg, "nm.trc:4:");
  EXPECT_CONTAINS(msg, "2 marker names but NumMarkers (line 3) is 3");
  std::string notNumber = makeHeader();
  notNumber.replace(notNumber.find("\t2\tmm"), 5, "\ttwo\tmm");
  EXPECT_CONTAINS(getParseError(notNumber, "nm.trc"), "NumMarkers 'two' is not a whole number");
}

TEST(TrcErrorTest, NameLineWithoutFrameAndTime) {
  std::string text = makeHeader();
  text.replace(text.find("Frame#"), 6, "Frame");
  EXPECT_CONTAINS(getParseError(text, "ft.trc"), "ft.trc:4: the marker-name line must start");
}

TEST(TrcErrorTest, BadComponentLabels) {
  std::string text = makeHeader();
  text.replace(text.find("Y2"), 2, "Y3");
  std::string msg = getParseError(text, "xyz.trc");
  EXPECT_CONTAINS(msg, "xyz.trc:5:");
  EXPECT_CONTAINS(msg, "component label 5 is 'Y3', expected 'Y2'");
  text = makeHeader();
  text.replace(text.find("\tZ2"), 3, "");
  msg = getParseError(text, "xyz.trc");
  EXPECT_CONTAINS(msg, "found 5 component labels, expected 6");
}

TEST(TrcErrorTest, RowWithTheWrongNumberOfFields) {
  const std::string text = makeHeader() + "1\t0\t1\t2\t3\t4\t5\t6\n2\t0.5\t1\t2\t3\t4\t5\n";
  const std::string msg = getParseError(text, "row.trc");
  EXPECT_CONTAINS(msg, "row.trc:8:");
  EXPECT_CONTAINS(msg, "this row has 7 fields but 8 were expected");
  const std::string longer = makeHeader() + "1\t0\t1\t2\t3\t4\t5\t6\t7\n2\t0.5\t1\t2\t3\t4\t5\t6\n";
  EXPECT_CONTAINS(getParseError(longer, "row.trc"), "row.trc:7: this row has 9 fields");
}

TEST(TrcErrorTest, NumFramesDisagreesWithTheRows) {
  const std::string text = makeHeader(3) + "1\t0\t1\t2\t3\t4\t5\t6\n2\t0.5\t1\t2\t3\t4\t5\t6\n";
  const std::string msg = getParseError(text, "frames.trc");
  EXPECT_CONTAINS(msg, "frames.trc:3:");
  EXPECT_CONTAINS(msg, "NumFrames in the header is 3 but the file has 2 data rows");
  EXPECT_CONTAINS(msg, "fix NumFrames");
}

TEST(TrcErrorTest, NonNumericTime) {
  const std::string text = makeHeader() + "1\t0\t1\t2\t3\t4\t5\t6\n2\tlater\t1\t2\t3\t4\t5\t6\n";
  const std::string msg = getParseError(text, "time.trc");
  EXPECT_CONTAINS(msg, "time.trc:8:");
  EXPECT_CONTAINS(msg, "the time 'later' is not a number");
  const std::string nanTime = makeHeader() + "1\tnan\t1\t2\t3\t4\t5\t6\n2\t1\t1\t2\t3\t4\t5\t6\n";
  EXPECT_CONTAINS(getParseError(nanTime, "time.trc"), "time.trc:7: the time 'nan'");
}

TEST(TrcErrorTest, TimesThatDoNotIncrease) {
  const std::string dup = makeHeader() + "1\t0.5\t1\t2\t3\t4\t5\t6\n2\t0.5\t1\t2\t3\t4\t5\t6\n";
  std::string msg = getParseError(dup, "dup.trc");
  EXPECT_CONTAINS(msg, "dup.trc:8:");
  EXPECT_CONTAINS(msg, "is not after the time of the previous row (line 7, '0.5')");
  const std::string back = makeHeader() + "1\t0.5\t1\t2\t3\t4\t5\t6\n2\t0.25\t1\t2\t3\t4\t5\t6\n";
  msg = getParseError(back, "back.trc");
  EXPECT_CONTAINS(msg, "back.trc:8: the time '0.25' is not after");
}

TEST(TrcErrorTest, DuplicateMarkerNames) {
  std::string text = makeHeader();
  text.replace(text.find("M2"), 2, "M1");
  const std::string msg = getParseError(text, "names.trc");
  EXPECT_CONTAINS(msg, "names.trc:4:");
  EXPECT_CONTAINS(msg, "marker 'M1' appears twice (markers 1 and 2)");
}

TEST(TrcErrorTest, NonNumericOrInfiniteMarkerValue) {
  const std::string text = makeHeader(1) + "1\t0\t1\t2\t3\t4\tabc\t6\n";
  const std::string msg = getParseError(text, "v.trc");
  EXPECT_CONTAINS(msg, "v.trc:7:");
  EXPECT_CONTAINS(msg, "'abc' of marker 'M2' (Y) is not a number");
  EXPECT_CONTAINS(getParseError(makeHeader(1) + "1\t0\t1e999\t2\t3\t4\t5\t6\n", "v.trc"),
                  "'1e999' of marker 'M1' (X) is infinite or too large");
  // Tiny values are fine (they underflow to zero).
  EXPECT_EQ(parseTrc(makeHeader(1) + "1\t0\t1e-999\t2\t3\t4\t5\t6\n", "v.trc").positions[0][0][0],
            0.0);
}

TEST(TrcErrorTest, TruncatedFiles) {
  const std::string full = makeHeader() + "1\t0\t1\t2\t3\t4\t5\t6\n2\t0.5\t1\t2\t3\t4\t5\t6\n";
  // Cut in the header: the message says what line was expected.
  std::string msg = getParseError(full.substr(0, full.find("Frame#")), "cut.trc");
  EXPECT_CONTAINS(msg, "cut.trc:3:");
  EXPECT_CONTAINS(msg, "expected the marker-name line");
  EXPECT_CONTAINS(msg, "truncated");
  // Cut in the middle of the last row.
  msg = getParseError(full.substr(0, full.size() - 4), "cut.trc");
  EXPECT_CONTAINS(msg, "cut.trc:8: this row has 6 fields");
  EXPECT_CONTAINS(msg, "truncated");
  // Cut at the end of a row: NumFrames says more.
  msg = getParseError(full.substr(0, full.find("2\t0.5")), "cut.trc");
  EXPECT_CONTAINS(msg, "NumFrames in the header is 2 but the file has 1 data rows");
}

// ---- Robustness ----

// Parsing must end in a MarkerData or a kinesim::Error, never a crash, hang
// or another exception.
void expectParsesOrThrowsError(const std::string& text) {
  try {
    const MarkerData d = parseTrc(text, "fuzz.trc");
    EXPECT_EQ(d.positions.size(), d.times.size());
  } catch (const Error&) {
  } catch (const std::exception& e) {
    ADD_FAILURE() << "unexpected exception " << e.what() << " for input of " << text.size()
                  << " bytes";
  }
}

TEST(TrcRobustnessTest, EveryPrefixOfARealFile) {
  // Every length up to 3000 bytes (the header and first rows), then every
  // 13th. A prefix either fails with a message naming the file or, when the
  // cut falls inside the last number of the last row, parses (a file need
  // not end in a newline).
  const std::string text = test::readFile(test::getSharedPath(kSwingShort));
  int parsed = 0;
  for (size_t n = 0; n <= text.size(); n += (n < 3000 ? 1 : 13)) {
    try {
      parseTrc(text.substr(0, n), "prefix.trc");
      ++parsed;
      EXPECT_GT(n, text.size() - 12);
    } catch (const Error& e) {
      EXPECT_CONTAINS(e.what(), "prefix.trc");
    } catch (const std::exception& e) {
      ADD_FAILURE() << "prefix of " << n << " bytes: " << e.what();
    }
  }
  EXPECT_NO_THROW(parseTrc(text, "whole.trc"));
}

TEST(TrcRobustnessTest, GarbageAndMutatedInput) {
  std::mt19937 rng(12345);
  std::uniform_int_distribution<int> byte(0, 255);
  for (int i = 0; i < 300; ++i) {
    std::string s(static_cast<size_t>(i * 7), '\0');
    for (char& c : s) c = static_cast<char>(byte(rng));
    expectParsesOrThrowsError(s);
    expectParsesOrThrowsError(makeHeader() + s);
  }
  // Random byte changes to a real file, from a small alphabet that keeps the
  // structure mostly intact, so the row parser is exercised.
  const std::string base = test::readFile(test::getSharedPath(kSwingShort));
  const char alphabet[] = "\t\n\r 0123456789.-+eEnNaIiF#X";
  std::uniform_int_distribution<size_t> pos(0, base.size() - 1);
  std::uniform_int_distribution<size_t> pick(0, sizeof(alphabet) - 2);
  for (int i = 0; i < 400; ++i) {
    std::string s = base;
    for (int k = 0; k < 1 + i % 5; ++k) s[pos(rng)] = alphabet[pick(rng)];
    expectParsesOrThrowsError(s);
  }
  // Odd but small inputs.
  for (const char* s : {"PathFileType", "PathFileType\n", "PathFileType\n\n\n\n\n\n\n", "\n\n\n",
                        "\0\0\0", "PathFileType\r\r\r\n"})
    expectParsesOrThrowsError(s);
  expectParsesOrThrowsError(makeHeader(1, 2) + "\n\n\n");
  expectParsesOrThrowsError(makeHeader(1, 2) + std::string(100000, '\t'));
  std::string huge = makeHeader(1, 2);
  huge.replace(huge.find("60\t60\t1\t2"), 9, "60\t60\t99999999999999999999\t2");
  expectParsesOrThrowsError(huge);
  huge = makeHeader(1, 2);
  huge.replace(huge.find("60\t60\t1\t2"), 9, "60\t60\t2000000000\t2000000000");
  expectParsesOrThrowsError(huge);
}

// The parse time of this file: bench/io_bench (BM_ParseTrc).
TEST(TrcLargeFileTest, HundredThousandFramesRead) {
  // 100,000 frames of 41 markers (12.3 million numbers, about 100 MB of text).
  const int frames = 100000;
  const int markers = 41;
  const std::string text = test::makeSyntheticTrcText(frames, markers);
  const MarkerData d = parseTrc(text, "big.trc");
  EXPECT_EQ(d.getNumFrames(), frames);
  EXPECT_EQ(d.getNumMarkers(), markers);
  EXPECT_NEAR(d.positions[frames - 1][markers - 1][2],
              test::getSyntheticTrcValue(frames - 1, 3 * markers - 1) * 0.001, 1e-9);
}

TEST(TrcLocaleTest, ReadsAndWritesTheSameUnderADecimalCommaLocale) {
  const test::CommaLocale locale;
  KINESIM_REQUIRE_COMMA_LOCALE(locale);
  const MarkerData d = readTrc(test::getSharedPath(kSwing));
  EXPECT_EQ(d.positions[0][0][0], -26.4161319 * 0.001);
  const std::string path = test::makeOutputDir("trc_locale") + "/swing.trc";
  writeTrc(path, d);
  EXPECT_EQ(test::readFile(path).find(','), std::string::npos);
  EXPECT_EQ(readTrc(path).times, d.times);
}

}  // namespace
}  // namespace kinesim
