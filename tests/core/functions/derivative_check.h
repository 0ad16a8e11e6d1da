// Central finite differences for checking a kinesim::Function's analytic
// first and second derivatives, for every argument and argument pair.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/functions/function.h"

namespace kinesim::test {

// Checks at x (getArgumentSize() values): df/dx_i against differences of f,
// d2f/(dx_i dx_j) against differences of the analytic df/dx_j, and the
// diagonal d2f/dx_i^2 against second differences of f. Tolerances are
// relative to 1 + |value|.
inline void expectDerivativesMatchDifferences(const Function& f, std::vector<double> x,
                                              double h = 1e-5, double tolerance = 1e-6) {
  const int n = f.getArgumentSize();
  ASSERT_EQ(static_cast<int>(x.size()), n) << f.getTypeName();
  auto at = [&](int i, double delta) {
    std::vector<double> y = x;
    y[i] += delta;
    return y;
  };
  const std::string where = f.getTypeName() + " at x[0] = " + std::to_string(x.empty() ? 0 : x[0]);
  for (int i = 0; i < n; ++i) {
    const double d1 = f.calcDerivative({i}, x.data());
    const double fd1 = (f.calcValue(at(i, h).data()) - f.calcValue(at(i, -h).data())) / (2 * h);
    EXPECT_NEAR(d1, fd1, tolerance * (1 + std::abs(d1))) << where << ", d/dx" << i;

    const double f0 = f.calcValue(x.data());
    const double fdd =
        (f.calcValue(at(i, h).data()) - 2 * f0 + f.calcValue(at(i, -h).data())) / (h * h);
    const double d2 = f.calcDerivative({i, i}, x.data());
    // Second differences of f lose about half the digits; loosen accordingly.
    EXPECT_NEAR(d2, fdd, 1e3 * tolerance * (1 + std::abs(d2))) << where << ", d2/dx" << i << "2";

    for (int j = 0; j < n; ++j) {
      const double dij = f.calcDerivative({i, j}, x.data());
      const double fdij =
          (f.calcDerivative({j}, at(i, h).data()) - f.calcDerivative({j}, at(i, -h).data())) /
          (2 * h);
      EXPECT_NEAR(dij, fdij, tolerance * (1 + std::abs(dij)))
          << where << ", d2/dx" << i << "dx" << j;
    }
  }
}

}  // namespace kinesim::test
