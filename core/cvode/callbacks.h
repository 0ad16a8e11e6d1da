// Private: the C callbacks CVODE calls, and what they record for error
// messages. C++ exceptions must not unwind through SUNDIALS' C frames, so the
// callbacks catch them, store them and return CVODE's "unrecoverable" code;
// the integrator rethrows them once CVode() has returned.
#pragma once

#include <cvode/cvode.h>
#include <sundials/sundials_matrix.h>

#include <exception>
#include <string>

#include "core/cvode/ode_system.h"

namespace kinesim::cvode::detail {

struct CallbackState {
  explicit CallbackState(OdeSystem& s) : system(s) {}
  OdeSystem& system;
  int size = 0;
  long derivativeEvaluations = 0;
  std::exception_ptr exception;  // thrown by the system, rethrown after CVode()
  std::string lastFailure;       // the latest recoverable failure; names its own time
  std::string lastCvodeMessage;  // CVODE's own text for its last error
};

int calcDerivative(sunrealtype t, N_Vector y, N_Vector ydot, void* state);
int calcJacobian(sunrealtype t, N_Vector y, N_Vector ydot, SUNMatrix jacobian, void* state,
                 N_Vector, N_Vector, N_Vector);
// Keeps CVODE's messages for our exceptions instead of printing them.
void handleCvodeMessage(int code, const char* module, const char* function, char* message,
                        void* state);

}  // namespace kinesim::cvode::detail
