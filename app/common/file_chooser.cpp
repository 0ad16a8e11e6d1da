#include "app/common/file_chooser.h"

#include <QFileDialog>
#include <utility>

namespace kinesim {
namespace {

FileAnswerer& getAnswerer() {
  static FileAnswerer answerer;
  return answerer;
}

QStringList askQt(QWidget* parent, const FileRequest& r) {
  switch (r.kind) {
    case FileQuestion::OpenFile: {
      const QString path = QFileDialog::getOpenFileName(parent, r.title, r.start, r.filter);
      return path.isEmpty() ? QStringList() : QStringList{path};
    }
    case FileQuestion::OpenFiles:
      return QFileDialog::getOpenFileNames(parent, r.title, r.start, r.filter);
    case FileQuestion::SaveFile: {
      const QString path = QFileDialog::getSaveFileName(parent, r.title, r.start, r.filter);
      return path.isEmpty() ? QStringList() : QStringList{path};
    }
    case FileQuestion::Folder: {
      const QString path = QFileDialog::getExistingDirectory(parent, r.title, r.start);
      return path.isEmpty() ? QStringList() : QStringList{path};
    }
  }
  return {};
}

QStringList ask(QWidget* parent, const FileRequest& r) {
  const FileAnswerer& answerer = getAnswerer();
  return answerer ? answerer(r) : askQt(parent, r);
}

QString askOne(QWidget* parent, const FileRequest& r) {
  const QStringList paths = ask(parent, r);
  return paths.isEmpty() ? QString() : paths.front();
}

}  // namespace

QString chooseOpenFile(QWidget* parent, const QString& title, const QString& start,
                       const QString& filter) {
  return askOne(parent, {FileQuestion::OpenFile, title, start, filter});
}

QStringList chooseOpenFiles(QWidget* parent, const QString& title, const QString& start,
                            const QString& filter) {
  return ask(parent, {FileQuestion::OpenFiles, title, start, filter});
}

QString chooseSaveFile(QWidget* parent, const QString& title, const QString& start,
                       const QString& filter) {
  return askOne(parent, {FileQuestion::SaveFile, title, start, filter});
}

QString chooseFolder(QWidget* parent, const QString& title, const QString& start) {
  return askOne(parent, {FileQuestion::Folder, title, start, QString()});
}

FileAnswerer setFileAnswerer(FileAnswerer answerer) {
  return std::exchange(getAnswerer(), std::move(answerer));
}

}  // namespace kinesim
