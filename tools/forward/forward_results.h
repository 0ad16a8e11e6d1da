// What the forward dynamics tool produces, as tables in OpenSim's layouts
// (section 5.6 of the OpenSim reference), and writing them.
#pragma once

#include <string>
#include <vector>

#include "core/io/table.h"
#include "tools/forward/forward_integrator.h"
#include "tools/forward/forward_settings.h"
#include "tools/forward/state_layout.h"

namespace kinesim {

struct ForwardResults {
  // <name>_states.sto: name <name>, inDegrees=no, time then every state
  // variable by its OpenSim 4 path (StateLayout order). The first row is the
  // initial state after projection onto the constraints, then one row per
  // integrator step (or per report interval).
  Table states;
  // <name>_controls.sto: name "controls", one column per actuator (its
  // name), the controls at the same times.
  Table controls;
  // <name>_states_degrees.mot: the states with rotational coordinates'
  // values and speeds in degrees, inDegrees=yes, with the SIMM header.
  Table statesDegrees;

  ForwardIntegrationStatistics statistics;
  ForwardFormulation formulation = ForwardFormulation::Independent;
  bool complete = false;          // false: cancelled or failed (a partial run)
  double integrationSeconds = 0;  // wall-clock time of the integration alone
};

// Empty tables with the labels and names of a run's outputs.
Table makeStatesTable(const std::string& name, const StateLayout& layout);
Table makeControlsTable(const Model& model);
// The degrees version of a states table.
Table makeStatesDegreesTable(const StateLayout& layout, const Table& states);

// Writes the three files where the settings say (each atomically), with
// output_precision digits. Returns the paths written.
std::vector<std::string> writeForwardResults(const ForwardSettings& settings,
                                             const ForwardResults& results);

// Writes what a cancelled or failed run computed next to where its results
// would go, as <name>_states.partial.sto and <name>_controls.partial.sto
// (.partial.1.sto, .partial.2.sto, ... if those exist), so that no existing
// file is overwritten. Returns the paths written.
std::vector<std::string> writeForwardPartialResults(const ForwardSettings& settings,
                                                    const ForwardResults& results);

}  // namespace kinesim
