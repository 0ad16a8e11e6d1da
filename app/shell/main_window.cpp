#include "app/shell/main_window.h"

#include <QCloseEvent>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileInfo>
#include <QMessageBox>
#include <QMimeData>
#include <QStatusBar>

#include "app/document/model_document.h"
#include "app/panels/coordinates_panel.h"
#include "app/panels/messages_panel.h"
#include "app/panels/motion_player.h"
#include "app/panels/motion_toolbar.h"
#include "app/panels/navigator_panel.h"
#include "app/shell/file_controller.h"
#include "app/shell/file_kinds.h"
#include "app/shell/settings.h"
#include "app/viewer/model_view.h"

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
                     actions_.saveModelAs, actions_.resetPose})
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
