#include "core/error.h"

namespace kinesim {

std::string formatLocation(const std::string& file, int line) {
  std::string out = file;
  if (line > 0) out += (out.empty() ? "line " : ":") + std::to_string(line);
  return out;
}

void throwError(const std::string& file, int line, const std::string& what) {
  const std::string where = formatLocation(file, line);
  throw Error(where.empty() ? what : where + ": " + what);
}

std::string quoteForMessage(std::string_view text, size_t maxChars) {
  std::string out = "'";
  for (size_t i = 0; i < text.size() && i < maxChars; ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    out += (c >= 0x20 && c != 0x7f) ? static_cast<char>(c) : '?';
  }
  if (text.size() > maxChars) out += "...";
  return out + "'";
}

}  // namespace kinesim
