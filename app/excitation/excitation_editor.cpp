#include "app/excitation/excitation_editor.h"

#include <QAction>
#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QSplitter>
#include <QStatusBar>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QThread>
#include <QToolBar>
#include <QVBoxLayout>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "app/common/file_chooser.h"
#include "app/excitation/control_curve_editor.h"
#include "core/error.h"
#include "core/model/model.h"
#include "core/model/osim_reader.h"
#include "tools/forward/forward_dynamics.h"

namespace kinesim {

namespace {
qint64 nowNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}
}  // namespace

struct ExcitationEditor::Outcome {
  bool ok = false;
  bool cancelled = false;
  QString error;
  ForwardResults results;
  std::shared_ptr<Model> model;
  std::string modelPath;
};

ExcitationEditor::ExcitationEditor(QWidget* parent) : QMainWindow(parent) {
  setWindowTitle(tr("Excitation Editor"));
  buildUi();
  resize(1000, 600);
}

ExcitationEditor::~ExcitationEditor() {
  if (worker_) {
    if (cancel_) *cancel_ = true;
    worker_->wait();
    delete worker_;
    worker_ = nullptr;
  }
}

void ExcitationEditor::buildUi() {
  controlList_ = new QListWidget();
  controlList_->setObjectName("controlList");
  controlList_->setSelectionMode(QAbstractItemView::ExtendedSelection);
  connect(controlList_, &QListWidget::itemSelectionChanged, this, [this] {
    if (!refreshing_) refreshCurrent();
  });

  curve_ = new ControlCurveEditor();
  curve_->setObjectName("curveEditor");
  connect(curve_, &ControlCurveEditor::nodeAddRequested, this,
          [this](int c, double t, double v) { addNode(c, t, v); });
  connect(curve_, &ControlCurveEditor::nodeMoveRequested, this,
          [this](int c, int n, double t, double v) { moveNode(c, n, t, v); });
  connect(curve_, &ControlCurveEditor::nodeRemoveRequested, this,
          [this](int c, int n) { removeNode(c, n); });
  connect(curve_, &ControlCurveEditor::nodeSelected, this, [this](int, int node) {
    if (node >= 0 && node < nodeTable_->rowCount()) nodeTable_->selectRow(node);
  });

  nodeTable_ = new QTableWidget(0, 2);
  nodeTable_->setObjectName("nodeTable");
  nodeTable_->setHorizontalHeaderLabels({tr("time (s)"), tr("value")});
  nodeTable_->horizontalHeader()->setStretchLastSection(true);
  connect(nodeTable_, &QTableWidget::cellChanged, this, &ExcitationEditor::onTableCellChanged);

  useStepsCheck_ = new QCheckBox(tr("Use steps"));
  useStepsCheck_->setObjectName("useStepsCheck");
  connect(useStepsCheck_, &QCheckBox::toggled, this, [this](bool on) {
    if (!refreshing_) setUseSteps(getCurrentControl(), on);
  });
  minSpin_ = new QDoubleSpinBox();
  maxSpin_ = new QDoubleSpinBox();
  for (QDoubleSpinBox* s : {minSpin_, maxSpin_}) {
    s->setRange(-1e6, 1e6);
    s->setDecimals(4);
    s->setSingleStep(0.05);
    connect(s, &QDoubleSpinBox::valueChanged, this, [this](double) {
      if (!refreshing_) setBounds(getCurrentControl(), minSpin_->value(), maxSpin_->value());
    });
  }
  minSpin_->setObjectName("minSpin");
  maxSpin_->setObjectName("maxSpin");

  auto* right = new QWidget();
  auto* rl = new QVBoxLayout(right);
  auto* props = new QFormLayout();
  props->addRow(useStepsCheck_);
  props->addRow(tr("Min:"), minSpin_);
  props->addRow(tr("Max:"), maxSpin_);
  rl->addLayout(props);
  rl->addWidget(nodeTable_, 1);

  auto* splitter = new QSplitter();
  splitter->addWidget(controlList_);
  splitter->addWidget(curve_);
  splitter->addWidget(right);
  splitter->setStretchFactor(1, 3);
  setCentralWidget(splitter);

  QToolBar* bar = addToolBar(tr("Controls"));
  bar->addAction(tr("New"), this, &ExcitationEditor::onNew);
  bar->addAction(tr("Open..."), this, &ExcitationEditor::onOpen);
  bar->addAction(tr("Save"), this, [this] { onSave(false); });
  bar->addAction(tr("Save As..."), this, [this] { onSave(true); });
  bar->addSeparator();
  // What Simulate runs: a forward setup's model, initial states, times and
  // integrator (its controls open too when none are open yet).
  QAction* loadSetup =
      bar->addAction(tr("Load Forward Setup..."), this, &ExcitationEditor::onLoadForwardSetup);
  loadSetup->setObjectName("loadForwardSetupAction");
  simulateButton_ = new QPushButton(tr("Simulate"));
  simulateButton_->setObjectName("simulateButton");
  connect(simulateButton_, &QPushButton::clicked, this, [this] { simulate(); });
  bar->addWidget(simulateButton_);
  updateCheck_ = new QCheckBox(tr("Update while editing"));
  updateCheck_->setObjectName("updateWhileEditing");
  bar->addWidget(updateCheck_);
  auto* cancelButton = new QPushButton(tr("Cancel"));
  connect(cancelButton, &QPushButton::clicked, this, &ExcitationEditor::cancelSimulation);
  bar->addWidget(cancelButton);

  statusLabel_ = new QLabel();
  statusLabel_->setObjectName("statusLabel");
  statusBar()->addWidget(statusLabel_, 1);
  refreshList();
}

