// The settings of the inverse dynamics tool: OpenSim's InverseDynamicsTool
// setup file (section 4.1 of the OpenSim reference), read and written.
#pragma once

#include <array>
#include <limits>
#include <string>
#include <vector>

namespace kinesim {

struct InverseDynamicsSettings {
  std::string name = "InverseDynamicsTool";  // the tool element's name attribute
  // Paths as written in the setup file; relative ones are relative to the
  // folder of setupPath (resolvePath).
  std::string modelFile;
  std::string coordinatesFile;
  std::string externalLoadsFile;  // "" = none
  std::string resultsDirectory = "./";
  std::string outputGenForceFile = "inverse_dynamics.sto";
  std::string outputBodyForcesFile = "body_forces_at_joints.sto";
  // Hz; negative = no filtering.
  double lowpassCutoffFrequency = -1;
  std::array<double, 2> timeRange = {-std::numeric_limits<double>::infinity(),
                                     std::numeric_limits<double>::infinity()};
  // ForceSet members to leave out: names, group names, or the keywords All,
  // Muscles, Actuators (any case).
  std::vector<std::string> forcesToExclude;
  // Joint names, or All.
  std::vector<std::string> jointsToReportBodyForces;

  // The file the settings were read from ("" if made in code: paths are then
  // relative to the working folder). Not part of the XML.
  std::string setupPath;

  // A setup path resolved against the setup file's folder ("" stays "").
  std::string resolvePath(const std::string& path) const;
  // Where the generalized forces / body forces are written: results
  // directory + file name, ".sto" added when the name has no extension.
  std::string getGenForceOutputPath() const;
  std::string getBodyForcesOutputPath() const;

  bool operator==(const InverseDynamicsSettings& o) const;
  bool operator!=(const InverseDynamicsSettings& o) const { return !(*this == o); }
};

// Reads <OpenSimDocument><InverseDynamicsTool> (or a bare
// <InverseDynamicsTool> root). Missing elements keep their defaults;
// elements Kinesim does not use are reported in a warning. Throws
// kinesim::Error naming the file, line and element for malformed values.
InverseDynamicsSettings readInverseDynamicsSettings(const std::string& path);
InverseDynamicsSettings parseInverseDynamicsSettings(const std::string& text,
                                                     const std::string& pathForMessages);

// Writes every setting as OpenSim's setup file does (atomically), so that
// reading it back gives the same settings. setupPath is not written.
void writeInverseDynamicsSettings(const std::string& path, const InverseDynamicsSettings& settings);
std::string formatInverseDynamicsSettings(const InverseDynamicsSettings& settings);

}  // namespace kinesim
