// What Kinesim remembers between runs: recent files, the folders the file
// dialogs last used, the window layout and the view and playback options.
// A thin typed layer over QSettings so the keys live in one place.
#pragma once

#include <QByteArray>
#include <QSettings>
#include <QString>
#include <QStringList>
#include <memory>

namespace kinesim {

class AppSettings {
 public:
  static constexpr int kMaxRecentFiles = 10;

  // An empty path uses the user's settings (organization and application
  // names of the QApplication); tests pass an .ini file of their own.
  explicit AppSettings(const QString& iniPath = QString());

  // Most recent first, without duplicates, at most kMaxRecentFiles.
  QStringList getRecentFiles() const;
  void addRecentFile(const QString& path);
  void removeRecentFile(const QString& path);
  void clearRecentFiles();

  // Where the Open dialogs start ("models", "motions"); empty if never set.
  QString getLastFolder(const QString& purpose) const;
  void setLastFolder(const QString& purpose, const QString& folder);

  QByteArray getWindowGeometry() const;
  QByteArray getWindowState() const;
  void setWindowLayout(const QByteArray& geometry, const QByteArray& state);

  // Boolean and number options (view toggles, playback loop and speed).
  bool getFlag(const QString& key, bool fallback) const;
  void setFlag(const QString& key, bool value);
  double getNumber(const QString& key, double fallback) const;
  void setNumber(const QString& key, double value);

  void sync();
  QString getFileName() const { return settings_->fileName(); }

 private:
  std::unique_ptr<QSettings> settings_;
};

}  // namespace kinesim
