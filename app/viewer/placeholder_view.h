// The view used when no OpenGL context can be made (QT_QPA_PLATFORM=offscreen,
// a remote session without GL): a label saying why, in the 3D view's place,
// so that the rest of the window works as usual.
#pragma once

#include "app/viewer/model_view.h"

namespace kinesim {

class PlaceholderView : public ModelView {
  Q_OBJECT
 public:
  PlaceholderView(const QString& reason, QWidget* parent);

  bool isRendering() const override { return false; }
  void setCameraPreset(CameraPreset) override {}
  void fitToModel() override {}
  void setShowMarkers(bool) override {}
  void setShowMuscles(bool) override {}
  void setShowBodyFrames(bool) override {}
  void setShowFloor(bool) override {}
  QImage grabFrame() override { return QImage(); }
};

}  // namespace kinesim
