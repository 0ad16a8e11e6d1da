// Meshes: loadMesh on the bytes saved as a .vtp, .stl or .obj (Simbody's
// loaders read from a path). An accepted mesh must keep loadMesh's promise:
// at least one vertex, finite coordinates, every face of 3 or more vertices
// with every index in range (what the viewer relies on when it draws).
#include <cmath>

#include "core/geometry/mesh.h"
#include "fuzz/fuzz_support.h"

namespace kinesim::fuzz {

namespace {

void checkMesh(const char* target, const SimTK::PolygonalMesh& mesh) {
  const int n = mesh.getNumVertices();
  check(n > 0, target, "a mesh without vertices was accepted");
  for (int v = 0; v < n; ++v) {
    const SimTK::Vec3& p = mesh.getVertexPosition(v);
    check(std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]), target,
          "a non-finite vertex was accepted");
  }
  for (int f = 0; f < mesh.getNumFaces(); ++f) {
    const int k = mesh.getNumVerticesForFace(f);
    check(k >= 3, target, "a face of fewer than 3 vertices was accepted");
    for (int i = 0; i < k; ++i) {
      const int v = mesh.getFaceVertex(f, i);
      check(v >= 0 && v < n, target, "a face index out of range was accepted");
    }
  }
}

Outcome runMesh(const char* target, const char* fileName, const uint8_t* data, size_t size) {
  const std::string path = writeScratchFile(fileName, data, size);
  return runReader(target, {fileName}, [&] { checkMesh(target, loadMesh(path)); });
}

}  // namespace

Outcome runVtp(const uint8_t* data, size_t size) { return runMesh("vtp", "input.vtp", data, size); }
Outcome runStl(const uint8_t* data, size_t size) { return runMesh("stl", "input.stl", data, size); }
Outcome runObj(const uint8_t* data, size_t size) { return runMesh("obj", "input.obj", data, size); }

}  // namespace kinesim::fuzz
