// Inverse kinematics of the leg39 swing trial with the tutorial setup as
// shipped (constraint weight 20), against OpenSim 4.6's run of the same setup
// (../shared/reference/leg39_ik).
//
// What is compared, and why:
// - The objective. In every frame OpenSim's own objective, evaluated by our
//   code at our solution, must not exceed its value at OpenSim's solution
//   plus 1e-9. This is the test of solving "at least as well".
// - Marker errors: RMS within 1 % of OpenSim's, or lower (it is: at most
//   +0.45 %). The max within 1.5 %: the worst marker is R.Heel in every frame,
//   with weight 0.01 of 106.02, so the objective barely sees it; where
//   OpenSim stopped farthest from the minimum (frames 23 and 25) the true
//   minimum puts the heel 1.26 % farther off while lowering the objective.
// - The same minimum. Started from OpenSim's solution, our solver must end
//   where our frame-by-frame run ended (to 1e-6 degree or mm), so both runs
//   found the same local minimum and the differences below are OpenSim
//   stopping short of it.
// - Coordinates. OpenSim stops at accuracy 1e-5 on the gradient, and its
//   objective is itself only about 1e-5 here, so it stops early. The problem
//   has a flat valley: pelvis translation, hip, knee and ankle trade off
//   against one another with a curvature of only about 3e-4, so a gradient of
//   1e-5 leaves OpenSim up to about 2 degrees (and 20 mm of pelvis) away from
//   the minimum (4.3 degrees for the coupled pat_angle_r). The 0.05
//   degree / 0.05 mm per-frame tolerance therefore cannot hold against a
//   converged solver; it holds for hip, knee and ankle at OpenSim's peak knee
//   flexion frame (7). Other frames are checked against the bound OpenSim's
//   accuracy allows (5 degrees, 25 mm), which a wrong basin or a wrong model
//   would exceed, and the largest differences are printed.
// - Peak knee flexion. OpenSim reports -58.2758 degrees at t = 0.0833 s
//   (frame 7), but at frame 8 it stopped 0.93 degree short: the minimum of its
//   own objective there is -58.598 degrees (lower objective by 4.3e-8, and
//   OpenSim's pose polishes into it). So the converged answer is -58.60
//   degrees at t = 0.1000 s; frame 7 agrees with OpenSim to 0.04 degree.
#include <gtest/gtest.h>

#include <cmath>

#include "core/io/storage.h"
#include "support/test_paths.h"
#include "tools/ik/ik_results.h"
#include "tools/ik/ik_settings.h"
#include "tools/ik/ik_solver.h"
#include "tools/ik/ik_test_support.h"
#include "tools/ik/ik_tool.h"

