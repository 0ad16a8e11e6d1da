#include "core/geometry/mesh.h"

#include <cctype>
#include <cmath>
#include <filesystem>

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
  const std::string text = readTextFile(path);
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
