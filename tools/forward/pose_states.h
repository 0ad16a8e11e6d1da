// Initial states made from what the GUI shows rather than from a states file:
// the current pose, or a time of a loaded motion (an IK result, a states
// file). OpenSim's forward tool only starts from a file or the model's
// defaults; these give the same one-row states table such a file would hold,
// so makeInitialState treats them exactly like a file row.
//
// Only coordinate values and speeds are given: activations keep the muscles'
// defaults and fiber lengths are set to equilibrium, as for a file without
// those columns.
#pragma once

#include <Simbody.h>

#include "core/io/table.h"
#include "core/model/model.h"

namespace kinesim {

// The coordinates' values and speeds of `pose` (a state of `model`), as one
// row at `time` labelled with OpenSim 4 state paths, in radians.
Table makeStatesTableFromPose(const Model& model, const SimTK::State& pose, double time);

// The state at `time` of a motion (clamped to its time range): coordinates
// interpolated between rows as the viewer poses them (couplers followed for
// coordinates the motion lacks), speeds by a central difference over one
// mean row spacing (one-sided at the ends; zero for a motion of one row). A
// motion that drives no coordinate is refused with a message naming it.
Table makeStatesTableFromMotion(const Model& model, const Table& motion,
                                const std::string& motionName, double time);

}  // namespace kinesim
