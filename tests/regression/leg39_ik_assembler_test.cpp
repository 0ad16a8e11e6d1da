// The "simbody_assembler" IK method (Simbody's own Assembler, Debian's
// Simbody 3.7, set up as OpenSim sets it up) on the leg39 swing, against
// OpenSim 4.6's run of the tutorial setup (../shared/reference/leg39_ik and
// leg39_ik_short).
//
// OpenSim stops each frame at accuracy 1e-5 in a flat valley of the
// objective, so its coordinates differ from the true minimum (the default
// fast method's answer) by up to several degrees (leg39_ik_test.cpp). This
// method follows OpenSim's optimizer path instead; the largest differences
// per coordinate are printed.
#include <gtest/gtest.h>

#include <cmath>

#include "core/io/storage.h"
#include "support/test_paths.h"
#include "tools/ik/ik_settings.h"
#include "tools/ik/ik_solver.h"
#include "tools/ik/ik_test_support.h"
#include "tools/ik/ik_tool.h"

namespace kinesim {
namespace {

struct AssemblerRun {
  InverseKinematicsSettings settings;
  std::unique_ptr<Model> model;
  std::unique_ptr<InverseKinematicsSolver> solver;
  IKSolution solution;
  std::vector<std::vector<double>> opensim;
  Table opensimErrors;
};

AssemblerRun runCase(const std::string& caseDir, const std::string& setupName,
                     const std::string& motionName, const std::string& outputName,
                     double constraintWeight) {
  AssemblerRun r;
  const std::string dir = test::copyReferenceCase(caseDir, outputName);
  test::LogCapture quiet;  // the setup's empty time_range warns
  r.settings = readInverseKinematicsSettings(dir + "/" + setupName);
  r.settings.solver = IKSolverMethod::SimbodyAssembler;
  r.settings.constraintWeight = constraintWeight;
  r.model = loadIKModel(r.settings);
  r.solver = std::make_unique<InverseKinematicsSolver>(*r.model, loadIKMarkers(r.settings), Table(),
                                                       r.settings);
  EXPECT_EQ(r.solver->getMethod(), IKSolverMethod::SimbodyAssembler);
  r.solution = r.solver->solve();
  const std::string os = test::getSharedPath("reference/" + caseDir + "/opensim_results/");
  r.opensim = test::readPoses(readStorage(os + motionName), r.model->getDescription());
  r.opensimErrors = readStorage(os + "leg39_IKTool_ik_marker_errors.sto");
  return r;
}

// The largest |ours − OpenSim's| per coordinate (deg or mm), printed.
std::vector<double> printDifferences(const AssemblerRun& r, const char* label) {
  const ModelDescription& m = r.model->getDescription();
  std::vector<double> worst(m.coordinates.size(), 0.0);
  std::printf("%s: largest |simbody_assembler - OpenSim| per coordinate (deg or mm):\n", label);
  for (size_t c = 0; c < m.coordinates.size(); ++c) {
    int at = 0;
    for (size_t f = 0; f < r.solution.frames.size(); ++f) {
      const double d = std::fabs(
          test::toReportedUnits(m, c, r.solution.frames[f].coordinates[c] - r.opensim[f][c]));
      if (d > worst[c]) {
        worst[c] = d;
        at = static_cast<int>(f);
      }
    }
    std::printf("  %-17s %10.5f (frame %d)\n", m.coordinates[c].name.c_str(), worst[c], at);
  }
  return worst;
}

// The finding: Simbody's Assembler with the constraints held hard (IPOPT)
// reproduces OpenSim 4.6's output for the tutorial setup in every frame and
// coordinate (measured: at most 3e-5 mm, below 1e-5 degree), although that setup
// says constraint_weight 20. OpenSim's weight-20 output is feasible to ~3e-7
// and its objective equals the hard-constraint one to ~1e-12, so its run
// held the constraints hard (leg39_ik_infinity_test.cpp checks the same from
// the other side); the 0.05 degree / 0.05 mm criterion is met this
// way, and 1e-3 is asserted to show it is a reproduction, not a near miss.
TEST(Leg39IKAssembler, HardConstraintsReproduceOpenSimsOutput) {
  for (const bool shortTrial : {false, true}) {
    AssemblerRun r =
        shortTrial ? runCase("leg39_ik_short", "leg39_swing_short_IK_Setup.xml",
                             "leg39_swing_short_ik.sto", "leg39_ik_short_assembler_infinity",
                             InverseKinematicsSettings::kInfinity)
                   : runCase("leg39_ik", "leg39_swing_IK_Setup.xml", "leg39_swing_ik.sto",
                             "leg39_ik_assembler_infinity", InverseKinematicsSettings::kInfinity);
    ASSERT_EQ(r.solution.frames.size(), shortTrial ? 14u : 28u);
    ASSERT_EQ(r.opensim.size(), r.solution.frames.size());
    const ModelDescription& m = r.model->getDescription();
    const std::vector<double> worst =
        printDifferences(r, shortTrial ? "leg39_ik_short, Infinity" : "leg39_ik, Infinity");
    for (size_t c = 0; c < m.coordinates.size(); ++c) {
      EXPECT_LT(worst[c], 0.05) << m.coordinates[c].name;
      EXPECT_LT(worst[c], 1e-3) << m.coordinates[c].name;
    }
    double worstObjective = 0, worstRms = 0;
    for (size_t f = 0; f < r.solution.frames.size(); ++f) {
      const IKFrame& ours = r.solution.frames[f];
      const double jOpenSim = r.solver->calcObjective(ours.row, r.opensim[f]);
      EXPECT_LE(ours.objective, jOpenSim + 1e-9) << "frame " << f;
      worstObjective = std::max(worstObjective, std::fabs(ours.objective - jOpenSim));
      // OpenSim's error file has 8 decimals.
      const double rms = r.opensimErrors.getValue(static_cast<int>(f), 1);
      EXPECT_NEAR(ours.rmsError, rms, 1e-7) << "frame " << f;
      worstRms = std::max(worstRms, std::fabs(ours.rmsError - rms));
    }
    std::printf("  objective |ours - OpenSim's| at most %.3g, RMS marker error at most %.3g m\n",
                worstObjective, worstRms);
  }
}

// The tutorial setup as written (weight 20: L-BFGS-B on a penalty): Simbody
// 3.7's optimizer stops in the flat valley at other points than OpenSim's
// run, up to 117 mm of pelvis_tx and 22 degrees of knee in frame 0 (numbers
// printed; recorded in docs/performance.md and the IK notes). No agreement
// is claimed; what must hold is that the fast method's converged objective
// is never above the Assembler's.
TEST(Leg39IKAssembler, WeightTwentyStopsWhereSimbodyStops) {
  AssemblerRun r = runCase("leg39_ik", "leg39_swing_IK_Setup.xml", "leg39_swing_ik.sto",
                           "leg39_ik_assembler_w20", 20);
  ASSERT_EQ(r.solution.frames.size(), 28u);
  printDifferences(r, "leg39_ik, weight 20");
  r.solver->setMethod(IKSolverMethod::Fast);
  const IKSolution fast = r.solver->solve();
  double worstExcess = 0;
  for (size_t f = 0; f < 28; ++f) {
    EXPECT_LE(fast.frames[f].objective, r.solution.frames[f].objective + 1e-12) << "frame " << f;
    worstExcess = std::max(worstExcess, r.solution.frames[f].objective - fast.frames[f].objective);
  }
  std::printf("  the Assembler's objective exceeds the fast method's by up to %.3g\n", worstExcess);
}

}  // namespace
}  // namespace kinesim
