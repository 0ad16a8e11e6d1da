// Whether the forward tool can simulate a model faithfully: every force that
// acts must be one the Simbody system applies, every muscle must be
// simulated (OpenSim gives each muscle two states), and nothing that changes
// the dynamics may be missing. A forward run that silently dropped a force
// would give a different motion, so this is an error, not a warning.
#pragma once

#include <string>

#include "core/model/model.h"

namespace kinesim {

// "" if the model can be simulated, else what stands in the way (one line
// per problem).
std::string findForwardDynamicsProblems(const Model& model);

// Throws kinesim::Error naming the model file and the problems.
void checkModelForForwardDynamics(const Model& model);

}  // namespace kinesim
