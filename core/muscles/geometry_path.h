// A muscle's path at a state: the active points (conditional points only when
// their coordinate is in range, moving points at their functions' values),
// its length, lengthening speed, the forces a tension along it applies, and
// moment arms.
#pragma once

#include <vector>

#include <Simbody.h>

#include "core/model/model.h"

namespace kinesim {

struct ActivePathPoint {
  int pointIndex = -1;  // index into GeometryPathDescription::points
  int body = 0;
  SimTK::Vec3 locationInBody{0};
  SimTK::Vec3 locationInGround{0};
};

// The state must be realized to Position.
void calcActivePathPoints(const Model& model, const SimTK::State& s,
                          const GeometryPathDescription& path, std::vector<ActivePathPoint>& out);

// Sum of the distances between consecutive active points (m). Position stage.
double calcPathLength(const Model& model, const SimTK::State& s,
                      const GeometryPathDescription& path);

// d(length)/dt (m/s). Velocity stage.
double calcPathLengtheningSpeed(const Model& model, const SimTK::State& s,
                                const GeometryPathDescription& path);

// Adds the forces of a tension along the path: point forces at each change
// of body (into bodyForces, one entry per mobilized body) and, for moving
// points, generalized forces on their coordinates (into mobilityForces).
void addInPathForces(const Model& model, const SimTK::State& s, const GeometryPathDescription& path,
                     double tension, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                     SimTK::Vector& mobilityForces);

// How the coordinates move when `coordinate` moves at unit speed while every
// enforced constraint holds (couplers followed, locked and prescribed
// coordinates still): OpenSim's coupling vector, indexed by system u.
SimTK::Vector calcCouplingVector(const Model& model, const SimTK::State& s, int coordinate);

// OpenSim's moment arm (its MomentArmSolver): the generalized force a unit
// tension produces, projected on the coupling vector. Equals -dL/dq along
// the constraints. Position stage; m for rotational coordinates.
double calcMomentArm(const Model& model, const SimTK::State& s, const GeometryPathDescription& path,
                     int coordinate);

}  // namespace kinesim
