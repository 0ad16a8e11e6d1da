// The list of targets. The tools' targets exist only when the tool's library
// does (kinesim_tools defines HAVE_KINESIM_TOOL_<NAME>), so the fuzz build and
// the replay test follow the tools as they are added.
#include "fuzz/fuzz_targets.h"

namespace kinesim::fuzz {

const std::vector<Target>& getTargets() {
  static const std::vector<Target> targets = {
    {"trc", runTrc},
    {"storage", runStorage},
    {"osim", runOsim},
    {"vtp", runVtp},
    {"stl", runStl},
    {"obj", runObj},
#if HAVE_KINESIM_TOOL_IK
    {"ik_setup", runIKSetup},
#endif
#if HAVE_KINESIM_TOOL_ID
    {"id_setup", runIDSetup},
    {"external_loads", runExternalLoads},
#endif
#if HAVE_KINESIM_TOOL_FORWARD
    {"fd_setup", runFDSetup},
    {"control_set", runControlSet},
#endif
  };
  return targets;
}

const Target* findTarget(const std::string& name) {
  for (const Target& t : getTargets())
    if (name == t.name) return &t;
  return nullptr;
}

}  // namespace kinesim::fuzz
