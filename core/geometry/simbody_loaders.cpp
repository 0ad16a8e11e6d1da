#include "core/geometry/simbody_loaders.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <sstream>

#include "core/error.h"
#include "core/log.h"

namespace kinesim {

namespace {

// As Simbody's reader (std::isspace in the C locale): vertical tabs and form
// feeds separate too, or a line it reads as a vertex would escape our checks.
bool isSpace(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f';
}

// Replaces runs of whitespace by one space and trims.
std::string collapseSpaces(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    if (isSpace(c)) {
      if (!out.empty() && out.back() != ' ') out.push_back(' ');
    } else {
      out.push_back(c);
    }
  }
  while (!out.empty() && out.back() == ' ') out.pop_back();
  return out;
}

// Simbody quotes whole arrays of the file in its messages; keep their ends.
std::string shortenQuotes(const std::string& s) {
  constexpr size_t kKeep = 30;
  std::string out;
  size_t i = 0;
  while (i < s.size()) {
    const size_t open = s.find('\'', i);
    const size_t close = open == std::string::npos ? open : s.find('\'', open + 1);
    if (close == std::string::npos) {
      out += s.substr(i);
      break;
    }
    out += s.substr(i, open + 1 - i);
    const std::string quoted = s.substr(open + 1, close - open - 1);
    out += quoted.size() <= 2 * kKeep + 5
               ? quoted
               : quoted.substr(0, kKeep) + " ... " + quoted.substr(quoted.size() - kKeep);
    out += '\'';
    i = close + 1;
  }
  return out;
}

template <class Load>
SimTK::PolygonalMesh callSimbody(const std::string& path, Load load) {
  try {
    SimTK::PolygonalMesh mesh;
    load(mesh);
    return mesh;
  } catch (const std::exception& e) {
    throw Error(path + ": cannot read the mesh: " + describeSimbodyError(e.what()));
  } catch (...) {
    throw Error(path + ": cannot read the mesh: Simbody failed with an unknown error.");
  }
}

// Simbody's OBJ reader accepts "nan" and "inf" coordinates (the viewer's
// bounds and normals would then be NaN) and names no line for a short vertex.
void checkObjVertex(const std::string& path, int lineNo, const std::string& rest) {
  std::istringstream in(rest);
  for (int axis = 0; axis < 3; ++axis) {
    std::string token;
    if (!(in >> token))
      throwError(path, lineNo,
                 "a vertex lists " + std::to_string(axis) +
                     " coordinate(s); it needs three numbers, x y z.");
    // The whole token must be a number: Simbody formats its own message
    // for a bad vertex into a fixed buffer with the whole line, which a long
    // garbage line overflows (found by fuzzing).
    double value = 0;
    const char* first = token.c_str() + (token[0] == '+' ? 1 : 0);
    const char* last = token.c_str() + token.size();
    // One sign only: from_chars would read "+-0" after the '+' we skip, but
    // Simbody's stream does not (and then overflows its buffer; fuzzing).
    if (first != token.c_str() && first != last && (*first == '-' || *first == '+'))
      throwError(path, lineNo,
                 "vertex coordinate " + quoteForMessage(token) +
                     " is not a number (two signs); every vertex needs three numbers, x y z.");
    const auto [end, ec] = std::from_chars(first, last, value);
    if (ec == std::errc::result_out_of_range)
      throwError(
          path, lineNo,
          "vertex coordinate " + quoteForMessage(token) + " is out of the range of numbers.");
    if (ec != std::errc() || end != last)
      throwError(path, lineNo,
                 "vertex coordinate " + quoteForMessage(token) +
                     " is not a number; every vertex needs three numbers, x y z.");
    if (!std::isfinite(value))
      throwError(path, lineNo,
                 "vertex has a non-finite coordinate " + quoteForMessage(token) +
                     "; every vertex needs three finite numbers.");
  }
}

// Simbody's OBJ reader turns a face entry that is not a number into index
// -1 or into a wrong face without complaint; check every "f" line first.
void checkObjFaces(const std::string& path, const std::string& text) {
  auto nextLine = [&text](size_t& pos) {
    size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    const std::string_view line(text.data() + pos, end - pos);
    pos = end + 1;
    return line;
  };
  int lineNo = 0;
  size_t pos = 0;
  while (pos < text.size()) {
    const int startLine = ++lineNo;
    std::string_view line = nextLine(pos);
    // Like Simbody, a line ending in '\' continues on the next one.
    std::string joined;
    if (!line.empty() && line.back() == '\\') {
      joined.assign(line);
      while (!joined.empty() && joined.back() == '\\') {
        joined.back() = ' ';
        if (pos < text.size()) {
          joined.append(nextLine(pos));
          ++lineNo;
        }
      }
      line = joined;
    }

    size_t i = 0;
    while (i < line.size() && isSpace(line[i])) ++i;
    if (i + 1 < line.size() && line[i] == 'v' && isSpace(line[i + 1])) {
      checkObjVertex(path, startLine, std::string(line.substr(i + 1)));
      continue;
    }
    if (i + 1 >= line.size() || line[i] != 'f' || !isSpace(line[i + 1])) continue;
    ++i;
    int entries = 0;
    while (true) {
      while (i < line.size() && isSpace(line[i])) ++i;
      if (i >= line.size()) break;
      const size_t start = i;
      while (i < line.size() && !isSpace(line[i])) ++i;
      const std::string_view token = line.substr(start, i - start);
      // v, v/t, v//n or v/t/n with a 1-based (or negative, relative) index.
      size_t k = token[0] == '-' ? 1 : 0;
      bool ok = k < token.size() && std::isdigit(static_cast<unsigned char>(token[k]));
      for (; ok && k < token.size(); ++k) {
        ok = std::isdigit(static_cast<unsigned char>(token[k])) || token[k] == '/' ||
             (token[k] == '-' && token[k - 1] == '/');
      }
      if (!ok) {
        throwError(path, startLine,
                   "face entry " + quoteForMessage(token) +
                       " is not a vertex index (expected v, v/t, v//n or v/t/n).");
      }
      ++entries;
    }
    if (entries < 3) {
      throwError(path, startLine,
                 "a face lists " + std::to_string(entries) + " vertices; it needs at least 3.");
    }
  }
}

// A binary STL is an 80-byte header, a face count and 50 bytes per face.
// Simbody merges vertices through a std::map keyed on coordinates; NaN breaks
// its ordering (undefined behaviour), so reject non-finite values first.
// Returns whether the data is a binary STL.
bool checkBinaryStl(const std::string& path, const std::string& data) {
  if (data.size() < 84) return false;
  uint32_t faces = 0;
  std::memcpy(&faces, data.data() + 80, 4);             // little-endian, as the format is
  if (84 + 50ull * faces != data.size()) return false;  // Simbody will try it as ascii
  for (uint32_t f = 0; f < faces; ++f) {
    const char* record = data.data() + 84 + 50ull * f;
    for (int v = 0; v < 9; ++v) {
      float x = 0;
      std::memcpy(&x, record + 12 + 4 * v, 4);
      if (!std::isfinite(x)) {
        throw Error(path + ": facet " + std::to_string(f + 1) +
                    " has a non-finite vertex coordinate (NaN or infinity).");
      }
    }
  }
  return true;
}

// Simbody accepts an ascii STL that stops after any complete facet, which is
// what a cut file looks like: worth a warning.
void checkAsciiStlEnd(const std::string& path, const std::string& text) {
  const size_t start = text.find_first_not_of(" \t\r\n");
  if (start == std::string::npos || text.compare(start, 5, "solid") != 0) return;
  if (text.find("endsolid") == std::string::npos && text.find("facet") != std::string::npos) {
    log::warn(path + ": the ascii STL has no 'endsolid' line; the file may be truncated.");
  }
}

}  // namespace

