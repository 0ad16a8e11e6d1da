// Loading the IK motion and marker data, and the motion toolbar: stepping,
// start and end, the time slider and box, play with the timer, loop, speed.
#include <QAction>
#include <QDoubleSpinBox>
#include <QSlider>

#include "app/document/model_document.h"
#include "app/panels/motion_player.h"
#include "app/panels/motion_toolbar.h"
#include "core/io/storage.h"
#include "gui/gui_test_support.h"

namespace kinesim::test {
namespace {

class MotionPlaybackTest : public GuiTest {
 protected:
  void SetUp() override {
    window_ = makeWindow(
        "motion_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    ASSERT_TRUE(window_->getFiles().openModel(getLeg39ModelPath()));
    motion_ = readStorage(getLeg39MotionPath().toStdString());
    toolbar_ = window_->getMotionToolbar();
  }

  ModelDocument& doc() { return window_->getDocument(); }

  // Every coordinate equals the motion's row (degrees converted).
  void expectPoseOfRow(int row) {
    const Model& model = doc().getModel();
    const ModelDescription& d = model.getDescription();
    for (int col = 0; col < motion_.getNumColumns(); ++col) {
      const int c = d.findCoordinate(motion_.getLabels()[col]);
      ASSERT_GE(c, 0) << motion_.getLabels()[col];
      double expected = motion_.getValue(row, col);
      if (d.coordinates[c].motionType == MotionType::Rotational) expected *= SimTK::Pi / 180;
      EXPECT_NEAR(doc().getCoordinateValue(c), expected, 1e-12)
          << d.coordinates[c].name << " at row " << row;
    }
  }

  std::unique_ptr<MainWindow> window_;
  Table motion_;
  MotionToolbar* toolbar_ = nullptr;
};

TEST_F(MotionPlaybackTest, ToolbarIsDisabledWithoutAMotion) {
  EXPECT_FALSE(toolbar_->getPlayAction()->isEnabled());
  EXPECT_FALSE(toolbar_->getStepForwardAction()->isEnabled());
  EXPECT_FALSE(toolbar_->getTimeSlider()->isEnabled());
}

TEST_F(MotionPlaybackTest, LoadingTheIkMotionPosesTheModelAtItsStart) {
  ASSERT_TRUE(window_->getFiles().openMotion(getLeg39MotionPath()));
  EXPECT_TRUE(toolbar_->getPlayAction()->isEnabled());
  EXPECT_DOUBLE_EQ(doc().getTime(), motion_.getTime(0));
  EXPECT_NEAR(toolbar_->getTimeBox()->value(), motion_.getTime(0), 1e-4);
  EXPECT_EQ(toolbar_->getTimeSlider()->value(), 0);
  expectPoseOfRow(0);
}

TEST_F(MotionPlaybackTest, SteppingSetsTheModelToTheMotionsValues) {
  ASSERT_TRUE(window_->getFiles().openMotion(getLeg39MotionPath()));
  for (int row = 1; row <= 5; ++row) {
    toolbar_->getStepForwardAction()->trigger();
    EXPECT_DOUBLE_EQ(doc().getTime(), motion_.getTime(row));
    expectPoseOfRow(row);
  }
  toolbar_->getStepBackAction()->trigger();
  EXPECT_DOUBLE_EQ(doc().getTime(), motion_.getTime(4));
  expectPoseOfRow(4);
  // The Coordinates panel shows it too.
  const int knee = doc().getModel().getDescription().findCoordinate("knee_angle_r");
  EXPECT_NEAR(window_->findChild<QDoubleSpinBox*>("value_knee_angle_r")->value(),
              doc().getCoordinateValue(knee) * 180 / SimTK::Pi, 1e-3);
}

TEST_F(MotionPlaybackTest, GoToStartAndEnd) {
  ASSERT_TRUE(window_->getFiles().openMotion(getLeg39MotionPath()));
  const int last = motion_.getNumRows() - 1;
  toolbar_->getGoToEndAction()->trigger();
  EXPECT_DOUBLE_EQ(doc().getTime(), motion_.getTime(last));
  EXPECT_EQ(toolbar_->getTimeSlider()->value(), MotionToolbar::kSliderSteps);
  expectPoseOfRow(last);
  toolbar_->getStepForwardAction()->trigger();  // stays at the end
  EXPECT_DOUBLE_EQ(doc().getTime(), motion_.getTime(last));
  toolbar_->getGoToStartAction()->trigger();
  EXPECT_DOUBLE_EQ(doc().getTime(), motion_.getTime(0));
  toolbar_->getStepBackAction()->trigger();  // stays at the start
  EXPECT_DOUBLE_EQ(doc().getTime(), motion_.getTime(0));
}

TEST_F(MotionPlaybackTest, TimeSliderAndTimeBoxSeek) {
  ASSERT_TRUE(window_->getFiles().openMotion(getLeg39MotionPath()));
  const double start = motion_.getTime(0);
  const double end = motion_.getTime(motion_.getNumRows() - 1);
  toolbar_->getTimeSlider()->setValue(MotionToolbar::kSliderSteps / 2);
  EXPECT_NEAR(doc().getTime(), (start + end) / 2, 1e-9);
  EXPECT_NEAR(toolbar_->getTimeBox()->value(), (start + end) / 2, 1e-4);

  toolbar_->getTimeBox()->setValue(motion_.getTime(7));
  EXPECT_NEAR(doc().getTime(), motion_.getTime(7), 1e-4);
  toolbar_->getTimeBox()->setValue(toolbar_->getTimeBox()->value());  // no change
  // Exactly on a row, the pose is that row's.
  doc().setTime(motion_.getTime(7));
  expectPoseOfRow(7);
}

TEST_F(MotionPlaybackTest, PlayAdvancesWithTheTimerAndStopsAtTheEnd) {
  ASSERT_TRUE(window_->getFiles().openMotion(getLeg39MotionPath()));
  MotionPlayer* player = window_->getPlayer();
  toolbar_->getSpeedBox()->setValue(4.0);
  EXPECT_DOUBLE_EQ(player->getSpeed(), 4.0);
  toolbar_->getPlayAction()->trigger();
  EXPECT_TRUE(player->isPlaying());
  EXPECT_EQ(toolbar_->getPlayAction()->text(), "Pause");
  const double start = doc().getTime();
  ASSERT_TRUE(waitFor([&] { return doc().getTime() > start; }));
  // 0.9 s of motion at 4x: at most a few hundred ms of wall time.
  ASSERT_TRUE(waitFor([&] { return !player->isPlaying(); }, 10000));
  EXPECT_DOUBLE_EQ(doc().getTime(), doc().getEndTime());
  EXPECT_FALSE(toolbar_->getPlayAction()->isChecked());
  EXPECT_EQ(toolbar_->getPlayAction()->text(), "Play");
}

TEST_F(MotionPlaybackTest, PauseStopsTheTimer) {
  ASSERT_TRUE(window_->getFiles().openMotion(getLeg39MotionPath()));
  toolbar_->getPlayAction()->trigger();
  toolbar_->getPlayAction()->trigger();
  EXPECT_FALSE(window_->getPlayer()->isPlaying());
  const double t = doc().getTime();
  waitFor([] { return false; }, 100);
  EXPECT_DOUBLE_EQ(doc().getTime(), t);
}

TEST_F(MotionPlaybackTest, AdvanceScalesBySpeedAndLoops) {
  ASSERT_TRUE(window_->getFiles().openMotion(getLeg39MotionPath()));
  MotionPlayer* player = window_->getPlayer();
  const double start = doc().getStartTime();
  const double span = doc().getEndTime() - start;
  player->setSpeed(0.5);
  player->advance(0.2);
  EXPECT_NEAR(doc().getTime(), start + 0.1, 1e-12);

  toolbar_->getLoopAction()->setChecked(true);
  EXPECT_TRUE(player->isLooping());
  player->play();
  player->setSpeed(1.0);
  player->advance(span);  // past the end by 0.1 s
  EXPECT_NEAR(doc().getTime(), start + 0.1, 1e-9);
  EXPECT_TRUE(player->isPlaying());
  player->pause();
}

TEST_F(MotionPlaybackTest, PlayFromTheEndStartsOver) {
  ASSERT_TRUE(window_->getFiles().openMotion(getLeg39MotionPath()));
  window_->getPlayer()->goToEnd();
  window_->getPlayer()->play();
  EXPECT_DOUBLE_EQ(doc().getTime(), doc().getStartTime());
  window_->getPlayer()->pause();
}

TEST_F(MotionPlaybackTest, MarkersPlayAlongWithTheMotion) {
  ASSERT_TRUE(window_->getFiles().openMotion(getLeg39MotionPath()));
  ASSERT_TRUE(window_->getFiles().openMarkers(getLeg39MarkersPath()));
  ASSERT_NE(doc().getMarkers(), nullptr);
  const MarkerData& markers = *doc().getMarkers();
  EXPECT_EQ(doc().getExperimentalMarkers().size(), static_cast<size_t>(markers.getNumMarkers()));
  toolbar_->getStepForwardAction()->trigger();
  toolbar_->getStepForwardAction()->trigger();
  // The marker frame shown is the one at the motion's time.
  const int frame = 2;
  ASSERT_NEAR(markers.times[frame], doc().getTime(), 1e-6);
  const std::vector<SimTK::Vec3> shown = doc().getExperimentalMarkers();
  for (int k = 0; k < markers.getNumMarkers(); ++k)
    if (!std::isnan(markers.positions[frame][k][0])) {
      EXPECT_DOUBLE_EQ(shown[k][0], markers.positions[frame][k][0]) << markers.markerNames[k];
    }
  EXPECT_TRUE(toolbar_->findChild<QWidget*>("motionName") != nullptr);
}

TEST_F(MotionPlaybackTest, MarkerDataAloneCanBeStepped) {
  ASSERT_TRUE(window_->getFiles().openMarkers(getLeg39MarkersPath()));
  EXPECT_TRUE(toolbar_->getStepForwardAction()->isEnabled());
  const MarkerData& markers = *doc().getMarkers();
  toolbar_->getGoToStartAction()->trigger();
  EXPECT_DOUBLE_EQ(doc().getTime(), markers.times[0]);
  toolbar_->getStepForwardAction()->trigger();
  EXPECT_DOUBLE_EQ(doc().getTime(), markers.times[1]);
}

TEST_F(MotionPlaybackTest, AMotionWithoutTheModelsCoordinatesIsRefused) {
  const std::string dir = makeOutputDir("gui/motion_unrelated");
  writeFile(dir + "/unrelated.mot",
            "unrelated\nversion=1\nnRows=2\nnColumns=2\ninDegrees=yes\nendheader\n"
            "time\tnot_a_coordinate\n0\t1\n1\t2\n");
  EXPECT_FALSE(window_->getFiles().openMotion(QString::fromStdString(dir + "/unrelated.mot")));
  EXPECT_TRUE(window_->getLastError().contains("no column matches"))
      << window_->getLastError().toStdString();
  EXPECT_FALSE(doc().hasMotion());
}

}  // namespace
}  // namespace kinesim::test
