// How much leg39's toes_r inertia matters for inverse dynamics.
//
// The file gives toes_r the central inertia (0, 0, 0.00090462), which breaks
// the triangle inequality. OpenSim's release build uses it as given; Debian's
// Simbody rejects it, so core/model/model.cpp builds the body with Ixx = Iyy
// = 0.00045231 instead. The inverse dynamics tool restores the file's
// inertia exactly with a correction term (tools/id/inertia_correction.h).
// This test measures each column's difference from OpenSim with and without
// that correction, as a fraction of the column's peak, and prints them.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/io/storage.h"
#include "core/model/osim_reader.h"
#include "support/test_paths.h"
#include "tools/id/id_settings.h"
#include "tools/id/inverse_dynamics.h"

namespace kinesim {
namespace {

const std::string kDir = "reference/leg39_id/";

// Largest |ours - OpenSim| / peak per column.
std::vector<double> columnFractions(const Table& ours, const Table& reference) {
  std::vector<double> out(ours.getNumColumns(), 0);
  for (int col = 0; col < ours.getNumColumns(); ++col) {
    double peak = 0;
    for (int row = 0; row < reference.getNumRows(); ++row)
      peak = std::max(peak, std::fabs(reference.getValue(row, col)));
    for (int row = 0; row < ours.getNumRows(); ++row)
      out[col] = std::max(out[col],
                          std::fabs(ours.getValue(row, col) - reference.getValue(row, col)) / peak);
  }
  return out;
}

TEST(Leg39IdToesInertia, CorrectionRestoresOpenSimsMtpAndSubtalarMoments) {
  OsimReadOptions o;
  o.findMeshes = false;
  o.logWarnings = false;
  const auto model = loadModel(test::getSharedPath(kDir + "leg39.osim"), o);
  const Table motion = readStorage(test::getSharedPath(kDir + "leg39_swing_ik.sto"));
  std::printf("%-26s %14s %14s\n", "column (fraction of peak)", "as built", "corrected");
  for (const char* setup : {"lp6", "lp12", "nofilter"}) {
    const std::string base = std::string("leg39_ID_") + setup;
    const InverseDynamicsSettings s =
        readInverseDynamicsSettings(test::getSharedPath(kDir + base + "_Setup.xml"));
    const Table reference =
        readStorage(test::getSharedPath(kDir + "opensim_results/" + base + ".sto"));
    InverseDynamicsSolverOptions off;
    off.restoreFileInertias = false;
    const InverseDynamicsResults built = run(s, *model, motion, {}, off);
    const InverseDynamicsResults fixed = run(s, *model, motion);
    EXPECT_TRUE(built.correctedBodies.empty());
    ASSERT_EQ(fixed.correctedBodies, std::vector<std::string>{"toes_r"});
    const std::vector<double> a = columnFractions(built.generalizedForces, reference);
    const std::vector<double> b = columnFractions(fixed.generalizedForces, reference);
    std::printf("%s:\n", setup);
    double worstBuilt = 0, worstFixed = 0;
    for (size_t c = 0; c < a.size(); ++c) {
      const std::string& label = reference.getLabels()[c];
      if (a[c] > 1e-6) std::printf("  %-24s %14.3g %14.3g\n", label.c_str(), a[c], b[c]);
      worstBuilt = std::max(worstBuilt, a[c]);
      worstFixed = std::max(worstFixed, b[c]);
    }
    std::printf("  %-24s %14.3g %14.3g\n", "largest", worstBuilt, worstFixed);
    EXPECT_LT(worstFixed, 1e-5);
    // The correction only ever brings us closer to OpenSim.
    EXPECT_LE(worstFixed, worstBuilt);
  }
}

}  // namespace
}  // namespace kinesim
