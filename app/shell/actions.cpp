#include "app/shell/actions.h"

#include <QMenuBar>

namespace kinesim {

namespace {

QAction* addAction(QMenu* menu, const QString& text, const char* name,
                   const QKeySequence& shortcut = QKeySequence()) {
  QAction* a = menu->addAction(text);
  a->setObjectName(QStringLiteral("action") + QLatin1String(name));
  if (!shortcut.isEmpty()) a->setShortcut(shortcut);
  return a;
}

QAction* addToggle(QMenu* menu, const QString& text, const char* name) {
  QAction* a = addAction(menu, text, name);
  a->setCheckable(true);
  a->setChecked(true);
  return a;
}

void createFileMenu(QMenuBar* bar, MainActions& a) {
  QMenu* m = bar->addMenu(QObject::tr("&File"));
  m->setObjectName("menuFile");
  a.openModel = addAction(m, QObject::tr("&Open Model..."), "OpenModel", QKeySequence::Open);
  a.recentMenu = m->addMenu(QObject::tr("Open &Recent"));
  a.recentMenu->setObjectName("menuRecent");
  a.clearRecent = new QAction(QObject::tr("&Clear Recent Files"), m);
  a.clearRecent->setObjectName("actionClearRecent");
  a.closeModel = addAction(m, QObject::tr("&Close Model"), "CloseModel", QKeySequence::Close);
  m->addSeparator();
  a.loadMotion = addAction(m, QObject::tr("Load &Motion..."), "LoadMotion",
                           QKeySequence(Qt::CTRL | Qt::Key_M));
  a.loadMarkers = addAction(m, QObject::tr("Load &Experimental Markers..."), "LoadMarkers",
                            QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_M));
  m->addSeparator();
  a.saveModelAs =
      addAction(m, QObject::tr("Save Model &As..."), "SaveModelAs", QKeySequence::SaveAs);
  m->addSeparator();
  a.quit = addAction(m, QObject::tr("&Quit"), "Quit", QKeySequence::Quit);
  a.quit->setMenuRole(QAction::QuitRole);
}

void createEditMenu(QMenuBar* bar, MainActions& a) {
  QMenu* m = bar->addMenu(QObject::tr("&Edit"));
  m->setObjectName("menuEdit");
  a.resetPose = addAction(m, QObject::tr("&Reset Pose to Default"), "ResetPose",
                          QKeySequence(Qt::CTRL | Qt::Key_R));
  m->addSeparator();
  // Where OpenSim's GUI has it; it works on a forward setup and a ControlSet
  // file, so it needs no open model.
  a.excitationEditor = addAction(m, QObject::tr("E&xcitation Editor..."), "ExcitationEditor");
  m->addSeparator();
  a.copyMessages = addAction(m, QObject::tr("&Copy Messages"), "CopyMessages");
  a.clearMessages = addAction(m, QObject::tr("C&lear Messages"), "ClearMessages");
}

void createViewMenu(QMenuBar* bar, MainActions& a) {
  QMenu* m = bar->addMenu(QObject::tr("&View"));
  m->setObjectName("menuView");
  a.viewFront =
      addAction(m, QObject::tr("&Front"), "ViewFront", QKeySequence(Qt::CTRL | Qt::Key_1));
  a.viewSide = addAction(m, QObject::tr("&Side"), "ViewSide", QKeySequence(Qt::CTRL | Qt::Key_2));
  a.viewTop = addAction(m, QObject::tr("&Top"), "ViewTop", QKeySequence(Qt::CTRL | Qt::Key_3));
  a.fitToModel =
      addAction(m, QObject::tr("Fit to &Model"), "FitToModel", QKeySequence(Qt::CTRL | Qt::Key_0));
  m->addSeparator();
  a.showMarkers = addToggle(m, QObject::tr("Show M&arkers"), "ShowMarkers");
  a.showMuscles = addToggle(m, QObject::tr("Show M&uscles"), "ShowMuscles");
  a.showBodyFrames = addToggle(m, QObject::tr("Show &Body Frames"), "ShowBodyFrames");
  a.showBodyFrames->setChecked(false);
  a.showFloor = addToggle(m, QObject::tr("Show F&loor"), "ShowFloor");
}

void createToolsMenu(QMenuBar* bar, MainActions& a) {
  QMenu* m = bar->addMenu(QObject::tr("&Tools"));
  m->setObjectName("menuTools");
  a.inverseKinematics = addAction(m, QObject::tr("Inverse &Kinematics..."), "InverseKinematics");
  a.inverseDynamics = addAction(m, QObject::tr("Inverse &Dynamics..."), "InverseDynamics");
  a.forwardDynamics = addAction(m, QObject::tr("&Forward Dynamics..."), "ForwardDynamics");
  m->addSeparator();
  a.plot = addAction(m, QObject::tr("&Plot..."), "Plot");
  // The tools and the plotter (muscle quantities, the tools' results) need a
  // model: the window enables them when one is open.
  for (QAction* t : {a.inverseKinematics, a.inverseDynamics, a.forwardDynamics, a.plot})
    t->setEnabled(false);
}

}  // namespace

MainActions createMainActions(QMainWindow& window) {
  MainActions a;
  QMenuBar* bar = window.menuBar();
  createFileMenu(bar, a);
  createEditMenu(bar, a);
  createViewMenu(bar, a);
  createToolsMenu(bar, a);
  a.windowMenu = bar->addMenu(QObject::tr("&Window"));
  a.windowMenu->setObjectName("menuWindow");
  QMenu* help = bar->addMenu(QObject::tr("&Help"));
  help->setObjectName("menuHelp");
  a.about = addAction(help, QObject::tr("&About Kinesim"), "About");
  a.about->setMenuRole(QAction::AboutRole);
  return a;
}

}  // namespace kinesim
