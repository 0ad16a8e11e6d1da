#include "core/signal/resample.h"

#include <gtest/gtest.h>

#include <cmath>

#include <SimTKcommon.h>

#include "core/error.h"

namespace kinesim::signal {
namespace {

TEST(Resample, UniformityFollowsOpenSimsEpsilonTest) {
  const std::vector<double> even = {0, 0.25, 0.5, 0.75};
  EXPECT_TRUE(isUniformlySampled(even.data(), 4));
  // Times written with 8 decimals, as in an IK .mot: steps differ by 1e-8.
  const std::vector<double> printed = {-0.03333333, -0.01666667, 0.0, 0.01666667};
  EXPECT_FALSE(isUniformlySampled(printed.data(), 4));
  EXPECT_DOUBLE_EQ(calcMinTimeStep(printed.data(), 4), 0.01666666);
}

TEST(Resample, GridAccumulatesTheStepAndStopsAtTheEnd) {
  const std::vector<double> t = makeUniformTimes(0.0, 1.0, 0.3);
  ASSERT_EQ(t.size(), 4u);
  EXPECT_DOUBLE_EQ(t[3], 0.3 + 0.3 + 0.3);
  EXPECT_THROW(makeUniformTimes(0, 1, 0), Error);
}

TEST(Resample, StepIsWidenedBeyondTheSampleLimit) {
  EXPECT_EQ(limitResampleStep(0, 1, 0.01), 0.01);
  EXPECT_DOUBLE_EQ(limitResampleStep(0, 10, 1e-5), 10.0 / kMaxResampleSize);
}

TEST(Resample, QuinticSplineReproducesASmoothSignal) {
  // Non-uniform samples of sin(t), resampled on a uniform grid.
  std::vector<double> t, y;
  for (int i = 0; i < 40; ++i) {
    t.push_back(0.1 * i + 0.01 * std::sin(3.0 * i));
    y.push_back(std::sin(t.back()));
  }
  const std::vector<double> grid = makeUniformTimes(t.front(), t.back(), 0.05);
  std::vector<double> out(grid.size());
  resampleWithSpline(t.data(), y.data(), 40, grid, out.data());
  // GCVSPL's natural end conditions (zero 3rd and 4th derivatives) bend the
  // fit slightly near the ends only.
  for (size_t i = 0; i < grid.size(); ++i) {
    const bool interior = grid[i] > t.front() + 0.5 && grid[i] < t.back() - 0.5;
    EXPECT_NEAR(out[i], std::sin(grid[i]), interior ? 1e-6 : 1e-4) << i;
  }
}

TEST(Resample, ReportsAFitThatCannotBeMade) {
  const std::vector<double> t = {0, 1, 2}, y = {0, 1, 2}, grid = {0.5};
  double out = 0;
  EXPECT_THROW(resampleWithSpline(t.data(), y.data(), 3, grid, &out), Error);
}

}  // namespace
}  // namespace kinesim::signal
