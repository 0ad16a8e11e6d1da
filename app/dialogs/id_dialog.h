// Tools > Inverse Dynamics...: the ID tool (tools/id) on the current model.
// The form: the motion (a file; the loaded motion's file by default), the
// low-pass filter of the coordinates on or off with its cutoff in Hz
// (default 6), the time range, an external loads file, and where the
// generalized forces are written. "Compare cutoffs" runs the tool once per
// listed cutoff ("none" for no filter) and keeps every result.
#pragma once

#include <QString>
#include <memory>
#include <vector>

#include "app/dialogs/tool_dialog.h"
#include "tools/id/inverse_dynamics.h"

class QCheckBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;

namespace kinesim {

class InverseDynamicsDialog : public ToolDialog {
  Q_OBJECT
 public:
  explicit InverseDynamicsDialog(ModelDocument& document, QWidget* parent = nullptr);
  ~InverseDynamicsDialog() override;

  // One result: its cutoff (Hz; negative = not filtered), the file written
  // and the tables.
  struct Result {
    double cutoff = -1;
    QString outputPath;
    InverseDynamicsResults results;
  };

  // The settings of the form (paths absolute, model_file the current
  // model's). Throws kinesim::Error for values that cannot run.
  InverseDynamicsSettings getSettings() const;
  // The cutoffs "Compare cutoffs" lists (negative for "none"). Throws
  // kinesim::Error naming an entry that is neither a positive number nor
  // "none".
  std::vector<double> getComparedCutoffs() const;

  QLineEdit* getMotionFileEdit() const { return motionFile_; }
  QCheckBox* getFilterBox() const { return filter_; }
  QDoubleSpinBox* getCutoffBox() const { return cutoff_; }
  QDoubleSpinBox* getStartTimeBox() const { return startTime_; }
  QDoubleSpinBox* getEndTimeBox() const { return endTime_; }
  QLineEdit* getExternalLoadsEdit() const { return externalLoads_; }
  QLineEdit* getOutputFolderEdit() const { return outputFolder_; }
  QLineEdit* getOutputFileEdit() const { return outputFile_; }
  QCheckBox* getCompareBox() const { return compare_; }
  QCheckBox* getExcludeMusclesBox() const { return excludeMuscles_; }
  QLineEdit* getCompareCutoffsEdit() const { return compareCutoffs_; }

  // The results of the last successful run (one per cutoff).
  const std::vector<Result>& getResults() const { return results_; }

 protected:
  void showEvent(QShowEvent* event) override;
  QString getSettingsFilter() const override;
  void readSettingsFile(const QString& path) override;
  void writeSettingsFile(const QString& path) override;
  ToolRunner::Job makeJob() override;
  void takeResults(ToolOutcome outcome) override;
  void updateForModel() override;

 private:
  void fillForm(const InverseDynamicsSettings& s);
  void fillFromLoadedMotion();
  void fillTimeRangeFromMotion();

  InverseDynamicsSettings base_;
  QLineEdit* motionFile_ = nullptr;
  QCheckBox* filter_ = nullptr;
  QDoubleSpinBox* cutoff_ = nullptr;
  QDoubleSpinBox* startTime_ = nullptr;
  QDoubleSpinBox* endTime_ = nullptr;
  QLineEdit* externalLoads_ = nullptr;
  QLineEdit* outputFolder_ = nullptr;
  QLineEdit* outputFile_ = nullptr;
  QCheckBox* compare_ = nullptr;
  QCheckBox* excludeMuscles_ = nullptr;
  QLineEdit* compareCutoffs_ = nullptr;
  std::shared_ptr<std::vector<Result>> running_;
  std::vector<Result> results_;
};

}  // namespace kinesim
