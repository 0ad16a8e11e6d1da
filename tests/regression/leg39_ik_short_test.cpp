// The 14-frame short trial (../shared/reference/leg39_ik_short) through the
// command path, against OpenSim with the same checks as the full trial (see
// leg39_ik_test.cpp for why coordinates are bounded the way they are), and
// against our own full trial: as in OpenSim, the short trial is the first 14
// frames of the full one.
#include <gtest/gtest.h>

#include <cmath>

#include "core/io/storage.h"
#include "support/test_paths.h"
#include "tools/ik/ik_command.h"
#include "tools/ik/ik_settings.h"
#include "tools/ik/ik_solver.h"
#include "tools/ik/ik_test_support.h"
#include "tools/ik/ik_tool.h"

namespace kinesim {
namespace {

TEST(Leg39IKShort, MatchesOpenSimAndTheFullTrial) {
  const std::string dir = test::copyReferenceCase("leg39_ik_short", "leg39_ik_short");
  const std::string setup = dir + "/leg39_swing_short_IK_Setup.xml";
  ASSERT_EQ(runInverseKinematicsFromSetup(setup), 0);
  const InverseKinematicsSettings settings = readInverseKinematicsSettings(setup);
  const std::unique_ptr<Model> model = loadIKModel(settings);
  const ModelDescription& m = model->getDescription();
  InverseKinematicsSolver solver(*model, loadIKMarkers(settings), Table(), settings);

  // What the command wrote.
  const Table written = readStorage(dir + "/leg39_swing_short_ik.sto");
  const Table writtenErrors = readStorage(dir + "/leg39_IKTool_ik_marker_errors.sto");
  ASSERT_EQ(written.getNumRows(), 14);
  const std::vector<std::vector<double>> ours = test::readPoses(written, m);
  const std::string os = test::getSharedPath("reference/leg39_ik_short/opensim_results/");
  const std::vector<std::vector<double>> opensim =
      test::readPoses(readStorage(os + "leg39_swing_short_ik.sto"), m);
  const Table opensimErrors = readStorage(os + "leg39_IKTool_ik_marker_errors.sto");

  double margin = -1;
  for (int f = 0; f < 14; ++f) {
    // The file holds 8 decimals (degrees, metres): evaluate the objective at
    // the full-precision solution and at OpenSim's file values.
    const IKFrame polished = solver.solveFrame(f, ours[f]);
    const double jOurs = polished.objective;
    const double jOpenSim = solver.calcObjective(f, opensim[f]);
    EXPECT_LE(jOurs, jOpenSim + 1e-9) << "frame " << f;
    margin = std::max(margin, jOurs - jOpenSim);
    // The written pose is that solution, to the file's precision.
    for (size_t c = 0; c < m.coordinates.size(); ++c) {
      EXPECT_LT(std::fabs(test::toReportedUnits(m, c, polished.coordinates[c] - ours[f][c])), 1e-5);
      const bool rotational = m.coordinates[c].motionType == MotionType::Rotational;
      EXPECT_LT(std::fabs(test::toReportedUnits(m, c, ours[f][c] - opensim[f][c])),
                rotational ? 5.0 : 25.0);
    }
    EXPECT_LE(writtenErrors.getValue(f, 1), 1.01 * opensimErrors.getValue(f, 1) + 1e-8);
    EXPECT_LE(writtenErrors.getValue(f, 2), 1.015 * opensimErrors.getValue(f, 2) + 1e-8);
  }
  std::printf("short trial: objective ours - OpenSim's at most %.3g\n", margin);

  // The first 14 frames of the full trial, solved by us, are the same.
  const std::string full = test::copyReferenceCase("leg39_ik", "leg39_ik_short_vs_full");
  const InverseKinematicsSettings fullSettings =
      readInverseKinematicsSettings(full + "/leg39_swing_IK_Setup.xml");
  InverseKinematicsSolver fullSolver(*model, loadIKMarkers(fullSettings), Table(), fullSettings);
  const IKSolution fullSolution = fullSolver.solve();
  const IKSolution shortSolution = solver.solve();
  double worst = 0;
  for (int f = 0; f < 14; ++f)
    for (size_t c = 0; c < m.coordinates.size(); ++c)
      worst = std::max(worst, std::fabs(fullSolution.frames[f].coordinates[c] -
                                        shortSolution.frames[f].coordinates[c]));
  EXPECT_LT(worst, 1e-12);
  // ... and OpenSim's are the same too (its README says so).
  const std::vector<std::vector<double>> opensimFull = test::readPoses(
      readStorage(test::getSharedPath("reference/leg39_ik/opensim_results/leg39_swing_ik.sto")), m);
  for (int f = 0; f < 14; ++f)
    for (size_t c = 0; c < m.coordinates.size(); ++c) EXPECT_EQ(opensimFull[f][c], opensim[f][c]);
}

}  // namespace
}  // namespace kinesim
