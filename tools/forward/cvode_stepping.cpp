// The CVODE stepping loop of integrateForward (forward_integrator.h).
#include <algorithm>
#include <cmath>
#include <vector>

#include "core/cvode/integrator.h"
#include "core/io/xml.h"
#include "tools/forward/integrator_diagnosis.h"

namespace kinesim::detail {

ForwardIntegrationStatistics integrateWithCvode(ForwardSystem& system,
                                                const ForwardIntegratorOptions& options,
                                                double finalTime, const ForwardRowCallback& onRow) {
  const std::string method = getForwardIntegratorName(ForwardIntegratorMethod::Cvode);
  const double tol = options.accuracy;
  // The full formulation projects once the constraint error exceeds the
  // accuracy itself, ten times Simbody's constraint tolerance, and then
  // projects to that tolerance: restarts (order 1 again) stay rare.
  std::unique_ptr<cvode::OdeSystem> ode = system.makeOde(tol, tol / 10);
  const int n = ode->getSize();
  const SimTK::State& initial = system.getInitialState();
  const double t0 = initial.getTime();
  std::vector<double> y(n), lastY(n), reportY(n), values(system.getNumStateVariables());
  system.getY(initial, y.data());
  lastY = y;

  // CVODE's local error test is looser than Simbody's Runge-Kutta one at the
  // same number: on the leg39 swings BDF at 1e-5 strayed 0.55 degrees from a
  // 1e-10 reference where RK-Merson at 1e-5 stays within 0.08. A tenth of
  // the accuracy brings it within 0.013 degrees for 3% more derivative
  // evaluations, so the setting means about the same for every integrator.
  cvode::Options o;
  o.method = cvode::Method::Bdf;
  o.relativeTolerance = tol / 10;
  o.absoluteTolerance = tol / 10;
  o.minStep = options.minimumStepSize;
  o.maxStep = options.maximumStepSize;
  std::unique_ptr<cvode::Integrator> integ;
  try {
    integ = std::make_unique<cvode::Integrator>(*ode, t0, y.data(), o);
  } catch (const std::exception& e) {
    throwIntegrationFailure(method, t0, std::string("it could not start (") + e.what() + ")",
                            diagnose(system, *ode, t0, y.data()));
  }

  ForwardIntegrationStatistics stats;
  stats.method = method;
  auto fill = [&]() {
    const cvode::Statistics s = integ->getStatistics();
    stats.stepsTaken = s.steps;
    stats.stepsAttempted = s.steps + s.errorTestFailures + s.convergenceFailures;
    stats.derivativeEvaluations = s.derivativeEvaluations;
    stats.projections = s.restarts;
  };
  const bool everyStep = !(options.reportInterval > 0);
  int report = 1;
  long stepsSinceReport = 0;
  double lastTime = t0;
  while (lastTime < finalTime) {
    double t = lastTime;
    try {
      t = integ->step(finalTime);
    } catch (const std::exception& e) {
      throwIntegrationFailure(method, lastTime, e.what(),
                              diagnose(system, *ode, lastTime, lastY.data()));
    }
    std::copy(integ->getState(), integ->getState() + n, y.data());
    const std::string bad = describeFirstNonFinite(system, y.data(), n, "the value");
    if (!bad.empty())
      throwIntegrationFailure(
          method, lastTime,
          "the step to t = " + xml::formatNumber(t) + " s made the state non-finite (" + bad + ")",
          diagnose(system, *ode, lastTime, lastY.data()));
    ++stepsSinceReport;
    // Rows at report times inside this step, before a projection restarts
    // CVODE (its interpolant covers only the step just taken).
    if (!everyStep) {
      for (double tr = std::min(finalTime, t0 + report * options.reportInterval); tr <= t;
           tr = std::min(finalTime, t0 + report * options.reportInterval)) {
        integ->interpolate(tr, reportY.data());
        system.getStateValuesFromY(tr, reportY.data(), values.data());
        fill();
        if (!onRow(tr, values)) {
          stats.cancelled = true;
          return stats;
        }
        stepsSinceReport = 0;
        ++report;
        if (tr >= finalTime) break;
      }
      if (stepsSinceReport > options.internalStepLimit)
        throwIntegrationFailure(method, t,
                                "it took more than maximum_number_of_integrator_steps (" +
                                    std::to_string(options.internalStepLimit) +
                                    ") steps between two reports",
                                "");
    }
    if (ode->handleStep(t, y.data()) == cvode::StepAction::Modified)
      integ->reinitialize(t, y.data());
    lastTime = t;
    lastY = y;
    if (everyStep) {
      system.getStateValuesFromY(t, y.data(), values.data());
      fill();
      if (!onRow(t, values)) {
        stats.cancelled = true;
        return stats;
      }
    }
  }
  fill();
  return stats;
}

}  // namespace kinesim::detail
