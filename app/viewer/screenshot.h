// Pictures of a model without a window (`kinesim --screenshot out.png
// model.osim`, the README's picture, rendering tests): the document's model
// in its current pose, drawn offscreen and fitted to the image.
#pragma once

#include <QImage>
#include <QSize>
#include <QString>

#include "app/viewer/model_view.h"

namespace kinesim {

class ModelDocument;

// Renders the document's current model, pose, muscles and markers into
// `out` (size pixels, opaque RGB32), seen from `preset` and fitted to the
// model. Needs a QGuiApplication (or QApplication) and a platform with
// OpenGL (xcb; run under xvfb-run on a machine without a display); never
// shows a window. Returns false with the reason in `error` when no OpenGL
// context can be made or there is no model.
bool renderModelToImage(const ModelDocument& document, const QSize& size, QImage& out,
                        QString* error, CameraPreset preset = CameraPreset::Front);

}  // namespace kinesim
