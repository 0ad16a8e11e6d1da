#include "app/dialogs/ik_dialog.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QFormLayout>
#include <QGroupBox>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QTableWidget>
#include <algorithm>
#include <cmath>
#include <sstream>

#include "app/dialogs/form_widgets.h"
#include "app/document/model_document.h"
#include "core/error.h"
#include "core/io/trc.h"
#include "core/log.h"
#include "tools/ik/ik_solver.h"
#include "tools/ik/ik_tool.h"

namespace kinesim {

// What one run owns: the settings it ran with, its own copy of the model
// (the document's is the GUI thread's), the solver (kept for re-solving) and
// the results. Destroyed in reverse order: the solver before the model.
struct InverseKinematicsDialog::RunData {
  InverseKinematicsSettings settings;
  std::unique_ptr<Model> model;
  std::unique_ptr<InverseKinematicsSolver> solver;
  InverseKinematicsResults results;
};

namespace {

QString toAbsolute(const InverseKinematicsSettings& s, const std::string& path) {
  return path.empty() ? QString() : makeAbsolutePath(s.resolvePath(path));
}

const char* const kValueTypes[] = {"default_value", "manual_value", "from_file"};

}  // namespace

InverseKinematicsDialog::InverseKinematicsDialog(ModelDocument& document, QWidget* parent)
    : ToolDialog(document, tr("Inverse Kinematics"), parent) {
  setObjectName("inverseKinematicsDialog");

  auto* trial = new QGroupBox(tr("IK trial"));
  auto* trialForm = new QFormLayout(trial);
  markerFile_ = addFileRow(trialForm, tr("Marker data:"), "markerFile", this,
                           tr("Marker data (*.trc)"), BrowseKind::OpenFile);
  coordinateFile_ = addFileRow(trialForm, tr("Coordinate data (optional):"), "coordinateFile", this,
                               tr("Motions (*.mot *.sto)"), BrowseKind::OpenFile);
  addTimeRangeRow(trialForm, "startTime", "endTime", startTime_, endTime_);
  getFormLayout()->addWidget(trial);
  connect(markerFile_, &QLineEdit::editingFinished, this,
          &InverseKinematicsDialog::fillTimeRangeFromMarkers);

  auto* weights = new QGroupBox(tr("Weights"));
  auto* weightsLayout = new QVBoxLayout(weights);
  tasks_ = new QTableWidget(0, 6);
  tasks_->setObjectName("taskTable");
  tasks_->setHorizontalHeaderLabels(
      {tr("Apply"), tr("Type"), tr("Name"), tr("Weight"), tr("Value type"), tr("Value")});
  tasks_->horizontalHeader()->setSectionResizeMode(NameColumn, QHeaderView::Stretch);
  tasks_->verticalHeader()->hide();
  weightsLayout->addWidget(tasks_);
  liveUpdate_ = new QCheckBox(tr("Update while editing"));
  liveUpdate_->setObjectName("liveUpdate");
  liveUpdate_->setToolTip(
      tr("Re-solve every frame and update the motion at each change of a weight or of Apply."));
  weightsLayout->addWidget(liveUpdate_);
  getFormLayout()->addWidget(weights, 1);
  connect(tasks_, &QTableWidget::cellChanged, this, &InverseKinematicsDialog::onTaskEdited);

  auto* output = new QGroupBox(tr("Output"));
  auto* outputForm = new QFormLayout(output);
  outputFile_ = addFileRow(outputForm, tr("Motion file:"), "outputFile", this,
                           tr("Motions (*.mot *.sto)"), BrowseKind::SaveFile);
  getFormLayout()->addWidget(output);

  resize(640, 720);
  updateForModel();
}

InverseKinematicsDialog::~InverseKinematicsDialog() = default;

QString InverseKinematicsDialog::getSettingsFilter() const { return tr("IK setup files (*.xml)"); }

void InverseKinematicsDialog::updateForModel() {
  solved_.reset();  // it solved another model
  if (!showModelLabel(document().hasModel()
                          ? tr(" (%1 markers)").arg(document().getModel().getNumMarkers())
                          : QString()))
    return;
  const Model& model = document().getModel();
  if (base_.tasks.empty() && tasks_->rowCount() == 0) {
    std::vector<IKTask> tasks;
    for (const MarkerDescription& m : model.getDescription().markers) {
      IKTask t;
      t.name = m.name;
      t.weight = 1;
      tasks.push_back(t);
    }
    fillTaskTable(tasks);
  }
}

void InverseKinematicsDialog::readSettingsFile(const QString& path) {
  InverseKinematicsSettings s = readInverseKinematicsSettings(path.toStdString());
  fillForm(s);
  base_ = s;
}

void InverseKinematicsDialog::writeSettingsFile(const QString& path) {
  writeInverseKinematicsSettings(path.toStdString(), getSettings());
}

void InverseKinematicsDialog::fillForm(const InverseKinematicsSettings& s) {
  filling_ = true;
  markerFile_->setText(toAbsolute(s, s.markerFile));
  coordinateFile_->setText(toAbsolute(s, s.coordinateFile));
  outputFile_->setText(toAbsolute(s, s.outputMotionFile));
  fillTaskTable(s.tasks);
  filling_ = false;
  if (std::isfinite(s.timeRange[0]) && std::isfinite(s.timeRange[1])) {
    startTime_->setValue(s.timeRange[0]);
    endTime_->setValue(s.timeRange[1]);
  } else {
    fillTimeRangeFromMarkers();
    if (std::isfinite(s.timeRange[0])) startTime_->setValue(s.timeRange[0]);
    if (std::isfinite(s.timeRange[1])) endTime_->setValue(s.timeRange[1]);
  }
}

void InverseKinematicsDialog::fillTimeRangeFromMarkers() {
  const QString path = markerFile_->text();
  if (path.isEmpty() || !QFileInfo::exists(path)) return;
  try {
    const MarkerData markers = readTrc(path.toStdString());
    if (markers.getNumFrames() == 0) return;
    startTime_->setValue(markers.times.front());
    endTime_->setValue(markers.times.back());
  } catch (const std::exception& e) {
    setStatus(QString::fromStdString(e.what()), true);
  }
}

void InverseKinematicsDialog::fillTaskTable(const std::vector<IKTask>& tasks) {
  const bool wasFilling = filling_;
  filling_ = true;
  tasks_->setRowCount(0);
  tasks_->setRowCount(static_cast<int>(tasks.size()));
  for (int r = 0; r < static_cast<int>(tasks.size()); ++r) {
    const IKTask& t = tasks[r];
    auto* apply = new QTableWidgetItem;
    apply->setFlags(Qt::ItemIsEnabled | Qt::ItemIsUserCheckable | Qt::ItemIsSelectable);
    apply->setCheckState(t.apply ? Qt::Checked : Qt::Unchecked);
    tasks_->setItem(r, ApplyColumn, apply);
    auto* type =
        new QTableWidgetItem(t.type == IKTaskType::Marker ? tr("marker") : tr("coordinate"));
    type->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable);
    tasks_->setItem(r, TypeColumn, type);
    auto* name = new QTableWidgetItem(QString::fromStdString(t.name));
    name->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable);
    tasks_->setItem(r, NameColumn, name);
    tasks_->setItem(r, WeightColumn, new QTableWidgetItem(QString::number(t.weight, 'g', 17)));
    if (t.type == IKTaskType::Coordinate) {
      auto* combo = new QComboBox;
      for (const char* v : kValueTypes) combo->addItem(QString::fromLatin1(v));
      combo->setCurrentIndex(static_cast<int>(t.valueType));
      tasks_->setCellWidget(r, ValueTypeColumn, combo);
      connect(combo, &QComboBox::currentIndexChanged, this, [this, combo] {
        for (int row = 0; row < tasks_->rowCount(); ++row)
          if (tasks_->cellWidget(row, ValueTypeColumn) == combo) onTaskEdited(row, ValueTypeColumn);
      });
      tasks_->setItem(r, ValueColumn, new QTableWidgetItem(QString::number(t.value, 'g', 17)));
    } else {
      auto* none = new QTableWidgetItem;
      none->setFlags(Qt::NoItemFlags);
      tasks_->setItem(r, ValueTypeColumn, none);
      auto* noValue = new QTableWidgetItem;
      noValue->setFlags(Qt::NoItemFlags);
      tasks_->setItem(r, ValueColumn, noValue);
    }
  }
  tasks_->resizeColumnsToContents();
  filling_ = wasFilling;
}

