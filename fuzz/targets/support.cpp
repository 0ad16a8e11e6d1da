#include "fuzz/fuzz_support.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace kinesim::fuzz {

namespace {

namespace fs = std::filesystem;

// Longer than any message a reader should give: the readers clip what they
// quote from the file, so a longer one means garbage is being echoed.
constexpr size_t kMaxMessageLength = 4000;

void removeScratchDir() {
  std::error_code ec;
  fs::remove_all(getScratchDir(), ec);
}

}  // namespace

void reportFinding(const char* target, const std::string& what) {
  std::fprintf(stderr, "kinesim-fuzz %s: FINDING: %s\n", target, what.c_str());
  std::fflush(stderr);
  std::abort();
}

void checkMessage(const char* target, const std::string& message,
                  const std::vector<std::string>& fileNames) {
  check(!message.empty(), target, "a kinesim::Error with an empty message");
  check(message.size() <= kMaxMessageLength, target,
        "an error message of " + std::to_string(message.size()) +
            " characters (garbage echoed?): " + message.substr(0, 300) + "...");
  for (const std::string& name : fileNames)
    if (message.find(name) != std::string::npos) return;
  std::string names;
  for (const std::string& name : fileNames) names += (names.empty() ? "" : ", ") + name;
  reportFinding(target, "the error message names none of the files (" + names + "): " + message);
}

const std::string& getScratchDir() {
  // Never destroyed: the exit handler that removes the folder runs after
  // static destructors would have run.
  static const std::string& dir = *new std::string([] {
    const char* tmp = std::getenv("TMPDIR");
    const fs::path base = tmp && *tmp ? fs::path(tmp) : fs::path("/tmp");
    const fs::path d = base / ("kinesim-fuzz-" + std::to_string(::getpid()));
    fs::create_directories(d);
    std::atexit(removeScratchDir);
    return d.string();
  }());
  return dir;
}

std::string writeScratchFile(const std::string& fileName, const uint8_t* data, size_t size) {
  const std::string path = getScratchDir() + "/" + fileName;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  out.close();
  if (!out) reportFinding("scratch", "cannot write the scratch file " + path);
  return path;
}

}  // namespace kinesim::fuzz
