// The concrete function types. Each follows the OpenSim class of the same
// name (see docs/opensim-reference.md section 1.8 in ../shared). Factories
// throw kinesim::Error ("SimmSpline: x must be strictly increasing, ...") for
// unusable input; function_xml.h reports the same problems with file and line.
//
// Derivatives: every type gives orders 1 and 2 for every argument
// combination. Higher orders follow OpenSim where it defines them (exact for
// Constant, LinearFunction, PolynomialFunction, the piecewise types, Sine up to
// 10, StepFunction up to 3, GCVSpline any order); SimmSpline and
// NaturalCubicSpline stop at 2 as OpenSim's do. Asking for more than
// getMaxDerivativeOrder() throws kinesim::Error.
#pragma once

#include <vector>

#include "core/functions/function.h"

namespace kinesim {

// f = value. Reads no arguments (getArgumentSize() == 0).
FunctionPtr makeConstant(double value);
// f = sum c_i x_i + c_N for N arguments (N+1 coefficients, N >= 1).
FunctionPtr makeLinearFunction(std::vector<double> coefficients);
// Highest power first: f = sum c_k x^(n-1-k). At least one coefficient.
FunctionPtr makePolynomialFunction(std::vector<double> coefficients);
// f = scale * g(x); derivatives scale the same way.
FunctionPtr makeMultiplierFunction(FunctionPtr g, double scale);
// OpenSim's SimmSpline (Forsythe-Malcolm-Moler cubic with linear extrapolation
// using the end slopes). At least 2 points, x strictly increasing.
FunctionPtr makeSimmSpline(std::vector<double> x, std::vector<double> y);
// OpenSim's NaturalCubicSpline. OpenSim 4 reads this type as a SimmSpline (its
// type registry renames it), so it is the same spline under its own name.
FunctionPtr makeNaturalCubicSpline(std::vector<double> x, std::vector<double> y);
// Straight segments between points, linear extrapolation with the end slopes.
FunctionPtr makePiecewiseLinearFunction(std::vector<double> x, std::vector<double> y);
// y_k on [x_k, x_k+1], y_0 before the first point, y_n-1 after the last.
FunctionPtr makePiecewiseConstantFunction(std::vector<double> x, std::vector<double> y);
// Woltring's GCVSPL smoothing spline of degree 2*halfOrder-1 through (x, y),
// fitted with SimTK::SplineFitter as OpenSim's GCVSpline does (errorVariance
// < 0: smoothing chosen by cross-validation; >= 0: by that error variance, 0
// being practically interpolation). Needs at least 2*halfOrder points. Outside
// [x_0, x_n-1] it continues as GCVSPL's natural spline does: a polynomial of
// degree halfOrder-1 (a quadratic for quintic splines). The data are read in
// place; nothing but the fitted spline is kept.
FunctionPtr makeGCVSpline(int halfOrder, const std::vector<double>& x, const std::vector<double>& y,
                          double errorVariance = 0.0);
// The same from n contiguous samples (e.g. a table column), without copying.
FunctionPtr makeGCVSpline(int halfOrder, int n, const double* x, const double* y,
                          double errorVariance = 0.0);
// GCVSpline from stored coefficients (what OpenSim 1.x wrote into files).
FunctionPtr makeGCVSplineFromCoefficients(int halfOrder, std::vector<double> x,
                                          std::vector<double> coefficients);
// OpenSim's Sine: amplitude*sin(omega*x + phase) + offset.
FunctionPtr makeSine(double amplitude, double omega, double phase, double offset);
// OpenSim's StepFunction: smooth step from startValue to endValue.
FunctionPtr makeStepFunction(double startTime, double endTime, double startValue, double endValue);

}  // namespace kinesim
