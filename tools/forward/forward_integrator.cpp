#include "tools/forward/forward_integrator.h"

#include <cmath>
#include <memory>

#include "core/io/xml.h"
#include "tools/forward/integrator_diagnosis.h"

namespace kinesim {

namespace detail {

std::string describeFirstNonFinite(const ForwardSystem& system, const double* y, int n,
                                   const std::string& what) {
  for (int i = 0; i < n; ++i)
    if (!std::isfinite(y[i]))
      return what + " of " + system.getYPath(i) + " is " + xml::formatNumber(y[i]);
  return "";
}

std::string diagnose(ForwardSystem& system, cvode::OdeSystem& ode, double t, const double* y) {
  const int n = ode.getSize();
  std::string d = describeFirstNonFinite(system, y, n, "the value");
  if (!d.empty()) return d;
  d = system.explainDerivativeFailure(t, y);
  if (!d.empty()) return d;
  std::vector<double> ydot(n, 0.0);
  try {
    ode.calcDerivative(t, y, ydot.data());
  } catch (const std::exception& e) {
    return std::string("the derivative could not be computed (") + e.what() + ")";
  }
  return describeFirstNonFinite(system, ydot.data(), n, "the time derivative");
}

void throwIntegrationFailure(const std::string& method, double t, const std::string& what,
                             const std::string& diagnosis) {
  std::string message = "Forward dynamics: the " + method +
                        " integrator failed at t = " + xml::formatNumber(t) + " s: " + what;
  if (!diagnosis.empty()) message += "; at that time " + diagnosis;
  message += ".";
  throw ForwardIntegrationError(message, t);
}

}  // namespace detail

namespace {

std::unique_ptr<SimTK::Integrator> makeSimbodyIntegrator(ForwardIntegratorMethod method,
                                                         const SimTK::System& system) {
  if (method == ForwardIntegratorMethod::RungeKuttaFeldberg)
    return std::make_unique<SimTK::RungeKuttaFeldbergIntegrator>(system);
  return std::make_unique<SimTK::RungeKuttaMersonIntegrator>(system);
}

// The first line of a Simbody exception (its messages run to several lines).
std::string firstLine(const std::string& text) {
  const size_t end = text.find('\n');
  return end == std::string::npos ? text : text.substr(0, end);
}

ForwardIntegrationStatistics integrateWithSimbody(ForwardSystem& system,
                                                  const ForwardIntegratorOptions& options,
                                                  double finalTime,
                                                  const ForwardRowCallback& onRow) {
  const std::string method = getForwardIntegratorName(options.method);
  std::unique_ptr<SimTK::Integrator> integ =
      makeSimbodyIntegrator(options.method, system.getSystem());
  integ->setAccuracy(options.accuracy);
  integ->setMinimumStepSize(options.minimumStepSize);
  integ->setMaximumStepSize(options.maximumStepSize);
  integ->setInternalStepLimit(options.internalStepLimit);
  const bool everyStep = !(options.reportInterval > 0);
  integ->setReturnEveryInternalStep(everyStep);

  const int n = system.getSize();
  std::vector<double> values(system.getNumStateVariables());
  std::vector<double> y(n), lastY(n);
  ForwardIntegrationStatistics stats;
  stats.method = method;
  // The state y at the last accepted step is kept (cheaply) to say what went
  // wrong if the next step fails.
  auto diagnoseY = [&](double t, const double* yAt) {
    std::unique_ptr<cvode::OdeSystem> ode = system.makeOde(INFINITY, options.accuracy / 10);
    return detail::diagnose(system, *ode, t, yAt);
  };

  system.getY(system.getInitialState(), lastY.data());
  try {
    integ->initialize(system.getInitialState());
  } catch (const std::exception& e) {
    detail::throwIntegrationFailure(method, system.getInitialState().getTime(),
                                    "it could not start (" + firstLine(e.what()) + ")",
                                    diagnoseY(system.getInitialState().getTime(), lastY.data()));
  }
  const double t0 = integ->getTime();
  double lastTime = t0;
  int report = 1;
  while (lastTime < finalTime) {
    const double target =
        everyStep ? finalTime : std::min(finalTime, t0 + report * options.reportInterval);
    SimTK::Integrator::SuccessfulStepStatus status = SimTK::Integrator::InvalidSuccessfulStepStatus;
    try {
      status = integ->stepTo(target);
    } catch (const std::exception& e) {
      detail::throwIntegrationFailure(method, lastTime, firstLine(e.what()),
                                      diagnoseY(lastTime, lastY.data()));
    }
    if (status == SimTK::Integrator::StartOfContinuousInterval) continue;
    if (status == SimTK::Integrator::ReachedStepLimit)
      detail::throwIntegrationFailure(
          method, integ->getTime(),
          "it took more than maximum_number_of_integrator_steps (" +
              std::to_string(options.internalStepLimit) +
              ") steps without reaching t = " + xml::formatNumber(target) + " s",
          "");
    const SimTK::State& s = integ->getState();
    const double t = s.getTime();
    if (!(t > lastTime)) {
      if (status == SimTK::Integrator::EndOfSimulation) break;
      continue;
    }
    system.getY(s, y.data());
    const std::string bad = detail::describeFirstNonFinite(system, y.data(), n, "the value");
    if (!bad.empty())
      detail::throwIntegrationFailure(
          method, lastTime,
          "the step to t = " + xml::formatNumber(t) + " s made the state non-finite (" + bad + ")",
          diagnoseY(lastTime, lastY.data()));
    lastTime = t;
    lastY.swap(y);
    if (!everyStep && t >= target) ++report;
    system.getStateValues(s, values.data());
    stats.stepsTaken = integ->getNumStepsTaken();
    stats.stepsAttempted = integ->getNumStepsAttempted();
    stats.derivativeEvaluations = integ->getNumRealizations();
    stats.projections = integ->getNumProjections();
    if (!onRow(t, values)) {
      stats.cancelled = true;
      return stats;
    }
    if (status == SimTK::Integrator::EndOfSimulation) break;
  }
  return stats;
}

}  // namespace

ForwardIntegrationStatistics integrateForward(ForwardSystem& system,
                                              const ForwardIntegratorOptions& options,
                                              double finalTime, const ForwardRowCallback& onRow) {
  if (options.method == ForwardIntegratorMethod::Cvode)
    return detail::integrateWithCvode(system, options, finalTime, onRow);
  return integrateWithSimbody(system, options, finalTime, onRow);
}

}  // namespace kinesim
