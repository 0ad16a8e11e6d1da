// .trc reader and writer. The reader works on one buffer with string_views and
// std::from_chars (no iostreams, no per-field allocation, no locale), so a
// 100,000-frame file of 41 markers reads in about a second. Layout and rules: section 6.1 of the
// OpenSim reference; where OpenSim is silent or lax we check more and say
// exactly what is wrong and where.
#include "core/io/trc.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <limits>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "core/error.h"
#include "core/io/file_util.h"

namespace kinesim {

namespace {

// ---- Text scanning (twin of the helpers in storage.cpp; keep in step) ----

// Yields the lines of a buffer without their line break; a '\r' before the
// '\n' (CRLF files) is dropped. A final line without '\n' is still a line.
class LineReader {
 public:
  explicit LineReader(std::string_view text) : text_(text) {}
  bool next(std::string_view& line) {
    if (pos_ >= text_.size()) return false;
    const size_t end = text_.find('\n', pos_);
    const size_t stop = end == std::string_view::npos ? text_.size() : end;
    line = text_.substr(pos_, stop - pos_);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    pos_ = end == std::string_view::npos ? text_.size() : end + 1;
    ++lineNumber_;
    return true;
  }
  int getLineNumber() const { return lineNumber_; }  // of the last line returned
  std::string_view getRest() const { return text_.substr(pos_); }

