// The commands of kinesim-cmd; each returns the process exit code.
#pragma once

#include <string>

namespace kinesim::cmd {

int runInfo(const std::string& modelPath);
int runTool(const std::string& setupPath);

}  // namespace kinesim::cmd
