// Shared by the two stepping loops (forward_integrator.cpp, cvode_stepping.cpp):
// naming the state that went wrong when an integration fails.
#pragma once

#include <string>

#include "tools/forward/forward_integrator.h"

namespace kinesim::detail {

// "" if all n values are finite, else "<path of the first one> is nan".
std::string describeFirstNonFinite(const ForwardSystem& system, const double* y, int n,
                                   const std::string& what);

// Why a state went wrong: its first non-finite component, else what the
// system can explain (ForwardSystem::explainDerivativeFailure), else the
// first non-finite derivative there (computed with `ode`), else "".
std::string diagnose(ForwardSystem& system, cvode::OdeSystem& ode, double t, const double* y);

// "<method> failed at t = ... s: <what>" plus the diagnosis, if any.
[[noreturn]] void throwIntegrationFailure(const std::string& method, double t,
                                          const std::string& what, const std::string& diagnosis);

ForwardIntegrationStatistics integrateWithCvode(ForwardSystem& system,
                                                const ForwardIntegratorOptions& options,
                                                double finalTime, const ForwardRowCallback& onRow);

}  // namespace kinesim::detail
