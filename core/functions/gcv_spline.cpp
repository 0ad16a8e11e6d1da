// OpenSim's GCVSpline: a Woltring GCVSPL spline fitted and evaluated by
// Simbody (SimTK::SplineFitter, SimTK::Spline), exactly what OpenSim 4's
// GCVSpline::createSimTKFunction builds. The inverse-dynamics tool fits one
// per coordinate, so the fit reads the caller's samples in place.
//
// Outside the data range: OpenSim (a release build) lets Simbody's GCVSPL
// routine splder extrapolate, which continues the natural spline as a
// polynomial of degree halfOrder-1. Debian's Simbody keeps its assertions,
// and SimTK::Spline asserts the argument is inside [x_0, x_n-1], so out there
// we call the same exported routine, SimTK_splder_, ourselves.
#include <SimTKmath.h>

#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "core/error.h"
#include "core/functions/function_impl.h"
#include "core/functions/function_types.h"

namespace kinesim {

namespace {

// Simbody's GCVSPLUtil::splder keeps its work array on the stack up to this
// half order; we do the same.
constexpr int kStackHalfOrder = 32;

class GCVSpline final : public detail::FunctionBase {
 public:
  GCVSpline(int halfOrder, const SimTK::Spline& spline)
      : halfOrder_(halfOrder),
        spline_(spline),
        x_(&spline_.getControlPointLocations()[0]),
        c_(&spline_.getControlPointValues()[0]),
        n_(spline_.getControlPointLocations().size()),
        xMin_(x_[0]),
        xMax_(x_[n_ - 1]) {}

  std::string getTypeName() const override { return "GCVSpline"; }
  int getArgumentSize() const override { return 1; }
  int getMaxDerivativeOrder() const override { return std::numeric_limits<int>::max(); }

  double calcValue(const double* x) const override {
    if (x[0] >= xMin_ && x[0] <= xMax_) return spline_.calcValue(x[0]);
    return calcOutside(0, x[0]);
  }

  double calcPartialDerivative(const int*, int order, const double* x) const override {
    detail::checkDerivativeOrder(*this, order);
    if (x[0] >= xMin_ && x[0] <= xMax_) return spline_.calcDerivative(order, x[0]);
    return calcOutside(order, x[0]);
  }

 private:
  // GCVSPL's own evaluation beyond the ends (also NaN, which it propagates).
  double calcOutside(int order, double t) const {
    int derivOrder = order;
    int halfOrder = halfOrder_;
    int n = n_;
    int interval = t < xMin_ ? 0 : n_;  // a starting guess; splder searches
    double work[2 * kStackHalfOrder];
    std::vector<double> heapWork;
    double* q = work;
    if (halfOrder_ > kStackHalfOrder) {
      heapWork.resize(2 * halfOrder_);
      q = heapWork.data();
    }
    return SimTK_splder_(&derivOrder, &halfOrder, &n, &t, x_, c_, &interval, q, 1);
  }

  int halfOrder_;
  SimTK::Spline spline_;  // owns the knots and coefficients x_ and c_ point into
  const double* x_;
  const double* c_;
  int n_;
  double xMin_, xMax_;
};

void checkHalfOrder(int halfOrder) {
  if (halfOrder < 1) {
    throw Error("GCVSpline: half_order is " + std::to_string(halfOrder) +
                "; it must be 1 or more (degree = 2*half_order - 1, e.g. 3 for a quintic).");
  }
}

}  // namespace

FunctionPtr makeGCVSpline(int halfOrder, int n, const double* x, const double* y,
                          double errorVariance) {
  checkHalfOrder(halfOrder);
  if (n < 0) n = 0;
  const size_t size = static_cast<size_t>(n);
  detail::throwIfProblem("GCVSpline",
                         detail::checkKnots(x, size, y, size, 2 * static_cast<size_t>(halfOrder)));
  if (std::isnan(errorVariance)) throw Error("GCVSpline: error_variance is NaN.");

  // Read-only views of the caller's samples: no copy before the fit (the
  // resulting Spline keeps its own copy of x and the coefficients).
  const SimTK::Vector xs(n, x, true);
  const SimTK::Vector ys(n, y, true);
  const int degree = 2 * halfOrder - 1;
  try {
    if (errorVariance < 0) {
      return std::make_shared<GCVSpline>(
          halfOrder, SimTK::SplineFitter<SimTK::Real>::fitFromGCV(degree, xs, ys).getSpline());
    }
    return std::make_shared<GCVSpline>(
        halfOrder,
        SimTK::SplineFitter<SimTK::Real>::fitFromErrorVariance(degree, xs, ys, errorVariance)
            .getSpline());
  } catch (const std::exception& e) {
    throw Error(std::string("GCVSpline: Simbody could not fit the spline (") + e.what() + ").");
  }
}

FunctionPtr makeGCVSpline(int halfOrder, const std::vector<double>& x, const std::vector<double>& y,
                          double errorVariance) {
  if (x.size() != y.size()) detail::throwIfProblem("GCVSpline", detail::checkKnots(x, y, 0));
  return makeGCVSpline(halfOrder, static_cast<int>(x.size()), x.data(), y.data(), errorVariance);
}

FunctionPtr makeGCVSplineFromCoefficients(int halfOrder, std::vector<double> x,
                                          std::vector<double> coefficients) {
  checkHalfOrder(halfOrder);
  if (coefficients.size() != x.size()) {
    throw Error("GCVSpline: has " + std::to_string(x.size()) + " x values but " +
                std::to_string(coefficients.size()) +
                " coefficients; there must be one coefficient per x.");
  }
  detail::throwIfProblem("GCVSpline",
                         detail::checkAbscissae(x.data(), x.size(), 2 * size_t(halfOrder)));
  detail::throwIfProblem(
      "GCVSpline", detail::checkFinite("coefficients", coefficients.data(), coefficients.size()));
  const int n = static_cast<int>(x.size());
  const SimTK::Vector xs(n, x.data(), true);
  const SimTK::Vector cs(n, coefficients.data(), true);
  return std::make_shared<GCVSpline>(halfOrder, SimTK::Spline(2 * halfOrder - 1, xs, cs));
}

}  // namespace kinesim
