#include "app/dialogs/tool_dialog.h"

#include <QDialogButtonBox>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QVBoxLayout>
#include <algorithm>
#include <exception>

#include "app/common/file_chooser.h"
#include "app/document/model_document.h"
#include "core/log.h"

namespace kinesim {

ToolDialog::ToolDialog(ModelDocument& document, const QString& title, QWidget* parent)
    : QDialog(parent), document_(document), runner_(new ToolRunner(this)) {
  setWindowTitle(title);
  setModal(false);
  auto* layout = new QVBoxLayout(this);
  form_ = new QVBoxLayout;
  layout->addLayout(form_, 1);
  modelLabel_ = new QLabel;
  modelLabel_->setObjectName("modelLabel");
  form_->addWidget(modelLabel_);

  progress_ = new QProgressBar;
  progress_->setObjectName("progress");
  progress_->setRange(0, 1000);
  progress_->setValue(0);
  progress_->setTextVisible(false);
  status_ = new QLabel(tr("Ready"));
  status_->setObjectName("status");
  status_->setWordWrap(true);
  status_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  layout->addWidget(progress_);
  layout->addWidget(status_);

  auto* buttons = new QHBoxLayout;
  loadButton_ = new QPushButton(tr("Load Settings..."));
  saveButton_ = new QPushButton(tr("Save Settings..."));
  runButton_ = new QPushButton(tr("Run"));
  cancelButton_ = new QPushButton(tr("Cancel"));
  closeButton_ = new QPushButton(tr("Close"));
  loadButton_->setObjectName("loadSettings");
  saveButton_->setObjectName("saveSettings");
  runButton_->setObjectName("run");
  cancelButton_->setObjectName("cancel");
  closeButton_->setObjectName("close");
  runButton_->setDefault(true);
  buttons->addWidget(loadButton_);
  buttons->addWidget(saveButton_);
  buttons->addStretch(1);
  buttons->addWidget(runButton_);
  buttons->addWidget(cancelButton_);
  buttons->addWidget(closeButton_);
  layout->addLayout(buttons);

  connect(loadButton_, &QPushButton::clicked, this, &ToolDialog::chooseAndLoad);
  connect(saveButton_, &QPushButton::clicked, this, &ToolDialog::chooseAndSave);
  connect(runButton_, &QPushButton::clicked, this, [this] { run(); });
  connect(cancelButton_, &QPushButton::clicked, this, &ToolDialog::cancel);
  connect(closeButton_, &QPushButton::clicked, this, &QDialog::close);
  connect(runner_, &ToolRunner::progressed, this, &ToolDialog::onProgress);
  connect(runner_, &ToolRunner::finished, this, &ToolDialog::onFinished);
  connect(&document_, &ModelDocument::modelChanged, this, [this] {
    updateForModel();
    updateButtons();
  });
  updateButtons();
}

ToolDialog::~ToolDialog() {
  // The job owns its data, but its results would arrive at a dialog being
  // destroyed: stop it first.
  runner_->shutdown();
}

QString ToolDialog::getSettingsFilter() const { return tr("Setup files (*.xml)"); }

bool ToolDialog::loadSettingsFrom(const QString& path) {
  try {
    readSettingsFile(path);
  } catch (const std::exception& e) {
    lastError_ = QString::fromStdString(e.what());
    log::error(e.what());
    setStatus(lastError_, true);
    return false;
  }
  settingsPath_ = path;
  setStatus(tr("Loaded settings from %1").arg(QFileInfo(path).fileName()));
  return true;
}

bool ToolDialog::saveSettingsTo(const QString& path) {
  try {
    writeSettingsFile(path);
  } catch (const std::exception& e) {
    lastError_ = QString::fromStdString(e.what());
    log::error(e.what());
    setStatus(lastError_, true);
    return false;
  }
  settingsPath_ = path;
  setStatus(tr("Saved settings to %1").arg(path));
  return true;
}

bool ToolDialog::run() {
  if (runner_->isRunning()) return false;
  if (!document_.hasModel()) {
    lastError_ = tr("Open a model first (File > Open Model...).");
    setStatus(lastError_, true);
    return false;
  }
  ToolRunner::Job job;
  try {
    job = makeJob();
  } catch (const std::exception& e) {
    lastError_ = QString::fromStdString(e.what());
    log::error(e.what());
    setStatus(lastError_, true);
    return false;
  }
  lastError_.clear();
  progress_->setValue(0);
  setStatus(tr("Running..."));
  runner_->start(std::move(job));
  updateButtons();
  return true;
}

void ToolDialog::cancel() {
  if (!runner_->isRunning()) return;
  setStatus(tr("Cancelling..."));
  runner_->cancel();
}

void ToolDialog::setStatus(const QString& text, bool error) {
  status_->setText(text);
  status_->setStyleSheet(error ? "color: #b00020;" : QString());
}

QString ToolDialog::getStartFolder() const {
  if (!settingsPath_.isEmpty()) return QFileInfo(settingsPath_).absolutePath();
  if (document_.hasModel()) return QFileInfo(document_.getModelPath()).absolutePath();
  return QString();
}

bool ToolDialog::showModelLabel(const QString& details) {
  if (!document_.hasModel()) {
    modelLabel_->setText(tr("No model open."));
    return false;
  }
  modelLabel_->setText(
      tr("Model: %1%2").arg(QString::fromStdString(document_.getModel().getName()), details));
  return true;
}

void ToolDialog::fillEmptyFolderWithModels(QLineEdit* folder) {
  if (folder->text().isEmpty() && document_.hasModel())
    folder->setText(QFileInfo(document_.getModelPath()).absolutePath());
}

void ToolDialog::chooseAndLoad() {
  const QString path =
      chooseOpenFile(this, tr("Load Settings"), getStartFolder(), getSettingsFilter());
  if (!path.isEmpty()) loadSettingsFrom(path);
}

void ToolDialog::chooseAndSave() {
  const QString path =
      chooseSaveFile(this, tr("Save Settings"), getStartFolder(), getSettingsFilter());
  if (!path.isEmpty()) saveSettingsTo(path);
}

void ToolDialog::onProgress(double fraction, const QString& status) {
  progress_->setValue(static_cast<int>(std::clamp(fraction, 0.0, 1.0) * 1000));
  setStatus(status);
}

void ToolDialog::onFinished(ToolOutcome outcome, const QString& message) {
  lastOutcome_ = outcome;
  if (outcome == ToolOutcome::Succeeded) {
    progress_->setValue(1000);
    setStatus(tr("Done."));
  } else {
    lastError_ = message;
    if (outcome == ToolOutcome::Failed) log::error(message.toStdString());
    if (outcome == ToolOutcome::Cancelled) log::warn(message.toStdString());
    setStatus(message, outcome == ToolOutcome::Failed);
  }
  try {
    takeResults(outcome);
  } catch (const std::exception& e) {
    lastOutcome_ = ToolOutcome::Failed;
    lastError_ = QString::fromStdString(e.what());
    log::error(e.what());
    setStatus(lastError_, true);
  }
  updateButtons();
  emit runFinished(lastOutcome_);
}

void ToolDialog::updateButtons() {
  const bool running = runner_->isRunning();
  runButton_->setEnabled(!running && document_.hasModel());
  cancelButton_->setEnabled(running);
  loadButton_->setEnabled(!running);
  saveButton_->setEnabled(!running);
}

}  // namespace kinesim
