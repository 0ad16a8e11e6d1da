// createModelView (app/viewer/create_model_view.cpp) decides at run time:
// the OpenGL view under Xvfb, the placeholder when OpenGL is unavailable.
#include <gtest/gtest.h>
#include <QLabel>
#include <cstdlib>

#include "app/viewer/model_view.h"
#include "gui_render/render_support.h"

namespace kinesim {
namespace {

TEST(CreateModelViewTest, OpenGLViewUnderXvfb) {
  auto document = test::openLeg39();
  QString reason;
  EXPECT_TRUE(canCreateOpenGLView(&reason)) << reason.toStdString();
  std::unique_ptr<ModelView> view(createModelView(*document, nullptr));
  EXPECT_TRUE(view->isRendering());
}

TEST(CreateModelViewTest, PlaceholderSaysWhyAndDoesNothing) {
  auto document = test::openLeg39();
  ::setenv("KINESIM_NO_OPENGL", "1", 1);
  QString reason;
  EXPECT_FALSE(canCreateOpenGLView(&reason));
  std::unique_ptr<ModelView> view(createModelView(*document, nullptr));
  ::unsetenv("KINESIM_NO_OPENGL");
  EXPECT_FALSE(view->isRendering());
  const QLabel* label = view->findChild<QLabel*>("placeholderLabel");
  ASSERT_NE(label, nullptr);
  EXPECT_TRUE(label->text().contains("KINESIM_NO_OPENGL")) << label->text().toStdString();
  // Every call of the interface is safe.
  view->setCameraPreset(CameraPreset::Top);
  view->fitToModel();
  view->setShowMarkers(false);
  view->setShowMuscles(false);
  view->setShowBodyFrames(true);
  view->setShowFloor(false);
  view->setSelection("body", "femur_r");
  EXPECT_TRUE(view->grabFrame().isNull());
  view->show();
  document->setCoordinateValue(0, 0.1);
}

}  // namespace
}  // namespace kinesim
