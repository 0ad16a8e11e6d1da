#include "app/dialogs/tool_runner.h"

#include <QMetaObject>
#include <QPointer>
#include <QThread>
#include <chrono>
#include <exception>

namespace kinesim {

ToolRunner::ToolRunner(QObject* parent) : QObject(parent) {}

ToolRunner::~ToolRunner() { shutdown(); }

void ToolRunner::shutdown() {
  if (!thread_) return;
  blockSignals(true);  // the owner is being destroyed: tell it nothing more
  cancel();
  waitUntilFinished();
}

bool ToolRunner::start(Job job) {
  if (thread_) return false;
  cancelRequested_ = false;
  cancelLatencyMs_ = -1;
  cancelAcknowledgedMs_ = -1;
  // Progress reaches the GUI at most every 30 ms (and at the end), so a
  // tool reporting each integrator step does not flood the event loop.
  QPointer<ToolRunner> self(this);
  thread_ = QThread::create([this, self, job = std::move(job)] {
    using Clock = std::chrono::steady_clock;
    Clock::time_point lastReport{};
    const ProgressCallback progress = [this, self, &lastReport](double fraction,
                                                                const std::string& status) {
      const Clock::time_point now = Clock::now();
      if (fraction >= 1.0 || now - lastReport > std::chrono::milliseconds(30)) {
        lastReport = now;
        const QString text = QString::fromStdString(status);
        QMetaObject::invokeMethod(
            this,
            [self, fraction, text] {
              if (self) emit self->progressed(fraction, text);
            },
            Qt::QueuedConnection);
      }
      if (!cancelRequested_.load()) return true;
      if (cancelAcknowledgedMs_.load() < 0) cancelAcknowledgedMs_ = cancelClock_.elapsed();
      return false;
    };
    ToolOutcome outcome = ToolOutcome::Succeeded;
    QString message;
    try {
      job(progress);
    } catch (const Cancelled& e) {
      outcome = ToolOutcome::Cancelled;
      message = QString::fromStdString(e.what());
    } catch (const std::exception& e) {
      outcome = ToolOutcome::Failed;
      message = QString::fromStdString(e.what());
    }
    std::lock_guard<std::mutex> lock(resultMutex_);
    outcome_ = outcome;
    message_ = message;
  });
  // A finished() of an earlier thread still queued must not end this one.
  connect(thread_, &QThread::finished, this, [this, started = thread_] {
    if (thread_ == started) onThreadFinished();
  });
  thread_->start();
  return true;
}

void ToolRunner::cancel() {
  if (!thread_ || cancelRequested_.exchange(true)) return;
  cancelClock_.start();
}

void ToolRunner::waitUntilFinished() {
  if (!thread_) return;
  thread_->wait();
  onThreadFinished();
}

void ToolRunner::onThreadFinished() {
  if (!thread_) return;  // already handled (waitUntilFinished, then the signal)
  if (cancelRequested_) cancelLatencyMs_ = cancelClock_.elapsed();
  thread_->deleteLater();
  thread_ = nullptr;
  ToolOutcome outcome;
  QString message;
  {
    std::lock_guard<std::mutex> lock(resultMutex_);
    outcome = outcome_;
    message = message_;
  }
  // A job that ran to its end after a cancel still succeeded.
  emit finished(outcome, message);
}

}  // namespace kinesim
