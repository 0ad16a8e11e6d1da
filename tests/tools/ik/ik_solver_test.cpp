// InverseKinematicsSolver as the GUI uses it: frames chosen by OpenSim's
// nearest-row rule, the fast re-solve entry point (new weights, tasks on and
// off, another constraint weight) without re-reading files, determinism,
// progress and cancellation.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "core/io/trc.h"
#include "core/model/model.h"
#include "core/model/osim_reader.h"
#include "support/test_paths.h"
#include "tools/ik/ik_settings.h"
#include "tools/ik/ik_short_trial.h"
#include "tools/ik/ik_solver.h"

namespace kinesim {
namespace {

struct Short : test::ShortTrial {
  Short() : test::ShortTrial() {}
};

double maxDifference(const IKSolution& a, const IKSolution& b) {
  double worst = 0;
  for (size_t f = 0; f < a.frames.size(); ++f)
    for (size_t c = 0; c < a.frames[f].coordinates.size(); ++c)
      worst = std::max(worst, std::fabs(a.frames[f].coordinates[c] - b.frames[f].coordinates[c]));
  return worst;
}

TEST(IKSolver, SolvesEveryFrameOfTheFile) {
  const Short s;
  InverseKinematicsSolver solver = s.makeSolver();
  EXPECT_EQ(solver.getFirstRow(), 0);
  EXPECT_EQ(solver.getLastRow(), 13);
  const IKSolution sol = solver.solve();
  ASSERT_EQ(sol.frames.size(), 14u);
  EXPECT_EQ(sol.markerNames.size(), 9u);
  for (const IKFrame& f : sol.frames) {
    EXPECT_TRUE(f.report.converged) << "frame " << f.row;
    EXPECT_EQ(f.coordinates.size(), 14u);
    EXPECT_EQ(f.markerLocations.size(), 9u);
    EXPECT_GT(f.rmsError, 0);
    EXPECT_EQ(sol.markerNames[f.worstMarker], "R.Heel");
  }
  EXPECT_NEAR(sol.frames[2].time, 0.0, 1e-12);
}

TEST(IKSolver, TimeRangePicksTheNearestRows) {
  const Short s;
  InverseKinematicsSolver solver = s.makeSolver();
  // Rows are 1/60 s apart from -0.033333333: 0.01 is nearest row 3
  // (0.016666667), 0.09 nearest row 7 (0.083333333).
  solver.setTimeRange(0.01, 0.09);
  EXPECT_EQ(solver.getFirstRow(), 3);
  EXPECT_EQ(solver.getLastRow(), 7);
  EXPECT_EQ(solver.solve().frames.size(), 5u);
  // A range beyond the data is cut to it; one missing the data, or reversed,
  // is an error.
  solver.setTimeRange(-5, 5);
  EXPECT_EQ(solver.getNumFrames(), 14);
  EXPECT_THROW(solver.setTimeRange(1, 2), Error);
  EXPECT_THROW(solver.setTimeRange(0.1, 0.05), Error);
}

TEST(IKSolver, ReSolvesWithNewWeightsWithoutReadingFiles) {
  const Short s;
  InverseKinematicsSolver solver = s.makeSolver();
  const IKSolution first = solver.solve();
  // The weights exercise: the toe tip from 100 to 1 changes the fit.
  solver.setTaskWeight(IKTaskType::Marker, "R.Toe.Tip", 1);
  const IKSolution lighter = solver.solve();
  EXPECT_GT(std::fabs(lighter.frames[7].rmsError - first.frames[7].rmsError), 1e-4);
  // Back to 100: exactly the first result (each solve starts afresh).
  solver.setTaskWeight(IKTaskType::Marker, "R.Toe.Tip", 100);
  EXPECT_EQ(maxDifference(solver.solve(), first), 0.0);
  // A task switched off leaves its marker out.
  solver.setTaskApplied(IKTaskType::Marker, "R.Heel", false);
  EXPECT_EQ(solver.solve().markerNames.size(), 8u);
  solver.setTaskApplied(IKTaskType::Marker, "R.Heel", true);
  // A new coordinate task, and the constraint weight.
  solver.setTaskWeight(IKTaskType::Coordinate, "ankle_angle_r", 1);
  EXPECT_EQ(solver.getProblem().coordinateGoals.size(), 1u);
  solver.setConstraintWeight(SimTK::Infinity);
  EXPECT_TRUE(std::isinf(solver.getConstraintWeight()));
  EXPECT_EQ(solver.solve().frames.size(), 14u);
  // A bad weight is refused and changes nothing.
  EXPECT_THROW(solver.setTaskWeight(IKTaskType::Marker, "R.Heel", -1), Error);
  EXPECT_THROW(solver.setConstraintWeight(-1), Error);
  EXPECT_TRUE(std::isinf(solver.getConstraintWeight()));
}

TEST(IKSolver, ReportsProgressAndCanBeCancelled) {
  const Short s;
  InverseKinematicsSolver solver = s.makeSolver();
  std::vector<double> fractions;
  std::string lastStatus;
  solver.solve([&](double f, const std::string& status) {
    fractions.push_back(f);
    lastStatus = status;
    return true;
  });
  ASSERT_EQ(fractions.size(), 14u);
  EXPECT_EQ(fractions.back(), 1.0);
  EXPECT_EQ(lastStatus, "frame 14 of 14");
  int calls = 0;
  try {
    solver.solve([&](double, const std::string&) { return ++calls < 3; });
    FAIL() << "cancel must throw";
  } catch (const Cancelled& e) {
    EXPECT_NE(std::string(e.what()).find("frame 3 of 14"), std::string::npos) << e.what();
  }
}

TEST(IKSolver, ObjectiveOfAnyPoseForComparisons) {
  const Short s;
  InverseKinematicsSolver solver = s.makeSolver();
  const IKSolution sol = solver.solve();
  for (const IKFrame& f : sol.frames) {
    EXPECT_NEAR(solver.calcObjective(f.row, f.coordinates), f.objective, 1e-18);
    // Moving away from the solution makes it worse.
    std::vector<double> q = f.coordinates;
    q[5] += 1e-3;
    EXPECT_GT(solver.calcObjective(f.row, q), f.objective);
  }
}

}  // namespace
}  // namespace kinesim
