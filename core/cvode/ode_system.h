// The ODE y' = f(t, y) the CVODE integrator solves, as our own interface:
// no SUNDIALS or Simbody types, so a Simbody model can be wrapped in it by code
// that never sees SUNDIALS.
#pragma once

#include "core/cvode/export.h"

namespace kinesim::cvode {

// What handleStep() asks the integrator to do after an accepted step.
enum class StepAction {
  Continue,  // y was left as it is
  Modified,  // y was changed in place: restart the integrator from it
  Stop,      // end the integration here (Result::cancelled)
};

class KINESIM_CVODE_API OdeSystem {
 public:
  virtual ~OdeSystem();

  // Number of states; fixed for the whole integration, at least 1.
  virtual int getSize() const = 0;

  // Writes y' = f(t, y) to ydot (getSize() values). Return false for a
  // recoverable failure (e.g. y outside the model's valid range): CVODE then
  // retries with a smaller step. Throw to abort the integration; the exception
  // reaches the caller of integrate() or Integrator::step() unchanged.
  virtual bool calcDerivative(double t, const double* y, double* ydot) = 0;

  // Called by integrate() after every accepted internal step with the state at
  // t. May change y in place (e.g. project onto constraints) and return
  // Modified; the integrator then restarts from the new y.
  virtual StepAction handleStep(double t, double* y);

  // An analytic Jacobian df/dy is optional: without it CVODE builds one by
  // finite differences, one derivative evaluation per state.
  virtual bool providesJacobian() const;
  // Writes df/dy at (t, y) to jacobian, column-major (element (i, j) =
  // dfi/dyj at jacobian[i + j * getSize()]); the array arrives zeroed. ydot is
  // f(t, y). Return false for a recoverable failure, throw to abort.
  virtual bool calcJacobian(double t, const double* y, const double* ydot, double* jacobian);
};

}  // namespace kinesim::cvode
