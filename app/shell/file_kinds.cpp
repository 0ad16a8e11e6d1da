#include "app/shell/file_kinds.h"

#include <QFileInfo>
#include <QObject>

namespace kinesim {

FileKind getFileKind(const QString& path) {
  const QString suffix = QFileInfo(path).suffix().toLower();
  if (suffix == QLatin1String("osim")) return FileKind::Model;
  if (suffix == QLatin1String("mot") || suffix == QLatin1String("sto")) return FileKind::Motion;
  if (suffix == QLatin1String("trc")) return FileKind::Markers;
  return FileKind::Unknown;
}

bool isOpenableFile(const QString& path) { return getFileKind(path) != FileKind::Unknown; }

QStringList sortForOpening(const QStringList& paths) {
  QStringList out;
  for (const FileKind kind : {FileKind::Model, FileKind::Motion, FileKind::Markers})
    for (const QString& p : paths)
      if (getFileKind(p) == kind) out << p;
  return out;
}

QString getModelFileFilter() { return QObject::tr("OpenSim models (*.osim);;All files (*)"); }

QString getMotionFileFilter() {
  return QObject::tr(
      "Motions and marker data (*.mot *.sto *.trc);;Motions (*.mot *.sto);;Marker data "
      "(*.trc);;All files (*)");
}

QString getMarkerFileFilter() { return QObject::tr("Marker data (*.trc);;All files (*)"); }

}  // namespace kinesim
