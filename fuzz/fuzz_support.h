// What the fuzz targets share: running a reader so that only a well-formed
// kinesim::Error counts as a rejection, reporting findings, and a private
// scratch folder for readers that need a real file.
#pragma once

#include <cstddef>
#include <cstdint>
#include <exception>
#include <string>
#include <vector>

#include "core/error.h"
#include "fuzz/fuzz_targets.h"

namespace kinesim::fuzz {

// Prints "kinesim-fuzz <target>: FINDING: <what>" to stderr and aborts, so
// libFuzzer saves the input and a test run fails loudly.
[[noreturn]] void reportFinding(const char* target, const std::string& what);

inline void check(bool ok, const char* target, const std::string& what) {
  if (!ok) reportFinding(target, what);
}

// An error message must be useful: not empty, not a flood (garbage quoted
// whole), and naming one of the files involved so the user knows which file
// to fix.
void checkMessage(const char* target, const std::string& message,
                  const std::vector<std::string>& fileNames);

// Runs `read`; returns Accepted if it returns, Rejected for a kinesim::Error
// whose message passes checkMessage. Any other exception is a finding.
template <class Read>
Outcome runReader(const char* target, const std::vector<std::string>& fileNames, Read&& read) {
  try {
    read();
    return Outcome::Accepted;
  } catch (const Error& e) {
    checkMessage(target, e.what(), fileNames);
    return Outcome::Rejected;
  } catch (const std::exception& e) {
    reportFinding(target,
                  std::string("an exception that is not a kinesim::Error escaped: ") + e.what());
  } catch (...) {
    reportFinding(target, "an exception of unknown type escaped");
  }
}

// A folder of this process's own under $TMPDIR (or /tmp), created on first
// use, for inputs that a reader only takes as a path (Simbody's mesh
// loaders) and for round-trip writes.
const std::string& getScratchDir();
// Writes the bytes to <scratch>/<fileName> and returns that path.
std::string writeScratchFile(const std::string& fileName, const uint8_t* data, size_t size);

}  // namespace kinesim::fuzz
