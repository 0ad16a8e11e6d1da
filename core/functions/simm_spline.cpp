// OpenSim's SimmSpline: the Forsythe-Malcolm-Moler cubic interpolating
// spline, whose end conditions match the third derivative of the cubic through
// the four end points (so it reproduces any cubic exactly, and a parabola with
// three points). Outside the knots it continues as a straight line with the
// end slope. OpenSim 4 reads NaturalCubicSpline (and natCubicSpline) as this
// same class (RegisterTypes_osimCommon renames the type), so both use it.
//
// The coefficient build follows OpenSim's SimmSpline::calcCoefficients step by
// step (same gap floor, same elimination order), so values agree to the bit.
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "core/functions/function_impl.h"
#include "core/functions/function_types.h"

namespace kinesim {

namespace {

using detail::kRoundoffError;
using detail::kTinyNumber;

double floorGap(double gap) { return gap > kTinyNumber ? gap : kTinyNumber; }

// On [x_k, x_k+1]: y_k + dx*(b_k + dx*(c_k + dx*d_k)), dx = x - x_k.
struct CubicCoefficients {
  std::vector<double> b, c, d;
};

CubicCoefficients calcCoefficients(const std::vector<double>& x, const std::vector<double>& y) {
  const int n = static_cast<int>(x.size());
  CubicCoefficients k{std::vector<double>(n), std::vector<double>(n), std::vector<double>(n)};
  std::vector<double>& b = k.b;
  std::vector<double>& c = k.c;
  std::vector<double>& d = k.d;

  if (n == 2) {  // a straight line
    const double slope = (y[1] - y[0]) / floorGap(x[1] - x[0]);
    b[0] = b[1] = slope;
    return k;
  }

  // Tridiagonal system for sigma_i (a sixth of the second derivative at x_i):
  // b holds the diagonal, d the off-diagonal (the gaps), c the right-hand side
  // (second divided differences in the interior).
  const int last = n - 1;
  d[0] = floorGap(x[1] - x[0]);
  c[1] = (y[1] - y[0]) / d[0];
  for (int i = 1; i < last; ++i) {
    d[i] = floorGap(x[i + 1] - x[i]);
    b[i] = 2.0 * (d[i - 1] + d[i]);
    c[i + 1] = (y[i + 1] - y[i]) / d[i];
    c[i] = c[i + 1] - c[i];
  }

  // End conditions: the third derivative at each end equals that of the cubic
  // through the four end points (third divided differences), or 0 with only
  // three points.
  b[0] = -d[0];
  b[last] = -d[last - 1];
  c[0] = 0.0;
  c[last] = 0.0;
  if (n > 3) {
    const double d31 = floorGap(x[3] - x[1]);
    const double d20 = floorGap(x[2] - x[0]);
    const double d1 = floorGap(x[last] - x[n - 3]);
    const double d2 = floorGap(x[last - 1] - x[n - 4]);
    const double d30 = floorGap(x[3] - x[0]);
    const double d3 = floorGap(x[last] - x[n - 4]);
    c[0] = c[2] / d31 - c[1] / d20;
    c[last] = c[last - 1] / d1 - c[n - 3] / d2;
    c[0] = c[0] * d[0] * d[0] / d30;
    c[last] = -c[last] * d[last - 1] * d[last - 1] / d3;
  }

  // Forward elimination, then back substitution.
  for (int i = 1; i < n; ++i) {
    const double t = d[i - 1] / b[i - 1];
    b[i] -= t * d[i - 1];
    c[i] -= t * c[i - 1];
  }
  c[last] /= b[last];
  for (int i = last - 1; i >= 0; --i) c[i] = (c[i] - d[i] * c[i + 1]) / b[i];

  // Polynomial coefficients of each segment; the last knot keeps the end
  // slope (used for extrapolation) and repeats the last segment's d.
  b[last] = (y[last] - y[last - 1]) / d[last - 1] + d[last - 1] * (c[last - 1] + 2.0 * c[last]);
  for (int i = 0; i < last; ++i) {
    b[i] = (y[i + 1] - y[i]) / d[i] - d[i] * (c[i + 1] + 2.0 * c[i]);
    d[i] = (c[i + 1] - c[i]) / d[i];
    c[i] *= 3.0;
  }
  c[last] *= 3.0;
  d[last] = d[last - 1];
  return k;
}

class SimmSpline final : public detail::FunctionBase {
 public:
  SimmSpline(const char* typeName, std::vector<double> x, std::vector<double> y)
      : typeName_(typeName), x_(std::move(x)), y_(std::move(y)), k_(calcCoefficients(x_, y_)) {}

  std::string getTypeName() const override { return typeName_; }
  int getArgumentSize() const override { return 1; }
  int getMaxDerivativeOrder() const override { return 2; }  // OpenSim throws above 2

  double calcValue(const double* xs) const override {
    const double x = xs[0];
    const int last = static_cast<int>(x_.size()) - 1;
    // Linear extrapolation with the end slopes.
    if (x < x_[0]) return y_[0] + (x - x_[0]) * k_.b[0];
    if (x > x_[last]) return y_[last] + (x - x_[last]) * k_.b[last];
    // At an end knot (within round-off) return the knot value itself.
    if (std::abs(x - x_[0]) <= kRoundoffError) return y_[0];
    if (std::abs(x - x_[last]) <= kRoundoffError) return y_[last];
    const int k = findSegment(x);
    const double dx = x - x_[k];
    return y_[k] + dx * (k_.b[k] + dx * (k_.c[k] + dx * k_.d[k]));
  }

  double calcPartialDerivative(const int*, int order, const double* xs) const override {
    detail::checkDerivativeOrder(*this, order);
    const double x = xs[0];
    const int last = static_cast<int>(x_.size()) - 1;
    if (x < x_[0]) return order == 1 ? k_.b[0] : 0.0;
    if (x > x_[last]) return order == 1 ? k_.b[last] : 0.0;
    if (std::abs(x - x_[0]) <= kRoundoffError) return order == 1 ? k_.b[0] : 2.0 * k_.c[0];
    if (std::abs(x - x_[last]) <= kRoundoffError) return order == 1 ? k_.b[last] : 2.0 * k_.c[last];
    const int k = findSegment(x);
    const double dx = x - x_[k];
    if (order == 1) return k_.b[k] + dx * (2.0 * k_.c[k] + 3.0 * dx * k_.d[k]);
    return 2.0 * k_.c[k] + 6.0 * dx * k_.d[k];
  }

 private:
  // OpenSim skips the search with two knots (there is one segment).
  int findSegment(double x) const { return x_.size() < 3 ? 0 : detail::findSegment(x_, x); }

  const char* typeName_;
  std::vector<double> x_, y_;
  CubicCoefficients k_;
};

FunctionPtr makeCubic(const char* typeName, std::vector<double> x, std::vector<double> y) {
  detail::throwIfProblem(typeName, detail::checkKnots(x, y, 2));
  return std::make_shared<SimmSpline>(typeName, std::move(x), std::move(y));
}

}  // namespace

FunctionPtr makeSimmSpline(std::vector<double> x, std::vector<double> y) {
  return makeCubic("SimmSpline", std::move(x), std::move(y));
}

FunctionPtr makeNaturalCubicSpline(std::vector<double> x, std::vector<double> y) {
  return makeCubic("NaturalCubicSpline", std::move(x), std::move(y));
}

}  // namespace kinesim
