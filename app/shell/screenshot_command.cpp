#include "app/shell/screenshot_command.h"

#include <QImage>
#include <QSaveFile>

#include "app/document/model_document.h"
#include "app/shell/file_kinds.h"
#include "app/viewer/screenshot.h"
#include "core/log.h"

namespace kinesim {

namespace {
bool openInputs(ModelDocument& document, const QStringList& files) {
  QString error;
  for (const QString& f : sortForOpening(files)) {
    bool ok = false;
    switch (getFileKind(f)) {
      case FileKind::Model:
        ok = document.openModel(f, &error);
        break;
      case FileKind::Motion:
        ok = document.loadMotion(f, &error);
        break;
      case FileKind::Markers:
        ok = document.loadMarkers(f, &error);
        break;
      case FileKind::Unknown:
        break;
    }
    if (!ok) return false;  // the document logged why
  }
  return true;
}
}  // namespace

int runScreenshotCommand(const LaunchOptions& options) {
  ModelDocument document;
  if (!openInputs(document, options.files)) return 1;
  QImage image;
  QString error;
  if (!renderModelToImage(document, options.screenshotSize, image, &error)) {
    log::error("Could not render the screenshot: " + error.toStdString());
    return 1;
  }
  // Written to a temporary file and renamed, as every output of Kinesim.
  QSaveFile out(options.screenshotPath);
  if (!out.open(QIODevice::WriteOnly) || !image.save(&out, "PNG") || !out.commit()) {
    log::error("Could not write " + options.screenshotPath.toStdString() + ": " +
               out.errorString().toStdString());
    return 1;
  }
  log::info("Wrote " + options.screenshotPath.toStdString());
  return 0;
}

}  // namespace kinesim
