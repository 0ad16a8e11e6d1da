// CVODE (SUNDIALS 6) behind our own API. The SUNDIALS code lives inside
// libkinesim_cvode with its symbols hidden, so this library can share a
// process with Simbody, whose libSimTKmath exports functions of the same names.
// Nothing here exposes a SUNDIALS type.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>

#include "core/cvode/export.h"
#include "core/cvode/ode_system.h"
#include "core/cvode/options.h"

namespace kinesim::cvode {

// Invalid options or state, or a failed integration. The message names the
// time and the failure, e.g. "CVODE failed at t = 0.1234 s: the error test
// failed repeatedly (step size 1e-12)".
class KINESIM_CVODE_API CvodeError : public std::runtime_error {
 public:
  explicit CvodeError(const std::string& message);
  ~CvodeError() override;
};

// Counters, summed over restarts.
struct Statistics {
  long steps = 0;                  // accepted internal steps
  long derivativeEvaluations = 0;  // calls of calcDerivative, including finite-difference Jacobians
  long jacobianEvaluations = 0;    // Jacobians built (analytic or by finite differences)
  long errorTestFailures = 0;      // rejected steps
  long convergenceFailures = 0;    // Newton iterations that failed to converge
  long restarts = 0;               // reinitialize() calls (handleStep returning Modified)
  double lastStepSize = 0;         // size of the last accepted step
  int lastOrder = 0;               // method order of the last accepted step
};

struct Result : Statistics {
  double finalTime = 0;  // tFinal, or the time handleStep stopped at
  bool cancelled = false;
  std::string message;  // one line for a log
};

// One integration in progress, for callers that drive the steps themselves.
// Not copyable; one thread at a time.
class KINESIM_CVODE_API Integrator {
 public:
  // Copies y0 (system.getSize() values). Throws CvodeError on invalid options
  // or a non-finite y0.
  Integrator(OdeSystem& system, double t0, const double* y0, const Options& options);
  ~Integrator();
  Integrator(const Integrator&) = delete;
  Integrator& operator=(const Integrator&) = delete;

  // Takes one accepted internal step toward tStop, never past it, and returns
  // the new time (tStop exactly once it is reached; no step if already there).
  // tStop must not be behind getTime(). Throws CvodeError if CVODE fails, or
  // rethrows what calcDerivative/calcJacobian threw.
  double step(double tStop);

  // Restarts from (t, y), e.g. after projecting y. Keeps CVODE's allocations
  // (CVodeReInit) but not its history: the next steps start at order 1.
  void reinitialize(double t, const double* y);

  // y(t) interpolated within the last step, t in [getTime() - lastStepSize,
  // getTime()]. Throws CvodeError outside that interval.
  void interpolate(double t, double* y) const;

  double getTime() const;
  const double* getState() const;  // getSize() values at getTime()
  int getSize() const;
  Statistics getStatistics() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Integrates system from t0 to tFinal (>= t0) starting from y, calling
// system.handleStep after every accepted internal step, and restarting when it
// returns Modified. On return y holds the state at Result::finalTime. Throws
// CvodeError on failure, or when more than options.maxSteps steps would be
// needed; y then holds the last accepted state.
KINESIM_CVODE_API Result integrate(OdeSystem& system, double t0, double tFinal, double* y,
                                   const Options& options);

}  // namespace kinesim::cvode
