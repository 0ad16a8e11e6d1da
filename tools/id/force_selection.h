// Which of a model's ForceSet members inverse dynamics includes: all but
// those forces_to_exclude names (section 4.1 of the OpenSim reference).
// Gravity is not a ForceSet member and always applies; external loads are
// separate and always apply.
#pragma once

#include <string>
#include <vector>

#include <Simbody.h>

#include "core/model/model.h"

namespace kinesim {

struct ForceSelection {
  // ForceSet member names (file order) that stay in and apply force.
  std::vector<std::string> included;
  // Included members the Simbody system does not simulate (e.g. Millard
  // muscles, unsupported force types): leaving them in would silently drop
  // their force.
  std::vector<std::string> includedButNotSimulated;
};

// Resolves forces_to_exclude against the model: the keywords All, Muscles
// and Actuators (any case), ForceSet group names and force names (both case
// sensitive). A name that matches nothing gets a warning, as in OpenSim.
// Members switched off in the model file (appliesForce false) count as
// excluded.
ForceSelection selectForces(const Model& model, const std::vector<std::string>& forcesToExclude);

// Throws kinesim::Error if any included member is not simulated, naming
// them and saying how to exclude them; the message starts with `context`.
void requireSimulatedForces(const Model& model, const ForceSelection& selection,
                            const std::string& context);

// Disables in the state every simulated ForceSet member that is excluded
// (Instance stage) and leaves included ones enabled.
void applyForceSelection(const Model& model, const ForceSelection& selection, SimTK::State& s);

}  // namespace kinesim
