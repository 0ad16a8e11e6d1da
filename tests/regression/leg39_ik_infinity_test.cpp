// The leg39 swing with constraint_weight Infinity: the couplers and locks
// hold exactly (dependent coordinates computed from knee_angle_r, locked ones
// at 0).
//
// There is no OpenSim run with Infinity, so what it is compared against:
// - The constraints themselves: coupler errors below 1e-8 (they are ~1e-16)
//   and locked coordinates exactly at their lock value.
// - The objective against OpenSim's weight-20 solution made feasible
//   (dependents recomputed from its knee angle, locks at 0): any feasible pose
//   is a candidate for the constrained problem, so ours must be no higher
//   (+1e-9). OpenSim's weight-20 output is in fact feasible to ~3e-7 already
//   and is a stationary point of the constrained problem to OpenSim's
//   accuracy (reduced gradient <= 1.2e-5): checked below, as the evidence
//   that OpenSim held these constraints hard in that run.
// - A penalty solve with a stiff finite weight (1e6), a different code path
//   that must approach the same limit (within 1e-4 degree / mm).
// - OpenSim's marker errors (RMS within 1 %, max within 1.5 %, as for
//   weight 20) and coordinates (the same valley bound, printed).
#include <gtest/gtest.h>

#include <cmath>

#include "core/io/storage.h"
#include "support/test_paths.h"
#include "tools/ik/ik_objective.h"
#include "tools/ik/ik_settings.h"
#include "tools/ik/ik_solver.h"
#include "tools/ik/ik_test_support.h"
#include "tools/ik/ik_tool.h"

