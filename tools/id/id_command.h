// kinesim-cmd run-tool for an InverseDynamicsTool setup file.
#pragma once

#include <string>

namespace kinesim {

// Reads the setup, runs with messages to the log, writes the outputs.
// Returns 0; throws kinesim::Error on failure.
int runInverseDynamicsFromSetup(const std::string& setupPath);

}  // namespace kinesim
