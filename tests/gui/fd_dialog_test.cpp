// Tools > Forward Dynamics...: the form follows the setup, and a long
// simulation neither freezes the window nor outlasts Cancel by more than
// the 200 ms the issue allows.
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QLabel>
#include <QLineEdit>
#include <QSpinBox>
#include <QTimer>
#include <cmath>
#include <cstdio>

#include "app/dialogs/fd_dialog.h"
#include "app/document/model_document.h"
#include "app/panels/motion_player.h"
#include "core/io/storage.h"
#include "core/kinematics/motion_pose.h"
#include "gui/tool_dialog_support.h"
#include "tools/forward/forward_dynamics.h"

namespace kinesim::test {
namespace {

class FDDialogTest : public GuiTest {
 protected:
  void SetUp() override {
    const std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    window_ = makeWindow("fd_dialog_" + name);
    outputDir_ = makeOutputDir("gui/fd_dialog_out_" + name);
    ASSERT_TRUE(window_->getFiles().openModel(
        QString::fromStdString(getSourcePath("data/leg39/leg39_locked_pelvis.osim"))));
    window_->getActions().forwardDynamics->trigger();
    dialog_ = window_->getForwardDynamicsDialog();
    ASSERT_NE(dialog_, nullptr);
    ASSERT_TRUE(dialog_->loadSettingsFrom(
        QString::fromStdString(getSourcePath("data/leg39/leg39_swing_FD_Setup.xml"))))
        << dialog_->getLastError().toStdString();
    dialog_->getOutputFolderEdit()->setText(QString::fromStdString(outputDir_));
  }

