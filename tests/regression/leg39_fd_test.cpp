// The OpenSim 4.6 forward runs in ../shared/reference/leg39_fd_*/, run
// unchanged from their setups (RK-Merson at OpenSim's tolerance 1e-5, the
// free-coordinate formulation), against OpenSim's own states.
//
// Tolerance (the issue's): hip, knee and ankle within 0.5 degrees over the
// whole run, and for the free pelvis its translations within 5 mm. Our run
// is interpolated at OpenSim's output times (tools/forward/
// trajectory_compare.h). The largest differences are printed; they are
// far below the tolerance (two integrations of the same equations at
// accuracy 1e-5 that do not share step times), and a tighter bound of
// 0.1 degrees / 0.5 mm is checked too so that a regression shows long
// before the limit is reached.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include "core/io/storage.h"
#include "support/test_paths.h"
#include "tools/forward/forward_command.h"
#include "tools/forward/forward_dynamics.h"
#include "tools/forward/forward_settings.h"
#include "tools/forward/trajectory_compare.h"

namespace kinesim {
namespace {

constexpr double kDeg = 180.0 / 3.14159265358979323846;

struct Case {
  std::string folder;
  std::string setup;
  std::string statesFile;  // OpenSim's, in opensim_results/
  bool pelvisFree = false;
};

const std::vector<std::string> kAngles = {"/jointset/hip_r/hip_angle_r/value",
                                          "/jointset/knee_r/knee_angle_r/value",
                                          "/jointset/ankle_r/ankle_angle_r/value"};
const std::vector<std::string> kPelvis = {"/jointset/ground_pelvis/pelvis_tx/value",
                                          "/jointset/ground_pelvis/pelvis_ty/value",
                                          "/jointset/ground_pelvis/pelvis_tz/value"};

ForwardResults runReferenceCase(const Case& c, ForwardFormulation formulation) {
  ForwardSettings s =
      readForwardSettings(test::getSharedPath("reference/" + c.folder + "/" + c.setup));
  // The setups carry no integrator settings: OpenSim's defaults are read.
  EXPECT_EQ(s.integrator, ForwardIntegratorMethod::RungeKuttaMerson);
  EXPECT_EQ(s.integratorErrorTolerance, 1e-5);
  EXPECT_EQ(s.formulation, ForwardFormulation::Independent);  // the tool's default
  s.formulation = formulation;
  const ForwardResults r = run(s);
  EXPECT_EQ(r.formulation, formulation);
  return r;
}

void checkAgainstOpenSim(const Case& c,
                         ForwardFormulation formulation = ForwardFormulation::Independent) {
  const ForwardResults ours = runReferenceCase(c, formulation);
  const Table reference = readStorage(
      test::getSharedPath("reference/" + c.folder + "/opensim_results/" + c.statesFile));
  ASSERT_EQ(ours.states.getLabels(), reference.getLabels());
  EXPECT_EQ(ours.states.getName(), reference.getName());
  EXPECT_DOUBLE_EQ(ours.states.getTimes().front(), reference.getTimes().front());
  EXPECT_DOUBLE_EQ(ours.states.getTimes().back(), reference.getTimes().back());
  std::printf(
      "%s (%s formulation): %d rows (OpenSim %d), %ld steps taken / %ld attempted, %ld "
      "derivative evaluations, %.1f ms\n",
      c.setup.c_str(), getForwardFormulationName(formulation), ours.states.getNumRows(),
      reference.getNumRows(), ours.statistics.stepsTaken, ours.statistics.stepsAttempted,
      ours.statistics.derivativeEvaluations, ours.integrationSeconds * 1e3);
  for (const std::string& label : kAngles) {
    const test::ColumnDifference d = test::compareColumn(ours.states, reference, label, kDeg);
    std::printf("  %-40s max |ours - OpenSim| = %.5f deg at t = %.4f; end %.4f vs %.4f deg\n",
                label.c_str(), d.worst, d.atTime, d.oursAtEnd, d.referenceAtEnd);
    EXPECT_LT(d.worst, 0.5) << label;
    EXPECT_LT(d.worst, 0.1) << label << " (regression bound)";
  }
  if (c.pelvisFree) {
    for (const std::string& label : kPelvis) {
      const test::ColumnDifference d = test::compareColumn(ours.states, reference, label, 1.0);
      std::printf("  %-40s max |ours - OpenSim| = %.3f mm at t = %.4f; end %.4f vs %.4f m\n",
                  label.c_str(), d.worst * 1e3, d.atTime, d.oursAtEnd, d.referenceAtEnd);
      EXPECT_LT(d.worst, 0.005) << label;
      EXPECT_LT(d.worst, 0.0005) << label << " (regression bound)";
    }
  }
}

TEST(Leg39ForwardDynamics, LockedPelvisZeroExcitationMatchesOpenSim) {
  checkAgainstOpenSim({"leg39_fd_locked_zero", "leg39_FD_locked_zero_Setup.xml",
                       "leg39_FD_locked_zero_states.sto"});
}

TEST(Leg39ForwardDynamics, LockedPelvisPsoasMatchesOpenSim) {
  checkAgainstOpenSim({"leg39_fd_locked_psoas", "leg39_FD_locked_psoas_Setup.xml",
                       "leg39_FD_locked_psoas_states.sto"});
}

TEST(Leg39ForwardDynamics, LockedPelvisThreeMusclesMatchesOpenSim) {
  checkAgainstOpenSim({"leg39_fd_locked_three", "leg39_FD_locked_three_Setup.xml",
                       "leg39_FD_locked_three_states.sto"});
}

// OpenSim's own formulation (every coordinate, Simbody's constraint
// projection) matches too.
TEST(Leg39ForwardDynamics, LockedPelvisPsoasInTheFullFormulationMatchesOpenSim) {
  checkAgainstOpenSim({"leg39_fd_locked_psoas", "leg39_FD_locked_psoas_Setup.xml",
                       "leg39_FD_locked_psoas_states.sto"},
                      ForwardFormulation::Full);
}

// The whole command as `kinesim-cmd run-tool` runs it (runForwardFromSetup:
// read, run, write) on a copy of the three-muscle case: the file it writes
// matches OpenSim's within the same tolerance.
TEST(Leg39ForwardDynamics, TheWholeCommandWritesStatesMatchingOpenSim) {
  namespace fs = std::filesystem;
  const std::string folder = "leg39_fd_locked_three";
  const std::string dir = test::makeOutputDir("leg39_fd_command_three");
  for (const char* f : {"leg39_FD_locked_three_Setup.xml", "leg39_locked_pelvis.osim",
                        "leg39_controls_three.xml", "leg39_initial_states.sto"})
    fs::copy_file(test::getSharedPath("reference/" + folder + "/" + f), dir + "/" + f);
  ASSERT_EQ(runForwardFromSetup(dir + "/leg39_FD_locked_three_Setup.xml"), 0);
  const std::string reference = test::getSharedPath("reference/" + folder + "/opensim_results/");
  for (const std::string& file : {std::string("leg39_FD_locked_three_states.sto"),
                                  std::string("leg39_FD_locked_three_states_degrees.mot")}) {
    const Table ours = readStorage(dir + "/" + file);
    const Table theirs = readStorage(reference + file);
    ASSERT_EQ(ours.getLabels(), theirs.getLabels()) << file;
    const double scale = file.find("degrees") != std::string::npos ? 1.0 : kDeg;
    for (const std::string& label : kAngles) {
      const test::ColumnDifference d = test::compareColumn(ours, theirs, label, scale);
      std::printf("  %s %-40s max |ours - OpenSim| = %.5f deg\n", file.c_str(), label.c_str(),
                  d.worst);
      EXPECT_LT(d.worst, 0.5) << file << " " << label;
    }
  }
}

TEST(Leg39ForwardDynamics, FreePelvisZeroExcitationMatchesOpenSim) {
  checkAgainstOpenSim(
      {"leg39_fd_free_pelvis", "leg39_FD_zero_Setup.xml", "leg39_FD_zero_states.sto", true});
}

TEST(Leg39ForwardDynamics, FreePelvisPsoasMatchesOpenSim) {
  checkAgainstOpenSim(
      {"leg39_fd_free_pelvis", "leg39_FD_psoas_Setup.xml", "leg39_FD_psoas_states.sto", true});
}

}  // namespace
}  // namespace kinesim
