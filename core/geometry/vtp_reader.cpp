#include "core/geometry/vtp_reader.h"

#include <algorithm>
#include <charconv>
#include <climits>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string_view>
#include <system_error>
#include <vector>

#include "core/error.h"
#include "core/geometry/base64.h"
#include "core/geometry/simbody_loaders.h"
#include "core/geometry/vtk_binary.h"
#include "core/io/xml.h"
#include "core/log.h"

namespace kinesim {

namespace {

using tinyxml2::XMLElement;

enum class Format { Ascii, Binary, Appended };

// The numeric types of VTK's XML formats; `size` in bytes.
struct ScalarType {
  const char* name;
  int size;
  bool isFloat;
  bool isSigned;
};
constexpr ScalarType kScalarTypes[] = {
    {"Int8", 1, false, true},    {"UInt8", 1, false, false},  {"Int16", 2, false, true},
    {"UInt16", 2, false, false}, {"Int32", 4, false, true},   {"UInt32", 4, false, false},
    {"Int64", 8, false, true},   {"UInt64", 8, false, false}, {"Float32", 4, true, true},
    {"Float64", 8, true, true},
};

// A DataArray element and what its attributes say about its content.
struct ArrayRef {
  const XMLElement* element = nullptr;
  const ScalarType* type = nullptr;
  Format format = Format::Ascii;
  int components = 1;
};

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }

std::string_view trim(std::string_view s) {
  while (!s.empty() && isSpace(s.front())) s.remove_prefix(1);
  while (!s.empty() && isSpace(s.back())) s.remove_suffix(1);
  return s;
}

bool parseWhole(std::string_view s, int64_t& out) {
  s = trim(s);
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return !s.empty() && ec == std::errc() && end == s.data() + s.size();
}

// Whitespace-separated numbers of an ascii DataArray. std::from_chars keeps
// this fast (no streams) and locale-independent.
template <class T, class OnBad>
std::vector<T> parseAsciiValues(std::string_view text, OnBad onBad) {
  std::vector<T> out;
  out.reserve(text.size() / 4);
  const char* p = text.data();
  const char* end = p + text.size();
  while (true) {
    while (p < end && isSpace(*p)) ++p;
    if (p == end) break;
    const char* start = p;
    while (p < end && !isSpace(*p)) ++p;
    const char* from = (*start == '+' && p - start > 1) ? start + 1 : start;
    T value{};
    const auto [stop, ec] = std::from_chars(from, p, value);
    if (ec != std::errc() || stop != p) onBad(std::string_view(start, p - start), out.size());
    out.push_back(value);
  }
  return out;
}

// One value of a binary array, in the file's byte order, as double or int64.
double readReal(const char* p, const ScalarType& t, bool bigEndian) {
  const unsigned long long bits = readVtkWord(p, t.size, bigEndian);
  if (t.isFloat) {
    if (t.size == 4) {
      const uint32_t b32 = static_cast<uint32_t>(bits);
      float f = 0;
      std::memcpy(&f, &b32, 4);
      return f;
    }
    double d = 0;
    std::memcpy(&d, &bits, 8);
    return d;
  }
  if (!t.isSigned) return static_cast<double>(bits);
  const int shift = 64 - 8 * t.size;  // sign-extend narrow signed integers
  return static_cast<double>(static_cast<int64_t>(bits << shift) >> shift);
}

int64_t readInteger(const char* p, const ScalarType& t, bool bigEndian) {
  const unsigned long long bits = readVtkWord(p, t.size, bigEndian);
  if (!t.isSigned) {
    // Larger than any index; the range check reports it.
    return bits > static_cast<unsigned long long>(INT64_MAX) ? INT64_MAX
                                                             : static_cast<int64_t>(bits);
  }
  const int shift = 64 - 8 * t.size;
  return static_cast<int64_t>(bits << shift) >> shift;
}

class VtpReader {
 public:
  VtpReader(const std::string& path, const std::string& text) : path_(path), text_(text) {}
  SimTK::PolygonalMesh read();

 private:
  [[noreturn]] void fail(const XMLElement* e, const std::string& what) const {
    xml::fail(doc_, e, what);
  }
  void splitAppendedData();
  void readRootAttributes(const XMLElement* root);
  void collectAppendedOffsets(const XMLElement* e);
  int64_t readCount(const XMLElement* piece, const char* name, bool required) const;
  ArrayRef describeArray(const XMLElement* e) const;
  ArrayRef findCellArray(const XMLElement* cells, const char* name) const;
  bool isPlainAscii(const XMLElement* polys, const ArrayRef& points) const;
  std::string getBytes(const ArrayRef& a) const;
  std::vector<double> readReals(const ArrayRef& a, int64_t count, const std::string& why) const;
  std::vector<int64_t> readIndices(const ArrayRef& a, int64_t count, const std::string& why) const;
  std::vector<int64_t> readOffsets(const ArrayRef& a, int64_t count, const char* cell) const;
  std::vector<int64_t> readConnectivity(const ArrayRef& a, const std::vector<int64_t>& offsets,
                                        int64_t numPoints) const;

