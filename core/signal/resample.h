// Resampling a non-uniformly sampled signal onto a uniform time grid with
// smoothing splines, as OpenSim's Storage::resample does before filtering
// (section 4.3 of the OpenSim reference).
#pragma once

#include <vector>

namespace kinesim::signal {

// The smallest step between consecutive times (+infinity for fewer than 2).
double calcMinTimeStep(const double* times, int n);
// OpenSim's test for uniform sampling: the mean step exceeds the smallest
// step by no more than machine epsilon. Needs n >= 2.
bool isUniformlySampled(const double* times, int n);

// OpenSim resamples onto at most this many samples; a finer step is widened.
constexpr int kMaxResampleSize = 100000;

// The step actually used for resampling [first, last] at `step`: widened to
// (last - first) / kMaxResampleSize if the grid would exceed that size.
double limitResampleStep(double first, double last, double step);

// The uniform grid first, first + step, ... while <= last, each time formed
// by adding step to the previous one (so the times carry the same rounding
// as OpenSim's). Throws kinesim::Error for a step that is not positive.
std::vector<double> makeUniformTimes(double first, double last, double step);

// Fits Woltring's GCVSPL spline of the given half order with error variance 0
// (quintic for 3, the degree OpenSim resamples with; see
// interpolating_spline.h) to (times, values) and
// evaluates it at newTimes into out. Throws kinesim::Error if the fit fails
// (too few points, times not increasing, non-finite values).
void resampleWithSpline(const double* times, const double* values, int n,
                        const std::vector<double>& newTimes, double* out, int halfOrder = 3);

}  // namespace kinesim::signal
