// The 3D view of the document's model. createModelView returns the
// OpenSceneGraph view, or a placeholder widget when no OpenGL context can be
// made (e.g. QT_QPA_PLATFORM=offscreen), so the rest of the window works.
#pragma once

#include <QImage>
#include <QString>
#include <QWidget>

namespace kinesim {

class ModelDocument;

enum class CameraPreset { Front, Side, Top };

// What the shell asks of the view; both the GL view and the placeholder
// implement it.
class ModelView : public QWidget {
  Q_OBJECT
 public:
  using QWidget::QWidget;
  virtual bool isRendering() const = 0;  // false for the placeholder
  virtual void setCameraPreset(CameraPreset preset) = 0;
  virtual void fitToModel() = 0;
  virtual void setShowMarkers(bool show) = 0;
  virtual void setShowMuscles(bool show) = 0;
  virtual void setShowBodyFrames(bool show) = 0;
  virtual void setShowFloor(bool show) = 0;
  // Renders the current scene into an image (empty for the placeholder).
  virtual QImage grabFrame() = 0;

 signals:
  // The user clicked a bone, marker or muscle: its kind ("body", "marker",
  // "muscle") and name.
  void picked(const QString& kind, const QString& name);
};

// Decides at run time whether an OpenGL view can be made.
ModelView* createModelView(ModelDocument& document, QWidget* parent);

}  // namespace kinesim
