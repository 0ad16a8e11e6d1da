// The main window's menus and actions (File, Edit, View, Tools, Window,
// Help), created in one place so their names, shortcuts and order are easy to
// check. The window connects them; tests find them by objectName.
#pragma once

#include <QAction>
#include <QMainWindow>
#include <QMenu>

namespace kinesim {

struct MainActions {
  // File
  QAction* openModel = nullptr;
  QMenu* recentMenu = nullptr;  // "Open Recent": filled by the window
  QAction* clearRecent = nullptr;
  QAction* closeModel = nullptr;
  QAction* loadMotion = nullptr;
  QAction* loadMarkers = nullptr;
  QAction* saveModelAs = nullptr;
  QAction* quit = nullptr;
  // Edit
  QAction* resetPose = nullptr;
  QAction* excitationEditor = nullptr;  // opens the ExcitationEditor (always enabled)
  QAction* copyMessages = nullptr;
  QAction* clearMessages = nullptr;
  // View
  QAction* viewFront = nullptr;
  QAction* viewSide = nullptr;
  QAction* viewTop = nullptr;
  QAction* fitToModel = nullptr;
  QAction* showMarkers = nullptr;
  QAction* showMuscles = nullptr;
  QAction* showBodyFrames = nullptr;
  QAction* showFloor = nullptr;
  // Tools: enabled while a model is open.
  QAction* inverseKinematics = nullptr;
  QAction* inverseDynamics = nullptr;
  QAction* forwardDynamics = nullptr;
  QAction* plot = nullptr;
  // Window: the window adds its docks' and toolbars' toggle actions.
  QMenu* windowMenu = nullptr;
  // Help
  QAction* about = nullptr;
};

// Creates the actions (children of `window`, objectName "action" + their
// name, e.g. "actionOpenModel") and the menu bar.
MainActions createMainActions(QMainWindow& window);

}  // namespace kinesim
