// Muscle quantities swept through a coordinate's range (what the plotter
// draws): the kinematic ones against OpenSim's MuscleAnalysis of leg39, the
// force ones against the equilibrium they must satisfy.
#include "core/muscles/muscle_sweep.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "core/io/storage.h"
#include "core/kinematics/kinematics.h"
#include "core/model/osim_reader.h"
#include "core/muscles/geometry_path.h"
#include "support/test_paths.h"

namespace kinesim {
namespace {

const std::string kDir = "reference/leg39_kinematics/";

std::unique_ptr<Model> loadLeg39() {
  OsimReadOptions o;
  o.findMeshes = false;
  o.logWarnings = false;
  return loadModel(test::getSharedPath(kDir + "leg39.osim"), o);
}

// All coordinates of an IK row as written (degrees converted).
void poseFromRow(const Model& model, const Table& motion, int row, SimTK::State& s) {
  const ModelDescription& m = model.getDescription();
  for (int c = 0; c < model.getNumCoordinates(); ++c) {
    const int col = motion.findColumnIndex(m.coordinates[c].name);
    ASSERT_GE(col, 0);
    double v = motion.getValue(row, col);
    if (m.coordinates[c].motionType == MotionType::Rotational) v *= SimTK::Pi / 180;
    setCoordinateValueRaw(model, s, c, v);
  }
  model.getSystem().realize(s, SimTK::Stage::Position);
}

std::vector<int> allMuscles(const Model& model) {
  std::vector<int> all;
  for (int mu = 0; mu < model.getNumMuscles(); ++mu) all.push_back(mu);
  return all;
}

// A sweep that starts at an IK frame's own coordinate value poses the model
// as that frame (the couplers are re-imposed, which the IK solution held
// only softly): its first row is OpenSim's moment arm and length there.
// Tolerance 1e-6 m, as the kinematics regression test's lengths: OpenSim
// writes 10 decimals and the pose is read from degrees with 8; re-imposing
// the couplers could move the tibia and patella by what the IK solution
// left them off their couplers (the largest difference seen is printed;
// about 1e-10 m).
TEST(MuscleSweep, FirstRowMatchesOpenSimMuscleAnalysis) {
  const auto model = loadLeg39();
  const ModelDescription& m = model->getDescription();
  const Table motion = readStorage(test::getSharedPath(kDir + "leg39_swing_ik.sto"));
  const std::string base = kDir + "opensim_results/leg39_swing_MuscleAnalysis_";
  const Table lengths = readStorage(test::getSharedPath(base + "Length.sto"));
  double worstArm = 0, worstLength = 0;
  int compared = 0;
  for (const char* coordName : {"hip_angle_r", "knee_angle_r", "ankle_angle_r"}) {
    const Table arms = readStorage(test::getSharedPath(base + "MomentArm_" + coordName + ".sto"));
    const int c = m.findCoordinate(coordName);
    for (int row = 0; row < motion.getNumRows(); row += 3) {
      SimTK::State s = model->getDefaultState();
      poseFromRow(*model, motion, row, s);
      MuscleSweepSettings ss;
      ss.coordinate = c;
      ss.start = getCoordinateValue(*model, s, c);
      ss.end = ss.start + 0.5;
      ss.numPoints = 5;
      ss.muscles = allMuscles(*model);
      ss.quantities = {MuscleQuantity::MomentArm, MuscleQuantity::MuscleTendonLength};
      const Table sweep = calcMuscleSweep(*model, s, ss);
      ASSERT_EQ(sweep.getNumRows(), 5);
      EXPECT_NEAR(sweep.getTime(0), ss.start * 180 / SimTK::Pi, 1e-12);
      for (int mu = 0; mu < model->getNumMuscles(); ++mu) {
        const std::string& name = m.muscles[mu].name;
        const double r = sweep.getValue(0, sweep.findColumnIndex(name + ".MomentArm"));
        const double L = sweep.getValue(0, sweep.findColumnIndex(name + ".MuscleTendonLength"));
        const double dr = std::fabs(r - arms.getValue(row, arms.findColumnIndex(name)));
        const double dL = std::fabs(L - lengths.getValue(row, lengths.findColumnIndex(name)));
        worstArm = std::max(worstArm, dr);
        worstLength = std::max(worstLength, dL);
        EXPECT_LT(dr, 1e-6) << name << " about " << coordName << " frame " << row;
        EXPECT_LT(dL, 1e-6) << name << " frame " << row;
        ++compared;
      }
    }
  }
  EXPECT_EQ(compared, 3 * 10 * 9);
  std::printf("sweep vs OpenSim MuscleAnalysis: moment arm %.3g m, length %.3g m\n", worstArm,
              worstLength);
}

// Every row is the model posed at that value with the couplers followed:
// the same numbers as posing it by hand and asking the path.
TEST(MuscleSweep, RowsAreThePosedModelsPathValues) {
  const auto model = loadLeg39();
  const ModelDescription& m = model->getDescription();
  const int knee = m.findCoordinate("knee_angle_r");
  const int hip = m.findCoordinate("hip_angle_r");
  MuscleSweepSettings ss;
  ss.coordinate = knee;
  ss.numPoints = 7;
  ss.muscles = {m.findMuscle("rect_fem_r"), m.findMuscle("bifemsh_r")};
  ss.quantities = {MuscleQuantity::MuscleTendonLength, MuscleQuantity::MomentArm};
  ss.momentArmCoordinate = hip;
  ss.inDegrees = false;
  const Table sweep = calcMuscleSweep(*model, model->getDefaultState(), ss);
  ASSERT_EQ(sweep.getNumRows(), 7);
  ASSERT_EQ(sweep.getLabels(),
            (std::vector<std::string>{"rect_fem_r.MuscleTendonLength", "rect_fem_r.MomentArm",
                                      "bifemsh_r.MuscleTendonLength", "bifemsh_r.MomentArm"}));
  EXPECT_FALSE(sweep.isInDegrees());
  // The range defaults to the coordinate's.
  EXPECT_EQ(sweep.getTime(0), m.coordinates[knee].rangeMin);
  EXPECT_EQ(sweep.getTime(6), m.coordinates[knee].rangeMax);
  for (int i = 0; i < 7; ++i) {
    SimTK::State s = model->getDefaultState();
    setCoordinateValueRaw(*model, s, knee, sweep.getTime(i));
    enforceCouplers(*model, s);
    model->getSystem().realize(s, SimTK::Stage::Position);
    for (int k = 0; k < 2; ++k) {
      const GeometryPathDescription& path = m.muscles[ss.muscles[k]].path;
      EXPECT_EQ(sweep.getValue(i, 2 * k), calcPathLength(*model, s, path));
      EXPECT_EQ(sweep.getValue(i, 2 * k + 1), calcMomentArm(*model, s, path, hip));
    }
  }
  // rect_fem crosses the knee: its length changes along the sweep; and the
  // hip moment arm of bifemsh (which does not cross the hip) stays 0.
  EXPECT_GT(std::fabs(sweep.getValue(6, 0) - sweep.getValue(0, 0)), 0.01);
  for (int i = 0; i < 7; ++i) EXPECT_NEAR(sweep.getValue(i, 3), 0.0, 1e-12);
}

// The force quantities are the muscle in static equilibrium: along the
// tendon the fiber force equals the tendon force, the lengths add up to the
// path, and more activation pulls harder. Tolerance: the equilibrium's own
// (1e-8 F_o) plus rounding.
TEST(MuscleSweep, ForcesAreInEquilibriumWithTheTendon) {
  const auto model = loadLeg39();
  const ModelDescription& m = model->getDescription();
  MuscleSweepSettings ss;
  ss.coordinate = m.findCoordinate("knee_angle_r");
  ss.numPoints = 11;
  ss.muscles = allMuscles(*model);
  ss.quantities = getAllMuscleQuantities();
  ss.activation = 1.0;
  const Table full = calcMuscleSweep(*model, model->getDefaultState(), ss);
  ss.activation = 0.2;
  const Table low = calcMuscleSweep(*model, model->getDefaultState(), ss);
  ASSERT_EQ(full.getNumColumns(), 9 * 9);
  auto get = [&](const Table& t, int row, const std::string& muscle, MuscleQuantity q) {
    return t.getValue(row, t.findColumnIndex(muscle + "." + getMuscleQuantityName(q)));
  };
  int stronger = 0;
  for (int mu = 0; mu < model->getNumMuscles(); ++mu) {
    const std::string& name = m.muscles[mu].name;
    const Thelen2003Muscle& th = model->getThelenMuscle(mu);
    for (int i = 0; i < full.getNumRows(); ++i) {
      const double lM = get(full, i, name, MuscleQuantity::FiberLength);
      const double h = th.getParallelogramHeight();
      const double cosPhi = std::sqrt(1 - (h / lM) * (h / lM));
      const double L = get(full, i, name, MuscleQuantity::MuscleTendonLength);
      EXPECT_NEAR(get(full, i, name, MuscleQuantity::TendonLength) + lM * cosPhi, L, 1e-9);
      EXPECT_NEAR(get(full, i, name, MuscleQuantity::NormalizedFiberLength),
                  lM / th.getOptimalFiberLength(), 1e-12);
      const double total = get(full, i, name, MuscleQuantity::TotalFiberForce);
      EXPECT_NEAR(total,
                  get(full, i, name, MuscleQuantity::ActiveFiberForce) +
                      get(full, i, name, MuscleQuantity::PassiveFiberForce),
                  1e-9);
      EXPECT_NEAR(total * cosPhi, get(full, i, name, MuscleQuantity::TendonForce),
                  1e-6 * th.getMaxIsometricForce());
      if (get(full, i, name, MuscleQuantity::TendonForce) >
          get(low, i, name, MuscleQuantity::TendonForce) + 1)
        ++stronger;
    }
  }
  // Every muscle at every point pulls harder fully activated.
  EXPECT_EQ(stronger, 9 * 11);
}

TEST(MuscleSweep, RefusesWhatItCannotSweep) {
  const auto model = loadLeg39();
  const ModelDescription& m = model->getDescription();
  MuscleSweepSettings ss;
  ss.coordinate = m.findCoordinate("tib_tx_r");  // driven by the knee coupler
  ss.muscles = {0};
  ss.quantities = {MuscleQuantity::MomentArm};
  try {
    calcMuscleSweep(*model, model->getDefaultState(), ss);
    FAIL() << "a dependent coordinate was swept";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("tib_tx_r"), std::string::npos) << e.what();
  }
  ss.coordinate = m.findCoordinate("knee_angle_r");
  ss.numPoints = 1;
  EXPECT_THROW(calcMuscleSweep(*model, model->getDefaultState(), ss), Error);
  ss.numPoints = 10;
  ss.muscles = {99};
  EXPECT_THROW(calcMuscleSweep(*model, model->getDefaultState(), ss), Error);
  ss.muscles = {0};
  ss.quantities.clear();
  EXPECT_THROW(calcMuscleSweep(*model, model->getDefaultState(), ss), Error);
  ss.coordinate = 1000;
  ss.quantities = {MuscleQuantity::MomentArm};
  EXPECT_THROW(calcMuscleSweep(*model, model->getDefaultState(), ss), Error);
}

}  // namespace
}  // namespace kinesim
