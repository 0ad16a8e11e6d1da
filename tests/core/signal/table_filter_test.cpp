#include "core/signal/table_filter.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"

namespace kinesim::signal {
namespace {

Table makeTable(const std::vector<double>& times, double (*f)(double)) {
  Table t({"a", "b"});
  for (double x : times) t.appendRow(x, std::vector<double>{f(x), 2 * f(x)});
  t.setInDegrees(true);
  t.setName("motion");
  return t;
}

double slowSine(double t) { return std::sin(2 * M_PI * 1.0 * t); }

TEST(TableFilter, PadsFiltersAndKeepsThePaddedRows) {
  std::vector<double> times;
  for (int i = 0; i < 100; ++i) times.push_back(i * 0.01);  // exact steps: no resampling
  const Table in = makeTable(times, slowSine);
  TableFilterReport rep;
  const Table out = padAndLowpass(in, {1}, 6, &rep);
  EXPECT_EQ(rep.inputRows, 100);
  EXPECT_EQ(rep.paddedRows, 200);
  EXPECT_EQ(out.getNumRows(), 200);
  ASSERT_EQ(out.getLabels(), std::vector<std::string>{"b"});
  EXPECT_TRUE(out.isInDegrees());
  EXPECT_EQ(out.getName(), "motion");
  // Padded times mirror past the ends.
  EXPECT_NEAR(out.getTime(0), -0.5, 1e-12);
  EXPECT_NEAR(out.getTime(199), 1.49, 1e-12);
  // A 1 Hz sine is kept (gain 0.99998 at 6 Hz cutoff, 100 Hz sampling).
  for (int r = 50; r < 150; ++r)
    EXPECT_NEAR(out.getValue(r, 0), 2 * slowSine(out.getTime(r)), 2e-3) << r;
}

TEST(TableFilter, ResamplesNonUniformTimesAtTheSmallestStep) {
  std::vector<double> times;
  for (int i = 0; i < 30; ++i) times.push_back(std::round(i / 60.0 * 1e8) / 1e8);
  TableFilterReport rep;
  const Table out = padAndLowpass(makeTable(times, slowSine), {0, 1}, 6, &rep);
  EXPECT_TRUE(rep.resampled);
  EXPECT_NEAR(rep.timeStep, 0.01666666, 1e-15);
  for (int r = 1; r < out.getNumRows(); ++r)
    EXPECT_NEAR(out.getTime(r) - out.getTime(r - 1), rep.timeStep, 1e-15);
}

TEST(TableFilter, RejectsUnusableInput) {
  const Table one = makeTable({0.0}, slowSine);
  EXPECT_THROW(padAndLowpass(one, {0}, 6), Error);
  Table backwards = makeTable({0.0, 0.2, 0.1, 0.3}, slowSine);
  EXPECT_THROW(padAndLowpass(backwards, {0}, 6), Error);
  Table nan({"a"});
  for (int i = 0; i < 6; ++i) nan.appendRow(i * 0.1, std::vector<double>{i == 3 ? NAN : 1.0});
  try {
    padAndLowpass(nan, {0}, 6);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("row 4"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace kinesim::signal
