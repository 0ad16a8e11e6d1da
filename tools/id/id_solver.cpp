#include "tools/id/id_solver.h"

namespace kinesim {

InverseDynamicsSolver::InverseDynamicsSolver(const Model& model, const ForceSelection& forces,
                                             const ExternalLoads* loads,
                                             const InverseDynamicsSolverOptions& options)
    : model_(model), loads_(loads) {
  state_ = model.getDefaultState();
  applyForceSelection(model, forces, state_);
  // The residual ignores constraints, and nothing applied depends on them,
  // so they are switched off in this private state: realizing then skips
  // their (assert-laden, in Debian's Simbody) bookkeeping.
  const SimTK::SimbodyMatterSubsystem& matter = model.getMatter();
  for (SimTK::ConstraintIndex cx(0); cx < matter.getNumConstraints(); ++cx)
    matter.getConstraint(cx).disable(state_);
  model.getSystem().realize(state_, SimTK::Stage::Instance);
  if (options.restoreFileInertias) {
    correction_ = std::make_unique<InertiaCorrection>(model);
    if (correction_->isEmpty()) correction_.reset();
  }
  const int nu = state_.getNU();
  const int nb = model.getMatter().getNumBodies();
  mobilityForces_.resize(nu);
  udot_.resize(nu);
  residual_.resize(nu);
  bodyForces_.resize(nb);
  accelerations_.resize(nb);
  for (int c : model.getCoordinatesInTreeOrder()) treeU_.push_back(model.getCoordinateUIndex(c));
}

std::vector<std::string> InverseDynamicsSolver::getCorrectedBodies() const {
  return correction_ ? correction_->getBodyNames() : std::vector<std::string>();
}

void InverseDynamicsSolver::solve(double time, const double* q, const double* u, const double* udot,
                                  double* tau) {
  const SimTK::MultibodySystem& system = model_.getSystem();
  state_.updTime() = time;
  SimTK::Vector& qs = state_.updQ();
  SimTK::Vector& us = state_.updU();
  const int n = model_.getNumCoordinates();
  for (int c = 0; c < n; ++c) {
    qs[model_.getCoordinateQIndex(c)] = q[c];
    us[model_.getCoordinateUIndex(c)] = u[c];
    udot_[model_.getCoordinateUIndex(c)] = udot[c];
  }
  system.realize(state_, SimTK::Stage::Dynamics);
  // Copies, because external loads and the inertia correction add to them.
  mobilityForces_ = system.getMobilityForces(state_, SimTK::Stage::Dynamics);
  bodyForces_ = system.getRigidBodyForces(state_, SimTK::Stage::Dynamics);
  if (loads_) loads_->addInBodyForces(state_, bodyForces_);
  const SimTK::SimbodyMatterSubsystem& matter = model_.getMatter();
  if (correction_) {
    matter.calcBodyAccelerationFromUDot(state_, udot_, accelerations_);
    correction_->apply(state_, accelerations_, bodyForces_);
  }
  matter.calcResidualForceIgnoringConstraints(state_, mobilityForces_, bodyForces_, udot_,
                                              residual_);
  for (size_t k = 0; k < treeU_.size(); ++k) tau[k] = residual_[treeU_[k]];
}

}  // namespace kinesim
