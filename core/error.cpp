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

}  // namespace kinesim