// --- The ControlSet -----------------------------------------------------------

bool ExcitationEditor::openControlSet(const QString& path, QString* error) {
  try {
    ControlSet set = readControlsFile(path.toStdString());
    setControlSet(set);
    filePath_ = path;
    modified_ = false;
    setStatus(tr("Opened %1 (%2 controls).").arg(path).arg(set_.controls.size()));
    return true;
  } catch (const std::exception& e) {
    if (error) *error = QString::fromStdString(e.what());
    setStatus(QString::fromStdString(e.what()));
    return false;
  }
}

void ExcitationEditor::newControlSet(const QStringList& actuatorNames, double t0, double t1) {
  ControlSet set;
  set.name = "Control Set";
  for (const QString& name : actuatorNames) {
    Control c;
    c.name = name.toStdString() + ".excitation";
    c.xNodes = {{t0, 0.0}, {t1, 0.0}};
    set.controls.push_back(c);
  }
  setControlSet(set);
  filePath_.clear();
  modified_ = true;
}

bool ExcitationEditor::saveControlSet(const QString& path, QString* error) {
  try {
    writeControlSet(path.toStdString(), set_);
    filePath_ = path;
    modified_ = false;
    setStatus(tr("Saved %1.").arg(path));
    return true;
  } catch (const std::exception& e) {
    if (error) *error = QString::fromStdString(e.what());
    setStatus(QString::fromStdString(e.what()));
    return false;
  }
}

void ExcitationEditor::setControlSet(const ControlSet& set) {
  set_ = set;
  modified_ = true;
  refreshList();
  if (!set_.controls.empty()) selectControls({0});
  emit controlSetChanged();
}

// --- Selection --------------------------------------------------------------

void ExcitationEditor::selectControls(const std::vector<int>& controls) {
  refreshing_ = true;
  controlList_->clearSelection();
  for (int i : controls)
    if (i >= 0 && i < controlList_->count()) controlList_->item(i)->setSelected(true);
  if (!controls.empty() && controls[0] >= 0 && controls[0] < controlList_->count())
    controlList_->setCurrentRow(controls[0], QItemSelectionModel::Select);
  refreshing_ = false;
  refreshCurrent();
}

std::vector<int> ExcitationEditor::getSelectedControls() const {
  std::vector<int> out;
  for (int i = 0; i < controlList_->count(); ++i)
    if (controlList_->item(i)->isSelected()) out.push_back(i);
  return out;
}

int ExcitationEditor::getCurrentControl() const {
  const int row = controlList_->currentRow();
  if (row >= 0 && row < controlList_->count() && controlList_->item(row)->isSelected()) return row;
  const std::vector<int> sel = getSelectedControls();
  return sel.empty() ? -1 : sel[0];
}

