#include "tools/forward/forward_dynamics.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>

#include "core/error.h"
#include "core/io/storage.h"
#include "core/io/xml.h"
#include "core/log.h"
#include "core/model/osim_reader.h"
#include "tools/external_loads.h"
#include "tools/forward/actuator_controls.h"
#include "tools/forward/forward_model_check.h"
#include "tools/forward/forward_system.h"
#include "tools/forward/initial_state.h"

namespace kinesim {

namespace {

// What OpenSim would do but Kinesim does not: refused before anything runs.
void checkSupportedSettings(const ForwardSettings& s) {
  const std::string where = s.setupPath.empty() ? "ForwardTool '" + s.name + "'" : s.setupPath;
  if (!(s.finalTime >= s.initialTime))
    throw Error(where + ": final_time (" + xml::formatNumber(s.finalTime) +
                " s) is before initial_time (" + xml::formatNumber(s.initialTime) +
                " s); forward dynamics runs forward in time. Swap the two times.");
  if (!std::isfinite(s.initialTime) || !std::isfinite(s.finalTime))
    throw Error(where + ": initial_time and final_time must be finite.");
  if (!s.forceSetFiles.empty() || s.replaceForceSet)
    throw Error(where +
                ": force_set_files / replace_force_set are not supported yet; add the actuators "
                "to the model file instead.");
  if (s.useSpecifiedDt) throw Error(where + ": use_specified_dt is not supported; leave it false.");
  if (!s.unsupportedControllers.empty()) {
    std::string list;
    for (const std::string& c : s.unsupportedControllers) list += "\n  " + c;
    throw Error(where + ": Kinesim runs ControlSetController controllers only:" + list);
  }
}

std::vector<LoadedControlSet> loadControls(const ForwardSettings& s) {
  std::vector<LoadedControlSet> sets;
  for (const ControlSetControllerSettings& c : s.controllers) {
    if (!c.enabled) continue;
    if (c.controlsFile.empty() || c.controlsFile == "Unassigned") {
      log::warn("ControlSetController '" + c.name +
                "' names no controls_file; it is disabled, as in OpenSim.");
      continue;
    }
    const std::string path = s.resolvePath(c.controlsFile);
    sets.push_back({path, readControlsFile(path)});
  }
  return sets;
}

std::string formatSeconds(double seconds) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6f", seconds);
  return buffer;
}

}  // namespace

SimTK::State projectInitialState(const Model& model, const SimTK::State& s, double accuracy) {
  // Starting an integrator is exactly what OpenSim's Manager does; its
  // initialize() projects q and u with Simbody's rules and tolerance.
  SimTK::RungeKuttaMersonIntegrator integ(model.getSystem());
  integ.setAccuracy(accuracy);
  try {
    integ.initialize(s);
  } catch (const std::exception& e) {
    throw Error(
        "Forward dynamics: the initial state could not be projected onto the model's "
        "constraints at t = " +
        xml::formatNumber(s.getTime()) + " s (" + e.what() + ").");
  }
  return integ.getState();
}

ForwardResults run(const ForwardSettings& settings, const ProgressCallback& progress) {
  checkSupportedSettings(settings);
  if (settings.modelFile.empty())
    throw Error((settings.setupPath.empty() ? std::string("ForwardTool") : settings.setupPath) +
                ": model_file is empty; name the .osim model to simulate.");
  const std::string modelPath = settings.resolvePath(settings.modelFile);
  log::info("Forward dynamics '" + settings.name + "': loading model " + modelPath + ".");
  OsimReadOptions o;
  o.findMeshes = false;
  std::unique_ptr<Model> model = loadModel(modelPath, o);
  return run(settings, *model, progress);
}

