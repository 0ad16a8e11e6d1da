// Runs one tool job on a worker thread (QThread) so the window never freezes.
// The job receives a ProgressCallback (tools/tool.h): it reports progress to
// the GUI thread (progressed, throttled) and returns false once cancel() was
// called, so the tool stops at its next report and throws Cancelled. The
// job's messages reach the Messages window through core/log.h, which is
// thread-safe. finished() is emitted on the GUI thread when the job is over.
#pragma once

#include <QElapsedTimer>
#include <QObject>
#include <QString>
#include <atomic>
#include <functional>
#include <mutex>

#include "tools/tool.h"

class QThread;

namespace kinesim {

enum class ToolOutcome { Succeeded, Cancelled, Failed };

class ToolRunner : public QObject {
  Q_OBJECT
 public:
  // The work: run a tool with the given progress callback. It may throw;
  // kinesim::Cancelled counts as cancelled, any other exception as failed.
  using Job = std::function<void(const ProgressCallback& progress)>;

  explicit ToolRunner(QObject* parent = nullptr);
  // Cancels a running job and waits for it to end.
  ~ToolRunner() override;

  // Starts `job` on a new worker thread. Returns false if one is running.
  bool start(Job job);
  // Asks the running job to stop (at the tool's next progress report).
  void cancel();
  bool isRunning() const { return thread_ != nullptr; }
  // Blocks the calling (GUI) thread until the job ends (finished() is
  // emitted before it returns).
  void waitUntilFinished();
  // Cancels, waits, and emits nothing more: for an owner being destroyed.
  void shutdown();

  // Milliseconds from the last cancel() to the end of the job (-1 if the
  // last job was not cancelled).
  qint64 getCancelLatencyMs() const { return cancelLatencyMs_; }
  // Milliseconds from the last cancel() to the tool's first progress report
  // after it, where the tool was told to stop and stopped computing (-1 if
  // it never reported again). What follows is the tool's clean-up (e.g. the
  // forward tool writing its partial results).
  qint64 getCancelAcknowledgedMs() const { return cancelAcknowledgedMs_.load(); }

 signals:
  void progressed(double fraction, const QString& status);
  // outcome, and the error's message for Failed and Cancelled.
  void finished(ToolOutcome outcome, const QString& message);

 private:
  void onThreadFinished();

  QThread* thread_ = nullptr;
  std::atomic<bool> cancelRequested_{false};
  QElapsedTimer cancelClock_;
  qint64 cancelLatencyMs_ = -1;
  std::atomic<qint64> cancelAcknowledgedMs_{-1};
  // Written by the worker, read on the GUI thread after it ended.
  std::mutex resultMutex_;
  ToolOutcome outcome_ = ToolOutcome::Succeeded;
  QString message_;
};

}  // namespace kinesim
