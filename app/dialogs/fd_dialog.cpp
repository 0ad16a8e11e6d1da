#include "app/dialogs/fd_dialog.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileInfo>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QSpinBox>
#include <QTabWidget>

#include "app/dialogs/form_widgets.h"
#include "app/document/model_document.h"
#include "core/error.h"
#include "core/log.h"
#include "tools/forward/pose_states.h"

namespace kinesim {

struct ForwardDynamicsDialog::RunData {
  ForwardSettings settings;
  ForwardResults results;
};

namespace {

const ForwardIntegratorMethod kMethods[] = {ForwardIntegratorMethod::RungeKuttaMerson,
                                            ForwardIntegratorMethod::RungeKuttaFeldberg,
                                            ForwardIntegratorMethod::Cvode};

QDoubleSpinBox* makeSmallNumberBox(const char* name, double minimum, double maximum) {
  auto* box = new QDoubleSpinBox;
  box->setObjectName(name);
  box->setDecimals(12);
  box->setRange(minimum, maximum);
  box->setStepType(QAbstractSpinBox::AdaptiveDecimalStepType);
  return box;
}

QString resolveAbsolute(const ForwardSettings& s, const std::string& path) {
  return path.empty() ? QString() : makeAbsolutePath(s.resolvePath(path));
}

}  // namespace

ForwardDynamicsDialog::ForwardDynamicsDialog(ModelDocument& document, QWidget* parent)
    : ToolDialog(document, tr("Forward Dynamics"), parent) {
  setObjectName("forwardDynamicsDialog");

  auto* tabs = new QTabWidget;
  tabs->setObjectName("tabs");
  auto* main = new QWidget;
  auto* mainForm = new QFormLayout(main);
  controlsFile_ = addFileRow(mainForm, tr("Controls:"), "controlsFile", this,
                             tr("Controls (*.xml *.sto)"), BrowseKind::OpenFile);
  initialStateSource_ = new QComboBox;
  initialStateSource_->setObjectName("initialStateSource");
  initialStateSource_->addItems({tr("States file (empty: the model's defaults)"),
                                 tr("Current pose"), tr("Loaded motion at time")});
  mainForm->addRow(tr("Start from:"), initialStateSource_);
  statesFile_ = addFileRow(mainForm, tr("Initial states:"), "statesFile", this,
                           tr("States (*.sto)"), BrowseKind::OpenFile);
  motionTime_ = new QDoubleSpinBox;
  motionTime_->setObjectName("motionTime");
  motionTime_->setDecimals(4);
  motionTime_->setSingleStep(0.01);
  motionTime_->setSuffix(" s");
  mainForm->addRow(tr("Motion time:"), motionTime_);
  addTimeRangeRow(mainForm, "initialTime", "finalTime", initialTime_, finalTime_);
  connect(initialStateSource_, qOverload<int>(&QComboBox::currentIndexChanged), this,
          [this] { updateInitialStateRows(); });
  // A run from a motion's time starts at that time (as a states file's row
  // sets the initial time), so the time range follows the choice.
  connect(motionTime_, qOverload<double>(&QDoubleSpinBox::valueChanged), this, [this](double t) {
    if (getInitialStateSource() == InitialStateSource::LoadedMotion) initialTime_->setValue(t);
  });
  connect(&document, &ModelDocument::motionChanged, this, [this] { updateForMotion(); });
  externalLoads_ = addFileRow(mainForm, tr("External loads:"), "externalLoads", this,
                              tr("External loads (*.xml)"), BrowseKind::OpenFile);
  outputFolder_ = addFileRow(mainForm, tr("Output folder:"), "outputFolder", this, QString(),
                             BrowseKind::Folder);
  tabs->addTab(main, tr("Main"));

  auto* integ = new QWidget;
  auto* integForm = new QFormLayout(integ);
  integrator_ = new QComboBox;
  integrator_->setObjectName("integrator");
  for (ForwardIntegratorMethod m : kMethods)
    integrator_->addItem(QString::fromLatin1(getForwardIntegratorName(m)));
  integForm->addRow(tr("Method:"), integrator_);
  tolerance_ = makeSmallNumberBox("tolerance", 1e-12, 1);
  integForm->addRow(tr("Error tolerance:"), tolerance_);
  minimumStep_ = makeSmallNumberBox("minimumStep", 0, 1e3);
  integForm->addRow(tr("Minimum step size:"), minimumStep_);
  maximumStep_ = makeSmallNumberBox("maximumStep", 1e-12, 1e6);
  integForm->addRow(tr("Maximum step size:"), maximumStep_);
  maximumSteps_ = new QSpinBox;
  maximumSteps_->setObjectName("maximumSteps");
  maximumSteps_->setRange(1, 1000000000);
  integForm->addRow(tr("Maximum number of steps:"), maximumSteps_);
  tabs->addTab(integ, tr("Integrator"));
  getFormLayout()->addWidget(tabs);

  fillForm(base_);
  resize(600, 420);
  updateForModel();
  updateForMotion();
  updateInitialStateRows();
}

ForwardDynamicsDialog::~ForwardDynamicsDialog() = default;

QString ForwardDynamicsDialog::getSettingsFilter() const {
  return tr("Forward setup files (*.xml)");
}

void ForwardDynamicsDialog::updateForModel() {
  if (showModelLabel()) fillEmptyFolderWithModels(outputFolder_);
}

ForwardDynamicsDialog::InitialStateSource ForwardDynamicsDialog::getInitialStateSource() const {
  return static_cast<InitialStateSource>(std::max(0, initialStateSource_->currentIndex()));
}

void ForwardDynamicsDialog::updateInitialStateRows() {
  const InitialStateSource source = getInitialStateSource();
  statesFile_->setEnabled(source == InitialStateSource::StatesFile);
  motionTime_->setEnabled(source == InitialStateSource::LoadedMotion && document().hasMotion());
  if (source == InitialStateSource::LoadedMotion) initialTime_->setValue(motionTime_->value());
}

// The motion time box spans the loaded motion and starts at the time shown.
void ForwardDynamicsDialog::updateForMotion() {
  const bool have = document().hasMotion();
  motionTime_->setRange(have ? document().getStartTime() : 0, have ? document().getEndTime() : 0);
  if (have) motionTime_->setValue(document().getTime());
  updateInitialStateRows();
}

void ForwardDynamicsDialog::readSettingsFile(const QString& path) {
  ForwardSettings s = readForwardSettings(path.toStdString());
  fillForm(s);
  base_ = s;
}

void ForwardDynamicsDialog::fillForm(const ForwardSettings& s) {
  controlsFile_->setText(s.controllers.empty() ? QString()
                                               : resolveAbsolute(s, s.controllers[0].controlsFile));
  statesFile_->setText(resolveAbsolute(s, s.statesFile));
  initialTime_->setValue(s.initialTime);
  finalTime_->setValue(s.finalTime);
  externalLoads_->setText(resolveAbsolute(s, s.externalLoadsFile));
  if (!s.setupPath.empty()) outputFolder_->setText(makeAbsolutePath(s.getResultsDirectory()));
  for (int i = 0; i < static_cast<int>(std::size(kMethods)); ++i)
    if (kMethods[i] == s.integrator) integrator_->setCurrentIndex(i);
  tolerance_->setValue(s.integratorErrorTolerance);
  minimumStep_->setValue(s.minimumIntegratorStepSize);
  maximumStep_->setValue(s.maximumIntegratorStepSize);
  maximumSteps_->setValue(s.maximumNumberOfIntegratorSteps);
}

void ForwardDynamicsDialog::writeSettingsFile(const QString& path) {
  const ForwardSettings s = getSettings();
  writeForwardSettings(path.toStdString(), s);
  if (s.initialStates)
    log::info(path.toStdString() + ": starting from " + s.initialStatesSource +
              " is not part of OpenSim's setup file; it keeps states_file " +
              (s.statesFile.empty() ? std::string("empty (the model's defaults).")
                                    : "'" + s.statesFile + "'."));
}

ForwardSettings ForwardDynamicsDialog::getSettings() const {
  ForwardSettings s = base_;
  auto& doc = const_cast<ForwardDynamicsDialog*>(this)->document();
  if (doc.hasModel()) s.modelFile = QFileInfo(doc.getModelPath()).absoluteFilePath().toStdString();
  const std::string controls = controlsFile_->text().toStdString();
  if (controls.empty()) {
    s.controllers.clear();
  } else {
    if (s.controllers.empty()) s.controllers.emplace_back();
    s.controllers.resize(1);
    s.controllers[0].controlsFile = controls;
  }
  s.statesFile = statesFile_->text().toStdString();
  s.initialTime = initialTime_->value();
  switch (getInitialStateSource()) {
    case InitialStateSource::StatesFile:
      break;
    case InitialStateSource::CurrentPose:
      if (!doc.hasModel())
        throw Error(
            "Forward Dynamics: no model is open, so there is no current pose to start from.");
      s.initialStates = std::make_shared<const Table>(
          makeStatesTableFromPose(doc.getModel(), doc.getState(), s.initialTime));
      s.initialStatesSource = "the current pose";
      break;
    case InitialStateSource::LoadedMotion: {
      if (!doc.hasMotion())
        throw Error(
            "Forward Dynamics: no motion is loaded to start from; load one (File > Load Motion) "
            "or choose another initial state.");
      const std::string name = doc.getMotionName().toStdString();
      const double t = motionTime_->value();
      s.initialStates = std::make_shared<const Table>(
          makeStatesTableFromMotion(doc.getModel(), *doc.getMotion(), name, t));
      s.initialStatesSource =
          "the motion " + name + " at t = " + QString::number(t).toStdString() + " s";
      break;
    }
  }
  s.finalTime = finalTime_->value();
  if (!(s.finalTime >= s.initialTime))
    throw Error(
        "Forward Dynamics: the final time is before the initial time; enter a final "
        "time at or after the initial time.");
  s.externalLoadsFile = externalLoads_->text().toStdString();
  s.resultsDirectory = outputFolder_->text().toStdString();
  if (s.resultsDirectory.empty())
    throw Error("Forward Dynamics: no output folder is chosen; name the folder for the results.");
  s.integrator = kMethods[std::max(0, integrator_->currentIndex())];
  s.integratorErrorTolerance = tolerance_->value();
  s.minimumIntegratorStepSize = minimumStep_->value();
  s.maximumIntegratorStepSize = maximumStep_->value();
  if (!(s.minimumIntegratorStepSize <= s.maximumIntegratorStepSize))
    throw Error("Forward Dynamics: the minimum step size is above the maximum; make it smaller.");
  s.maximumNumberOfIntegratorSteps = maximumSteps_->value();
  s.setupPath.clear();  // every path is absolute
  return s;
}

ToolRunner::Job ForwardDynamicsDialog::makeJob() {
  auto data = std::make_shared<RunData>();
  data->settings = getSettings();
  running_ = data;
  return [data](const ProgressCallback& progress) {
    data->results = ::kinesim::run(data->settings, progress);
    for (const std::string& path : writeForwardResults(data->settings, data->results))
      log::info("Wrote " + path + ".");
  };
}

void ForwardDynamicsDialog::takeResults(ToolOutcome outcome) {
  std::shared_ptr<RunData> data = std::move(running_);
  if (outcome != ToolOutcome::Succeeded || !data) return;
  results_ = std::make_unique<ForwardResults>(std::move(data->results));
  QString error;
  if (!document().setMotion(results_->statesDegrees,
                            QString::fromStdString(data->settings.getStatesDegreesOutputPath()),
                            &error))
    throw Error("Forward Dynamics: the result motion could not be shown: " + error.toStdString());
}

}  // namespace kinesim
