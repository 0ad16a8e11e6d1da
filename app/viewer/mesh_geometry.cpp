#include "app/viewer/mesh_geometry.h"

#include <filesystem>
#include <system_error>

#include "core/geometry/mesh.h"

namespace kinesim::viewer {

namespace {

osg::Vec3 toOsg(const SimTK::Vec3& v) {
  return osg::Vec3(static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2]));
}

long long getModifiedTime(const std::string& path) {
  std::error_code ec;
  const auto t = std::filesystem::last_write_time(path, ec);
  return ec ? 0 : static_cast<long long>(t.time_since_epoch().count());
}

}  // namespace

osg::ref_ptr<osg::Geometry> makeMeshGeometry(const SimTK::PolygonalMesh& mesh) {
  const int numVertices = mesh.getNumVertices();
  osg::ref_ptr<osg::Vec3Array> vertices = new osg::Vec3Array(numVertices);
  for (int v = 0; v < numVertices; ++v) (*vertices)[v] = toOsg(mesh.getVertexPosition(v));

  osg::ref_ptr<osg::DrawElementsUInt> triangles = new osg::DrawElementsUInt(GL_TRIANGLES);
  // Accumulated in double: thousands of small faces meet at some vertices.
  std::vector<SimTK::Vec3> normalSums(numVertices, SimTK::Vec3(0));
  for (int f = 0; f < mesh.getNumFaces(); ++f) {
    const int n = mesh.getNumVerticesForFace(f);
    const int first = mesh.getFaceVertex(f, 0);
    const SimTK::Vec3& p0 = mesh.getVertexPosition(first);
    for (int k = 1; k + 1 < n; ++k) {
      const int b = mesh.getFaceVertex(f, k);
      const int c = mesh.getFaceVertex(f, k + 1);
      triangles->push_back(first);
      triangles->push_back(b);
      triangles->push_back(c);
      // The cross product's length is twice the triangle's area: the
      // weighting comes for free.
      const SimTK::Vec3 areaNormal =
          SimTK::cross(mesh.getVertexPosition(b) - p0, mesh.getVertexPosition(c) - p0);
      normalSums[first] += areaNormal;
      normalSums[b] += areaNormal;
      normalSums[c] += areaNormal;
    }
  }
  if (triangles->empty()) return nullptr;

  osg::ref_ptr<osg::Vec3Array> normals = new osg::Vec3Array(numVertices);
  for (int v = 0; v < numVertices; ++v) {
    const double length = normalSums[v].norm();
    (*normals)[v] = length > 0 ? toOsg(normalSums[v] / length) : osg::Vec3(0, 1, 0);
  }

  osg::ref_ptr<osg::Geometry> geometry = new osg::Geometry;
  geometry->setVertexArray(vertices);
  geometry->setNormalArray(normals, osg::Array::BIND_PER_VERTEX);
  geometry->addPrimitiveSet(triangles);
  // Static data: vertex buffer objects, drawn without per-frame uploads.
  geometry->setUseDisplayList(false);
  geometry->setUseVertexBufferObjects(true);
  return geometry;
}

osg::ref_ptr<osg::Geometry> MeshCache::getGeometry(const std::string& path, std::string* error) {
  const long long modified = getModifiedTime(path);
  auto it = entries_.find(path);
  if (it == entries_.end() || it->second.modified != modified) {
    Entry entry;
    entry.modified = modified;
    try {
      entry.geometry = makeMeshGeometry(loadMesh(path));
      if (!entry.geometry) entry.error = path + ": the mesh has no faces to draw.";
    } catch (const std::exception& e) {
      entry.error = e.what();
    }
    it = entries_.insert_or_assign(path, std::move(entry)).first;
  }
  if (!it->second.geometry && error) *error = it->second.error;
  return it->second.geometry;
}

}  // namespace kinesim::viewer