ForwardResults run(const ForwardSettings& settings, Model& model, const ProgressCallback& progress,
                   const ForwardRunOptions& options) {
  checkSupportedSettings(settings);
  checkModelForForwardDynamics(model);
  ActuatorControls controls(model, loadControls(settings));
  // The model's control function points at this run's controls: install it
  // before anything computes forces (the initial-state projection does), and
  // clear it however the run ends, so that a later run on the same model
  // never reads these controls after they are gone.
  struct ControlFunctionGuard {
    Model& model;
    ~ControlFunctionGuard() { model.setControlFunction({}); }
  } controlGuard{model};
  const ActuatorControls* controlsInUse = &controls;
  model.setControlFunction(
      [controlsInUse](int actuator, double t) { return controlsInUse->calcControl(actuator, t); });
  const StateLayout layout(model);

  Table statesFile;
  const Table* states = nullptr;
  std::string statesPath;
  if (settings.initialStates) {
    statesPath = settings.initialStatesSource.empty() ? std::string("the initial states")
                                                      : settings.initialStatesSource;
    log::info("Starting from " + statesPath + ".");
    states = settings.initialStates.get();
  } else if (!settings.statesFile.empty()) {
    statesPath = settings.resolvePath(settings.statesFile);
    log::info("Loading initial states from " + statesPath + ".");
    statesFile = readStorage(statesPath);
    states = &statesFile;
  }
  InitialState init = makeInitialState(model, layout, states, statesPath, settings.initialTime,
                                       settings.solveForEquilibriumForAuxiliaryStates);
  const double t0 = init.time;
  const double tf = settings.finalTime;
  if (!(tf >= t0))
    throw Error(statesPath + ": the initial state is at t = " + xml::formatNumber(t0) +
                " s (the file's first row), after final_time (" + xml::formatNumber(tf) + " s).");
  controls.warnOutOfRange(t0, tf);
  const SimTK::State projected =
      projectInitialState(model, init.state, settings.integratorErrorTolerance);
  std::optional<ExternalLoads> loads;
  std::string loadsPath;
  if (!settings.externalLoadsFile.empty() && settings.externalLoadsFile != "Unassigned") {
    loadsPath = settings.resolvePath(settings.externalLoadsFile);
    loads.emplace(loadExternalLoads(model, loadsPath));
    log::info("Applying " + std::to_string(loads->getNumForces()) + " external force(s) from " +
              loadsPath + ".");
  }
  std::unique_ptr<ForwardSystem> system;
  try {
    system = makeForwardSystem(model, controls, projected, settings.formulation,
                               loads ? &*loads : nullptr);
  } catch (const Error& e) {
    if (!loads) throw;
    throw Error(loadsPath + ": " + e.what());
  }

  ForwardResults results;
  results.formulation = system->getFormulation();
  results.states = makeStatesTable(settings.name, layout);
  results.controls = makeControlsTable(model);
  std::vector<double> controlValues(model.getNumActuators());
  auto addRow = [&](double t, const std::vector<double>& values) {
    results.states.appendRow(t, values);
    controls.calcControls(t, controlValues.data());
    results.controls.appendRow(t, controlValues);
  };
  addRow(t0, layout.getValues(projected));

  ForwardIntegratorOptions io;
  io.method = settings.integrator;
  io.accuracy = settings.integratorErrorTolerance;
  io.minimumStepSize = settings.minimumIntegratorStepSize;
  io.maximumStepSize = settings.maximumIntegratorStepSize;
  io.internalStepLimit = settings.maximumNumberOfIntegratorSteps;
  io.reportInterval = settings.reportInterval;
  const std::string toolName = "Forward dynamics '" + settings.name + "'";
  auto onRow = [&](double t, const std::vector<double>& values) {
    addRow(t, values);
    if (!progress) return true;
    const double fraction = tf > t0 ? (t - t0) / (tf - t0) : 1.0;
    char status[64];
    std::snprintf(status, sizeof status, "t = %.4f s", t);
    return progress(fraction, status);
  };
  auto keepPartial = [&]() {
    results.complete = false;
    results.statesDegrees = makeStatesDegreesTable(layout, results.states);
    if (!options.keepPartialResults) return std::string();
    const std::vector<std::string> paths = writeForwardPartialResults(settings, results);
    return " The " + std::to_string(results.states.getNumRows()) +
           " rows computed (t = " + xml::formatNumber(t0) + " to " +
           xml::formatNumber(results.states.getTimes().back()) + " s) are in " + paths[0] +
           " and " + paths[1] + ".";
  };

  log::info(toolName + ": integrating from t = " + xml::formatNumber(t0) + " s to " +
            xml::formatNumber(tf) + " s with " + getForwardIntegratorName(settings.integrator) +
            " (accuracy " + xml::formatNumber(settings.integratorErrorTolerance) + ", " +
            getForwardFormulationName(results.formulation) + " formulation).");
  const auto start = std::chrono::steady_clock::now();
  try {
    results.statistics = integrateForward(*system, io, tf, onRow);
  } catch (const ForwardIntegrationError& e) {
    throw ForwardIntegrationError(e.what() + keepPartial(), e.getTime());
  }
  results.integrationSeconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (results.statistics.cancelled) {
    const double t = results.states.getTimes().back();
    const std::string kept = keepPartial();
    throw Cancelled(toolName + " was cancelled at t = " + xml::formatNumber(t) + " s." + kept);
  }
  results.complete = true;
  results.statesDegrees = makeStatesDegreesTable(layout, results.states);
  const ForwardIntegrationStatistics& st = results.statistics;
  log::info(toolName + ": integration complete at t = " + xml::formatNumber(tf) + " s in " +
            formatSeconds(results.integrationSeconds) + " s (" + st.method + ", " +
            std::to_string(st.stepsTaken) + " steps taken / " + std::to_string(st.stepsAttempted) +
            " attempted, " + std::to_string(st.derivativeEvaluations) +
            " derivative evaluations, " + std::to_string(st.projections) + " projections).");
  return results;
}

}  // namespace kinesim
