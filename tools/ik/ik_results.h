// What the inverse kinematics tool produces, as tables in OpenSim's layouts
// (section 3.8 of the OpenSim reference), and writing them.
#pragma once

#include "core/io/table.h"
#include "core/model/model.h"
#include "tools/ik/ik_settings.h"
#include "tools/ik/ik_solver.h"

namespace kinesim {

struct InverseKinematicsResults {
  IKSolution solution;  // per frame, in model units, with the errors
  // "Coordinates": time and every model coordinate in CoordinateSet order,
  // rotational ones in degrees (inDegrees=yes), with the Kinematics
  // analysis' description lines.
  Table coordinates;
  // "Model Marker Errors from IK": total_squared_error, marker_error_RMS,
  // marker_error_max. Empty (no columns) unless report_errors.
  Table markerErrors;
  // "Model Marker Locations from IK": <marker>_tx/_ty/_tz in ground for each
  // marker in use. Empty unless report_marker_locations.
  Table markerLocations;
};

Table makeIKCoordinatesTable(const Model& model, const IKSolution& solution);
Table makeIKMarkerErrorsTable(const IKSolution& solution);
Table makeIKMarkerLocationsTable(const IKSolution& solution);

// Writes the motion (if output_motion_file is set), the marker errors (if
// present) and the marker locations (if present) to the paths the settings
// give, each atomically (a failure leaves no partial file).
void writeInverseKinematicsResults(const InverseKinematicsSettings& settings,
                                   const InverseKinematicsResults& results);

}  // namespace kinesim
