// What the three Tools-menu dialogs share: Load Settings... / Save Settings...
// (the tool's setup XML), Run, Cancel and Close buttons, a progress bar and a
// status line, and a ToolRunner that runs the tool on a worker thread. The
// dialog is not modal: the window stays usable while a tool runs. Each tool's
// dialog fills the form area and implements the hooks below.
#pragma once

#include <QDialog>
#include <QString>

#include "app/dialogs/tool_runner.h"

class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QVBoxLayout;

namespace kinesim {

class ModelDocument;

class ToolDialog : public QDialog {
  Q_OBJECT
 public:
  ToolDialog(ModelDocument& document, const QString& title, QWidget* parent = nullptr);
  ~ToolDialog() override;

  // Reads / writes the tool's setup file; on failure shows why in the status
  // line and returns false (getLastError() has the message).
  bool loadSettingsFrom(const QString& path);
  bool saveSettingsTo(const QString& path);
  // Starts the tool (what Run does); false with a message if it cannot.
  bool run();
  void cancel();
  bool isRunning() const { return runner_->isRunning(); }
  ToolOutcome getLastOutcome() const { return lastOutcome_; }
  QString getLastError() const { return lastError_; }
  ToolRunner* getRunner() const { return runner_; }

  QPushButton* getRunButton() const { return runButton_; }
  QPushButton* getCancelButton() const { return cancelButton_; }
  QPushButton* getCloseButton() const { return closeButton_; }
  QProgressBar* getProgressBar() const { return progress_; }
  QLabel* getStatusLabel() const { return status_; }
  QLabel* getModelLabel() const { return modelLabel_; }

 signals:
  // After a run ended (any outcome) and its results were taken in.
  void runFinished(ToolOutcome outcome);

 protected:
  // The file filter of the setup files, e.g. "IK setup (*.xml)".
  virtual QString getSettingsFilter() const;
  // Throws kinesim::Error with the file, line and what is wrong.
  virtual void readSettingsFile(const QString& path) = 0;
  virtual void writeSettingsFile(const QString& path) = 0;
  // Builds the job from the form (on the GUI thread; throws kinesim::Error
  // for settings that cannot run). The job must own what it uses.
  virtual ToolRunner::Job makeJob() = 0;
  // GUI thread, after the job ended: take in its results.
  virtual void takeResults(ToolOutcome outcome) = 0;
  // The model changed (opened, closed): refresh what the form shows of it.
  virtual void updateForModel() {}

  ModelDocument& document() { return document_; }
  QVBoxLayout* getFormLayout() const { return form_; }
  void setStatus(const QString& text, bool error = false);
  // The label above the form: "Model: <name><details>", or "No model open."
  // Returns whether a model is open.
  bool showModelLabel(const QString& details = QString());
  // An empty output folder becomes the model's folder (OpenSim's default).
  void fillEmptyFolderWithModels(QLineEdit* folder);
  // The folder Load/Save Settings start in: the last setup's or the model's.
  QString getStartFolder() const;
  QString getSettingsPath() const { return settingsPath_; }

 private:
  void chooseAndLoad();
  void chooseAndSave();
  void onProgress(double fraction, const QString& status);
  void onFinished(ToolOutcome outcome, const QString& message);
  void updateButtons();

  ModelDocument& document_;
  ToolRunner* runner_ = nullptr;
  QVBoxLayout* form_ = nullptr;
  QLabel* modelLabel_ = nullptr;
  QPushButton* loadButton_ = nullptr;
  QPushButton* saveButton_ = nullptr;
  QPushButton* runButton_ = nullptr;
  QPushButton* cancelButton_ = nullptr;
  QPushButton* closeButton_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QLabel* status_ = nullptr;
  QString settingsPath_;
  QString lastError_;
  ToolOutcome lastOutcome_ = ToolOutcome::Succeeded;
};

}  // namespace kinesim
