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

class QDockWidget;
class QMessageBox;

namespace kinesim {

class AppSettings;
class CoordinatesPanel;
class FileController;
class MessagesPanel;
class ModelDocument;
class ModelView;
class MotionPlayer;
class MotionToolbar;
class NavigatorPanel;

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
};

}  // namespace kinesim
