// The state a forward simulation starts from (section 5.4 of the OpenSim
// reference): the model's default state, overwritten by one row of an
// initial-states file, muscle fiber lengths equilibrated where asked.
//
// Columns are matched to state variables as OpenSim does: the full path
// (/jointset/knee_r/knee_angle_r/value), then ever shorter suffixes of it
// (knee_r/knee_angle_r/value, knee_angle_r/value, ...), then the last path
// element, then pre-4.0 names (knee_angle_r, knee_angle_r_u,
// psoas_r.activation, psoas_r.fiber_length).
//
// Kinesim's choices where OpenSim is silent or unhelpful:
// - Missing coordinate columns keep the default state's value, and missing
//   activations the muscle's default activation, with one warning listing
//   them (OpenSim warns per column).
// - Missing fiber-length columns get the equilibrium fiber length at the
//   initial state, whatever solve_for_equilibrium_for_auxiliary_states says
//   (OpenSim would use default_fiber_length, which rarely fits the pose);
//   the warning says so.
// - Extra columns that name no state variable are reported in a warning and
//   ignored, as OpenSim ignores them: files written for another version of
//   the model still load. A typo in a column name shows as both an extra
//   and a missing column in that warning.
// - A file in degrees, a file without rows, and a NaN or infinite value in
//   the row used are errors.
// - A locked coordinate whose file value differs from its lock value keeps
//   the lock value (the constraint projection would move it back anyway),
//   with a warning.
#pragma once

#include <string>
#include <vector>

#include <Simbody.h>

#include "core/io/table.h"
#include "core/model/model.h"
#include "tools/forward/state_layout.h"

namespace kinesim {

// Which column of a states table each state variable comes from.
struct StateColumnMatch {
  std::vector<int> column;                // per state variable: table column, or -1
  std::vector<std::string> extraColumns;  // labels no state variable matched
};

// The column (index into labels) OpenSim's rules pick for a state path, or -1.
int findStateColumn(const std::vector<std::string>& labels, const std::string& statePath);
StateColumnMatch matchStateColumns(const StateLayout& layout,
                                   const std::vector<std::string>& labels);

struct InitialState {
  SimTK::State state;  // the model's state at `time`, not yet projected onto the constraints
  double time = 0;     // the initial time actually used
  int row = -1;        // row of the states file used, -1 without one
};

// Builds the initial state for a run from initialTime: the default state, the
// row of `states` (if not null; statesPath is for messages) chosen by
// OpenSim's rule (the first row if initialTime precedes it, else the last
// row at or before initialTime, whose time becomes the initial time), then
// equilibrium fiber lengths (all muscles if `equilibrate`, else the ones the
// file lacks). Throws kinesim::Error naming the file and column.
InitialState makeInitialState(const Model& model, const StateLayout& layout, const Table* states,
                              const std::string& statesPath, double initialTime, bool equilibrate);

// Sets the fiber length of each listed muscle (description index) to its
// equilibrium at the state's q, u and activation, as OpenSim's
// equilibrateMuscles does for all of them. Throws the first failure.
void equilibrateFiberLengths(const Model& model, SimTK::State& s, const std::vector<int>& muscles);

}  // namespace kinesim
