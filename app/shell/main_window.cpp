#include "app/shell/main_window.h"

#include <QCloseEvent>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileInfo>
#include <QMessageBox>
#include <QMimeData>
#include <QStatusBar>

#include "app/dialogs/fd_dialog.h"
#include "app/dialogs/id_dialog.h"
#include "app/dialogs/ik_dialog.h"
#include "app/document/model_document.h"
#include "app/excitation/excitation_editor.h"
#include "app/panels/coordinates_panel.h"
#include "app/panels/messages_panel.h"
#include "app/panels/motion_player.h"
#include "app/panels/motion_toolbar.h"
#include "app/panels/navigator_panel.h"
#include "app/plotter/plotter_window.h"
#include "app/shell/file_controller.h"
#include "app/shell/file_kinds.h"
#include "app/shell/settings.h"
#include "app/viewer/model_view.h"
#include "core/log.h"
#include "tools/ik/ik_results.h"

namespace kinesim {

namespace {
// Settings keys of the options the window remembers.
const char* const kShowMarkers = "view/showMarkers";
const char* const kShowMuscles = "view/showMuscles";
const char* const kShowBodyFrames = "view/showBodyFrames";
const char* const kShowFloor = "view/showFloor";
const char* const kPlaybackSpeed = "playback/speed";
const char* const kPlaybackLoop = "playback/loop";

QStringList getOpenableLocalFiles(const QMimeData* mime) {
  QStringList paths;
  if (!mime || !mime->hasUrls()) return paths;
  for (const QUrl& url : mime->urls())
    if (url.isLocalFile() && isOpenableFile(url.toLocalFile())) paths << url.toLocalFile();
  return paths;
}
}  // namespace

MainWindow::MainWindow(const QString& settingsPath, QWidget* parent)
    : QMainWindow(parent),
      document_(std::make_unique<ModelDocument>()),
      settings_(std::make_unique<AppSettings>(settingsPath)) {
  setObjectName("mainWindow");
  setWindowTitle(tr("Kinesim"));
  setAcceptDrops(true);
  setDockOptions(dockOptions() | QMainWindow::AllowTabbedDocks);

  // Messages first, so it shows what the other pieces log while they start.
  messages_ = new MessagesPanel;
  files_ = new FileController(*document_, *settings_, this);
  actions_ = createMainActions(*this);

  view_ = createModelView(*document_, this);
  view_->setObjectName("modelView");
  setCentralWidget(view_);

  navigator_ = new NavigatorPanel(*document_);
  coordinates_ = new CoordinatesPanel(*document_);
  addDock(navigator_, tr("Navigator"), "navigatorDock", Qt::LeftDockWidgetArea);
  addDock(coordinates_, tr("Coordinates"), "coordinatesDock", Qt::RightDockWidgetArea);
  addDock(messages_, tr("Messages"), "messagesDock", Qt::BottomDockWidgetArea);

  player_ = new MotionPlayer(*document_, this);
  motionToolbar_ = new MotionToolbar(*document_, *player_, this);
  addToolBar(Qt::BottomToolBarArea, motionToolbar_);
  actions_.windowMenu->addSeparator();
  actions_.windowMenu->addAction(motionToolbar_->toggleViewAction());

  errorBox_ =
      new QMessageBox(QMessageBox::Warning, tr("Kinesim"), QString(), QMessageBox::Ok, this);
  errorBox_->setObjectName("errorBox");
  errorBox_->setModal(false);
  errorBox_->setWindowModality(Qt::NonModal);

  connectActions();
  restoreSettings();
  updateForModel();
  statusBar()->showMessage(tr("Ready"));
}

MainWindow::~MainWindow() {
  // The view, the panels, the toolbar and the player refer to the document,
  // a member destroyed before QWidget deletes its children: delete them now.
  // The dialogs first: they stop their running tools.
  delete ikDialog_;
  delete idDialog_;
  delete fdDialog_;
  delete excitationEditor_;  // cancels and waits for its simulation
  delete plotter_;           // holds the document for its muscle sweeps
  delete player_;
  delete motionToolbar_;
  for (QDockWidget* d : findChildren<QDockWidget*>(QString(), Qt::FindDirectChildrenOnly)) delete d;
  delete takeCentralWidget();
  delete files_;
}

QDockWidget* MainWindow::addDock(QWidget* panel, const QString& title, const char* name,
                                 Qt::DockWidgetArea area) {
  auto* dock = new QDockWidget(title, this);
  dock->setObjectName(QLatin1String(name));
  dock->setWidget(panel);
  addDockWidget(area, dock);
  actions_.windowMenu->addAction(dock->toggleViewAction());
  return dock;
}

void MainWindow::connectActions() {
  const MainActions& a = actions_;
  FileController* f = files_;
  connect(a.openModel, &QAction::triggered, f, &FileController::chooseAndOpenModel);
  connect(a.recentMenu, &QMenu::aboutToShow, this, &MainWindow::rebuildRecentMenu);
  connect(a.clearRecent, &QAction::triggered, this, [this] {
    settings_->clearRecentFiles();
    rebuildRecentMenu();
  });
  connect(a.closeModel, &QAction::triggered, document_.get(), &ModelDocument::closeModel);
  connect(a.loadMotion, &QAction::triggered, f, &FileController::chooseAndOpenMotion);
  connect(a.loadMarkers, &QAction::triggered, f, &FileController::chooseAndOpenMarkers);
  connect(a.saveModelAs, &QAction::triggered, f, &FileController::chooseAndSaveModelAs);
  connect(a.quit, &QAction::triggered, this, &QWidget::close);

  connect(a.resetPose, &QAction::triggered, document_.get(), &ModelDocument::resetPose);
  connect(a.copyMessages, &QAction::triggered, messages_, &MessagesPanel::copyToClipboard);
  connect(a.clearMessages, &QAction::triggered, messages_, &MessagesPanel::clear);

  connect(a.viewFront, &QAction::triggered, this,
          [this] { view_->setCameraPreset(CameraPreset::Front); });
  connect(a.viewSide, &QAction::triggered, this,
          [this] { view_->setCameraPreset(CameraPreset::Side); });
  connect(a.viewTop, &QAction::triggered, this,
          [this] { view_->setCameraPreset(CameraPreset::Top); });
  connect(a.fitToModel, &QAction::triggered, view_, &ModelView::fitToModel);
  connect(a.showMarkers, &QAction::toggled, view_, &ModelView::setShowMarkers);
  connect(a.showMuscles, &QAction::toggled, view_, &ModelView::setShowMuscles);
  connect(a.showBodyFrames, &QAction::toggled, view_, &ModelView::setShowBodyFrames);
  connect(a.showFloor, &QAction::toggled, view_, &ModelView::setShowFloor);

  connect(a.inverseKinematics, &QAction::triggered, this,
          [this] { openInverseKinematicsDialog(); });
  connect(a.inverseDynamics, &QAction::triggered, this, [this] { openInverseDynamicsDialog(); });
  connect(a.forwardDynamics, &QAction::triggered, this, [this] { openForwardDynamicsDialog(); });
  connect(a.plot, &QAction::triggered, this, [this] { openPlotter(); });
  connect(a.excitationEditor, &QAction::triggered, this, [this] { openExcitationEditor(); });

  connect(a.about, &QAction::triggered, this, &MainWindow::showAbout);

  connect(view_, &ModelView::picked, navigator_, &NavigatorPanel::selectItem);
  connect(f, &FileController::errorOccurred, this, &MainWindow::showError);
  // Queued: a file opened from the Open Recent menu must not have its own
  // action deleted under it.
  connect(f, &FileController::recentFilesChanged, this, &MainWindow::rebuildRecentMenu,
          Qt::QueuedConnection);
  connect(document_.get(), &ModelDocument::modelChanged, this, &MainWindow::updateForModel);
  connect(document_.get(), &ModelDocument::motionChanged, this, &MainWindow::updateForModel);
}

void MainWindow::restoreSettings() {
  const QByteArray geometry = settings_->getWindowGeometry();
  if (geometry.isEmpty() || !restoreGeometry(geometry)) resize(1280, 800);
  restoreState(settings_->getWindowState());
  // The view starts with its own defaults; tell it the remembered choices
  // even where they equal the actions' initial state.
  const auto restoreToggle = [this](QAction* action, const char* key,
                                    void (ModelView::*apply)(bool)) {
    action->setChecked(settings_->getFlag(key, action->isChecked()));
    (view_->*apply)(action->isChecked());
  };
  restoreToggle(actions_.showMarkers, kShowMarkers, &ModelView::setShowMarkers);
  restoreToggle(actions_.showMuscles, kShowMuscles, &ModelView::setShowMuscles);
  restoreToggle(actions_.showBodyFrames, kShowBodyFrames, &ModelView::setShowBodyFrames);
  restoreToggle(actions_.showFloor, kShowFloor, &ModelView::setShowFloor);
  player_->setSpeed(settings_->getNumber(kPlaybackSpeed, 1.0));
  motionToolbar_->getLoopAction()->setChecked(settings_->getFlag(kPlaybackLoop, false));
  rebuildRecentMenu();
}

void MainWindow::saveSettings() {
  settings_->setWindowLayout(saveGeometry(), saveState());
  settings_->setFlag(kShowMarkers, actions_.showMarkers->isChecked());
  settings_->setFlag(kShowMuscles, actions_.showMuscles->isChecked());
  settings_->setFlag(kShowBodyFrames, actions_.showBodyFrames->isChecked());
  settings_->setFlag(kShowFloor, actions_.showFloor->isChecked());
  settings_->setNumber(kPlaybackSpeed, player_->getSpeed());
  settings_->setFlag(kPlaybackLoop, player_->isLooping());
  settings_->sync();
}

void MainWindow::closeEvent(QCloseEvent* event) {
  player_->pause();
  saveSettings();
  event->accept();
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
  if (!getOpenableLocalFiles(event->mimeData()).isEmpty()) event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event) {
  const QStringList paths = getOpenableLocalFiles(event->mimeData());
  if (paths.isEmpty()) return;
  event->acceptProposedAction();
  files_->openFiles(paths);
}

void MainWindow::showError(const QString& title, const QString& message) {
  lastError_ = message;
  statusBar()->showMessage(title + ": " + message);
  errorBox_->setText(title);
  errorBox_->setInformativeText(message);
  errorBox_->show();
  errorBox_->raise();
}

void MainWindow::rebuildRecentMenu() {
  QMenu* menu = actions_.recentMenu;
  menu->clear();
  const QStringList files = settings_->getRecentFiles();
  for (int i = 0; i < files.size(); ++i) {
    const QString path = files[i];
    QAction* a = menu->addAction(QString("&%1 %2").arg(i + 1).arg(QFileInfo(path).fileName()));
    a->setToolTip(path);
    a->setStatusTip(path);
    a->setData(path);
    connect(a, &QAction::triggered, this, [this, path] {
      if (!files_->openFile(path) && !QFileInfo::exists(path)) {
        settings_->removeRecentFile(path);
        QMetaObject::invokeMethod(this, &MainWindow::rebuildRecentMenu, Qt::QueuedConnection);
      }
    });
  }
  if (!files.isEmpty()) menu->addSeparator();
  menu->addAction(actions_.clearRecent);
  actions_.clearRecent->setEnabled(!files.isEmpty());
}

void MainWindow::updateForModel() {
  const bool has = document_->hasModel();
  for (QAction* a : {actions_.closeModel, actions_.loadMotion, actions_.loadMarkers,
                     actions_.saveModelAs, actions_.resetPose, actions_.inverseKinematics,
                     actions_.inverseDynamics, actions_.forwardDynamics, actions_.plot})
    a->setEnabled(has);
  if (!has) {
    setWindowTitle(tr("Kinesim"));
    return;
  }
  QString title = QString::fromStdString(document_->getModel().getName());
  if (document_->hasMotion()) title += " - " + QFileInfo(document_->getMotionName()).fileName();
  setWindowTitle(title + " - " + tr("Kinesim"));
  setWindowFilePath(document_->getModelPath());
}

namespace {
// Makes the dialog on first use (calling `made` on it once), then shows it.
template <class Dialog, class Made>
Dialog* openDialog(Dialog*& dialog, ModelDocument& document, QWidget* parent, Made made) {
  if (!dialog) {
    dialog = new Dialog(document, parent);
    made(dialog);
  }
  dialog->show();
  dialog->raise();
  dialog->activateWindow();
  return dialog;
}

template <class Window>
void showWindow(Window* w) {
  w->show();
  w->raise();
  w->activateWindow();
}

// A result's name in the plotter: its file's name, or `fallback`.
QString getTableName(const std::string& path, const QString& fallback) {
  const QString name = QFileInfo(QString::fromStdString(path)).fileName();
  return name.isEmpty() ? fallback : name;
}
}  // namespace

InverseKinematicsDialog* MainWindow::openInverseKinematicsDialog() {
  return openDialog(ikDialog_, *document_, this,
                    [this](InverseKinematicsDialog* d) { connectDialogResults(d); });
}

InverseDynamicsDialog* MainWindow::openInverseDynamicsDialog() {
  return openDialog(idDialog_, *document_, this,
                    [this](InverseDynamicsDialog* d) { connectDialogResults(d); });
}

ForwardDynamicsDialog* MainWindow::openForwardDynamicsDialog() {
  return openDialog(fdDialog_, *document_, this,
                    [this](ForwardDynamicsDialog* d) { connectDialogResults(d); });
}

PlotterWindow* MainWindow::ensurePlotter() {
  if (!plotter_) {
    plotter_ = new PlotterWindow(this);
    plotter_->setObjectName("plotterWindow");
    plotter_->setDocument(document_.get());
  }
  return plotter_;
}

PlotterWindow* MainWindow::openPlotter() {
  PlotterWindow* p = ensurePlotter();
  showWindow(p);
  return p;
}

ExcitationEditor* MainWindow::openExcitationEditor() {
  if (!excitationEditor_) {
    excitationEditor_ = new ExcitationEditor(this);
    excitationEditor_->setObjectName("excitationEditor");
    connect(
        excitationEditor_, &ExcitationEditor::simulationFinished, this,
        [this](const Table& statesDegrees, const Table& controls) {
          const QString name =
              tr("Excitation editor: %1")
                  .arg(QString::fromStdString(excitationEditor_->getForwardSettings().name));
          QString error;
          // The editor's model is the setup's; the document plays the
          // motion if it has the same coordinates.
          if (!document_->hasModel() || !document_->setMotion(statesDegrees, name, &error))
            log::warn(
                "The excitation editor's result was not loaded into the viewer: " +
                (document_->hasModel() ? error.toStdString() : std::string("no model is open")) +
                ".");
          addForwardResultsToPlotter(QStringLiteral("excitation_editor"), statesDegrees, controls);
          // Simulate plays the result; while edits re-simulate, a playing
          // motion goes on playing (now the newest result).
          if (!player_->isPlaying()) playFromStart();
        });
  }
  // Without a setup of its own, the editor simulates what the Forward
  // Dynamics dialog describes, starting from its controls file.
  if (fdDialog_ && !excitationEditor_->hasForwardSettings()) {
    try {
      const ForwardSettings fd = fdDialog_->getSettings();
      excitationEditor_->setForwardSettings(fd);
      if (excitationEditor_->getControlSet().controls.empty())
        for (const ControlSetControllerSettings& c : fd.controllers)
          if (c.enabled && !c.controlsFile.empty() && c.controlsFile != "Unassigned") {
            QString error;
            if (!excitationEditor_->openControlSet(
                    QString::fromStdString(fd.resolvePath(c.controlsFile)), &error))
              log::warn("Excitation editor: " + error.toStdString());
            break;
          }
    } catch (const std::exception&) {
      // The dialog's form cannot run yet: the editor waits for a setup.
    }
  }
  showWindow(excitationEditor_);
  return excitationEditor_;
}

void MainWindow::connectDialogResults(InverseKinematicsDialog* ik) {
  connect(ik, &InverseKinematicsDialog::resultsUpdated, this, [this, ik] {
    const InverseKinematicsResults* r = ik->getResults();
    if (!r) return;
    // The motion reaches the plotter through the document (the dialog shows
    // it in the viewer first, and the plotter follows the document's motion,
    // named by its file); its per-frame errors are added here under that
    // name, whether or not the setup writes them to a file.
    PlotterWindow* p = ensurePlotter();
    const QString motion = p->getDocumentMotionTableName();
    p->addTable(
        (motion.isEmpty() ? QStringLiteral("inverse_kinematics") : motion) + " marker errors",
        r->markerErrors.getNumColumns() > 0 ? r->markerErrors
                                            : makeIKMarkerErrorsTable(r->solution));
  });
}

void MainWindow::connectDialogResults(InverseDynamicsDialog* id) {
  connect(id, &ToolDialog::runFinished, this, [this, id](ToolOutcome outcome) {
    if (outcome != ToolOutcome::Succeeded || id->getResults().empty()) return;
    PlotterWindow* p = ensurePlotter();
    const auto& results = id->getResults();
    for (const InverseDynamicsDialog::Result& r : results)
      p->addTable(getTableName(r.outputPath.toStdString(), QStringLiteral("inverse_dynamics")),
                  r.results.generalizedForces);
    if (results.size() < 2) return;
    // Compare cutoffs: one moment, every cutoff overlaid. The tutorial's
    // knee moment when the model has it, otherwise the first coordinate's.
    const Table& first = results[0].results.generalizedForces;
    if (first.getNumColumns() == 0) return;
    const std::string column = first.findColumnIndex("knee_angle_r_moment") >= 0
                                   ? std::string("knee_angle_r_moment")
                                   : first.getLabels()[0];
    p->clearCurves();
    for (const InverseDynamicsDialog::Result& r : results) {
      const QString cutoff = r.cutoff > 0 ? QString::number(r.cutoff) + " Hz" : tr("no filter");
      for (PlotCurve c : makeTableCurves(r.results.generalizedForces, kTimeColumn, {column})) {
        c.name += " (" + cutoff.toStdString() + ")";
        p->addCurve(c);
      }
    }
    showWindow(p);
  });
}

void MainWindow::connectDialogResults(ForwardDynamicsDialog* fd) {
  connect(fd, &ToolDialog::runFinished, this, [this, fd](ToolOutcome outcome) {
    const ForwardResults* r = fd->getResults();
    if (outcome != ToolOutcome::Succeeded || !r) return;
    std::string name = "forward";
    try {
      name = fd->getSettings().name;
    } catch (const std::exception&) {
      // The form changed since: the generic name.
    }
    addForwardResultsToPlotter(QString::fromStdString(name), r->statesDegrees, r->controls);
    playFromStart();  // the dialog loaded the result motion into the viewer
  });
}

void MainWindow::playFromStart() {
  if (!document_->hasMotion()) return;
  player_->goToStart();
  player_->play();
}

void MainWindow::addForwardResultsToPlotter(const QString& prefix, const Table& statesDegrees,
                                            const Table& controls) {
  PlotterWindow* p = ensurePlotter();
  p->addTable(prefix + "_states_degrees.mot", statesDegrees);
  p->addTable(prefix + "_controls.sto", controls);
}

void MainWindow::showAbout() {
  auto* box = new QMessageBox(QMessageBox::Information, tr("About Kinesim"),
                              tr("<b>Kinesim</b><p>Musculoskeletal modeling and simulation: "
                                 "OpenSim models, inverse kinematics, inverse dynamics and "
                                 "forward dynamics.</p><p>Built on Simbody, Qt %1 and "
                                 "OpenSceneGraph.</p>")
                                  .arg(QLatin1String(qVersion())),
                              QMessageBox::Ok, this);
  box->setObjectName("aboutBox");
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->setModal(false);
  box->show();
}

}  // namespace kinesim
