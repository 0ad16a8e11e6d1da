// Small file helpers shared by the readers and writers.
#pragma once

#include <string>

namespace kinesim {

// Reads a whole file. Throws kinesim::Error naming the path if it cannot.
std::string readTextFile(const std::string& path);

// Writes `content` to a temporary file next to `path`, then renames it into
// place: a failure never leaves a partial file or damages an existing one.
void writeFileAtomically(const std::string& path, const std::string& content);

// Resolves `relative` against the folder of `baseFile` (absolute paths are
// returned unchanged; empty stays empty).
std::string resolveRelativeTo(const std::string& baseFile, const std::string& relative);

}  // namespace kinesim