 private:
  std::string_view text_;
  size_t pos_ = 0;
  int lineNumber_ = 0;
};

bool isSpace(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f';
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && isSpace(s.front())) s.remove_prefix(1);
  while (!s.empty() && isSpace(s.back())) s.remove_suffix(1);
  return s;
}

bool isBlank(std::string_view s) { return trim(s).empty(); }

// Splits on tabs, keeping empty fields ("a\t\tb" has three fields).
void splitTabs(std::string_view line, std::vector<std::string_view>& out) {
  out.clear();
  size_t start = 0;
  while (true) {
    const size_t tab = line.find('\t', start);
    if (tab == std::string_view::npos) {
      out.push_back(line.substr(start));
      return;
    }
    out.push_back(line.substr(start, tab - start));
    start = tab + 1;
  }
}

// Tab-separated fields with empty ones dropped, as OpenSim reads header lines.
std::vector<std::string_view> getNonEmptyFields(std::string_view line) {
  std::vector<std::string_view> fields;
  splitTabs(line, fields);
  std::vector<std::string_view> out;
  for (std::string_view f : fields)
    if (!trim(f).empty()) out.push_back(trim(f));
  return out;
}

// A field quoted for a message: clipped, with unprintable bytes replaced, so
// garbage input cannot flood or corrupt the message.
std::string quote(std::string_view s) { return quoteForMessage(s); }

// For a number from_chars found out of range: true if it is too large (as
// opposed to too small), judged by its decimal exponent.
bool isOverflow(std::string_view body) {
  const size_t e = body.find_first_of("eE");
  long long exponent = 0;
  if (e != std::string_view::npos) {
    std::string_view digits = body.substr(e + 1);
    if (!digits.empty() && digits[0] == '+') digits.remove_prefix(1);
    const auto res = std::from_chars(digits.data(), digits.data() + digits.size(), exponent);
    if (res.ec != std::errc())  // an exponent beyond long long: its sign decides
      exponent = (!digits.empty() && digits[0] == '-') ? -1000000 : 1000000;
  }
  std::string_view mantissa = body.substr(0, e);
  if (!mantissa.empty() && (mantissa[0] == '-' || mantissa[0] == '+')) mantissa.remove_prefix(1);
  const size_t point = mantissa.find('.');
  const std::string_view integer = mantissa.substr(0, point);
  const size_t firstDigit = integer.find_first_not_of('0');
  if (firstDigit != std::string_view::npos)
    return exponent + static_cast<long long>(integer.size() - firstDigit) > 0;
  const std::string_view fraction =
      point == std::string_view::npos ? std::string_view() : mantissa.substr(point + 1);
  const size_t zeros = fraction.find_first_not_of('0');
  return zeros != std::string_view::npos && exponent - static_cast<long long>(zeros) > 0;
}

enum class Scan { Number, Empty, Invalid, Overflow };

// Decimal numbers as std::from_chars reads them (locale-independent; also
// nan, inf, infinity in any case), plus a leading '+'. Values too small for a
// double become 0; values too large are reported as Overflow.
Scan scanDouble(std::string_view s, double& value) {
  s = trim(s);
  if (s.empty()) return Scan::Empty;
  std::string_view body = s;
  if (body.size() > 1 && body[0] == '+' && body[1] != '-' && body[1] != '+') body.remove_prefix(1);
  const char* first = body.data();
  const char* last = body.data() + body.size();
  const auto res = std::from_chars(first, last, value, std::chars_format::general);
  if (res.ptr != last) return Scan::Invalid;
  if (res.ec == std::errc::invalid_argument) return Scan::Invalid;
  if (res.ec == std::errc::result_out_of_range) {
    if (isOverflow(body)) return Scan::Overflow;
    value = (body[0] == '-') ? -0.0 : 0.0;  // too small for a double
  }
  return Scan::Number;
}

// A whole number >= 0 for a header count (NumFrames, NumMarkers).
bool scanCount(std::string_view s, int& value) {
  s = trim(s);
  if (s.empty()) return false;
  long long v = 0;
  const auto res = std::from_chars(s.data(), s.data() + s.size(), v);
  if (res.ec != std::errc() || res.ptr != s.data() + s.size()) return false;
  if (v < 0 || v > std::numeric_limits<int>::max()) return false;
  value = static_cast<int>(v);
  return true;
}

// ---- Units ----

struct LengthUnit {
  double toMetres;    // multiply a value in these units by this to get metres
  double fromMetres;  // multiply metres by this to get these units
};

// OpenSim's Units accepts mm/MM/millimeters/MILLIMETERS (and the same for cm,
// m). We also accept any case and the British spelling: an unambiguous unit is
// never worth an error. The factors are OpenSim's (0.001, not 1/1000.0).
bool findLengthUnit(std::string_view units, LengthUnit& unit) {
  std::string l;
  for (char c : trim(units)) l += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (l == "mm" || l == "millimeters" || l == "millimetres") {
    unit = {0.001, 1000.0};
  } else if (l == "cm" || l == "centimeters" || l == "centimetres") {
    unit = {0.01, 100.0};
  } else if (l == "m" || l == "meters" || l == "metres") {
    unit = {1.0, 1.0};
  } else {
    return false;
  }
  return true;
}

[[noreturn]] void throwUnknownUnits(const std::string& path, int line, std::string_view units) {
  throwError(path, line,
             "unknown Units " + quote(units) +
                 "; use mm, cm or m (also millimeters, centimeters, meters).");
}

const char* const kHeaderKeys[8] = {"DataRate",           "CameraRate",   "NumFrames",
                                    "NumMarkers",         "Units",        "OrigDataRate",
                                    "OrigDataStartFrame", "OrigNumFrames"};

std::string getHeaderKeyList() {
  std::string s;
  for (const char* k : kHeaderKeys) s += (s.empty() ? "" : " ") + std::string(k);
  return s;
}

// ---- Reading ----

class TrcParser {
 public:
  TrcParser(std::string_view text, const std::string& path) : lines_(text), path_(path) {}

  MarkerData parse() {
    MarkerData out;
    out.sourcePath = path_;
    readHeader(out);
    readNames(out);
    readComponentLabels();
    readRows(out);
    return out;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throwError(path_, lines_.getLineNumber(), what);
  }

  // Reads the next line, or reports a file that ends before `expected`.
  std::string_view nextHeaderLine(const char* expected) {
    std::string_view line;
    if (!lines_.next(line))
      throwError(path_, lines_.getLineNumber(),
                 std::string("the file ends here but the header is not complete: expected ") +
                     expected + " on the next line. The file may be truncated.");
    return line;
  }