  const std::string& path_;
  const std::string& text_;
  std::string xmlText_;  // text_ without the appended data, when it has some
  bool hasAppended_ = false;
  std::string_view appended_;             // the bytes after AppendedData's '_'
  std::vector<int64_t> appendedOffsets_;  // of every appended DataArray, sorted
  xml::Document doc_;
  VtkBinaryLayout layout_;
  std::string compressor_;
  std::string appendedEncoding_;
};

// Raw appended data is arbitrary bytes, which no XML parser accepts: cut the
// section out (keeping the '_' marker) before parsing, and keep a view of it.
void VtpReader::splitAppendedData() {
  const size_t tag = text_.find("<AppendedData");
  if (tag == std::string::npos) return;
  const size_t tagEnd = text_.find('>', tag);
  if (tagEnd == std::string::npos || text_[tagEnd - 1] == '/') return;  // XML parser reports
  const size_t mark = text_.find_first_not_of(" \t\r\n", tagEnd + 1);
  if (mark == std::string::npos) {
    throw Error(path_ + ": the file ends inside <AppendedData>; it is truncated.");
  }
  if (text_[mark] != '_') {
    throw Error(path_ + ": the data in <AppendedData> must start with VTK's '_' marker.");
  }
  const size_t close = text_.rfind("</AppendedData>");
  if (close == std::string::npos || close < mark) {
    throw Error(path_ + ": <AppendedData> is not closed; the file is truncated.");
  }
  hasAppended_ = true;
  appended_ = std::string_view(text_).substr(mark + 1, close - mark - 1);
  xmlText_ = text_.substr(0, mark + 1) + text_.substr(close);
}

void VtpReader::readRootAttributes(const XMLElement* root) {
  if (std::strcmp(root->Name(), "VTKFile") != 0) {
    fail(root, "is not a VTK file: the root element must be <VTKFile>.");
  }
  const char* type = root->Attribute("type");
  if (!type) fail(root, "has no type attribute; expected type=\"PolyData\".");
  if (std::strcmp(type, "PolyData") != 0) {
    fail(root, "holds VTK data of type " + quoteForMessage(type) +
                   "; only PolyData (.vtp) can be loaded as a mesh.");
  }
  const char* order = root->Attribute("byte_order");
  if (order && std::strcmp(order, "BigEndian") == 0) {
    layout_.bigEndian = true;
  } else if (order && std::strcmp(order, "LittleEndian") != 0) {
    fail(root,
         "has byte_order=" + quoteForMessage(order) + "; expected LittleEndian or BigEndian.");
  }
  const char* header = root->Attribute("header_type");
  if (header && std::strcmp(header, "UInt64") == 0) {
    layout_.headerWordSize = 8;
  } else if (header && std::strcmp(header, "UInt32") != 0) {
    fail(root, "has header_type=" + quoteForMessage(header) + "; expected UInt32 or UInt64.");
  }
  // Ascii arrays are never compressed: an unknown compressor only matters
  // once a binary array is read.
  const char* compressor = root->Attribute("compressor");
  compressor_ = compressor ? compressor : "";
  layout_.zlib = compressor_ == "vtkZLibDataCompressor";
}

void VtpReader::collectAppendedOffsets(const XMLElement* e) {
  for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
    const char* format = c->Attribute("format");
    int64_t offset = 0;
    if (std::strcmp(c->Name(), "DataArray") == 0 && format &&
        std::strcmp(format, "appended") == 0 && c->Attribute("offset") &&
        parseWhole(c->Attribute("offset"), offset)) {
      appendedOffsets_.push_back(offset);
    }
    collectAppendedOffsets(c);
  }
}

int64_t VtpReader::readCount(const XMLElement* piece, const char* name, bool required) const {
  const char* text = piece->Attribute(name);
  if (!text) {
    if (required) fail(piece, std::string("has no ") + name + " attribute.");
    return 0;
  }
  int64_t n = 0;
  if (!parseWhole(text, n) || n < 0 || n > INT_MAX) {
    fail(piece, std::string(name) + "=" + quoteForMessage(text) +
                    " is not a count (a whole number from 0 to 2147483647).");
  }
  return n;
}

