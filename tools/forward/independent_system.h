// The free-coordinate ODE (independent_dynamics.h) as a Simbody System, so
// that Simbody's own integrators (RungeKuttaMerson, RungeKuttaFeldberg: the
// ones OpenSim uses) integrate it exactly as they integrate a
// MultibodySystem: θ are the system's q, θ̇ its u (q̇ = u), the muscle
// states its z. There are no constraints left to project, so the
// integrators never restart or project; their error control sees the same
// kinds of states as in OpenSim's system (q, u and z parts, unit weights).
#pragma once

#include <Simbody.h>

#include "tools/forward/independent_dynamics.h"

namespace kinesim {

class IndependentSystem : public SimTK::System {
 public:
  // The dynamics must outlive the system; it is evaluated (and changed) by
  // every realization to Acceleration.
  explicit IndependentSystem(IndependentDynamics& dynamics);

  // A state of this system at time t with y = [θ, θ̇, z] (realized to Model).
  SimTK::State makeState(double t, const double* y) const;
  // y of a state of this system.
  void getY(const SimTK::State& s, double* y) const;
  // Derivative evaluations so far (realizations to Acceleration).
  long getNumDerivativeEvaluations() const;
};

}  // namespace kinesim
