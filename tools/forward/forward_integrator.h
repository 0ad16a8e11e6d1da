// Integrating a ForwardSystem from its initial state to a final time with one
// of the three integrators, stepping as OpenSim's Manager does: Simbody's
// Runge-Kutta integrators are told to return after every internal step (so
// rows fall at the integrator's own times), with accuracy =
// integrator_error_tolerance, the minimum and maximum step sizes and the
// internal step limit per stepTo call; the constraint tolerance is Simbody's
// default (accuracy / 10). CVODE (BDF) runs with relative and absolute
// tolerances of integrator_error_tolerance / 10 (its error test is looser
// than RK's at the same number; see cvode_stepping.cpp) and the same step
// bounds, one internal step at a time.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "core/error.h"
#include "tools/forward/forward_settings.h"
#include "tools/forward/forward_system.h"

namespace kinesim {

struct ForwardIntegratorOptions {
  ForwardIntegratorMethod method = ForwardIntegratorMethod::RungeKuttaMerson;
  double accuracy = 1e-5;
  double minimumStepSize = 1e-8;
  double maximumStepSize = 1;
  int internalStepLimit = 20000;  // per stepTo call (per report interval)
  // 0: a row after every internal step; > 0: rows at t0 + k * interval and
  // at the final time.
  double reportInterval = 0;
};

struct ForwardIntegrationStatistics {
  std::string method;  // "RungeKuttaMerson", ...
  long stepsTaken = 0;
  long stepsAttempted = 0;
  long derivativeEvaluations = 0;  // Simbody's realizations, CVODE's f calls
  long projections = 0;            // (CVODE: restarts after projection)
  bool cancelled = false;
};

// An integration that failed. The message names the integrator, the time and
// the state variable that went wrong.
class ForwardIntegrationError : public Error {
 public:
  ForwardIntegrationError(const std::string& message, double time) : Error(message), time_(time) {}
  double getTime() const { return time_; }

 private:
  double time_;
};

// Called with each output row after the initial state: time and OpenSim's
// state values (StateLayout order). Return false to stop (cancel): the
// integration returns at once with `cancelled` set.
using ForwardRowCallback = std::function<bool(double time, const std::vector<double>& values)>;

// Throws ForwardIntegrationError when the integrator fails or a state
// becomes NaN or infinite; rows reported until then stay reported.
ForwardIntegrationStatistics integrateForward(ForwardSystem& system,
                                              const ForwardIntegratorOptions& options,
                                              double finalTime, const ForwardRowCallback& onRow);

}  // namespace kinesim
