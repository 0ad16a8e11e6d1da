// Where tests find their inputs, and a log capture for asserting messages.
#pragma once

#include <mutex>
#include <string>
#include <vector>

#include "core/log.h"

namespace kinesim::test {

std::string getSourcePath(const std::string& relative);  // under the project
std::string getSharedPath(const std::string& relative);  // under ../shared
// A fresh, empty folder under the build tree for this test's outputs:
// <build>/test_outputs/<name>/<Suite.Test> (<name> outside a test).
std::string makeOutputDir(const std::string& name);
std::string readFile(const std::string& path);
void writeFile(const std::string& path, const std::string& content);

// Runs a shell command line; its exit status (as pclose gives it) and its
// standard output and error together.
struct CommandResult {
  int status = 0;
  std::string output;
};
CommandResult runCommand(const std::string& commandLine);

// Captures log messages while alive.
class LogCapture {
 public:
  LogCapture();
  std::vector<std::string> getMessages() const;
  std::string getText() const;  // messages joined with newlines
  bool contains(const std::string& needle) const;

 private:
  mutable std::mutex mutex_;
  std::vector<std::string> messages_;
  log::ScopedSink sink_;
};

}  // namespace kinesim::test
