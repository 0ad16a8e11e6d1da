// Running kinesim-cmd as a child process, as a user does: for the peak
// memory of a whole run (the child's own getrusage), for killing a run
// midway, and for comparing the outputs of separate processes.
#pragma once

#include <sys/types.h>

#include <string>
#include <vector>

namespace kinesim::test {

struct ChildResult {
  int exitCode = -1;   // when it exited
  int signal = 0;      // when a signal ended it
  long maxRssKiB = 0;  // peak resident memory of the child
  double seconds = 0;  // wall time
};

// Runs `argv` (argv[0] the program) with stdout and stderr to `logPath`, and
// waits for it.
ChildResult runChild(const std::vector<std::string>& argv, const std::string& logPath);

// A child whose stdout (and stderr) can be read line by line while it runs.
class RunningChild {
 public:
  explicit RunningChild(const std::vector<std::string>& argv);
  ~RunningChild();  // kills and reaps the child if still running
  RunningChild(const RunningChild&) = delete;
  RunningChild& operator=(const RunningChild&) = delete;

  // The next line of output; false at the end of the output.
  bool readLine(std::string& line);
  void kill(int signal);  // sends the signal
  ChildResult wait();     // reaps the child

 private:
  pid_t pid_ = -1;
  int fd_ = -1;
  std::string buffer_;
  bool reaped_ = false;
};

// The path of kinesim-cmd in this build.
std::string getKinesimCmdPath();

}  // namespace kinesim::test
