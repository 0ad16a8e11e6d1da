// The forward dynamics tool (OpenSim's ForwardTool; section 5 of the OpenSim
// reference): from an initial state and the actuators' controls, the motion
// of the model, integrated with Simbody's Runge-Kutta-Merson (OpenSim's),
// Runge-Kutta-Feldberg or SUNDIALS CVODE.
//
//   ForwardSettings s = readForwardSettings("setup.xml");
//   ForwardResults r = run(s, progress);
//   writeForwardResults(s, r);
//
// The run: load the model and controls, build the initial state
// (initial_state.h), project it onto the constraints as Simbody's integrator
// does when it starts (the first output row), then integrate
// (forward_integrator.h) in the free coordinates when the model allows it
// (forward_system.h), reporting progress in simulated time.
//
// Cancelling (the progress callback returns false) stops within one step;
// a failure of the integrator stops with a message naming the time and the
// state that went wrong. Either way what was computed is written as
// <name>_states.partial.sto and <name>_controls.partial.sto next to the
// results (forward_results.h), never over existing files, and Cancelled or
// ForwardIntegrationError is thrown naming those files.
#pragma once

#include "core/model/model.h"
#include "tools/forward/forward_results.h"
#include "tools/forward/forward_settings.h"
#include "tools/tool.h"

namespace kinesim {

struct ForwardRunOptions {
  // Write <name>_*.partial.sto when a run is cancelled or fails.
  bool keepPartialResults = true;
};

// Loads the model the settings name (relative to the setup file) and runs.
// Throws kinesim::Error naming the file and the problem for bad inputs
// (before anything is computed or written), Cancelled, or
// ForwardIntegrationError.
ForwardResults run(const ForwardSettings& settings, const ProgressCallback& progress = {});

// The same with the model already in memory (the GUI, benchmarks); its
// control function is set for the run and cleared when it ends. model_file
// is not read.
ForwardResults run(const ForwardSettings& settings, Model& model,
                   const ProgressCallback& progress = {}, const ForwardRunOptions& options = {});

// The initial state projected onto the model's constraints exactly as
// Simbody's integrators project it when they start (accuracy / 10).
SimTK::State projectInitialState(const Model& model, const SimTK::State& s, double accuracy);

}  // namespace kinesim
