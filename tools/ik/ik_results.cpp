#include "tools/ik/ik_results.h"

#include "core/io/storage.h"

namespace kinesim {

Table makeIKCoordinatesTable(const Model& model, const IKSolution& solution) {
  const ModelDescription& m = model.getDescription();
  std::vector<std::string> labels;
  for (const CoordinateDescription& c : m.coordinates) labels.push_back(c.name);
  Table t(labels);
  t.setName("Coordinates");
  t.setInDegrees(true);
  // The lines OpenSim's Kinematics analysis writes into the header.
  t.setDescription({"", "Units are S.I. units (second, meters, Newtons, ...)",
                    "If the header above contains a line with 'inDegrees', this indicates "
                    "whether rotational values are in degrees (yes) or radians (no).",
                    ""});
  t.reserveRows(static_cast<int>(solution.frames.size()));
  std::vector<double> row(m.coordinates.size());
  for (const IKFrame& f : solution.frames) {
    for (size_t c = 0; c < row.size(); ++c) {
      const bool rotational = m.coordinates[c].motionType == MotionType::Rotational;
      row[c] = rotational ? f.coordinates[c] * 180 / SimTK::Pi : f.coordinates[c];
    }
    t.appendRow(f.time, row);
  }
  return t;
}

Table makeIKMarkerErrorsTable(const IKSolution& solution) {
  Table t({"total_squared_error", "marker_error_RMS", "marker_error_max"});
  t.setName("Model Marker Errors from IK");
  t.setInDegrees(false);
  t.reserveRows(static_cast<int>(solution.frames.size()));
  for (const IKFrame& f : solution.frames)
    t.appendRow(f.time, {f.totalSquaredError, f.rmsError, f.maxError});
  return t;
}

Table makeIKMarkerLocationsTable(const IKSolution& solution) {
  std::vector<std::string> labels;
  for (const std::string& n : solution.markerNames)
    for (const char* axis : {"_tx", "_ty", "_tz"}) labels.push_back(n + axis);
  Table t(labels);
  t.setName("Model Marker Locations from IK");
  t.setInDegrees(false);
  t.reserveRows(static_cast<int>(solution.frames.size()));
  std::vector<double> row(labels.size());
  for (const IKFrame& f : solution.frames) {
    for (size_t k = 0; k < f.markerLocations.size(); ++k)
      for (int i = 0; i < 3; ++i) row[3 * k + i] = f.markerLocations[k][i];
    t.appendRow(f.time, row);
  }
  return t;
}

void writeInverseKinematicsResults(const InverseKinematicsSettings& settings,
                                   const InverseKinematicsResults& results) {
  if (!settings.outputMotionFile.empty())
    writeStorage(settings.getOutputMotionPath(), results.coordinates);
  if (results.markerErrors.getNumColumns() > 0)
    writeStorage(settings.getMarkerErrorsPath(), results.markerErrors);
  if (results.markerLocations.getNumColumns() > 0)
    writeStorage(settings.getMarkerLocationsPath(), results.markerLocations);
}

}  // namespace kinesim
