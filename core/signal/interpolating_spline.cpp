#include "core/signal/interpolating_spline.h"

#include <SimTKmath.h>

#include <cmath>

#include <string>
#include <vector>

#include "core/error.h"
#include "core/functions/function_types.h"

namespace kinesim::signal {

FunctionPtr fitInterpolatingSpline(int halfOrder, int n, const double* x, const double* y) {
  if (halfOrder < 1)
    throw Error("GCVSpline: half order " + std::to_string(halfOrder) + "; it must be 1 or more.");
  if (n < 2 * halfOrder)
    throw Error("GCVSpline: " + std::to_string(n) + " point(s); a spline of degree " +
                std::to_string(2 * halfOrder - 1) + " needs at least " +
                std::to_string(2 * halfOrder) + ".");
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(x[i]) || !std::isfinite(y[i]))
      throw Error("GCVSpline: point " + std::to_string(i + 1) + " is not finite.");
    if (i > 0 && !(x[i] > x[i - 1]))
      throw Error("GCVSpline: x must be strictly increasing, but point " + std::to_string(i + 1) +
                  " does not follow point " + std::to_string(i) + ".");
  }
  const SimTK::Vector xs(n, x, true);
  const SimTK::Vector ys(n, y, true);
  SimTK::Spline spline;
  try {
    spline =
        SimTK::SplineFitter<SimTK::Real>::fitForSmoothingParameter(2 * halfOrder - 1, xs, ys, 0.0)
            .getSpline();
  } catch (const std::exception& e) {
    throw Error(std::string("GCVSpline: Simbody could not fit the spline (") + e.what() + ").");
  }
  const SimTK::Vector& c = spline.getControlPointValues();
  std::vector<double> coefficients(&c[0], &c[0] + n);
  return makeGCVSplineFromCoefficients(halfOrder, std::vector<double>(x, x + n),
                                       std::move(coefficients));
}

}  // namespace kinesim::signal
