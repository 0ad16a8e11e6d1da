// The coordinate preparation against analytic signals: speeds and
// accelerations from the quintic spline, the filter's effect on a sine below
// and above the cutoff, the degree conversion, and clear errors for unusable
// motions.
#include "tools/id/coordinate_motion.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "id_test_util.h"
#include "support/test_paths.h"

namespace kinesim {
namespace {

const std::array<double, 2> kAll = {-INFINITY, INFINITY};

struct Sample {
  double q, u, udot;
};

Sample at(const CoordinateTrajectories& m, double t) {
  Sample s{};
  m.evaluate(t, &s.q, &s.u, &s.udot);
  return s;
}

TEST(CoordinateMotion, QuadraticIsDifferentiatedExactly) {
  // GCVSPL's natural quintic reproduces polynomials up to degree 2 exactly.
  const auto model = test::loadPendulum();
  auto q = [](double t) { return 0.3 + 0.5 * t - 1.2 * t * t; };
  const Table motion = test::makeSwingMotion(q, 0, 0.02, 30, false);
  const CoordinateTrajectories m = prepareCoordinateTrajectories(*model, motion, -1, kAll, "q");
  ASSERT_EQ(m.times.size(), 30u);
  EXPECT_TRUE(m.fromMotion[0]);
  for (double t : {0.0, 0.013, 0.3, 0.58}) {
    const Sample s = at(m, t);
    EXPECT_NEAR(s.q, q(t), 1e-12) << t;
    EXPECT_NEAR(s.u, 0.5 - 2.4 * t, 1e-10) << t;
    EXPECT_NEAR(s.udot, -2.4, 1e-8) << t;
  }
}

TEST(CoordinateMotion, CubicHasItsKnownSecondDerivativeAwayFromTheEnds) {
  const auto model = test::loadPendulum();
  auto q = [](double t) { return t * t * t; };
  const Table motion = test::makeSwingMotion(q, -1, 0.02, 101, false);
  const CoordinateTrajectories m = prepareCoordinateTrajectories(*model, motion, -1, kAll, "q");
  for (double t = -0.6; t <= 0.6; t += 0.05) {
    const Sample s = at(m, t);
    EXPECT_NEAR(s.u, 3 * t * t, 1e-7) << t;
    EXPECT_NEAR(s.udot, 6 * t, 1e-5) << t;
  }
}

TEST(CoordinateMotion, SineBelowTheCutoffKeepsItsDerivatives) {
  // 1 Hz at 100 Hz sampling, 6 Hz cutoff: gain 0.99998.
  const auto model = test::loadPendulum();
  const double w = 2 * M_PI;
  auto q = [&](double t) { return 0.5 * std::sin(w * t); };
  const Table motion = test::makeSwingMotion(q, 0, 0.01, 201, false);
  const CoordinateTrajectories m = prepareCoordinateTrajectories(*model, motion, 6, kAll, "q");
  EXPECT_TRUE(m.filtered);
  EXPECT_FALSE(m.resampled);
  EXPECT_EQ(m.preparedRows, 201 + 2 * 100);
  // With the default (infinite) time range the padded rows are solved too,
  // as in OpenSim: times run past both ends of the motion.
  EXPECT_EQ(static_cast<int>(m.times.size()), m.preparedRows);
  EXPECT_NEAR(m.times.front(), -1.0, 1e-12);
  EXPECT_NEAR(m.times.back(), 3.0, 1e-12);
  for (double t = 0.3; t < 1.7; t += 0.1) {
    const Sample s = at(m, t);
    EXPECT_NEAR(s.q, q(t), 5e-4) << t;
    EXPECT_NEAR(s.udot, -0.5 * w * w * std::sin(w * t), 0.02) << t;  // peak 19.7
  }
}

TEST(CoordinateMotion, SineAboveTheCutoffIsFilteredOut) {
  // 20 Hz riding on a 1 Hz sine; with a 6 Hz cutoff the 20 Hz part keeps
  // a gain of about 3e-4, so the accelerations are the slow sine's.
  const auto model = test::loadPendulum();
  const double slow = 2 * M_PI, fast = 2 * M_PI * 20;
  auto q = [&](double t) { return 0.5 * std::sin(slow * t) + 0.05 * std::sin(fast * t); };
  const Table motion = test::makeSwingMotion(q, 0, 0.005, 401, false);
  const CoordinateTrajectories filtered =
      prepareCoordinateTrajectories(*model, motion, 6, kAll, "q");
  const CoordinateTrajectories raw = prepareCoordinateTrajectories(*model, motion, -1, kAll, "q");
  double worstFiltered = 0, worstRaw = 0;
  for (double t = 0.3; t < 1.7; t += 0.01) {
    const double expected = -0.5 * slow * slow * std::sin(slow * t);
    worstFiltered = std::max(worstFiltered, std::fabs(at(filtered, t).udot - expected));
    worstRaw = std::max(worstRaw, std::fabs(at(raw, t).udot - expected));
  }
  EXPECT_GT(worstRaw, 700);       // 0.05 * (2 pi 20)^2 = 790
  EXPECT_LT(worstFiltered, 0.5);  // 3e-4 of 790, plus the slow sine's 2e-5
  std::printf("20 Hz on 1 Hz: acceleration error %.3g rad/s^2 unfiltered, %.3g with 6 Hz\n",
              worstRaw, worstFiltered);
}

TEST(CoordinateMotion, DegreesAreConvertedOnceAndOnlyForRotations) {
  OsimReadOptions o;
  o.findMeshes = false;
  o.logWarnings = false;
  const auto leg = loadModel(test::getSharedPath("reference/leg39_id/leg39.osim"), o);
  const int knee = leg->getDescription().findCoordinate("knee_angle_r");
  const int tx = leg->getDescription().findCoordinate("pelvis_tx");
  auto make = [](bool degrees) {
    Table t({"knee_angle_r", "pelvis_tx"});
    t.setInDegrees(degrees);
    for (int i = 0; i < 10; ++i) {
      const double rad = -0.5 + 0.01 * i;
      t.appendRow(i * 0.01, std::vector<double>{degrees ? rad * 180 / M_PI : rad, 0.1});
    }
    return t;
  };
  const CoordinateTrajectories d = prepareCoordinateTrajectories(*leg, make(true), -1, kAll, "d");
  const CoordinateTrajectories r = prepareCoordinateTrajectories(*leg, make(false), -1, kAll, "r");
  for (double t : {0.0, 0.05}) {
    EXPECT_NEAR(d.functions[knee]->calcValue(t), -0.5 + t, 1e-12);
    EXPECT_NEAR(r.functions[knee]->calcValue(t), -0.5 + t, 1e-12);
    EXPECT_NEAR(d.functions[tx]->calcValue(t), 0.1, 1e-12);  // metres stay metres
  }
}

std::string errorOf(const Table& motion, double cutoff = -1, std::array<double, 2> range = kAll) {
  const auto model = test::loadPendulum();
  try {
    prepareCoordinateTrajectories(*model, motion, cutoff, range, "motion.mot");
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(CoordinateMotion, UnusableMotionsGiveClearMessages) {
  auto q = [](double t) { return t; };
  // Too few rows: 6 without a filter, 4 with one.
  const std::string few = errorOf(test::makeSwingMotion(q, 0, 0.1, 5, false));
  EXPECT_NE(few.find("motion.mot: 5 row(s)"), std::string::npos) << few;
  EXPECT_NE(few.find("at least 6 rows"), std::string::npos) << few;
  EXPECT_EQ(errorOf(test::makeSwingMotion(q, 0, 0.1, 4, false), 6), "");
  const std::string fewFiltered = errorOf(test::makeSwingMotion(q, 0, 0.1, 3, false), 6);
  EXPECT_NE(fewFiltered.find("at least 4 rows"), std::string::npos) << fewFiltered;
  // NaN.
  Table nan = test::makeSwingMotion(q, 0, 0.1, 8, false);
  nan.updValue(5, 0) = NAN;
  const std::string n = errorOf(nan);
  EXPECT_NE(n.find("column 'swing' has the value NaN at row 6 (t = 0.5"), std::string::npos) << n;
  // Time going backwards, or repeated.
  Table back = test::makeSwingMotion(q, 0, 0.1, 8, false);
  back.setTime(4, 0.25);
  const std::string b = errorOf(back);
  EXPECT_NE(b.find("time must increase"), std::string::npos) << b;
  EXPECT_NE(b.find("row 5 (t = 0.25)"), std::string::npos) << b;
  Table repeat = test::makeSwingMotion(q, 0, 0.1, 8, false);
  repeat.setTime(3, repeat.getTime(2));
  EXPECT_NE(errorOf(repeat, 6).find("time must increase"), std::string::npos);
  // A time range that misses the data.
  const std::string r = errorOf(test::makeSwingMotion(q, 0, 0.1, 8, false), -1, {2, 3});
  EXPECT_NE(r.find("does not overlap"), std::string::npos) << r;
}

TEST(CoordinateMotion, ColumnsThatNameNoCoordinateAreReported) {
  const auto model = test::loadPendulum();
  Table t({"swing", "elbow", "/jointset/shoulder/swing/speed"});
  for (int i = 0; i < 8; ++i) t.appendRow(0.1 * i, std::vector<double>{0.1, 0.2, 0.3});
  t.setInDegrees(false);
  test::LogCapture log;
  const CoordinateTrajectories m = prepareCoordinateTrajectories(*model, t, -1, kAll, "m.sto");
  EXPECT_TRUE(log.contains("m.sto: column 'elbow' is not a coordinate of model 'pendulum'"))
      << log.getText();
  EXPECT_TRUE(
      log.contains("column '/jointset/shoulder/swing/speed' names coordinate 'swing' "
                   "by a path"))
      << log.getText();
  EXPECT_NEAR(m.functions[0]->calcValue(0.3), 0.1, 1e-12);
}

TEST(CoordinateMotion, TimesSolvedFollowOpenSimsFindIndex) {
  const auto model = test::loadPendulum();
  const Table motion = test::makeSwingMotion([](double t) { return t; }, 0, 0.1, 11, false);
  const CoordinateTrajectories m =
      prepareCoordinateTrajectories(*model, motion, -1, {0.25, 0.71}, "q");
  // The last row at or before 0.25 (0.2) to the last at or before 0.71 (0.7).
  ASSERT_EQ(m.times.size(), 6u);
  EXPECT_NEAR(m.times.front(), 0.2, 1e-15);
  EXPECT_NEAR(m.times.back(), 0.7, 1e-15);
}

}  // namespace
}  // namespace kinesim
