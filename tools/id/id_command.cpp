#include "tools/id/id_command.h"

#include "tools/id/id_settings.h"
#include "tools/id/inverse_dynamics.h"

namespace kinesim {

int runInverseDynamicsFromSetup(const std::string& setupPath) {
  const InverseDynamicsSettings settings = readInverseDynamicsSettings(setupPath);
  const InverseDynamicsResults results = run(settings);
  writeInverseDynamicsResults(settings, results);
  return 0;
}

}  // namespace kinesim
