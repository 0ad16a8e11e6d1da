// The one exception type of Kinesim. Its message names the file, the line or
// element, what is wrong and what to do; front ends show it as it is.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

namespace kinesim {

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

// "<file>:<line>: <what>" (line omitted when <= 0, file omitted when empty).
std::string formatLocation(const std::string& file, int line);
[[noreturn]] void throwError(const std::string& file, int line, const std::string& what);

// A piece of a file's text for a message: quoted, control bytes shown as
// '?', cut after maxChars with "..." (a damaged file must not fill the
// message with its garbage).
std::string quoteForMessage(std::string_view text, size_t maxChars = 40);

}  // namespace kinesim