std::vector<IKTask> InverseKinematicsDialog::readTaskTable() const {
  std::vector<IKTask> tasks;
  for (int r = 0; r < tasks_->rowCount(); ++r) {
    IKTask t;
    t.name = tasks_->item(r, NameColumn)->text().toStdString();
    t.type = tasks_->cellWidget(r, ValueTypeColumn) ? IKTaskType::Coordinate : IKTaskType::Marker;
    t.apply = tasks_->item(r, ApplyColumn)->checkState() == Qt::Checked;
    bool ok = false;
    t.weight = tasks_->item(r, WeightColumn)->text().toDouble(&ok);
    if (!ok)
      throw Error("Inverse Kinematics: the weight of task '" + t.name + "' ('" +
                  tasks_->item(r, WeightColumn)->text().toStdString() +
                  "') is not a number; enter a weight of 0 or more.");
    if (auto* combo = qobject_cast<QComboBox*>(tasks_->cellWidget(r, ValueTypeColumn))) {
      t.valueType = static_cast<IKCoordinateValueType>(combo->currentIndex());
      t.value = tasks_->item(r, ValueColumn)->text().toDouble(&ok);
      if (!ok)
        throw Error("Inverse Kinematics: the value of coordinate task '" + t.name +
                    "' is not a number; enter it in the model's units (rad or m).");
    }
    tasks.push_back(t);
  }
  return tasks;
}

