// The Qt side of the OpenSceneGraph view: a QOpenGLWidget that owns a
// SceneViewer for as long as its GL context lives, draws a frame in paintGL
// (so only when Qt repaints it: after update(), never in a loop) and hands
// mouse, wheel and key input to OSG's event queue.
#pragma once

#include <memory>

#include <QOpenGLWidget>
#include <QPointF>

#include "app/viewer/scene_viewer.h"

namespace kinesim::viewer {

class OsgWidget : public QOpenGLWidget {
  Q_OBJECT
 public:
  explicit OsgWidget(QWidget* parent = nullptr);
  ~OsgWidget() override;

  // Null until the GL context exists (the widget is first shown), and again
  // after Qt destroys the context (e.g. when the widget moves to another
  // window; a new one is made when it is shown there).
  SceneViewer* getSceneViewer() const { return viewer_.get(); }
  // Framebuffer pixels per widget pixel.
  double getPixelScale() const { return devicePixelRatioF(); }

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
  QPointF toFramebuffer(const QPointF& widgetPosition) const;
  void setModifiers(Qt::KeyboardModifiers modifiers);

  std::unique_ptr<SceneViewer> viewer_;
  QPointF pressPosition_;
  bool dragged_ = false;
};

}  // namespace kinesim::viewer
