// The .vtp encodings Simbody cannot read (binary, zlib, appended, big-endian,
// strips) against the ascii original, and .vtp-specific errors. Fixtures
// come from scripts/make_geometry_fixtures.py.
#include "core/geometry/vtp_reader.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "core/error.h"
#include "core/geometry/mesh.h"
#include "support/test_paths.h"

namespace kinesim {
namespace {

std::string getFemurPath() { return test::getSharedPath("opensim-models/Geometry/femur_r.vtp"); }
std::string getFixture(const std::string& name) {
  return test::getSourcePath("tests/data/geometry/" + name);
}

std::string getLoadError(const std::string& path) {
  try {
    loadMesh(path);
  } catch (const Error& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << path << ": threw a non-kinesim exception: " << e.what();
    return "";
  }
  ADD_FAILURE() << path << ": loaded without error";
  return "";
}

void expectError(const std::string& path, const std::string& problem) {
  const std::string m = getLoadError(path);
  EXPECT_NE(m.find(path), std::string::npos) << "message does not name the file: " << m;
  EXPECT_NE(m.find(problem), std::string::npos) << "expected '" << problem << "' in: " << m;
}

std::string writeCase(const std::string& dir, const std::string& name, const std::string& text) {
  const std::string path = dir + "/" + name;
  test::writeFile(path, text);
  return path;
}

std::string replaceOnce(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "'" << from << "' not in the fixture";
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

void expectSameMesh(const SimTK::PolygonalMesh& expected, const SimTK::PolygonalMesh& actual,
                    double tolerance, const std::string& name) {
  ASSERT_EQ(actual.getNumVertices(), expected.getNumVertices()) << name;
  ASSERT_EQ(actual.getNumFaces(), expected.getNumFaces()) << name;
  double worst = 0;
  for (int v = 0; v < expected.getNumVertices(); ++v) {
    for (int k = 0; k < 3; ++k) {
      worst = std::max(worst,
                       std::abs(actual.getVertexPosition(v)[k] - expected.getVertexPosition(v)[k]));
    }
  }
  EXPECT_LE(worst, tolerance) << name;
  for (int f = 0; f < expected.getNumFaces(); ++f) {
    ASSERT_EQ(actual.getNumVerticesForFace(f), expected.getNumVerticesForFace(f)) << name;
    for (int k = 0; k < expected.getNumVerticesForFace(f); ++k) {
      ASSERT_EQ(actual.getFaceVertex(f, k), expected.getFaceVertex(f, k)) << name << " face " << f;
    }
  }
}

TEST(VtpReaderTest, BinaryZlibAndAppendedFemurMatchTheAsciiOriginal) {
  const SimTK::PolygonalMesh ascii = loadMesh(getFemurPath());
  // Float32 cannot hold the ascii decimals exactly; Float64 can.
  const double float32 = 3e-8;  // half a Float32 step at 0.5 m, the largest coordinate
  const double float64 = 1e-15;
  const std::pair<const char*, double> cases[] = {
      {"femur_r_binary.vtp", float32},
      {"femur_r_binary_uint64.vtp", float64},
      {"femur_r_zlib.vtp", float32},
      {"femur_r_zlib_uint64.vtp", float64},
      {"femur_r_zlib_bigendian.vtp", float32},
      {"femur_r_appended_base64.vtp", float32},
      {"femur_r_appended_raw_zlib.vtp", float32},
  };
  for (const auto& [name, tolerance] : cases) {
    SCOPED_TRACE(name);
    expectSameMesh(ascii, loadMesh(getFixture(name)), tolerance, name);
  }
}

TEST(VtpReaderTest, StripsBecomeTrianglesWithTheStripsOrientation) {
  const SimTK::PolygonalMesh mesh = loadMesh(getFixture("tetrahedron_strips.vtp"));
  EXPECT_EQ(mesh.getNumVertices(), 4);
  ASSERT_EQ(mesh.getNumFaces(), 4);
  auto face = [&](int f) {
    return std::vector<int>{mesh.getFaceVertex(f, 0), mesh.getFaceVertex(f, 1),
                            mesh.getFaceVertex(f, 2)};
  };
  // Polys first, then the strip "1 2 3 0": (1 2 3) and, flipped, (3 2 0).
  EXPECT_EQ(face(0), (std::vector<int>{0, 2, 1}));
  EXPECT_EQ(face(1), (std::vector<int>{0, 1, 3}));
  EXPECT_EQ(face(2), (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(face(3), (std::vector<int>{3, 2, 0}));
}

TEST(VtpReaderTest, ReadsTheFirstPieceAndWarnsAboutOthers) {
  const std::string dir = test::makeOutputDir("vtp_reader_pieces");
  std::string text = test::readFile(getFixture("femur_r_zlib.vtp"));
  const size_t start = text.find("    <Piece");
  const size_t end = text.find("</Piece>") + 8;
  text.insert(end, "\n" + text.substr(start, end - start));
  test::LogCapture log;
  EXPECT_EQ(loadMesh(writeCase(dir, "two_pieces.vtp", text)).getNumFaces(), 908);
  EXPECT_TRUE(log.contains("has 2 <Piece> elements; only the first is read")) << log.getText();
}

// An unknown compressor does not matter to ascii arrays, which are never
// compressed.
TEST(VtpReaderTest, CompressorIsIgnoredForAsciiArrays) {
  const std::string dir = test::makeOutputDir("vtp_reader_compressor");
  const std::string text =
      replaceOnce(test::readFile(getFemurPath()), "vtkZLibDataCompressor", "vtkLZ4DataCompressor");
  EXPECT_EQ(loadMesh(writeCase(dir, "lz4_ascii.vtp", text)).getNumFaces(), 908);
  const std::string binary = replaceOnce(test::readFile(getFixture("femur_r_zlib.vtp")),
                                         "vtkZLibDataCompressor", "vtkLZ4DataCompressor");
  expectError(writeCase(dir, "lz4.vtp", binary),
              "uses the compressor 'vtkLZ4DataCompressor'; only vtkZLibDataCompressor");
  // A long garbage compressor name is cut in the message (found by fuzzing:
  // fuzz/regressions/vtp/long_compressor_name.vtp echoed 19 KB of it).
  const std::string longName = replaceOnce(test::readFile(getFixture("femur_r_zlib.vtp")),
                                           "vtkZLibDataCompressor", std::string(5000, 'c'));
  const std::string message = getLoadError(writeCase(dir, "long.vtp", longName));
  EXPECT_NE(message.find("uses the compressor 'cccc"), std::string::npos) << message;
  EXPECT_LT(message.size(), 400u) << message;
}

// --- Small binary files built here, for errors the fixtures do not show. ---

std::string encodeBase64(const std::string& bytes) {
  static const char* a = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (size_t i = 0; i < bytes.size(); i += 3) {
    uint32_t n = static_cast<unsigned char>(bytes[i]) << 16;
    if (i + 1 < bytes.size()) n |= static_cast<unsigned char>(bytes[i + 1]) << 8;
    if (i + 2 < bytes.size()) n |= static_cast<unsigned char>(bytes[i + 2]);
    out += a[n >> 18];
    out += a[(n >> 12) & 63];
    out += i + 1 < bytes.size() ? a[(n >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? a[n & 63] : '=';
  }
  return out;
}

template <class T>
std::string encodeArray(const std::vector<T>& values) {
  const uint32_t size = static_cast<uint32_t>(values.size() * sizeof(T));
  std::string bytes(reinterpret_cast<const char*>(&size), 4);
  bytes.append(reinterpret_cast<const char*>(values.data()), size);
  return encodeBase64(bytes);
}

std::string makeBinaryVtp(const std::vector<float>& points, const std::vector<int32_t>& conn,
                          const std::vector<int32_t>& offsets, int numPoints, int numPolys) {
  return "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" byte_order=\"LittleEndian\">\n"
         "<PolyData>\n<Piece NumberOfPoints=\"" +
         std::to_string(numPoints) + "\" NumberOfPolys=\"" + std::to_string(numPolys) +
         "\">\n<Points>\n<DataArray type=\"Float32\" NumberOfComponents=\"3\" format=\"binary\">" +
         encodeArray(points) +
         "</DataArray>\n</Points>\n<Polys>\n"
         "<DataArray type=\"Int32\" Name=\"connectivity\" format=\"binary\">" +
         encodeArray(conn) +
         "</DataArray>\n<DataArray type=\"Int32\" Name=\"offsets\" format=\"binary\">" +
         encodeArray(offsets) + "</DataArray>\n</Polys>\n</Piece>\n</PolyData>\n</VTKFile>\n";
}

const std::vector<float> kTetPoints = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
const std::vector<int32_t> kTetConn = {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3};
const std::vector<int32_t> kTetOffsets = {3, 6, 9, 12};

TEST(VtpReaderTest, BuiltBinaryTetrahedronLoads) {
  const std::string dir = test::makeOutputDir("vtp_reader_tet");
  const SimTK::PolygonalMesh mesh =
      loadMesh(writeCase(dir, "tet.vtp", makeBinaryVtp(kTetPoints, kTetConn, kTetOffsets, 4, 4)));
  EXPECT_EQ(mesh.getNumVertices(), 4);
  EXPECT_EQ(mesh.getNumFaces(), 4);
  EXPECT_EQ(mesh.getVertexPosition(3), SimTK::Vec3(0, 0, 1));
}

TEST(VtpReaderTest, WrongRootOrType) {
  const std::string dir = test::makeOutputDir("vtp_reader_root");
  const std::string tet = makeBinaryVtp(kTetPoints, kTetConn, kTetOffsets, 4, 4);
  std::string root = tet;
  root.replace(root.find("<VTKFile"), 8, "<VTKData");
  root.replace(root.find("</VTKFile>"), 10, "</VTKData>");
  expectError(writeCase(dir, "root.vtp", root), ":2: <VTKData>: is not a VTK file");
  expectError(writeCase(dir, "osim.vtp", "<?xml version=\"1.0\"?><OpenSimDocument/>"),
              "the root element must be <VTKFile>");
  expectError(writeCase(dir, "grid.vtp", replaceOnce(tet, "PolyData\"", "UnstructuredGrid\"")),
              "holds VTK data of type 'UnstructuredGrid'; only PolyData");
  expectError(writeCase(dir, "header.vtp",
                        replaceOnce(tet, "byte_order=\"LittleEndian\"", "header_type=\"UInt16\"")),
              "header_type='UInt16'");
  expectError(
      writeCase(dir, "nopiece.vtp", "<VTKFile type=\"PolyData\"><PolyData></PolyData></VTKFile>"),
      "has no <Piece>");
}

TEST(VtpReaderTest, BadBase64) {
  const std::string dir = test::makeOutputDir("vtp_reader_base64");
  std::string text = test::readFile(getFixture("femur_r_binary.vtp"));
  const size_t points = text.find("format=\"binary\">", text.find("<Points>")) + 16;
  text[points + 100] = '!';
  const std::string path = writeCase(dir, "bad_base64.vtp", text);
  const auto line = std::count(text.begin(), text.begin() + points, '\n') + 1;
  expectError(path, ":" + std::to_string(line) +
                        ": <DataArray>: invalid base64 data: '!' at character 101");
}

TEST(VtpReaderTest, CorruptZlibStream) {
  const std::string dir = test::makeOutputDir("vtp_reader_zlib");
  std::string text = test::readFile(getFixture("femur_r_zlib.vtp"));
  // Past the 24 characters of the compression header, inside the zlib data.
  const size_t points = text.find("format=\"binary\">", text.find("<Points>")) + 16;
  for (size_t i = 40; i < 60; ++i) text[points + i] = text[points + i] == 'A' ? 'B' : 'A';
  expectError(writeCase(dir, "corrupt.vtp", text), "zlib block 1 of 1 cannot be inflated");
}

TEST(VtpReaderTest, TruncatedAtSeveralPoints) {
  const std::string dir = test::makeOutputDir("vtp_reader_truncated");
  const std::string ascii = test::readFile(getFemurPath());
  const std::string zlib = test::readFile(getFixture("femur_r_zlib.vtp"));
  const std::string raw = test::readFile(getFixture("femur_r_appended_raw_zlib.vtp"));
  int n = 0;
  for (const std::string* text : {&ascii, &zlib, &raw}) {
    for (double fraction : {0.001, 0.1, 0.5, 0.9, 0.999}) {
      const std::string cut = text->substr(0, static_cast<size_t>(text->size() * fraction));
      const std::string path = writeCase(dir, "cut" + std::to_string(n++) + ".vtp", cut);
      const std::string m = getLoadError(path);
      EXPECT_NE(m.find(path), std::string::npos) << m;
      const bool named =
          m.find("malformed XML") != std::string::npos || m.find("truncated") != std::string::npos;
      EXPECT_TRUE(named) << "cut at " << fraction << ": " << m;
    }
  }
}

TEST(VtpReaderTest, AppendedDataErrors) {
  const std::string dir = test::makeOutputDir("vtp_reader_appended");
  const std::string base64 = test::readFile(getFixture("femur_r_appended_base64.vtp"));
  const size_t section = base64.find("  <AppendedData");
  expectError(writeCase(dir, "none.vtp", base64.substr(0, section) + "</VTKFile>\n"),
              "has format=\"appended\" but the file has no <AppendedData>");
  expectError(
      writeCase(dir, "offset.vtp", replaceOnce(base64, "offset=\"43672\"", "offset=\"999999\"")),
      "has offset 999999, past the end of <AppendedData>");
  expectError(writeCase(dir, "marker.vtp", replaceOnce(base64, "   _", "   ")),
              "must start with VTK's '_' marker");
  expectError(writeCase(dir, "encoding.vtp",
                        replaceOnce(base64, "encoding=\"base64\"", "encoding=\"ascii85\"")),
              "has encoding='ascii85'; expected raw or base64");
  // Raw data with bytes removed from the middle: the block sizes no longer fit.
  std::string raw = test::readFile(getFixture("femur_r_appended_raw_zlib.vtp"));
  const size_t data = raw.find("   _") + 4;
  raw.erase(data + 3000, 4000);
  const std::string m = getLoadError(writeCase(dir, "raw_cut.vtp", raw));
  EXPECT_NE(m.find(": <DataArray>: "), std::string::npos) << m;
  EXPECT_TRUE(m.find("runs past the end") != std::string::npos ||
              m.find("too short") != std::string::npos ||
              m.find("cannot be inflated") != std::string::npos)
      << m;
}

TEST(VtpReaderTest, IndexOutOfRange) {
  const std::string dir = test::makeOutputDir("vtp_reader_range");
  std::vector<int32_t> conn = kTetConn;
  conn[2] = 7;
  expectError(writeCase(dir, "range.vtp", makeBinaryVtp(kTetPoints, conn, kTetOffsets, 4, 4)),
              "entry 3 is point 7, but there are 4 points");
  conn[2] = -1;
  expectError(writeCase(dir, "negative.vtp", makeBinaryVtp(kTetPoints, conn, kTetOffsets, 4, 4)),
              "entry 3 is point -1");
}

TEST(VtpReaderTest, BadOffsets) {
  const std::string dir = test::makeOutputDir("vtp_reader_offsets");
  expectError(
      writeCase(dir, "decreasing.vtp", makeBinaryVtp(kTetPoints, kTetConn, {3, 9, 6, 12}, 4, 4)),
      "offset 3 (6) is smaller than the one before (9)");
  expectError(writeCase(dir, "small.vtp", makeBinaryVtp(kTetPoints, kTetConn, {3, 6, 8, 12}, 4, 4)),
              "polygon 3 has 2 points; it needs at least 3");
  expectError(writeCase(dir, "long.vtp", makeBinaryVtp(kTetPoints, kTetConn, {3, 6, 9, 15}, 4, 4)),
              "has 12 values; expected 15 (the last offset)");
  // The same on the ascii path (Simbody's), which we check before calling it.
  const std::string ascii = test::readFile(getFemurPath());
  const size_t offsets = ascii.find("Name=\"offsets\" format=\"ascii\">") + 30;
  std::string swapped = ascii;
  swapped.replace(swapped.find_first_not_of(" \t\r\n", offsets), 1, "9");
  expectError(writeCase(dir, "ascii_offsets.vtp", swapped),
              "offset 2 (6) is smaller than the one before (9)");
  std::string word = ascii;
  word.replace(word.find_first_not_of(" \t\r\n", offsets), 1, "x");
  expectError(writeCase(dir, "ascii_word.vtp", word), "value 1 'x' is not a whole number");
}

TEST(VtpReaderTest, CountsMustMatchThePiece) {
  const std::string dir = test::makeOutputDir("vtp_reader_counts");
  expectError(writeCase(dir, "points.vtp", makeBinaryVtp(kTetPoints, kTetConn, kTetOffsets, 5, 4)),
              "has 12 values; expected 15 (NumberOfPoints=5 x 3)");
  expectError(writeCase(dir, "polys.vtp", makeBinaryVtp(kTetPoints, kTetConn, kTetOffsets, 4, 3)),
              "has 4 values; expected 3");
  expectError(writeCase(dir, "count.vtp",
                        replaceOnce(makeBinaryVtp(kTetPoints, kTetConn, kTetOffsets, 4, 4),
                                    "NumberOfPoints=\"4\"", "NumberOfPoints=\"four\"")),
              "NumberOfPoints='four' is not a count");
  // Points without polygons load (OpenSim's axes.vtp holds only lines).
  EXPECT_EQ(loadMesh(writeCase(dir, "nopolys.vtp", makeBinaryVtp(kTetPoints, {}, {}, 4, 0)))
                .getNumFaces(),
            0);
  // Simbody's ascii path checks point counts itself; its message comes through.
  const std::string ascii = replaceOnce(test::readFile(getFemurPath()), "NumberOfPoints=\"456\"",
                                        "NumberOfPoints=\"457\"");
  expectError(writeCase(dir, "ascii_points.vtp", ascii),
              "cannot read the mesh: Expected coordinates for 457 points but got 456");
}

TEST(VtpReaderTest, NonFiniteCoordinates) {
  const std::string dir = test::makeOutputDir("vtp_reader_nan");
  std::vector<float> points = kTetPoints;
  points[4] = std::numeric_limits<float>::quiet_NaN();
  expectError(writeCase(dir, "nan.vtp", makeBinaryVtp(points, kTetConn, kTetOffsets, 4, 4)),
              "vertex 2 has a non-finite coordinate");
  points[4] = std::numeric_limits<float>::infinity();
  expectError(writeCase(dir, "inf.vtp", makeBinaryVtp(points, kTetConn, kTetOffsets, 4, 4)),
              "vertex 2 has a non-finite coordinate");
  // Ascii "nan" is refused by Simbody's parser; the message is kept short.
  const std::string ascii = replaceOnce(test::readFile(getFemurPath()), "-0.002485", "nan");
  const std::string m = getLoadError(writeCase(dir, "ascii_nan.vtp", ascii));
  EXPECT_NE(m.find("Couldn't interpret string 'nan"), std::string::npos) << m;
  EXPECT_LT(m.size(), 400u) << m;
}

}  // namespace
}  // namespace kinesim
