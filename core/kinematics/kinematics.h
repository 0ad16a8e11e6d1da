// Posing a model and reading where things are: coordinate values and speeds,
// body transforms, marker positions and velocities in ground.
#pragma once

#include <vector>

#include <Simbody.h>

#include "core/model/model.h"

namespace kinesim {

double getCoordinateValue(const Model& model, const SimTK::State& s, int coordinate);
double getCoordinateSpeed(const Model& model, const SimTK::State& s, int coordinate);

// Sets one q as it is, with no constraint handling (for example to pose the
// model exactly as a motion file says).
void setCoordinateValueRaw(const Model& model, SimTK::State& s, int coordinate, double value);
void setCoordinateSpeedRaw(const Model& model, SimTK::State& s, int coordinate, double speed);
// Sets every coordinate's q (values in model coordinate order) as given.
void setCoordinateValuesRaw(const Model& model, SimTK::State& s, const std::vector<double>& values);

// Sets a coordinate as a user moving its slider expects: a locked coordinate
// keeps its value, a clamped one stays in its range, a dependent one is left
// to its coupler, and coordinates coupled to it follow their couplers.
// Returns false if the coordinate could not move (locked or dependent).
bool setCoordinateValue(const Model& model, SimTK::State& s, int coordinate, double value);
// Sets a speed; dependent coordinates' speeds follow their couplers.
bool setCoordinateSpeed(const Model& model, SimTK::State& s, int coordinate, double speed);
// Sets each dependent coordinate (value and speed) from its couplers, in
// dependency order.
void enforceCouplers(const Model& model, SimTK::State& s);

// Values of all coordinates, model order.
std::vector<double> getCoordinateValues(const Model& model, const SimTK::State& s);

// These realize the state to Position (or Velocity) as needed.
const SimTK::Transform& getBodyTransformInGround(const Model& model, const SimTK::State& s,
                                                 int body);
SimTK::Vec3 calcMarkerLocationInGround(const Model& model, const SimTK::State& s, int marker);
SimTK::Vec3 calcMarkerVelocityInGround(const Model& model, const SimTK::State& s, int marker);
// A point given in a frame, expressed in ground.
SimTK::Vec3 calcLocationInGround(const Model& model, const SimTK::State& s, const FrameRef& frame,
                                 const SimTK::Vec3& location);

}  // namespace kinesim
