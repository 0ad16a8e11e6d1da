#include "core/functions/function_impl.h"

#include <cmath>
#include <sstream>

#include "core/error.h"
#include "core/io/xml.h"

namespace kinesim::detail {

void checkDerivativeOrder(const Function& f, int order) {
  const int maxOrder = f.getMaxDerivativeOrder();
  if (order >= 1 && order <= maxOrder) return;
  throw Error(f.getTypeName() + ": derivative order " + std::to_string(order) +
              " is not available; orders 1 to " + std::to_string(maxOrder) +
              " are (give one derivative component per order).");
}

int findSegment(const std::vector<double>& x, double v) {
  // OpenSim's loop: probe the middle of [i, j), narrowing until
  // x[k] <= v <= x[k+1]. Because x[0] < v < x[n-1], k stays below n-1.
  if (std::isnan(v)) return 0;  // no segment; the caller's arithmetic yields NaN
  int i = 0;
  int j = static_cast<int>(x.size());
  while (true) {
    const int k = (i + j) / 2;
    if (v < x[k]) {
      j = k;
    } else if (v > x[k + 1]) {
      i = k;
    } else {
      return k;
    }
  }
}

std::string checkFinite(const char* what, const double* v, size_t n) {
  for (size_t i = 0; i < n; ++i) {
    if (!std::isfinite(v[i])) {
      return std::string(what) + "[" + std::to_string(i) + "] is " + xml::formatNumber(v[i]) +
             "; every " + what + " value must be a finite number.";
    }
  }
  return "";
}

std::string checkAbscissae(const double* x, size_t n, size_t minPoints) {
  if (n < minPoints) {
    return "needs at least " + std::to_string(minPoints) + " points, found " + std::to_string(n) +
           ".";
  }
  const std::string problem = checkFinite("x", x, n);
  if (!problem.empty()) return problem;
  for (size_t i = 1; i < n; ++i) {
    if (!(x[i] > x[i - 1])) {
      return "x must be strictly increasing, but x[" + std::to_string(i) +
             "] = " + xml::formatNumber(x[i]) + " follows x[" + std::to_string(i - 1) +
             "] = " + xml::formatNumber(x[i - 1]) + ".";
    }
  }
  return "";
}

std::string checkKnots(const double* x, size_t nx, const double* y, size_t ny, size_t minPoints) {
  if (nx != ny) {
    return "has " + std::to_string(nx) + " x values but " + std::to_string(ny) +
           " y values; <x> and <y> must have the same length.";
  }
  const std::string problem = checkAbscissae(x, nx, minPoints);
  if (!problem.empty()) return problem;
  return checkFinite("y", y, ny);
}

void throwIfProblem(const char* type, const std::string& problem) {
  if (!problem.empty()) throw Error(std::string(type) + ": " + problem);
}

}  // namespace kinesim::detail
