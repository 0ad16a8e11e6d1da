// Inverse dynamics of leg39's swing (OpenSim's IK solution) against OpenSim
// 4.6's own results in ../shared/reference/leg39_id/: the three setups there
// (cutoff 6 Hz, 12 Hz, no filter) run unchanged.
//
// Tolerance: the issue's, 1 % of each column's peak magnitude at every row,
// ends included. With Simbody's spline fitter, the same filter and the file
// inertia of toes_r restored (tools/id/inertia_correction.h), agreement is
// close to the 8 decimals OpenSim prints; the largest difference per setup is
// printed and also held to a much tighter 1e-5 of the column peak so a
// regression shows long before the limit is reached.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/io/storage.h"
#include "core/io/table.h"
#include "support/test_paths.h"
#include "tools/id/id_settings.h"
#include "tools/id/inverse_dynamics.h"

namespace kinesim {
namespace {

const std::string kDir = "reference/leg39_id/";

struct Comparison {
  double worstFraction = 0;  // largest |ours - OpenSim| / column peak
  std::string worstColumn;
  int worstRow = -1;
  double worstTimeDifference = 0;
};

// Compares every column and row; fails on a different shape.
Comparison compareWithOpenSim(const Table& ours, const Table& reference, double tolerance) {
  Comparison c;
  EXPECT_EQ(ours.getLabels(), reference.getLabels());
  EXPECT_EQ(ours.getNumRows(), reference.getNumRows());
  if (ours.getLabels() != reference.getLabels() || ours.getNumRows() != reference.getNumRows())
    return c;
  for (int row = 0; row < ours.getNumRows(); ++row)
    c.worstTimeDifference =
        std::max(c.worstTimeDifference, std::fabs(ours.getTime(row) - reference.getTime(row)));
  for (int col = 0; col < ours.getNumColumns(); ++col) {
    double peak = 0;
    for (int row = 0; row < reference.getNumRows(); ++row)
      peak = std::max(peak, std::fabs(reference.getValue(row, col)));
    for (int row = 0; row < ours.getNumRows(); ++row) {
      const double d = std::fabs(ours.getValue(row, col) - reference.getValue(row, col));
      const double fraction = peak > 0 ? d / peak : d;
      EXPECT_LE(fraction, tolerance)
          << ours.getLabels()[col] << " row " << row << ": ours " << ours.getValue(row, col)
          << ", OpenSim " << reference.getValue(row, col) << ", peak " << peak;
      if (fraction > c.worstFraction) {
        c.worstFraction = fraction;
        c.worstColumn = ours.getLabels()[col];
        c.worstRow = row;
      }
    }
  }
  return c;
}

// The row of the IK motion's peak knee flexion (most negative knee angle).
double findPeakFlexionTime() {
  const Table ik = readStorage(test::getSharedPath(kDir + "leg39_swing_ik.sto"));
  const int col = ik.findColumnIndex("knee_angle_r");
  int best = 0;
  for (int row = 1; row < ik.getNumRows(); ++row)
    if (ik.getValue(row, col) < ik.getValue(best, col)) best = row;
  return ik.getTime(best);
}

double kneeMomentAt(const Table& forces, double time) {
  return forces.getValue(forces.findNearestRow(time),
                         forces.findColumnIndex("knee_angle_r_moment"));
}

struct IdSetup {
  const char* name;
  double openSimKneeMoment;  // at peak knee flexion, from the reference README
};

class Leg39Id : public ::testing::TestWithParam<IdSetup> {};

TEST_P(Leg39Id, MatchesOpenSim) {
  const IdSetup setup = GetParam();
  const std::string base = std::string("leg39_ID_") + setup.name;
  const InverseDynamicsSettings settings =
      readInverseDynamicsSettings(test::getSharedPath(kDir + base + "_Setup.xml"));
  const InverseDynamicsResults results = run(settings);
  const Table reference =
      readStorage(test::getSharedPath(kDir + "opensim_results/" + base + ".sto"));
  const Comparison c = compareWithOpenSim(results.generalizedForces, reference, 0.01);
  std::printf("%s: largest difference %.3g of the column peak (%s, row %d); times within %.2g s\n",
              setup.name, c.worstFraction, c.worstColumn.c_str(), c.worstRow,
              c.worstTimeDifference);
  EXPECT_LT(c.worstFraction, 1e-5) << "far inside the 1 % limit until now";
  EXPECT_LT(c.worstTimeDifference, 6e-9);  // OpenSim prints 8 decimals

  // The written file reads back as the same table.
  InverseDynamicsSettings out = settings;
  out.resultsDirectory = test::makeOutputDir("leg39_id_" + std::string(setup.name));
  const std::vector<std::string> written = writeInverseDynamicsResults(out, results);
  ASSERT_EQ(written.size(), 1u);
  const Table back = readStorage(written[0]);
  EXPECT_EQ(back.getName(), "Inverse Dynamics Generalized Forces");
  EXPECT_EQ(back.getMetadata("inDegrees"), "no");
  const Comparison again = compareWithOpenSim(back, reference, 0.01);
  EXPECT_LT(again.worstFraction, 1e-5);
  // Not required (a last-digit rounding difference would be fine), but worth
  // knowing: is the file OpenSim's, byte for byte?
  const bool identical =
      test::readFile(written[0]) ==
      test::readFile(test::getSharedPath(kDir + "opensim_results/" + base + ".sto"));
  std::printf("%s: written file byte-identical to OpenSim's: %s\n", setup.name,
              identical ? "yes" : "no");

  // The tutorial question: knee torque at peak knee flexion in swing.
  const double t = findPeakFlexionTime();
  const double knee = kneeMomentAt(results.generalizedForces, t);
  std::printf("%s: knee_angle_r_moment at peak knee flexion (t = %.8f): %.8f N m (OpenSim %.8f)\n",
              setup.name, t, knee, setup.openSimKneeMoment);
  double kneePeak = 0;
  const int kneeCol = reference.findColumnIndex("knee_angle_r_moment");
  for (int row = 0; row < reference.getNumRows(); ++row)
    kneePeak = std::max(kneePeak, std::fabs(reference.getValue(row, kneeCol)));
  EXPECT_NEAR(knee, setup.openSimKneeMoment, 0.01 * kneePeak);
  EXPECT_NEAR(knee, setup.openSimKneeMoment, 1e-4);
}

// The tutorial's question, answered: the knee torque at peak knee flexion in
// swing, with 6 Hz, 12 Hz and no filtering, printed together.
TEST(Leg39IdTutorial, KneeTorqueAtPeakKneeFlexion) {
  const double t = findPeakFlexionTime();
  const char* setups[] = {"lp6", "lp12", "nofilter"};
  const double openSim[] = {3.58666179, 6.62703002, -10.63750591};
  double ours[3];
  for (int k = 0; k < 3; ++k) {
    const InverseDynamicsResults r = run(readInverseDynamicsSettings(
        test::getSharedPath(kDir + "leg39_ID_" + setups[k] + "_Setup.xml")));
    ours[k] = kneeMomentAt(r.generalizedForces, t);
    EXPECT_NEAR(ours[k], openSim[k], 1e-4) << setups[k];
  }
  std::printf(
      "knee torque at peak knee flexion (t = %.4f s): 6 Hz %.4f N m, 12 Hz %.4f N m, "
      "no filter %.4f N m\n",
      t, ours[0], ours[1], ours[2]);
}

INSTANTIATE_TEST_SUITE_P(Setups, Leg39Id,
                         ::testing::Values(IdSetup{"lp6", 3.58666179}, IdSetup{"lp12", 6.62703002},
                                           IdSetup{"nofilter", -10.63750591}),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace kinesim
