// Opening and saving files for the main window: models, motions, marker
// data; the Open dialogs and the folders they remember; the recent-files
// list. Failures are logged (the Messages window shows them) and reported
// through errorOccurred, never by a blocking dialog, so the window decides
// how to show them and tests can observe them.
#pragma once

#include <QObject>
#include <QString>
#include <QStringList>

class QWidget;

namespace kinesim {

class AppSettings;
class ModelDocument;

class FileController : public QObject {
  Q_OBJECT
 public:
  FileController(ModelDocument& document, AppSettings& settings, QWidget* dialogParent);

  // Each returns false on failure, after errorOccurred. A failed model
  // leaves the previous model open.
  bool openModel(const QString& path);
  bool openMotion(const QString& path);   // .mot/.sto on the current model
  bool openMarkers(const QString& path);  // .trc, shown with the model's markers
  bool openFile(const QString& path);     // by its kind (file_kinds.h)
  // Opens models first, then motions, then markers; returns how many opened.
  int openFiles(const QStringList& paths);
  // Writes the open model's file under a new name (the model is not edited
  // in the GUI yet, so its file is the model).
  bool saveModelAs(const QString& path);

  // The same, after asking for a file in a dialog started in the last folder.
  void chooseAndOpenModel();
  void chooseAndOpenMotion();
  void chooseAndOpenMarkers();
  void chooseAndSaveModelAs();

  QString getLastError() const { return lastError_; }

 signals:
  void errorOccurred(const QString& title, const QString& message);
  void recentFilesChanged();

 private:
  bool fail(const QString& title, const QString& message, bool alreadyLogged);
  void remember(const QString& path, const QString& folderPurpose);

  ModelDocument& document_;
  AppSettings& settings_;
  QWidget* dialogParent_;
  QString lastError_;
};

}  // namespace kinesim
