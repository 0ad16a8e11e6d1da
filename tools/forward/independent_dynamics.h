// The forward-dynamics ODE in the free coordinates (ForwardFormulation::
// Independent): y = [θ, θ̇, z], θ the free coordinates, z each muscle's
// activation and fiber length (muscles in model order), and
//
//   θ̇ = θ̇,   M(θ) θ̈ = f(t, θ, θ̇, z),   ż = the Thelen muscle derivatives,
//
// with the locked and coupled coordinates eliminated exactly
// (coordinate_elimination.h), the rigid-body terms from tree_dynamics.h, and
// the forces of muscles (tendon force along the path), path actuators
// (control x optimal force along the path) and coordinate actuators
// (control x optimal force on the coordinate) as core/model/muscle_system.cpp
// applies them. On the constraint manifold this is the same motion the full
// Simbody system integrates (tests/tools/forward/independent_dynamics_test
// compares the two at random states).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/model/model.h"
#include "tools/external_loads.h"
#include "tools/forward/actuator_controls.h"
#include "tools/forward/coordinate_elimination.h"
#include "tools/forward/path_evaluator.h"
#include "tools/forward/state_layout.h"
#include "tools/forward/tree_dynamics.h"

namespace kinesim {

struct IndependentDynamicsOptions {
  // Use the mass properties Simbody was built with instead of the file's
  // (only to compare with the full Simbody system; see tree_dynamics.h).
  bool useBuiltInertia = false;
};

class IndependentDynamics {
 public:
  // Why the model cannot be integrated this way ("" if it can): constraints
  // that cannot be eliminated, joints the tree does not handle, paths that
  // wrap, more than 32 free coordinates.
  static std::string findUnsupportedReason(const Model& model);

  // controls may be null (every control 0), loads null (none); both must
  // outlive this object.
  IndependentDynamics(const Model& model, const ActuatorControls* controls,
                      const IndependentDynamicsOptions& options = {},
                      const ExternalLoads* loads = nullptr);

  int getNumIndependent() const { return ni_; }
  int getNumMuscles() const { return nm_; }
  int getSize() const { return 2 * ni_ + 2 * nm_; }
  const CoordinateElimination& getElimination() const { return elimination_; }
  // The OpenSim state path of y[i], for messages.
  std::string getStatePath(int i) const;

  // ydot = f(t, y) (getSize() values). Allocation-free. If the mass matrix
  // is singular the accelerations are NaN and describeSingularity() says
  // which coordinate nothing resists.
  void calcDerivative(double t, const double* y, double* ydot);
  std::string describeSingularity() const;

  // y from a state of the model (taken as it is: project it first), and the
  // locked coordinates' values from it.
  void initializeFrom(const SimTK::State& fullState, double* y);
  // OpenSim's state values (StateLayout order) at y: dependent coordinates
  // and speeds from their couplers, locked ones at their values and at rest.
  void calcStateValues(const double* y, double* values) const;

 private:
  void addExternalLoads(double t, double* rhs) const;
  struct MuscleTerm {
    int muscle = -1;    // description index
    int actuator = -1;  // model actuator index (its control)
    bool appliesForce = true;
    const Thelen2003Muscle* model = nullptr;
    PathEvaluator path;
  };
  struct PathActuatorTerm {
    int actuator = -1;
    double optimalForce = 1;
    PathEvaluator path;
  };
  struct CoordinateActuatorTerm {
    int actuator = -1;
    int coordinate = -1;
    double optimalForce = 1;
  };

  const Model& model_;
  const ActuatorControls* controls_;
  const ExternalLoads* loads_ = nullptr;
  StateLayout layout_;
  CoordinateElimination elimination_;
  int ni_ = 0;
  int nm_ = 0;
  int nc_ = 0;
  TreeDynamics tree_;
  SimTK::Vec3 gravity_;
  std::vector<MuscleTerm> muscles_;
  std::vector<PathActuatorTerm> pathActuators_;
  std::vector<CoordinateActuatorTerm> coordinateActuators_;
  int singular_ = -1;  // θ index of the failed pivot at the last evaluation
  // Working storage.
  std::vector<double> q_, qdot_, qddotBias_, C_, M_, rhs_, controlValues_;
};

// Solves M x = b in place for a symmetric positive definite M (n x n,
// row-major; overwritten by its Cholesky factor). Returns -1, or the index
// of the first pivot that is not positive (relative to M's largest diagonal
// entry): M is singular there.
int solveSymmetricPositiveDefinite(int n, double* M, double* b);

}  // namespace kinesim
