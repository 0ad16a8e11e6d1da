#include "app/viewer/osg_model_view.h"

#include <QVBoxLayout>

#include "app/document/model_document.h"
#include "app/viewer/camera_views.h"
#include "app/viewer/osg_conversions.h"
#include "app/viewer/osg_window.h"
#include "app/viewer/scene_style.h"

namespace kinesim {

OsgModelView::OsgModelView(ModelDocument& document, QWidget* parent)
    : ModelView(parent), document_(document), window_(new viewer::OsgWindow) {
  // The container owns the window and shows it inside this widget.
  QWidget* container = QWidget::createWindowContainer(window_, this);
  container->setFocusPolicy(Qt::ClickFocus);
  container->setMinimumSize(64, 64);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(container);
  setFocusProxy(container);

  connect(window_, &viewer::OsgWindow::viewerCreated, this, &OsgModelView::onViewerCreated);
  connect(window_, &viewer::OsgWindow::viewerAboutToBeDestroyed, this,
          &OsgModelView::onViewerAboutToBeDestroyed);
  connect(window_, &viewer::OsgWindow::aboutToRenderFrame, this, &OsgModelView::syncScene);
  connect(window_, &viewer::OsgWindow::framebufferResized, this,
          &OsgModelView::onFramebufferResized);
  connect(window_, &viewer::OsgWindow::userInteracted, this, [this] { autoFit_ = false; });
  connect(window_, &viewer::OsgWindow::clicked, this, &OsgModelView::onClicked);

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
  // The GL window's teardown calls back into this view (to save the
  // camera): run it now, while every member is still alive, not from the
  // container's destructor.
  delete window_;
  window_ = nullptr;
}

void OsgModelView::requestFrame() { window_->update(); }

void OsgModelView::onViewerCreated() {
  viewer::SceneViewer* viewer = window_->getSceneViewer();
  viewer->setSceneData(scene_.getRoot());
  if (savedCamera_) {
    viewer->setCameraPose(*savedCamera_);
    savedCamera_.reset();
  } else {
    fitPending_ = true;
  }
}

void OsgModelView::onViewerAboutToBeDestroyed() {
  savedCamera_ = std::make_unique<viewer::CameraPose>(window_->getSceneViewer()->getCameraPose());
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
    scene_.surveyPoses(document_);
    markersDirty_ = poseDirty_ = false;
    // A motion can carry the model far from where it stood (leg39's IK
    // lowers it by 1.1 m): look at where it moves, from the same side.
    if (document_.hasMotion() && window_->getSceneViewer())
      fitCameraTo(scene_.getReachBounds(), false);
  }
  if (poseDirty_) {
    scene_.update(document_);
    poseDirty_ = false;
  }
  if (fitPending_ && window_->getSceneViewer()) {
    fitCamera(fitUsesPreset_);
    fitPending_ = false;
  }
}

void OsgModelView::fitCamera(bool usePreset) {
  fitCameraTo(scene_.computeModelBounds(), usePreset);
}

void OsgModelView::fitCameraTo(const osg::BoundingBox& box, bool usePreset) {
  viewer::SceneViewer* viewer = window_->getSceneViewer();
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
  fitUsesPreset_ = window_->getSceneViewer() == nullptr;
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
  // The frame is drawn through paintGL, which syncs the scene first.
  return window_->renderToImage();
}

bool OsgModelView::projectToFrame(const SimTK::Vec3& pointInGround, SimTK::Vec3& pixel) {
  viewer::SceneViewer* viewer = window_->getSceneViewer();
  if (!viewer) return false;
  syncScene();
  const osg::Vec3d w = viewer->projectToWindow(viewer::toOsg(pointInGround));
  pixel = SimTK::Vec3(w.x(), w.y(), w.z());
  return true;
}

void OsgModelView::onClicked(const QPointF& position) {
  viewer::SceneViewer* viewer = window_->getSceneViewer();
  if (!viewer) return;
  syncScene();
  const std::optional<viewer::SceneTag> tag = viewer->pick(position.x(), position.y());
  if (!tag) return;  // empty space: the selection stays
  scene_.setSelection(tag->kind, tag->name);
  requestFrame();
  emit picked(QString::fromStdString(tag->kind), QString::fromStdString(tag->name));
}

}  // namespace kinesim
