// .sto/.mot reader and writer. The reader scans one buffer with string_views
// and std::from_chars (locale-independent, no iostreams); the writer formats
// with std::to_chars, which gives printf's "%16.8lf" text without depending on
// the C locale (a GUI may set a locale whose decimal point is a comma).
// Rules: section 6.2 of the OpenSim reference. Where OpenSim is lax (it reads
// nRows rows of whitespace-separated numbers and ignores what does not fit) we
// check each row and say what is wrong, where.
#include "core/io/storage.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <limits>
#include <string_view>
#include <vector>

#include "core/error.h"
#include "core/io/file_util.h"
#include "core/log.h"

namespace kinesim {

namespace {

// ---- Text scanning (twin of the helpers in trc.cpp; keep in step) ----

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

// The next whitespace-separated token of `s` from `pos`; empty at the end.
std::string_view nextToken(std::string_view s, size_t& pos) {
  while (pos < s.size() && isSpace(s[pos])) ++pos;
  const size_t start = pos;
  while (pos < s.size() && !isSpace(s[pos])) ++pos;
  return s.substr(start, pos - start);
}

std::string_view getFirstToken(std::string_view s) {
  size_t pos = 0;
  return nextToken(s, pos);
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
// nan, -nan, inf, infinity in any case), plus a leading '+'. Values too small
// for a double become 0; values too large are reported as Overflow.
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

// A whole number >= 0 (nRows, nColumns, version).
bool scanCount(std::string_view s, long long& value) {
  s = trim(s);
  if (s.empty()) return false;
  const auto res = std::from_chars(s.data(), s.data() + s.size(), value);
  return res.ec == std::errc() && res.ptr == s.data() + s.size() && value >= 0 &&
         value <= std::numeric_limits<int>::max();
}

std::string toLower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// Header keys that may also be written "key value" (SIMM style) rather than
// "key=value"; any other line without '=' is the name or description text.
bool isKnownHeaderKey(std::string_view key) {
  static const char* const kKeys[] = {"version",
                                      "nRows",
                                      "nr",
                                      "datarows",
                                      "nColumns",
                                      "nc",
                                      "datacolumns",
                                      "inDegrees",
                                      "name",
                                      "range",
                                      "Range",
                                      "otherdata",
                                      "units",
                                      "wrap",
                                      "Wrap",
                                      "WRAP",
                                      "event",
                                      "enforce_loops",
                                      "enforce_constraints",
                                      "calc_derivatives",
                                      "DataType"};
  for (const char* k : kKeys)
    if (key == k) return true;
  return false;
}

bool isYes(std::string_view v) {
  const std::string l = toLower(trim(v));
  return l == "yes" || l == "y";
}

const char* const kSimmBanner = "# SIMM Motion File Header:";

// ---- Reading ----

// True if a first line is a header line (a key, the SIMM banner or endheader)
// rather than the table's name: the reader's rule for the first line, which
// the writer also uses to refuse names that would not read back as names.
bool readsAsHeaderLine(std::string_view raw) {
  const std::string_view line = trim(raw);
  if (line.empty()) return false;
  const std::string_view key = line.substr(0, line.find_first_of(" \t="));
  if (key == "endheader" || line == kSimmBanner || isKnownHeaderKey(key)) return true;
  const size_t eq = line.find('=');
  return eq != std::string_view::npos && isKnownHeaderKey(trim(line.substr(0, eq)));
}

class StorageParser {
 public:
  StorageParser(std::string_view text, const std::string& path) : lines_(text), path_(path) {}

  Table parse() {
    readHeader();
    readLabels();
    readRows();
    return std::move(table_);
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throwError(path_, lines_.getLineNumber(), what);
  }
  [[noreturn]] void failAt(int line, const std::string& what) const {
    throwError(path_, line, what);
  }

  // True if every token of the line is a number: a data row, not header text.
  static bool looksLikeData(std::string_view line) {
    size_t pos = 0;
    int count = 0;
    for (std::string_view tok = nextToken(line, pos); !tok.empty(); tok = nextToken(line, pos)) {
      double v = 0;
      if (scanDouble(tok, v) == Scan::Invalid) return false;
      ++count;
    }
    return count > 0;
  }

  void readCount(std::string_view key, std::string_view value, long long& out, int& outLine) {
    if (!scanCount(value, out))
      fail(std::string(key) + " " + quote(value) + " is not a whole number >= 0.");
    outLine = lines_.getLineNumber();
  }

  // A header key with its value ("nRows=28", "datarows 28", ...).
  void handleKey(std::string_view key, std::string_view value) {
    if (key == "name") {
      table_.setName(std::string(value));
      haveName_ = true;
      return;
    }
    table_.setMetadata(std::string(key), std::string(value));
    if (key == "version") {
      long long v = 0;
      if (!scanCount(value, v)) fail("version " + quote(value) + " is not a whole number.");
      version_ = static_cast<int>(v);
    } else if (key == "nRows" || key == "nr" || key == "datarows") {
      readCount(key, value, nRows_, nRowsLine_);
    } else if (key == "nColumns" || key == "nc" || key == "datacolumns") {
      readCount(key, value, nColumns_, nColumnsLine_);
    } else if (key == "inDegrees") {
      inDegrees_ = isYes(value);
    } else if (key == "DataType") {
      dataType_ = std::string(value);
      dataTypeLine_ = lines_.getLineNumber();
    } else if (key == "range" || key == "Range") {
      size_t pos = 0;
      const std::string_view a = nextToken(value, pos);
      const std::string_view b = nextToken(value, pos);
      haveRange_ = scanDouble(a, rangeStart_) == Scan::Number &&
                   scanDouble(b, rangeEnd_) == Scan::Number && std::isfinite(rangeStart_) &&
                   std::isfinite(rangeEnd_);
    }
  }

  // Everything up to endheader: name line, key=value metadata, SIMM keys and
  // free description lines (kept verbatim so they are written back).
  void readHeader() {
    std::string_view raw;
    bool firstLine = true;
    std::vector<std::string> description;
    while (true) {
      if (!lines_.next(raw)) {
        std::string hint = "The file may be truncated.";
        if (suspectLine_ > 0)
          hint = "Line " + std::to_string(suspectLine_) + " looks like " + suspect_ +
                 ": add 'endheader' before it.";
        fail(
            "the file ends without an 'endheader' line; the header of a .sto/.mot file must end "
            "with a line 'endheader' before the column labels. " +
            hint);
      }
      const std::string_view line = trim(raw);
      if (line.empty()) {
        // Blank lines are part of the description (OpenSim's Kinematics
        // files start theirs with one), but not before the name line.
        if (!firstLine) description.emplace_back();
        continue;
      }
      const std::string_view key = line.substr(0, line.find_first_of(" \t="));
      if (key == "endheader") break;
      const bool wasFirst = firstLine;
      firstLine = false;

      const size_t eq = line.find('=');
      if (eq != std::string_view::npos) {
        const std::string_view k = trim(line.substr(0, eq));
        const std::string_view v = trim(line.substr(eq + 1));
        // The first line is the table's name even when it holds an '='
        // (the writer puts any name there), unless it is a header line.
        const bool isName = wasFirst && !haveName_ && !readsAsHeaderLine(line);
        if (!isName && !k.empty() && k.find_first_of(" \t") == std::string_view::npos) {
          handleKey(k, v);
          continue;
        }
      }
      if (isKnownHeaderKey(key)) {
        handleKey(key, trim(line.substr(key.size())));
        continue;
      }
      if (line == kSimmBanner) {
        // The SIMM block that Storage writes starts with a blank line and
        // this banner; neither is description.
        if (!description.empty() && description.back().empty()) description.pop_back();
        continue;
      }
      // Remember where the labels or data seem to start, for the message if
      // endheader never comes.
      if (suspectLine_ == 0 && (looksLikeData(line) || (key == "time" && line.size() > 4))) {
        suspectLine_ = lines_.getLineNumber();
        suspect_ = key == "time" ? "the column labels" : "a data row";
      }
      if (line == "Angles are in degrees.") angleLine_ = 1;
      if (line == "Angles are in radians.") angleLine_ = -1;
      if (wasFirst && !haveName_) {
        table_.setName(std::string(line));
        haveName_ = true;
        continue;
      }
      description.emplace_back(raw);
    }
    endheaderLine_ = lines_.getLineNumber();
    table_.setDescription(std::move(description));
    isTableFormat_ = version_ >= 2;

    if (isTableFormat_) {
      if (!dataType_.empty() && dataType_ != "double")
        failAt(dataTypeLine_, "DataType=" + dataType_ +
                                  " is not supported: only tables of plain numbers "
                                  "(DataType=double) can be read. Export the table with one "
                                  "column per component.");
      inDegrees_ = isYes(table_.getMetadata("inDegrees", "no"));
    } else {
      if (nRows_ < 0)
        fail(
            "the header has no nRows line (nRows=, nr= or datarows); a version-1 .sto/.mot file "
            "must give the number of rows. Add nRows=<rows> to the header.");
      if (nColumns_ < 0)
        fail(
            "the header has no nColumns line (nColumns=, nc= or datacolumns); a version-1 "
            ".sto/.mot file must give the number of columns, time included. Add "
            "nColumns=<columns> to the header.");
      if (version_ < 1 && angleLine_ != 0) inDegrees_ = angleLine_ > 0;
      // As OpenSim: a SIMM .mot without a version line is in degrees,
      // whatever its header says.
      if (version_ < 1 && endsWith(toLower(path_), ".mot")) inDegrees_ = true;
    }
    table_.setInDegrees(inDegrees_);
  }

  // Splits a label line: on tabs in the table format (its labels may hold
  // spaces) unless the line has none; on spaces and tabs in legacy files, as
  // OpenSim does.
  std::vector<std::string> splitLabels(std::string_view line) const {
    std::vector<std::string> out;
    if (isTableFormat_ && line.find('\t') != std::string_view::npos) {
      size_t start = 0;
      while (start <= line.size()) {
        size_t tab = line.find('\t', start);
        if (tab == std::string_view::npos) tab = line.size();
        const std::string_view f = trim(line.substr(start, tab - start));
        if (!f.empty()) out.emplace_back(f);
        start = tab + 1;
      }
    } else {
      size_t pos = 0;
      for (std::string_view t = nextToken(line, pos); !t.empty(); t = nextToken(line, pos))
        out.emplace_back(t);
    }
    return out;
  }

  // The next non-blank line, or false at the end of the file.
  bool nextNonBlank(std::string_view& line) {
    while (lines_.next(line))
      if (!isBlank(line)) return true;
    return false;
  }

  void readLabels() {
    std::string_view line;
    if (!nextNonBlank(line))
      fail("the file ends after 'endheader' (line " + std::to_string(endheaderLine_) +
           ") without column labels; the line after endheader must hold the column labels, "
           "starting with time. The file may be truncated.");
    std::vector<std::string> labels = splitLabels(line);
    labelLine_ = lines_.getLineNumber();

    // OpenSim 4.6's CMC writes a placeholder header (nRows=0, nColumns=1, a
    // lone "time" label line) and later the real labels and rows under it.
    // A second label line right after the first is that damage: use the
    // last label line and read all rows, ignoring nRows and nColumns.
    while (true) {
      LineReader saved = lines_;
      std::string_view next;
      if (!nextNonBlank(next) || toLower(getFirstToken(next)) != "time") {
        lines_ = saved;
        break;
      }
      log::warn(path_ + ":" + std::to_string(lines_.getLineNumber()) +
                ": a second column-label line follows the one of line " +
                std::to_string(labelLine_) +
                " (a damaged header, as OpenSim's CMC writes); using this one and reading all "
                "rows after it, whatever nRows and nColumns say.");
      labels = splitLabels(next);
      labelLine_ = lines_.getLineNumber();
      ignoreCounts_ = true;
    }
    if (isTableFormat_) ignoreCounts_ = true;  // STOFileAdapter reads to the end

    if (!ignoreCounts_ && static_cast<long long>(labels.size()) != nColumns_)
      fail("the header says nColumns=" + std::to_string(nColumns_) + " (line " +
           std::to_string(nColumnsLine_) + ") but this label line has " +
           std::to_string(labels.size()) +
           " labels; make nColumns match the labels (it counts the time column).");

    // The time column.
    hasTime_ = !labels.empty() && toLower(labels[0]) == "time";
    if (!hasTime_) {
      for (size_t i = 1; i < labels.size(); ++i)
        if (toLower(labels[i]) == "time")
          fail("'time' is column " + std::to_string(i + 1) +
               " of the label line; it must be the first column.");
      // A SIMM motion without a time column: times from its range line
      // (OpenSim does this too, but starts its times at 0 rather than at the
      // start of the range).
      if (isTableFormat_ || !haveRange_)
        fail("the column labels must start with 'time' (found " +
             (labels.empty() ? std::string("nothing") : quote(labels[0])) +
             "); the first column of a .sto/.mot file is the time.");
    }
    if (hasTime_) labels.erase(labels.begin());
    table_.setLabels(std::move(labels));
  }

  void readRows() {
    const size_t numColumns = static_cast<size_t>(table_.getNumColumns());
    const size_t numValues = numColumns + (hasTime_ ? 1 : 0);
    // Reserve by nRows, but never more than there are lines left: a garbage
    // header must not make us allocate gigabytes.
    const std::string_view rest = lines_.getRest();
    const long long linesLeft =
        static_cast<long long>(std::count(rest.begin(), rest.end(), '\n')) + 1;
    table_.reserveRows(static_cast<int>(std::min(ignoreCounts_ ? linesLeft : nRows_, linesLeft)));

    std::vector<double> values(numValues);
    std::string_view line;
    long long rows = 0;
    while (lines_.next(line)) {
      if (isBlank(line)) continue;
      if (!ignoreCounts_ && rows == nRows_)
        fail("a data row after the " + std::to_string(nRows_) + " rows that nRows (line " +
             std::to_string(nRowsLine_) + ") announces; fix nRows, or remove the extra lines.");
      size_t pos = 0;
      size_t count = 0;
      for (std::string_view tok = nextToken(line, pos); !tok.empty();
           tok = nextToken(line, pos), ++count) {
        if (count >= numValues) continue;  // counted, reported below
        const Scan s = scanDouble(tok, values[count]);
        if (s == Scan::Number) continue;
        const std::string column = hasTime_ && count == 0
                                       ? std::string("time")
                                       : table_.getLabels()[count - (hasTime_ ? 1 : 0)];
        fail("the value " + quote(tok) + " in column '" + column + "' is " +
             (s == Scan::Overflow ? "too large for a double." : "not a number."));
      }
      if (count != numValues)
        fail("this row has " + std::to_string(count) + " values but " + std::to_string(numValues) +
             " were expected (" + (hasTime_ ? "time and " : "") + std::to_string(numColumns) +
             " columns, as in the label line " + std::to_string(labelLine_) + ").");
      const double time = hasTime_ ? values[0] : 0.0;
      if (!std::isfinite(time)) fail("the time " + quote(getFirstToken(line)) + " is not finite.");
      table_.appendRow(time, values.data() + (hasTime_ ? 1 : 0));
      ++rows;
    }
    if (!ignoreCounts_ && rows < nRows_)
      fail("the file ends after " + std::to_string(rows) + " data rows but nRows (line " +
           std::to_string(nRowsLine_) + ") says " + std::to_string(nRows_) +
           "; the file may be truncated, or fix nRows.");
    if (!hasTime_) {
      // SIMM motion without a time column: spread the rows over the range.
      const int n = table_.getNumRows();
      for (int r = 0; r < n; ++r)
        table_.setTime(r,
                       n < 2 ? rangeStart_ : rangeStart_ + (rangeEnd_ - rangeStart_) * r / (n - 1));
    }
  }

  LineReader lines_;
  const std::string& path_;
  Table table_;
  bool haveName_ = false;
  int version_ = 0;
  bool isTableFormat_ = false;
  long long nRows_ = -1;
  long long nColumns_ = -1;
  int nRowsLine_ = 0;
  int nColumnsLine_ = 0;
  bool inDegrees_ = false;
  int angleLine_ = 0;  // +1 "Angles are in degrees.", -1 "... radians."
  std::string dataType_;
  int dataTypeLine_ = 0;
  bool haveRange_ = false;
  double rangeStart_ = 0;
  double rangeEnd_ = 0;
  int endheaderLine_ = 0;
  int suspectLine_ = 0;  // first header line that looks like labels or data
  const char* suspect_ = "";
  int labelLine_ = 0;
  bool ignoreCounts_ = false;
  bool hasTime_ = true;
};

// ---- Writing ----

// printf("%*.*lf", width, precision, v) without the C locale.
void appendFixed(std::string& out, double v, int width, int precision) {
  char buf[512];
  const auto res = std::to_chars(buf, buf + sizeof(buf), v, std::chars_format::fixed, precision);
  const int len = static_cast<int>(res.ptr - buf);
  if (len < width) out.append(static_cast<size_t>(width - len), ' ');
  out.append(buf, res.ptr);
}

// Labels are read back split at any blank (isSpace: vertical tabs and form
// feeds too), so a label may hold none; other text may hold all but line breaks.
void checkText(const std::string& what, const std::string& text, bool allowSpaces) {
  if (text.find_first_of(allowSpaces ? "\r\n" : " \t\r\n\v\f") != std::string::npos)
    throw Error("cannot write the storage file: " + what + " " + quote(text) + " contains " +
                (allowSpaces ? "a line break." : "a space, tab or line break."));
}

// The name with its first '=' and blanks made '_', which reads back as a name.
std::string sanitizedNameHint(const std::string& name) {
  std::string out(trim(name));
  for (char& c : out)
    if (c == '=' || c == ' ' || c == '\t') c = '_';
  return "table_" + out;
}

}  // namespace

Table parseStorage(const std::string& text, const std::string& pathForMessages) {
  std::string_view view(text);
  if (view.substr(0, 3) == "\xEF\xBB\xBF") view.remove_prefix(3);  // UTF-8 byte-order mark
  if (isBlank(view))
    throwError(pathForMessages, 0,
               "the file is empty; expected a .sto/.mot storage file (name, header, endheader, "
               "labels, rows).");
  checkNoZeroByte(view, pathForMessages, "a .sto/.mot storage file");
  return StorageParser(view, pathForMessages).parse();
}

Table readStorage(const std::string& path) {
  // Checked before the whole file is read: text, with its header ending in
  // the first MiB (a wrong file of any size is refused at once).
  FileExpectation expect;
  expect.kind = "a .sto/.mot storage file";
  expect.withinFirstMiB = "endheader";
  return parseStorage(readTextFile(path, expect), path);
}

std::string formatStorage(const Table& table, const StorageWriteOptions& options) {
  const int p = options.precision;
  if (p < 0 || p > 100)
    throw Error("cannot write the storage file: precision " + std::to_string(p) +
                " is outside 0..100.");
  checkText("the name", table.getName(), true);
  // The name is the first line, and a first line that is a header key is read
  // as that key (files without a name line exist): such a name would not come
  // back, so it is refused rather than silently lost.
  if (readsAsHeaderLine(table.getName()))
    throw Error("cannot write the storage file: the name " + quote(table.getName()) +
                " would be read back as a header line, not as the name; rename the table "
                "(for example to \"" +
                sanitizedNameHint(table.getName()) + "\").");
  for (const std::string& label : table.getLabels()) {
    if (label.empty()) throw Error("cannot write the storage file: a column label is empty.");
    checkText("the column label", label, false);
  }
  for (const std::string& line : table.getDescription()) {
    checkText("the description line", line, true);
    // Such a line would end the header early when the file is read back.
    const std::string_view t = trim(line);
    if (t.substr(0, t.find_first_of(" \t=")) == "endheader")
      throw Error("cannot write the storage file: the description line " + quote(line) +
                  " would end the header.");
  }

  const int rows = table.getNumRows();
  const int columns = table.getNumColumns();
  const int width = 8 + p;
  std::string out;
  out.reserve(512 + static_cast<size_t>(rows) * static_cast<size_t>(columns + 1) *
                        static_cast<size_t>(width + 1));
  // The header, as Storage::writeHeader.
  out += table.getName() + "\n";
  out += "version=1\n";
  out += "nRows=" + std::to_string(rows) + "\n";
  out += "nColumns=" + std::to_string(columns + 1) + "\n";
  out += std::string("inDegrees=") + (table.isInDegrees() ? "yes" : "no") + "\n";
  if (options.simmHeader) {
    // As Storage::writeSIMMHeader; its range is "%lf %lf".
    out += "\n" + std::string(kSimmBanner) + "\n";
    out += "name " + table.getName() + "\n";
    out += "datacolumns " + std::to_string(columns + 1) + "\n";
    out += "datarows " + std::to_string(rows) + "\n";
    out += "otherdata 1\n";
    out += "range ";
    appendFixed(out, rows ? table.getTime(0) : 0.0, 0, 6);
    out += ' ';
    appendFixed(out, rows ? table.getTime(rows - 1) : 0.0, 0, 6);
    out += '\n';
  }
  for (const std::string& line : table.getDescription()) out += line + "\n";
  out += "endheader\n";
  out += "time";
  for (const std::string& label : table.getLabels()) out += "\t" + label;
  out += '\n';
  // Rows, as StateVector::print: "%16.8lf" for the time, "\t%16.8lf" after.
  for (int r = 0; r < rows; ++r) {
    appendFixed(out, table.getTime(r), width, p);
    const double* row = table.getRow(r);
    for (int c = 0; c < columns; ++c) {
      out += '\t';
      appendFixed(out, row[c], width, p);
    }
    out += '\n';
  }
  return out;
}

void writeStorage(const std::string& path, const Table& table, const StorageWriteOptions& options) {
  std::string text;
  try {
    text = formatStorage(table, options);
  } catch (const Error& e) {
    throw Error(path + ": " + e.what());
  }
  writeFileAtomically(path, text);
}

}  // namespace kinesim