std::string describeSimbodyError(const std::string& what) {
  const std::string marker = "Error detected by Simbody method ";
  std::string msg = what;
  const size_t at = what.rfind(marker);
  if (at != std::string::npos) {
    const size_t colon = what.find("): ", at);
    if (colon != std::string::npos) msg = what.substr(colon + 3);
  }
  const size_t cond = msg.find("(Required condition");
  if (cond != std::string::npos) msg.erase(cond);
  msg = shortenQuotes(collapseSpaces(msg));
  return msg.empty() ? "Simbody gave no reason." : msg;
}

SimTK::PolygonalMesh loadVtpWithSimbody(const std::string& path) {
  return callSimbody(path, [&](SimTK::PolygonalMesh& m) { m.loadVtpFile(path); });
}

SimTK::PolygonalMesh loadObjWithSimbody(const std::string& path, const std::string& text) {
  checkObjFaces(path, text);
  return callSimbody(path, [&](SimTK::PolygonalMesh& m) {
    std::istringstream in(text);
    m.loadObjFile(in);
  });
}

SimTK::PolygonalMesh loadStlWithSimbody(const std::string& path, const std::string& text) {
  if (!checkBinaryStl(path, text)) checkAsciiStlEnd(path, text);
  return callSimbody(path, [&](SimTK::PolygonalMesh& m) { m.loadStlFile(path); });
}

}  // namespace kinesim
