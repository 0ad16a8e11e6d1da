// Every "choose a file" question the application asks goes through these
// functions. By default they show Qt's file dialogs; a test installs an
// answerer instead, so that a toolbar button or a Browse... button can be
// driven end to end without a modal QFileDialog (which, offscreen, sometimes
// closes without the file a test selected in it).
#pragma once

#include <QString>
#include <QStringList>
#include <functional>

class QWidget;

namespace kinesim {

enum class FileQuestion { OpenFile, OpenFiles, SaveFile, Folder };

struct FileRequest {
  FileQuestion kind = FileQuestion::OpenFile;
  QString title;
  QString start;   // folder or file the dialog opens at
  QString filter;  // Qt's "Name (*.ext);;..." form; empty for folders
};

// Returns the chosen paths; none when the person cancels.
using FileAnswerer = std::function<QStringList(const FileRequest&)>;

QString chooseOpenFile(QWidget* parent, const QString& title, const QString& start,
                       const QString& filter);
QStringList chooseOpenFiles(QWidget* parent, const QString& title, const QString& start,
                            const QString& filter);
QString chooseSaveFile(QWidget* parent, const QString& title, const QString& start,
                       const QString& filter);
QString chooseFolder(QWidget* parent, const QString& title, const QString& start);

// Installs `answerer` for every later question (an empty one restores Qt's
// dialogs) and returns the one it replaces. GUI thread only.
FileAnswerer setFileAnswerer(FileAnswerer answerer);

}  // namespace kinesim
