#include "support/test_paths.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace kinesim::test {

std::string getSourcePath(const std::string& relative) {
  return std::string(KINESIM_SOURCE_DIR) + "/" + relative;
}

std::string getSharedPath(const std::string& relative) {
  return std::string(KINESIM_SHARED_DIR) + "/" + relative;
}

// ctest runs every test in a process of its own, two at a time, and several
// tests of one fixture ask for the same name: the folder is made per test
// (<name>/<Suite.Test>) so that one test's remove_all cannot delete the
// files another is reading. Outside a test (SetUpTestSuite) it is <name>
// itself, for suites that run in one process (the render tests).
std::string makeOutputDir(const std::string& name) {
  std::filesystem::path dir = std::filesystem::path(KINESIM_BINARY_DIR) / "test_outputs" / name;
  const ::testing::TestInfo* test = ::testing::UnitTest::GetInstance()->current_test_info();
  if (test) {
    std::string leaf = std::string(test->test_suite_name()) + "." + test->name();
    std::replace(leaf.begin(), leaf.end(), '/', '_');  // parameterized names
    dir /= leaf;
  }
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void writeFile(const std::string& path, const std::string& content) {
  std::ofstream out(path, std::ios::binary);
  out << content;
}

LogCapture::LogCapture()
    : sink_(
          [this](LogLevel level, const std::string& m) {
            std::lock_guard<std::mutex> lock(mutex_);
            messages_.push_back(std::string("[") + getLogLevelName(level) + "] " + m);
          },
          LogLevel::Debug) {}

std::vector<std::string> LogCapture::getMessages() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return messages_;
}

std::string LogCapture::getText() const {
  std::string out;
  for (const auto& m : getMessages()) out += m + "\n";
  return out;
}

bool LogCapture::contains(const std::string& needle) const {
  return getText().find(needle) != std::string::npos;
}

CommandResult runCommand(const std::string& commandLine) {
  CommandResult r;
  FILE* p = popen((commandLine + " 2>&1").c_str(), "r");
  if (!p) {
    r.status = -1;
    return r;
  }
  std::array<char, 4096> buf;
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.output.append(buf.data(), n);
  r.status = pclose(p);
  return r;
}

}  // namespace kinesim::test
