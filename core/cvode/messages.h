// Private: the wording of our error messages.
#pragma once

#include <string>

namespace kinesim::cvode::detail {

// Up to 6 significant digits, like printf's %g: "0.1234", "1e-12", "nan".
std::string formatNumber(double value);

// What a negative CVode() return flag means, in words, with CVODE's own name
// for it: "the error test failed repeatedly ... [CV_ERR_FAILURE]".
std::string describeFlag(int flag);

// Throws CvodeError if a value is not finite, naming it: "<what>[<i>] = nan".
void requireFinite(const double* values, int size, const std::string& what);

}  // namespace kinesim::cvode::detail
