// renderModelToImage (app/viewer/screenshot.h) and the offscreen renderer
// behind it: a picture of leg39 with no window shown, bones where the
// femur and tibia project. Saves <build>/test_outputs/gui_render/screenshot/<Suite.Test>/.
#include <gtest/gtest.h>
#include <QWindow>
#include <cmath>

#include "app/viewer/offscreen_renderer.h"
#include "app/viewer/osg_conversions.h"
#include "app/viewer/screenshot.h"
#include "gui_render/render_support.h"

namespace kinesim {
namespace {

QPoint projectWith(const OffscreenRenderer& renderer, const SimTK::Vec3& p) {
  const osg::Vec3d w = renderer.getSceneViewer()->projectToWindow(viewer::toOsg(p));
  return QPoint(static_cast<int>(std::floor(w.x())), static_cast<int>(std::floor(w.y())));
}

TEST(ScreenshotTest, Leg39PictureHasBonesWhereFemurAndTibiaProject) {
  const std::string dir = test::makeOutputDir("gui_render/screenshot");
  auto document = test::openLeg39();
  const QSize size(600, 800);

  OffscreenRenderer renderer(size);
  ASSERT_TRUE(renderer.isValid()) << renderer.getError().toStdString();
  // Bones alone first: in front, muscles run over the femur's shaft.
  renderer.updScene().setShowMuscles(false);
  renderer.updScene().setShowMarkers(false);
  const QImage bones = renderer.render(*document, CameraPreset::Front);
  ASSERT_EQ(bones.size(), size);
  bones.save(QString::fromStdString(dir + "/leg39_bones.png"));
  const QPoint femur = projectWith(renderer, test::getShaftCentre(test::getMeshVerticesInGround(
                                                 *document, "femur_r", "femur_r.vtp")));
  const QPoint tibia = projectWith(renderer, test::getShaftCentre(test::getMeshVerticesInGround(
                                                 *document, "tibia_r", "tibia_r.vtp")));
  EXPECT_TRUE(test::nearPixel(bones, femur, test::isBone)) << test::describePixel(bones, femur);
  EXPECT_TRUE(test::nearPixel(bones, tibia, test::isBone)) << test::describePixel(bones, tibia);
  // The top corners are far from the model: background.
  for (const QPoint& corner : {QPoint(0, 0), QPoint(size.width() - 1, 0)})
    EXPECT_TRUE(test::isBackground(bones.pixel(corner))) << test::describePixel(bones, corner);

  // The public function draws everything (muscles, markers), exactly as the
  // renderer does, and shows no window.
  renderer.updScene().setShowMuscles(true);
  renderer.updScene().setShowMarkers(true);
  const QImage everything = renderer.render(*document, CameraPreset::Front);
  QImage picture;
  QString error;
  ASSERT_TRUE(renderModelToImage(*document, size, picture, &error)) << error.toStdString();
  const std::string path = dir + "/leg39.png";
  ASSERT_TRUE(picture.save(QString::fromStdString(path)));
  EXPECT_EQ(picture, everything);
  EXPECT_GT(test::countPixels(picture, test::isMuscleBlue), 300);  // default activation 0.05
  EXPECT_GT(test::countPixels(picture, test::isModelMarker), 300);
  for (const QWindow* window : QGuiApplication::topLevelWindows())
    EXPECT_FALSE(window->isVisible()) << window->objectName().toStdString();
  // Written as a PNG that reads back the same.
  const QImage reread(QString::fromStdString(path));
  EXPECT_EQ(reread.convertToFormat(QImage::Format_RGB32), picture);
}

TEST(ScreenshotTest, FailsWithReasonWithoutModel) {
  test::ensureApplication();
  ModelDocument empty;
  QImage picture;
  QString error;
  EXPECT_FALSE(renderModelToImage(empty, QSize(100, 100), picture, &error));
  EXPECT_TRUE(error.contains("no model")) << error.toStdString();
  EXPECT_TRUE(picture.isNull());
}

TEST(ScreenshotTest, FailsWithReasonForEmptySize) {
  auto document = test::openLeg39();
  QImage picture;
  QString error;
  EXPECT_FALSE(renderModelToImage(*document, QSize(0, 10), picture, &error));
  EXPECT_TRUE(error.contains("empty")) << error.toStdString();
}

}  // namespace
}  // namespace kinesim
