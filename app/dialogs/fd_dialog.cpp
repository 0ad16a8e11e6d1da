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
  modelLabel_ = new QLabel;
  modelLabel_->setObjectName("modelLabel");
  getFormLayout()->addWidget(modelLabel_);

  auto* tabs = new QTabWidget;
  tabs->setObjectName("tabs");
  auto* main = new QWidget;
  auto* mainForm = new QFormLayout(main);
  controlsFile_ = addFileRow(mainForm, tr("Controls:"), "controlsFile", this,
                             tr("Controls (*.xml *.sto)"), BrowseKind::OpenFile);
  statesFile_ = addFileRow(mainForm, tr("Initial states:"), "statesFile", this,
                           tr("States (*.sto)"), BrowseKind::OpenFile);
  addTimeRangeRow(mainForm, "initialTime", "finalTime", initialTime_, finalTime_);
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
  resize(600, 380);
  updateForModel();
}

ForwardDynamicsDialog::~ForwardDynamicsDialog() = default;

QString ForwardDynamicsDialog::getSettingsFilter() const {
  return tr("Forward setup files (*.xml)");
}

void ForwardDynamicsDialog::updateForModel() {
  if (!document().hasModel()) {
    modelLabel_->setText(tr("No model open."));
    return;
  }
  modelLabel_->setText(
      tr("Model: %1").arg(QString::fromStdString(document().getModel().getName())));
  if (outputFolder_->text().isEmpty())
    outputFolder_->setText(QFileInfo(document().getModelPath()).absolutePath());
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
  writeForwardSettings(path.toStdString(), getSettings());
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
