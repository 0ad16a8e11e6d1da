// The excitation editor (Tools > Edit Excitations...): opens, creates and
// saves a ControlSet (OpenSim's controls XML), lists its controls, and for
// the selected ones shows the curve of nodes (edited with the mouse, see
// ControlCurveEditor) and a table of (time, value) of the current one, with
// use_steps and the min/max bounds. "Simulate" runs the forward tool on a
// worker thread with the edited controls; with "Update while editing" on,
// every edit re-simulates (a new edit during a run cancels it and starts
// again from the newest controls).
//
//   auto* editor = new ExcitationEditor(parentWidget);  // a top-level window
//   editor->openControlSet("controls.xml", &error);     // or newControlSet(...)
//   editor->loadForwardSetup("fd_setup.xml", &error);   // what Simulate runs
//                                  // (the toolbar's Load Forward Setup...)
//   connect(editor, &ExcitationEditor::simulationFinished, ...);
//   editor->show();
//
// The forward run uses the setup's model, initial states, times and
// integrator; its controllers are replaced by the edited ControlSet. The
// model is loaded once (on the worker) and kept for later runs.
#pragma once

#include <QMainWindow>
#include <QString>
#include <QStringList>
#include <atomic>
#include <memory>
#include <vector>

#include "core/io/table.h"
#include "tools/forward/control_set.h"
#include "tools/forward/forward_results.h"
#include "tools/forward/forward_settings.h"

class QCheckBox;
class QDoubleSpinBox;
class QLabel;
class QListWidget;
class QPushButton;
class QTableWidget;
class QTemporaryDir;
class QThread;

namespace kinesim {

class ControlCurveEditor;
class Model;

class ExcitationEditor : public QMainWindow {
  Q_OBJECT
 public:
  explicit ExcitationEditor(QWidget* parent = nullptr);
  // Cancels a running simulation and waits for its thread.
  ~ExcitationEditor() override;

  // --- The ControlSet ------------------------------------------------------
  // Reads an XML ControlSet or a .sto (readControlsFile). On failure the
  // current set stays and `error` says why (file, line, element).
  bool openControlSet(const QString& path, QString* error = nullptr);
  // A new set: one ControlLinear "<name>.excitation" per name, with nodes
  // (t0, 0) and (t1, 0).
  void newControlSet(const QStringList& actuatorNames, double t0, double t1);
  // Writes it (atomically) so that reading it back gives the same set.
  bool saveControlSet(const QString& path, QString* error = nullptr);
  void setControlSet(const ControlSet& set);
  const ControlSet& getControlSet() const { return set_; }
  QString getFilePath() const { return filePath_; }
  bool isModified() const { return modified_; }

  // --- Selection -----------------------------------------------------------
  // The controls drawn (indices into getControlSet().controls); the first
  // is the current one (the one the table shows and the mouse edits).
  void selectControls(const std::vector<int>& controls);
  std::vector<int> getSelectedControls() const;
  int getCurrentControl() const;

  // --- Edits (each emits controlSetChanged, and re-simulates when "Update
  // while editing" is on). false if the control or node does not exist. ---
  // Inserts after every node at or before t.
  bool addNode(int control, double t, double value);
  // The time is kept between the neighbours' (the nodes stay in order).
  bool moveNode(int control, int node, double t, double value);
  bool removeNode(int control, int node);
  bool setUseSteps(int control, bool useSteps);
  bool setBounds(int control, double min, double max);

  // --- Simulation ----------------------------------------------------------
  bool loadForwardSetup(const QString& path, QString* error = nullptr);
  void setForwardSettings(const ForwardSettings& settings);
  const ForwardSettings& getForwardSettings() const { return settings_; }
  bool hasForwardSettings() const { return hasSettings_; }
  // Starts a run on the worker thread and returns at once (false and a
  // status message without forward settings or controls). A run already
  // going is cancelled and this one follows it.
  bool simulate();
  void cancelSimulation();
  bool isSimulating() const { return worker_ != nullptr; }
  void setUpdateWhileEditing(bool on);
  bool isUpdateWhileEditing() const;
  // The last complete run, and the wall-clock time from the request (edit
  // or Simulate) to its result on the GUI thread, in ms.
  const ForwardResults& getLastResults() const { return lastResults_; }
  bool hasResults() const { return hasResults_; }
  double getLastLatencyMs() const { return lastLatencyMs_; }
  int getNumRunsCompleted() const { return runsCompleted_; }

  // The widgets, for tests and for the main window's own wiring.
  ControlCurveEditor* getCurveEditor() const { return curve_; }
  QTableWidget* getNodeTable() const { return nodeTable_; }
  QListWidget* getControlList() const { return controlList_; }
  QString getStatusText() const;

 signals:
  void controlSetChanged();
  void simulationStarted();
  // A run completed: its states in degrees (the motion to play, OpenSim's
  // _states_degrees.mot), its controls; the full results are in
  // getLastResults().
  void simulationFinished(const kinesim::Table& statesDegrees, const kinesim::Table& controls);
  void simulationFailed(const QString& message);

 private:
  void buildUi();
  void refreshList();
  void refreshCurrent();
  void refreshTable();
  void edited();
  void startWorker();
  void onWorkerDone();
  void setStatus(const QString& text);
  bool validNode(int control, int node) const;
  void onTableCellChanged(int row, int column);
  void onOpen();
  void onLoadForwardSetup();
  void onSave(bool saveAs);
  void onNew();

  ControlSet set_;
  QString filePath_;
  bool modified_ = false;

  ForwardSettings settings_;
  bool hasSettings_ = false;
  // The model of settings_.modelFile, made and used only by the worker
  // (one run at a time); reloaded when the setup changes.
  std::shared_ptr<Model> model_;
  std::string modelPath_;
  std::unique_ptr<QTemporaryDir> tempDir_;

  // The running worker and what it reports back.
  QThread* worker_ = nullptr;
  std::shared_ptr<std::atomic<bool>> cancel_;
  bool rerunPending_ = false;
  qint64 requestStartNs_ = 0;  // of the run going (or pending)
  struct Outcome;
  std::shared_ptr<Outcome> outcome_;
  ForwardResults lastResults_;
  bool hasResults_ = false;
  double lastLatencyMs_ = 0;
  int runsCompleted_ = 0;

  QListWidget* controlList_ = nullptr;
  ControlCurveEditor* curve_ = nullptr;
  QTableWidget* nodeTable_ = nullptr;
  QCheckBox* useStepsCheck_ = nullptr;
  QDoubleSpinBox* minSpin_ = nullptr;
  QDoubleSpinBox* maxSpin_ = nullptr;
  QCheckBox* updateCheck_ = nullptr;
  QPushButton* simulateButton_ = nullptr;
  QLabel* statusLabel_ = nullptr;
  bool refreshing_ = false;
};

}  // namespace kinesim
