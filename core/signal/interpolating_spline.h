// The smoothing spline OpenSim fits to motion data (GCVSpline with error
// variance 0: Simbody's SplineFitter::fitFromErrorVariance(degree, x, y, 0)),
// obtained with one GCVSPL fit instead of its search.
//
// Why this is the same spline: with a prescribed error variance of 0,
// GCVSPL's criterion is the mean squared residual, which only grows with the
// smoothing parameter p. Its search therefore halves p from its start value
// until p falls under GCVSPL's floor (p * el < 1e-15, el the problem's
// scale) and makes its final fit with p clamped to that floor, 1e-15 / el;
// about fifty fits for one result. A fit with a prescribed p of 0 is clamped
// to the same floor and makes that same final fit once (what
// SplineFitter::fitForSmoothingParameter(degree, x, y, 0) runs; here
// Simbody's GCVSPL routine is called directly so that several columns share
// one call). The results are
// identical in every bit unless residuals at the floor are so close to zero
// that rounding reverses a comparison in the search, in which case both
// splines interpolate the data to rounding. interpolating_spline_test.cpp
// compares the two.
#pragma once

#include <vector>

#include "core/functions/function.h"

namespace kinesim::signal {

// A GCV spline of degree 2 * halfOrder - 1 (3 = quintic) through n samples
// (x strictly increasing, at least 2 * halfOrder of them), evaluated with
// core/functions' GCVSpline wrapper (so it extrapolates outside [x0, xn-1]
// as OpenSim's release build does). Throws kinesim::Error for unusable data.
FunctionPtr fitInterpolatingSpline(int halfOrder, int n, const double* x, const double* y);

// The same for several columns sampled at the same x, in one GCVSPL call:
// with a prescribed p the system matrix depends on x alone, so GCVSPL
// factors it once and solves each column with the very operations a
// separate fit would use (the results are identical to fitting the columns
// one by one). columns[j] points at n values.
std::vector<FunctionPtr> fitInterpolatingSplines(int halfOrder, int n, const double* x,
                                                 const std::vector<const double*>& columns);

}  // namespace kinesim::signal
