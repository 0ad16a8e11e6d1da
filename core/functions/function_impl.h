// Private to core/functions: the shared base of the built-in function types
// and the checks and lookups they have in common.
#pragma once

#include <string>
#include <vector>

#include "core/functions/function.h"

namespace kinesim::detail {

// OpenSim's SimmMacros.h constants: gaps between knots are floored at
// TINY_NUMBER, and an abscissa this close to an end knot counts as that knot.
constexpr double kTinyNumber = 1e-7;
constexpr double kRoundoffError = 2e-13;

// Built-in types implement the allocation-free calcPartialDerivative; the
// std::vector form forwards to it.
class FunctionBase : public Function {
 public:
  using Function::calcDerivative;
  double calcDerivative(const std::vector<int>& derivComponents, const double* x) const final {
    return calcPartialDerivative(derivComponents.data(), static_cast<int>(derivComponents.size()),
                                 x);
  }
};

// Throws kinesim::Error unless 1 <= order <= f.getMaxDerivativeOrder().
void checkDerivativeOrder(const Function& f, int order);

// Index k with x[k] <= v <= x[k+1], by the bisection OpenSim's SimmSpline,
// PiecewiseLinearFunction and PiecewiseConstantFunction use (same probe order,
// so a v exactly on an interior knot lands in the same segment). Requires
// x[0] < v < x[n-1] (callers handle the ends first) and n >= 2; a NaN v
// gives 0.
int findSegment(const std::vector<double>& x, double v);

// Empty if (x, y) are usable knots: same length, at least minPoints, finite,
// x strictly increasing. Otherwise a sentence saying what is wrong, phrased to
// follow "<file>:<line>: <SimmSpline>: ".
std::string checkKnots(const double* x, size_t nx, const double* y, size_t ny, size_t minPoints);
inline std::string checkKnots(const std::vector<double>& x, const std::vector<double>& y,
                              size_t minPoints) {
  return checkKnots(x.data(), x.size(), y.data(), y.size(), minPoints);
}
// The same for x alone.
std::string checkAbscissae(const double* x, size_t n, size_t minPoints);
// Empty if every value is finite, else a sentence naming the first that is not
// ("coefficients[3] is NaN; ...").
std::string checkFinite(const char* what, const double* v, size_t n);

// Throws kinesim::Error "<type>: <problem>" if problem is not empty.
void throwIfProblem(const char* type, const std::string& problem);

}  // namespace kinesim::detail
