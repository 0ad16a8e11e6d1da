// A muscle's path at a state: the active points (conditional points only when
// their coordinate is in range, moving points at their functions' values),
// the tangent points where it wraps over wrap objects, its length,
// lengthening speed, the forces a tension along it applies, and moment arms.
//
// Wrapping follows OpenSim (GeometryPath::applyWrapObjects and the wrap
// surfaces, see wrap_path.h and wrap_object.h): each PathWrap that wraps
// adds two tangent points, on the wrap object's body, and the path runs over
// the surface between them. Those points count as points fixed on that body
// for the lengthening speed and the forces, as in OpenSim.
#pragma once

#include <vector>

#include <Simbody.h>

#include "core/model/model.h"
#include "core/muscles/wrap_object.h"

namespace kinesim {

struct ActivePathPoint {
  int pointIndex = -1;  // index into GeometryPathDescription::points; -1 for a tangent point
  int pathWrap = -1;    // tangent points: index into GeometryPathDescription::wraps
  int wrapObject = -1;  // tangent points: index into ModelDescription::wrapObjects
  int body = 0;
  SimTK::Vec3 locationInBody{0};
  SimTK::Vec3 locationInGround{0};
  // The second tangent point of a wrap: the length over the surface from the
  // first one, which precedes it (the path length uses it instead of the
  // chord). 0 for every other point.
  double surfaceLength = 0;
  bool isWrapPoint() const { return pathWrap >= 0; }
};

// What one PathWrap did at the last path computation.
struct PathWrapResult {
  bool wrapped = false;
  int body = 0;  // the wrap object's body
  // OpenSim's surface points from the first tangent point towards the
  // second, in the body's frame (the cylinder's stop short of the second
  // tangent point). For drawing; see calcPathPolylineInGround.
  std::vector<SimTK::Vec3> surfacePoints;
  // The status OpenSim's swap rule looks at: that of the last segment tried.
  WrapStatus lastStatus = WrapStatus::NoWrap;
};

// Working storage of the path computations, reused from call to call so
// that they do not allocate once warmed up. It carries nothing from one
// computation to the next that changes results (OpenSim's "previous wrap"
// start values are NaN by construction, see wrap_path.h), so any workspace
// gives the same numbers: hold one per thread, or one per path for the GUI
// (which needs `points` and `wraps` to stay as last computed). Not for use
// by two threads at once.
struct PathWorkspace {
  std::vector<ActivePathPoint> points;  // the current path, tangent points included
  std::vector<PathWrapResult> wraps;    // one per PathWrap (the first path.wraps.size())
  // Internal buffers.
  std::vector<char> active;
  std::vector<int> order;
  std::vector<SimTK::Vec3> velocities;
  WrapLineResult candidate;
  WrapLineResult best;
};

// The state must be realized to Position. Fills ws.points (and ws.wraps).
void calcActivePathPoints(const Model& model, const SimTK::State& s,
                          const GeometryPathDescription& path, PathWorkspace& ws);
// The same points, copied into `out` (uses a thread-local workspace).
void calcActivePathPoints(const Model& model, const SimTK::State& s,
                          const GeometryPathDescription& path, std::vector<ActivePathPoint>& out);

// The length of computed points: distances between consecutive points,
// except that two tangent points of one wrap object add the second's
// surfaceLength (OpenSim's rule).
double calcPathLength(const std::vector<ActivePathPoint>& points);

// Path length (m). Position stage. Without a workspace, a thread-local one
// is used.
double calcPathLength(const Model& model, const SimTK::State& s,
                      const GeometryPathDescription& path);
double calcPathLength(const Model& model, const SimTK::State& s,
                      const GeometryPathDescription& path, PathWorkspace& ws);

// d(length)/dt (m/s), OpenSim's way: the sum over consecutive points of their
// relative velocity along the segment, tangent points moving with their
// body. Velocity stage.
double calcPathLengtheningSpeed(const Model& model, const SimTK::State& s,
                                const GeometryPathDescription& path);
double calcPathLengtheningSpeed(const Model& model, const SimTK::State& s,
                                const GeometryPathDescription& path, PathWorkspace& ws);

// The same from the points last computed into `ws` by calcActivePathPoints
// at this state (Velocity stage): a caller that needs the length, the speed
// and the forces at one state computes the path (and its wraps) once.
double calcComputedPathLengtheningSpeed(const Model& model, const SimTK::State& s,
                                        const GeometryPathDescription& path, PathWorkspace& ws);

// Adds the forces of a tension along the path: point forces at each change
// of body (into bodyForces, one entry per mobilized body; tangent points
// pass them to the wrap object's body) and, for moving points, generalized
// forces on their coordinates (into mobilityForces).
void addInPathForces(const Model& model, const SimTK::State& s, const GeometryPathDescription& path,
                     double tension, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                     SimTK::Vector& mobilityForces);
void addInPathForces(const Model& model, const SimTK::State& s, const GeometryPathDescription& path,
                     double tension, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                     SimTK::Vector& mobilityForces, PathWorkspace& ws);
// The same from the points last computed into `ws` at this state.
void addInComputedPathForces(const Model& model, const SimTK::State& s,
                             const GeometryPathDescription& path, double tension,
                             SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                             SimTK::Vector& mobilityForces, const PathWorkspace& ws);

// How the coordinates move when `coordinate` moves at unit speed while every
// enforced constraint holds (couplers followed, locked and prescribed
// coordinates still): OpenSim's coupling vector, indexed by system u.
SimTK::Vector calcCouplingVector(const Model& model, const SimTK::State& s, int coordinate);

// OpenSim's moment arm (its MomentArmSolver): the generalized force a unit
// tension produces, projected on the coupling vector. Equals -dL/dq along
// the constraints where the wrap's tangent points are exact (see
// wrap_path.h for where OpenSim's are not). Position stage; m for rotational
// coordinates.
double calcMomentArm(const Model& model, const SimTK::State& s, const GeometryPathDescription& path,
                     int coordinate);
double calcMomentArm(const Model& model, const SimTK::State& s, const GeometryPathDescription& path,
                     int coordinate, PathWorkspace& ws);

// The path as OpenSim draws it, in ground, after calcActivePathPoints on
// `ws`: the points in order, with each wrap's surface points between its
// tangent points (and the second tangent point itself, which OpenSim's
// cylinder points stop short of).
void calcPathPolylineInGround(const Model& model, const SimTK::State& s, const PathWorkspace& ws,
                              std::vector<SimTK::Vec3>& out);

}  // namespace kinesim
