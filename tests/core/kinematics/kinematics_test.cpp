// Posing leg39 through the kinematics API: locks, couplers, clamping, speeds
// and marker velocities.
#include "core/kinematics/kinematics.h"

#include <gtest/gtest.h>

#include "core/model/osim_reader.h"
#include "support/test_paths.h"

namespace kinesim {
namespace {

class Leg39Kinematics : public ::testing::Test {
 protected:
  void SetUp() override {
    OsimReadOptions o;
    o.findMeshes = false;
    o.logWarnings = false;
    model = loadModel(test::getSourcePath("models/leg39/leg39.osim"), o);
    s = model->getDefaultState();
  }
  int coord(const char* name) const { return model->getDescription().findCoordinate(name); }
  std::unique_ptr<Model> model;
  SimTK::State s;
};

// OpenSim's initial state: free coordinates at their defaults, dependent ones
// on their couplers at knee 0 (values from the reference's SimmSpline port).
TEST_F(Leg39Kinematics, DefaultStateHasDependentsOnTheirCouplers) {
  EXPECT_NEAR(getCoordinateValue(*model, s, coord("tib_tx_r")), -0.00528183066, 1e-10);
  EXPECT_NEAR(getCoordinateValue(*model, s, coord("tib_ty_r")), -0.46460623, 1e-8);
  EXPECT_NEAR(getCoordinateValue(*model, s, coord("pat_angle_r")), -0.00116913331, 1e-10);
  EXPECT_NEAR(getCoordinateValue(*model, s, coord("pat_tx_r")), 0.0557369, 1e-7);
  EXPECT_NEAR(getCoordinateValue(*model, s, coord("pat_ty_r")), -0.0255086, 1e-7);
  EXPECT_EQ(getCoordinateValue(*model, s, coord("hip_angle_r")), 0.0);
}

TEST_F(Leg39Kinematics, CoupledCoordinatesFollowTheKnee) {
  ASSERT_TRUE(setCoordinateValue(*model, s, coord("knee_angle_r"), -1.0));
  EXPECT_NEAR(getCoordinateValue(*model, s, coord("tib_ty_r")), -0.47514592, 1e-8);
  // The dependent coordinate cannot be moved on its own.
  EXPECT_FALSE(setCoordinateValue(*model, s, coord("tib_ty_r"), 0.3));
  EXPECT_NEAR(getCoordinateValue(*model, s, coord("tib_ty_r")), -0.47514592, 1e-8);
}

TEST_F(Leg39Kinematics, LockedCoordinatesStayAndClampedOnesStayInRange) {
  EXPECT_FALSE(setCoordinateValue(*model, s, coord("pelvis_tilt"), 0.4));
  EXPECT_EQ(getCoordinateValue(*model, s, coord("pelvis_tilt")), 0.0);
  ASSERT_TRUE(setCoordinateValue(*model, s, coord("knee_angle_r"), 1.0));  // range max 0.1745
  EXPECT_NEAR(getCoordinateValue(*model, s, coord("knee_angle_r")), 0.17453293, 1e-12);
  ASSERT_TRUE(setCoordinateValue(*model, s, coord("pelvis_tx"), 7.0));  // not clamped
  EXPECT_EQ(getCoordinateValue(*model, s, coord("pelvis_tx")), 7.0);
}

TEST_F(Leg39Kinematics, SpeedsFollowCouplersAndGiveMarkerVelocities) {
  setCoordinateValue(*model, s, coord("knee_angle_r"), -0.8);
  setCoordinateValue(*model, s, coord("hip_angle_r"), 0.3);
  ASSERT_TRUE(setCoordinateSpeed(*model, s, coord("knee_angle_r"), 2.0));
  ASSERT_TRUE(setCoordinateSpeed(*model, s, coord("hip_angle_r"), -1.0));
  ASSERT_TRUE(setCoordinateSpeed(*model, s, coord("pelvis_ty"), 0.5));
  // The dependent speeds are the couplers' derivatives times the knee speed:
  // check one against a finite difference of the coupler value.
  const double h = 1e-6;
  SimTK::State a = s, b = s;
  setCoordinateValue(*model, a, coord("knee_angle_r"), -0.8 + h);
  setCoordinateValue(*model, b, coord("knee_angle_r"), -0.8 - h);
  const double slope = (getCoordinateValue(*model, a, coord("pat_angle_r")) -
                        getCoordinateValue(*model, b, coord("pat_angle_r"))) /
                       (2 * h);
  EXPECT_NEAR(getCoordinateSpeed(*model, s, coord("pat_angle_r")), 2.0 * slope, 1e-6);
  // Marker velocity equals the time derivative of its position along q + dt*qdot.
  const int heel = model->getDescription().findMarker("R.Heel");
  const SimTK::Vec3 v = calcMarkerVelocityInGround(*model, s, heel);
  const double dt = 1e-7;
  SimTK::State plus = s, minus = s;
  for (int c = 0; c < model->getNumCoordinates(); ++c) {
    const double q = getCoordinateValue(*model, s, c), u = getCoordinateSpeed(*model, s, c);
    setCoordinateValueRaw(*model, plus, c, q + dt * u);
    setCoordinateValueRaw(*model, minus, c, q - dt * u);
  }
  const SimTK::Vec3 fd = (calcMarkerLocationInGround(*model, plus, heel) -
                          calcMarkerLocationInGround(*model, minus, heel)) /
                         (2 * dt);
  EXPECT_LT((v - fd).norm(), 1e-6);
  EXPECT_GT(v.norm(), 0.1);
}

}  // namespace
}  // namespace kinesim
