// The one exception type of Kinesim. Its message names the file, the line or
// element, what is wrong and what to do; front ends show it as it is.
#pragma once

#include <stdexcept>
#include <string>

namespace kinesim {

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

// "<file>:<line>: <what>" (line omitted when <= 0, file omitted when empty).
std::string formatLocation(const std::string& file, int line);
[[noreturn]] void throwError(const std::string& file, int line, const std::string& what);

}  // namespace kinesim
