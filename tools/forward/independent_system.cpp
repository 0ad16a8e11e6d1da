#include "tools/forward/independent_system.h"

#include <vector>

namespace kinesim {

namespace {

// Holds q = θ, u = θ̇ and z, and fills their derivatives from the dynamics.
class StateGuts : public SimTK::Subsystem::Guts {
 public:
  explicit StateGuts(IndependentDynamics& dynamics)
      : Guts("Forward dynamics states", "1"),
        dynamics_(&dynamics),
        y_(dynamics.getSize()),
        ydot_(dynamics.getSize()) {}
  Guts* cloneImpl() const override { return new StateGuts(*this); }

  int realizeSubsystemTopologyImpl(SimTK::State& s) const override {
    const int ni = dynamics_->getNumIndependent();
    const SimTK::SubsystemIndex me = getMySubsystemIndex();
    s.allocateQ(me, SimTK::Vector(ni, 0.0));
    s.allocateU(me, SimTK::Vector(ni, 0.0));
    s.allocateZ(me, SimTK::Vector(2 * dynamics_->getNumMuscles(), 0.0));
    return 0;
  }

  int realizeSubsystemVelocityImpl(const SimTK::State& s) const override {
    s.updQDot(getMySubsystemIndex()) = s.getU(getMySubsystemIndex());
    return 0;
  }

  int realizeSubsystemAccelerationImpl(const SimTK::State& s) const override {
    const SimTK::SubsystemIndex me = getMySubsystemIndex();
    const int ni = dynamics_->getNumIndependent();
    const int nz = 2 * dynamics_->getNumMuscles();
    const SimTK::Vector& q = s.getQ(me);
    const SimTK::Vector& u = s.getU(me);
    const SimTK::Vector& z = s.getZ(me);
    for (int i = 0; i < ni; ++i) {
      y_[i] = q[i];
      y_[ni + i] = u[i];
    }
    for (int i = 0; i < nz; ++i) y_[2 * ni + i] = z[i];
    dynamics_->calcDerivative(s.getTime(), y_.data(), ydot_.data());
    ++evaluations_;
    SimTK::Vector& udot = s.updUDot(me);
    SimTK::Vector& zdot = s.updZDot(me);
    for (int i = 0; i < ni; ++i) udot[i] = ydot_[ni + i];
    for (int i = 0; i < nz; ++i) zdot[i] = ydot_[2 * ni + i];
    return 0;
  }

  long getEvaluations() const { return evaluations_; }

 private:
  IndependentDynamics* dynamics_;
  mutable std::vector<double> y_, ydot_;
  mutable long evaluations_ = 0;
};

// q̇ = u: N is the identity. There are no constraints, so the default
// projections (which change nothing) stay.
class SystemGuts : public SimTK::System::Guts {
 public:
  SystemGuts() : Guts("Forward dynamics in free coordinates", "1") {}
  Guts* cloneImpl() const override { return new SystemGuts(*this); }
  void multiplyByNImpl(const SimTK::State&, const SimTK::Vector& u,
                       SimTK::Vector& dq) const override {
    dq = u;
  }
  void multiplyByNTransposeImpl(const SimTK::State&, const SimTK::Vector& fq,
                                SimTK::Vector& fu) const override {
    fu = fq;
  }
  void multiplyByNPInvImpl(const SimTK::State&, const SimTK::Vector& dq,
                           SimTK::Vector& u) const override {
    u = dq;
  }
  void multiplyByNPInvTransposeImpl(const SimTK::State&, const SimTK::Vector& fu,
                                    SimTK::Vector& fq) const override {
    fq = fu;
  }
};

const StateGuts& getStateGuts(const SimTK::System& system) {
  // Subsystem 0 is the default subsystem; ours is 1.
  return static_cast<const StateGuts&>(
      system.getSubsystem(SimTK::SubsystemIndex(1)).getSubsystemGuts());
}

}  // namespace

IndependentSystem::IndependentSystem(IndependentDynamics& dynamics) {
  adoptSystemGuts(new SystemGuts());
  SimTK::DefaultSystemSubsystem defaultSubsystem(*this);
  SimTK::Subsystem states;
  states.adoptSubsystemGuts(new StateGuts(dynamics));
  adoptSubsystem(states);
  realizeTopology();
}

SimTK::State IndependentSystem::makeState(double t, const double* y) const {
  SimTK::State s = getDefaultState();
  realizeModel(s);
  s.setTime(t);
  const int nq = s.getNQ(), nz = s.getNZ();
  for (int i = 0; i < nq; ++i) {
    s.updQ()[i] = y[i];
    s.updU()[i] = y[nq + i];
  }
  for (int i = 0; i < nz; ++i) s.updZ()[i] = y[2 * nq + i];
  return s;
}

void IndependentSystem::getY(const SimTK::State& s, double* y) const {
  const int nq = s.getNQ(), nz = s.getNZ();
  for (int i = 0; i < nq; ++i) {
    y[i] = s.getQ()[i];
    y[nq + i] = s.getU()[i];
  }
  for (int i = 0; i < nz; ++i) y[2 * nq + i] = s.getZ()[i];
}

long IndependentSystem::getNumDerivativeEvaluations() const {
  return getStateGuts(*this).getEvaluations();
}

}  // namespace kinesim
