// integrate(): the whole run from t0 to tFinal, handing every accepted step to
// the system and restarting CVODE whenever the system changes the state.
#include <algorithm>
#include <cmath>

#include "core/cvode/integrator.h"
#include "core/cvode/messages.h"

namespace kinesim::cvode {

using detail::formatNumber;

Result integrate(OdeSystem& system, double t0, double tFinal, double* y, const Options& options) {
  if (!(std::isfinite(t0) && std::isfinite(tFinal) && tFinal >= t0)) {
    throw CvodeError("CVODE: cannot integrate from t = " + formatNumber(t0) + " s to t = " +
                     formatNumber(tFinal) + " s (the final time must be finite and >= t0)");
  }
  Integrator integrator(system, t0, y, options);
  const int size = integrator.getSize();
  Result result;
  double t = t0;
  while (t < tFinal) {
    if (options.maxSteps > 0 && integrator.getStatistics().steps >= options.maxSteps) {
      throw CvodeError("CVODE failed at t = " + formatNumber(t) +
                       " s: took maxSteps = " + std::to_string(options.maxSteps) +
                       " steps without reaching t = " + formatNumber(tFinal) + " s");
    }
    t = integrator.step(tFinal);
    // Copied before handleStep so that, if anything later throws, y holds the
    // last accepted state.
    std::copy(integrator.getState(), integrator.getState() + size, y);
    const StepAction action = system.handleStep(t, y);
    if (action == StepAction::Modified) {
      integrator.reinitialize(t, y);
    } else if (action == StepAction::Stop) {
      result.cancelled = true;
      break;
    }
  }
  static_cast<Statistics&>(result) = integrator.getStatistics();
  result.finalTime = t;
  result.message =
      std::string(result.cancelled ? "cancelled by handleStep at t = " : "reached t = ") +
      formatNumber(t) + " s in " + std::to_string(result.steps) + " steps, " +
      std::to_string(result.restarts) + " restarts";
  return result;
}

}  // namespace kinesim::cvode
