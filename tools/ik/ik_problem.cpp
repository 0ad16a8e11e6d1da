#include "tools/ik/ik_problem.h"

#include <cmath>

#include "core/error.h"
#include "core/functions/function_types.h"
#include "core/log.h"

namespace kinesim {

namespace {

std::string joinNames(const std::vector<std::string>& names) {
  std::string s;
  for (size_t i = 0; i < names.size(); ++i) s += (i ? ", " : "") + names[i];
  return s;
}

// The reference of a from_file task: OpenSim's GCVSpline of degree 5 (error
// variance 0) through the column, in rad or m.
FunctionPtr makeFileReference(const Model& model, const Table& table, int coordinate,
                              const std::string& where) {
  const CoordinateDescription& cd = model.getDescription().coordinates[coordinate];
  const int col = table.findColumnIndex(cd.name);
  if (col < 0)
    throw Error(where + ": the coordinate task '" + cd.name +
                "' takes its values from_file, but the coordinate file has no column '" + cd.name +
                "'.");
  if (table.getNumRows() < 6)
    throw Error(where + ": the coordinate file has " + std::to_string(table.getNumRows()) +
                " row(s); a from_file task needs at least 6 to fit its quintic spline.");
  // OpenSim multiplies rotational columns by pi/180 whatever the header says
  // (its check is a debug-only assertion). A file that says inDegrees=no is
  // taken at its word here; the warning says how OpenSim would differ.
  const bool degrees = table.getMetadata("inDegrees", "yes") != "no";
  std::vector<double> y = table.getColumn(col);
  if (cd.motionType == MotionType::Rotational && degrees)
    for (double& v : y) v *= SimTK::Pi / 180;
  if (cd.motionType == MotionType::Rotational && !degrees)
    log::warn(where + ": the coordinate file says inDegrees=no, so the column '" + cd.name +
              "' is used as radians (OpenSim would read it as degrees).");
  return makeGCVSpline(3, table.getTimes(), y, 0.0);
}

}  // namespace

InverseKinematicsProblem buildInverseKinematicsProblem(const Model& model, const MarkerData& data,
                                                       const Table* coordinates,
                                                       const std::vector<IKTask>& tasks,
                                                       double constraintWeight,
                                                       const std::string& where) {
  const ModelDescription& m = model.getDescription();
  InverseKinematicsProblem p;
  p.constraintWeight = constraintWeight;
  p.lockedWithTask.assign(m.coordinates.size(), false);

  // Marker tasks that are applied (apply = false is as if absent).
  std::vector<const IKTask*> markerTasks;
  for (const IKTask& t : tasks)
    if (t.type == IKTaskType::Marker && t.apply) markerTasks.push_back(&t);
  for (const IKTask* t : markerTasks) {
    if (m.findMarker(t->name) < 0)
      log::warn(where + ": the IKMarkerTask '" + t->name +
                "' names a marker the model does not have; the task is ignored.");
    else if (data.findMarker(t->name) < 0)
      log::warn(where + ": the IKMarkerTask '" + t->name + "' has no column in the marker file " +
                data.sourcePath + "; the task is ignored.");
  }

  std::vector<std::string> notInModel;
  for (int col = 0; col < data.getNumMarkers(); ++col) {
    const std::string& name = data.markerNames[col];
    double weight = 1;  // OpenSim's default weight when no marker task selects
    if (!markerTasks.empty()) {
      const IKTask* task = nullptr;
      for (const IKTask* t : markerTasks)
        if (t->name == name) task = t;
      if (!task) continue;
      weight = task->weight;
    }
    const int mk = m.findMarker(name);
    if (mk < 0) {
      if (markerTasks.empty()) notInModel.push_back(name);
      continue;
    }
    const MarkerDescription& md = m.markers[mk];
    IKMarkerGoal g;
    g.name = name;
    g.modelMarker = mk;
    g.fileColumn = col;
    g.body = md.frame.body;
    g.stationInBody = md.getLocationInBody();
    g.weight = weight;
    p.markers.push_back(g);
  }
  if (!notInModel.empty())
    log::warn(where + ": the model has no marker for " + std::to_string(notInModel.size()) +
              " marker(s) of " + data.sourcePath + " (" + joinNames(notInModel) +
              "); they are not used.");
  if (p.markers.empty())
    throw Error(where + ": no marker can be used: a marker is used when it is in the marker file " +
                data.sourcePath + ", in the model" +
                (markerTasks.empty() ? std::string() : " and in an applied IKMarkerTask") +
                ". Check the task names against the model's markers and the file's columns.");
  if (p.markers.size() < 4)
    log::warn(where + ": only " + std::to_string(p.markers.size()) +
              " marker(s) in use; inverse kinematics may not determine the pose.");

  for (const IKTask& t : tasks) {
    if (t.type != IKTaskType::Coordinate || !t.apply) continue;
    const int c = m.findCoordinate(t.name);
    if (c < 0) {
      log::warn(where + ": the IKCoordinateTask '" + t.name +
                "' names a coordinate the model does not have; the task is ignored.");
      continue;
    }
    const CoordinateDescription& cd = m.coordinates[c];
    if (cd.locked) p.lockedWithTask[c] = true;
    if (t.weight == 0 || cd.locked) continue;
    IKCoordinateGoal g;
    g.coordinate = c;
    g.weight = t.weight;
    switch (t.valueType) {
      case IKCoordinateValueType::DefaultValue:
        g.reference = makeConstant(cd.defaultValue);
        break;
      case IKCoordinateValueType::ManualValue:
        g.reference = makeConstant(t.value);
        break;
      case IKCoordinateValueType::FromFile:
        if (!coordinates)
          throw Error(where + ": the coordinate task '" + t.name +
                      "' takes its values from_file, but no coordinate_file is given.");
        g.reference = makeFileReference(model, *coordinates, c, where);
        break;
    }
    p.coordinateGoals.push_back(g);
  }
  return p;
}

}  // namespace kinesim
