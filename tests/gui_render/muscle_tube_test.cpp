// The muscle tube of app/viewer/muscle_tube.h: activation colours and the
// tube's shape around its path.
#include <gtest/gtest.h>

#include "app/viewer/muscle_tube.h"

namespace kinesim::viewer {
namespace {

TEST(MuscleTubeTest, ActivationColourRunsFromBlueToRed) {
  EXPECT_EQ(getActivationColor(0), osg::Vec4(0, 0, 1, 1));
  EXPECT_EQ(getActivationColor(1), osg::Vec4(1, 0, 0, 1));
  EXPECT_EQ(getActivationColor(0.5), osg::Vec4(0.5f, 0, 0.5f, 1));
  EXPECT_EQ(getActivationColor(-1), getActivationColor(0));
  EXPECT_EQ(getActivationColor(2), getActivationColor(1));
}

TEST(MuscleTubeTest, RingsSurroundThePathAtTheRadius) {
  MuscleTube tube(0.01, 8);
  // A bent path with a repeated point (skipped).
  const std::vector<SimTK::Vec3> path = {{0, 0, 0}, {0, -0.2, 0}, {0, -0.2, 0}, {0.1, -0.3, 0}};
  tube.setPath(path);
  const auto* v = dynamic_cast<const osg::Vec3Array*>(tube.getGeometry()->getVertexArray());
  const auto* n = dynamic_cast<const osg::Vec3Array*>(tube.getGeometry()->getNormalArray());
  ASSERT_NE(v, nullptr);
  ASSERT_EQ(v->size(), 3u * 8u);
  ASSERT_EQ(n->size(), v->size());
  const std::vector<osg::Vec3> centres = {{0, 0, 0}, {0, -0.2f, 0}, {0.1f, -0.3f, 0}};
  for (size_t i = 0; i < v->size(); ++i) {
    const osg::Vec3 radial = (*v)[i] - centres[i / 8];
    EXPECT_NEAR(radial.length(), 0.01, 1e-6);
    EXPECT_NEAR(((*n)[i] - radial / radial.length()).length(), 0, 1e-5);  // outward normals
  }
  EXPECT_EQ(tube.getGeometry()->getPrimitiveSet(0)->getNumIndices(), 2u * 8u * 6u);
}

TEST(MuscleTubeTest, FewerThanTwoPointsDrawNothing) {
  MuscleTube tube(0.01, 8);
  tube.setPath({{0, 0, 0}, {0, 0, 0}});
  EXPECT_EQ(tube.getGeometry()->getVertexArray()->getNumElements(), 0u);
  EXPECT_EQ(tube.getGeometry()->getPrimitiveSet(0)->getNumIndices(), 0u);
}

TEST(MuscleTubeTest, ColourIsOneOverallValue) {
  MuscleTube tube(0.01, 8);
  tube.setColor(getActivationColor(1));
  const auto* c = dynamic_cast<const osg::Vec4Array*>(tube.getGeometry()->getColorArray());
  ASSERT_NE(c, nullptr);
  ASSERT_EQ(c->size(), 1u);
  EXPECT_EQ((*c)[0], osg::Vec4(1, 0, 0, 1));
}

}  // namespace
}  // namespace kinesim::viewer
