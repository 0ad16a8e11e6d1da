#include "tools/forward/forward_system.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/log.h"
#include "tools/forward/independent_dynamics.h"
#include "tools/forward/independent_system.h"

namespace kinesim {

namespace {

// ---- Independent ------------------------------------------------------------

// CVODE calls the dynamics directly: no Simbody realization in between.
class IndependentOde : public cvode::OdeSystem {
 public:
  explicit IndependentOde(IndependentDynamics& dynamics) : dynamics_(dynamics) {}
  int getSize() const override { return dynamics_.getSize(); }
  bool calcDerivative(double t, const double* y, double* ydot) override {
    dynamics_.calcDerivative(t, y, ydot);
    // A non-finite derivative is recoverable: CVODE retries a smaller step,
    // and fails with the time if that never helps.
    for (int i = 0; i < dynamics_.getSize(); ++i)
      if (!std::isfinite(ydot[i])) return false;
    return true;
  }

 private:
  IndependentDynamics& dynamics_;
};

class IndependentForwardSystem : public ForwardSystem {
 public:
  IndependentForwardSystem(const Model& model, const ActuatorControls& controls,
                           const SimTK::State& initial, const ExternalLoads* loads)
      : layout_(model), dynamics_(model, &controls, {}, loads), system_(dynamics_) {
    std::vector<double> y(dynamics_.getSize());
    dynamics_.initializeFrom(initial, y.data());
    initial_ = system_.makeState(initial.getTime(), y.data());
  }
  ForwardFormulation getFormulation() const override { return ForwardFormulation::Independent; }
  int getNumStateVariables() const override { return layout_.getNumStateVariables(); }
  const SimTK::System& getSystem() const override { return system_; }
  const SimTK::State& getInitialState() const override { return initial_; }
  void getStateValues(const SimTK::State& s, double* values) const override {
    std::vector<double> y(dynamics_.getSize());
    system_.getY(s, y.data());
    dynamics_.calcStateValues(y.data(), values);
  }
  std::unique_ptr<cvode::OdeSystem> makeOde(double, double) override {
    return std::make_unique<IndependentOde>(dynamics_);
  }
  void getY(const SimTK::State& s, double* y) const override { system_.getY(s, y); }
  void getStateValuesFromY(double, const double* y, double* values) override {
    dynamics_.calcStateValues(y, values);
  }
  std::string getYPath(int i) const override { return dynamics_.getStatePath(i); }
  std::string explainDerivativeFailure(double t, const double* y) override {
    std::vector<double> ydot(dynamics_.getSize());
    dynamics_.calcDerivative(t, y, ydot.data());
    return dynamics_.describeSingularity();
  }

 private:
  StateLayout layout_;
  IndependentDynamics dynamics_;
  IndependentSystem system_;
  SimTK::State initial_;
};

// ---- Full -------------------------------------------------------------------

// The model's MultibodySystem for CVODE: derivatives by realizing to
// Acceleration; after accepted steps, projection onto the constraints, but
// only once their error exceeds a threshold looser than the projection's
// accuracy (each projection restarts CVODE at order 1).
class FullOde : public cvode::OdeSystem {
 public:
  FullOde(const Model& model, const SimTK::State& initial, double threshold, double accuracy)
      : model_(model), state_(initial), threshold_(threshold), accuracy_(accuracy) {}
  int getSize() const override { return state_.getNY(); }
  bool calcDerivative(double t, const double* y, double* ydot) override {
    load(t, y);
    model_.getSystem().realize(state_, SimTK::Stage::Acceleration);
    const SimTK::Vector& yd = state_.getYDot();
    for (int i = 0; i < yd.size(); ++i) {
      ydot[i] = yd[i];
      if (!std::isfinite(ydot[i])) return false;
    }
    return true;
  }
  cvode::StepAction handleStep(double t, double* y) override {
    load(t, y);
    model_.getSystem().realize(state_, SimTK::Stage::Velocity);
    double worst = 0;
    for (int i = 0; i < state_.getNQErr(); ++i)
      worst = std::max(worst, std::fabs(state_.getQErr()[i]));
    for (int i = 0; i < state_.getNUErr(); ++i)
      worst = std::max(worst, std::fabs(state_.getUErr()[i]));
    if (!(worst > threshold_)) return cvode::StepAction::Continue;
    model_.getSystem().project(state_, accuracy_);
    const SimTK::Vector& projected = state_.getY();
    for (int i = 0; i < projected.size(); ++i) y[i] = projected[i];
    return cvode::StepAction::Modified;
  }

