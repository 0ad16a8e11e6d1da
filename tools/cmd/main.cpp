// kinesim-cmd: the headless front end, like opensim-cmd.
//   kinesim-cmd info MODEL.osim
//   kinesim-cmd run-tool SETUP.xml
#include <cstdio>
#include <cstring>
#include <string>

#include "core/error.h"
#include "core/log.h"
#include "tools/cmd/commands.h"

namespace {

void printUsage() {
  std::printf(
      "Usage:\n"
      "  kinesim-cmd info MODEL.osim        describe a model (bodies, joints, coordinates,\n"
      "                                     markers, muscles, state counts)\n"
      "  kinesim-cmd run-tool SETUP.xml     run the tool an OpenSim setup file describes\n"
      "  kinesim-cmd --help                 this text\n");
}

}  // namespace

int main(int argc, char** argv) {
  kinesim::log::ScopedSink sink(kinesim::log::makeStdoutSink());
  if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h")) {
    printUsage();
    return argc < 2 ? 1 : 0;
  }
  const std::string command = argv[1];
  try {
    if (command == "info") {
      if (argc != 3) {
        printUsage();
        return 1;
      }
      return kinesim::cmd::runInfo(argv[2]);
    }
    if (command == "run-tool") {
      if (argc != 3) {
        printUsage();
        return 1;
      }
      return kinesim::cmd::runTool(argv[2]);
    }
    std::fprintf(stderr, "kinesim-cmd: unknown command '%s'.\n", command.c_str());
    printUsage();
    return 1;
  } catch (const kinesim::Error& e) {
    kinesim::log::error(e.what());
    return 1;
  } catch (const std::exception& e) {
    kinesim::log::error(std::string("unexpected error: ") + e.what());
    return 1;
  }
}