void ExcitationEditor::refreshList() {
  refreshing_ = true;
  controlList_->clear();
  for (const Control& c : set_.controls) {
    QString text = QString::fromStdString(c.name);
    if (c.type == ControlType::Constant) text += tr(" (constant)");
    controlList_->addItem(text);
  }
  refreshing_ = false;
  // The time axis: the forward run's range, widened to every node.
  const double inf = std::numeric_limits<double>::infinity();
  double t0 = hasSettings_ ? settings_.initialTime : inf;
  double t1 = hasSettings_ ? settings_.finalTime : -inf;
  for (const Control& c : set_.controls)
    for (const ControlLinearNode& n : c.xNodes) {
      t0 = std::min(t0, n.t);
      t1 = std::max(t1, n.t);
    }
  if (std::isfinite(t0) && std::isfinite(t1)) curve_->setTimeRange(t0, t1);
  refreshCurrent();
}

void ExcitationEditor::refreshCurrent() {
  const int current = getCurrentControl();
  curve_->setControls(&set_, getSelectedControls(), current);
  refreshing_ = true;
  const Control* c = current >= 0 ? &set_.controls[current] : nullptr;
  useStepsCheck_->setEnabled(c && c->type == ControlType::Linear);
  minSpin_->setEnabled(c != nullptr);
  maxSpin_->setEnabled(c != nullptr);
  useStepsCheck_->setChecked(c && c->useSteps);
  minSpin_->setValue(c ? c->defaultMin : 0);
  maxSpin_->setValue(c ? c->defaultMax : 0);
  refreshing_ = false;
  refreshTable();
}

void ExcitationEditor::refreshTable() {
  refreshing_ = true;
  const int current = getCurrentControl();
  const Control* c = current >= 0 ? &set_.controls[current] : nullptr;
  const int rows = c ? static_cast<int>(c->xNodes.size()) : 0;
  nodeTable_->setRowCount(rows);
  for (int r = 0; r < rows; ++r) {
    const double v[2] = {c->xNodes[r].t, c->xNodes[r].value};
    for (int k = 0; k < 2; ++k) {
      // Shortest text that reads back as the same double. Items are
      // updated in place: this runs inside an item's own cellChanged.
      const QString text = QString::number(v[k], 'g', QLocale::FloatingPointShortest);
      if (QTableWidgetItem* item = nodeTable_->item(r, k))
        item->setText(text);
      else
        nodeTable_->setItem(r, k, new QTableWidgetItem(text));
    }
  }
  if (c && curve_->getSelectedNode() >= 0 && curve_->getSelectedNode() < rows)
    nodeTable_->selectRow(curve_->getSelectedNode());
  refreshing_ = false;
}

// --- Edits --------------------------------------------------------------------

bool ExcitationEditor::validNode(int control, int node) const {
  return control >= 0 && control < static_cast<int>(set_.controls.size()) && node >= 0 &&
         node < static_cast<int>(set_.controls[control].xNodes.size());
}

bool ExcitationEditor::addNode(int control, double t, double value) {
  if (control < 0 || control >= static_cast<int>(set_.controls.size())) return false;
  Control& c = set_.controls[control];
  if (c.type != ControlType::Linear || !std::isfinite(t) || !std::isfinite(value)) return false;
  auto at = std::upper_bound(c.xNodes.begin(), c.xNodes.end(), t,
                             [](double time, const ControlLinearNode& n) { return time < n.t; });
  c.xNodes.insert(at, ControlLinearNode{t, value});
  edited();
  return true;
}

bool ExcitationEditor::moveNode(int control, int node, double t, double value) {
  if (!validNode(control, node) || !std::isfinite(t) || !std::isfinite(value)) return false;
  std::vector<ControlLinearNode>& n = set_.controls[control].xNodes;
  if (node > 0) t = std::max(t, n[node - 1].t);
  if (node + 1 < static_cast<int>(n.size())) t = std::min(t, n[node + 1].t);
  n[node] = {t, value};
  edited();
  return true;
}

