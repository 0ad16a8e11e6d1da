// The Coordinates panel moves the model through the document: sliders and
// value boxes in display units, locks that hold, clamped ranges, and
// dependent coordinates that follow their couplers and cannot be moved.
#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QSlider>
#include <QTest>

#include "app/document/model_document.h"
#include "app/panels/coordinate_row.h"
#include "app/panels/coordinates_panel.h"
#include "core/kinematics/kinematics.h"
#include "gui/gui_test_support.h"

namespace kinesim::test {
namespace {

class CoordinatesPanelTest : public GuiTest {
 protected:
  void SetUp() override {
    window_ =
        makeWindow("coordinates_" +
                   std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    ASSERT_TRUE(window_->getFiles().openModel(getLeg39ModelPath()));
    panel_ = window_->getCoordinates();
  }

  ModelDocument& doc() { return window_->getDocument(); }
  int find(const char* name) { return doc().getModel().getDescription().findCoordinate(name); }
  CoordinateRow* row(const char* name) { return panel_->findRow(name); }

  std::unique_ptr<MainWindow> window_;
  CoordinatesPanel* panel_ = nullptr;
};

TEST_F(CoordinatesPanelTest, HasARowPerCoordinate) {
  EXPECT_EQ(panel_->getNumRows(), 14);
  ASSERT_NE(row("knee_angle_r"), nullptr);
  EXPECT_EQ(row("knee_angle_r")->getValueBox()->suffix(), QString::fromUtf8(" \u00b0"));
  EXPECT_EQ(row("pelvis_tx")->getValueBox()->suffix(), " m");
}

TEST_F(CoordinatesPanelTest, KneeSliderMovesTheKneeAndItsDependents) {
  const char* dependents[] = {"tib_tx_r", "tib_ty_r", "pat_angle_r", "pat_tx_r", "pat_ty_r"};
  std::vector<double> before;
  for (const char* d : dependents) before.push_back(doc().getCoordinateValue(find(d)));

  CoordinateRow* knee = row("knee_angle_r");
  const int position = knee->toSliderPosition(-70 * SimTK_DEGREE_TO_RADIAN);
  knee->getSlider()->setValue(position);  // what dragging the slider does
  const double expectedKnee = knee->fromSliderPosition(position);
  EXPECT_NEAR(doc().getCoordinateValue(find("knee_angle_r")), expectedKnee, 1e-12);
  EXPECT_NEAR(knee->getValueBox()->value(), expectedKnee * SimTK_RADIAN_TO_DEGREE, 1e-3);

  // The dependents moved, to where core's couplers put them.
  SimTK::State expected = doc().getModel().getDefaultState();
  ASSERT_TRUE(
      kinesim::setCoordinateValue(doc().getModel(), expected, find("knee_angle_r"), expectedKnee));
  for (size_t i = 0; i < std::size(dependents); ++i) {
    const int c = find(dependents[i]);
    const double now = doc().getCoordinateValue(c);
    EXPECT_NE(now, before[i]) << dependents[i];
    EXPECT_NEAR(now, getCoordinateValue(doc().getModel(), expected, c), 1e-12) << dependents[i];
    // ... and their rows show it.
    EXPECT_EQ(row(dependents[i])->getSlider()->value(), row(dependents[i])->toSliderPosition(now))
        << dependents[i];
  }
}

TEST_F(CoordinatesPanelTest, KeyboardOnTheSliderMovesTheCoordinate) {
  CoordinateRow* hip = row("hip_angle_r");
  const double before = doc().getCoordinateValue(find("hip_angle_r"));
  hip->getSlider()->setFocus();
  QTest::keyClick(hip->getSlider(), Qt::Key_PageUp);
  EXPECT_GT(doc().getCoordinateValue(find("hip_angle_r")), before);
}

TEST_F(CoordinatesPanelTest, ValueBoxTakesDegrees) {
  row("hip_angle_r")->getValueBox()->setValue(30.0);
  EXPECT_NEAR(doc().getCoordinateValue(find("hip_angle_r")), 30 * SimTK_DEGREE_TO_RADIAN, 1e-12);
  row("pelvis_ty")->getValueBox()->setValue(0.95);
  EXPECT_NEAR(doc().getCoordinateValue(find("pelvis_ty")), 0.95, 1e-12);
}

TEST_F(CoordinatesPanelTest, LockedCoordinateSliderDoesNotMoveIt) {
  CoordinateRow* hip = row("hip_angle_r");
  const int c = find("hip_angle_r");
  hip->getLockBox()->setChecked(true);  // the user locks it
  EXPECT_TRUE(doc().isCoordinateLocked(c));
  EXPECT_FALSE(hip->getSlider()->isEnabled());
  const double held = doc().getCoordinateValue(c);
  const int heldPosition = hip->getSlider()->value();

  hip->getSlider()->setValue(hip->toSliderPosition(held + 0.5));
  EXPECT_EQ(doc().getCoordinateValue(c), held);
  EXPECT_EQ(hip->getSlider()->value(), heldPosition);  // sprang back
  hip->getValueBox()->setValue(45.0);
  EXPECT_EQ(doc().getCoordinateValue(c), held);

  hip->getLockBox()->setChecked(false);
  hip->getSlider()->setValue(hip->toSliderPosition(held + 0.5));
  EXPECT_NEAR(doc().getCoordinateValue(c), held + 0.5, 1e-3);
}

TEST_F(CoordinatesPanelTest, CoordinateLockedInTheFileCanBeUnlocked) {
  CoordinateRow* tilt = row("pelvis_tilt");
  const int c = find("pelvis_tilt");
  EXPECT_TRUE(tilt->getLockBox()->isChecked());
  EXPECT_FALSE(doc().setCoordinateValue(c, 0.2));
  tilt->getLockBox()->setChecked(false);
  EXPECT_TRUE(tilt->getSlider()->isEnabled());
  tilt->getValueBox()->setValue(10.0);
  EXPECT_NEAR(doc().getCoordinateValue(c), 10 * SimTK_DEGREE_TO_RADIAN, 1e-12);
}

TEST_F(CoordinatesPanelTest, DependentCoordinatesAreReadOnly) {
  for (const char* name : {"tib_tx_r", "pat_angle_r"}) {
    CoordinateRow* r = row(name);
    EXPECT_FALSE(r->getSlider()->isEnabled()) << name;
    EXPECT_TRUE(r->getValueBox()->isReadOnly()) << name;
    EXPECT_FALSE(r->getLockBox()->isEnabled()) << name;
    const double before = doc().getCoordinateValue(find(name));
    r->getSlider()->setValue(r->toSliderPosition(before + 0.1));
    EXPECT_EQ(doc().getCoordinateValue(find(name)), before) << name;
  }
  EXPECT_TRUE(row("knee_angle_r")->getSlider()->isEnabled());
}

TEST_F(CoordinatesPanelTest, ClampedCoordinateStaysInItsRange) {
  // knee_angle_r is clamped to [-120, 10] degrees.
  CoordinateRow* knee = row("knee_angle_r");
  EXPECT_NEAR(knee->getValueBox()->maximum(), 10.0, 1e-3);
  EXPECT_NEAR(knee->getValueBox()->minimum(), -120.0, 1e-3);
  EXPECT_TRUE(doc().setCoordinateValue(find("knee_angle_r"), 1.0));
  EXPECT_NEAR(doc().getCoordinateValue(find("knee_angle_r")), 10 * SimTK_DEGREE_TO_RADIAN, 1e-7);
  EXPECT_EQ(knee->getSlider()->value(), knee->getSlider()->maximum());
  // pelvis_tx is not clamped: its box goes past its range.
  EXPECT_GT(row("pelvis_tx")->getValueBox()->maximum(), 1.0);
}

TEST_F(CoordinatesPanelTest, FollowsTheDocumentWhileHiddenOnceShown) {
  window_->getCoordinates()->parentWidget()->hide();  // its dock
  ASSERT_TRUE(doc().setCoordinateValue(find("hip_angle_r"), 0.3));
  window_->getCoordinates()->parentWidget()->show();
  EXPECT_NEAR(row("hip_angle_r")->getValueBox()->value(), 0.3 * SimTK_RADIAN_TO_DEGREE, 1e-3);
}

TEST_F(CoordinatesPanelTest, RebuildsForANewModel) {
  doc().closeModel();
  EXPECT_EQ(panel_->getNumRows(), 0);
  ASSERT_TRUE(window_->getFiles().openModel(getLeg39ModelPath()));
  EXPECT_EQ(panel_->getNumRows(), 14);
}

}  // namespace
}  // namespace kinesim::test
