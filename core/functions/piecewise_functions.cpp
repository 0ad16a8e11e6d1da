// OpenSim's PiecewiseLinearFunction and PiecewiseConstantFunction, with
// OpenSim's rules at and beyond the end knots and its segment search.
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "core/functions/function_impl.h"
#include "core/functions/function_types.h"

namespace kinesim {

namespace {

using detail::kRoundoffError;
using detail::kTinyNumber;

bool isAt(double x, double knot) { return std::abs(x - knot) <= kRoundoffError; }

// Straight segments; slope_i = (y_i+1 - y_i) / max(1e-7, x_i+1 - x_i), and
// the last knot repeats the slope before it, so extrapolation past either end
// continues the end segment. All derivatives of order 2 and up are 0.
class PiecewiseLinear final : public detail::FunctionBase {
 public:
  PiecewiseLinear(std::vector<double> x, std::vector<double> y)
      : x_(std::move(x)), y_(std::move(y)), slope_(x_.size()) {
    const size_t n = x_.size();
    for (size_t i = 0; i + 1 < n; ++i) {
      const double gap = x_[i + 1] - x_[i];
      slope_[i] = (y_[i + 1] - y_[i]) / (gap > kTinyNumber ? gap : kTinyNumber);
    }
    slope_[n - 1] = slope_[n - 2];
  }

  std::string getTypeName() const override { return "PiecewiseLinearFunction"; }
  int getArgumentSize() const override { return 1; }
  int getMaxDerivativeOrder() const override { return std::numeric_limits<int>::max(); }

  double calcValue(const double* xs) const override {
    const double x = xs[0];
    const size_t last = x_.size() - 1;
    if (x < x_[0]) return y_[0] + (x - x_[0]) * slope_[0];
    if (x > x_[last]) return y_[last] + (x - x_[last]) * slope_[last];
    if (isAt(x, x_[0])) return y_[0];
    if (isAt(x, x_[last])) return y_[last];
    const int k = detail::findSegment(x_, x);
    return y_[k] + (x - x_[k]) * slope_[k];
  }

  double calcPartialDerivative(const int*, int order, const double* xs) const override {
    detail::checkDerivativeOrder(*this, order);
    if (order > 1) return 0.0;
    const double x = xs[0];
    const size_t last = x_.size() - 1;
    if (x < x_[0]) return slope_[0];
    if (x > x_[last]) return slope_[last];
    if (isAt(x, x_[0])) return slope_[0];
    if (isAt(x, x_[last])) return slope_[last];
    return slope_[detail::findSegment(x_, x)];
  }

 private:
  std::vector<double> x_, y_, slope_;
};

// y_k on [x_k, x_k+1]; y_0 at and before x_0, y_n-1 at and after x_n-1.
// Every derivative is 0 (OpenSim ignores the jumps).
class PiecewiseConstant final : public detail::FunctionBase {
 public:
  PiecewiseConstant(std::vector<double> x, std::vector<double> y)
      : x_(std::move(x)), y_(std::move(y)) {}

  std::string getTypeName() const override { return "PiecewiseConstantFunction"; }
  int getArgumentSize() const override { return 1; }
  int getMaxDerivativeOrder() const override { return std::numeric_limits<int>::max(); }

  double calcValue(const double* xs) const override {
    const double x = xs[0];
    const size_t last = x_.size() - 1;
    if (std::isnan(x)) return x;
    if (x < x_[0] || isAt(x, x_[0])) return y_[0];
    if (x > x_[last] || isAt(x, x_[last]) || last == 0) return y_[last];
    return y_[detail::findSegment(x_, x)];
  }

  double calcPartialDerivative(const int*, int order, const double*) const override {
    detail::checkDerivativeOrder(*this, order);
    return 0.0;
  }

 private:
  std::vector<double> x_, y_;
};

}  // namespace

FunctionPtr makePiecewiseLinearFunction(std::vector<double> x, std::vector<double> y) {
  detail::throwIfProblem("PiecewiseLinearFunction", detail::checkKnots(x, y, 2));
  return std::make_shared<PiecewiseLinear>(std::move(x), std::move(y));
}

FunctionPtr makePiecewiseConstantFunction(std::vector<double> x, std::vector<double> y) {
  detail::throwIfProblem("PiecewiseConstantFunction", detail::checkKnots(x, y, 1));
  return std::make_shared<PiecewiseConstant>(std::move(x), std::move(y));
}

}  // namespace kinesim
