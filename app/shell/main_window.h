// The main window: the 3D view in the middle; Navigator (left), Coordinates
// (right) and Messages (bottom) as docks; the motion toolbar at the bottom;
// the menus of actions.h. It owns the document, the settings and the
// player, wires them to the panels, and shows errors without blocking: in
// the status bar, the Messages window and a non-modal message box.
#pragma once

#include <QMainWindow>
#include <QString>
#include <memory>

#include "app/shell/actions.h"
#include "core/io/table.h"

class QDockWidget;
class QMessageBox;

namespace kinesim {

class AppSettings;
class CoordinatesPanel;
class ExcitationEditor;
class FileController;
class ForwardDynamicsDialog;
class InverseDynamicsDialog;
class InverseKinematicsDialog;
class MessagesPanel;
class ModelDocument;
class ModelView;
class MotionPlayer;
class MotionToolbar;
class NavigatorPanel;
class PlotterWindow;

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  // `settingsPath` as for AppSettings (empty: the user's settings).
  explicit MainWindow(const QString& settingsPath = QString(), QWidget* parent = nullptr);
  ~MainWindow() override;

  ModelDocument& getDocument() { return *document_; }
  AppSettings& getSettings() { return *settings_; }
  FileController& getFiles() { return *files_; }
  const MainActions& getActions() const { return actions_; }
  ModelView* getModelView() const { return view_; }
  NavigatorPanel* getNavigator() const { return navigator_; }
  CoordinatesPanel* getCoordinates() const { return coordinates_; }
  MessagesPanel* getMessages() const { return messages_; }
  MotionPlayer* getPlayer() const { return player_; }
  MotionToolbar* getMotionToolbar() const { return motionToolbar_; }

  // The last error shown to the user (empty if none), and its box.
  QString getLastError() const { return lastError_; }
  QMessageBox* getErrorBox() const { return errorBox_; }

  // The Tools-menu dialogs, made on first use (what the menu items open);
  // show() opens them. Null until then from the getters.
  InverseKinematicsDialog* openInverseKinematicsDialog();
  InverseDynamicsDialog* openInverseDynamicsDialog();
  ForwardDynamicsDialog* openForwardDynamicsDialog();
  InverseKinematicsDialog* getInverseKinematicsDialog() const { return ikDialog_; }
  InverseDynamicsDialog* getInverseDynamicsDialog() const { return idDialog_; }
  ForwardDynamicsDialog* getForwardDynamicsDialog() const { return fdDialog_; }

  // The plotter (Tools > Plot...) and the excitation editor (Edit >
  // Excitation Editor...), top-level windows made on first use. The tools'
  // results are added to the plotter as they arrive (the plotter is made for
  // them, hidden, if it is not open): IK's coordinates ("<motion file>") and
  // per-frame marker errors ("<motion file> marker errors"), each ID result
  // ("<output file>"; with Compare cutoffs the knee moment of every cutoff
  // is plotted overlaid and the plotter shown), FD's and the excitation
  // editor's states in degrees and controls. The editor's result motion is
  // loaded into the viewer.
  PlotterWindow* openPlotter();
  ExcitationEditor* openExcitationEditor();
  PlotterWindow* getPlotter() const { return plotter_; }
  ExcitationEditor* getExcitationEditor() const { return excitationEditor_; }

  // Writes the layout and options to the settings (also done on close).
  void saveSettings();

 protected:
  void closeEvent(QCloseEvent* event) override;
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;

 private:
  QDockWidget* addDock(QWidget* panel, const QString& title, const char* name,
                       Qt::DockWidgetArea area);
  void connectActions();
  void restoreSettings();
  void showError(const QString& title, const QString& message);
  void rebuildRecentMenu();
  void updateForModel();
  void showAbout();
  // The plotter, made (hidden) if there is none yet.
  PlotterWindow* ensurePlotter();
  // Plays the document's motion from its start (a forward result).
  void playFromStart();
  void connectDialogResults(InverseKinematicsDialog* ik);
  void connectDialogResults(InverseDynamicsDialog* id);
  void connectDialogResults(ForwardDynamicsDialog* fd);
  void addForwardResultsToPlotter(const QString& prefix, const Table& statesDegrees,
                                  const Table& controls);

  // Declared first: the view, the panels and the player refer to it, and
  // the destructor deletes them before members are destroyed.
  std::unique_ptr<ModelDocument> document_;
  std::unique_ptr<AppSettings> settings_;
  FileController* files_ = nullptr;
  MainActions actions_;
  ModelView* view_ = nullptr;
  NavigatorPanel* navigator_ = nullptr;
  CoordinatesPanel* coordinates_ = nullptr;
  MessagesPanel* messages_ = nullptr;
  MotionPlayer* player_ = nullptr;
  MotionToolbar* motionToolbar_ = nullptr;
  QMessageBox* errorBox_ = nullptr;
  QString lastError_;
  InverseKinematicsDialog* ikDialog_ = nullptr;
  InverseDynamicsDialog* idDialog_ = nullptr;
  ForwardDynamicsDialog* fdDialog_ = nullptr;
  PlotterWindow* plotter_ = nullptr;
  ExcitationEditor* excitationEditor_ = nullptr;
};

}  // namespace kinesim