  std::unique_ptr<MainWindow> window_;
  ForwardDynamicsDialog* dialog_ = nullptr;
  std::string outputDir_;
};

TEST_F(FDDialogTest, LoadingTheSetupFillsBothTabs) {
  const ForwardSettings file =
      readForwardSettings(getSourcePath("data/leg39/leg39_swing_FD_Setup.xml"));
  EXPECT_TRUE(dialog_->getStatesFileEdit()->text().endsWith("leg39_swing_FD_initial_states.sto"));
  EXPECT_EQ(dialog_->getInitialTimeBox()->value(), file.initialTime);
  EXPECT_NEAR(dialog_->getFinalTimeBox()->value(), file.finalTime, 1e-6);
  EXPECT_EQ(dialog_->getIntegratorBox()->currentText(), "RungeKuttaMerson");
  EXPECT_EQ(dialog_->getToleranceBox()->value(), 1e-5);
  EXPECT_EQ(dialog_->getMinimumStepBox()->value(), 1e-8);
  EXPECT_EQ(dialog_->getMaximumStepBox()->value(), 1.0);
  EXPECT_EQ(dialog_->getMaximumStepsBox()->value(), 20000);
  // Save then load keeps every setting.
  dialog_->getIntegratorBox()->setCurrentIndex(2);
  dialog_->getToleranceBox()->setValue(1e-6);
  const QString path = QString::fromStdString(outputDir_ + "/saved.xml");
  ASSERT_TRUE(dialog_->saveSettingsTo(path)) << dialog_->getLastError().toStdString();
  const ForwardSettings saved = readForwardSettings(path.toStdString());
  EXPECT_EQ(saved.integrator, ForwardIntegratorMethod::Cvode);
  EXPECT_EQ(saved.integratorErrorTolerance, 1e-6);
  EXPECT_EQ(saved, dialog_->getSettings());
}

TEST_F(FDDialogTest, FinalTimeBeforeInitialTimeIsRefused) {
  dialog_->getFinalTimeBox()->setValue(dialog_->getInitialTimeBox()->value() - 1);
  EXPECT_FALSE(dialog_->run());
  EXPECT_TRUE(dialog_->getLastError().contains("final time"))
      << dialog_->getLastError().toStdString();
}

double getFirstRowValue(const ForwardResults& r, const std::string& path) {
  return r.states.getValue(0, r.states.findColumnIndex(path));
}

const std::string kKnee = "/jointset/knee_r/knee_angle_r/value";
const std::string kHip = "/jointset/hip_r/hip_angle_r/value";

// "Start from: Current pose": the pose set in the Coordinates panel, at rest.
TEST_F(FDDialogTest, StartsFromTheCurrentPose) {
  ModelDocument& doc = window_->getDocument();
  ASSERT_TRUE(
      doc.setCoordinateValue(doc.getModel().getDescription().findCoordinate("knee_angle_r"), -0.8));
  ASSERT_TRUE(
      doc.setCoordinateValue(doc.getModel().getDescription().findCoordinate("hip_angle_r"), 0.35));
  dialog_->getInitialStateSourceBox()->setCurrentIndex(
      static_cast<int>(ForwardDynamicsDialog::InitialStateSource::CurrentPose));
  EXPECT_FALSE(dialog_->getStatesFileEdit()->isEnabled());
  dialog_->getFinalTimeBox()->setValue(dialog_->getInitialTimeBox()->value() + 0.02);
  // Playback of a 0.02 s motion may end before the test looks: count starts.
  int playbackStarts = 0;
  QObject::connect(window_->getPlayer(), &MotionPlayer::playingChanged,
                   [&](bool playing) { playbackStarts += playing; });
  ASSERT_TRUE(clickRunAndWait(*dialog_)) << dialog_->getLastError().toStdString();
  ASSERT_EQ(dialog_->getLastOutcome(), ToolOutcome::Succeeded)
      << dialog_->getLastError().toStdString();
  const ForwardResults& r = *dialog_->getResults();
  std::printf("[ fd pose ] first row: knee %.9f hip %.9f (set -0.8, 0.35)\n",
              getFirstRowValue(r, kKnee), getFirstRowValue(r, kHip));
  EXPECT_NEAR(getFirstRowValue(r, kKnee), -0.8, 1e-9);  // the pose satisfies the couplers
  EXPECT_NEAR(getFirstRowValue(r, kHip), 0.35, 1e-9);
  EXPECT_EQ(getFirstRowValue(r, "/jointset/knee_r/knee_angle_r/speed"), 0.0);
  EXPECT_FALSE(
      findLastMessage(*window_->getMessages(), "Starting from the current pose").isEmpty());
  // The result motion plays in the viewer.
  ASSERT_TRUE(doc.hasMotion());
  EXPECT_EQ(doc.getEndTime(), r.statesDegrees.getTime(r.statesDegrees.getNumRows() - 1));
  EXPECT_EQ(playbackStarts, 1);
  EXPECT_TRUE(waitFor([&] { return doc.getTime() > doc.getStartTime(); }));
}

// The External loads field: the dialog's run applies the file's loads and
// gives exactly what the tool gives for the same settings (and not what it
// gives without them).
TEST_F(FDDialogTest, ExternalLoadsFromTheFormAreApplied) {
  dialog_->getFinalTimeBox()->setValue(dialog_->getInitialTimeBox()->value() + 0.1);
  dialog_->getExternalLoadsEdit()->setText(
      QString::fromStdString(getSourcePath("tests/data/forward/leg39_loads.xml")));
  const ForwardSettings settings = dialog_->getSettings();
  ASSERT_TRUE(clickRunAndWait(*dialog_)) << dialog_->getLastError().toStdString();
  ASSERT_EQ(dialog_->getLastOutcome(), ToolOutcome::Succeeded)
      << dialog_->getLastError().toStdString();
  const Table& mine = dialog_->getResults()->states;
  const ForwardResults tool = run(settings);
  ASSERT_EQ(mine.getNumRows(), tool.states.getNumRows());
  const int last = mine.getNumRows() - 1;
  const int knee = mine.findColumnIndex(kKnee);
  ASSERT_GE(knee, 0);
  EXPECT_EQ(mine.getValue(last, knee), tool.states.getValue(last, knee));
  ForwardSettings unloaded = settings;
  unloaded.externalLoadsFile.clear();
  const ForwardResults without = run(unloaded);
  std::printf("[ fd loads ] knee at the end: %.6f rad with the loads, %.6f without\n",
              mine.getValue(last, knee),
              without.states.getValue(without.states.getNumRows() - 1, knee));
  EXPECT_GT(std::fabs(mine.getValue(last, knee) -
                      without.states.getValue(without.states.getNumRows() - 1, knee)),
            1e-3);
  EXPECT_FALSE(findLastMessage(*window_->getMessages(), "Applying 3 external force").isEmpty());
}

// "Start from: Loaded motion at time": the IK motion's pose at 0.2 s, with
// its speeds, and the run starts at 0.2 s.
TEST_F(FDDialogTest, StartsFromATimeOfTheLoadedMotion) {
  ModelDocument& doc = window_->getDocument();
  const std::string ik = getSharedPath("reference/leg39_ik/opensim_results/leg39_swing_ik.sto");
  QString error;
  ASSERT_TRUE(doc.loadMotion(QString::fromStdString(ik), &error)) << error.toStdString();
  dialog_->getInitialStateSourceBox()->setCurrentIndex(
      static_cast<int>(ForwardDynamicsDialog::InitialStateSource::LoadedMotion));
  ASSERT_TRUE(dialog_->getMotionTimeBox()->isEnabled());
  dialog_->getMotionTimeBox()->setValue(0.2);
  EXPECT_EQ(dialog_->getInitialTimeBox()->value(), 0.2);  // the time range follows
  dialog_->getFinalTimeBox()->setValue(0.22);
  ASSERT_TRUE(clickRunAndWait(*dialog_)) << dialog_->getLastError().toStdString();
  ASSERT_EQ(dialog_->getLastOutcome(), ToolOutcome::Succeeded)
      << dialog_->getLastError().toStdString();
  const ForwardResults& r = *dialog_->getResults();
  // The motion's pose at 0.2 s, as the viewer shows it.
  const Table motion = readStorage(ik);
  SimTK::State expected = doc.getModel().getDefaultState();
  setPoseFromMotion(doc.getModel(), motion, findMotionColumns(doc.getModel(), motion), 0.2,
                    expected);
  const double knee = expected.getQ()[doc.getModel().getCoordinateQIndex(
      doc.getModel().getDescription().findCoordinate("knee_angle_r"))];
  std::printf("[ fd motion ] first row t = %.4f knee %.9f (motion at 0.2 s: %.9f)\n",
              r.states.getTime(0), getFirstRowValue(r, kKnee), knee);
  EXPECT_EQ(r.states.getTime(0), 0.2);
  EXPECT_NEAR(getFirstRowValue(r, kKnee), knee, 1e-6);  // projection tolerance
  EXPECT_NE(getFirstRowValue(r, "/jointset/knee_r/knee_angle_r/speed"), 0.0);
  EXPECT_FALSE(findLastMessage(*window_->getMessages(), "Starting from the motion").isEmpty());
}

TEST_F(FDDialogTest, LongSimulationKeepsTheEventLoopRunningAndCancelStopsItQuickly) {
  dialog_->getFinalTimeBox()->setValue(1000);  // minutes of integration
  int ticks = 0;
  QTimer timer;
  QObject::connect(&timer, &QTimer::timeout, [&] { ++ticks; });
  timer.start(10);
  ASSERT_TRUE(dialog_->run()) << dialog_->getLastError().toStdString();
  // Simulated time advances in the status line while the GUI thread runs.
  ASSERT_TRUE(waitFor([&] { return dialog_->getStatusLabel()->text().startsWith("t = "); }, 30000))
      << dialog_->getStatusLabel()->text().toStdString();
  ticks = 0;
  QElapsedTimer clock;
  clock.start();
  waitFor([] { return false; }, 500);
  const double ms = static_cast<double>(clock.elapsed());
  EXPECT_TRUE(dialog_->isRunning());
  // A 10 ms timer fires about 50 times in 500 ms if the loop is free; a
  // frozen loop would fire once. 10 allows for a loaded machine.
  std::printf("[ fd cancel ] timer ticks during %.0f ms of simulation: %d\n", ms, ticks);
  EXPECT_GE(ticks, 10);

  dialog_->getCancelButton()->click();
  ASSERT_TRUE(waitFor([&] { return !dialog_->isRunning(); }, 5000));
  const qint64 stopped = dialog_->getRunner()->getCancelAcknowledgedMs();
  const qint64 latency = dialog_->getRunner()->getCancelLatencyMs();
  std::printf(
      "[ fd cancel ] Cancel to integration stopped: %lld ms; to run ended (partial "
      "results written): %lld ms\n",
      static_cast<long long>(stopped), static_cast<long long>(latency));
  EXPECT_EQ(dialog_->getLastOutcome(), ToolOutcome::Cancelled);
  EXPECT_GE(stopped, 0);
  EXPECT_LT(stopped, 200);  // the bound, on the simulation itself
  EXPECT_GE(latency, stopped);
  EXPECT_TRUE(dialog_->getLastError().contains("partial")) << dialog_->getLastError().toStdString();
  EXPECT_TRUE(dialog_->getRunButton()->isEnabled());
}

}  // namespace
}  // namespace kinesim::test
