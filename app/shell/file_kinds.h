// Which of Kinesim's files a path is, by its suffix: what the command line,
// drag and drop and the Open dialogs use to decide how to open a file.
#pragma once

#include <QString>
#include <QStringList>

namespace kinesim {

enum class FileKind { Unknown, Model, Motion, Markers };

FileKind getFileKind(const QString& path);  // .osim, .mot/.sto, .trc (any case)
bool isOpenableFile(const QString& path);   // any kind but Unknown

// The files in the order they must be opened: models first (a motion needs
// its model), then motions, then markers; unknown files are left out.
QStringList sortForOpening(const QStringList& paths);

// File dialog filters.
QString getModelFileFilter();
QString getMotionFileFilter();  // motions and markers
QString getMarkerFileFilter();

}  // namespace kinesim
