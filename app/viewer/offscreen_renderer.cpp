#include "app/viewer/offscreen_renderer.h"

#include <QGuiApplication>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QOpenGLFramebufferObject>
#include <QOpenGLFunctions>

#include "app/document/model_document.h"
#include "app/viewer/camera_views.h"
#include "app/viewer/scene_style.h"

namespace kinesim {

OffscreenRenderer::OffscreenRenderer(const QSize& size)
    : size_(size),
      context_(std::make_unique<QOpenGLContext>()),
      surface_(std::make_unique<QOffscreenSurface>()) {
  if (size.isEmpty()) {
    error_ = QObject::tr("the image size %1x%2 is empty.").arg(size.width()).arg(size.height());
    return;
  }
  // Qt's default format: a compatibility context, as OSG's fixed-function
  // build needs.
  if (!context_->create()) {
    error_ = QObject::tr("no OpenGL context could be created (platform '%1').")
                 .arg(QGuiApplication::platformName());
    return;
  }
  surface_->setFormat(context_->format());
  surface_->create();
  if (!surface_->isValid() || !context_->makeCurrent(surface_.get())) {
    error_ = QObject::tr("the OpenGL context cannot be made current offscreen.");
    return;
  }
  QOpenGLFramebufferObjectFormat format;
  format.setAttachment(QOpenGLFramebufferObject::CombinedDepthStencil);
  framebuffer_ = std::make_unique<QOpenGLFramebufferObject>(size, format);
  if (!framebuffer_->isValid()) {
    error_ =
        QObject::tr("no %1x%2 framebuffer could be made.").arg(size.width()).arg(size.height());
    framebuffer_.reset();
    context_->doneCurrent();
    return;
  }
  viewer_ = std::make_unique<viewer::SceneViewer>(size.width(), size.height());
  viewer_->setSceneData(scene_.getRoot());
  context_->doneCurrent();
}

OffscreenRenderer::~OffscreenRenderer() {
  if (!viewer_) return;
  // OSG and the framebuffer release GL objects: their context must be
  // current.
  context_->makeCurrent(surface_.get());
  viewer_.reset();
  framebuffer_.reset();
  context_->doneCurrent();
}

QImage OffscreenRenderer::render(const ModelDocument& document, CameraPreset preset) {
  if (!viewer_ || !context_->makeCurrent(surface_.get())) return QImage();
  scene_.rebuild(document);
  osg::Vec3d direction, up;
  viewer::getPresetAxes(preset, direction, up);
  viewer_->setCameraPose(viewer::fitBoxInView(scene_.computeModelBounds(), direction, up,
                                              viewer::kFieldOfViewY, viewer_->getAspectRatio()));
  viewer_->renderFrame(framebuffer_->handle());
  context_->functions()->glFinish();
  QImage image = framebuffer_->toImage().convertToFormat(QImage::Format_RGB32);
  context_->doneCurrent();
  return image;
}

}  // namespace kinesim
