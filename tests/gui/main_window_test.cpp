// The main window's menus, actions, docks and toolbar exist, in OpenSim's
// layout, and follow whether a model is open; Tools > Plot... and Edit >
// Excitation Editor... open their windows, and the tools' results reach the
// plotter (and the editor's the viewer) with the tools' own numbers.
#include <QCheckBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFileInfo>
#include <QLabel>
#include <QLineEdit>
#include <QMenuBar>
#include <QTableWidget>
#include <QtCharts/QLineSeries>

#include "app/dialogs/fd_dialog.h"
#include "app/dialogs/id_dialog.h"
#include "app/dialogs/ik_dialog.h"
#include "app/document/model_document.h"
#include "app/excitation/excitation_editor.h"
#include "app/panels/motion_player.h"
#include "app/panels/motion_toolbar.h"
#include "app/plotter/plotter_window.h"
#include "app/viewer/model_view.h"
#include "gui/tool_dialog_support.h"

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

TEST_F(MainWindowTest, ToolsMenuItemsNeedAModel) {
  auto w = makeWindow("main_window_tools");
  const QMenu* tools = w->findChild<QMenu*>("menuTools");
  ASSERT_NE(tools, nullptr);
  EXPECT_EQ(getItemTexts(tools), QStringList({"Inverse Kinematics...", "Inverse Dynamics...",
                                              "Forward Dynamics...", "Plot..."}));
  const MainActions& a = w->getActions();
  for (QAction* x : {a.inverseKinematics, a.inverseDynamics, a.forwardDynamics})
    EXPECT_FALSE(x->isEnabled()) << x->text().toStdString();
  ASSERT_TRUE(w->getFiles().openModel(getLeg39ModelPath()));
  for (QAction* x : {a.inverseKinematics, a.inverseDynamics, a.forwardDynamics})
    EXPECT_TRUE(x->isEnabled()) << x->text().toStdString();
  w->getDocument().closeModel();
  EXPECT_FALSE(a.inverseKinematics->isEnabled());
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

TEST_F(MainWindowTest, PlotAndExcitationEditorOpenFromTheirMenus) {
  auto w = makeWindow("main_window_plot_menus");
  const MainActions& a = w->getActions();
  EXPECT_FALSE(a.plot->isEnabled());  // muscle sweeps and results need a model
  EXPECT_EQ(getItemTexts(w->findChild<QMenu*>("menuEdit")),
            QStringList({"Reset Pose to Default", "Excitation Editor...", "Copy Messages",
                         "Clear Messages"}));
  EXPECT_EQ(w->getPlotter(), nullptr);
  ASSERT_TRUE(w->getFiles().openModel(getLeg39ModelPath()));
  ASSERT_TRUE(a.plot->isEnabled());
  a.plot->trigger();
  ASSERT_NE(w->getPlotter(), nullptr);
  EXPECT_TRUE(w->getPlotter()->isVisible());
  // The plotter sweeps the open model's muscles.
  MuscleSweepSettings sweep;
  const ModelDescription& md = w->getDocument().getModel().getDescription();
  sweep.coordinate = md.findCoordinate("knee_angle_r");
  sweep.muscles = {md.findMuscle("bifemsh_r")};
  sweep.quantities = {MuscleQuantity::MomentArm};
  QString error;
  EXPECT_EQ(w->getPlotter()->plotMuscleSweep(sweep, &error), 1) << error.toStdString();
  a.plot->trigger();  // the same window again
  EXPECT_EQ(w->getPlotter()->getNumCurves(), 1);

  ASSERT_TRUE(a.excitationEditor->isEnabled());
  a.excitationEditor->trigger();
  ASSERT_NE(w->getExcitationEditor(), nullptr);
  EXPECT_TRUE(w->getExcitationEditor()->isVisible());
  w->getDocument().closeModel();
  EXPECT_FALSE(a.plot->isEnabled());
  EXPECT_TRUE(a.excitationEditor->isEnabled());  // it works on setup files
}

// Every value compared exactly: the plotter must hold the tools' numbers,
// not a copy rounded through a file or resampled.
void expectSameTable(const Table& plotted, const Table& tool, const char* what) {
  ASSERT_EQ(plotted.getLabels(), tool.getLabels()) << what;
  ASSERT_EQ(plotted.getNumRows(), tool.getNumRows()) << what;
  ASSERT_GT(tool.getNumRows(), 0) << what;
  for (int r = 0; r < tool.getNumRows(); ++r) {
    ASSERT_EQ(plotted.getTime(r), tool.getTime(r)) << what << " row " << r;
    for (int c = 0; c < tool.getNumColumns(); ++c)
      ASSERT_EQ(plotted.getValue(r, c), tool.getValue(r, c))
          << what << " row " << r << " col " << c;
  }
}

TEST_F(MainWindowTest, ToolResultsReachThePlotterWithTheToolsNumbers) {
  auto w = makeWindow("main_window_results_plotter");
  const std::string dir = makeOutputDir("gui/main_window_results_plotter");
  ASSERT_TRUE(w->getFiles().openModel(getLeg39ModelPath()));

  // IK (the short trial): coordinates and per-frame marker errors.
  w->getActions().inverseKinematics->trigger();
  InverseKinematicsDialog* ik = w->getInverseKinematicsDialog();
  ASSERT_TRUE(ik->loadSettingsFrom(
      QString::fromStdString(getSourcePath("data/leg39/leg39_swing_short_IK_Setup.xml"))));
  ik->getOutputFileEdit()->setText(QString::fromStdString(dir + "/short_ik.mot"));
  ASSERT_TRUE(clickRunAndWait(*ik));
  ASSERT_EQ(ik->getLastOutcome(), ToolOutcome::Succeeded) << ik->getLastError().toStdString();
  PlotterWindow* plotter = w->getPlotter();
  ASSERT_NE(plotter, nullptr);  // made for the results, hidden
  EXPECT_FALSE(plotter->isVisible());
  const Table* coords = plotter->findTable("short_ik.mot");
  ASSERT_NE(coords, nullptr) << plotter->getTableNames().join(", ").toStdString();
  expectSameTable(*coords, ik->getResults()->coordinates, "IK coordinates");
  const Table* errors = plotter->findTable("short_ik.mot marker errors");
  ASSERT_NE(errors, nullptr);
  const std::vector<IKFrame>& frames = ik->getResults()->solution.frames;
  ASSERT_EQ(errors->getNumRows(), static_cast<int>(frames.size()));
  const int rmsColumn = errors->findColumnIndex("marker_error_RMS");
  const int maxColumn = errors->findColumnIndex("marker_error_max");
  for (int r = 0; r < errors->getNumRows(); ++r) {
    EXPECT_EQ(errors->getTime(r), frames[r].time);
    EXPECT_EQ(errors->getValue(r, rmsColumn), frames[r].rmsError);
    EXPECT_EQ(errors->getValue(r, maxColumn), frames[r].maxError);
  }
  // A live re-solve replaces them.
  ik->getLiveUpdateBox()->setChecked(true);
  const double rmsBefore = errors->getValue(0, rmsColumn);
  ik->getTaskTable()
      ->item(ik->findTaskRow("R.Heel"), InverseKinematicsDialog::WeightColumn)
      ->setText("50");
  errors = plotter->findTable("short_ik.mot marker errors");
  ASSERT_NE(errors, nullptr);
  EXPECT_NE(errors->getValue(0, rmsColumn), rmsBefore);
  EXPECT_EQ(errors->getValue(0, rmsColumn), ik->getResults()->solution.frames[0].rmsError);
  // The motion too, in the same table (the viewer's motion keeps the run's
  // name): no second table for the re-solved motion.
  coords = plotter->findTable("short_ik.mot");
  ASSERT_NE(coords, nullptr);
  expectSameTable(*coords, ik->getResults()->coordinates, "IK coordinates after the edit");
  EXPECT_EQ(plotter->getTableNames(), QStringList({"short_ik.mot", "short_ik.mot marker errors"}));
  ik->getLiveUpdateBox()->setChecked(false);

  // ID with Compare cutoffs on the IK motion: every result, and the knee
  // moments overlaid, one curve per cutoff.
  w->getActions().inverseDynamics->trigger();
  InverseDynamicsDialog* id = w->getInverseDynamicsDialog();
  // The live motion has no file: the one Run wrote.
  id->getMotionFileEdit()->setText(QString::fromStdString(dir + "/short_ik.mot"));
  id->getOutputFolderEdit()->setText(QString::fromStdString(dir));
  id->getOutputFileEdit()->setText("id.sto");
  id->getCompareBox()->setChecked(true);
  id->getCompareCutoffsEdit()->setText("6, 12, none");
  ASSERT_TRUE(clickRunAndWait(*id)) << id->getStatusLabel()->text().toStdString();
  ASSERT_EQ(id->getLastOutcome(), ToolOutcome::Succeeded) << id->getLastError().toStdString();
  ASSERT_EQ(id->getResults().size(), 3u);
  EXPECT_TRUE(plotter->isVisible());
  ASSERT_EQ(plotter->getNumCurves(), 3);
  const char* const names[] = {"knee_angle_r_moment (6 Hz)", "knee_angle_r_moment (12 Hz)",
                               "knee_angle_r_moment (no filter)"};
  for (int i = 0; i < 3; ++i) {
    const InverseDynamicsDialog::Result& r = id->getResults()[i];
    const Table* t = plotter->findTable(QFileInfo(r.outputPath).fileName());
    ASSERT_NE(t, nullptr) << r.outputPath.toStdString();
    expectSameTable(*t, r.results.generalizedForces, names[i]);
    const PlotCurve& c = plotter->getCurves()[i];
    EXPECT_EQ(c.name, names[i]);
    const Table& f = r.results.generalizedForces;
    const int knee = f.findColumnIndex("knee_angle_r_moment");
    ASSERT_EQ(c.y.size(), static_cast<size_t>(f.getNumRows()));
    ASSERT_EQ(plotter->getSeries(i)->count(), f.getNumRows());
    for (int row = 0; row < f.getNumRows(); ++row) {
      EXPECT_EQ(c.x[row], f.getTime(row));
      EXPECT_EQ(c.y[row], f.getValue(row, knee));
      EXPECT_EQ(plotter->getSeries(i)->at(row).y(), f.getValue(row, knee));
    }
  }
  // The cutoffs differ, so the curves do.
  EXPECT_NE(plotter->getCurves()[0].y, plotter->getCurves()[2].y);

  // FD (0.1 s of the locked-pelvis swing): its states in degrees and controls.
  ASSERT_TRUE(w->getFiles().openModel(
      QString::fromStdString(getSourcePath("data/leg39/leg39_locked_pelvis.osim"))));
  w->getActions().forwardDynamics->trigger();
  ForwardDynamicsDialog* fd = w->getForwardDynamicsDialog();
  ASSERT_TRUE(fd->loadSettingsFrom(
      QString::fromStdString(getSourcePath("data/leg39/leg39_swing_FD_Setup.xml"))));
  fd->getOutputFolderEdit()->setText(QString::fromStdString(dir));
  fd->getFinalTimeBox()->setValue(0.1);
  ASSERT_TRUE(clickRunAndWait(*fd, 300000));
  ASSERT_EQ(fd->getLastOutcome(), ToolOutcome::Succeeded) << fd->getLastError().toStdString();
  const Table* states = plotter->findTable("leg39_swing_FD_states_degrees.mot");
  const Table* controls = plotter->findTable("leg39_swing_FD_controls.sto");
  ASSERT_NE(states, nullptr) << plotter->getTableNames().join(", ").toStdString();
  ASSERT_NE(controls, nullptr);
  expectSameTable(*states, fd->getResults()->statesDegrees, "FD states");
  expectSameTable(*controls, fd->getResults()->controls, "FD controls");
}

TEST_F(MainWindowTest, ExcitationEditorStartsFromTheForwardDynamicsDialog) {
  auto w = makeWindow("main_window_excitation_from_fd");
  ASSERT_TRUE(w->getFiles().openModel(
      QString::fromStdString(getSourcePath("data/leg39/leg39_locked_pelvis.osim"))));
  w->getActions().forwardDynamics->trigger();
  ASSERT_TRUE(w->getForwardDynamicsDialog()->loadSettingsFrom(
      QString::fromStdString(getSourcePath("data/leg39/leg39_swing_FD_Setup.xml"))));
  w->getActions().excitationEditor->trigger();
  ExcitationEditor* editor = w->getExcitationEditor();
  ASSERT_TRUE(editor->hasForwardSettings());
  EXPECT_EQ(editor->getForwardSettings().finalTime,
            w->getForwardDynamicsDialog()->getSettings().finalTime);
  EXPECT_EQ(editor->getControlSet().controls.size(), 9u);  // the setup's zero controls
  EXPECT_TRUE(editor->getFilePath().endsWith("leg39_swing_FD_controls_zero.xml"))
      << editor->getFilePath().toStdString();
}

TEST_F(MainWindowTest, ExcitationEditorResultPlaysInTheViewer) {
  auto w = makeWindow("main_window_excitation_editor");
  ASSERT_TRUE(w->getFiles().openModel(
      QString::fromStdString(getSourcePath("data/leg39/leg39_locked_pelvis.osim"))));
  w->getActions().excitationEditor->trigger();
  ExcitationEditor* editor = w->getExcitationEditor();
  ASSERT_NE(editor, nullptr);
  QString error;
  ASSERT_TRUE(editor->loadForwardSetup(
      QString::fromStdString(getSourcePath("data/leg39/leg39_swing_FD_Setup.xml")), &error))
      << error.toStdString();
  ForwardSettings s = editor->getForwardSettings();
  s.finalTime = 0.1;  // enough to see it arrive
  s.resultsDirectory = makeOutputDir("gui/main_window_excitation_editor");
  editor->setForwardSettings(s);
  EXPECT_FALSE(w->getDocument().hasMotion());
  int playbackStarts = 0;  // a short motion may have ended when the test looks
  QObject::connect(w->getPlayer(), &MotionPlayer::playingChanged,
                   [&](bool playing) { playbackStarts += playing; });
  ASSERT_TRUE(editor->simulate());
  ASSERT_TRUE(waitFor([&] { return !editor->isSimulating(); }, 300000));
  ASSERT_TRUE(editor->hasResults()) << editor->getStatusText().toStdString();
  ASSERT_TRUE(w->getDocument().hasMotion());
  EXPECT_TRUE(w->getDocument().getMotionName().startsWith("Excitation editor"));
  // Simulate plays the result: the time moves on from the start.
  EXPECT_EQ(playbackStarts, 1);
  EXPECT_TRUE(
      waitFor([&] { return w->getDocument().getTime() > w->getDocument().getStartTime(); }));
  const Table& result = editor->getLastResults().statesDegrees;
  const Table* motion = w->getDocument().getMotion();
  ASSERT_EQ(motion->getNumRows(), result.getNumRows());
  EXPECT_EQ(motion->getTime(motion->getNumRows() - 1), result.getTime(result.getNumRows() - 1));
  ASSERT_NE(w->getPlotter(), nullptr);
  const Table* plotted = w->getPlotter()->findTable("excitation_editor_states_degrees.mot");
  ASSERT_NE(plotted, nullptr);
  expectSameTable(*plotted, result, "editor states");
}

}  // namespace
}  // namespace kinesim::test
