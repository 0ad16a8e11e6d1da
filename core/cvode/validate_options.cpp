#include "core/cvode/validate_options.h"

#include <cmath>
#include <string>

#include "core/cvode/integrator.h"
#include "core/cvode/messages.h"

namespace kinesim::cvode::detail {

namespace {

[[noreturn]] void reject(const std::string& what, double value) {
  throw CvodeError("CVODE options: " + what + " (got " + formatNumber(value) + ")");
}

bool isNonNegative(double value) { return std::isfinite(value) && value >= 0; }

}  // namespace

void validateOptions(const Options& options, int size) {
  if (size < 1) reject("the system must have at least one state", size);
  if (!isNonNegative(options.relativeTolerance)) {
    reject("the relative tolerance must be finite and >= 0", options.relativeTolerance);
  }
  // With a zero relative tolerance the error weights come from the absolute
  // tolerances alone, which must then be positive.
  const bool needPositive = options.relativeTolerance == 0;
  auto checkAbsolute = [&](double value, const std::string& name) {
    if (!isNonNegative(value) || (needPositive && value == 0)) {
      reject(name + (needPositive ? " must be > 0 when the relative tolerance is 0"
                                  : " must be finite and >= 0"),
             value);
    }
  };
  if (options.absoluteTolerances.empty()) {
    checkAbsolute(options.absoluteTolerance, "the absolute tolerance");
  } else {
    if (options.absoluteTolerances.size() != static_cast<size_t>(size)) {
      reject("absoluteTolerances needs one value per state (" + std::to_string(size) + ")",
             static_cast<double>(options.absoluteTolerances.size()));
    }
    for (int i = 0; i < size; ++i) {
      checkAbsolute(options.absoluteTolerances[i], "absoluteTolerances[" + std::to_string(i) + "]");
    }
  }
  if (!isNonNegative(options.initialStep)) reject("initialStep must be >= 0", options.initialStep);
  if (!isNonNegative(options.minStep)) reject("minStep must be >= 0", options.minStep);
  if (!isNonNegative(options.maxStep)) reject("maxStep must be >= 0", options.maxStep);
  if (options.maxStep > 0 && options.minStep > options.maxStep) {
    reject("minStep must not exceed maxStep (" + formatNumber(options.maxStep) + ")",
           options.minStep);
  }
  const int highestOrder = options.method == Method::Bdf ? 5 : 12;
  if (options.maxOrder < 0 || options.maxOrder > highestOrder) {
    reject(
        "maxOrder must be 0 (default) or 1 to " + std::to_string(highestOrder) + " for this method",
        options.maxOrder);
  }
}

}  // namespace kinesim::cvode::detail