  void readHeader(MarkerData& out) {
    std::string_view line = nextHeaderLine("the PathFileType line");
    const std::string_view t = trim(line);
    const std::string_view first = t.substr(0, t.find_first_of(" \t"));
    if (first != "PathFileType")
      fail("the first line must start with PathFileType (found " + quote(first) +
           "); is this a .trc marker file?");
    // Kept from PathFileType on: leading blanks (form feeds included) would
    // make a written copy fail readTrc's check of the first bytes.
    out.headerLine = std::string(line.substr(line.find("PathFileType")));

    line = nextHeaderLine("the header keys (DataRate CameraRate ...)");
    const auto keys = getNonEmptyFields(line);
    if (keys.size() != 8)
      fail("expected the 8 header keys " + getHeaderKeyList() + ", found " +
           std::to_string(keys.size()) + " fields; the second line must hold exactly these keys.");
    for (size_t i = 0; i < 8; ++i)
      if (keys[i] != kHeaderKeys[i])
        fail("header key " + std::to_string(i + 1) + " is " + quote(keys[i]) + ", expected '" +
             kHeaderKeys[i] + "'; the keys must be " + getHeaderKeyList() + " in this order.");

    line = nextHeaderLine("the values of the header keys");
    const auto values = getNonEmptyFields(line);
    if (values.size() != 8)
      fail("found " + std::to_string(values.size()) +
           " values for the 8 header keys of line 2; give one value per key.");
    for (size_t i = 0; i < 8; ++i) out.metadata[kHeaderKeys[i]] = std::string(values[i]);
    headerValuesLine_ = lines_.getLineNumber();
    if (!scanCount(values[2], numFrames_))
      fail("NumFrames " + quote(values[2]) + " is not a whole number >= 0.");
    if (!scanCount(values[3], numMarkers_))
      fail("NumMarkers " + quote(values[3]) + " is not a whole number >= 0.");
    LengthUnit unit{};
    if (!findLengthUnit(values[4], unit))
      throwUnknownUnits(path_, lines_.getLineNumber(), values[4]);
    out.fileUnits = std::string(values[4]);
    out.unitsToMetres = unit.toMetres;
  }

  void readNames(MarkerData& out) {
    const std::string_view line = nextHeaderLine("the marker-name line (Frame# Time ...)");
    const auto names = getNonEmptyFields(line);
    if (names.size() < 2 || names[0] != "Frame#" || names[1] != "Time")
      fail("the marker-name line must start with Frame# and Time (found " +
           (names.empty() ? std::string("nothing") : quote(names[0])) + ").");
    const int found = static_cast<int>(names.size()) - 2;
    if (found != numMarkers_)
      fail("the marker-name line has " + std::to_string(found) +
           " marker names but NumMarkers (line " + std::to_string(headerValuesLine_) + ") is " +
           std::to_string(numMarkers_) + "; make NumMarkers match the marker names.");
    std::unordered_map<std::string_view, int> seen;
    for (int i = 0; i < found; ++i) {
      const std::string_view name = names[static_cast<size_t>(i) + 2];
      const auto [it, inserted] = seen.emplace(name, i);
      if (!inserted)
        fail("marker " + quote(name) + " appears twice (markers " + std::to_string(it->second + 1) +
             " and " + std::to_string(i + 1) + "); marker names must be unique.");
      out.markerNames.emplace_back(name);
    }
  }

