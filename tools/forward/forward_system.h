// What a forward run integrates, in either formulation, behind one face the
// integrators use: a Simbody System and its initial state (for Simbody's
// integrators), the same ODE as a CVODE OdeSystem, and the map from either
// back to OpenSim's state variables (StateLayout order).
//
// - Independent: the free coordinates and muscle states only
//   (independent_system.h); constraints hold exactly by construction.
// - Full: the model's own MultibodySystem with every coordinate, its
//   constraints enforced by Simbody (Lagrange multipliers, and projection
//   after steps), as OpenSim integrates it.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Simbody.h>

#include "core/cvode/ode_system.h"
#include "core/model/model.h"
#include "tools/external_loads.h"
#include "tools/forward/actuator_controls.h"
#include "tools/forward/forward_settings.h"
#include "tools/forward/state_layout.h"

namespace kinesim {

class ForwardSystem {
 public:
  virtual ~ForwardSystem();

  virtual ForwardFormulation getFormulation() const = 0;

  // For Simbody's integrators.
  virtual const SimTK::System& getSystem() const = 0;
  virtual const SimTK::State& getInitialState() const = 0;
  // OpenSim's state values (StateLayout order) of a state of getSystem().
  virtual void getStateValues(const SimTK::State& s, double* values) const = 0;
  virtual int getNumStateVariables() const = 0;

  // The same ODE for CVODE, with y = getSystem()'s Y. handleStep projects
  // onto the constraints when their error exceeds projectionThreshold (the
  // full formulation; the independent one has nothing to project).
  virtual std::unique_ptr<cvode::OdeSystem> makeOde(double projectionThreshold,
                                                    double projectionAccuracy) = 0;
  virtual void getY(const SimTK::State& s, double* y) const = 0;
  virtual void getStateValuesFromY(double t, const double* y, double* values) = 0;
  // The OpenSim state path of y[i], for messages.
  virtual std::string getYPath(int i) const = 0;
  // Why the derivative at (t, y) cannot be computed, if the system can tell
  // more than "it is not finite" ("" otherwise).
  virtual std::string explainDerivativeFailure(double t, const double* y);
  int getSize() const { return getInitialState().getNY(); }
};

// Builds the system for a run from `initial`, a state of model's
// MultibodySystem already projected onto the constraints. The model's
// control function is set to `controls`. Independent falls back to Full
// (with an info message) when the model needs it (IndependentDynamics::
// findUnsupportedReason). External loads (may be null) are applied by the
// free-coordinate formulation only: with loads, a model or a request that
// needs the full one is refused with the reason. model, controls and loads
// must outlive the result.
std::unique_ptr<ForwardSystem> makeForwardSystem(Model& model, const ActuatorControls& controls,
                                                 const SimTK::State& initial,
                                                 ForwardFormulation formulation,
                                                 const ExternalLoads* loads = nullptr);

}  // namespace kinesim
