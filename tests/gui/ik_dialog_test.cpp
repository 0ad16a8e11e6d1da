// Tools > Inverse Kinematics...: the form follows the model and the setup
// file, Run solves on a worker thread and loads the motion, settings
// round-trip through Save and Load, bad input is reported, and "Update while
// editing" re-solves at each edit with the same answer as a fresh run.
#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QLabel>
#include <QLineEdit>
#include <QLineSeries>
#include <QProgressBar>
#include <QPushButton>
#include <QTableWidget>
#include <filesystem>

#include "app/dialogs/ik_dialog.h"
#include "app/document/model_document.h"
#include "app/plotter/plotter_window.h"
#include "core/io/storage.h"
#include "gui/tool_dialog_support.h"

namespace kinesim::test {
namespace {

class IKDialogTest : public GuiTest {
 protected:
  void SetUp() override {
    const std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    window_ = makeWindow("ik_dialog_" + name);
    outputDir_ = makeOutputDir("gui/ik_dialog_out_" + name);
    ASSERT_TRUE(window_->getFiles().openModel(getLeg39ModelPath()));
    window_->getActions().inverseKinematics->trigger();
    dialog_ = window_->getInverseKinematicsDialog();
    ASSERT_NE(dialog_, nullptr);
  }
  void loadTutorialSetup() {
    ASSERT_TRUE(dialog_->loadSettingsFrom(
        QString::fromStdString(getSourcePath("data/leg39/leg39_swing_IK_Setup.xml"))))
        << dialog_->getLastError().toStdString();
    dialog_->getOutputFileEdit()->setText(QString::fromStdString(outputDir_ + "/ik.mot"));
  }
  void setWeight(const char* task, double weight) {
    const int row = dialog_->findTaskRow(task);
    ASSERT_GE(row, 0) << task;
    dialog_->getTaskTable()
        ->item(row, InverseKinematicsDialog::WeightColumn)
        ->setText(QString::number(weight));
  }

