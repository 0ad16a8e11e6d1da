// The three integrators, and the two formulations, integrate the same motion:
// Runge-Kutta-Feldberg and CVODE agree with Runge-Kutta-Merson (OpenSim's)
// within the tolerance of the OpenSim comparison (0.5 degrees in hip,
// knee and ankle, 5 mm in the free pelvis), at OpenSim's tolerance 1e-5, and
// each of them with OpenSim's own run within it too; and
// the full formulation (every coordinate, Simbody's constraint projection,
// what OpenSim integrates) agrees with the free-coordinate one. The largest
// differences are printed.
#include <gtest/gtest.h>

#include <cstdio>

#include "core/io/storage.h"
#include "support/test_paths.h"
#include "tools/forward/forward_dynamics.h"
#include "tools/forward/forward_settings.h"
#include "tools/forward/trajectory_compare.h"

namespace kinesim {
namespace {

constexpr double kDeg = 180.0 / 3.14159265358979323846;

const std::vector<std::string> kAngles = {"/jointset/hip_r/hip_angle_r/value",
                                          "/jointset/knee_r/knee_angle_r/value",
                                          "/jointset/ankle_r/ankle_angle_r/value"};
const std::vector<std::string> kPelvis = {"/jointset/ground_pelvis/pelvis_tx/value",
                                          "/jointset/ground_pelvis/pelvis_ty/value",
                                          "/jointset/ground_pelvis/pelvis_tz/value"};

ForwardResults runWith(const std::string& folder, const std::string& setup,
                       ForwardIntegratorMethod method,
                       ForwardFormulation formulation = ForwardFormulation::Independent) {
  ForwardSettings s = readForwardSettings(test::getSharedPath("reference/" + folder + "/" + setup));
  s.integrator = method;
  s.formulation = formulation;
  return run(s);
}

void compare(const std::string& what, const ForwardResults& a, const ForwardResults& b,
             bool pelvis) {
  const test::ColumnDifference angles =
      test::compareRuns(a.states, b.states, kAngles, {kDeg, kDeg, kDeg});
  std::printf("%s: %d vs %d rows; largest angle difference %.5f deg (%s at t = %.4f)", what.c_str(),
              a.states.getNumRows(), b.states.getNumRows(), angles.worst, angles.label.c_str(),
              angles.atTime);
  EXPECT_LT(angles.worst, 0.5) << what << " " << angles.label;
  // Measured at most 0.13 degrees and 0.33 mm: a tighter bound catches a
  // regression long before the limit.
  EXPECT_LT(angles.worst, 0.25) << what << " " << angles.label << " (regression bound)";
  if (pelvis) {
    const test::ColumnDifference d = test::compareRuns(a.states, b.states, kPelvis, {1, 1, 1});
    std::printf("; pelvis %.4f mm (%s)", d.worst * 1e3, d.label.c_str());
    EXPECT_LT(d.worst, 0.005) << what << " " << d.label;
    EXPECT_LT(d.worst, 0.001) << what << " " << d.label << " (regression bound)";
  }
  std::printf("\n");
}

void compareIntegrators(const std::string& folder, const std::string& setup, bool pelvis) {
  const ForwardResults rkm = runWith(folder, setup, ForwardIntegratorMethod::RungeKuttaMerson);
  const ForwardResults rkf = runWith(folder, setup, ForwardIntegratorMethod::RungeKuttaFeldberg);
  const ForwardResults cvode = runWith(folder, setup, ForwardIntegratorMethod::Cvode);
  compare(setup + " RKF vs RKM", rkf, rkm, pelvis);
  compare(setup + " CVODE vs RKM", cvode, rkm, pelvis);
  // And each against OpenSim's own run (its RK-Merson), at OpenSim's times.
  ForwardResults opensim;
  const std::string stem = setup.substr(0, setup.size() - std::string("_Setup.xml").size());
  opensim.states = readStorage(
      test::getSharedPath("reference/" + folder + "/opensim_results/" + stem + "_states.sto"));
  compare(setup + " RKM vs OpenSim", rkm, opensim, pelvis);
  compare(setup + " RKF vs OpenSim", rkf, opensim, pelvis);
  compare(setup + " CVODE vs OpenSim", cvode, opensim, pelvis);
  std::printf(
      "  steps taken / attempted / derivative evaluations: RKM %ld/%ld/%ld, RKF "
      "%ld/%ld/%ld, CVODE %ld/%ld/%ld\n",
      rkm.statistics.stepsTaken, rkm.statistics.stepsAttempted,
      rkm.statistics.derivativeEvaluations, rkf.statistics.stepsTaken,
      rkf.statistics.stepsAttempted, rkf.statistics.derivativeEvaluations,
      cvode.statistics.stepsTaken, cvode.statistics.stepsAttempted,
      cvode.statistics.derivativeEvaluations);
}

TEST(Leg39ForwardIntegrators, AgreeOnTheZeroExcitationSwing) {
  compareIntegrators("leg39_fd_locked_zero", "leg39_FD_locked_zero_Setup.xml", false);
}

TEST(Leg39ForwardIntegrators, AgreeOnThePsoasSwing) {
  compareIntegrators("leg39_fd_locked_psoas", "leg39_FD_locked_psoas_Setup.xml", false);
}

TEST(Leg39ForwardIntegrators, AgreeOnTheThreeMuscleSwing) {
  compareIntegrators("leg39_fd_locked_three", "leg39_FD_locked_three_Setup.xml", false);
}

TEST(Leg39ForwardIntegrators, AgreeOnTheFallingLeg) {
  compareIntegrators("leg39_fd_free_pelvis", "leg39_FD_zero_Setup.xml", true);
  compareIntegrators("leg39_fd_free_pelvis", "leg39_FD_psoas_Setup.xml", true);
}

// The full formulation is slow with Debian's Simbody (its constraint solve
// costs about 0.6 ms per derivative here; docs/performance.md).
TEST(Leg39ForwardFormulations, FullAndIndependentAgree) {
  for (ForwardIntegratorMethod m :
       {ForwardIntegratorMethod::RungeKuttaMerson, ForwardIntegratorMethod::Cvode}) {
    const ForwardResults independent =
        runWith("leg39_fd_locked_zero", "leg39_FD_locked_zero_Setup.xml", m);
    const ForwardResults full = runWith("leg39_fd_locked_zero", "leg39_FD_locked_zero_Setup.xml", m,
                                        ForwardFormulation::Full);
    EXPECT_EQ(full.formulation, ForwardFormulation::Full);
    compare(std::string("zero swing, ") + getForwardIntegratorName(m) + ", full vs independent",
            full, independent, false);
  }
}

}  // namespace
}  // namespace kinesim
