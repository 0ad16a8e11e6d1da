// leg39 posed with OpenSim's IK solution, frame by frame, against OpenSim's
// own outputs for that motion: the model marker locations IK reported, and
// the MuscleAnalysis muscle-tendon lengths and moment arms.
//
// Tolerances: markers 1e-6 m and lengths 1e-6 m (OpenSim writes 8 and 10
// decimals, and the pose is read from degrees with 8 decimals, which moves a
// point 1 m away by about 2e-10 m), moment arms 1e-5 m.
#include <gtest/gtest.h>

#include <cmath>

#include "core/io/storage.h"
#include "core/kinematics/kinematics.h"
#include "core/model/model.h"
#include "core/model/osim_reader.h"
#include "core/muscles/geometry_path.h"
#include "support/test_paths.h"

namespace kinesim {
namespace {

const std::string kDir = "reference/leg39_kinematics/";

std::unique_ptr<Model> loadLeg39() {
  OsimReadOptions o;
  o.findMeshes = false;
  return loadModel(test::getSharedPath(kDir + "leg39.osim"), o);
}

// Poses the model with all 14 values of a row as written (rotational ones in
// degrees); the couplers are not re-imposed: the IK solution holds them only
// softly.
void poseFromRow(const Model& model, const Table& motion, int row, SimTK::State& s) {
  const ModelDescription& m = model.getDescription();
  for (int c = 0; c < model.getNumCoordinates(); ++c) {
    const int col = motion.findColumnIndex(m.coordinates[c].name);
    ASSERT_GE(col, 0) << m.coordinates[c].name;
    double v = motion.getValue(row, col);
    if (m.coordinates[c].motionType == MotionType::Rotational) v *= SimTK::Pi / 180;
    setCoordinateValueRaw(model, s, c, v);
  }
  model.getSystem().realize(s, SimTK::Stage::Position);
}

TEST(Leg39Kinematics, MarkerLocationsMatchOpenSim) {
  const auto model = loadLeg39();
  const Table motion = readStorage(test::getSharedPath(kDir + "leg39_swing_ik.sto"));
  const Table markers = readStorage(
      test::getSharedPath(kDir + "opensim_results/leg39_IKTool_ik_model_marker_locations.sto"));
  ASSERT_EQ(motion.getNumRows(), 28);
  ASSERT_EQ(markers.getNumRows(), 28);
  SimTK::State s = model->getDefaultState();
  double worst = 0;
  int compared = 0;
  for (int row = 0; row < motion.getNumRows(); ++row) {
    ASSERT_NEAR(motion.getTime(row), markers.getTime(row), 1e-9);
    poseFromRow(*model, motion, row, s);
    for (int mk = 0; mk < model->getNumMarkers(); ++mk) {
      const std::string& name = model->getDescription().markers[mk].name;
      const int col = markers.findColumnIndex(name + "_tx");
      if (col < 0) continue;  // only the 9 markers in use are reported
      const SimTK::Vec3 p = calcMarkerLocationInGround(*model, s, mk);
      for (int k = 0; k < 3; ++k) {
        const double d = std::fabs(p[k] - markers.getValue(row, col + k));
        worst = std::max(worst, d);
        EXPECT_LT(d, 1e-6) << name << " frame " << row << " axis " << k;
      }
      ++compared;
    }
  }
  EXPECT_EQ(compared, 28 * 9);
  std::printf("largest marker difference from OpenSim: %.3g m\n", worst);
}

TEST(Leg39Kinematics, MuscleLengthsAndMomentArmsMatchOpenSim) {
  const auto model = loadLeg39();
  const ModelDescription& m = model->getDescription();
  const Table motion = readStorage(test::getSharedPath(kDir + "leg39_swing_ik.sto"));
  const std::string base = kDir + "opensim_results/leg39_swing_MuscleAnalysis_";
  const Table lengths = readStorage(test::getSharedPath(base + "Length.sto"));
  const char* coords[3] = {"hip_angle_r", "knee_angle_r", "ankle_angle_r"};
  std::vector<Table> arms;
  for (const char* c : coords)
    arms.push_back(readStorage(test::getSharedPath(base + "MomentArm_" + c + ".sto")));
  ASSERT_EQ(lengths.getNumRows(), motion.getNumRows());

  SimTK::State s = model->getDefaultState();
  double worstLength = 0, worstArm = 0;
  for (int row = 0; row < motion.getNumRows(); ++row) {
    poseFromRow(*model, motion, row, s);
    for (int mu = 0; mu < model->getNumMuscles(); ++mu) {
      const MuscleDescription& md = m.muscles[mu];
      const double L = calcPathLength(*model, s, md.path);
      const double dL = std::fabs(L - lengths.getValue(row, lengths.findColumnIndex(md.name)));
      worstLength = std::max(worstLength, dL);
      EXPECT_LT(dL, 1e-6) << md.name << " frame " << row;
      for (int k = 0; k < 3; ++k) {
        const double r = calcMomentArm(*model, s, md.path, m.findCoordinate(coords[k]));
        const double ref = arms[k].getValue(row, arms[k].findColumnIndex(md.name));
        worstArm = std::max(worstArm, std::fabs(r - ref));
        EXPECT_LT(std::fabs(r - ref), 1e-5)
            << md.name << " about " << coords[k] << " frame " << row;
      }
    }
  }
  std::printf("largest differences from OpenSim: length %.3g m, moment arm %.3g m\n", worstLength,
              worstArm);
}

// The moment arm is -dL/dq along the couplers: check it against a central
// difference of the path length with the dependent coordinates following.
TEST(Leg39Kinematics, MomentArmIsMinusLengthDerivative) {
  const auto model = loadLeg39();
  const ModelDescription& m = model->getDescription();
  SimTK::State s = model->getDefaultState();
  const int knee = m.findCoordinate("knee_angle_r");
  const int hip = m.findCoordinate("hip_angle_r");
  setCoordinateValue(*model, s, hip, 0.3);
  for (double angle : {-1.2, -0.6, -0.1}) {
    for (const MuscleDescription& md : m.muscles) {
      const double h = 1e-6;
      setCoordinateValue(*model, s, knee, angle + h);
      model->getSystem().realize(s, SimTK::Stage::Position);
      const double Lp = calcPathLength(*model, s, md.path);
      setCoordinateValue(*model, s, knee, angle - h);
      model->getSystem().realize(s, SimTK::Stage::Position);
      const double Lm = calcPathLength(*model, s, md.path);
      setCoordinateValue(*model, s, knee, angle);
      model->getSystem().realize(s, SimTK::Stage::Position);
      const double r = calcMomentArm(*model, s, md.path, knee);
      EXPECT_NEAR(r, -(Lp - Lm) / (2 * h), 1e-6) << md.name << " at knee " << angle;
    }
  }
}

}  // namespace
}  // namespace kinesim
