// SimbodyAssemblerIK, the simbody_assembler method, on the short leg39 trial:
// it is set up as OpenSim sets up Simbody's Assembler (constraints held or
// weighted, locked coordinates with a task held, clamped ones bounded), and
// it never beats the fast method's converged objective.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "core/io/trc.h"
#include "core/model/osim_reader.h"
#include "support/test_paths.h"
#include "tools/ik/ik_assembler.h"
#include "tools/ik/ik_settings.h"
#include "tools/ik/ik_short_trial.h"
#include "tools/ik/ik_solver.h"

namespace kinesim {
namespace {

struct Short : test::ShortTrial {
  Short() : test::ShortTrial(IKSolverMethod::SimbodyAssembler) {}
};

TEST(IKAssembler, HardConstraintsHoldAndTheFastMethodIsNeverWorse) {
  Short s;
  s.settings.constraintWeight = InverseKinematicsSettings::kInfinity;
  InverseKinematicsSolver solver = s.makeSolver();
  EXPECT_EQ(solver.getMethod(), IKSolverMethod::SimbodyAssembler);
  EXPECT_EQ(solver.getAccuracy(), 1e-5);
  const IKSolution assembled = solver.solve();
  solver.setMethod(IKSolverMethod::Fast);
  const IKSolution fast = solver.solve();
  ASSERT_EQ(assembled.frames.size(), 14u);
  const ModelDescription& m = s.model->getDescription();
  for (size_t f = 0; f < 14; ++f) {
    const IKFrame& a = assembled.frames[f];
    // Simbody holds equality constraints to accuracy/10 (1e-6).
    for (double e : solver.calcConstraintErrors(a.row, a.coordinates))
      EXPECT_LT(std::fabs(e), 1e-6);
    // The fast method solves to rounding; the Assembler stops at 1e-5.
    EXPECT_LE(fast.frames[f].objective, a.objective + 1e-12) << "frame " << f;
    EXPECT_NEAR(a.objective, solver.calcObjective(a.row, a.coordinates), 1e-15);
    EXPECT_GT(a.report.evaluations, 0);
    // Clamped coordinates stay in their ranges.
    for (size_t c = 0; c < m.coordinates.size(); ++c)
      if (m.coordinates[c].clamped) {
        EXPECT_GE(a.coordinates[c], m.coordinates[c].rangeMin - 1e-12) << m.coordinates[c].name;
        EXPECT_LE(a.coordinates[c], m.coordinates[c].rangeMax + 1e-12) << m.coordinates[c].name;
      }
  }
}

TEST(IKAssembler, LockedCoordinateWithATaskIsHeldAndGoalsAreWeighted) {
  Short s;
  // pelvis_tilt is locked at 0 in leg39: with a task it is held exactly
  // (lockQ), whatever the task asks for.
  IKTask tilt;
  tilt.type = IKTaskType::Coordinate;
  tilt.name = "pelvis_tilt";
  tilt.weight = 1000;
  tilt.valueType = IKCoordinateValueType::ManualValue;
  tilt.value = 0.3;
  s.settings.tasks.push_back(tilt);
  // A stiff goal on a free coordinate pulls it to its value.
  IKTask ankle;
  ankle.type = IKTaskType::Coordinate;
  ankle.name = "ankle_angle_r";
  ankle.weight = 1e4;
  ankle.valueType = IKCoordinateValueType::ManualValue;
  ankle.value = 0.2;
  s.settings.tasks.push_back(ankle);
  InverseKinematicsSolver solver = s.makeSolver();
  const IKSolution sol = solver.solve();
  const ModelDescription& m = s.model->getDescription();
  const int c = m.findCoordinate("pelvis_tilt"), a = m.findCoordinate("ankle_angle_r");
  for (const IKFrame& f : sol.frames) {
    EXPECT_EQ(f.coordinates[c], m.coordinates[c].defaultValue);
    EXPECT_NEAR(f.coordinates[a], 0.2, 2e-3);
  }
  // The assembler's own count of free q's: 14 coordinates, pelvis_tilt held.
  SimbodyAssemblerIK direct(*s.model, solver.getProblem(), 1e-5, 0);
  EXPECT_EQ(direct.getNumFreeQs(), 13);
}

TEST(IKAssembler, BadAccuracyIsRefused) {
  const Short s;
  InverseKinematicsSolver solver = s.makeSolver();
  EXPECT_THROW(solver.setAccuracy(0), Error);
  EXPECT_THROW(solver.setAccuracy(std::nan("")), Error);
  EXPECT_EQ(solver.getAccuracy(), 1e-5);
}

}  // namespace
}  // namespace kinesim
