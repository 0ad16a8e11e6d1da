// Integrator: CVODE in one-step mode (CV_ONE_STEP with a stop time), so the
// caller sees every accepted internal step and can restart after changing y.
#include "core/cvode/integrator.h"

#include <cvode/cvode.h>
#include <cvode/cvode_ls.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "core/cvode/callbacks.h"
#include "core/cvode/messages.h"
#include "core/cvode/sundials_handles.h"
#include "core/cvode/validate_options.h"

namespace kinesim::cvode {

using namespace detail;

struct Integrator::Impl {
  Impl(OdeSystem& system, const Options& o) : callbacks(system), options(o) {}

  CallbackState callbacks;
  Options options;
  int size = 0;
  double time = 0;
  Statistics beforeRestart;  // CVodeReInit resets CVODE's counters; these are the earlier totals
  // Declaration order is destruction order reversed: CVODE's memory goes
  // first and the context, which every other object refers to, last.
  Context context;
  Vector y;  // the state at `time`; CVode() writes each step's result here
  Vector absoluteTolerances;
  Matrix jacobian;
  LinearSolver linearSolver;
  CvodeMemory memory;
  // Consecutive accepted steps that left t unchanged (t + h == t). CVODE
  // only warns and carries on, but that is how approaching a boundary the
  // system cannot cross ends (a derivative that is NaN or returns false
  // beyond some t or y): the steps shrink until they no longer advance t.
  int stalledSteps = 0;

  void* cvode() const { return memory.get(); }

  // Setup calls: any failure here is a bug or bad input, not a hard ODE.
  void require(int flag, const char* call) const {
    if (flag < 0) throw CvodeError(setupFailure(call, describeFlag(flag)));
  }
  template <class T>
  T* require(T* created, const char* call) const {
    if (!created) throw CvodeError(setupFailure(call, "it returned no object"));
    return created;
  }
  std::string setupFailure(const char* call, const std::string& why) const {
    std::string text = std::string("CVODE setup failed in ") + call + ": " + why;
    if (!callbacks.lastCvodeMessage.empty()) text += " (CVODE: " + callbacks.lastCvodeMessage + ")";
    return text;
  }

  [[noreturn]] void failStep(const std::string& why) const {
    sunrealtype reached = time, stepSize = 0;
    CVodeGetCurrentTime(cvode(), &reached);
    CVodeGetCurrentStep(cvode(), &stepSize);
    std::string text = "CVODE failed at t = " + formatNumber(reached) + " s: " + why +
                       " (step size " + formatNumber(stepSize) + ")";
    if (!callbacks.lastFailure.empty())
      text += "; last recoverable failure: " + callbacks.lastFailure;
    if (!callbacks.lastCvodeMessage.empty()) text += "; CVODE: " + callbacks.lastCvodeMessage;
    throw CvodeError(text);
  }

  // CVODE's counters since the last (re)start.
  Statistics readCounters() const {
    Statistics s;
    CVodeGetNumSteps(cvode(), &s.steps);
    CVodeGetNumJacEvals(cvode(), &s.jacobianEvaluations);
    CVodeGetNumErrTestFails(cvode(), &s.errorTestFailures);
    CVodeGetNumNonlinSolvConvFails(cvode(), &s.convergenceFailures);
    CVodeGetLastStep(cvode(), &s.lastStepSize);
    CVodeGetLastOrder(cvode(), &s.lastOrder);
    return s;
  }

