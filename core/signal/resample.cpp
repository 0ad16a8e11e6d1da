#include "core/signal/resample.h"

#include <cmath>
#include <limits>

#include <SimTKcommon.h>

#include "core/error.h"
#include "core/io/xml.h"
#include "core/signal/interpolating_spline.h"

namespace kinesim::signal {

double calcMinTimeStep(const double* times, int n) {
  double dtMin = std::numeric_limits<double>::infinity();
  for (int i = 1; i < n; ++i) {
    const double dt = times[i] - times[i - 1];
    if (dt < dtMin) dtMin = dt;
  }
  return dtMin;
}

bool isUniformlySampled(const double* times, int n) {
  if (n < 2) return true;
  const double mean = (times[n - 1] - times[0]) / (n - 1);
  return !(mean - calcMinTimeStep(times, n) > SimTK::Eps);
}

double limitResampleStep(double first, double last, double step) {
  if ((last - first) / step > kMaxResampleSize) return (last - first) / kMaxResampleSize;
  return step;
}

std::vector<double> makeUniformTimes(double first, double last, double step) {
  if (!(step > 0) || !std::isfinite(step))
    throw Error("resampling: the time step is " + xml::formatNumber(step) +
                " s; it must be positive (are two rows at the same time?).");
  std::vector<double> t;
  t.reserve(static_cast<size_t>((last - first) / step) + 2);
  for (double x = first; x <= last; x += step) t.push_back(x);
  return t;
}

void resampleWithSpline(const double* times, const double* values, int n,
                        const std::vector<double>& newTimes, double* out, int halfOrder) {
  const FunctionPtr f = fitInterpolatingSpline(halfOrder, n, times, values);
  for (size_t i = 0; i < newTimes.size(); ++i) out[i] = f->calcValue(newTimes[i]);
}

}  // namespace kinesim::signal
