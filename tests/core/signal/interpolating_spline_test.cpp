// The one-fit spline against Simbody's own variance-0 fit, which OpenSim
// uses: the same coefficients, hence the same values and derivatives.
#include "core/signal/interpolating_spline.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/error.h"
#include "core/functions/function_types.h"
#include "core/io/storage.h"
#include "support/test_paths.h"

namespace kinesim::signal {
namespace {

// Largest difference of value, first and second derivative over the data
// range and a little beyond, relative to each one's largest magnitude.
double compare(int halfOrder, const std::vector<double>& x, const std::vector<double>& y) {
  const FunctionPtr ours =
      fitInterpolatingSpline(halfOrder, static_cast<int>(x.size()), x.data(), y.data());
  const FunctionPtr simbody = makeGCVSpline(halfOrder, x, y, 0.0);
  double worst = 0;
  for (int order = 0; order <= 2; ++order) {
    double scale = 1e-300, diff = 0;
    const double span = x.back() - x.front();
    for (int i = 0; i <= 500; ++i) {
      const double t = x.front() - 0.05 * span + 1.1 * span * i / 500;
      auto at = [&](const Function& f) {
        return order == 0   ? f.calcValue(t)
               : order == 1 ? f.calcDerivative1(t)
                            : f.calcDerivative2(t);
      };
      scale = std::max(scale, std::fabs(at(*simbody)));
      diff = std::max(diff, std::fabs(at(*ours) - at(*simbody)));
    }
    worst = std::max(worst, diff / scale);
  }
  return worst;
}

TEST(InterpolatingSpline, SameAsSimbodysVarianceZeroFit) {
  std::vector<double> x, sine, cubic, noisy;
  for (int i = 0; i < 40; ++i) {
    x.push_back(0.017 * i + 0.001 * std::sin(i));
    sine.push_back(std::sin(7 * x.back()));
    cubic.push_back(x.back() * x.back() * x.back() - 0.3 * x.back());
    noisy.push_back(std::sin(3 * x.back()) + 0.01 * std::cos(977.0 * i));
  }
  EXPECT_LT(compare(3, x, sine), 1e-12);
  EXPECT_LT(compare(3, x, cubic), 1e-12);
  EXPECT_LT(compare(3, x, noisy), 1e-12);
  EXPECT_LT(compare(2, x, noisy), 1e-12);
}

TEST(InterpolatingSpline, SameOnLeg39Motion) {
  const Table ik = readStorage(test::getSharedPath("reference/leg39_id/leg39_swing_ik.sto"));
  double worst = 0;
  for (int c = 0; c < ik.getNumColumns(); ++c)
    worst = std::max(worst, compare(3, ik.getTimes(), ik.getColumn(c)));
  EXPECT_LT(worst, 1e-12);
  std::printf("leg39 IK columns: largest relative difference %.3g\n", worst);
}

TEST(InterpolatingSpline, ColumnsFittedTogetherEqualSeparateFits) {
  const Table ik = readStorage(test::getSharedPath("reference/leg39_id/leg39_swing_ik.sto"));
  const int n = ik.getNumRows();
  std::vector<std::vector<double>> columns;
  std::vector<const double*> pointers;
  for (int c = 0; c < ik.getNumColumns(); ++c) columns.push_back(ik.getColumn(c));
  for (const auto& c : columns) pointers.push_back(c.data());
  const std::vector<FunctionPtr> together =
      fitInterpolatingSplines(3, n, ik.getTimes().data(), pointers);
  ASSERT_EQ(together.size(), columns.size());
  for (size_t c = 0; c < columns.size(); ++c) {
    const FunctionPtr alone = fitInterpolatingSpline(3, n, ik.getTimes().data(), pointers[c]);
    for (double t = -0.05; t < 0.45; t += 0.0037) {
      EXPECT_EQ(together[c]->calcValue(t), alone->calcValue(t)) << c << " " << t;
      EXPECT_EQ(together[c]->calcDerivative2(t), alone->calcDerivative2(t)) << c << " " << t;
    }
  }
}

TEST(InterpolatingSpline, RejectsUnusableData) {
  const std::vector<double> x = {0, 1, 2, 3, 4}, y = {0, 1, 0, 1, 0};
  EXPECT_THROW(fitInterpolatingSpline(3, 5, x.data(), y.data()), Error);
  const std::vector<double> xb = {0, 1, 1, 3, 4, 5}, yb = {0, 1, 0, 1, 0, 1};
  EXPECT_THROW(fitInterpolatingSpline(3, 6, xb.data(), yb.data()), Error);
}

}  // namespace
}  // namespace kinesim::signal
