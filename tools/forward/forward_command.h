// kinesim-cmd run-tool for a ForwardTool setup file.
#pragma once

#include <string>

namespace kinesim {

// Reads the setup, runs with messages to the log, writes the outputs.
// Returns 0; throws kinesim::Error on failure (nothing is written over
// existing results then).
int runForwardFromSetup(const std::string& setupPath);

}  // namespace kinesim
