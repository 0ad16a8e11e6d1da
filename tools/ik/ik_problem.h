// What one inverse kinematics run solves, worked out from the model, the
// marker data, the coordinate data and the tasks (sections 3.2 and 3.3 of the
// OpenSim reference): the markers in use with their weights, and the
// coordinate goals with their reference values.
#pragma once

#include <string>
#include <vector>

#include <SimTKcommon.h>

#include "core/functions/function.h"
#include "core/io/table.h"
#include "core/io/trc.h"
#include "core/model/model.h"
#include "tools/ik/ik_settings.h"

namespace kinesim {

struct IKMarkerGoal {
  std::string name;
  int modelMarker = -1;
  int fileColumn = -1;  // index into MarkerData::markerNames
  int body = 0;
  SimTK::Vec3 stationInBody{0};  // the marker in its frame's base body
  double weight = 1;             // 0: reported but not fitted
};

struct IKCoordinateGoal {
  int coordinate = -1;
  double weight = 0;
  FunctionPtr reference;  // of time, in rad or m
};

struct InverseKinematicsProblem {
  // The markers in use: in the file, in the model and (when any marker task
  // is applied) in an applied task; file column order.
  std::vector<IKMarkerGoal> markers;
  // Applied coordinate tasks with a weight > 0, task order.
  std::vector<IKCoordinateGoal> coordinateGoals;
  // Locked coordinates that have an applied coordinate task: OpenSim holds
  // them fixed at their current value and drops their lock constraint.
  std::vector<bool> lockedWithTask;  // per model coordinate
  double constraintWeight = InverseKinematicsSettings::kInfinity;
};

// Builds the problem. `where` (the setup file) prefixes messages. Warns (log)
// for an applied marker task the model or the file lacks, for file markers
// the model lacks when no marker task selects markers, for a coordinate task
// the model lacks, and for fewer than 4 markers in use. Throws kinesim::Error
// when no marker is usable, or a from_file task has no coordinate data or no
// column in it (GCVSpline needs at least 6 rows). `coordinates` may be null
// when no coordinate file was given; its rotational columns are converted
// from degrees (see the .cpp for files that say inDegrees=no).
InverseKinematicsProblem buildInverseKinematicsProblem(
    const Model& model, const MarkerData& markers, const Table* coordinates,
    const std::vector<IKTask>& tasks, double constraintWeight, const std::string& where);

}  // namespace kinesim
