#include "core/cvode/messages.h"

#include <cvode/cvode.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "core/cvode/integrator.h"

namespace kinesim::cvode::detail {

std::string formatNumber(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

namespace {

const char* explainFlag(int flag) {
  switch (flag) {
    case CV_TOO_MUCH_WORK:
      return "too many internal steps";
    case CV_TOO_MUCH_ACC:
      return "the requested accuracy is beyond double precision";
    case CV_ERR_FAILURE:
      return "the error test failed repeatedly or the step size reached its minimum";
    case CV_CONV_FAILURE:
      return "the Newton iteration failed to converge repeatedly or the step size reached its "
             "minimum";
    case CV_LINIT_FAIL:
      return "the dense linear solver could not be initialised";
    case CV_LSETUP_FAIL:
      return "building or factoring the Jacobian failed (singular, or the Jacobian function "
             "failed)";
    case CV_LSOLVE_FAIL:
      return "solving the dense linear system failed";
    case CV_RHSFUNC_FAIL:
      return "the derivative function failed and asked to abort";
    case CV_FIRST_RHSFUNC_ERR:
      return "the derivative function failed at the first evaluation";
    case CV_REPTD_RHSFUNC_ERR:
      return "the derivative function failed repeatedly, also with smaller steps";
    case CV_UNREC_RHSFUNC_ERR:
      return "the derivative function failed and the step could not be retried";
    case CV_NLS_INIT_FAIL:
    case CV_NLS_SETUP_FAIL:
    case CV_NLS_FAIL:
      return "the nonlinear solver failed";
    case CV_TOO_CLOSE:
      return "the final time is too close to the initial time";
    case CV_MEM_FAIL:
      return "out of memory";
    case CV_ILL_INPUT:
      return "invalid input";
    case CV_BAD_T:
      return "the time is outside the last step";
    default:
      return "unexpected failure";
  }
}

}  // namespace

std::string describeFlag(int flag) {
  std::string text = explainFlag(flag);
  // CVodeGetReturnFlagName returns a malloc'ed string.
  if (char* name = CVodeGetReturnFlagName(flag)) {
    text += std::string(" [") + name + "]";
    std::free(name);
  }
  return text;
}

void requireFinite(const double* values, int size, const std::string& what) {
  for (int i = 0; i < size; ++i) {
    if (!std::isfinite(values[i])) {
      throw CvodeError(what + "[" + std::to_string(i) + "] = " + formatNumber(values[i]) +
                       " is not finite");
    }
  }
}

}  // namespace kinesim::cvode::detail