int InverseKinematicsDialog::findTaskRow(const QString& name) const {
  for (int r = 0; r < tasks_->rowCount(); ++r)
    if (tasks_->item(r, NameColumn)->text() == name) return r;
  return -1;
}

InverseKinematicsSettings InverseKinematicsDialog::getSettings() const {
  InverseKinematicsSettings s = base_;
  auto& doc = const_cast<InverseKinematicsDialog*>(this)->document();
  if (doc.hasModel()) s.modelFile = QFileInfo(doc.getModelPath()).absoluteFilePath().toStdString();
  s.markerFile = markerFile_->text().toStdString();
  s.coordinateFile = coordinateFile_->text().toStdString();
  s.timeRange = {startTime_->value(), endTime_->value()};
  s.tasks = readTaskTable();
  s.outputMotionFile = outputFile_->text().toStdString();
  // The marker error file goes next to the motion.
  if (!s.outputMotionFile.empty())
    s.resultsDirectory = QFileInfo(outputFile_->text()).absolutePath().toStdString();
  validateInverseKinematicsSettings(s);
  return s;
}

ToolRunner::Job InverseKinematicsDialog::makeJob() {
  auto data = std::make_shared<RunData>();
  data->settings = getSettings();
  running_ = data;
  return [data](const ProgressCallback& progress) {
    data->model = loadIKModel(data->settings);
    data->solver = std::make_unique<InverseKinematicsSolver>(
        *data->model, loadIKMarkers(data->settings), loadIKCoordinates(data->settings),
        data->settings);
    data->results = ::kinesim::run(data->settings, *data->solver, progress);
    if (!data->settings.outputMotionFile.empty())
      writeInverseKinematicsResults(data->settings, data->results);
  };
}

void InverseKinematicsDialog::takeResults(ToolOutcome outcome) {
  std::shared_ptr<RunData> data = std::move(running_);
  if (outcome != ToolOutcome::Succeeded || !data) return;
  results_ = std::make_unique<InverseKinematicsResults>(data->results);
  solved_ = data;
  loadResultMotion(data->settings);
  if (!data->settings.outputMotionFile.empty())
    log::info("Wrote " + data->settings.getOutputMotionPath() + ".");
  emit resultsUpdated();
}

