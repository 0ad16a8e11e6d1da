// An OpenSceneGraph view that draws into a framebuffer object of its own
// OpenGL context on an offscreen surface: no window is ever shown. Used
// for screenshots; tests use it to project points into its images.
#pragma once

#include <memory>

#include <QImage>
#include <QSize>
#include <QString>

#include "app/viewer/model_scene.h"
#include "app/viewer/model_view.h"
#include "app/viewer/scene_viewer.h"

class QOffscreenSurface;
class QOpenGLContext;
class QOpenGLFramebufferObject;

namespace kinesim {

class ModelDocument;

class OffscreenRenderer {
 public:
  // Makes the context, surface and framebuffer; check isValid().
  explicit OffscreenRenderer(const QSize& size);
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  bool isValid() const { return viewer_ != nullptr; }
  const QString& getError() const { return error_; }

  // Rebuilds the scene from the document, fits the camera from `preset` and
  // draws one frame (empty image if !isValid()).
  QImage render(const ModelDocument& document, CameraPreset preset);
  viewer::ModelScene& updScene() { return scene_; }
  // The camera of the last render (null if !isValid()).
  const viewer::SceneViewer* getSceneViewer() const { return viewer_.get(); }

 private:
  QSize size_;
  QString error_;
  std::unique_ptr<QOpenGLContext> context_;
  std::unique_ptr<QOffscreenSurface> surface_;
  std::unique_ptr<QOpenGLFramebufferObject> framebuffer_;
  viewer::ModelScene scene_;
  std::unique_ptr<viewer::SceneViewer> viewer_;
};

}  // namespace kinesim
