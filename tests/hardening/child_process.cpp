#include "hardening/child_process.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <stdexcept>

namespace kinesim::test {

namespace {

std::vector<char*> makeArgv(const std::vector<std::string>& argv) {
  std::vector<char*> out;
  for (const std::string& a : argv) out.push_back(const_cast<char*>(a.c_str()));
  out.push_back(nullptr);
  return out;
}

// Forks and execs with stdout and stderr on `fd`.
pid_t spawn(const std::vector<std::string>& argv, int fd) {
  std::vector<char*> args = makeArgv(argv);
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    ::dup2(fd, 1);
    ::dup2(fd, 2);
    ::execv(args[0], args.data());
    ::_exit(127);
  }
  return pid;
}

ChildResult reap(pid_t pid, std::chrono::steady_clock::time_point start) {
  ChildResult r;
  int status = 0;
  struct rusage usage {};
  if (::wait4(pid, &status, 0, &usage) != pid) throw std::runtime_error("wait4 failed");
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.maxRssKiB = usage.ru_maxrss;
  if (WIFEXITED(status)) r.exitCode = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) r.signal = WTERMSIG(status);
  return r;
}

}  // namespace

ChildResult runChild(const std::vector<std::string>& argv, const std::string& logPath) {
  const int fd = ::open(logPath.c_str(), O_CREAT | O_TRUNC | O_WRONLY, 0644);
  if (fd < 0) throw std::runtime_error("cannot write " + logPath);
  const auto start = std::chrono::steady_clock::now();
  const pid_t pid = spawn(argv, fd);
  ::close(fd);
  return reap(pid, start);
}

RunningChild::RunningChild(const std::vector<std::string>& argv) {
  int fds[2];
  if (::pipe(fds) != 0) throw std::runtime_error("pipe failed");
  pid_ = spawn(argv, fds[1]);
  ::close(fds[1]);
  fd_ = fds[0];
}

RunningChild::~RunningChild() {
  if (!reaped_) {
    ::kill(pid_, SIGKILL);
    int status = 0;
    ::waitpid(pid_, &status, 0);
  }
  if (fd_ >= 0) ::close(fd_);
}

bool RunningChild::readLine(std::string& line) {
  while (true) {
    const size_t nl = buffer_.find('\n');
    if (nl != std::string::npos) {
      line = buffer_.substr(0, nl);
      buffer_.erase(0, nl + 1);
      return true;
    }
    char chunk[4096];
    const ssize_t n = ::read(fd_, chunk, sizeof(chunk));
    if (n <= 0) {
      if (buffer_.empty()) return false;
      line.swap(buffer_);
      buffer_.clear();
      return true;
    }
    buffer_.append(chunk, static_cast<size_t>(n));
  }
}

void RunningChild::kill(int signal) { ::kill(pid_, signal); }

ChildResult RunningChild::wait() {
  ChildResult r = reap(pid_, std::chrono::steady_clock::now());
  reaped_ = true;
  return r;
}

std::string getKinesimCmdPath() { return KINESIM_CMD_PATH; }

}  // namespace kinesim::test
