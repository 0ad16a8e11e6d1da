#include "app/shell/settings.h"

#include <QFileInfo>

namespace kinesim {

namespace {
const char* const kRecentFilesKey = "files/recent";
QString getFolderKey(const QString& purpose) { return QStringLiteral("folders/") + purpose; }
QString getOptionKey(const QString& key) { return QStringLiteral("options/") + key; }
}  // namespace

AppSettings::AppSettings(const QString& iniPath)
    : settings_(iniPath.isEmpty() ? std::make_unique<QSettings>()
                                  : std::make_unique<QSettings>(iniPath, QSettings::IniFormat)) {}

QStringList AppSettings::getRecentFiles() const {
  return settings_->value(kRecentFilesKey).toStringList();
}

void AppSettings::addRecentFile(const QString& path) {
  const QString absolute = QFileInfo(path).absoluteFilePath();
  QStringList files = getRecentFiles();
  files.removeAll(absolute);
  files.prepend(absolute);
  while (files.size() > kMaxRecentFiles) files.removeLast();
  settings_->setValue(kRecentFilesKey, files);
}

void AppSettings::removeRecentFile(const QString& path) {
  QStringList files = getRecentFiles();
  files.removeAll(QFileInfo(path).absoluteFilePath());
  settings_->setValue(kRecentFilesKey, files);
}

void AppSettings::clearRecentFiles() { settings_->remove(kRecentFilesKey); }

QString AppSettings::getLastFolder(const QString& purpose) const {
  return settings_->value(getFolderKey(purpose)).toString();
}

void AppSettings::setLastFolder(const QString& purpose, const QString& folder) {
  settings_->setValue(getFolderKey(purpose), folder);
}

QByteArray AppSettings::getWindowGeometry() const {
  return settings_->value("window/geometry").toByteArray();
}

QByteArray AppSettings::getWindowState() const {
  return settings_->value("window/state").toByteArray();
}

void AppSettings::setWindowLayout(const QByteArray& geometry, const QByteArray& state) {
  settings_->setValue("window/geometry", geometry);
  settings_->setValue("window/state", state);
}

bool AppSettings::getFlag(const QString& key, bool fallback) const {
  return settings_->value(getOptionKey(key), fallback).toBool();
}

void AppSettings::setFlag(const QString& key, bool value) {
  settings_->setValue(getOptionKey(key), value);
}

double AppSettings::getNumber(const QString& key, double fallback) const {
  bool ok = false;
  const double v = settings_->value(getOptionKey(key), fallback).toDouble(&ok);
  return ok ? v : fallback;
}

void AppSettings::setNumber(const QString& key, double value) {
  settings_->setValue(getOptionKey(key), value);
}

void AppSettings::sync() { settings_->sync(); }

}  // namespace kinesim
