#include "core/signal/interpolating_spline.h"

#include <SimTKmath.h>

#include <cmath>
#include <string>

#include "core/error.h"
#include "core/functions/function_types.h"

namespace kinesim::signal {

namespace {

void checkData(int halfOrder, int n, const double* x, const std::vector<const double*>& columns) {
  if (halfOrder < 1)
    throw Error("GCVSpline: half order " + std::to_string(halfOrder) + "; it must be 1 or more.");
  if (n < 2 * halfOrder)
    throw Error("GCVSpline: " + std::to_string(n) + " point(s); a spline of degree " +
                std::to_string(2 * halfOrder - 1) + " needs at least " +
                std::to_string(2 * halfOrder) + ".");
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(x[i]))
      throw Error("GCVSpline: x of point " + std::to_string(i + 1) + " is not finite.");
    if (i > 0 && !(x[i] > x[i - 1]))
      throw Error("GCVSpline: x must be strictly increasing, but point " + std::to_string(i + 1) +
                  " does not follow point " + std::to_string(i) + ".");
  }
  for (size_t j = 0; j < columns.size(); ++j)
    for (int i = 0; i < n; ++i)
      if (!std::isfinite(columns[j][i]))
        throw Error("GCVSpline: value " + std::to_string(i + 1) + " is not finite.");
}

}  // namespace

std::vector<FunctionPtr> fitInterpolatingSplines(int halfOrder, int n, const double* x,
                                                 const std::vector<const double*>& columns) {
  checkData(halfOrder, n, x, columns);
  std::vector<FunctionPtr> out;
  int k = static_cast<int>(columns.size());
  if (k == 0) return out;
  // GCVSPL's own arguments (what SplineFitter passes): unit weights, mode 1
  // (prescribed p) with p = 0, clamped by GCVSPL to its floor.
  int m = halfOrder, nn = n, ny = n, nc = n, md = 1, ier = 0;
  double p = 0;
  std::vector<double> y(static_cast<size_t>(n) * k), c(static_cast<size_t>(n) * k);
  for (int j = 0; j < k; ++j) std::copy(columns[j], columns[j] + n, y.begin() + size_t(j) * n);
  const std::vector<double> wx(static_cast<size_t>(n), 1.0), wy(static_cast<size_t>(k), 1.0);
  std::vector<double> wk(static_cast<size_t>(6 * (m * n + 1) + n));
  SimTK_gcvspl_(x, y.data(), &ny, wx.data(), wy.data(), &m, &nn, &k, &md, &p, c.data(), &nc,
                wk.data(), &ier);
  if (ier != 0)
    throw Error("GCVSpline: Simbody's GCVSPL could not fit the spline (error " +
                std::to_string(ier) + ").");
  const std::vector<double> knots(x, x + n);
  out.reserve(columns.size());
  for (int j = 0; j < k; ++j)
    out.push_back(makeGCVSplineFromCoefficients(
        halfOrder, knots,
        std::vector<double>(c.begin() + size_t(j) * n, c.begin() + size_t(j + 1) * n)));
  return out;
}

FunctionPtr fitInterpolatingSpline(int halfOrder, int n, const double* x, const double* y) {
  return fitInterpolatingSplines(halfOrder, n, x, {y}).front();
}

}  // namespace kinesim::signal
