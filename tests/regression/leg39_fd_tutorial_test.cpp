// The tutorial's forward-dynamics questions on the leg39 swing, answered by
// running Kinesim's own shipped setups (data/leg39/), with OpenSim's IK
// solution of the same swing (../shared/reference/leg39_ik) as the measured
// motion:
// - Without excitation, where are the hip, knee and ankle at the end of
//   swing, compared with IK's? (The leg swings passively; without its
//   muscles the knee hyperextends past its range.)
// - Exciting one hip flexor (psoas) early in swing increases hip flexion:
//   the hip's peak angle is printed with and without it, and IK's.
// Also: the shipped setup is the reference case leg39_fd_locked_zero (same
// states), its model has the tutorial's 3 free coordinates and 24
// independent states, and the forward run from CMC's controls (the
// tutorial's "forward simulation from computed controls") follows OpenSim's.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "core/io/storage.h"
#include "core/model/osim_reader.h"
#include "support/test_paths.h"
#include "tools/forward/forward_dynamics.h"
#include "tools/forward/forward_settings.h"
#include "tools/forward/trajectory_compare.h"

namespace kinesim {
namespace {

constexpr double kDeg = 180.0 / 3.14159265358979323846;
const std::string kHip = "/jointset/hip_r/hip_angle_r/value";
const std::string kKnee = "/jointset/knee_r/knee_angle_r/value";
const std::string kAnkle = "/jointset/ankle_r/ankle_angle_r/value";

ForwardResults runShipped(const std::string& setup) {
  return run(readForwardSettings(test::getSourcePath("data/leg39/" + setup)));
}

double peak(const Table& t, const std::string& label, double scale) {
  const std::vector<double> v = t.getColumn(label);
  return *std::max_element(v.begin(), v.end()) * scale;
}

Table readIK() {
  return readStorage(test::getSharedPath("reference/leg39_ik/opensim_results/leg39_swing_ik.sto"));
}

TEST(Leg39Tutorial, EndOfSwingWithoutExcitationComparedWithIK) {
  const ForwardResults fd = runShipped("leg39_swing_FD_Setup.xml");
  const Table ik = readIK();
  ASSERT_DOUBLE_EQ(ik.getTimes().back(), fd.states.getTimes().back());
  const int last = fd.states.getNumRows() - 1;
  std::printf("End of swing (t = %.4f s), no excitation vs IK:\n", fd.states.getTimes().back());
  for (const auto& [label, ikName] : std::vector<std::pair<std::string, std::string>>{
           {kHip, "hip_angle_r"}, {kKnee, "knee_angle_r"}, {kAnkle, "ankle_angle_r"}}) {
    const double ours = fd.states.getValue(last, fd.states.findColumnIndex(label)) * kDeg;
    const double measured = ik.getValue(ik.getNumRows() - 1, ik.findColumnIndex(ikName));
    std::printf("  %-14s forward %8.3f deg, IK %8.3f deg, difference %8.3f deg\n", ikName.c_str(),
                ours, measured, ours - measured);
  }
  // The passive leg does not reproduce the measured swing: the knee ends
  // hyperextended (positive, past its 0 upper range) while IK ends at 3.2
  // degrees, and the ankle drops to about -60 degrees against IK's +7.5.
  EXPECT_GT(fd.states.getValue(last, fd.states.findColumnIndex(kKnee)) * kDeg, 20);
  EXPECT_LT(fd.states.getValue(last, fd.states.findColumnIndex(kAnkle)) * kDeg, -50);
}

TEST(Leg39Tutorial, ExcitingAHipFlexorIncreasesHipFlexion) {
  const ForwardResults zero = runShipped("leg39_swing_FD_Setup.xml");
  const ForwardResults psoas = runShipped("leg39_swing_FD_psoas_Setup.xml");
  const double peakZero = peak(zero.states, kHip, kDeg);
  const double peakPsoas = peak(psoas.states, kHip, kDeg);
  const Table ik = readIK();
  const std::vector<double> ikHip = ik.getColumn("hip_angle_r");
  const double peakIK = *std::max_element(ikHip.begin(), ikHip.end());
  std::printf(
      "Peak hip flexion: %.3f deg without excitation, %.3f deg with the psoas excited "
      "early (OpenSim: 25.67), IK %.3f deg\n",
      peakZero, peakPsoas, peakIK);
  EXPECT_GT(peakPsoas, peakZero + 5);
  EXPECT_NEAR(peakPsoas, 25.67, 0.1);
}

TEST(Leg39Tutorial, TheShippedSetupIsTheReferenceCase) {
  const ForwardResults shipped = runShipped("leg39_swing_FD_Setup.xml");
  const ForwardResults reference = run(readForwardSettings(
      test::getSharedPath("reference/leg39_fd_locked_zero/leg39_FD_locked_zero_Setup.xml")));
  ASSERT_EQ(shipped.states.getNumRows(), reference.states.getNumRows());
  for (int r = 0; r < shipped.states.getNumRows(); ++r)
    for (int c = 0; c < shipped.states.getNumColumns(); ++c)
      ASSERT_EQ(shipped.states.getValue(r, c), reference.states.getValue(r, c));
  OsimReadOptions o;
  o.findMeshes = false;
  o.logWarnings = false;
  const ModelDescription m =
      readOsim(test::getSourcePath("data/leg39/leg39_locked_pelvis.osim"), o);
  EXPECT_EQ(m.getNumFreeCoordinates(), 3);
  EXPECT_EQ(m.getNumIndependentStates(), 24);
  EXPECT_EQ(m.getNumOpenSimStateVariables(), 46);
}

TEST(Leg39Tutorial, ForwardFromCMCControlsFollowsOpenSim) {
  const ForwardSettings s = readForwardSettings(
      test::getSharedPath("reference/leg39_fd_from_cmc/leg39_FD_from_CMC_Setup.xml"));
  const ForwardResults ours = run(s);
  const Table reference = readStorage(test::getSharedPath(
      "reference/leg39_fd_from_cmc/opensim_results/leg39_FD_from_CMC_states.sto"));
  for (const std::string& label : {kHip, kKnee, kAnkle}) {
    const test::ColumnDifference d = test::compareColumn(ours.states, reference, label, kDeg);
    std::printf("  from CMC %-40s max |ours - OpenSim| = %.5f deg; end %.4f vs %.4f deg\n",
                label.c_str(), d.worst, d.oursAtEnd, d.referenceAtEnd);
    EXPECT_LT(d.worst, 0.5) << label;
  }
}

}  // namespace
}  // namespace kinesim
