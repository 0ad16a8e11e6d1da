#include "core/cvode/callbacks.h"

#include <nvector/nvector_serial.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <cmath>
#include <string>

#include "core/cvode/messages.h"

namespace kinesim::cvode::detail {

namespace {

// CVODE's return codes for user functions.
constexpr int kOk = 0;
constexpr int kRecoverable = 1;
constexpr int kUnrecoverable = -1;

}  // namespace

int calcDerivative(sunrealtype t, N_Vector y, N_Vector ydot, void* data) {
  auto& state = *static_cast<CallbackState*>(data);
  ++state.derivativeEvaluations;
  try {
    double* out = N_VGetArrayPointer(ydot);
    if (!state.system.calcDerivative(t, N_VGetArrayPointer(y), out)) {
      state.lastFailure = "calcDerivative returned false at t = " + formatNumber(t) + " s";
      return kRecoverable;
    }
    // A NaN would otherwise only show up as a mysterious error-test failure;
    // treating it as recoverable lets a smaller step avoid it when it can.
    for (int i = 0; i < state.size; ++i) {
      if (!std::isfinite(out[i])) {
        state.lastFailure = "y'[" + std::to_string(i) + "] = " + formatNumber(out[i]) +
                            " at t = " + formatNumber(t) + " s";
        return kRecoverable;
      }
    }
    return kOk;
  } catch (...) {
    state.exception = std::current_exception();
    return kUnrecoverable;
  }
}

int calcJacobian(sunrealtype t, N_Vector y, N_Vector ydot, SUNMatrix jacobian, void* data, N_Vector,
                 N_Vector, N_Vector) {
  auto& state = *static_cast<CallbackState*>(data);
  try {
    // A dense SUNMatrix stores its columns one after another.
    if (!state.system.calcJacobian(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot),
                                   SUNDenseMatrix_Data(jacobian))) {
      state.lastFailure = "calcJacobian returned false at t = " + formatNumber(t) + " s";
      return kRecoverable;
    }
    return kOk;
  } catch (...) {
    state.exception = std::current_exception();
    return kUnrecoverable;
  }
}

void handleCvodeMessage(int code, const char*, const char*, char* message, void* data) {
  // Positive codes are warnings (e.g. "t + h = t"); they are not failures.
  if (code < 0) static_cast<CallbackState*>(data)->lastCvodeMessage = message ? message : "";
}

}  // namespace kinesim::cvode::detail