bool ExcitationEditor::removeNode(int control, int node) {
  if (!validNode(control, node)) return false;
  std::vector<ControlLinearNode>& n = set_.controls[control].xNodes;
  n.erase(n.begin() + node);
  edited();
  return true;
}

bool ExcitationEditor::setUseSteps(int control, bool useSteps) {
  if (control < 0 || control >= static_cast<int>(set_.controls.size())) return false;
  set_.controls[control].useSteps = useSteps;
  edited();
  return true;
}

bool ExcitationEditor::setBounds(int control, double min, double max) {
  if (control < 0 || control >= static_cast<int>(set_.controls.size())) return false;
  set_.controls[control].defaultMin = min;
  set_.controls[control].defaultMax = max;
  edited();
  return true;
}

void ExcitationEditor::onTableCellChanged(int row, int column) {
  if (refreshing_) return;
  const int current = getCurrentControl();
  if (!validNode(current, row)) return;
  bool ok = false;
  const double v = nodeTable_->item(row, column)->text().toDouble(&ok);
  const ControlLinearNode n = set_.controls[current].xNodes[row];
  if (!ok || !std::isfinite(v)) {
    setStatus(tr("'%1' is not a number.").arg(nodeTable_->item(row, column)->text()));
    refreshTable();
    return;
  }
  moveNode(current, row, column == 0 ? v : n.t, column == 1 ? v : n.value);
}

void ExcitationEditor::edited() {
  modified_ = true;
  refreshCurrent();
  emit controlSetChanged();
  if (isUpdateWhileEditing() && hasSettings_) simulate();
}

// --- Simulation ---------------------------------------------------------------

bool ExcitationEditor::loadForwardSetup(const QString& path, QString* error) {
  try {
    setForwardSettings(readForwardSettings(path.toStdString()));
  } catch (const std::exception& e) {
    if (error) *error = QString::fromStdString(e.what());
    setStatus(QString::fromStdString(e.what()));
    return false;
  }
  // Nothing open yet: start from the setup's own controls.
  if (set_.controls.empty()) {
    for (const ControlSetControllerSettings& c : settings_.controllers) {
      if (!c.enabled || c.controlsFile.empty() || c.controlsFile == "Unassigned") continue;
      openControlSet(QString::fromStdString(settings_.resolvePath(c.controlsFile)), error);
      break;
    }
  }
  return true;
}

void ExcitationEditor::setForwardSettings(const ForwardSettings& settings) {
  settings_ = settings;
  hasSettings_ = true;
  refreshList();
}

void ExcitationEditor::setUpdateWhileEditing(bool on) { updateCheck_->setChecked(on); }

bool ExcitationEditor::isUpdateWhileEditing() const { return updateCheck_->isChecked(); }

bool ExcitationEditor::simulate() {
  if (!hasSettings_) {
    setStatus(tr("Load a forward dynamics setup to simulate."));
    return false;
  }
  requestStartNs_ = nowNs();
  if (worker_) {
    // The newest controls win: stop this run and start again when it ends.
    rerunPending_ = true;
    if (cancel_) *cancel_ = true;
    return true;
  }
  startWorker();
  return true;
}

void ExcitationEditor::cancelSimulation() {
  rerunPending_ = false;
  if (cancel_) *cancel_ = true;
}

