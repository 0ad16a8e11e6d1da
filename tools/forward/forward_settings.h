// The settings of the forward dynamics tool: OpenSim's ForwardTool setup file
// (sections 5.1 and 6.3 of the OpenSim reference), read and written, plus
// Kinesim's own choices that OpenSim setups do not carry (an integrator,
// a reporting interval, the dynamics formulation).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/io/table.h"

namespace kinesim {

enum class ForwardIntegratorMethod {
  RungeKuttaMerson,    // OpenSim's (Simbody's RungeKuttaMersonIntegrator)
  RungeKuttaFeldberg,  // Simbody's RungeKuttaFeldbergIntegrator
  Cvode,               // SUNDIALS CVODE, BDF (core/cvode)
};
// "RungeKuttaMerson", "RungeKuttaFeldberg", "CVODE".
const char* getForwardIntegratorName(ForwardIntegratorMethod method);

// How the equations of motion are integrated (both keep the constraints):
enum class ForwardFormulation {
  // Only the free coordinates (and the muscle states) are integrated; locked
  // and coupled coordinates follow from them exactly. Much faster; used when
  // the model allows it (see forward_model.h), else Full with a message.
  Independent,
  // Every coordinate is integrated in Simbody's system with its
  // constraints enforced by Lagrange multipliers and projection, as OpenSim
  // does.
  Full,
};
const char* getForwardFormulationName(ForwardFormulation formulation);

// A <ControlSetController> of the <ControllerSet>.
struct ControlSetControllerSettings {
  std::string name = "ControlSetController";
  std::string controlsFile;  // .xml ControlSet or .sto; as written in the setup
  bool enabled = true;       // pre-4.0: !isDisabled
  bool operator==(const ControlSetControllerSettings& o) const {
    return name == o.name && controlsFile == o.controlsFile && enabled == o.enabled;
  }
};

struct ForwardSettings {
  std::string name = "ForwardTool";  // the tool element's name attribute: output file prefix
  // Paths as written in the setup file; relative ones are relative to the
  // folder of setupPath (resolvePath).
  std::string modelFile;
  bool replaceForceSet = false;
  std::vector<std::string> forceSetFiles;  // not supported: run() refuses them
  std::string resultsDirectory = "./";
  int outputPrecision = 8;  // digits after the point in the output files
  double initialTime = 0;
  double finalTime = 1;
  bool solveForEquilibriumForAuxiliaryStates = false;
  int maximumNumberOfIntegratorSteps = 20000;  // per stepTo call (OpenSim's meaning)
  double maximumIntegratorStepSize = 1;
  double minimumIntegratorStepSize = 1e-8;
  double integratorErrorTolerance = 1e-5;
  std::vector<ControlSetControllerSettings> controllers;
  // Controllers of other types found in the file (run() refuses them).
  std::vector<std::string> unsupportedControllers;
  // Analyses in the file's AnalysisSet (not run; reported; not written back).
  std::vector<std::string> analyses;
  std::string externalLoadsFile;  // ExternalLoads XML; free-coordinate formulation only
  std::string statesFile;
  bool useSpecifiedDt = false;  // not supported: run() refuses it

  // Kinesim's extra elements, written only when they differ from these
  // defaults (so our defaults are OpenSim's behaviour):
  // <integrator>RungeKuttaMerson|RungeKuttaFeldberg|CVODE</integrator>
  ForwardIntegratorMethod integrator = ForwardIntegratorMethod::RungeKuttaMerson;
  // <report_interval>: 0 writes a row after every integrator step, as
  // OpenSim does; > 0 writes rows at initial_time + k * interval and at
  // final_time instead (interpolated by the integrator, not stepped to).
  double reportInterval = 0;
  // <formulation>independent|full</formulation>
  ForwardFormulation formulation = ForwardFormulation::Independent;

  // Initial states given in memory instead of states_file (the GUI's current
  // pose or a time of its loaded motion: pose_states.h); null to use the
  // file. Not part of the XML and not compared by ==; initialStatesSource
  // names them in messages ("the current pose").
  std::shared_ptr<const Table> initialStates;
  std::string initialStatesSource;

  // The file the settings were read from ("" if made in code: paths are then
  // relative to the working folder). Not part of the XML.
  std::string setupPath;

  // A setup path resolved against the setup file's folder ("" stays "").
  std::string resolvePath(const std::string& path) const;
  // The results directory, resolved.
  std::string getResultsDirectory() const;
  // <results>/<name>_states.sto, _controls.sto, _states_degrees.mot.
  std::string getStatesOutputPath() const;
  std::string getControlsOutputPath() const;
  std::string getStatesDegreesOutputPath() const;

  bool operator==(const ForwardSettings& o) const;
  bool operator!=(const ForwardSettings& o) const { return !(*this == o); }
};

// Reads <OpenSimDocument><ForwardTool> (or a bare <ForwardTool> root).
// Missing elements keep their defaults; a top-level <controls_file> (setups
// older than 10904) becomes a ControlSetController, as OpenSim converts it.
// Elements Kinesim does not use are reported in a warning. Throws
// kinesim::Error naming the file, line and element for malformed values
// (including a final time before the initial time).
ForwardSettings readForwardSettings(const std::string& path);
ForwardSettings parseForwardSettings(const std::string& text, const std::string& pathForMessages);

// Writes the settings as OpenSim's setup file (atomically), so that reading
// it back gives the same settings. setupPath is not written.
void writeForwardSettings(const std::string& path, const ForwardSettings& settings);
std::string formatForwardSettings(const ForwardSettings& settings);

}  // namespace kinesim
