#include "core/io/xml.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <limits>
#include <sstream>

#include "core/error.h"
#include "core/io/file_util.h"

namespace kinesim::xml {

namespace {

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string trim(const std::string& s) {
  const char* ws = " \t\r\n";
  const size_t b = s.find_first_not_of(ws);
  if (b == std::string::npos) return "";
  const size_t e = s.find_last_not_of(ws);
  return s.substr(b, e - b + 1);
}

Document parseInto(Document d, const std::string& text) {
  if (trim(text).empty()) throw Error(d.path + ": the file is empty; expected an XML document.");
  const tinyxml2::XMLError err = d.doc->Parse(text.c_str(), text.size());
  if (err != tinyxml2::XML_SUCCESS) {
    const int line = d.doc->ErrorLineNum();
    std::string what = d.doc->ErrorStr() ? d.doc->ErrorStr() : "malformed XML";
    throwError(d.path, line,
               "malformed XML (" + what + "); check the file is complete and well formed.");
  }
  if (!d.doc->RootElement()) throw Error(d.path + ": no root element; expected an XML document.");
  return d;
}

}  // namespace

std::string readXmlText(const std::string& path) {
  // readTextFile tells a folder from a file: an ifstream opens a folder
  // without complaint and then reads nothing ("the file is empty"). It also
  // refuses, before reading all of it, a file that cannot be XML.
  FileExpectation expect;
  expect.kind = "an XML document";
  expect.startsWith = "<";
  return readTextFile(path, expect);
}

Document loadDocument(const std::string& path) { return parseDocument(readXmlText(path), path); }

Document parseDocument(const std::string& text, const std::string& pathForMessages) {
  Document d;
  d.path = pathForMessages;
  d.doc = std::make_unique<tinyxml2::XMLDocument>(true, tinyxml2::COLLAPSE_WHITESPACE);
  return parseInto(std::move(d), text);
}

std::string describe(const Document& d, const tinyxml2::XMLElement* e) {
  std::string s = formatLocation(d.path, e ? e->GetLineNum() : 0);
  if (e) {
    s += ": <" + std::string(e->Name()) + ">";
    const std::string n = getName(e);
    if (!n.empty()) s += " '" + n + "'";
  }
  return s;
}

void fail(const Document& d, const tinyxml2::XMLElement* e, const std::string& what) {
  throw Error(describe(d, e) + ": " + what);
}

const tinyxml2::XMLElement* findChild(const tinyxml2::XMLElement* e, const char* name) {
  return e ? e->FirstChildElement(name) : nullptr;
}

std::vector<const tinyxml2::XMLElement*> getChildren(const tinyxml2::XMLElement* e) {
  std::vector<const tinyxml2::XMLElement*> out;
  if (!e) return out;
  for (auto* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) out.push_back(c);
  return out;
}

std::string getText(const tinyxml2::XMLElement* e) {
  if (!e || !e->GetText()) return "";
  return trim(e->GetText());
}

std::string getName(const tinyxml2::XMLElement* e) {
  const char* n = e ? e->Attribute("name") : nullptr;
  return n ? std::string(n) : std::string();
}

double parseNumber(const Document& d, const tinyxml2::XMLElement* e, const std::string& text) {
  const std::string t = trim(text);
  const std::string l = lower(t);
  if (l == "inf" || l == "infinity" || l == "+inf" || l == "+infinity")
    return std::numeric_limits<double>::infinity();
  if (l == "-inf" || l == "-infinity") return -std::numeric_limits<double>::infinity();
  if (l == "nan") return std::numeric_limits<double>::quiet_NaN();
  if (!t.empty()) {
    // from_chars, not strtod: strtod follows the C locale, and a GUI that
    // sets a locale with a decimal comma would make "1.5" unreadable.
    const char* first = t.c_str();
    const char* last = first + t.size();
    if (*first == '+' && t.size() > 1 && first[1] != '-') ++first;
    double v = 0;
    const auto res = std::from_chars(first, last, v, std::chars_format::general);
    if (res.ptr == last && res.ec == std::errc()) return v;
    if (res.ptr == last && res.ec == std::errc::result_out_of_range)
      fail(d, e, "'" + t + "' is out of the range of a double.");
  }
  fail(d, e, "'" + t + "' is not a number.");
}

std::vector<double> parseNumbers(const Document& d, const tinyxml2::XMLElement* e,
                                 const std::string& text) {
  std::vector<double> out;
  for (const std::string& w : splitWords(text)) out.push_back(parseNumber(d, e, w));
  return out;
}

bool parseBool(const Document& d, const tinyxml2::XMLElement* e, const std::string& text) {
  const std::string l = lower(trim(text));
  if (l == "true" || l == "1" || l == "yes") return true;
  if (l == "false" || l == "0" || l == "no") return false;
  fail(d, e, "'" + text + "' is not true or false.");
}

double readDouble(const Document& d, const tinyxml2::XMLElement* parent, const char* name,
                  double fallback) {
  const auto* c = findChild(parent, name);
  if (!c) return fallback;
  const std::string t = getText(c);
  if (t.empty()) return fallback;
  return parseNumber(d, c, t);
}

int readInt(const Document& d, const tinyxml2::XMLElement* parent, const char* name, int fallback) {
  const auto* c = findChild(parent, name);
  if (!c) return fallback;
  const std::string t = getText(c);
  if (t.empty()) return fallback;
  const double v = parseNumber(d, c, t);
  if (!std::isfinite(v) || v != std::floor(v) || std::fabs(v) > 2e9)
    fail(d, c, "'" + t + "' is not a whole number.");
  return static_cast<int>(v);
}

bool readBool(const Document& d, const tinyxml2::XMLElement* parent, const char* name,
              bool fallback) {
  const auto* c = findChild(parent, name);
  if (!c) return fallback;
  const std::string t = getText(c);
  if (t.empty()) return fallback;
  return parseBool(d, c, t);
}

std::string readString(const tinyxml2::XMLElement* parent, const char* name,
                       const std::string& fallback) {
  const auto* c = findChild(parent, name);
  if (!c) return fallback;
  return getText(c);
}

std::array<double, 3> readVec3(const Document& d, const tinyxml2::XMLElement* parent,
                               const char* name, const std::array<double, 3>& fallback) {
  const auto* c = findChild(parent, name);
  if (!c || getText(c).empty()) return fallback;
  const std::vector<double> v = parseNumbers(d, c, getText(c));
  if (v.size() != 3) fail(d, c, "expected 3 numbers, found " + std::to_string(v.size()) + ".");
  return {v[0], v[1], v[2]};
}

std::vector<double> readVector(const Document& d, const tinyxml2::XMLElement* parent,
                               const char* name, const std::vector<double>& fallback) {
  const auto* c = findChild(parent, name);
  if (!c || getText(c).empty()) return fallback;
  return parseNumbers(d, c, getText(c));
}

std::vector<std::string> splitWords(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream ss(text);
  std::string w;
  while (ss >> w) out.push_back(w);
  return out;
}

std::string formatNumber(double value) {
  if (std::isnan(value)) return "NaN";
  if (std::isinf(value)) return value > 0 ? "Infinity" : "-Infinity";
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof(buf), value);
  return std::string(buf, res.ptr);
}

}  // namespace kinesim::xml