void ExcitationEditor::startWorker() {
  if (!tempDir_) tempDir_ = std::make_unique<QTemporaryDir>();
  const std::string controlsPath = tempDir_->filePath("edited_controls.xml").toStdString();
  cancel_ = std::make_shared<std::atomic<bool>>(false);
  outcome_ = std::make_shared<Outcome>();
  rerunPending_ = false;
  const ForwardSettings settings = settings_;
  const ControlSet controls = set_;
  std::shared_ptr<Model> model = model_;
  const std::string modelPath = modelPath_;
  auto cancel = cancel_;
  auto outcome = outcome_;
  worker_ = QThread::create([=]() mutable {
    try {
      const std::string path = settings.resolvePath(settings.modelFile);
      if (!model || modelPath != path) {
        OsimReadOptions o;
        o.findMeshes = false;
        model = std::shared_ptr<Model>(loadModel(path, o));
      }
      outcome->model = model;
      outcome->modelPath = path;
      // The model still holds the previous run's control function, which
      // points into that run's (destroyed) controls, and run() evaluates
      // forces while projecting the initial state before it installs its
      // own: clear it, so every run starts as on a freshly loaded model.
      model->setControlFunction({});
      // The tool reads controls from its controllers' files: give it one
      // holding exactly the edited set.
      writeControlSet(controlsPath, controls);
      ForwardSettings s = settings;
      s.controllers = {ControlSetControllerSettings{"ControlSetController", controlsPath, true}};
      ForwardRunOptions options;
      options.keepPartialResults = false;
      outcome->results = run(
          s, *model, [cancel](double, const std::string&) { return !*cancel; }, options);
      outcome->ok = true;
    } catch (const Cancelled&) {
      outcome->cancelled = true;
    } catch (const std::exception& e) {
      outcome->error = QString::fromStdString(e.what());
    }
  });
  connect(worker_, &QThread::finished, this, &ExcitationEditor::onWorkerDone, Qt::QueuedConnection);
  simulateButton_->setEnabled(false);
  setStatus(tr("Simulating..."));
  emit simulationStarted();
  worker_->start();
}

void ExcitationEditor::onWorkerDone() {
  if (!worker_) return;
  worker_->wait();
  delete worker_;
  worker_ = nullptr;
  simulateButton_->setEnabled(true);
  const std::shared_ptr<Outcome> outcome = outcome_;
  outcome_.reset();
  if (outcome->model) {
    model_ = outcome->model;
    modelPath_ = outcome->modelPath;
  }
  if (rerunPending_) {
    startWorker();
    return;
  }
  if (outcome->ok) {
    lastResults_ = std::move(outcome->results);
    hasResults_ = true;
    ++runsCompleted_;
    lastLatencyMs_ = (nowNs() - requestStartNs_) * 1e-6;
    setStatus(tr("Simulated %1 rows in %2 ms.")
                  .arg(lastResults_.states.getNumRows())
                  .arg(lastLatencyMs_, 0, 'f', 1));
    emit simulationFinished(lastResults_.statesDegrees, lastResults_.controls);
  } else if (outcome->cancelled) {
    setStatus(tr("Simulation cancelled."));
  } else {
    setStatus(outcome->error);
    emit simulationFailed(outcome->error);
  }
}

void ExcitationEditor::setStatus(const QString& text) { statusLabel_->setText(text); }

QString ExcitationEditor::getStatusText() const { return statusLabel_->text(); }

// --- Menu actions -----------------------------------------------------------

void ExcitationEditor::onOpen() {
  const QString path =
      chooseOpenFile(this, tr("Open Controls"), QString(), tr("Controls (*.xml *.sto)"));
  if (!path.isEmpty()) openControlSet(path);
}

void ExcitationEditor::onLoadForwardSetup() {
  const QString path =
      chooseOpenFile(this, tr("Load Forward Setup"), QString(), tr("Forward setup files (*.xml)"));
  if (path.isEmpty()) return;
  if (loadForwardSetup(path))
    setStatus(tr("Forward setup %1: %2 to %3 s; Simulate runs it with these controls.")
                  .arg(QFileInfo(path).fileName())
                  .arg(settings_.initialTime)
                  .arg(settings_.finalTime));
}

void ExcitationEditor::onSave(bool saveAs) {
  QString path = filePath_;
  if (saveAs || path.isEmpty() || path.endsWith(".sto"))
    path = chooseSaveFile(this, tr("Save Controls"), path, tr("Controls (*.xml)"));
  if (!path.isEmpty()) saveControlSet(path);
}

void ExcitationEditor::onNew() {
  QStringList names;
  if (model_ && !worker_) {
    for (int a = 0; a < model_->getNumActuators(); ++a)
      names << QString::fromStdString(model_->getActuator(a).name);
  } else {
    for (const Control& c : set_.controls) names << QString::fromStdString(c.getActuatorName());
  }
  newControlSet(names, curve_->getStartTime(), curve_->getEndTime());
}

}  // namespace kinesim
