// The OpenGL 3D view of a document: an OsgWindow (in a window container)
// drawing a ModelScene.
// Document signals only mark what changed and ask Qt for a repaint; the
// scene catches up once, just before the next frame, so many changes
// between two frames (a slider drag, a 60 Hz playback timer) cost one
// update and one frame.
#pragma once

#include <QPointF>
#include <QString>

#include <SimTKcommon.h>

#include "app/viewer/model_scene.h"
#include "app/viewer/model_view.h"

namespace kinesim {

namespace viewer {
class OsgWindow;
struct CameraPose;
}  // namespace viewer

class OsgModelView : public ModelView {
  Q_OBJECT
 public:
  OsgModelView(ModelDocument& document, QWidget* parent);
  ~OsgModelView() override;

  bool isRendering() const override { return true; }
  void setCameraPreset(CameraPreset preset) override;
  void fitToModel() override;
  void setShowMarkers(bool show) override;
  void setShowMuscles(bool show) override;
  void setShowBodyFrames(bool show) override;
  void setShowFloor(bool show) override;
  void setSelection(const QString& kind, const QString& name) override;
  // Draws a fresh frame and returns it (empty before the view is first
  // shown and exposed: the GL context does not exist yet).
  QImage grabFrame() override;

  // Where a point in ground appears in grabFrame()'s image (pixels from the
  // top left; the depth in z, 0 near to 1 far). Null before first shown.
  bool projectToFrame(const SimTK::Vec3& pointInGround, SimTK::Vec3& pixel);
  // The GL window (for tests and the bench: frameSwapped, input).
  viewer::OsgWindow* getGLWindow() const { return window_; }

 private:
  void onViewerCreated();
  void onViewerAboutToBeDestroyed();
  void onFramebufferResized();
  void onClicked(const QPointF& position);
  // Brings the scene up to date with the document and applies a pending
  // camera fit.
  void syncScene();
  void fitCamera(bool usePreset);
  void fitCameraTo(const osg::BoundingBox& box, bool usePreset);
  void requestFrame();

  ModelDocument& document_;
  viewer::ModelScene scene_;
  viewer::OsgWindow* window_ = nullptr;  // owned by its container
  bool modelDirty_ = true;
  bool markersDirty_ = false;
  bool poseDirty_ = false;
  CameraPreset preset_ = CameraPreset::Front;
  // A fit asked for before the viewer existed, or a new model.
  bool fitPending_ = true;
  bool fitUsesPreset_ = true;
  // Until the user moves the camera, resizing the view refits the model.
  bool autoFit_ = true;
  QString fittedModelPath_;
  std::unique_ptr<viewer::CameraPose> savedCamera_;  // across a context loss
};

}  // namespace kinesim
