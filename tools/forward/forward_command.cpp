#include "tools/forward/forward_command.h"

#include "core/log.h"
#include "tools/forward/forward_dynamics.h"
#include "tools/forward/forward_settings.h"

namespace kinesim {

int runForwardFromSetup(const std::string& setupPath) {
  const ForwardSettings settings = readForwardSettings(setupPath);
  const ForwardResults results = run(settings);
  for (const std::string& path : writeForwardResults(settings, results))
    log::info("Wrote " + path + ".");
  return 0;
}

}  // namespace kinesim
