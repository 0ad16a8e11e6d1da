// Posing a model from motion tables: name and state-path columns, degrees,
// interpolation between rows, and couplers for columns a motion lacks.
#include "core/kinematics/motion_pose.h"

#include <gtest/gtest.h>

#include "core/io/storage.h"
#include "core/kinematics/kinematics.h"
#include "core/model/osim_reader.h"
#include "support/test_paths.h"

namespace kinesim {
namespace {

std::unique_ptr<Model> leg39() {
  OsimReadOptions o;
  o.findMeshes = false;
  o.logWarnings = false;
  return loadModel(test::getSourcePath("models/leg39/leg39.osim"), o);
}

TEST(MotionPose, PosesFromTheIkMotionAndInterpolates) {
  const auto model = leg39();
  const Table ik =
      readStorage(test::getSharedPath("reference/leg39_ik/opensim_results/leg39_swing_ik.sto"));
  const MotionColumns cols = findMotionColumns(*model, ik);
  EXPECT_EQ(cols.getNumMatched(), 14);
  EXPECT_TRUE(cols.inDegrees);
  SimTK::State s = model->getDefaultState();
  const int knee = model->getDescription().findCoordinate("knee_angle_r");
  const int kneeCol = ik.findColumnIndex("knee_angle_r");
  setPoseFromMotion(*model, ik, cols, ik.getTime(7), s);
  EXPECT_NEAR(getCoordinateValue(*model, s, knee) * 180 / SimTK::Pi, -58.27583382, 1e-8);
  const double mid = 0.5 * (ik.getTime(7) + ik.getTime(8));
  setPoseFromMotion(*model, ik, cols, mid, s);
  EXPECT_NEAR(getCoordinateValue(*model, s, knee) * 180 / SimTK::Pi,
              0.5 * (ik.getValue(7, kneeCol) + ik.getValue(8, kneeCol)), 1e-9);
  // Before the first row and after the last the ends are held.
  setPoseFromMotion(*model, ik, cols, -5, s);
  EXPECT_NEAR(getCoordinateValue(*model, s, knee) * 180 / SimTK::Pi, ik.getValue(0, kneeCol), 1e-9);
}

TEST(MotionPose, StatePathColumnsAndMissingDependents) {
  const auto model = leg39();
  const ModelDescription& m = model->getDescription();
  Table t({"/jointset/knee_r/knee_angle_r/value", "/jointset/hip_r/hip_angle_r/speed"});
  t.setInDegrees(false);
  t.appendRow(0.0, {-1.0, 3.0});
  const MotionColumns cols = findMotionColumns(*model, t);
  EXPECT_EQ(cols.getNumMatched(), 1);  // a /speed column is not a value
  SimTK::State s = model->getDefaultState();
  setPoseFromMotion(*model, t, cols, 0.0, s);
  EXPECT_DOUBLE_EQ(getCoordinateValue(*model, s, m.findCoordinate("knee_angle_r")), -1.0);
  // tib_ty_r is not in the motion: it follows its coupler (value from the
  // reference's SimmSpline port).
  EXPECT_NEAR(getCoordinateValue(*model, s, m.findCoordinate("tib_ty_r")), -0.47514592, 1e-8);
}

}  // namespace
}  // namespace kinesim
