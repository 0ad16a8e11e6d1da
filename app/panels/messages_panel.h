// The Messages window: everything core/ and tools/ log, with its level and
// time, and Clear, Copy and Save. Tools log from worker threads, so the log
// sink only queues the message; the GUI thread appends it.
#pragma once

#include <QDateTime>
#include <QString>
#include <QWidget>
#include <deque>
#include <mutex>
#include <vector>

#include "core/log.h"

class QPlainTextEdit;

namespace kinesim {

struct LogEntry {
  LogLevel level = LogLevel::Info;
  QDateTime time;
  QString text;
};

// "14:03:27.120 [warn] text", the line Copy and Save write.
QString formatLogEntry(const LogEntry& entry);

class MessagesPanel : public QWidget {
  Q_OBJECT
 public:
  // Keeps at most this many messages; older ones drop off.
  static constexpr int kMaxMessages = 20000;

  explicit MessagesPanel(QWidget* parent = nullptr, LogLevel minimum = LogLevel::Info);
  ~MessagesPanel() override;

  int getNumMessages() const { return static_cast<int>(entries_.size()); }
  const std::deque<LogEntry>& getEntries() const { return entries_; }
  QString getText() const;  // every message, one formatted line each
  QPlainTextEdit* getTextView() const { return view_; }

  void clear();
  void copyToClipboard() const;
  // Writes getText() atomically; false with `error` set if it cannot.
  bool saveToFile(const QString& path, QString* error) const;
  // Asks for a file, then saves (reports failures in the panel itself).
  void chooseFileAndSave();

 signals:
  void messagesAppended(int count);

 private:
  void flushPending();  // GUI thread: moves queued messages into the view
  void appendToView(const LogEntry& entry);
  void showContextMenu(const QPoint& position);

  QPlainTextEdit* view_ = nullptr;
  std::deque<LogEntry> entries_;
  // Filled by the sink on any thread; emptied by flushPending.
  std::mutex pendingMutex_;
  std::vector<LogEntry> pending_;
  bool flushQueued_ = false;
  // Last: it is removed first on destruction, so no sink call can reach a
  // half-destroyed panel.
  log::ScopedSink sink_;
};

}  // namespace kinesim
