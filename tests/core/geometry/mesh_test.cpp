// loadMesh on every format and on bad input. The .vtp encodings themselves
// are tested in vtp_reader_test.cpp; findMeshFile in mesh_find_test.cpp.
#include "core/geometry/mesh.h"

#include <gtest/gtest.h>
#include <tinyxml2.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <limits>

#include "core/error.h"
#include "support/test_paths.h"

namespace kinesim {
namespace {

namespace fs = std::filesystem;

std::string getGeometryDir() { return test::getSharedPath("opensim-models/Geometry"); }
std::string getFixture(const std::string& name) {
  return test::getSourcePath("tests/data/geometry/" + name);
}

// The kinesim::Error message of loadMesh(path); a test failure if it loads or
// throws anything else.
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

// Expects the message to name the file and to contain `problem`.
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

int readIntAttribute(const std::string& path, const char* name) {
  tinyxml2::XMLDocument doc;
  EXPECT_EQ(doc.LoadFile(path.c_str()), tinyxml2::XML_SUCCESS);
  const tinyxml2::XMLElement* piece =
      doc.RootElement()->FirstChildElement("PolyData")->FirstChildElement("Piece");
  return piece->IntAttribute(name, -1);
}

TEST(MeshTest, LoadsEveryAsciiVtpOpenSimShips) {
  std::vector<std::string> files;
  for (const auto& entry : fs::directory_iterator(getGeometryDir())) {
    if (entry.path().extension() != ".vtp") continue;
    const std::string text = test::readFile(entry.path().string());
    if (text.find("format=\"ascii\"") != std::string::npos) files.push_back(entry.path().string());
  }
  std::sort(files.begin(), files.end());
  int loaded = 0;
  for (const std::string& f : files) {
    try {
      const SimTK::PolygonalMesh mesh = loadMesh(f);
      EXPECT_GT(mesh.getNumVertices(), 0) << f;
      ++loaded;
    } catch (const std::exception& e) {
      ADD_FAILURE() << e.what();
    }
  }
  std::cout << "[ info     ] loaded " << loaded << " of " << files.size()
            << " ascii .vtp files under " << getGeometryDir() << "\n";
  // Lines only (no faces) in three of them; all others are surfaces.
  EXPECT_EQ(loadMesh(getGeometryDir() + "/axes.vtp").getNumFaces(), 0);
  EXPECT_EQ(loadMesh(getGeometryDir() + "/axes.vtp").getNumVertices(), 6);
  EXPECT_GE(files.size(), 300u);
  EXPECT_EQ(loaded, static_cast<int>(files.size()));
}

TEST(MeshTest, FemurCountsMatchItsPiece) {
  const std::string path = getGeometryDir() + "/femur_r.vtp";
  const SimTK::PolygonalMesh mesh = loadMesh(path);
  EXPECT_EQ(mesh.getNumVertices(), readIntAttribute(path, "NumberOfPoints"));
  EXPECT_EQ(mesh.getNumFaces(), readIntAttribute(path, "NumberOfPolys"));
  EXPECT_EQ(mesh.getNumVertices(), 456);
  EXPECT_EQ(mesh.getNumFaces(), 908);
  // The first point of the file, as written.
  EXPECT_DOUBLE_EQ(mesh.getVertexPosition(0)[0], -0.002485);
  EXPECT_DOUBLE_EQ(mesh.getVertexPosition(0)[1], 0.016259);
  EXPECT_DOUBLE_EQ(mesh.getVertexPosition(0)[2], -0.015792);
  EXPECT_EQ(mesh.getNumVerticesForFace(0), 3);
}

TEST(MeshTest, ExtensionIsCaseInsensitive) {
  const std::string dir = test::makeOutputDir("mesh_test_ext");
  fs::copy_file(getFixture("cube.obj"), dir + "/cube.OBJ");
  EXPECT_EQ(loadMesh(dir + "/cube.OBJ").getNumFaces(), 6);
}

TEST(MeshTest, LoadsObj) {
  const SimTK::PolygonalMesh mesh = loadMesh(getFixture("cube.obj"));
  EXPECT_EQ(mesh.getNumVertices(), 8);
  EXPECT_EQ(mesh.getNumFaces(), 6);
  for (int f = 0; f < 6; ++f) EXPECT_EQ(mesh.getNumVerticesForFace(f), 4);
  // "f 1/1/1 2/1/1 4/1/1 3/1/1": 1-based in the file, 0-based here.
  EXPECT_EQ(mesh.getFaceVertex(0, 2), 3);
  EXPECT_EQ(mesh.getVertexPosition(7), SimTK::Vec3(1, 1, 1));
}

TEST(MeshTest, LoadsAsciiAndBinaryStl) {
  for (const char* name : {"tetrahedron_ascii.stl", "tetrahedron_binary.stl"}) {
    const SimTK::PolygonalMesh mesh = loadMesh(getFixture(name));
    // STL repeats each corner per facet; Simbody merges them.
    EXPECT_EQ(mesh.getNumVertices(), 4) << name;
    EXPECT_EQ(mesh.getNumFaces(), 4) << name;
    EXPECT_EQ(mesh.getNumVerticesForFace(3), 3) << name;
  }
}

TEST(MeshTest, LoadsTheObjAndStlOpenSimShips) {
  for (const char* name : {"blockMesh.obj", "unit_plane.obj", "ellipsoid.stl"}) {
    const std::string path = getGeometryDir() + "/" + name;
    if (!fs::exists(path)) continue;
    EXPECT_GT(loadMesh(path).getNumFaces(), 0) << name;
  }
}

TEST(MeshTest, MissingFileUnknownExtensionAndFolder) {
  const std::string dir = test::makeOutputDir("mesh_test_missing");
  expectError(dir + "/nothing_here.vtp", "does not exist");
  expectError(writeCase(dir, "mesh.ply", "ply\n"), "unknown mesh file extension '.ply'");
  expectError(writeCase(dir, "mesh", "x"), "has no file extension");
  fs::create_directory(dir + "/folder.vtp");
  expectError(dir + "/folder.vtp", "is a folder");
}

TEST(MeshTest, EmptyFiles) {
  const std::string dir = test::makeOutputDir("mesh_test_empty");
  for (const char* name : {"empty.vtp", "empty.obj", "empty.stl"}) {
    expectError(writeCase(dir, name, ""), "the file is empty");
  }
  expectError(writeCase(dir, "blank.vtp", "  \n\n "), "the file is empty");
}

TEST(MeshTest, GarbageBytes) {
  const std::string dir = test::makeOutputDir("mesh_test_garbage");
  std::string garbage;
  uint32_t x = 12345;
  for (int i = 0; i < 5000; ++i) {
    x = x * 1103515245u + 12345u;
    garbage.push_back(static_cast<char>(x >> 24));
  }
  expectError(writeCase(dir, "garbage.vtp", garbage), "must start with <");
  expectError(writeCase(dir, "garbage.stl", garbage), "is neither an ascii STL");
  // Simbody's OBJ reader skips lines it does not know: nothing at all.
  expectError(writeCase(dir, "garbage.obj", garbage), "holds binary data");
  expectError(writeCase(dir, "text.obj", "this is not\na mesh\n"), "holds no mesh");
}

TEST(MeshTest, TruncatedObjAndStl) {
  const std::string dir = test::makeOutputDir("mesh_test_truncated");
  const std::string obj = test::readFile(getFixture("cube.obj"));
  // Cut inside a vertex line and inside a face line.
  expectError(writeCase(dir, "cut_vertex.obj", obj.substr(0, obj.find("v 0 1 1") + 5)),
              "a vertex lists 2 coordinate(s)");
  expectError(writeCase(dir, "cut_face.obj", obj.substr(0, obj.find("f 1 3 7 5") + 5)),
              ":17: a face lists 2 vertices");
  // Inside the first facet line, a vertex line and an "endloop".
  const std::string ascii = test::readFile(getFixture("tetrahedron_ascii.stl"));
  for (size_t cut : {size_t(22), ascii.find("vertex 1 0 0", 200) + 9, ascii.rfind("endloop") + 4}) {
    expectError(writeCase(dir, "cut.stl", ascii.substr(0, cut)), "cannot read the mesh");
  }
  // Cut after a whole facet (and a blank): Simbody takes it as complete; we
  // warn. (Without the blank Simbody reports an error.)
  test::LogCapture log;
  EXPECT_EQ(loadMesh(writeCase(dir, "facets.stl", ascii.substr(0, ascii.rfind("  facet")) + " "))
                .getNumFaces(),
            3);
  EXPECT_TRUE(log.contains("has no 'endsolid' line; the file may be truncated")) << log.getText();
  const std::string binary = test::readFile(getFixture("tetrahedron_binary.stl"));
  for (size_t cut : {size_t(40), size_t(100), binary.size() - 10}) {
    expectError(writeCase(dir, "cut_binary.stl", binary.substr(0, cut)), "is neither an ascii STL");
  }
}

TEST(MeshTest, ObjFaceEntriesMustBeIndices) {
  const std::string dir = test::makeOutputDir("mesh_test_obj");
  const std::string v = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  expectError(writeCase(dir, "word.obj", v + "f 1 2 x\n"), ":4: face entry 'x' is not a vertex");
  expectError(writeCase(dir, "comment.obj", v + "f 1 2 # 3\n"), "face entry '#'");
  // Continued lines keep the number of the line they start on.
  expectError(writeCase(dir, "continued.obj", v + "f 1 \\\n 2 y\n"), ":4: face entry 'y'");
  EXPECT_EQ(loadMesh(writeCase(dir, "continued_ok.obj", v + "f 1 \\\n 2 3\n")).getNumFaces(), 1);
  EXPECT_EQ(loadMesh(writeCase(dir, "relative.obj", v + "f -3 -2 -1\n")).getFaceVertex(0, 2), 2);
}

// Found by fuzzing (fuzz/regressions/obj/vertex_with_two_signs.obj): "+-0"
// read as -0 by a check that skipped the '+', but Simbody's reader fails on
// it and overflows its message buffer with the long line that follows.
TEST(MeshTest, ObjVertexCoordinatesHaveOneSign) {
  const std::string dir = test::makeOutputDir("mesh_test_obj_signs");
  const std::string faces = "v 1 0 0\nv 0 1 0\nf 1 2 3\n";
  for (const char* bad : {"+-0", "++1", "+", "-+2"})
    expectError(
        writeCase(dir, "signs.obj",
                  std::string("v 0 0 ") + bad + "\t" + std::string(2000, 'x') + "\n" + faces),
        "vertex coordinate '" + std::string(bad) + "' is not a number");
  EXPECT_EQ(loadMesh(writeCase(dir, "one_sign.obj", "v +0.5 -0 +1e-3\n" + faces)).getNumFaces(), 1);
}

TEST(MeshTest, IndicesOutOfRange) {
  const std::string dir = test::makeOutputDir("mesh_test_range");
  const std::string v = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  expectError(writeCase(dir, "big.obj", v + "f 1 2 9\n"), "face 1 refers to vertex 8");
  expectError(writeCase(dir, "zero.obj", v + "f 0 1 2\n"), "refers to vertex -1");
  // Simbody's ascii .vtp reader does not check indices: our check does.
  const std::string vtp =
      "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\">\n<PolyData>\n"
      "<Piece NumberOfPoints=\"3\" NumberOfPolys=\"1\">\n"
      "<Points><DataArray type=\"Float32\" NumberOfComponents=\"3\" format=\"ascii\">"
      "0 0 0 1 0 0 0 1 0</DataArray></Points>\n"
      "<Polys><DataArray type=\"Int32\" Name=\"connectivity\" format=\"ascii\">0 1 7</DataArray>"
      "<DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">3</DataArray></Polys>\n"
      "</Piece>\n</PolyData>\n</VTKFile>\n";
  expectError(writeCase(dir, "big.vtp", vtp), "face 1 refers to vertex 7");
}

TEST(MeshTest, NonFiniteCoordinates) {
  const std::string dir = test::makeOutputDir("mesh_test_nan");
  // Simbody's readers reject "nan" text themselves.
  expectError(writeCase(dir, "nan.obj", "v nan 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"),
              "non-finite coordinate");
  // Binary STL: caught before Simbody (its vertex merging orders by value).
  std::string stl = test::readFile(getFixture("tetrahedron_binary.stl"));
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::memcpy(&stl[84 + 50 + 12 + 4], &nan, 4);  // facet 2, first vertex, y
  expectError(writeCase(dir, "nan.stl", stl), "facet 2 has a non-finite vertex coordinate");
}

// Simbody's own XML parser overflows the stack on deeply nested elements;
// tinyxml2 checks depth, and we parse first.
TEST(MeshTest, DeeplyNestedXmlIsAnErrorNotACrash) {
  const std::string dir = test::makeOutputDir("mesh_test_deep");
  std::string text = "<?xml version=\"1.0\"?><VTKFile type=\"PolyData\"><PolyData>";
  for (int i = 0; i < 100000; ++i) text += "<a>";
  for (int i = 0; i < 100000; ++i) text += "</a>";
  text += "</PolyData></VTKFile>";
  expectError(writeCase(dir, "deep.vtp", text), "malformed XML");
}

// The ten meshes of leg39 load, each with faces (their load time is
// bench/io_bench's BM_LoadLeg39Meshes).
TEST(MeshTest, Leg39MeshesAllLoad) {
  const std::string model = test::getSharedPath("opensim-models/Models/Leg39/leg39.osim");
  std::vector<std::string> paths;
  for (const char* name : {"sacrum.vtp", "pelvis.vtp", "l_pelvis.vtp", "femur_r.vtp", "tibia_r.vtp",
                           "fibula_R.vtp", "pat.vtp", "talus.vtp", "foot.vtp", "bofoot.vtp"}) {
    paths.push_back(findMeshFile(name, model, {getGeometryDir()}));
    ASSERT_FALSE(paths.back().empty()) << name;
  }
  int faces = 0;
  for (const std::string& p : paths) {
    const int n = loadMesh(p).getNumFaces();
    EXPECT_GT(n, 0) << p;
    faces += n;
  }
  std::cout << "[ info     ] leg39's 10 meshes: " << faces << " faces\n";
}

}  // namespace
}  // namespace kinesim
