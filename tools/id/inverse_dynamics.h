// The inverse dynamics tool (OpenSim's InverseDynamicsTool; section 4 of the
// OpenSim reference): from the coordinates of a motion, the generalized
// forces that produce it, with OpenSim's filtering and external loads.
//
//   InverseDynamicsSettings s = readInverseDynamicsSettings("setup.xml");
//   InverseDynamicsResults r = run(s, progress);
//   writeInverseDynamicsResults(s, r);
#pragma once

#include <string>
#include <vector>

#include "core/io/table.h"
#include "core/model/model.h"
#include "tools/id/id_settings.h"
#include "tools/id/id_solver.h"
#include "tools/tool.h"

namespace kinesim {

struct InverseDynamicsResults {
  // time, then <coordinate>_moment (Rotational) or <coordinate>_force (other
  // motion types) in multibody-tree order; name "Inverse Dynamics
  // Generalized Forces", inDegrees=no. N m, N.
  Table generalizedForces;
  // time, then <joint>_<child frame>_FX FY FZ MX MY MZ for each joint asked
  // for; no columns when none was.
  Table bodyForces;
  int frames = 0;
  double solveSeconds = 0;                   // the frame loop alone
  std::vector<std::string> correctedBodies;  // see inertia_correction.h
};

// Loads the model, the coordinates and the external loads the settings name
// (paths relative to the setup file) and runs. Messages go to the log.
// Throws kinesim::Error naming the file and the problem, or Cancelled if the
// progress callback asks to stop (nothing is kept).
InverseDynamicsResults run(const InverseDynamicsSettings& settings,
                           const ProgressCallback& progress = {});

// The same with the model and the coordinates already in memory (the GUI,
// benchmarks); model_file and coordinates_file are not read. External loads
// are still read from the settings' file, if any.
InverseDynamicsResults run(const InverseDynamicsSettings& settings, const Model& model,
                           const Table& coordinates, const ProgressCallback& progress = {},
                           const InverseDynamicsSolverOptions& options = {});

// Writes the generalized forces (and the body forces, if any) where the
// settings say, each atomically, in OpenSim's legacy .sto format. Returns
// the paths written.
std::vector<std::string> writeInverseDynamicsResults(const InverseDynamicsSettings& settings,
                                                     const InverseDynamicsResults& results);

}  // namespace kinesim
