// One inverse dynamics solve: from q, u and u-dot at a time, the generalized
// force every mobility needs (section 4.5 of the OpenSim reference):
//   tau = M(q) u' + C(q, u) - f_app - J^T F_app
// with Simbody's calcResidualForceIgnoringConstraints: constraints are
// ignored, so every coordinate (locked, coupled, dependent) gets its own
// force. The applied forces are what the realized system applies (gravity
// and the enabled force elements) plus the external loads.
//
// The solver owns one state and all work vectors: solve() does not allocate
// (Simbody's own operators may use small internal temporaries).
#pragma once

#include <memory>
#include <vector>

#include <Simbody.h>

#include "core/model/model.h"
#include "tools/external_loads.h"
#include "tools/id/force_selection.h"
#include "tools/id/inertia_correction.h"

namespace kinesim {

struct InverseDynamicsSolverOptions {
  // Give bodies whose file inertia Simbody could not take (leg39's toes_r)
  // the file's inertia through the exact correction of inertia_correction.h,
  // as OpenSim's release build effectively uses it.
  bool restoreFileInertias = true;
};

class InverseDynamicsSolver {
 public:
  // `loads` may be null; it must outlive the solver, as must the model.
  InverseDynamicsSolver(const Model& model, const ForceSelection& forces,
                        const ExternalLoads* loads,
                        const InverseDynamicsSolverOptions& options = {});

  const Model& getModel() const { return model_; }
  int getNumCoordinates() const { return model_.getNumCoordinates(); }
  // The bodies whose inertia is corrected (empty if none or switched off).
  std::vector<std::string> getCorrectedBodies() const;

  // q, u and udot hold one value per coordinate in model order; tau receives
  // one generalized force per coordinate in multibody-tree order
  // (Model::getCoordinatesInTreeOrder), the order of OpenSim's output.
  void solve(double time, const double* q, const double* u, const double* udot, double* tau);

  // The state of the last solve, realized to Dynamics, and its generalized
  // forces indexed by system u (Simbody's order).
  const SimTK::State& getState() const { return state_; }
  const SimTK::Vector& getResidual() const { return residual_; }

 private:
  const Model& model_;
  const ExternalLoads* loads_;
  std::unique_ptr<InertiaCorrection> correction_;
  SimTK::State state_;
  SimTK::Vector mobilityForces_, udot_, residual_;
  SimTK::Vector_<SimTK::SpatialVec> bodyForces_, accelerations_;
  std::vector<int> treeU_;  // system u index of each tree-order coordinate
};

}  // namespace kinesim