namespace kinesim {
namespace {

const char* kCase = "leg39_ik";

struct IKRun {
  InverseKinematicsSettings settings;
  std::unique_ptr<Model> model;
  std::unique_ptr<InverseKinematicsSolver> solver;
  IKSolution solution;
  std::vector<std::vector<double>> opensim;  // OpenSim's poses, rad and m
  Table opensimErrors;
};

IKRun runCase(const std::string& outputName) {
  IKRun r;
  const std::string dir = test::copyReferenceCase(kCase, outputName);
  r.settings = readInverseKinematicsSettings(dir + "/leg39_swing_IK_Setup.xml");
  r.model = loadIKModel(r.settings);
  r.solver = std::make_unique<InverseKinematicsSolver>(*r.model, loadIKMarkers(r.settings), Table(),
                                                       r.settings);
  r.solution = r.solver->solve();
  const std::string os =
      test::getSharedPath(std::string("reference/") + kCase + "/opensim_results/");
  r.opensim = test::readPoses(readStorage(os + "leg39_swing_ik.sto"), r.model->getDescription());
  r.opensimErrors = readStorage(os + "leg39_IKTool_ik_marker_errors.sto");
  return r;
}

TEST(Leg39IK, ObjectiveNeverAboveOpenSims) {
  IKRun r = runCase("leg39_ik_objective");
  ASSERT_EQ(r.solution.frames.size(), 28u);
  ASSERT_EQ(r.opensim.size(), 28u);
  double worstMargin = -1, best = 0;
  for (size_t f = 0; f < 28; ++f) {
    const IKFrame& ours = r.solution.frames[f];
    const double jOurs = r.solver->calcObjective(ours.row, ours.coordinates);
    const double jOpenSim = r.solver->calcObjective(ours.row, r.opensim[f]);
    EXPECT_LE(jOurs, jOpenSim + 1e-9) << "frame " << f;
    worstMargin = std::max(worstMargin, jOurs - jOpenSim);
    best = std::min(best, jOurs - jOpenSim);
    EXPECT_TRUE(ours.report.converged) << "frame " << f;
  }
  std::printf("objective ours - OpenSim's: from %.3g to %.3g (OpenSim's is ~1e-5)\n", best,
              worstMargin);
}

TEST(Leg39IK, MarkerErrorsWithinOnePercentOfOpenSimsOrLower) {
  IKRun r = runCase("leg39_ik_errors");
  double worstRms = -1, worstMax = -1;
  for (int f = 0; f < 28; ++f) {
    const IKFrame& ours = r.solution.frames[f];
    const double rms = r.opensimErrors.getValue(f, 1), max = r.opensimErrors.getValue(f, 2);
    // OpenSim's file has 8 decimals; its console has all digits, the file is
    // enough at 1 %.
    EXPECT_LE(ours.rmsError, 1.01 * rms) << "frame " << f;
    EXPECT_LE(ours.maxError, 1.015 * max) << "frame " << f;
    worstRms = std::max(worstRms, ours.rmsError / rms - 1);
    worstMax = std::max(worstMax, ours.maxError / max - 1);
    EXPECT_NEAR(ours.totalSquaredError, 9 * ours.rmsError * ours.rmsError, 1e-15);
  }
  std::printf("largest relative excess over OpenSim: RMS %+.3f %%, max %+.3f %%\n", 100 * worstRms,
              100 * worstMax);
}

TEST(Leg39IK, OpenSimsSolutionPolishesIntoOurs) {
  IKRun r = runCase("leg39_ik_basin");
  const ModelDescription& m = r.model->getDescription();
  double worst = 0;
  for (int f = 0; f < 28; ++f) {
    const IKFrame polished = r.solver->solveFrame(f, r.opensim[f]);
    for (size_t c = 0; c < m.coordinates.size(); ++c) {
      const double d = std::fabs(test::toReportedUnits(
          m, c, polished.coordinates[c] - r.solution.frames[f].coordinates[c]));
      EXPECT_LT(d, 1e-5) << m.coordinates[c].name << " frame " << f;
      worst = std::max(worst, d);
    }
  }
  std::printf("OpenSim's solution, polished, differs from ours by at most %.3g (deg or mm)\n",
              worst);
}

TEST(Leg39IK, CoordinatesAgainstOpenSim) {
  IKRun r = runCase("leg39_ik_coordinates");
  const ModelDescription& m = r.model->getDescription();
  std::printf("largest |ours - OpenSim| per coordinate (deg or mm) over the 28 frames:\n");
  for (size_t c = 0; c < m.coordinates.size(); ++c) {
    double worst = 0;
    int at = 0;
    for (int f = 0; f < 28; ++f) {
      const double d =
          test::toReportedUnits(m, c, r.solution.frames[f].coordinates[c] - r.opensim[f][c]);
      if (std::fabs(d) > std::fabs(worst)) {
        worst = d;
        at = f;
      }
      const bool rotational = m.coordinates[c].motionType == MotionType::Rotational;
      EXPECT_LT(std::fabs(d), rotational ? 5.0 : 25.0) << m.coordinates[c].name << " frame " << f;
    }
    std::printf("  %-17s %+9.4f (frame %d)\n", m.coordinates[c].name.c_str(), worst, at);
  }
  // At the tutorial's frame (peak knee flexion) the joint angles agree to the
  // issue's tolerance.
  for (const char* name : {"hip_angle_r", "knee_angle_r", "ankle_angle_r"}) {
    const int c = m.findCoordinate(name);
    EXPECT_LT(std::fabs(test::toReportedUnits(
                  m, c, r.solution.frames[7].coordinates[c] - r.opensim[7][c])),
              0.05)
        << name;
  }
}

TEST(Leg39IK, PeakKneeFlexion) {
  IKRun r = runCase("leg39_ik_peak");
  const int knee = r.model->getDescription().findCoordinate("knee_angle_r");
  int peak = 0, peakOpenSim = 0;
  for (int f = 1; f < 28; ++f) {
    if (r.solution.frames[f].coordinates[knee] < r.solution.frames[peak].coordinates[knee])
      peak = f;
    if (r.opensim[f][knee] < r.opensim[peakOpenSim][knee]) peakOpenSim = f;
  }
  const auto deg = [](double rad) { return rad * 180 / SimTK::Pi; };
  const double ours = deg(r.solution.frames[peak].coordinates[knee]);
  // OpenSim's answer, from its file.
  EXPECT_EQ(peakOpenSim, 7);
  EXPECT_NEAR(deg(r.opensim[7][knee]), -58.27583382, 1e-7);
  // Ours: one frame later, 0.32 degree more flexed (see the header).
  EXPECT_EQ(peak, 8);
  EXPECT_NEAR(r.solution.frames[peak].time, 0.1, 1e-12);
  EXPECT_NEAR(ours, -58.598, 0.005);
  EXPECT_NEAR(deg(r.solution.frames[7].coordinates[knee]), -58.27583382, 0.05);
  // OpenSim stopped short at frame 8: its pose has the higher objective.
  EXPECT_LT(r.solver->calcObjective(8, r.solution.frames[8].coordinates),
            r.solver->calcObjective(8, r.opensim[8]) - 4e-8);
  EXPECT_NEAR(r.solution.frames[7].rmsError, 0.027121381367638208, 0.01 * 0.027121381367638208);
  std::printf(
      "peak knee flexion: ours %.4f deg at t = %.4f s (RMS there %.6f m); OpenSim "
      "%.4f deg at t = %.4f s (RMS %.6f m); ours at OpenSim's frame: %.4f deg, RMS %.6f m\n",
      ours, r.solution.frames[peak].time, r.solution.frames[peak].rmsError, deg(r.opensim[7][knee]),
      0.083333333, 0.027121381367638208, deg(r.solution.frames[7].coordinates[knee]),
      r.solution.frames[7].rmsError);
}

}  // namespace
}  // namespace kinesim
