// kinesim-cmd run-tool: dispatch on the setup file's tool element. Each tool
// library provides a run...FromSetup(path) entry that reads the setup, runs
// with progress on the console and writes the outputs.
#include <string>

#include "core/error.h"
#include "tools/cmd/commands.h"
#include "tools/setup_file.h"

#if HAVE_KINESIM_TOOL_IK
#include "tools/ik/ik_command.h"
#endif
#if HAVE_KINESIM_TOOL_ID
#include "tools/id/id_command.h"
#endif
#if HAVE_KINESIM_TOOL_FORWARD
#include "tools/forward/forward_command.h"
#endif

namespace kinesim::cmd {

int runTool(const std::string& setupPath) {
  const std::string tool = findToolElementName(setupPath);
  std::string known;
#if HAVE_KINESIM_TOOL_IK
  if (tool == "InverseKinematicsTool") return runInverseKinematicsFromSetup(setupPath);
  known += " InverseKinematicsTool";
#endif
#if HAVE_KINESIM_TOOL_ID
  if (tool == "InverseDynamicsTool") return runInverseDynamicsFromSetup(setupPath);
  known += " InverseDynamicsTool";
#endif
#if HAVE_KINESIM_TOOL_FORWARD
  if (tool == "ForwardTool") return runForwardFromSetup(setupPath);
  known += " ForwardTool";
#endif
  throw Error(setupPath + ": <" + tool + "> is not a tool Kinesim can run. Known tools:" +
              (known.empty() ? std::string(" none yet") : known) + ".");
}

}  // namespace kinesim::cmd
