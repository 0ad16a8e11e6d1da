#include "app/viewer/osg_model_view.h"

#include <QVBoxLayout>

#include "app/document/model_document.h"
#include "app/viewer/camera_views.h"
#include "app/viewer/osg_conversions.h"
#include "app/viewer/osg_widget.h"
#include "app/viewer/scene_style.h"

namespace kinesim {

OsgModelView::OsgModelView(ModelDocument& document, QWidget* parent)
    : ModelView(parent), document_(document), widget_(new viewer::OsgWidget(this)) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(widget_);
  setFocusProxy(widget_);

  connect(widget_, &viewer::OsgWidget::viewerCreated, this, &OsgModelView::onViewerCreated);
  connect(widget_, &viewer::OsgWidget::viewerAboutToBeDestroyed, this,
          &OsgModelView::onViewerAboutToBeDestroyed);
  connect(widget_, &viewer::OsgWidget::aboutToRenderFrame, this, &OsgModelView::syncScene);
  connect(widget_, &viewer::OsgWidget::framebufferResized, this,
          &OsgModelView::onFramebufferResized);
  connect(widget_, &viewer::OsgWidget::userInteracted, this, [this] { autoFit_ = false; });
  connect(widget_, &viewer::OsgWidget::clicked, this, &OsgModelView::onClicked);

  connect(&document_, &ModelDocument::modelChanged, this, [this] {
    modelDirty_ = true;
    requestFrame();
  });
  connect(&document_, &ModelDocument::motionChanged, this, [this] {
    markersDirty_ = true;
    requestFrame();
  });
  connect(&document_, &ModelDocument::stateChanged, this, [this] {
    poseDirty_ = true;
    requestFrame();
  });
  connect(&document_, &ModelDocument::visibilityChanged, this,
          [this](const QString& kind, int index, bool visible) {
            scene_.setItemVisible(kind.toStdString(), index, visible);
            poseDirty_ = true;  // a muscle shown again was not rerouted while hidden
            requestFrame();
          });
}

OsgModelView::~OsgModelView() {
  // The GL widget's teardown calls back into this view (to save the camera):
  // run it now, while every member is still alive, not from ~QWidget.
  delete widget_;
  widget_ = nullptr;
}

void OsgModelView::requestFrame() { widget_->update(); }

void OsgModelView::onViewerCreated() {
  viewer::SceneViewer* viewer = widget_->getSceneViewer();
  viewer->setSceneData(scene_.getRoot());
  if (savedCamera_) {
    viewer->setCameraPose(*savedCamera_);
    savedCamera_.reset();
  } else {
    fitPending_ = true;
  }
}

void OsgModelView::onViewerAboutToBeDestroyed() {
  savedCamera_ = std::make_unique<viewer::CameraPose>(widget_->getSceneViewer()->getCameraPose());
}

void OsgModelView::onFramebufferResized() {
  if (autoFit_) {
    fitPending_ = true;
    fitUsesPreset_ = true;
  }
}

void OsgModelView::syncScene() {
  if (modelDirty_) {
    scene_.rebuild(document_);  // poses everything too
    modelDirty_ = markersDirty_ = poseDirty_ = false;
    // A model opened from another file gets a fresh view; the same model
    // rebuilt (an edit) keeps the camera where the user put it.
    if (document_.getModelPath() != fittedModelPath_) {
      fittedModelPath_ = document_.getModelPath();
      fitPending_ = true;
      fitUsesPreset_ = true;
      autoFit_ = true;
    }
  }
  if (markersDirty_) {
    scene_.rebuildExperimentalMarkers(document_);
    markersDirty_ = poseDirty_ = false;
  }
  if (poseDirty_) {
    scene_.update(document_);
    poseDirty_ = false;
  }
  if (fitPending_ && widget_->getSceneViewer()) {
    fitCamera(fitUsesPreset_);
    fitPending_ = false;
  }
}

void OsgModelView::fitCamera(bool usePreset) {
  viewer::SceneViewer* viewer = widget_->getSceneViewer();
  const osg::BoundingBox box = scene_.computeModelBounds();
  if (!viewer || !box.valid()) return;
  osg::Vec3d direction, up;
  if (usePreset) {
    viewer::getPresetAxes(preset_, direction, up);
  } else {
    const viewer::CameraPose current = viewer->getCameraPose();
    direction = current.getDirection();
    up = current.up;
  }
  viewer->setCameraPose(
      viewer::fitBoxInView(box, direction, up, viewer::kFieldOfViewY, viewer->getAspectRatio()));
}

void OsgModelView::setCameraPreset(CameraPreset preset) {
  preset_ = preset;
  fitPending_ = true;
  fitUsesPreset_ = true;
  autoFit_ = true;
  syncScene();
  requestFrame();
}

void OsgModelView::fitToModel() {
  fitPending_ = true;
  // Without a viewer there is no current direction yet: the preset's.
  fitUsesPreset_ = widget_->getSceneViewer() == nullptr;
  autoFit_ = true;
  syncScene();
  requestFrame();
}

void OsgModelView::setShowMarkers(bool show) {
  scene_.setShowMarkers(show);
  requestFrame();
}

void OsgModelView::setShowMuscles(bool show) {
  scene_.setShowMuscles(show);
  poseDirty_ = true;  // hidden muscles were not rerouted
  requestFrame();
}

void OsgModelView::setShowBodyFrames(bool show) {
  scene_.setShowBodyFrames(show);
  requestFrame();
}

void OsgModelView::setShowFloor(bool show) {
  scene_.setShowFloor(show);
  requestFrame();
}

void OsgModelView::setSelection(const QString& kind, const QString& name) {
  syncScene();
  scene_.setSelection(kind.toStdString(), name.toStdString());
  requestFrame();
}

QImage OsgModelView::grabFrame() {
  // grabFramebuffer() runs paintGL, which syncs the scene first.
  return widget_->grabFramebuffer();
}

bool OsgModelView::projectToFrame(const SimTK::Vec3& pointInGround, SimTK::Vec3& pixel) {
  viewer::SceneViewer* viewer = widget_->getSceneViewer();
  if (!viewer) return false;
  syncScene();
  const osg::Vec3d w = viewer->projectToWindow(viewer::toOsg(pointInGround));
  pixel = SimTK::Vec3(w.x(), w.y(), w.z());
  return true;
}

void OsgModelView::onClicked(const QPointF& position) {
  viewer::SceneViewer* viewer = widget_->getSceneViewer();
  if (!viewer) return;
  syncScene();
  const std::optional<viewer::SceneTag> tag = viewer->pick(position.x(), position.y());
  if (!tag) return;  // empty space: the selection stays
  scene_.setSelection(tag->kind, tag->name);
  requestFrame();
  emit picked(QString::fromStdString(tag->kind), QString::fromStdString(tag->name));
}

}  // namespace kinesim