ArrayRef VtpReader::describeArray(const XMLElement* e) const {
  ArrayRef a;
  a.element = e;
  const char* type = e->Attribute("type");
  if (!type) fail(e, "has no type attribute (Float32, Int32, ...).");
  for (const ScalarType& t : kScalarTypes) {
    if (std::strcmp(t.name, type) == 0) a.type = &t;
  }
  if (!a.type) {
    fail(e, "has type " + quoteForMessage(type) +
                "; expected one of Int8, UInt8, Int16, UInt16, Int32, UInt32, Int64, UInt64, "
                "Float32, Float64.");
  }
  const char* format = e->Attribute("format");
  if (!format) fail(e, "has no format attribute (ascii, binary or appended).");
  if (std::strcmp(format, "ascii") == 0) {
    a.format = Format::Ascii;
  } else if (std::strcmp(format, "binary") == 0) {
    a.format = Format::Binary;
  } else if (std::strcmp(format, "appended") == 0) {
    a.format = Format::Appended;
  } else {
    fail(e, "has format " + quoteForMessage(format) + "; expected ascii, binary or appended.");
  }
  if (const char* n = e->Attribute("NumberOfComponents")) {
    int64_t c = 0;
    if (!parseWhole(n, c) || c < 1 || c > 1000) {
      fail(e, "NumberOfComponents=" + quoteForMessage(n) + " is not a positive whole number.");
    }
    a.components = static_cast<int>(c);
  }
  return a;
}

ArrayRef VtpReader::findCellArray(const XMLElement* cells, const char* name) const {
  for (const XMLElement* e = cells->FirstChildElement("DataArray"); e;
       e = e->NextSiblingElement("DataArray")) {
    const char* n = e->Attribute("Name");
    if (n && std::strcmp(n, name) == 0) return describeArray(e);
  }
  fail(cells, std::string("has no <DataArray Name=\"") + name + "\">.");
}

// Simbody reads a .vtp whose Points and Polys arrays are all ascii and that
// has no Strips (it ignores them); it insists on a Name and format="ascii" on
// every DataArray of <Polys>.
bool VtpReader::isPlainAscii(const XMLElement* polys, const ArrayRef& points) const {
  if (points.format != Format::Ascii) return false;
  for (const XMLElement* e = polys->FirstChildElement("DataArray"); e;
       e = e->NextSiblingElement("DataArray")) {
    const char* format = e->Attribute("format");
    if (!e->Attribute("Name") || !format || std::strcmp(format, "ascii") != 0) return false;
  }
  return true;
}

// The uncompressed bytes of a binary or appended array.
std::string VtpReader::getBytes(const ArrayRef& a) const {
  if (!compressor_.empty() && !layout_.zlib) {
    fail(doc_.getRoot(), "uses the compressor " + quoteForMessage(compressor_) +
                             "; only vtkZLibDataCompressor (zlib) is supported. Save the file "
                             "uncompressed or with zlib.");
  }
  // Find the stored text or bytes first: those checks name the problem
  // themselves; decoding errors below get the element added.
  std::string_view stored;
  bool isBase64 = true;
  if (a.format == Format::Binary) {
    const char* text = a.element->GetText();
    stored = text ? text : "";
  } else {
    const char* offsetText = a.element->Attribute("offset");
    int64_t offset = 0;
    if (!offsetText || !parseWhole(offsetText, offset) || offset < 0) {
      fail(a.element, "has format=\"appended\" but no valid offset attribute.");
    }
    if (!hasAppended_) {
      fail(a.element, "has format=\"appended\" but the file has no <AppendedData>.");
    }
    if (static_cast<uint64_t>(offset) > appended_.size()) {
      fail(a.element, "has offset " + std::to_string(offset) +
                          ", past the end of <AppendedData> (" + std::to_string(appended_.size()) +
                          " characters; file truncated?).");
    }
    isBase64 = appendedEncoding_ == "base64";
    // base64 offsets count characters and each array is encoded on its own,
    // so it ends where the next one starts; raw arrays say their own size.
    size_t end = appended_.size();
    const auto next = std::upper_bound(appendedOffsets_.begin(), appendedOffsets_.end(), offset);
    if (isBase64 && next != appendedOffsets_.end()) end = std::min<size_t>(*next, end);
    stored = appended_.substr(offset, end - offset);
  }
  try {
    return isBase64 ? decodeVtkBinaryArray(decodeBase64(stored), layout_)
                    : decodeVtkBinaryArray(stored, layout_);
  } catch (const Error& e) {
    fail(a.element, e.what());
  }
}

