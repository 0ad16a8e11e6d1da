// The Qt side of the OpenSceneGraph view: a QOpenGLWindow (the view embeds
// it with QWidget::createWindowContainer) that owns a SceneViewer for as
// long as its GL context lives, draws a frame in paintGL (so only when Qt
// repaints it: after update(), never in a loop) and hands mouse, wheel and
// key input to OSG's event queue.
//
// A window rather than a QOpenGLWidget, for speed: a QOpenGLWidget draws
// into a texture that Qt then composes into the top-level window, which
// costs about 90 ms per 1280x1024 frame under Mesa's llvmpipe (measured:
// docs/performance.md); a QOpenGLWindow draws straight into its window
// (12 ms for the same clear and swap).
#pragma once

#include <memory>

#include <QImage>
#include <QOpenGLWindow>
#include <QPointF>

#include "app/viewer/scene_viewer.h"

namespace kinesim::viewer {

class OsgWindow : public QOpenGLWindow {
  Q_OBJECT
 public:
  OsgWindow();
  ~OsgWindow() override;

  // Null until the GL context exists (the window is first exposed), and
  // again after Qt destroys the context.
  SceneViewer* getSceneViewer() const { return viewer_.get(); }
  // Draws a frame now and reads it back (null before the window is first
  // exposed). QOpenGLWindow::grabFramebuffer() alone would read the back
  // buffer after a swap, whose contents are undefined.
  QImage renderToImage();
  // Framebuffer pixels per window pixel.
  double getPixelScale() const { return devicePixelRatio(); }

 signals:
  // Each with the GL context current.
  void viewerCreated();
  void viewerAboutToBeDestroyed();
  void aboutToRenderFrame();
  // The framebuffer was resized (after the viewer's camera was).
  void framebufferResized();
  // The user pressed a button, scrolled or typed: the camera may move.
  void userInteracted();
  // A left click without a drag, in framebuffer pixels.
  void clicked(const QPointF& position);

 protected:
  void initializeGL() override;
  void resizeGL(int width, int height) override;
  void paintGL() override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;
  void keyReleaseEvent(QKeyEvent* event) override;

 private:
  void destroyViewer();
  QPointF toFramebuffer(const QPointF& windowPosition) const;
  void setModifiers(Qt::KeyboardModifiers modifiers);

  std::unique_ptr<SceneViewer> viewer_;
  QPointF pressPosition_;
  bool dragged_ = false;
};

}  // namespace kinesim::viewer