  void readComponentLabels() {
    const std::string_view line = nextHeaderLine("the component labels (X1 Y1 Z1 ...)");
    const auto labels = getNonEmptyFields(line);
    const size_t expected = 3 * static_cast<size_t>(numMarkers_);
    if (labels.size() != expected)
      fail("found " + std::to_string(labels.size()) + " component labels, expected " +
           std::to_string(expected) + " (X1 Y1 Z1 to X" + std::to_string(numMarkers_) + " Y" +
           std::to_string(numMarkers_) + " Z" + std::to_string(numMarkers_) +
           ", three per marker).");
    const char axes[3] = {'X', 'Y', 'Z'};
    for (size_t i = 0; i < expected; ++i) {
      const std::string want = axes[i % 3] + std::to_string(i / 3 + 1);
      if (labels[i] != want)
        fail("component label " + std::to_string(i + 1) + " is " + quote(labels[i]) +
             ", expected '" + want + "'; labels must be X1 Y1 Z1 X2 ... in order.");
    }
  }

  void readRows(MarkerData& out) {
    const size_t numMarkers = static_cast<size_t>(numMarkers_);
    const size_t expected = 3 * numMarkers + 2;
    // Reserve by NumFrames, but never more than there are lines left: a
    // garbage header must not make us allocate gigabytes.
    const std::string_view rest = lines_.getRest();
    const size_t linesLeft = static_cast<size_t>(std::count(rest.begin(), rest.end(), '\n')) + 1;
    const size_t reserve = std::min(static_cast<size_t>(numFrames_), linesLeft);
    out.times.reserve(reserve);
    out.frameNumbers.reserve(reserve);
    out.positions.reserve(reserve);

    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double scale = out.unitsToMetres;
    std::vector<std::string_view> fields;
    std::string_view line;
    int previousLine = 0;
    std::string previousTime;
    while (lines_.next(line)) {
      // Blank lines before the data are normal (line 6); blank lines within
      // or after the data are skipped too, and NumFrames is checked below.
      if (isBlank(line)) continue;
      splitTabs(line, fields);
      // As OpenSim's tokenizer: a tab at the very end of a line adds no field.
      if (line.back() == '\t') fields.pop_back();
      // Extra empty fields after the last marker are harmless.
      while (fields.size() > expected && isBlank(fields.back())) fields.pop_back();
      // A last marker missing as empty fields loses one of them to the rule
      // above ("...\t\t\t" gives two empty fields); OpenSim rejects such a
      // row, we read the marker as missing.
      if (numMarkers > 0 && fields.size() + 1 == expected && isBlank(fields[expected - 3]) &&
          isBlank(fields[expected - 2]))
        fields.emplace_back();
      if (fields.size() != expected)
        fail("this row has " + std::to_string(fields.size()) + " fields but " +
             std::to_string(expected) + " were expected (Frame#, Time and X Y Z for each of the " +
             std::to_string(numMarkers) +
             " markers); check that the row is complete (the file may be truncated).");

      // Frame#: informational only (OpenSim ignores it); -1 if not a whole number.
      int frame = -1;
      if (!scanCount(fields[0], frame)) frame = -1;

      double time = 0;
      const Scan ts = scanDouble(fields[1], time);
      if (ts != Scan::Number || !std::isfinite(time))
        fail("the time " + quote(fields[1]) +
             " is not a number; column 2 must hold the time in seconds.");
      if (!out.times.empty() && !(time > out.times.back()))
        fail("the time " + quote(fields[1]) + " is not after the time of the previous row (line " +
             std::to_string(previousLine) + ", '" + previousTime +
             "'); times must increase from row to row.");

      std::vector<Vec3d> frameData(numMarkers);
      for (size_t m = 0; m < numMarkers; ++m) {
        Vec3d p{};
        bool missing = false;
        for (size_t k = 0; k < 3; ++k) {
          const std::string_view f = fields[2 + 3 * m + k];
          const Scan s = scanDouble(f, p[k]);
          if (s == Scan::Empty || (s == Scan::Number && std::isnan(p[k]))) {
            missing = true;  // any empty or NaN field: the whole marker is missing
          } else if (s == Scan::Invalid) {
            fail("the value " + quote(f) + " of marker '" + out.markerNames[m] + "' (" + "XYZ"[k] +
                 ") is not a number; write a number, or leave the field empty (or NaN) "
                 "for a missing marker.");
          } else if (s == Scan::Overflow || std::isinf(p[k])) {
            fail(
                "the value " + quote(f) + " of marker '" + out.markerNames[m] + "' (" + "XYZ"[k] +
                ") is infinite or too large; leave the field empty (or NaN) for a missing marker.");
          }
        }
        if (missing) {
          frameData[m] = {nan, nan, nan};
        } else {
          frameData[m] = {p[0] * scale, p[1] * scale, p[2] * scale};
        }
      }
      out.frameNumbers.push_back(frame);
      out.times.push_back(time);
      out.positions.push_back(std::move(frameData));
      previousLine = lines_.getLineNumber();
      previousTime = std::string(trim(fields[1]));
    }

    const int rows = out.getNumFrames();
    if (rows != numFrames_)
      throwError(path_, headerValuesLine_,
                 "NumFrames in the header is " + std::to_string(numFrames_) + " but the file has " +
                     std::to_string(rows) + " data rows; fix NumFrames in the header (line " +
                     std::to_string(headerValuesLine_) +
                     "), or check whether the file is truncated.");
  }

