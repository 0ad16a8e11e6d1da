#include "core/geometry/mesh.h"

#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "core/geometry/simbody_loaders.h"
#include "core/geometry/vtp_reader.h"
#include "core/io/file_util.h"
#include "core/log.h"

namespace kinesim {

namespace {

namespace fs = std::filesystem;

std::string toLower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// Simbody leaves faces as the file gives them: an index out of range makes
// PolygonalMesh's accessors assert later, far from the file. Check once here
// so every mesh we hand out is safe to draw.
void checkMesh(const std::string& path, const SimTK::PolygonalMesh& mesh) {
  const int numVertices = mesh.getNumVertices();
  if (numVertices == 0) {
    throw Error(path + ": the file holds no mesh (no vertices, " +
                std::to_string(mesh.getNumFaces()) + " faces).");
  }
  // OpenSim ships .vtp files of lines only (axes.vtp, line.vtp): points
  // without faces load, and draw nothing.
  if (mesh.getNumFaces() == 0) log::debug(path + ": the mesh has vertices but no faces.");
  for (int v = 0; v < numVertices; ++v) {
    const SimTK::Vec3& p = mesh.getVertexPosition(v);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2])) {
      throw Error(path + ": vertex " + std::to_string(v + 1) +
                  " has a non-finite coordinate (NaN or infinity).");
    }
  }
  for (int f = 0; f < mesh.getNumFaces(); ++f) {
    const int n = mesh.getNumVerticesForFace(f);
    if (n < 3) {
      throw Error(path + ": face " + std::to_string(f + 1) + " has " + std::to_string(n) +
                  " vertices; a face needs at least 3.");
    }
    for (int k = 0; k < n; ++k) {
      const int v = mesh.getFaceVertex(f, k);
      if (v < 0 || v >= numVertices) {
        throw Error(path + ": face " + std::to_string(f + 1) + " refers to vertex " +
                    std::to_string(v) + " (0-based), but the mesh has " +
                    std::to_string(numVertices) + " vertices.");
      }
    }
  }
}

// A binary STL is an 80-byte header, a facet count and 50 bytes per facet;
// anything else must be an ascii STL, which starts with "solid".
void checkStlStart(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char head[84] = {};
  in.read(head, sizeof(head));
  const size_t got = static_cast<size_t>(in.gcount());
  std::error_code ec;
  const std::uintmax_t size = fs::file_size(path, ec);
  std::string binary = "a binary STL (84 bytes, then 50 per facet)";
  if (got == sizeof(head)) {
    uint32_t facets = 0;
    std::memcpy(&facets, head + 80, 4);  // little-endian, as the format is
    if (84 + 50ull * facets == size) return;
    binary = "a binary STL (its header announces " + std::to_string(facets) + " facets, " +
             std::to_string(84 + 50ull * facets) + " bytes; the file has " + std::to_string(size) +
             ")";
  }
  size_t i = 0;
  while (i < got && std::isspace(static_cast<unsigned char>(head[i]))) ++i;
  if (i == got) return;  // blank: reported as an empty file
  if (got - i >= 5 && std::memcmp(head + i, "solid", 5) == 0) return;
  throw Error(path + ": is neither an ascii STL (starting with 'solid') nor " + binary +
              "; the file is damaged or not an STL mesh.");
}

}  // namespace

SimTK::PolygonalMesh loadMesh(const std::string& path) {
  const std::string ext = toLower(fs::path(path).extension().string());
  if (ext != ".vtp" && ext != ".obj" && ext != ".stl") {
    throw Error(path + ": " +
                (ext.empty() ? std::string("has no file extension")
                             : "unknown mesh file extension '" + ext + "'") +
                "; expected .vtp, .obj or .stl.");
  }
  std::error_code ec;
  if (!fs::exists(path, ec)) throw Error(path + ": the mesh file does not exist.");
  // What each format must look like is checked on the first bytes, so a
  // wrong file of any size is refused before it is read. A .vtp's appended
  // raw data and a binary STL are binary.
  FileExpectation expect;
  expect.kind = "a " + ext + " mesh";
  if (ext == ".vtp") {
    expect.binaryAllowed = true;
    expect.startsWith = "<";
  } else if (ext == ".stl") {
    expect.binaryAllowed = true;
    checkStlStart(path);
  }
  const std::string text = readTextFile(path, expect);
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) {
    throw Error(path + ": the file is empty; expected a " + ext + " mesh.");
  }
  SimTK::PolygonalMesh mesh;
  if (ext == ".vtp") {
    mesh = readVtpMesh(path, text);
  } else if (ext == ".obj") {
    mesh = loadObjWithSimbody(path, text);
  } else {
    mesh = loadStlWithSimbody(path, text);
  }
  checkMesh(path, mesh);
  return mesh;
}

}  // namespace kinesim