void InverseKinematicsDialog::loadResultMotion(const InverseKinematicsSettings& settings) {
  const QString output = QString::fromStdString(settings.outputMotionFile);
  const QString name = output.isEmpty() ? tr("Inverse kinematics result") : output;
  QString error;
  if (!document().setMotion(results_->coordinates, name, &error))
    throw Error("Inverse Kinematics: the result motion could not be shown: " + error.toStdString());
}

void InverseKinematicsDialog::onTaskEdited(int, int column) {
  if (filling_ || !liveUpdate_->isChecked()) return;
  if (column == TypeColumn || column == NameColumn) return;
  resolveLive();
}

bool InverseKinematicsDialog::resolveLive() {
  if (isRunning() || !document().hasModel()) return false;
  QElapsedTimer clock;
  clock.start();
  try {
    const InverseKinematicsSettings s = getSettings();
    // Reuse the last run's solver when it solved the same trial.
    const bool sameTrial = solved_ && solved_->settings.markerFile == s.markerFile &&
                           solved_->settings.coordinateFile == s.coordinateFile &&
                           solved_->settings.timeRange == s.timeRange &&
                           solved_->settings.constraintWeight == s.constraintWeight;
    if (!sameTrial) {
      auto data = std::make_shared<RunData>();
      data->settings = s;
      data->model = loadIKModel(s);
      data->solver = std::make_unique<InverseKinematicsSolver>(*data->model, loadIKMarkers(s),
                                                               loadIKCoordinates(s), s);
      solved_ = data;
    }
    InverseKinematicsSolver& solver = *solved_->solver;
    const std::vector<IKTask>& old = solver.getTasks();
    const bool sameTaskList =
        old.size() == s.tasks.size() &&
        std::equal(old.begin(), old.end(), s.tasks.begin(), [](const IKTask& a, const IKTask& b) {
          return a.type == b.type && a.name == b.name && a.valueType == b.valueType &&
                 a.value == b.value;
        });
    if (sameTaskList) {
      // The fast path: only weights and apply flags changed.
      for (size_t i = 0; i < old.size(); ++i) {
        const IKTask& now = s.tasks[i];
        if (old[i].weight != now.weight) solver.setTaskWeight(now.type, now.name, now.weight);
        if (solver.getTasks()[i].apply != now.apply)
          solver.setTaskApplied(now.type, now.name, now.apply);
      }
    } else {
      solver.setTasks(s.tasks);
    }
    solved_->settings.tasks = s.tasks;
    auto results = std::make_unique<InverseKinematicsResults>();
    results->solution = solver.solve();
    results->coordinates = makeIKCoordinatesTable(solver.getModel(), results->solution);
    results->markerErrors = makeIKMarkerErrorsTable(results->solution);
    results_ = std::move(results);
    // Under the run's name: the viewer's motion and the plotted curves of
    // that motion follow each edit.
    loadResultMotion(s);
  } catch (const std::exception& e) {
    setStatus(QString::fromStdString(e.what()), true);
    log::error(e.what());
    return false;
  }
  lastLiveMs_ = static_cast<double>(clock.nsecsElapsed()) / 1e6;
  // The summary: the worst frame's RMS and the largest marker error.
  const std::vector<IKFrame>& frames = results_->solution.frames;
  double rmsMean = 0;
  const IKFrame* worst = nullptr;
  for (const IKFrame& f : frames) {
    rmsMean += f.rmsError / static_cast<double>(frames.size());
    if (!worst || f.maxError > worst->maxError) worst = &f;
  }
  std::ostringstream line;
  line << "Update while editing: re-solved " << frames.size() << " frames in " << lastLiveMs_
       << " ms; marker error RMS mean = " << rmsMean;
  if (worst) line << ", max = " << worst->maxError << " (frame " << worst->row << ")";
  line << ".";
  log::info(line.str());
  setStatus(QString::fromStdString(line.str()));
  emit resultsUpdated();
  return true;
}

}  // namespace kinesim