std::vector<double> VtpReader::readReals(const ArrayRef& a, int64_t count,
                                         const std::string& why) const {
  std::vector<double> out;
  if (a.format == Format::Ascii) {
    const char* text = a.element->GetText();
    out = parseAsciiValues<double>(text ? text : "", [&](std::string_view word, size_t i) {
      fail(a.element,
           "value " + std::to_string(i + 1) + " " + quoteForMessage(word) + " is not a number.");
    });
  } else {
    const std::string bytes = getBytes(a);
    if (bytes.size() % a.type->size != 0) {
      fail(a.element, "holds " + std::to_string(bytes.size()) + " bytes, not a whole number of " +
                          a.type->name + " values.");
    }
    out.resize(bytes.size() / a.type->size);
    for (size_t i = 0; i < out.size(); ++i) {
      out[i] = readReal(bytes.data() + i * a.type->size, *a.type, layout_.bigEndian);
    }
  }
  if (static_cast<int64_t>(out.size()) != count) {
    fail(a.element, "has " + std::to_string(out.size()) + " values; expected " +
                        std::to_string(count) + " (" + why + ").");
  }
  return out;
}

std::vector<int64_t> VtpReader::readIndices(const ArrayRef& a, int64_t count,
                                            const std::string& why) const {
  if (a.type->isFloat) {
    fail(a.element, std::string("has type ") + a.type->name + "; cell arrays hold integers.");
  }
  if (a.components != 1) fail(a.element, "must have NumberOfComponents=\"1\".");
  std::vector<int64_t> out;
  if (a.format == Format::Ascii) {
    const char* text = a.element->GetText();
    out = parseAsciiValues<int64_t>(text ? text : "", [&](std::string_view word, size_t i) {
      fail(a.element, "value " + std::to_string(i + 1) + " " + quoteForMessage(word) +
                          " is not a whole number.");
    });
  } else {
    const std::string bytes = getBytes(a);
    if (bytes.size() % a.type->size != 0) {
      fail(a.element, "holds " + std::to_string(bytes.size()) + " bytes, not a whole number of " +
                          a.type->name + " values.");
    }
    out.resize(bytes.size() / a.type->size);
    for (size_t i = 0; i < out.size(); ++i) {
      out[i] = readInteger(bytes.data() + i * a.type->size, *a.type, layout_.bigEndian);
    }
  }
  if (static_cast<int64_t>(out.size()) != count) {
    fail(a.element, "has " + std::to_string(out.size()) + " values; expected " +
                        std::to_string(count) + " (" + why + ").");
  }
  return out;
}

// Offsets give the end of each cell in the connectivity array: they must
// grow by at least 3 (a polygon or strip needs 3 points).
std::vector<int64_t> VtpReader::readOffsets(const ArrayRef& a, int64_t count,
                                            const char* cell) const {
  const std::vector<int64_t> offsets =
      readIndices(a, count, std::string("one per ") + cell + ", as the Piece says");
  int64_t previous = 0;
  for (size_t i = 0; i < offsets.size(); ++i) {
    if (offsets[i] < previous) {
      fail(a.element, "offset " + std::to_string(i + 1) + " (" + std::to_string(offsets[i]) +
                          ") is smaller than the one before (" + std::to_string(previous) +
                          "); offsets must increase.");
    }
    if (offsets[i] - previous < 3) {
      fail(a.element, std::string(cell) + " " + std::to_string(i + 1) + " has " +
                          std::to_string(offsets[i] - previous) + " points; it needs at least 3.");
    }
    previous = offsets[i];
  }
  return offsets;
}

std::vector<int64_t> VtpReader::readConnectivity(const ArrayRef& a,
                                                 const std::vector<int64_t>& offsets,
                                                 int64_t numPoints) const {
  std::vector<int64_t> c = readIndices(a, offsets.empty() ? 0 : offsets.back(), "the last offset");
  for (size_t i = 0; i < c.size(); ++i) {
    if (c[i] < 0 || c[i] >= numPoints) {
      fail(a.element, "entry " + std::to_string(i + 1) + " is point " + std::to_string(c[i]) +
                          ", but there are " + std::to_string(numPoints) + " points (0 to " +
                          std::to_string(numPoints - 1) + ").");
    }
  }
  return c;
}