  LineReader lines_;
  const std::string& path_;
  int numFrames_ = 0;
  int numMarkers_ = 0;
  int headerValuesLine_ = 3;
};

// ---- Writing ----

void appendNumber(std::string& out, double v) {
  // OpenSim writes with 16 significant digits (setprecision(16), i.e. "%.16g");
  // to_chars gives the same text without depending on the C locale.
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof(buf), v, std::chars_format::general, 16);
  out.append(buf, res.ptr);
}

bool hasLineBreakOrTab(const std::string& s) {
  return s.find_first_of("\t\r\n") != std::string::npos;
}

}  // namespace

int MarkerData::findMarker(const std::string& name) const {
  for (size_t i = 0; i < markerNames.size(); ++i)
    if (markerNames[i] == name) return static_cast<int>(i);
  return -1;
}

double MarkerData::getDataRate() const {
  const auto it = metadata.find("DataRate");
  double v = std::numeric_limits<double>::quiet_NaN();
  if (it == metadata.end() || scanDouble(it->second, v) != Scan::Number)
    return std::numeric_limits<double>::quiet_NaN();
  return v;
}

double getLengthUnitScale(const std::string& units, const std::string& pathForMessages) {
  LengthUnit unit{};
  if (!findLengthUnit(units, unit)) throwUnknownUnits(pathForMessages, 0, units);
  return unit.toMetres;
}

MarkerData parseTrc(const std::string& text, const std::string& pathForMessages) {
  std::string_view view(text);
  // A UTF-8 byte-order mark (some Windows editors add one) is not content.
  if (view.substr(0, 3) == "\xEF\xBB\xBF") view.remove_prefix(3);
  if (isBlank(view))
    throwError(pathForMessages, 0,
               "the file is empty; expected a .trc marker file starting with a PathFileType line.");
  checkNoZeroByte(view, pathForMessages, "a .trc marker file");
  return TrcParser(view, pathForMessages).parse();
}

MarkerData readTrc(const std::string& path) {
  // The first line is checked before the file is read: a wrong file of any
  // size is refused at once.
  FileExpectation expect;
  expect.kind = "a .trc marker file";
  expect.startsWith = "PathFileType";
  return parseTrc(readTextFile(path, expect), path);
}

