#include "tools/ik/ik_command.h"

#include "tools/ik/ik_results.h"
#include "tools/ik/ik_settings.h"
#include "tools/ik/ik_tool.h"

namespace kinesim {

int runInverseKinematicsFromSetup(const std::string& setupPath) {
  const InverseKinematicsSettings settings = readInverseKinematicsSettings(setupPath);
  const InverseKinematicsResults results = run(settings);
  writeInverseKinematicsResults(settings, results);
  return 0;
}

}  // namespace kinesim
