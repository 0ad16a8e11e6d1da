// kinesim-cmd run-tool for an InverseKinematicsTool setup.
#pragma once

#include <string>

namespace kinesim {

// Reads the setup, runs the tool (messages through the log, one line per
// frame), writes the outputs next to the setup file and returns 0. Throws
// kinesim::Error with a message naming the file and the problem.
int runInverseKinematicsFromSetup(const std::string& setupPath);

}  // namespace kinesim
