// Pieces the benchmark programs share.
#pragma once

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <string>

namespace kinesim::bench {

// Runs `kinesim-cmd run-tool SETUP` as a user would (a new process, its
// output to /dev/null) and waits for it; true if it exited with status 0.
inline bool runToolCommand(const std::string& kinesimCmd, const std::string& setup) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int devnull = ::open("/dev/null", O_WRONLY);
    ::dup2(devnull, 1);
    ::dup2(devnull, 2);
    ::execl(kinesimCmd.c_str(), kinesimCmd.c_str(), "run-tool", setup.c_str(),
            static_cast<char*>(nullptr));
    ::_exit(127);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

}  // namespace kinesim::bench
