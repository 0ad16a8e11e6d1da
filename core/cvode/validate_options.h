// Private: checks Options before they reach CVODE, whose own messages about
// bad input are terse and go through its error handler.
#pragma once

#include "core/cvode/options.h"

namespace kinesim::cvode::detail {

// Throws CvodeError naming the first invalid setting.
void validateOptions(const Options& options, int size);

}  // namespace kinesim::cvode::detail
