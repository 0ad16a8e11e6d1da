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
  // Highlights an item (kind and name as in picked(), e.g. chosen in the
  // navigator); an unknown or empty name clears the highlight. Picking in
  // the view highlights by itself.
  virtual void setSelection(const QString& kind, const QString& name) {
    Q_UNUSED(kind);
    Q_UNUSED(name);
  }
  // Renders the current scene into an image (empty for the placeholder).
  virtual QImage grabFrame() = 0;

 signals:
  // The user clicked a bone, marker or muscle: its kind ("body", "marker",
  // "muscle", or "experimentalMarker" for a marker of the loaded .trc) and
  // name. A click on empty space emits nothing.
  void picked(const QString& kind, const QString& name);
};

// Whether the OpenGL view can be made here; if not, `reason` says why
// (the offscreen platform, no context, KINESIM_NO_OPENGL set).
bool canCreateOpenGLView(QString* reason = nullptr);

// Decides at run time whether an OpenGL view can be made: the OSG view, or a
// placeholder that shows the reason.
ModelView* createModelView(ModelDocument& document, QWidget* parent);

}  // namespace kinesim