 private:
  void load(double t, const double* y) {
    state_.setTime(t);
    SimTK::Vector& Y = state_.updY();
    for (int i = 0; i < Y.size(); ++i) Y[i] = y[i];
  }
  const Model& model_;
  SimTK::State state_;
  double threshold_;
  double accuracy_;
};

class FullForwardSystem : public ForwardSystem {
 public:
  FullForwardSystem(const Model& model, const SimTK::State& initial)
      : model_(model), layout_(model), initial_(initial), scratch_(initial) {}
  ForwardFormulation getFormulation() const override { return ForwardFormulation::Full; }
  int getNumStateVariables() const override { return layout_.getNumStateVariables(); }
  const SimTK::System& getSystem() const override { return model_.getSystem(); }
  const SimTK::State& getInitialState() const override { return initial_; }
  void getStateValues(const SimTK::State& s, double* values) const override {
    layout_.getValues(s, values);
  }
  std::unique_ptr<cvode::OdeSystem> makeOde(double threshold, double accuracy) override {
    return std::make_unique<FullOde>(model_, initial_, threshold, accuracy);
  }
  void getY(const SimTK::State& s, double* y) const override {
    for (int i = 0; i < s.getNY(); ++i) y[i] = s.getY()[i];
  }
  void getStateValuesFromY(double t, const double* y, double* values) override {
    scratch_.setTime(t);
    for (int i = 0; i < scratch_.getNY(); ++i) scratch_.updY()[i] = y[i];
    layout_.getValues(scratch_, values);
  }
  std::string getYPath(int i) const override {
    const int nq = initial_.getNQ(), nu = initial_.getNU();
    const ModelDescription& m = model_.getDescription();
    if (i < nq) {
      const int c = model_.findCoordinateForQIndex(i);
      return c >= 0 ? m.getCoordinatePath(c) + "/value" : "q[" + std::to_string(i) + "]";
    }
    if (i < nq + nu) {
      const int c = model_.findCoordinateForQIndex(i - nq);  // q and u line up (no quaternions)
      return c >= 0 ? m.getCoordinatePath(c) + "/speed" : "u[" + std::to_string(i - nq) + "]";
    }
    // z: two per simulated muscle, in model order (every muscle is simulated
    // in a forward run).
    const int k = i - nq - nu;
    const int mu = k / 2;
    if (mu < model_.getNumMuscles())
      return m.muscles[mu].getPath() + (k % 2 == 0 ? "/activation" : "/fiber_length");
    return "z[" + std::to_string(k) + "]";
  }

 private:
  const Model& model_;
  StateLayout layout_;
  SimTK::State initial_;
  SimTK::State scratch_;
};

}  // namespace

ForwardSystem::~ForwardSystem() = default;

std::string ForwardSystem::explainDerivativeFailure(double, const double*) { return ""; }

std::unique_ptr<ForwardSystem> makeForwardSystem(Model& model, const ActuatorControls& controls,
                                                 const SimTK::State& initial,
                                                 ForwardFormulation formulation,
                                                 const ExternalLoads* loads) {
  const ActuatorControls* c = &controls;
  model.setControlFunction([c](int actuator, double t) { return c->calcControl(actuator, t); });
  const bool hasLoads = loads && loads->getNumForces() > 0;
  if (hasLoads && formulation == ForwardFormulation::Full)
    throw Error(
        "external loads are applied by the free-coordinate formulation only; remove "
        "<formulation>full</formulation> (Kinesim's setting) to run with them.");
  if (formulation == ForwardFormulation::Independent) {
    const std::string why = IndependentDynamics::findUnsupportedReason(model);
    if (why.empty())
      return std::make_unique<IndependentForwardSystem>(model, controls, initial, loads);
    if (hasLoads)
      throw Error(
          "external loads are applied by the free-coordinate formulation only, and it cannot "
          "run this model because " +
          why + ".");
    log::info(
        "Integrating every coordinate with Simbody's constraint projection (the full "
        "formulation): the free-coordinate one cannot run this model because " +
        why + ".");
  }
  return std::make_unique<FullForwardSystem>(model, initial);
}

}  // namespace kinesim
