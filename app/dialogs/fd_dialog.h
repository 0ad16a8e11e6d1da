// Tools > Forward Dynamics...: the forward tool (tools/forward) on the
// current model. The Main tab: controls file, initial state (a states file,
// the current pose, or a time of the loaded motion), time range, external
// loads, output folder; the Integrator tab: method, error
// tolerance, minimum and maximum step size, maximum number of steps. The
// progress bar follows simulated time; Cancel stops the integration at its
// next step (what was computed is kept as *.partial.sto by the tool). The
// result motion is loaded into the viewer when done.
#pragma once

#include <QString>
#include <memory>

#include "app/dialogs/tool_dialog.h"
#include "tools/forward/forward_dynamics.h"

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QSpinBox;

namespace kinesim {

class ForwardDynamicsDialog : public ToolDialog {
  Q_OBJECT
 public:
  explicit ForwardDynamicsDialog(ModelDocument& document, QWidget* parent = nullptr);
  ~ForwardDynamicsDialog() override;

  // The settings of the form (paths absolute, model_file the current
  // model's). Throws kinesim::Error for values that cannot run.
  ForwardSettings getSettings() const;

  QLineEdit* getControlsFileEdit() const { return controlsFile_; }
  QLineEdit* getStatesFileEdit() const { return statesFile_; }
  // Where the run starts: the states file (the model's defaults if empty),
  // the current pose (speeds zero), or the loaded motion at getMotionTimeBox()
  // (pose_states.h). The last two are not part of OpenSim's setup file.
  enum class InitialStateSource { StatesFile = 0, CurrentPose = 1, LoadedMotion = 2 };
  QComboBox* getInitialStateSourceBox() const { return initialStateSource_; }
  QDoubleSpinBox* getMotionTimeBox() const { return motionTime_; }
  QDoubleSpinBox* getInitialTimeBox() const { return initialTime_; }
  QDoubleSpinBox* getFinalTimeBox() const { return finalTime_; }
  QLineEdit* getExternalLoadsEdit() const { return externalLoads_; }
  QLineEdit* getOutputFolderEdit() const { return outputFolder_; }
  QComboBox* getIntegratorBox() const { return integrator_; }
  QDoubleSpinBox* getToleranceBox() const { return tolerance_; }
  QDoubleSpinBox* getMinimumStepBox() const { return minimumStep_; }
  QDoubleSpinBox* getMaximumStepBox() const { return maximumStep_; }
  QSpinBox* getMaximumStepsBox() const { return maximumSteps_; }

  // The results of the last successful run, or null.
  const ForwardResults* getResults() const { return results_.get(); }

 protected:
  QString getSettingsFilter() const override;
  void readSettingsFile(const QString& path) override;
  void writeSettingsFile(const QString& path) override;
  ToolRunner::Job makeJob() override;
  void takeResults(ToolOutcome outcome) override;
  void updateForModel() override;

 private:
  struct RunData;
  void fillForm(const ForwardSettings& s);
  InitialStateSource getInitialStateSource() const;
  void updateInitialStateRows();
  void updateForMotion();

  ForwardSettings base_;
  QLineEdit* controlsFile_ = nullptr;
  QLineEdit* statesFile_ = nullptr;
  QComboBox* initialStateSource_ = nullptr;
  QDoubleSpinBox* motionTime_ = nullptr;
  QDoubleSpinBox* initialTime_ = nullptr;
  QDoubleSpinBox* finalTime_ = nullptr;
  QLineEdit* externalLoads_ = nullptr;
  QLineEdit* outputFolder_ = nullptr;
  QComboBox* integrator_ = nullptr;
  QDoubleSpinBox* tolerance_ = nullptr;
  QDoubleSpinBox* minimumStep_ = nullptr;
  QDoubleSpinBox* maximumStep_ = nullptr;
  QSpinBox* maximumSteps_ = nullptr;
  std::shared_ptr<RunData> running_;
  std::unique_ptr<ForwardResults> results_;
};

}  // namespace kinesim