  std::unique_ptr<MainWindow> window_;
  InverseKinematicsDialog* dialog_ = nullptr;
  std::string outputDir_;
};

TEST_F(IKDialogTest, OpensFromTheToolsMenuWithTheModelsNameAndMarkerCount) {
  EXPECT_TRUE(dialog_->isVisible());
  EXPECT_FALSE(dialog_->isModal());
  EXPECT_EQ(dialog_->getModelLabel()->text(), "Model: leg39 (12 markers)");
  // Without a setup, a marker task per model marker.
  EXPECT_EQ(dialog_->getTaskTable()->rowCount(), 12);
  window_->getActions().inverseKinematics->trigger();  // the same dialog again
  EXPECT_EQ(window_->getInverseKinematicsDialog(), dialog_);
}

// The buttons a person uses: Load Settings... and a Browse... button ask for
// a file (answered in place of the file dialog) and fill the form from it;
// Save Settings... writes the setup where the answer says; Cancel keeps all.
TEST_F(IKDialogTest, LoadSaveAndBrowseButtonsAskForTheirFiles) {
  const QString setup =
      QString::fromStdString(getSourcePath("data/leg39/leg39_swing_IK_Setup.xml"));
  files_.choose(setup);
  dialog_->findChild<QPushButton*>("loadSettings")->click();
  ASSERT_EQ(files_.getAsked().size(), 1u);
  EXPECT_EQ(files_.getAsked()[0].kind, FileQuestion::OpenFile);
  EXPECT_EQ(files_.getAsked()[0].title, "Load Settings");
  EXPECT_TRUE(dialog_->getMarkerFileEdit()->text().endsWith("data/leg39/leg39_swing.trc"));
  const InverseKinematicsSettings file = readInverseKinematicsSettings(setup.toStdString());
  EXPECT_EQ(dialog_->getSettings().tasks, file.tasks);

  const std::string saved = outputDir_ + "/saved_IK_Setup.xml";
  files_.choose(QString::fromStdString(saved));
  dialog_->findChild<QPushButton*>("saveSettings")->click();
  ASSERT_EQ(files_.getAsked().size(), 2u);
  EXPECT_EQ(files_.getAsked()[1].kind, FileQuestion::SaveFile);
  EXPECT_EQ(readInverseKinematicsSettings(saved).tasks, file.tasks);

  // Browse... for the marker file opens at the current file's folder.
  const std::string trc = outputDir_ + "/copy.trc";
  std::filesystem::copy_file(getSourcePath("data/leg39/leg39_swing.trc"), trc);
  files_.choose(QString::fromStdString(trc));
  dialog_->findChild<QPushButton*>("markerFileBrowse")->click();
  ASSERT_EQ(files_.getAsked().size(), 3u);
  EXPECT_TRUE(files_.getAsked()[2].start.endsWith("data/leg39"))
      << files_.getAsked()[2].start.toStdString();
  EXPECT_EQ(dialog_->getMarkerFileEdit()->text().toStdString(), trc);

  files_.cancel();
  dialog_->findChild<QPushButton*>("markerFileBrowse")->click();
  EXPECT_EQ(dialog_->getMarkerFileEdit()->text().toStdString(), trc);
  EXPECT_TRUE(files_.allAnswered());
}

TEST_F(IKDialogTest, LoadingTheSetupFillsTheTrialTasksAndTimeRangeFromTheFile) {
  loadTutorialSetup();
  EXPECT_TRUE(dialog_->getMarkerFileEdit()->text().endsWith("data/leg39/leg39_swing.trc"));
  const MarkerData markers = readTrc(getSourcePath("data/leg39/leg39_swing.trc"));
  // The setup has an empty <time_range/>: the range is the file's.
  EXPECT_NEAR(dialog_->getStartTimeBox()->value(), markers.times.front(), 1e-6);
  EXPECT_NEAR(dialog_->getEndTimeBox()->value(), markers.times.back(), 1e-6);
  const InverseKinematicsSettings file =
      readInverseKinematicsSettings(getSourcePath("data/leg39/leg39_swing_IK_Setup.xml"));
  ASSERT_EQ(dialog_->getTaskTable()->rowCount(), static_cast<int>(file.tasks.size()));
  const InverseKinematicsSettings shown = dialog_->getSettings();
  EXPECT_EQ(shown.tasks, file.tasks);
  EXPECT_EQ(shown.constraintWeight, file.constraintWeight);
  const int heel = dialog_->findTaskRow("R.Heel");
  ASSERT_GE(heel, 0);
  EXPECT_EQ(dialog_->getTaskTable()->item(heel, InverseKinematicsDialog::WeightColumn)->text(),
            "0.01");
}

TEST_F(IKDialogTest, RunSolvesOnAWorkerAndLoadsTheMotion) {
  loadTutorialSetup();
  ASSERT_TRUE(clickRunAndWait(*dialog_)) << dialog_->getLastError().toStdString();
  ASSERT_EQ(dialog_->getLastOutcome(), ToolOutcome::Succeeded)
      << dialog_->getLastError().toStdString();
  EXPECT_EQ(dialog_->getProgressBar()->value(), dialog_->getProgressBar()->maximum());
  ASSERT_NE(dialog_->getResults(), nullptr);
  const Table& motion = dialog_->getResults()->coordinates;
  EXPECT_EQ(motion.getNumRows(),
            readTrc(getSourcePath("data/leg39/leg39_swing.trc")).getNumFrames());
  // The viewer plays it, and the file was written.
  ModelDocument& doc = window_->getDocument();
  ASSERT_TRUE(doc.hasMotion());
  EXPECT_EQ(doc.getMotion()->getNumRows(), motion.getNumRows());
  const Table written = readStorage(outputDir_ + "/ik.mot");
  EXPECT_EQ(written.getNumRows(), motion.getNumRows());
  // The per-frame lines and the summary are in Messages.
  const MessagesPanel& messages = *window_->getMessages();
  EXPECT_FALSE(findLastMessage(messages, "Frame 0 (t = ").isEmpty());
  EXPECT_FALSE(findLastMessage(messages, "InverseKinematicsTool completed").isEmpty());
}

TEST_F(IKDialogTest, SaveThenLoadGivesTheSameSettings) {
  loadTutorialSetup();
  setWeight("R.Heel", 2.5);
  const QString path = QString::fromStdString(outputDir_ + "/saved_setup.xml");
  ASSERT_TRUE(dialog_->saveSettingsTo(path)) << dialog_->getLastError().toStdString();
  const InverseKinematicsSettings saved = readInverseKinematicsSettings(path.toStdString());
  EXPECT_EQ(saved, dialog_->getSettings());
  EXPECT_EQ(saved.findTask(IKTaskType::Marker, "R.Heel")->weight, 2.5);
  setWeight("R.Heel", 7);
  ASSERT_TRUE(dialog_->loadSettingsFrom(path));
  EXPECT_EQ(dialog_->getSettings().findTask(IKTaskType::Marker, "R.Heel")->weight, 2.5);
}

TEST_F(IKDialogTest, BadInputIsReportedAndNothingRuns) {
  loadTutorialSetup();
  setWeight("R.Heel", -1);
  EXPECT_FALSE(dialog_->run());
  EXPECT_FALSE(dialog_->isRunning());
  EXPECT_TRUE(dialog_->getLastError().contains("R.Heel")) << dialog_->getLastError().toStdString();
  setWeight("R.Heel", 1);
  dialog_->getMarkerFileEdit()->setText(QString::fromStdString(outputDir_ + "/missing.trc"));
  ASSERT_TRUE(clickRunAndWait(*dialog_));
  EXPECT_EQ(dialog_->getLastOutcome(), ToolOutcome::Failed);
  EXPECT_TRUE(dialog_->getLastError().contains("missing.trc"))
      << dialog_->getLastError().toStdString();
  // A malformed setup keeps the form as it was.
  const std::string bad = outputDir_ + "/bad_setup.xml";
  writeFile(bad, "<OpenSimDocument><InverseKinematicsTool><weight>");
  EXPECT_FALSE(dialog_->loadSettingsFrom(QString::fromStdString(bad)));
  EXPECT_TRUE(dialog_->getLastError().contains("bad_setup.xml"))
      << dialog_->getLastError().toStdString();
  EXPECT_TRUE(dialog_->getMarkerFileEdit()->text().endsWith("missing.trc"));
}

TEST_F(IKDialogTest, UpdateWhileEditingResolvesAsAFreshRunWould) {
  loadTutorialSetup();
  ASSERT_TRUE(clickRunAndWait(*dialog_));
  ASSERT_EQ(dialog_->getLastOutcome(), ToolOutcome::Succeeded);
  const Table before = dialog_->getResults()->coordinates;
  // The knee angle and the per-frame RMS error are plotted before the edit.
  PlotterWindow* plotter = window_->getPlotter();
  ASSERT_NE(plotter, nullptr);
  const QString motionTable = plotter->getTableNames()
                                  .filter(" marker errors")
                                  .value(0)
                                  .chopped(QString(" marker errors").size());
  ASSERT_FALSE(motionTable.isEmpty()) << plotter->getTableNames().join(", ").toStdString();
  ASSERT_EQ(plotter->plotColumns(motionTable, "time", {"knee_angle_r"}), 1);
  ASSERT_EQ(plotter->plotColumns(motionTable + " marker errors", "time", {"marker_error_RMS"}), 1);
  dialog_->getLiveUpdateBox()->setChecked(true);
  QElapsedTimer editClock;
  editClock.start();
  setWeight("R.Heel", 1.0);  // the edit re-solves at once
  const double editMs = static_cast<double>(editClock.nsecsElapsed()) / 1e6;
  ASSERT_GE(dialog_->getLastLiveSolveMs(), 0);
  std::printf("[ live IK ] weight edit to motion and plotted curves updated: %.2f ms\n", editMs);
  const Table live = dialog_->getResults()->coordinates;
  std::printf("[ live IK ] re-solve of %d frames after one weight edit: %.2f ms\n",
              live.getNumRows(), dialog_->getLastLiveSolveMs());
  const int knee = live.findColumnIndex("knee_angle_r");
  double changed = 0;
  for (int r = 0; r < live.getNumRows(); ++r)
    changed = std::max(changed, std::abs(live.getValue(r, knee) - before.getValue(r, knee)));
  EXPECT_GT(changed, 1e-6);  // the heel now counts 100 times more
  EXPECT_EQ(window_->getDocument().getMotion()->getValue(0, knee), live.getValue(0, knee));
  // The curves already plotted show the re-solved numbers, point for point.
  const QList<QPointF> kneeCurve = plotter->getSeries(0)->points();
  ASSERT_EQ(kneeCurve.size(), live.getNumRows());
  for (int r = 0; r < live.getNumRows(); ++r)
    EXPECT_EQ(kneeCurve[r].y(), live.getValue(r, knee)) << "row " << r;
  const Table& errors = *plotter->findTable(motionTable + " marker errors");
  const QList<QPointF> rmsCurve = plotter->getSeries(1)->points();
  ASSERT_EQ(rmsCurve.size(), errors.getNumRows());
  for (int r = 0; r < errors.getNumRows(); ++r)
    EXPECT_EQ(rmsCurve[r].y(), errors.getValue(r, errors.findColumnIndex("marker_error_RMS")));
  EXPECT_EQ(errors.getNumRows(), live.getNumRows());
  // Messages from the log reach the window through its event loop.
  EXPECT_TRUE(waitFor([&] {
    return !findLastMessage(*window_->getMessages(), "Update while editing: re-solved").isEmpty();
  }));

  // Unchecking Apply re-solves too.
  const int heel = dialog_->findTaskRow("R.Heel");
  dialog_->getTaskTable()
      ->item(heel, InverseKinematicsDialog::ApplyColumn)
      ->setCheckState(Qt::Unchecked);
  EXPECT_FALSE(dialog_->getSettings().findTask(IKTaskType::Marker, "R.Heel")->apply);
  const Table unapplied = dialog_->getResults()->coordinates;

  // A fresh run with the same tasks gives the same motion (the solver starts
  // every solve from the model's pose; 1e-9 degrees allows for nothing but
  // rounding).
  dialog_->getLiveUpdateBox()->setChecked(false);
  ASSERT_TRUE(clickRunAndWait(*dialog_));
  const Table fresh = dialog_->getResults()->coordinates;
  ASSERT_EQ(fresh.getNumRows(), unapplied.getNumRows());
  for (int r = 0; r < fresh.getNumRows(); ++r)
    for (int c = 0; c < fresh.getNumColumns(); ++c)
      ASSERT_NEAR(fresh.getValue(r, c), unapplied.getValue(r, c), 1e-9)
          << fresh.getLabels()[c] << " row " << r;
}

TEST_F(IKDialogTest, ClosingTheWindowWhileRunningStopsTheTool) {
  loadTutorialSetup();
  dialog_->getRunButton()->click();
  EXPECT_TRUE(dialog_->isRunning());
  window_.reset();  // must neither hang nor crash
  SUCCEED();
}

}  // namespace
}  // namespace kinesim::test
