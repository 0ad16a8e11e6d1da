// Mesh conversion and caching of app/viewer/mesh_geometry.h.
#include <gtest/gtest.h>
#include <filesystem>

#include "app/viewer/mesh_geometry.h"
#include "support/test_paths.h"

namespace kinesim::viewer {
namespace {

TEST(MeshGeometryTest, BrickBecomesTrianglesWithOutwardNormals) {
  const SimTK::PolygonalMesh brick = SimTK::PolygonalMesh::createBrickMesh(SimTK::Vec3(1, 2, 3));
  osg::ref_ptr<osg::Geometry> g = makeMeshGeometry(brick);
  ASSERT_TRUE(g.valid());
  const auto* v = dynamic_cast<const osg::Vec3Array*>(g->getVertexArray());
  const auto* n = dynamic_cast<const osg::Vec3Array*>(g->getNormalArray());
  ASSERT_EQ(static_cast<int>(v->size()), brick.getNumVertices());
  ASSERT_EQ(n->size(), v->size());
  int triangles = 0;
  for (int f = 0; f < brick.getNumFaces(); ++f) triangles += brick.getNumVerticesForFace(f) - 2;
  EXPECT_EQ(static_cast<int>(g->getPrimitiveSet(0)->getNumIndices()), 3 * triangles);
  for (size_t i = 0; i < v->size(); ++i) {
    EXPECT_NEAR((*n)[i].length(), 1, 1e-6);
    EXPECT_GT((*n)[i] * (*v)[i], 0) << "vertex " << i;  // the brick is centred on the origin
  }
}

TEST(MeshGeometryTest, MeshWithoutFacesGivesNothing) {
  SimTK::PolygonalMesh points;
  points.addVertex(SimTK::Vec3(0));
  EXPECT_FALSE(makeMeshGeometry(points).valid());
}

TEST(MeshGeometryTest, CacheReadsEachFileOnce) {
  MeshCache cache;
  const std::string path = test::getSourcePath("models/leg39/Geometry/femur_r.vtp");
  std::string error;
  osg::ref_ptr<osg::Geometry> first = cache.getGeometry(path, &error);
  ASSERT_TRUE(first.valid()) << error;
  EXPECT_EQ(cache.getGeometry(path, &error).get(), first.get());
}

TEST(MeshGeometryTest, CacheReportsUnreadableFile) {
  MeshCache cache;
  std::string error;
  EXPECT_FALSE(cache.getGeometry("/nonexistent/bone.vtp", &error).valid());
  EXPECT_NE(error.find("bone.vtp"), std::string::npos) << error;
}

}  // namespace
}  // namespace kinesim::viewer
