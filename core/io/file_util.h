// Small file helpers shared by the readers and writers.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace kinesim {

// Files larger than this are refused unless a reader says otherwise: far
// beyond any model, setup or recording, and reading one would take minutes.
constexpr std::uintmax_t kMaxInputFileBytes = std::uintmax_t{2} << 30;  // 2 GiB

// What a reader knows about its files before reading them, checked on their
// first bytes so that a wrong file (a video, an archive, a 1 GB dump) is
// refused at once with a clear message instead of after reading all of it.
struct FileExpectation {
  std::string kind;            // "a .trc marker file", for messages
  bool binaryAllowed = false;  // else a zero byte in the first 64 KiB refuses the file
  // If set, the first text after blanks (and a UTF-8 byte-order mark) must
  // start with this.
  std::string startsWith;
  // If set, a file longer than 1 MiB must hold this text in its first MiB
  // (a header that must end early, such as a .sto file's "endheader").
  std::string withinFirstMiB;
  std::uintmax_t maxBytes = kMaxInputFileBytes;
};

// Reads a whole regular file (not a folder, device or pipe: /dev/zero would
// never end). Throws kinesim::Error naming the path if it cannot, or if the
// file is larger than kMaxInputFileBytes.
std::string readTextFile(const std::string& path);
// The same after checking the file against `expect`.
std::string readTextFile(const std::string& path, const FileExpectation& expect);

// Writes `content` to a temporary file next to `path`, then renames it into
// place: a failure never leaves a partial file or damages an existing one.
void writeFileAtomically(const std::string& path, const std::string& content);

// Throws kinesim::Error "<path>:<line>: ..." if `text` holds a zero byte
// anywhere. readTextFile only sniffs the start of a file; a parser given text
// directly (or a file damaged further on) must not carry the byte into names
// that a writer would then put into a file no reader accepts. `kind` is what
// the text should be ("a .trc marker file").
void checkNoZeroByte(std::string_view text, const std::string& path, const std::string& kind);

// Resolves `relative` against the folder of `baseFile` (absolute paths are
// returned unchanged; empty stays empty).
std::string resolveRelativeTo(const std::string& baseFile, const std::string& relative);

}  // namespace kinesim
