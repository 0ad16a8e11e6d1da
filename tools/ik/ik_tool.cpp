#include "tools/ik/ik_tool.h"

#include <algorithm>
#include <chrono>
#include <filesystem>

#include "core/error.h"
#include "core/io/storage.h"
#include "core/log.h"
#include "core/model/osim_reader.h"
#include "tools/ik/ik_report.h"

namespace kinesim {

namespace {

std::string describeSetup(const InverseKinematicsSettings& s) {
  return s.setupFile.empty() ? s.name : s.setupFile;
}

// The resolved path of a file property, which must be set and exist.
std::string findInput(const InverseKinematicsSettings& s, const std::string& value,
                      const char* property) {
  if (value.empty())
    throw Error(describeSetup(s) + ": no " + property + " is given; name the file to read.");
  const std::string path = s.resolvePath(value);
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw Error(describeSetup(s) + ": the " + property + " '" + value + "' (" + path +
                ") does not exist or is not a file.");
  return path;
}

}  // namespace

std::unique_ptr<Model> loadIKModel(const InverseKinematicsSettings& s) {
  const std::string path = findInput(s, s.modelFile, "model_file");
  OsimReadOptions o;
  o.findMeshes = false;  // IK needs no geometry
  return loadModel(path, o);
}

MarkerData loadIKMarkers(const InverseKinematicsSettings& s) {
  const std::string path = findInput(s, s.markerFile, "marker_file");
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  if (ext != ".trc")
    throw Error(describeSetup(s) + ": the marker_file '" + s.markerFile +
                "' is not a .trc file; Kinesim reads marker data from .trc files.");
  return readTrc(path);
}

Table loadIKCoordinates(const InverseKinematicsSettings& s) {
  if (s.coordinateFile.empty()) return Table();
  return readStorage(findInput(s, s.coordinateFile, "coordinate_file"));
}

InverseKinematicsResults run(const InverseKinematicsSettings& settings,
                             InverseKinematicsSolver& solver, const ProgressCallback& progress) {
  log::info("Running tool " + settings.name + ".");
  const auto start = std::chrono::steady_clock::now();
  InverseKinematicsResults results;
  results.solution = solver.solve(progress, settings.reportErrors);
  const auto ns =
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - start)
          .count();
  results.coordinates = makeIKCoordinatesTable(solver.getModel(), results.solution);
  if (settings.reportErrors) results.markerErrors = makeIKMarkerErrorsTable(results.solution);
  if (settings.reportMarkerLocations)
    results.markerLocations = makeIKMarkerLocationsTable(results.solution);
  log::info(formatIKSummaryLine(static_cast<int>(results.solution.frames.size()), ns));
  return results;
}

InverseKinematicsResults run(const InverseKinematicsSettings& settings, const Model& model,
                             const ProgressCallback& progress) {
  validateInverseKinematicsSettings(settings);
  InverseKinematicsSolver solver(model, loadIKMarkers(settings), loadIKCoordinates(settings),
                                 settings);
  return run(settings, solver, progress);
}

InverseKinematicsResults run(const InverseKinematicsSettings& settings,
                             const ProgressCallback& progress) {
  validateInverseKinematicsSettings(settings);
  const std::unique_ptr<Model> model = loadIKModel(settings);
  return run(settings, *model, progress);
}

}  // namespace kinesim
