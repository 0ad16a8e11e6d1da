// Initial states from a states file: OpenSim's column matching, the row
// rule, and Kinesim's choices for missing and extra columns.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "core/io/storage.h"
#include "forward_test_util.h"
#include "tools/forward/initial_state.h"

namespace kinesim {
namespace {

const std::string kKnee = "/jointset/knee_r/knee_angle_r/value";
const std::string kKneeSpeed = "/jointset/knee_r/knee_angle_r/speed";
const std::string kPsoasActivation = "/forceset/psoas_r/activation";
const std::string kPsoasFiber = "/forceset/psoas_r/fiber_length";

TEST(StateColumns, MatchFullPathsSuffixesAndPre40Names) {
  EXPECT_EQ(findStateColumn({"time_x", kKnee}, kKnee), 1);
  EXPECT_EQ(findStateColumn({"knee_r/knee_angle_r/value"}, kKnee), 0);
  EXPECT_EQ(findStateColumn({"knee_angle_r/value"}, kKnee), 0);
  EXPECT_EQ(findStateColumn({"knee_angle_r"}, kKnee), 0);
  EXPECT_EQ(findStateColumn({"knee_angle_r_u"}, kKneeSpeed), 0);
  EXPECT_EQ(findStateColumn({"knee_angle_r"}, kKneeSpeed), -1);
  EXPECT_EQ(findStateColumn({"psoas_r.activation"}, kPsoasActivation), 0);
  EXPECT_EQ(findStateColumn({"psoas_r.fiber_length"}, kPsoasFiber), 0);
  EXPECT_EQ(findStateColumn({"psoas_r/fiber_length"}, kPsoasFiber), 0);
  EXPECT_EQ(findStateColumn({"hip_angle_r"}, kKnee), -1);
}

// A one-row states file of the locked leg with the given labels and values.
Table makeStates(const std::vector<std::string>& labels, const std::vector<double>& values,
                 double time = 0.1) {
  Table t(labels);
  t.setName("states");
  t.setInDegrees(false);
  t.appendRow(time, values);
  return t;
}

TEST(InitialState, Pre40NamesGiveTheSameStateAsPaths) {
  const auto model = test::loadLockedLeg39();
  const StateLayout layout(*model);
  const Table a = makeStates({kKnee, kKneeSpeed, kPsoasActivation}, {-0.5, -2, 0.2});
  const Table b =
      makeStates({"knee_angle_r", "knee_angle_r_u", "psoas_r.activation"}, {-0.5, -2, 0.2});
  const InitialState sa = makeInitialState(*model, layout, &a, "a.sto", 0.1, true);
  const InitialState sb = makeInitialState(*model, layout, &b, "b.sto", 0.1, true);
  EXPECT_EQ(layout.getValues(sa.state), layout.getValues(sb.state));
  EXPECT_DOUBLE_EQ(layout.getValues(sa.state)[layout.findPath(kKnee)], -0.5);
  EXPECT_DOUBLE_EQ(layout.getValues(sa.state)[layout.findPath(kPsoasActivation)], 0.2);
}

TEST(InitialState, MissingColumnsKeepDefaultsAndFibersGetTheirEquilibrium) {
  const auto model = test::loadLockedLeg39();
  const StateLayout layout(*model);
  const Table t = makeStates({kKnee}, {-0.6});
  test::LogCapture log;
  // Even without solve_for_equilibrium: the file has no fiber lengths.
  const InitialState init = makeInitialState(*model, layout, &t, "few.sto", 0.1, false);
  EXPECT_TRUE(log.contains("no column for 45 of 46 state variables")) << log.getText();
  const std::vector<double> v = layout.getValues(init.state);
  EXPECT_DOUBLE_EQ(v[layout.findPath("/jointset/hip_r/hip_angle_r/value")], 0.0);  // default
  EXPECT_DOUBLE_EQ(v[layout.findPath(kPsoasActivation)], 0.05);  // default activation
  // Fiber length: the equilibrium, not default_fiber_length (0.1 m).
  SimTK::State equilibrated = init.state;
  model->equilibrateMuscles(equilibrated);
  const int mu = model->getDescription().findMuscle("psoas_r");
  EXPECT_NEAR(v[layout.findPath(kPsoasFiber)], model->getFiberLength(equilibrated, mu), 1e-12);
  EXPECT_GT(std::fabs(v[layout.findPath(kPsoasFiber)] - 0.1), 1e-3);
}

TEST(InitialState, ExtraColumnsAreReportedAndIgnored) {
  const auto model = test::loadLockedLeg39();
  const StateLayout layout(*model);
  const Table t =
      makeStates({kKnee, "/jointset/knee_r/knee_anlge_r/value", "mystery"}, {-0.6, 1.0, 2.0});
  test::LogCapture log;
  const InitialState init = makeInitialState(*model, layout, &t, "extra.sto", 0.1, true);
  EXPECT_TRUE(log.contains("2 column(s) name no state variable")) << log.getText();
  EXPECT_TRUE(log.contains("knee_anlge_r")) << log.getText();
  EXPECT_TRUE(log.contains("mystery")) << log.getText();
  EXPECT_DOUBLE_EQ(layout.getValues(init.state)[layout.findPath(kKnee)], -0.6);
}

TEST(InitialState, UsesTheLastRowAtOrBeforeTheInitialTime) {
  const auto model = test::loadLockedLeg39();
  const StateLayout layout(*model);
  Table t({kKnee});
  t.setInDegrees(false);
  t.appendRow(0.0, {-0.1});
  t.appendRow(0.1, {-0.2});
  t.appendRow(0.2, {-0.3});
  auto knee = [&](const InitialState& s) {
    return layout.getValues(s.state)[layout.findPath(kKnee)];
  };
  InitialState s = makeInitialState(*model, layout, &t, "rows.sto", 0.15, true);
  EXPECT_EQ(s.row, 1);
  EXPECT_DOUBLE_EQ(s.time, 0.1);  // no interpolation: the row's time is the start
  EXPECT_DOUBLE_EQ(knee(s), -0.2);
  s = makeInitialState(*model, layout, &t, "rows.sto", -1.0, true);
  EXPECT_EQ(s.row, 0);
  EXPECT_DOUBLE_EQ(s.time, 0.0);
  s = makeInitialState(*model, layout, &t, "rows.sto", 5.0, true);
  EXPECT_EQ(s.row, 2);
  EXPECT_DOUBLE_EQ(knee(s), -0.3);
}

TEST(InitialState, LockedCoordinatesKeepTheirLockValue) {
  const auto model = test::loadLockedLeg39();
  const StateLayout layout(*model);
  const std::string tx = "/jointset/ground_pelvis/pelvis_tx/value";
  const Table t = makeStates({tx}, {0.5});
  test::LogCapture log;
  const InitialState s = makeInitialState(*model, layout, &t, "locked.sto", 0.1, true);
  EXPECT_DOUBLE_EQ(layout.getValues(s.state)[layout.findPath(tx)], 0.03057172);
  EXPECT_TRUE(log.contains("pelvis_tx is locked")) << log.getText();
}

TEST(InitialState, RefusesDegreesNaNAndEmptyFiles) {
  const auto model = test::loadLockedLeg39();
  const StateLayout layout(*model);
  Table degrees = makeStates({kKnee}, {-30});
  degrees.setInDegrees(true);
  EXPECT_THROW(makeInitialState(*model, layout, &degrees, "deg.sto", 0, true), Error);
  const Table nan = makeStates({kKnee, kKneeSpeed}, {-0.5, NAN});
  try {
    makeInitialState(*model, layout, &nan, "nan.sto", 0, true);
    FAIL() << "NaN accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(kKneeSpeed), std::string::npos) << e.what();
  }
  Table empty({kKnee});
  empty.setInDegrees(false);
  EXPECT_THROW(makeInitialState(*model, layout, &empty, "empty.sto", 0, true), Error);
}

TEST(InitialState, WithoutAFileStartsFromTheDefaults) {
  const auto model = test::loadLockedLeg39();
  const StateLayout layout(*model);
  const InitialState s = makeInitialState(*model, layout, nullptr, "", 0.25, false);
  EXPECT_DOUBLE_EQ(s.time, 0.25);
  EXPECT_DOUBLE_EQ(layout.getValues(s.state)[layout.findPath(kPsoasFiber)],
                   model->getDescription()
                       .muscles[model->getDescription().findMuscle("psoas_r")]
                       .defaultFiberLength);
}

}  // namespace
}  // namespace kinesim
