// Posing a model from a motion table (an IK result, a states file): which
// column drives which coordinate, and the pose at any time between rows.
#pragma once

#include <vector>

#include <Simbody.h>

#include "core/io/table.h"
#include "core/model/model.h"

namespace kinesim {

// Column of each model coordinate in a motion, or -1. Matches OpenSim's rules:
// the coordinate name, the full state path "<coordinate path>/value", or a
// path ending in "/<coordinate>/value" or "/<coordinate>".
struct MotionColumns {
  std::vector<int> coordinate;  // one per model coordinate
  bool inDegrees = false;       // rotational columns are in degrees
  int getNumMatched() const;
};
MotionColumns findMotionColumns(const Model& model, const Table& motion);

// Sets the coordinates the motion holds at time t (linear interpolation
// between rows, held at the ends), converting degrees of rotational
// coordinates; coordinates it lacks keep their values, and dependent ones it
// lacks follow their couplers. Realizes to Position.
void setPoseFromMotion(const Model& model, const Table& motion, const MotionColumns& columns,
                       double time, SimTK::State& s);

}  // namespace kinesim
