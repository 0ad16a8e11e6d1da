// Inverse dynamics on Kinesim's own IK solution of the leg39 swing agrees
// with OpenSim's inverse dynamics on OpenSim's IK solution, within the
// issue's tolerance (1 % of each column's peak at every row, ends included),
// for the three ID setups of ../shared/reference/leg39_id/.
//
// Our IK runs in memory on ../shared/reference/leg39_ik's setup, with the
// solver that reproduces OpenSim's IK output (Simbody's Assembler with the
// constraints held exactly: tests/regression/leg39_ik_assembler_test.cpp
// shows OpenSim 4.6's output for this setup is that solution). Kinesim's
// default fast solver reaches a lower objective in a flat valley of the
// problem, 3 degrees away in places; ID on it is printed, not compared. Its motion
// goes through the .sto text format (8 decimals, as kinesim-cmd would write
// and read it) before ID, so the times carry the same rounding as OpenSim's
// file and the filter's resampling happens the same way.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/io/storage.h"
#include "core/model/osim_reader.h"
#include "support/test_paths.h"
#include "tools/id/id_settings.h"
#include "tools/id/inverse_dynamics.h"

#if HAVE_KINESIM_TOOL_IK && __has_include("tools/ik/ik_tool.h")
#include "tools/ik/ik_settings.h"
#include "tools/ik/ik_tool.h"
#define KINESIM_ID_TEST_HAS_IK 1
#else
#define KINESIM_ID_TEST_HAS_IK 0
#endif

namespace kinesim {
namespace {

// Largest |ours - OpenSim| / peak over all columns and rows, and where.
double worstFraction(const Table& ours, const Table& reference, std::string* where) {
  double worst = 0;
  for (int col = 0; col < reference.getNumColumns(); ++col) {
    const int mine = ours.findColumnIndex(reference.getLabels()[col]);
    EXPECT_GE(mine, 0) << reference.getLabels()[col];
    if (mine < 0) continue;
    double peak = 0;
    for (int row = 0; row < reference.getNumRows(); ++row)
      peak = std::max(peak, std::fabs(reference.getValue(row, col)));
    for (int row = 0; row < reference.getNumRows(); ++row) {
      const double f = std::fabs(ours.getValue(row, mine) - reference.getValue(row, col)) / peak;
      if (f > worst) {
        worst = f;
        *where = reference.getLabels()[col] + " row " + std::to_string(row);
      }
    }
  }
  return worst;
}

TEST(Leg39IdOnOwnIk, AgreesWithOpenSimsIdOnOpenSimsIk) {
#if !KINESIM_ID_TEST_HAS_IK
  GTEST_SKIP() << "the IK tool (tools/ik/ik_tool.h) is not built yet";
#else
  InverseKinematicsSettings ik = readInverseKinematicsSettings(
      test::getSharedPath("reference/leg39_ik/leg39_swing_IK_Setup.xml"));
  ik.solver = IKSolverMethod::SimbodyAssembler;
  ik.constraintWeight = SimTK::Infinity;
  const InverseKinematicsResults ikResults = run(ik);
  // Through the file format, as the command line passes it on.
  const Table ourMotion = parseStorage(formatStorage(ikResults.coordinates), "our_ik.sto");
  ASSERT_EQ(ourMotion.getNumRows(), 28);

  // ID differentiates the motion twice, so it can only agree if the IK
  // does: compare the motions first and say so plainly when they differ.
  const Table openSimMotion =
      readStorage(test::getSharedPath("reference/leg39_id/leg39_swing_ik.sto"));
  double ikWorst = 0;
  std::string ikWhere;
  for (int col = 0; col < openSimMotion.getNumColumns(); ++col) {
    const int mine = ourMotion.findColumnIndex(openSimMotion.getLabels()[col]);
    ASSERT_GE(mine, 0) << openSimMotion.getLabels()[col];
    for (int row = 0; row < openSimMotion.getNumRows(); ++row) {
      const double d = std::fabs(ourMotion.getValue(row, mine) - openSimMotion.getValue(row, col));
      if (d > ikWorst) {
        ikWorst = d;
        ikWhere = openSimMotion.getLabels()[col] + " row " + std::to_string(row);
      }
    }
  }
  std::printf("our IK vs OpenSim's IK: largest difference %.3g (deg or m; %s)\n", ikWorst,
              ikWhere.c_str());
  // ID differentiates twice: it can only agree if the motions do.
  ASSERT_LT(ikWorst, 1e-4) << ikWhere;

  // The default fast solver's motion, for the record.
  InverseKinematicsSettings fastIk = ik;
  fastIk.solver = IKSolverMethod::Fast;
  fastIk.constraintWeight = 20;
  const Table fastMotion = parseStorage(formatStorage(run(fastIk).coordinates), "our_fast_ik.sto");

  OsimReadOptions o;
  o.findMeshes = false;
  o.logWarnings = false;
  const auto model = loadModel(test::getSharedPath("reference/leg39_id/leg39.osim"), o);
  for (const char* setup : {"lp6", "lp12", "nofilter"}) {
    const std::string base = std::string("reference/leg39_id/leg39_ID_") + setup;
    const InverseDynamicsSettings s =
        readInverseDynamicsSettings(test::getSharedPath(base + "_Setup.xml"));
    const Table reference = readStorage(test::getSharedPath(
        std::string("reference/leg39_id/opensim_results/leg39_ID_") + setup + ".sto"));
    const InverseDynamicsResults r = run(s, *model, ourMotion);
    ASSERT_EQ(r.generalizedForces.getNumRows(), reference.getNumRows()) << setup;
    for (int row = 0; row < reference.getNumRows(); ++row)
      EXPECT_NEAR(r.generalizedForces.getTime(row), reference.getTime(row), 1e-8) << row;
    std::string where;
    const double worst = worstFraction(r.generalizedForces, reference, &where);
    std::printf("ID on our IK, %s: largest difference from OpenSim %.3g of the column peak (%s)\n",
                setup, worst, where.c_str());
    EXPECT_LT(worst, 0.01) << setup << ": " << where;

    const InverseDynamicsResults fast = run(s, *model, fastMotion);
    std::string fastWhere;
    const double fastWorst = worstFraction(fast.generalizedForces, reference, &fastWhere);
    std::printf("  (ID on our fast IK, %s: %.3g of the column peak at %s)\n", setup, fastWorst,
                fastWhere.c_str());
  }
#endif
}

}  // namespace
}  // namespace kinesim