  void setOptionalInputs() {
    const Options& o = options;
    if (o.absoluteTolerances.empty()) {
      require(CVodeSStolerances(cvode(), o.relativeTolerance, o.absoluteTolerance),
              "CVodeSStolerances");
    } else {
      absoluteTolerances.reset(require(N_VNew_Serial(size, context.get()), "N_VNew_Serial"));
      std::copy(o.absoluteTolerances.begin(), o.absoluteTolerances.end(),
                N_VGetArrayPointer(absoluteTolerances.get()));
      require(CVodeSVtolerances(cvode(), o.relativeTolerance, absoluteTolerances.get()),
              "CVodeSVtolerances");
    }
    // CVODE treats 0 as "choose" for these, but rejects an explicit 0 order.
    if (o.initialStep > 0) require(CVodeSetInitStep(cvode(), o.initialStep), "CVodeSetInitStep");
    if (o.minStep > 0) require(CVodeSetMinStep(cvode(), o.minStep), "CVodeSetMinStep");
    if (o.maxStep > 0) require(CVodeSetMaxStep(cvode(), o.maxStep), "CVodeSetMaxStep");
    if (o.maxOrder > 0) require(CVodeSetMaxOrd(cvode(), o.maxOrder), "CVodeSetMaxOrd");
  }
};

Integrator::Integrator(OdeSystem& system, double t0, const double* y0, const Options& options)
    : impl_(std::make_unique<Impl>(system, options)) {
  Impl& m = *impl_;
  m.size = system.getSize();
  validateOptions(options, m.size);
  if (!std::isfinite(t0)) throw CvodeError("CVODE: the initial time is " + formatNumber(t0));
  requireFinite(y0, m.size, "CVODE: the initial state y0");
  m.callbacks.size = m.size;
  m.time = t0;

  SUNContext context = nullptr;
  m.require(SUNContext_Create(nullptr, &context), "SUNContext_Create");
  m.context.reset(context);
  m.y.reset(m.require(N_VNew_Serial(m.size, context), "N_VNew_Serial"));
  std::copy(y0, y0 + m.size, N_VGetArrayPointer(m.y.get()));

  m.memory.reset(m.require(CVodeCreate(options.method == Method::Bdf ? CV_BDF : CV_ADAMS, context),
                           "CVodeCreate"));
  // Before anything else, so CVODE's messages reach our exceptions, not stderr.
  m.require(CVodeSetErrHandlerFn(m.cvode(), handleCvodeMessage, &m.callbacks),
            "CVodeSetErrHandlerFn");
  m.require(CVodeInit(m.cvode(), detail::calcDerivative, t0, m.y.get()), "CVodeInit");
  m.require(CVodeSetUserData(m.cvode(), &m.callbacks), "CVodeSetUserData");
  m.setOptionalInputs();

  m.jacobian.reset(m.require(SUNDenseMatrix(m.size, m.size, context), "SUNDenseMatrix"));
  m.linearSolver.reset(
      m.require(SUNLinSol_Dense(m.y.get(), m.jacobian.get(), context), "SUNLinSol_Dense"));
  m.require(CVodeSetLinearSolver(m.cvode(), m.linearSolver.get(), m.jacobian.get()),
            "CVodeSetLinearSolver");
  if (system.providesJacobian()) {
    m.require(CVodeSetJacFn(m.cvode(), detail::calcJacobian), "CVodeSetJacFn");
  }
}

Integrator::~Integrator() = default;

double Integrator::step(double tStop) {
  Impl& m = *impl_;
  if (!(tStop >= m.time)) {
    throw CvodeError("CVODE: cannot step from t = " + formatNumber(m.time) +
                     " s back to t = " + formatNumber(tStop) + " s");
  }
  if (tStop == m.time) return m.time;
  // Set on every call: the stop time must survive restarts and may change.
  m.require(CVodeSetStopTime(m.cvode(), tStop), "CVodeSetStopTime");
  m.callbacks.exception = nullptr;
  m.callbacks.lastCvodeMessage.clear();

  sunrealtype reached = m.time;
  const int flag = CVode(m.cvode(), tStop, m.y.get(), &reached, CV_ONE_STEP);
  if (m.callbacks.exception) std::rethrow_exception(m.callbacks.exception);
  if (flag < 0) m.failStep(describeFlag(flag));
  m.stalledSteps = reached == m.time ? m.stalledSteps + 1 : 0;
  m.time = reached;
  // As many as CVODE's default number of "t + h = t" warnings.
  constexpr int kMaxStalledSteps = 10;
  if (m.stalledSteps >= kMaxStalledSteps) {
    m.failStep("the step size fell below the round-off of t, so t no longer advances");
  }
  return reached;
}

void Integrator::reinitialize(double t, const double* y) {
  Impl& m = *impl_;
  if (!std::isfinite(t)) throw CvodeError("CVODE: the restart time is " + formatNumber(t));
  requireFinite(y, m.size, "CVODE: the restart state at t = " + formatNumber(t) + " s, y");
  m.beforeRestart = getStatistics();
  ++m.beforeRestart.restarts;
  std::copy(y, y + m.size, N_VGetArrayPointer(m.y.get()));
  m.require(CVodeReInit(m.cvode(), t, m.y.get()), "CVodeReInit");
  m.time = t;
  m.stalledSteps = 0;
}

void Integrator::interpolate(double t, double* y) const {
  const Impl& m = *impl_;
  // A vector that writes straight into the caller's array.
  Vector out(m.require(N_VMake_Serial(m.size, y, m.context.get()), "N_VMake_Serial"));
  const int flag = CVodeGetDky(m.cvode(), t, 0, out.get());
  if (flag < 0) {
    const Statistics s = getStatistics();
    throw CvodeError("CVODE cannot interpolate at t = " + formatNumber(t) +
                     " s: the last step covers [" + formatNumber(m.time - s.lastStepSize) + ", " +
                     formatNumber(m.time) + "] s");
  }
}

double Integrator::getTime() const { return impl_->time; }

const double* Integrator::getState() const { return N_VGetArrayPointer(impl_->y.get()); }

int Integrator::getSize() const { return impl_->size; }

Statistics Integrator::getStatistics() const {
  const Impl& m = *impl_;
  const Statistics now = m.readCounters();
  Statistics total = m.beforeRestart;
  total.steps += now.steps;
  total.jacobianEvaluations += now.jacobianEvaluations;
  total.errorTestFailures += now.errorTestFailures;
  total.convergenceFailures += now.convergenceFailures;
  // Our own count: it includes finite-difference Jacobians and survives restarts.
  total.derivativeEvaluations = m.callbacks.derivativeEvaluations;
  if (now.steps > 0) {
    total.lastStepSize = now.lastStepSize;
    total.lastOrder = now.lastOrder;
  }
  return total;
}

}  // namespace kinesim::cvode
