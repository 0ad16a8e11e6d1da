// The filter against its analytic response. For the bilinear-transform
// third-order Butterworth run forward and backward, a sine of frequency f
// sampled every T comes out scaled by
//   G(f) = 1 / (1 + (tan(pi f T) / tan(pi fc T))^6)
// with no phase shift (away from the ends, where the start values matter).
#include "core/signal/butterworth.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/error.h"

namespace kinesim::signal {
namespace {

double analyticGain(double f, double fc, double dt) {
  const double r = std::tan(M_PI * f * dt) / std::tan(M_PI * fc * dt);
  return 1 / (1 + std::pow(r, 6));
}

// Filters sin(2 pi f t) sampled at dt and returns the largest difference from
// G(f) sin(2 pi f t) over the middle half of the signal.
double middleError(double f, double fc, double dt, int n) {
  std::vector<double> x(n), y(n), work(n);
  for (int i = 0; i < n; ++i) x[i] = std::sin(2 * M_PI * f * i * dt);
  const ButterworthLowpass filter = designButterworthLowpass(dt, fc);
  filterForwardBackward(filter, n, x.data(), y.data(), work.data());
  const double g = analyticGain(f, fc, dt);
  double worst = 0;
  for (int i = n / 4; i < 3 * n / 4; ++i) worst = std::max(worst, std::fabs(y[i] - g * x[i]));
  return worst;
}

TEST(Butterworth, CoefficientsHaveUnitGainAtZeroFrequency) {
  const ButterworthLowpass f = designButterworthLowpass(1.0 / 60, 6);
  const double sumA = f.a[0] + f.a[1] + f.a[2] + f.a[3];
  const double sumB = f.b[0] + f.b[1] + f.b[2] + f.b[3];
  EXPECT_NEAR(sumA / sumB, 1.0, 1e-12);
  EXPECT_FALSE(f.clamped);
  EXPECT_EQ(f.cutoff, 6);
}

TEST(Butterworth, SineBelowTheCutoffPassesWithTheAnalyticGain) {
  const double dt = 1.0 / 600, fc = 6;
  const double f = 1.5;  // G = 0.9998
  EXPECT_GT(analyticGain(f, fc, dt), 0.999);
  EXPECT_LT(middleError(f, fc, dt, 4000), 1e-4);
}

TEST(Butterworth, SineAtTheCutoffIsHalved) {
  const double dt = 1.0 / 600, fc = 6;
  EXPECT_NEAR(analyticGain(fc, fc, dt), 0.5, 1e-15);
  EXPECT_LT(middleError(fc, fc, dt, 4000), 1e-4);
}

TEST(Butterworth, SineAboveTheCutoffIsRemoved) {
  const double dt = 1.0 / 600, fc = 6;
  const double f = 30;  // G ~ 6.4e-5
  EXPECT_LT(analyticGain(f, fc, dt), 1e-4);
  EXPECT_LT(middleError(f, fc, dt, 4000), 1e-5);
}

TEST(Butterworth, KeepsAConstantExactly) {
  std::vector<double> x(50, 2.5), y(50), work(50);
  filterForwardBackward(designButterworthLowpass(0.01, 5), 50, x.data(), y.data(), work.data());
  for (double v : y) EXPECT_NEAR(v, 2.5, 1e-12);
}

TEST(Butterworth, FiltersInPlace) {
  std::vector<double> x(40), y(40), work(40);
  for (int i = 0; i < 40; ++i) x[i] = std::cos(0.3 * i) + 0.01 * i * i;
  const ButterworthLowpass f = designButterworthLowpass(0.01, 8);
  filterForwardBackward(f, 40, x.data(), y.data(), work.data());
  filterForwardBackward(f, 40, x.data(), x.data(), work.data());
  EXPECT_EQ(x, y);
}

TEST(Butterworth, CutoffAboveNyquistIsClamped) {
  const ButterworthLowpass f = designButterworthLowpass(0.01, 80);  // Nyquist is 50 Hz
  EXPECT_TRUE(f.clamped);
  EXPECT_DOUBLE_EQ(f.cutoff, 49);
}

TEST(Butterworth, RejectsBadInput) {
  EXPECT_THROW(designButterworthLowpass(0, 6), Error);
  EXPECT_THROW(designButterworthLowpass(0.01, -1), Error);
  EXPECT_THROW(designButterworthLowpass(0.01, NAN), Error);
  std::vector<double> x(3), work(3);
  EXPECT_THROW(
      filterForwardBackward(designButterworthLowpass(0.01, 6), 3, x.data(), x.data(), work.data()),
      Error);
}

}  // namespace
}  // namespace kinesim::signal