namespace kinesim {
namespace {

struct InfinityRun {
  InverseKinematicsSettings settings;
  std::unique_ptr<Model> model;
  std::unique_ptr<InverseKinematicsSolver> solver;
  IKSolution solution;
  std::vector<std::vector<double>> opensim;
  Table opensimErrors;
  InfinityRun() {
    const std::string dir = test::copyReferenceCase("leg39_ik", "leg39_ik_infinity");
    settings = readInverseKinematicsSettings(dir + "/leg39_swing_IK_Setup.xml");
    settings.constraintWeight = InverseKinematicsSettings::kInfinity;
    model = loadIKModel(settings);
    solver = std::make_unique<InverseKinematicsSolver>(*model, loadIKMarkers(settings), Table(),
                                                       settings);
    solution = solver->solve();
    const std::string os = test::getSharedPath("reference/leg39_ik/opensim_results/");
    opensim = test::readPoses(readStorage(os + "leg39_swing_ik.sto"), model->getDescription());
    opensimErrors = readStorage(os + "leg39_IKTool_ik_marker_errors.sto");
  }
};

TEST(Leg39IKInfinity, CouplersAndLocksHoldExactly) {
  const InfinityRun r;
  const ModelDescription& m = r.model->getDescription();
  double worst = 0;
  for (const IKFrame& f : r.solution.frames) {
    EXPECT_TRUE(f.report.converged);
    for (const CouplerDescription& cp : m.couplers) {
      const double x = f.coordinates[cp.independentCoordinates[0]];
      const double c =
          cp.scaleFactor * cp.function->calcValue(&x) - f.coordinates[cp.dependentCoordinate];
      EXPECT_LT(std::fabs(c), 1e-8) << cp.name << " frame " << f.row;
      worst = std::max(worst, std::fabs(c));
    }
    for (const char* locked : {"pelvis_tilt", "subtalar_angle_r", "mtp_angle_r"})
      EXPECT_EQ(f.coordinates[m.findCoordinate(locked)], 0.0) << locked;
  }
  std::printf("largest coupler error: %.3g\n", worst);
}

TEST(Leg39IKInfinity, ObjectiveNoHigherThanAtOpenSimsPoseMadeFeasible) {
  InfinityRun r;
  InverseKinematicsObjective feasible(*r.model, r.solver->getProblem());
  std::vector<double> x(feasible.getNumVariables()), q(r.model->getNumCoordinates());
  double worst = -1, worstFeasibility = 0;
  for (int f = 0; f < 28; ++f) {
    feasible.extractVariables(r.opensim[f].data(), x.data());
    feasible.expandVariables(x.data(), q.data());
    for (size_t c = 0; c < q.size(); ++c)
      worstFeasibility = std::max(worstFeasibility, std::fabs(q[c] - r.opensim[f][c]));
    const double jOurs = r.solver->calcObjective(f, r.solution.frames[f].coordinates);
    const double jOpenSim = r.solver->calcObjective(f, q);
    EXPECT_LE(jOurs, jOpenSim + 1e-9) << "frame " << f;
    worst = std::max(worst, jOurs - jOpenSim);
  }
  // OpenSim's weight-20 output already satisfies the constraints.
  EXPECT_LT(worstFeasibility, 1e-6);
  std::printf(
      "objective ours - OpenSim's (made feasible): at most %.3g; OpenSim's pose moved "
      "by at most %.3g to be feasible\n",
      worst, worstFeasibility);
}

TEST(Leg39IKInfinity, OpenSimStoppedAtItsAccuracyOnTheConstrainedProblem) {
  InfinityRun r;
  InverseKinematicsObjective f(*r.model, r.solver->getProblem());
  const int n = f.getNumVariables(), m = f.getNumResiduals();
  std::vector<double> x(n), r0(m), J(m * n);
  std::vector<SimTK::Vec3> observed(r.solver->getProblem().markers.size());
  double worst = 0;
  for (int row = 0; row < 28; ++row) {
    for (size_t k = 0; k < observed.size(); ++k) {
      const Vec3d& p =
          r.solver->getMarkerData().positions[row][r.solver->getProblem().markers[k].fileColumn];
      observed[k] = SimTK::Vec3(p[0], p[1], p[2]);
    }
    const double t = r.solver->getMarkerData().times[row];
    f.setFrame(t, t, observed.data());
    f.extractVariables(r.opensim[row].data(), x.data());
    f.calcResiduals(x.data(), r0.data(), J.data());
    for (int j = 0; j < n; ++j) {
      double g = 0;
      for (int i = 0; i < m; ++i) g += J[i * n + j] * r0[i];
      worst = std::max(worst, std::fabs(g));
    }
  }
  // OpenSim's accuracy is 1e-5; its stopping norm is scaled, hence a margin.
  EXPECT_LT(worst, 1.5e-5);
  std::printf("largest reduced gradient at OpenSim's solution: %.3g (its accuracy: 1e-5)\n", worst);
}

TEST(Leg39IKInfinity, StiffPenaltyApproachesTheSameSolution) {
  InfinityRun r;
  InverseKinematicsSolver stiff(*r.model, loadIKMarkers(r.settings), Table(), r.settings.tasks, 1e6,
                                "stiff");
  const IKSolution penalty = stiff.solve();
  const ModelDescription& m = r.model->getDescription();
  double worst = 0;
  for (int f = 0; f < 28; ++f)
    for (size_t c = 0; c < m.coordinates.size(); ++c) {
      const double d = std::fabs(test::toReportedUnits(
          m, c, penalty.frames[f].coordinates[c] - r.solution.frames[f].coordinates[c]));
      EXPECT_LT(d, 1e-4) << m.coordinates[c].name << " frame " << f;
      worst = std::max(worst, d);
    }
  std::printf("weight 1e6 vs Infinity: largest difference %.3g (deg or mm)\n", worst);
}

TEST(Leg39IKInfinity, AgainstOpenSim) {
  InfinityRun r;
  const ModelDescription& m = r.model->getDescription();
  double excessRms = -1, excessMax = -1;
  for (int f = 0; f < 28; ++f) {
    const IKFrame& ours = r.solution.frames[f];
    EXPECT_LE(ours.rmsError, 1.01 * r.opensimErrors.getValue(f, 1)) << "frame " << f;
    EXPECT_LE(ours.maxError, 1.015 * r.opensimErrors.getValue(f, 2)) << "frame " << f;
    excessRms = std::max(excessRms, ours.rmsError / r.opensimErrors.getValue(f, 1) - 1);
    excessMax = std::max(excessMax, ours.maxError / r.opensimErrors.getValue(f, 2) - 1);
  }
  std::printf("marker errors vs OpenSim: RMS %+.3f %%, max %+.3f %% at most\n", 100 * excessRms,
              100 * excessMax);
  std::printf("largest |ours (Infinity) - OpenSim (weight 20)| per coordinate (deg or mm):\n");
  for (size_t c = 0; c < m.coordinates.size(); ++c) {
    double worst = 0;
    for (int f = 0; f < 28; ++f) {
      const double d =
          test::toReportedUnits(m, c, r.solution.frames[f].coordinates[c] - r.opensim[f][c]);
      if (std::fabs(d) > std::fabs(worst)) worst = d;
      const bool rotational = m.coordinates[c].motionType == MotionType::Rotational;
      EXPECT_LT(std::fabs(d), rotational ? 5.0 : 25.0) << m.coordinates[c].name << " frame " << f;
    }
    std::printf("  %-17s %+9.4f\n", m.coordinates[c].name.c_str(), worst);
  }
  // The tutorial's frame.
  for (const char* name : {"hip_angle_r", "knee_angle_r", "ankle_angle_r"}) {
    const int c = m.findCoordinate(name);
    EXPECT_LT(std::fabs(test::toReportedUnits(
                  m, c, r.solution.frames[7].coordinates[c] - r.opensim[7][c])),
              0.05)
        << name;
  }
}

}  // namespace
}  // namespace kinesim
