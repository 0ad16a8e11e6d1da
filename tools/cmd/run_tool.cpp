// kinesim-cmd run-tool: dispatch on the setup file's tool element.
#include <string>

#include "core/error.h"
#include "tools/cmd/commands.h"
#include "tools/setup_file.h"

namespace kinesim::cmd {

int runTool(const std::string& setupPath) {
  const std::string tool = findToolElementName(setupPath);
  throw Error(setupPath + ": <" + tool +
              "> is not a tool this version of Kinesim can run yet. Known tools: none so far.");
}

}  // namespace kinesim::cmd