void writeTrc(const std::string& path, const MarkerData& data, const std::string& units) {
  LengthUnit unit{};
  if (!findLengthUnit(units, unit)) throwUnknownUnits(path, 0, units);
  const size_t numMarkers = data.markerNames.size();
  const size_t numFrames = data.times.size();
  const std::string what = path + ": cannot write the marker data: ";
  if (data.positions.size() != numFrames)
    throw Error(what + std::to_string(data.positions.size()) + " frames of positions for " +
                std::to_string(numFrames) + " times.");
  for (size_t f = 0; f < numFrames; ++f)
    if (data.positions[f].size() != numMarkers)
      throw Error(what + "frame " + std::to_string(f + 1) + " has " +
                  std::to_string(data.positions[f].size()) + " positions for " +
                  std::to_string(numMarkers) + " markers.");
  for (const std::string& name : data.markerNames)
    if (name.empty() || hasLineBreakOrTab(name) || name.find(' ') != std::string::npos)
      throw Error(what + "marker name " + quote(name) +
                  " is empty or contains a space, tab or line break.");
  if (data.headerLine.find_first_of("\r\n") != std::string::npos)
    throw Error(what + "the header line contains a line break.");

  // The 8 header values: kept from the data where given, else OpenSim's
  // defaults (CameraRate and OrigDataRate = DataRate, OrigDataStartFrame 0,
  // OrigNumFrames = NumFrames). NumFrames, NumMarkers and Units are ours.
  auto get = [&](const char* key, const std::string& fallback) {
    const auto it = data.metadata.find(key);
    return it == data.metadata.end() || it->second.empty() ? fallback : it->second;
  };
  std::string dataRate = get("DataRate", "");
  if (dataRate.empty()) {
    if (numFrames < 2 || !(data.times.back() > data.times.front()))
      throw Error(what +
                  "no DataRate in the metadata and fewer than two frames to derive it from; "
                  "set metadata \"DataRate\".");
    dataRate.clear();
    appendNumber(dataRate,
                 static_cast<double>(numFrames - 1) / (data.times.back() - data.times.front()));
  }
  const std::string values[8] = {dataRate,
                                 get("CameraRate", dataRate),
                                 std::to_string(numFrames),
                                 std::to_string(numMarkers),
                                 units,
                                 get("OrigDataRate", dataRate),
                                 get("OrigDataStartFrame", "0"),
                                 get("OrigNumFrames", std::to_string(numFrames))};
  for (const std::string& v : values)
    if (hasLineBreakOrTab(v)) throw Error(what + "header value " + quote(v) + " contains a tab.");

  std::string out;
  out.reserve(256 + numMarkers * 32 + numFrames * (24 + numMarkers * 3 * 20));
  if (data.headerLine.empty()) {
    const size_t slash = path.find_last_of('/');
    out += "PathFileType\t4\t(X/Y/Z)\t" + path.substr(slash == std::string::npos ? 0 : slash + 1);
  } else {
    out += data.headerLine;
  }
  out += '\n';
  for (size_t i = 0; i < 8; ++i) out += std::string(i ? "\t" : "") + kHeaderKeys[i];
  out += '\n';
  for (size_t i = 0; i < 8; ++i) out += (i ? "\t" : "") + values[i];
  out += "\nFrame#\tTime\t";
  for (const std::string& name : data.markerNames) out += name + "\t\t\t";
  out += "\n\t\t";
  for (size_t m = 1; m <= numMarkers; ++m)
    for (const char* axis : {"X", "Y", "Z"}) out += axis + std::to_string(m) + "\t";
  out += "\n\n";
  // Rows as OpenSim writes them: every value followed by a tab. A missing
  // marker is written as three empty fields (the usual .trc convention),
  // which OpenSim reads back as missing too, even at the end of a row.
  for (size_t f = 0; f < numFrames; ++f) {
    if (!std::isfinite(data.times[f]))
      throw Error(what + "frame " + std::to_string(f + 1) + " has a time that is not finite.");
    out += std::to_string(f + 1);
    out += '\t';
    appendNumber(out, data.times[f]);
    out += '\t';
    for (const Vec3d& p : data.positions[f]) {
      const bool missing = std::isnan(p[0]) || std::isnan(p[1]) || std::isnan(p[2]);
      for (double v : p) {
        if (!missing) appendNumber(out, v * unit.fromMetres);
        out += '\t';
      }
    }
    out += '\n';
  }
  writeFileAtomically(path, out);
}

}  // namespace kinesim
