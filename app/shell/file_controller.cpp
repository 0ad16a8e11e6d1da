#include "app/shell/file_controller.h"

#include <QFileInfo>
#include <QWidget>

#include "app/common/file_chooser.h"
#include "app/document/model_document.h"
#include "app/shell/file_kinds.h"
#include "app/shell/settings.h"
#include "core/io/file_util.h"
#include "core/log.h"

namespace kinesim {

namespace {
const char* const kModelFolder = "models";
const char* const kMotionFolder = "motions";
}  // namespace

FileController::FileController(ModelDocument& document, AppSettings& settings,
                               QWidget* dialogParent)
    : QObject(dialogParent),
      document_(document),
      settings_(settings),
      dialogParent_(dialogParent) {}

bool FileController::fail(const QString& title, const QString& message, bool alreadyLogged) {
  lastError_ = message;
  if (!alreadyLogged) log::error(message.toStdString());
  emit errorOccurred(title, message);
  return false;
}

void FileController::remember(const QString& path, const QString& folderPurpose) {
  settings_.addRecentFile(path);
  settings_.setLastFolder(folderPurpose, QFileInfo(path).absolutePath());
  emit recentFilesChanged();
}

bool FileController::openModel(const QString& path) {
  QString error;
  // The document logs its own failures.
  if (!document_.openModel(path, &error)) return fail(tr("Could not open the model"), error, true);
  remember(path, kModelFolder);
  return true;
}

bool FileController::openMotion(const QString& path) {
  QString error;
  if (!document_.loadMotion(path, &error))
    return fail(tr("Could not load the motion"), error, true);
  remember(path, kMotionFolder);
  return true;
}

bool FileController::openMarkers(const QString& path) {
  if (!document_.hasModel())
    return fail(tr("Could not load the markers"),
                path + tr(": open a model before loading marker data."), false);
  QString error;
  if (!document_.loadMarkers(path, &error))
    return fail(tr("Could not load the markers"), error, true);
  remember(path, kMotionFolder);
  return true;
}

bool FileController::openFile(const QString& path) {
  switch (getFileKind(path)) {
    case FileKind::Model:
      return openModel(path);
    case FileKind::Motion:
      return openMotion(path);
    case FileKind::Markers:
      return openMarkers(path);
    case FileKind::Unknown:
      break;
  }
  return fail(tr("Cannot open the file"),
              path + tr(": Kinesim opens models (.osim), motions (.mot, .sto) and marker data "
                        "(.trc)."),
              false);
}

int FileController::openFiles(const QStringList& paths) {
  int opened = 0;
  for (const QString& p : paths)
    if (!isOpenableFile(p)) openFile(p);  // reports it
  for (const QString& p : sortForOpening(paths)) opened += openFile(p) ? 1 : 0;
  return opened;
}

bool FileController::saveModelAs(const QString& path) {
  if (!document_.hasModel())
    return fail(tr("Could not save the model"), tr("No model is open."), false);
  const std::string source = document_.getModelPath().toStdString();
  try {
    writeFileAtomically(path.toStdString(), readTextFile(source));
  } catch (const std::exception& e) {
    return fail(tr("Could not save the model"), QString::fromStdString(e.what()), false);
  }
  const QString sourceFolder = QFileInfo(document_.getModelPath()).absolutePath();
  if (QFileInfo(path).absolutePath() != sourceFolder)
    log::warn("Saved " + path.toStdString() + "; its meshes are looked up next to it and in its " +
              "Geometry folder, so copy them there if they are not found.");
  else
    log::info("Saved " + path.toStdString());
  remember(path, kModelFolder);
  return true;
}

void FileController::chooseAndOpenModel() {
  const QString path = chooseOpenFile(dialogParent_, tr("Open Model"),
                                      settings_.getLastFolder(kModelFolder), getModelFileFilter());
  if (!path.isEmpty()) openModel(path);
}

void FileController::chooseAndOpenMotion() {
  const QStringList paths =
      chooseOpenFiles(dialogParent_, tr("Load Motion"), settings_.getLastFolder(kMotionFolder),
                      getMotionFileFilter());
  openFiles(paths);
}

void FileController::chooseAndOpenMarkers() {
  const QString path =
      chooseOpenFile(dialogParent_, tr("Load Experimental Markers"),
                     settings_.getLastFolder(kMotionFolder), getMarkerFileFilter());
  if (!path.isEmpty()) openMarkers(path);
}

void FileController::chooseAndSaveModelAs() {
  if (!document_.hasModel()) return;
  const QString path = chooseSaveFile(dialogParent_, tr("Save Model As"),
                                      settings_.getLastFolder(kModelFolder), getModelFileFilter());
  if (!path.isEmpty()) saveModelAs(path);
}

}  // namespace kinesim
