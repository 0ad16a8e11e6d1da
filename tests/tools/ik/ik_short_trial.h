// The leg39 short trial (14 frames) as the IK unit tests use it: the model
// without meshes, the shipped setup with its solver method, and a solver on
// the trial's markers.
#pragma once

#include <memory>

#include "core/io/table.h"
#include "core/io/trc.h"
#include "core/model/osim_reader.h"
#include "support/test_paths.h"
#include "tools/ik/ik_settings.h"
#include "tools/ik/ik_solver.h"

namespace kinesim::test {

struct ShortTrial {
  std::unique_ptr<Model> model;
  InverseKinematicsSettings settings;
  explicit ShortTrial(IKSolverMethod method = IKSolverMethod::Fast) {
    OsimReadOptions o;
    o.findMeshes = false;
    o.logWarnings = false;
    model = loadModel(getSourcePath("models/leg39/leg39.osim"), o);
    LogCapture quiet;  // the setup's empty time_range warns
    settings =
        readInverseKinematicsSettings(getSourcePath("data/leg39/leg39_swing_short_IK_Setup.xml"));
    settings.solver = method;
  }
  InverseKinematicsSolver makeSolver() const {
    return InverseKinematicsSolver(
        *model, readTrc(getSourcePath("data/leg39/leg39_swing_short.trc")), Table(), settings);
  }
};

}  // namespace kinesim::test
