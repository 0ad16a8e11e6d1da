// Helpers for reading OpenSim's XML documents with tinyxml2: every error names
// the file, the element and its line.
#pragma once

#include <tinyxml2.h>

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace kinesim::xml {

// A parsed document that remembers its file name for messages.
struct Document {
  std::string path;  // as given; used in messages and to resolve relative paths
  std::unique_ptr<tinyxml2::XMLDocument> doc;
  const tinyxml2::XMLElement* getRoot() const { return doc->RootElement(); }
};

// Loads and parses a file. Throws kinesim::Error naming the file (and the line
// tinyxml2 reports) if it is missing, empty or malformed.
Document loadDocument(const std::string& path);
// The text of an XML file, after the checks loadDocument makes before parsing
// (a regular file, not binary, starting with '<').
std::string readXmlText(const std::string& path);
Document parseDocument(const std::string& text, const std::string& pathForMessages);

// "<file>:<line>: <element name>" for messages.
std::string describe(const Document& d, const tinyxml2::XMLElement* e);
// Throws kinesim::Error "<file>:<line>: <element> <what>".
[[noreturn]] void fail(const Document& d, const tinyxml2::XMLElement* e, const std::string& what);

const tinyxml2::XMLElement* findChild(const tinyxml2::XMLElement* e, const char* name);
std::vector<const tinyxml2::XMLElement*> getChildren(const tinyxml2::XMLElement* e);
std::string getText(const tinyxml2::XMLElement* e);  // trimmed; "" if none
std::string getName(const tinyxml2::XMLElement* e);  // the name="" attribute, or ""

// Number parsing as OpenSim accepts it: decimal numbers plus "inf",
// "Infinity", "-Infinity", "NaN" (any case). Throws on anything else.
double parseNumber(const Document& d, const tinyxml2::XMLElement* e, const std::string& text);
std::vector<double> parseNumbers(const Document& d, const tinyxml2::XMLElement* e,
                                 const std::string& text);
bool parseBool(const Document& d, const tinyxml2::XMLElement* e, const std::string& text);

// Child-value readers: return the default when the child is absent (OpenSim
// keeps the C++ default of a property that is not in the file).
double readDouble(const Document& d, const tinyxml2::XMLElement* parent, const char* name,
                  double fallback);
int readInt(const Document& d, const tinyxml2::XMLElement* parent, const char* name, int fallback);
bool readBool(const Document& d, const tinyxml2::XMLElement* parent, const char* name,
              bool fallback);
std::string readString(const tinyxml2::XMLElement* parent, const char* name,
                       const std::string& fallback = "");
std::array<double, 3> readVec3(const Document& d, const tinyxml2::XMLElement* parent,
                               const char* name, const std::array<double, 3>& fallback);
// Exactly n numbers, or the fallback when the child is absent or empty.
std::vector<double> readVector(const Document& d, const tinyxml2::XMLElement* parent,
                               const char* name, const std::vector<double>& fallback);
// Whitespace-separated words.
std::vector<std::string> splitWords(const std::string& text);

// Shortest text that reads back as the same double ("%.17g" minimal).
std::string formatNumber(double value);

}  // namespace kinesim::xml
