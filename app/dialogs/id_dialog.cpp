#include "app/dialogs/id_dialog.h"

#include <cctype>

#include <QCheckBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFileInfo>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <cmath>

#include "app/dialogs/form_widgets.h"
#include "app/document/model_document.h"
#include "core/error.h"
#include "core/io/storage.h"
#include "core/log.h"

namespace kinesim {

namespace {

bool isMusclesKeyword(const std::string& name) {
  std::string lower = name;
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return lower == "muscles";
}

bool excludesMuscles(const std::vector<std::string>& forces) {
  for (const std::string& f : forces)
    if (isMusclesKeyword(f)) return true;
  return false;
}
QString formatCutoff(double hz) { return hz > 0 ? QString::number(hz) + " Hz" : "no filter"; }
}  // namespace

InverseDynamicsDialog::InverseDynamicsDialog(ModelDocument& document, QWidget* parent)
    : ToolDialog(document, tr("Inverse Dynamics"), parent) {
  setObjectName("inverseDynamicsDialog");

  auto* input = new QGroupBox(tr("Input"));
  auto* inputForm = new QFormLayout(input);
  motionFile_ = addFileRow(inputForm, tr("Motion:"), "motionFile", this,
                           tr("Motions (*.mot *.sto)"), BrowseKind::OpenFile);
  connect(motionFile_, &QLineEdit::editingFinished, this,
          &InverseDynamicsDialog::fillTimeRangeFromMotion);
  filter_ = new QCheckBox(tr("Filter coordinates"));
  filter_->setObjectName("filter");
  filter_->setChecked(true);
  cutoff_ = new QDoubleSpinBox;
  cutoff_->setObjectName("cutoff");
  cutoff_->setRange(0.01, 10000);
  cutoff_->setDecimals(2);
  cutoff_->setValue(6);
  cutoff_->setSuffix(" Hz");
  auto* filterRow = new QHBoxLayout;
  filterRow->addWidget(filter_);
  filterRow->addWidget(cutoff_);
  filterRow->addStretch(1);
  inputForm->addRow(tr("Low-pass filter:"), filterRow);
  connect(filter_, &QCheckBox::toggled, cutoff_, &QWidget::setEnabled);
  addTimeRangeRow(inputForm, "startTime", "endTime", startTime_, endTime_);
  externalLoads_ = addFileRow(inputForm, tr("External loads:"), "externalLoads", this,
                              tr("External loads (*.xml)"), BrowseKind::OpenFile);
  // As in OpenSim's dialog: muscles are left out unless asked for, since
  // ID computes the joint torques that the muscles would have to produce.
  excludeMuscles_ = new QCheckBox(tr("Exclude muscles"));
  excludeMuscles_->setObjectName("excludeMuscles");
  excludeMuscles_->setChecked(true);
  excludeMuscles_->setToolTip(
      tr("Leave the model's muscles out of the applied forces (forces_to_exclude: Muscles)."));
  inputForm->addRow(tr("Forces:"), excludeMuscles_);
  compare_ = new QCheckBox(tr("Compare cutoffs:"));
  compare_->setObjectName("compare");
  compareCutoffs_ = new QLineEdit("6, 12, none");
  compareCutoffs_->setObjectName("compareCutoffs");
  compareCutoffs_->setToolTip(tr("Cutoffs in Hz separated by commas; \"none\" for no filter."));
  auto* compareRow = new QHBoxLayout;
  compareRow->addWidget(compare_);
  compareRow->addWidget(compareCutoffs_, 1);
  inputForm->addRow(QString(), compareRow);
  getFormLayout()->addWidget(input);

  auto* output = new QGroupBox(tr("Output"));
  auto* outputForm = new QFormLayout(output);
  outputFolder_ =
      addFileRow(outputForm, tr("Folder:"), "outputFolder", this, QString(), BrowseKind::Folder);
  outputFile_ = new QLineEdit(QString::fromStdString(base_.outputGenForceFile));
  outputFile_->setObjectName("outputFile");
  outputForm->addRow(tr("Generalized forces file:"), outputFile_);
  getFormLayout()->addWidget(output);

  resize(600, 420);
  updateForModel();
}

InverseDynamicsDialog::~InverseDynamicsDialog() = default;

QString InverseDynamicsDialog::getSettingsFilter() const { return tr("ID setup files (*.xml)"); }

void InverseDynamicsDialog::updateForModel() {
  if (showModelLabel()) fillEmptyFolderWithModels(outputFolder_);
}

void InverseDynamicsDialog::showEvent(QShowEvent* event) {
  fillFromLoadedMotion();
  ToolDialog::showEvent(event);
}

void InverseDynamicsDialog::fillFromLoadedMotion() {
  // The loaded motion, when it came from a file and none is chosen yet.
  if (!motionFile_->text().isEmpty() || !document().hasMotion()) return;
  const QString name = document().getMotionName();
  if (!QFileInfo(name).isFile()) return;
  motionFile_->setText(QFileInfo(name).absoluteFilePath());
  fillTimeRangeFromMotion();
}

void InverseDynamicsDialog::fillTimeRangeFromMotion() {
  const QString path = motionFile_->text();
  if (path.isEmpty() || !QFileInfo(path).isFile()) return;
  try {
    const Table motion = readStorage(path.toStdString());
    if (motion.getNumRows() == 0) return;
    startTime_->setValue(motion.getTime(0));
    endTime_->setValue(motion.getTime(motion.getNumRows() - 1));
  } catch (const std::exception& e) {
    setStatus(QString::fromStdString(e.what()), true);
  }
}

void InverseDynamicsDialog::readSettingsFile(const QString& path) {
  const InverseDynamicsSettings s = readInverseDynamicsSettings(path.toStdString());
  fillForm(s);
  base_ = s;
}

void InverseDynamicsDialog::fillForm(const InverseDynamicsSettings& s) {
  motionFile_->setText(
      s.coordinatesFile.empty() ? QString() : makeAbsolutePath(s.resolvePath(s.coordinatesFile)));
  filter_->setChecked(s.lowpassCutoffFrequency > 0);
  if (s.lowpassCutoffFrequency > 0) cutoff_->setValue(s.lowpassCutoffFrequency);
  excludeMuscles_->setChecked(excludesMuscles(s.forcesToExclude));
  externalLoads_->setText(s.externalLoadsFile.empty()
                              ? QString()
                              : makeAbsolutePath(s.resolvePath(s.externalLoadsFile)));
  outputFolder_->setText(makeAbsolutePath(s.resolvePath(s.resultsDirectory)));
  outputFile_->setText(QString::fromStdString(s.outputGenForceFile));
  if (std::isfinite(s.timeRange[0]) && std::isfinite(s.timeRange[1])) {
    startTime_->setValue(s.timeRange[0]);
    endTime_->setValue(s.timeRange[1]);
  } else {
    fillTimeRangeFromMotion();
    if (std::isfinite(s.timeRange[0])) startTime_->setValue(s.timeRange[0]);
    if (std::isfinite(s.timeRange[1])) endTime_->setValue(s.timeRange[1]);
  }
}

void InverseDynamicsDialog::writeSettingsFile(const QString& path) {
  writeInverseDynamicsSettings(path.toStdString(), getSettings());
}

InverseDynamicsSettings InverseDynamicsDialog::getSettings() const {
  InverseDynamicsSettings s = base_;
  auto& doc = const_cast<InverseDynamicsDialog*>(this)->document();
  if (doc.hasModel()) s.modelFile = QFileInfo(doc.getModelPath()).absoluteFilePath().toStdString();
  s.coordinatesFile = motionFile_->text().toStdString();
  if (s.coordinatesFile.empty())
    throw Error(
        "Inverse Dynamics: no motion is chosen; name a motion file (.mot or .sto) or "
        "load one with File > Load Motion....");
  s.lowpassCutoffFrequency = filter_->isChecked() ? cutoff_->value() : -1;
  std::vector<std::string> others;
  for (const std::string& f : s.forcesToExclude)
    if (!isMusclesKeyword(f)) others.push_back(f);
  if (excludeMuscles_->isChecked()) others.insert(others.begin(), "Muscles");
  s.forcesToExclude = others;
  s.timeRange = {startTime_->value(), endTime_->value()};
  if (!(s.timeRange[0] <= s.timeRange[1]))
    throw Error(
        "Inverse Dynamics: the time range ends before it starts; enter an end time at "
        "or after the start time.");
  s.externalLoadsFile = externalLoads_->text().toStdString();
  s.resultsDirectory = outputFolder_->text().toStdString();
  if (s.resultsDirectory.empty())
    throw Error("Inverse Dynamics: no output folder is chosen; name the folder for the results.");
  s.outputGenForceFile = outputFile_->text().toStdString();
  if (s.outputGenForceFile.empty())
    throw Error("Inverse Dynamics: the generalized forces file has no name; enter one.");
  s.setupPath.clear();  // every path is absolute
  return s;
}

std::vector<double> InverseDynamicsDialog::getComparedCutoffs() const {
  std::vector<double> cutoffs;
  for (const QString& part : compareCutoffs_->text().split(',', Qt::SkipEmptyParts)) {
    const QString entry = part.trimmed();
    if (entry.compare("none", Qt::CaseInsensitive) == 0) {
      cutoffs.push_back(-1);
      continue;
    }
    bool ok = false;
    const double hz = entry.toDouble(&ok);
    if (!ok || !(hz > 0) || !std::isfinite(hz))
      throw Error("Inverse Dynamics: the cutoff '" + entry.toStdString() +
                  "' in Compare cutoffs is neither a frequency above 0 Hz nor \"none\".");
    cutoffs.push_back(hz);
  }
  if (cutoffs.empty())
    throw Error("Inverse Dynamics: Compare cutoffs lists no cutoff; enter e.g. \"6, 12, none\".");
  return cutoffs;
}

ToolRunner::Job InverseDynamicsDialog::makeJob() {
  const InverseDynamicsSettings settings = getSettings();
  std::vector<InverseDynamicsSettings> runs;
  if (compare_->isChecked()) {
    // One output file per cutoff: <name>_6Hz.sto, <name>_nofilter.sto.
    const QFileInfo file(QString::fromStdString(settings.outputGenForceFile));
    for (double hz : getComparedCutoffs()) {
      InverseDynamicsSettings s = settings;
      s.lowpassCutoffFrequency = hz;
      const QString suffix = hz > 0 ? "_" + QString::number(hz) + "Hz" : QString("_nofilter");
      s.outputGenForceFile = (file.completeBaseName() + suffix + ".sto").toStdString();
      runs.push_back(s);
    }
  } else {
    runs.push_back(settings);
  }
  auto out = std::make_shared<std::vector<Result>>();
  running_ = out;
  return [out, runs](const ProgressCallback& progress) {
    const double n = static_cast<double>(runs.size());
    for (size_t i = 0; i < runs.size(); ++i) {
      const InverseDynamicsSettings& s = runs[i];
      log::info("Inverse dynamics with " + formatCutoff(s.lowpassCutoffFrequency).toStdString() +
                ".");
      const ProgressCallback part = [&](double fraction, const std::string& status) {
        return !progress || progress((static_cast<double>(i) + fraction) / n, status);
      };
      Result r;
      r.cutoff = s.lowpassCutoffFrequency;
      r.results = ::kinesim::run(s, part);
      writeInverseDynamicsResults(s, r.results);
      r.outputPath = QString::fromStdString(s.getGenForceOutputPath());
      log::info("Wrote " + s.getGenForceOutputPath() + ".");
      out->push_back(std::move(r));
    }
  };
}

void InverseDynamicsDialog::takeResults(ToolOutcome outcome) {
  std::shared_ptr<std::vector<Result>> out = std::move(running_);
  if (outcome != ToolOutcome::Succeeded || !out) return;
  results_ = std::move(*out);
}

}  // namespace kinesim
