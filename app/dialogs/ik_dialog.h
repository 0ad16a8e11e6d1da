// Tools > Inverse Kinematics...: the IK tool (tools/ik) on the current model.
// The form shows the model's name and marker count, the trial (marker file,
// optional coordinate file, time range filled in from the marker file), the
// task table (apply, marker or coordinate, weight, value type and value of
// coordinate tasks) editable in place, and the output motion file. Run
// solves on a worker thread; the per-frame "Frame i (t = ...)" lines go to
// Messages and the motion is loaded into the viewer.
//
// "Update while editing": each change of a task's weight or apply re-solves
// every frame at once on the GUI thread through InverseKinematicsSolver's
// fast re-solve path (no file is read again), replaces the motion and logs a
// summary line with the time it took.
#pragma once

#include <QString>
#include <memory>

#include "app/dialogs/tool_dialog.h"
#include "tools/ik/ik_results.h"
#include "tools/ik/ik_settings.h"

class QCheckBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QTableWidget;

namespace kinesim {

class Model;
class InverseKinematicsSolver;

class InverseKinematicsDialog : public ToolDialog {
  Q_OBJECT
 public:
  // Task table columns.
  enum Column { ApplyColumn, TypeColumn, NameColumn, WeightColumn, ValueTypeColumn, ValueColumn };

  explicit InverseKinematicsDialog(ModelDocument& document, QWidget* parent = nullptr);
  ~InverseKinematicsDialog() override;

  // The settings the form describes (paths absolute, model_file the current
  // model's file, results next to the output motion). Throws kinesim::Error
  // when the model has none of the tasks' markers or a value is invalid.
  InverseKinematicsSettings getSettings() const;

  QLineEdit* getMarkerFileEdit() const { return markerFile_; }
  QLineEdit* getCoordinateFileEdit() const { return coordinateFile_; }
  QDoubleSpinBox* getStartTimeBox() const { return startTime_; }
  QDoubleSpinBox* getEndTimeBox() const { return endTime_; }
  QTableWidget* getTaskTable() const { return tasks_; }
  QLineEdit* getOutputFileEdit() const { return outputFile_; }
  QCheckBox* getLiveUpdateBox() const { return liveUpdate_; }
  // The table row of a task, or -1.
  int findTaskRow(const QString& name) const;

  // The last results: of Run, or of the last live re-solve.
  const InverseKinematicsResults* getResults() const { return results_.get(); }
  // Milliseconds the last live re-solve took (solve and motion update).
  double getLastLiveSolveMs() const { return lastLiveMs_; }
  // Re-solves now with the table's tasks (what an edit does when "Update
  // while editing" is on). Returns false with a message on failure.
  bool resolveLive();

 signals:
  // New results (of Run or of a live re-solve) are in getResults().
  void resultsUpdated();

 protected:
  QString getSettingsFilter() const override;
  void readSettingsFile(const QString& path) override;
  void writeSettingsFile(const QString& path) override;
  ToolRunner::Job makeJob() override;
  void takeResults(ToolOutcome outcome) override;
  void updateForModel() override;

 private:
  struct RunData;
  void fillForm(const InverseKinematicsSettings& settings);
  void fillTaskTable(const std::vector<IKTask>& tasks);
  std::vector<IKTask> readTaskTable() const;
  void fillTimeRangeFromMarkers();
  void onTaskEdited(int row, int column);
  void loadResultMotion(const InverseKinematicsSettings& settings);

  // Settings not in the form (name, constraint weight, accuracy, ...).
  InverseKinematicsSettings base_;
  QLineEdit* markerFile_ = nullptr;
  QLineEdit* coordinateFile_ = nullptr;
  QDoubleSpinBox* startTime_ = nullptr;
  QDoubleSpinBox* endTime_ = nullptr;
  QTableWidget* tasks_ = nullptr;
  QLineEdit* outputFile_ = nullptr;
  QCheckBox* liveUpdate_ = nullptr;
  bool filling_ = false;  // the form is being filled: edits are not the user's

  std::shared_ptr<RunData> running_;  // the job's, while it runs
  // After a run: the model and solver the live re-solve reuses.
  std::shared_ptr<RunData> solved_;
  std::unique_ptr<InverseKinematicsResults> results_;
  double lastLiveMs_ = -1;
};

}  // namespace kinesim
