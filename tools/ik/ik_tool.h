// The inverse kinematics tool as the GUI and kinesim-cmd run it: load what
// the settings name, solve every frame, return the result tables (see
// ik_results.h for writing them). Messages go through core/log.h: "Running
// tool <name>.", one line per frame in OpenSim's form when report_errors is
// on, and "InverseKinematicsTool completed N frames in ...".
#pragma once

#include <memory>

#include "core/io/table.h"
#include "core/io/trc.h"
#include "core/model/model.h"
#include "tools/ik/ik_results.h"
#include "tools/ik/ik_settings.h"
#include "tools/tool.h"

namespace kinesim {

// Loads the model, the markers and the coordinates (if any), then solves.
// Throws kinesim::Error for invalid settings, missing or unreadable files and
// unusable data; Cancelled when progress asks to stop (nothing is kept).
InverseKinematicsResults run(const InverseKinematicsSettings& settings,
                             const ProgressCallback& progress = {});
// The same with a model already loaded (the GUI's); model_file is not read.
InverseKinematicsResults run(const InverseKinematicsSettings& settings, const Model& model,
                             const ProgressCallback& progress = {});

// The inputs, resolved against the setup file's folder. Errors name the
// setup file, the property and the path.
std::unique_ptr<Model> loadIKModel(const InverseKinematicsSettings& settings);
MarkerData loadIKMarkers(const InverseKinematicsSettings& settings);
// An empty table when coordinate_file is empty.
Table loadIKCoordinates(const InverseKinematicsSettings& settings);

// Solves with a solver built by the caller (the fast re-solve path: same
// model and data, new tasks) and makes the tables the settings ask for.
InverseKinematicsResults run(const InverseKinematicsSettings& settings,
                             InverseKinematicsSolver& solver,
                             const ProgressCallback& progress = {});

}  // namespace kinesim