SimTK::PolygonalMesh VtpReader::read() {
  splitAppendedData();
  doc_ = xml::parseDocument(hasAppended_ ? xmlText_ : text_, path_);
  const XMLElement* root = doc_.getRoot();
  readRootAttributes(root);
  if (hasAppended_) {
    const XMLElement* section = root->FirstChildElement("AppendedData");
    if (!section) fail(root, "has AppendedData outside <VTKFile>.");
    const char* encoding = section->Attribute("encoding");
    appendedEncoding_ = encoding ? encoding : "";
    if (appendedEncoding_ != "raw" && appendedEncoding_ != "base64") {
      fail(section,
           "has encoding=" + quoteForMessage(appendedEncoding_) + "; expected raw or base64.");
    }
    collectAppendedOffsets(root);
    std::sort(appendedOffsets_.begin(), appendedOffsets_.end());
  }

  const XMLElement* polyData = root->FirstChildElement("PolyData");
  if (!polyData) fail(root, "has no <PolyData> element.");
  const XMLElement* piece = polyData->FirstChildElement("Piece");
  if (!piece) fail(polyData, "has no <Piece>: the file holds no mesh.");
  int pieces = 0;
  for (const XMLElement* p = piece; p; p = p->NextSiblingElement("Piece")) ++pieces;
  if (pieces > 1) {
    log::warn(path_ + ": has " + std::to_string(pieces) +
              " <Piece> elements; only the first is read, as OpenSim does.");
  }
  const int64_t numPoints = readCount(piece, "NumberOfPoints", true);
  const int64_t numPolys = readCount(piece, "NumberOfPolys", false);
  const int64_t numStrips = readCount(piece, "NumberOfStrips", false);

  const XMLElement* points = piece->FirstChildElement("Points");
  if (!points) fail(piece, "has no <Points>.");
  const XMLElement* pointArray = points->FirstChildElement("DataArray");
  if (!pointArray) fail(points, "has no <DataArray> with the point coordinates.");
  const ArrayRef coords = describeArray(pointArray);
  if (coords.components != 3 && pointArray->Attribute("NumberOfComponents")) {
    fail(pointArray, "must have NumberOfComponents=\"3\" (x, y, z).");
  }
  const XMLElement* polys = piece->FirstChildElement("Polys");
  const XMLElement* strips = piece->FirstChildElement("Strips");
  if (numPolys > 0 && !polys) fail(piece, "has NumberOfPolys > 0 but no <Polys>.");
  if (numStrips > 0 && !strips) fail(piece, "has NumberOfStrips > 0 but no <Strips>.");

  if (numStrips == 0 && polys && isPlainAscii(polys, coords)) {
    // Simbody checks the counts of points and connectivity itself; the
    // offsets it trusts (a decreasing one makes it fail obscurely).
    readOffsets(findCellArray(polys, "offsets"), numPolys, "polygon");
    findCellArray(polys, "connectivity");
    return loadVtpWithSimbody(path_);
  }

  // Verts and Lines are not surfaces: a file with only those (OpenSim's
  // axes.vtp) gives a mesh of points without faces.
  SimTK::PolygonalMesh mesh;
  const std::vector<double> xyz =
      readReals(coords, 3 * numPoints, "NumberOfPoints=" + std::to_string(numPoints) + " x 3");
  for (int64_t i = 0; i < numPoints; ++i) {
    mesh.addVertex(SimTK::Vec3(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]));
  }
  SimTK::Array_<int> face;
  if (numPolys > 0) {
    const std::vector<int64_t> offsets =
        readOffsets(findCellArray(polys, "offsets"), numPolys, "polygon");
    const std::vector<int64_t> c =
        readConnectivity(findCellArray(polys, "connectivity"), offsets, numPoints);
    int64_t start = 0;
    for (int64_t end : offsets) {
      face.clear();
      for (int64_t k = start; k < end; ++k) face.push_back(static_cast<int>(c[k]));
      mesh.addFace(face);
      start = end;
    }
  }
  if (numStrips > 0) {
    // A strip of n points is n-2 triangles; every other one is flipped so
    // all keep the strip's orientation.
    const std::vector<int64_t> offsets =
        readOffsets(findCellArray(strips, "offsets"), numStrips, "strip");
    const std::vector<int64_t> c =
        readConnectivity(findCellArray(strips, "connectivity"), offsets, numPoints);
    int64_t start = 0;
    for (int64_t end : offsets) {
      for (int64_t k = start; k + 2 < end; ++k) {
        const bool flip = (k - start) % 2 == 1;
        face.clear();
        face.push_back(static_cast<int>(c[flip ? k + 1 : k]));
        face.push_back(static_cast<int>(c[flip ? k : k + 1]));
        face.push_back(static_cast<int>(c[k + 2]));
        mesh.addFace(face);
      }
      start = end;
    }
  }
  return mesh;
}

}  // namespace

SimTK::PolygonalMesh readVtpMesh(const std::string& path, const std::string& text) {
  return VtpReader(path, text).read();
}

}  // namespace kinesim
