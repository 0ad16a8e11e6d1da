#include "app/viewer/screenshot.h"

#include "app/document/model_document.h"
#include "app/viewer/offscreen_renderer.h"

namespace kinesim {

bool renderModelToImage(const ModelDocument& document, const QSize& size, QImage& out,
                        QString* error, CameraPreset preset) {
  auto fail = [&](const QString& why) {
    if (error) *error = QObject::tr("Cannot render a picture of the model: %1").arg(why);
    return false;
  };
  if (!document.hasModel()) return fail(QObject::tr("no model is open."));
  OffscreenRenderer renderer(size);
  if (!renderer.isValid()) return fail(renderer.getError());
  QImage image = renderer.render(document, preset);
  if (image.isNull()) return fail(QObject::tr("drawing the frame failed."));
  out = std::move(image);
  return true;
}

}  // namespace kinesim
