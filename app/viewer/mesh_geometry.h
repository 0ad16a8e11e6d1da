// Bone meshes as OpenSceneGraph geometry: a SimTK::PolygonalMesh becomes
// triangles with smooth per-vertex normals, and each mesh file is read once
// per scene however many bodies show it or however often the model is
// rebuilt.
#pragma once

#include <map>
#include <string>

#include <osg/Geometry>
#include <osg/ref_ptr>

#include <SimTKcommon.h>

namespace kinesim::viewer {

// Polygons are split into triangle fans. A vertex's normal is the
// area-weighted mean of its faces' normals (meshes rarely carry usable
// normals through PolygonalMesh). Returns null for a mesh without faces.
osg::ref_ptr<osg::Geometry> makeMeshGeometry(const SimTK::PolygonalMesh& mesh);

class MeshCache {
 public:
  // The geometry of a mesh file, loaded on first use (and again if the file
  // changed on disk). On failure returns null and sets `error`; the failure
  // is remembered so a broken file is not re-read every rebuild.
  osg::ref_ptr<osg::Geometry> getGeometry(const std::string& path, std::string* error);
  void clear() { entries_.clear(); }

 private:
  struct Entry {
    long long modified = 0;
    osg::ref_ptr<osg::Geometry> geometry;
    std::string error;
  };
  std::map<std::string, Entry> entries_;
};

}  // namespace kinesim::viewer
