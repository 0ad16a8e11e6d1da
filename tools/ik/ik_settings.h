// The settings of the inverse kinematics tool, read from and written to
// OpenSim's InverseKinematicsTool setup XML (OpenSimDocument 30000 and 40000
// layouts; section 3.1 of the OpenSim reference).
#pragma once

#include <array>
#include <limits>
#include <string>
#include <vector>

namespace kinesim {

enum class IKTaskType { Marker, Coordinate };

// Where a coordinate task takes its target value from (OpenSim's value_type).
enum class IKCoordinateValueType { DefaultValue, ManualValue, FromFile };
const char* getIKCoordinateValueTypeName(IKCoordinateValueType type);  // "default_value", ...

// How each frame is solved (Kinesim's own <solver> setting; OpenSim has no
// such element and a setup without it uses Fast):
// - Fast: Kinesim's bounded Gauss-Newton/Newton solver on OpenSim's
//   objective, to rounding level (InverseKinematicsSolver);
// - SimbodyAssembler: Simbody's own Assembler set up as OpenSim sets it up,
//   stopping at `accuracy` as OpenSim does (SimbodyAssemblerIK). Much slower;
//   for reproducing OpenSim's numbers.
enum class IKSolverMethod { Fast, SimbodyAssembler };
const char* getIKSolverMethodName(IKSolverMethod method);  // "fast", "simbody_assembler"

// An IKMarkerTask or IKCoordinateTask.
struct IKTask {
  IKTaskType type = IKTaskType::Marker;
  std::string name;  // the marker or coordinate
  bool apply = true;
  double weight = 0;
  // Coordinate tasks only. `value` is in the model's units (rad or m), as
  // OpenSim uses it: there is no degree conversion for manual values.
  IKCoordinateValueType valueType = IKCoordinateValueType::DefaultValue;
  double value = 0;
  bool operator==(const IKTask& o) const;
  bool operator!=(const IKTask& o) const { return !(*this == o); }
};

struct InverseKinematicsSettings {
  static constexpr double kInfinity = std::numeric_limits<double>::infinity();

  std::string name = "ik";  // the tool's name; it prefixes the error file names
  // The file the settings were read from (or will be saved to). Relative
  // paths below resolve against its folder; "" means the current folder.
  std::string setupFile;
  std::string modelFile;
  std::string markerFile;
  std::string coordinateFile;    // for from_file coordinate tasks; may be ""
  std::string outputMotionFile;  // "" writes no motion file
  std::string resultsDirectory;  // for the error and marker-location files; "" is "."
  // Infinity: the model's constraints hold exactly; a finite weight w adds
  // w·½‖c‖² to the objective; 0 ignores them.
  double constraintWeight = kInfinity;
  // OpenSim's Assembler tolerance. The Fast method solves each frame to
  // rounding level regardless (see InverseKinematicsSolver); the
  // SimbodyAssembler method uses it as OpenSim does.
  double accuracy = 1e-5;
  IKSolverMethod solver = IKSolverMethod::Fast;  // <solver>, written only when not Fast
  std::string taskSetName;
  std::vector<IKTask> tasks;  // as listed: marker and coordinate tasks mixed
  std::array<double, 2> timeRange{-kInfinity, kInfinity};
  bool reportErrors = true;
  bool reportMarkerLocations = false;

  // A path from the settings resolved against the setup file's folder.
  std::string resolvePath(const std::string& path) const;
  std::string getOutputMotionPath() const { return resolvePath(outputMotionFile); }
  // <results_directory>/<name>_ik_marker_errors.sto and
  // <results_directory>/<name>_ik_model_marker_locations.sto.
  std::string getMarkerErrorsPath() const;
  std::string getMarkerLocationsPath() const;

  // The task for a marker or coordinate, or null.
  const IKTask* findTask(IKTaskType type, const std::string& name) const;
  IKTask* updTask(IKTaskType type, const std::string& name);

  // Equal in every setting; where they were read from does not count.
  bool operator==(const InverseKinematicsSettings& o) const;
  bool operator!=(const InverseKinematicsSettings& o) const { return !(*this == o); }
};

// Reads a setup file. Throws kinesim::Error "<file>:<line>: <element> ..." for
// a malformed file, a setup of another tool, a weight that is negative or not
// a number, a time_range that is not two numbers in order, an unknown
// value_type, a duplicated task, a <solver> other than fast or
// simbody_assembler. An empty <time_range/> is ignored with a
// warning, as OpenSim does. An IKTaskSet with a file="..." attribute takes its
// tasks from that file (relative to the setup).
InverseKinematicsSettings readInverseKinematicsSettings(const std::string& path);
InverseKinematicsSettings parseInverseKinematicsSettings(const std::string& text,
                                                         const std::string& pathForMessages);

// Checks values that code (the GUI) may have set: weights finite and >= 0,
// constraint weight >= 0 (Infinity allowed), accuracy > 0, time range in
// order, task names present and not duplicated. Throws kinesim::Error.
void validateInverseKinematicsSettings(const InverseKinematicsSettings& settings);

// The OpenSimDocument Version="40000" text of the settings (tasks inline).
std::string formatInverseKinematicsSettings(const InverseKinematicsSettings& settings);
// Writes it atomically. Paths are written as they are in the settings.
void writeInverseKinematicsSettings(const std::string& path,
                                    const InverseKinematicsSettings& settings);

}  // namespace kinesim
