// View presets and the fit of app/viewer/camera_views.h: a fitted box lies
// inside the view and fills it along its tighter direction.
#include <gtest/gtest.h>
#include <cmath>

#include <osg/Matrixd>

#include "app/viewer/camera_views.h"

namespace kinesim::viewer {
namespace {

// The box corners in normalized device coordinates of the pose's view.
void getCornerExtents(const osg::BoundingBox& box, const CameraPose& pose, double fovy,
                      double aspect, double& maxX, double& maxY) {
  const osg::Matrixd view = osg::Matrixd::lookAt(pose.eye, pose.center, pose.up);
  const osg::Matrixd projection = osg::Matrixd::perspective(fovy, aspect, 0.01, 100);
  maxX = maxY = 0;
  for (unsigned i = 0; i < 8; ++i) {
    const osg::Vec3d ndc = osg::Vec3d(box.corner(i)) * view * projection;
    maxX = std::max(maxX, std::fabs(ndc.x()));
    maxY = std::max(maxY, std::fabs(ndc.y()));
  }
}

TEST(CameraViewsTest, FitPutsTheBoxJustInsideTheView) {
  const osg::BoundingBox box(-0.2f, -1.0f, -0.15f, 0.2f, 0.1f, 0.25f);
  for (CameraPreset preset : {CameraPreset::Front, CameraPreset::Side, CameraPreset::Top}) {
    for (double aspect : {0.6, 1.0, 1.25, 2.0}) {
      osg::Vec3d direction, up;
      getPresetAxes(preset, direction, up);
      const CameraPose pose = fitBoxInView(box, direction, up, 30, aspect, 1.1);
      EXPECT_NEAR((pose.getDirection() - direction).length(), 0, 1e-12);
      EXPECT_NEAR((pose.center - osg::Vec3d(box.center())).length(), 0, 1e-6);
      double x = 0, y = 0;
      getCornerExtents(box, pose, 30, aspect, x, y);
      EXPECT_LE(x, 1 / 1.1 + 1e-9);
      EXPECT_LE(y, 1 / 1.1 + 1e-9);
      // Tight along one direction: no wasted zoom.
      EXPECT_NEAR(std::max(x, y), 1 / 1.1, 1e-6);
    }
  }
}

TEST(CameraViewsTest, PresetsLookAlongOpenSimAxes) {
  osg::Vec3d d, up;
  getPresetAxes(CameraPreset::Front, d, up);
  EXPECT_EQ(d, osg::Vec3d(-1, 0, 0));  // the model faces +x, towards the camera
  EXPECT_EQ(up, osg::Vec3d(0, 1, 0));
  getPresetAxes(CameraPreset::Side, d, up);
  EXPECT_EQ(d, osg::Vec3d(0, 0, -1));  // from the model's right (+z)
  getPresetAxes(CameraPreset::Top, d, up);
  EXPECT_EQ(d, osg::Vec3d(0, -1, 0));
  EXPECT_EQ(up, osg::Vec3d(1, 0, 0));
}

TEST(CameraViewsTest, EmptyBoxGivesAUsablePose) {
  const CameraPose pose =
      fitBoxInView(osg::BoundingBox(), osg::Vec3d(-1, 0, 0), osg::Vec3d(0, 1, 0), 30, 1.0);
  EXPECT_GT((pose.eye - pose.center).length(), 0);
}

}  // namespace
}  // namespace kinesim::viewer
