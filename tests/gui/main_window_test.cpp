// The main window's menus, actions, docks and toolbar exist, in OpenSim's
// layout, and follow whether a model is open.
#include <QDockWidget>
#include <QMenuBar>

#include "app/document/model_document.h"
#include "app/panels/motion_toolbar.h"
#include "app/viewer/model_view.h"
#include "gui/gui_test_support.h"

namespace kinesim::test {
namespace {

class MainWindowTest : public GuiTest {};

QStringList getMenuTitles(const QMainWindow& w) {
  QStringList titles;
  for (QAction* a : w.menuBar()->actions()) titles << a->text().remove('&');
  return titles;
}

QStringList getItemTexts(const QMenu* menu) {
  QStringList texts;
  for (QAction* a : menu->actions())
    if (!a->isSeparator()) texts << a->text().remove('&');
  return texts;
}

TEST_F(MainWindowTest, HasTheMenusInOrder) {
  auto w = makeWindow("main_window_menus");
  EXPECT_EQ(getMenuTitles(*w), QStringList({"File", "Edit", "View", "Tools", "Window", "Help"}));
}

TEST_F(MainWindowTest, FileMenuHasItsItemsAndShortcuts) {
  auto w = makeWindow("main_window_file");
  const QMenu* file = w->findChild<QMenu*>("menuFile");
  ASSERT_NE(file, nullptr);
  const QStringList items = getItemTexts(file);
  for (const char* item : {"Open Model...", "Open Recent", "Close Model", "Load Motion...",
                           "Save Model As...", "Quit"})
    EXPECT_TRUE(items.contains(item)) << item;
  const MainActions& a = w->getActions();
  EXPECT_EQ(a.openModel->shortcut(), QKeySequence(QKeySequence::Open));
  EXPECT_EQ(a.closeModel->shortcut(), QKeySequence(QKeySequence::Close));
  EXPECT_EQ(a.saveModelAs->shortcut(), QKeySequence(QKeySequence::SaveAs));
  EXPECT_EQ(a.quit->shortcut(), QKeySequence(QKeySequence::Quit));
  EXPECT_FALSE(a.loadMotion->shortcut().isEmpty());
  EXPECT_EQ(w->findChild<QAction*>("actionOpenModel"), a.openModel);
}

TEST_F(MainWindowTest, ViewMenuHasCameraPresetsAndToggles) {
  auto w = makeWindow("main_window_view");
  const QStringList items = getItemTexts(w->findChild<QMenu*>("menuView"));
  for (const char* item : {"Front", "Side", "Top", "Fit to Model", "Show Markers", "Show Muscles",
                           "Show Body Frames", "Show Floor"})
    EXPECT_TRUE(items.contains(item)) << item;
  const MainActions& a = w->getActions();
  for (QAction* t : {a.showMarkers, a.showMuscles, a.showBodyFrames, a.showFloor})
    EXPECT_TRUE(t->isCheckable()) << t->text().toStdString();
  EXPECT_FALSE(a.viewFront->shortcut().isEmpty());
  // Triggering them with the placeholder view must be harmless.
  for (QAction* t : {a.viewFront, a.viewSide, a.viewTop, a.fitToModel, a.showMarkers}) t->trigger();
}

TEST_F(MainWindowTest, ToolsMenuItemsExistAndAreDisabled) {
  auto w = makeWindow("main_window_tools");
  const QMenu* tools = w->findChild<QMenu*>("menuTools");
  ASSERT_NE(tools, nullptr);
  EXPECT_EQ(getItemTexts(tools), QStringList({"Inverse Kinematics...", "Inverse Dynamics...",
                                              "Forward Dynamics...", "Plot..."}));
  for (QAction* a : tools->actions())
    if (!a->isSeparator()) {
      EXPECT_FALSE(a->isEnabled()) << a->text().toStdString();
    }
}

TEST_F(MainWindowTest, WindowMenuTogglesTheDocksAndTheMotionToolbar) {
  auto w = makeWindow("main_window_window_menu");
  const QStringList items = getItemTexts(w->getActions().windowMenu);
  for (const char* item : {"Navigator", "Coordinates", "Messages", "Motion"})
    EXPECT_TRUE(items.contains(item)) << item;
  auto* messages = w->findChild<QDockWidget*>("messagesDock");
  ASSERT_NE(messages, nullptr);
  EXPECT_TRUE(messages->isVisible());
  messages->toggleViewAction()->trigger();
  EXPECT_FALSE(messages->isVisible());
}

TEST_F(MainWindowTest, HelpMenuShowsAboutWithoutBlocking) {
  auto w = makeWindow("main_window_help");
  EXPECT_EQ(getItemTexts(w->findChild<QMenu*>("menuHelp")), QStringList({"About Kinesim"}));
  w->getActions().about->trigger();  // returns at once: the box is not modal
  auto* box = w->findChild<QWidget*>("aboutBox");
  ASSERT_NE(box, nullptr);
  EXPECT_TRUE(box->isVisible());
  box->close();
}

TEST_F(MainWindowTest, IsLaidOutAroundTheModelView) {
  auto w = makeWindow("main_window_layout");
  EXPECT_EQ(w->centralWidget(), w->getModelView());
  EXPECT_EQ(w->dockWidgetArea(w->findChild<QDockWidget*>("navigatorDock")), Qt::LeftDockWidgetArea);
  EXPECT_EQ(w->dockWidgetArea(w->findChild<QDockWidget*>("coordinatesDock")),
            Qt::RightDockWidgetArea);
  EXPECT_EQ(w->dockWidgetArea(w->findChild<QDockWidget*>("messagesDock")),
            Qt::BottomDockWidgetArea);
  EXPECT_EQ(w->toolBarArea(w->getMotionToolbar()), Qt::BottomToolBarArea);
}

TEST_F(MainWindowTest, ModelActionsFollowWhetherAModelIsOpen) {
  auto w = makeWindow("main_window_enabled");
  const MainActions& a = w->getActions();
  for (QAction* x : {a.closeModel, a.loadMotion, a.saveModelAs, a.resetPose})
    EXPECT_FALSE(x->isEnabled()) << x->text().toStdString();
  EXPECT_TRUE(a.openModel->isEnabled());
  ASSERT_TRUE(w->getFiles().openModel(getLeg39ModelPath()));
  for (QAction* x : {a.closeModel, a.loadMotion, a.saveModelAs, a.resetPose})
    EXPECT_TRUE(x->isEnabled()) << x->text().toStdString();
  EXPECT_TRUE(w->windowTitle().contains("leg39"));
  a.closeModel->trigger();
  EXPECT_FALSE(w->getDocument().hasModel());
  EXPECT_FALSE(a.closeModel->isEnabled());
}

TEST_F(MainWindowTest, ResetPoseReturnsToTheDefaultPose) {
  auto w = makeWindow("main_window_reset_pose");
  ASSERT_TRUE(w->getFiles().openModel(getLeg39ModelPath()));
  ModelDocument& doc = w->getDocument();
  const int knee = doc.getModel().getDescription().findCoordinate("knee_angle_r");
  const double original = doc.getCoordinateValue(knee);
  ASSERT_TRUE(doc.setCoordinateValue(knee, -1.0));
  w->getActions().resetPose->trigger();
  EXPECT_DOUBLE_EQ(doc.getCoordinateValue(knee), original);
}

}  // namespace
}  // namespace kinesim::test
