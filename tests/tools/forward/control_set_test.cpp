// ControlSet reading, writing and OpenSim's ControlLinear value rules
// (section 5.2 of the OpenSim reference).
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "core/io/storage.h"
#include "forward_test_util.h"
#include "tools/forward/control_set.h"

namespace kinesim {
namespace {

Control makeLinear(std::vector<ControlLinearNode> nodes, bool useSteps, bool extrapolate) {
  Control c;
  c.name = "m.excitation";
  c.xNodes = std::move(nodes);
  c.useSteps = useSteps;
  c.extrapolate = extrapolate;
  return c;
}

TEST(ControlLinear, InterpolatesLinearlyBetweenNodes) {
  const Control c = makeLinear({{0.0, 0.0}, {1.0, 1.0}, {2.0, 0.5}}, false, true);
  EXPECT_DOUBLE_EQ(c.calcValue(0.25), 0.25);
  EXPECT_DOUBLE_EQ(c.calcValue(1.0), 1.0);
  EXPECT_DOUBLE_EQ(c.calcValue(1.5), 0.75);
  EXPECT_DOUBLE_EQ(c.calcValue(2.0), 0.5);
}

TEST(ControlLinear, ExtrapolatesThroughTheEndNodesByDefault) {
  const Control c = makeLinear({{0.0, 0.0}, {1.0, 1.0}, {2.0, 0.5}}, false, true);
  EXPECT_DOUBLE_EQ(c.calcValue(-1.0), -1.0);  // the line through the first two nodes
  EXPECT_DOUBLE_EQ(c.calcValue(3.0), 0.0);    // the line through the last two
  EXPECT_DOUBLE_EQ(c.calcValue(4.0), -0.5);   // not clamped
}

TEST(ControlLinear, HoldsTheEndValuesWithoutExtrapolation) {
  const Control c = makeLinear({{0.0, 0.2}, {1.0, 1.0}}, false, false);
  EXPECT_DOUBLE_EQ(c.calcValue(-5.0), 0.2);
  EXPECT_DOUBLE_EQ(c.calcValue(7.0), 1.0);
}

TEST(ControlLinear, StepsGiveEachNodesValueToTheIntervalEndingAtIt) {
  // The psoas control of the reference runs: 1 until 0.06666667, then 0.
  const Control c =
      makeLinear({{-0.03333333, 1.0}, {0.06666667, 1.0}, {0.41666667, 0.0}}, true, true);
  EXPECT_DOUBLE_EQ(c.calcValue(-0.03333333), 1.0);
  EXPECT_DOUBLE_EQ(c.calcValue(0.0), 1.0);
  EXPECT_DOUBLE_EQ(c.calcValue(0.06666667), 1.0);  // exactly at a node: that node's value
  EXPECT_DOUBLE_EQ(c.calcValue(0.0666667), 0.0);   // just after it: the next node's
  EXPECT_DOUBLE_EQ(c.calcValue(0.3), 0.0);
  // Outside the nodes steps never extrapolate, even with extrapolate true.
  EXPECT_DOUBLE_EQ(c.calcValue(-1.0), 1.0);
  EXPECT_DOUBLE_EQ(c.calcValue(2.0), 0.0);
}

TEST(ControlLinear, OneNodeIsConstantAndNoNodeIsNaN) {
  EXPECT_DOUBLE_EQ(makeLinear({{0.5, 0.3}}, false, true).calcValue(-2.0), 0.3);
  EXPECT_DOUBLE_EQ(makeLinear({{0.5, 0.3}}, false, true).calcValue(9.0), 0.3);
  EXPECT_TRUE(std::isnan(makeLinear({}, false, true).calcValue(0.0)));
}

// Two nodes at one time (OpenSim divides by zero there): a jump, finite
// everywhere; steps keep OpenSim's values.
TEST(ControlLinear, TwoNodesAtOneTimeAreAJump) {
  const Control c = makeLinear({{0.0, 0.1}, {0.5, 0.2}, {0.5, 0.6}, {1.0, 0.3}}, false, true);
  EXPECT_DOUBLE_EQ(c.calcValue(0.25), 0.15);
  EXPECT_DOUBLE_EQ(c.calcValue(0.5), 0.6);  // from the jump on, the later segment
  EXPECT_DOUBLE_EQ(c.calcValue(0.75), 0.45);
  EXPECT_NEAR(c.calcValue(1.5), 0.0, 1e-15);  // extrapolation as usual
  // Vertical end segments are held instead of extrapolated.
  const Control ends = makeLinear({{0.0, 0.1}, {0.0, 0.4}, {1.0, 0.2}, {1.0, 0.7}}, false, true);
  EXPECT_DOUBLE_EQ(ends.calcValue(-1.0), 0.1);
  EXPECT_DOUBLE_EQ(ends.calcValue(0.0), 0.4);
  EXPECT_DOUBLE_EQ(ends.calcValue(0.5), 0.3);
  EXPECT_DOUBLE_EQ(ends.calcValue(1.0), 0.7);
  EXPECT_DOUBLE_EQ(ends.calcValue(2.0), 0.7);
  const Control steps = makeLinear({{0.0, 0.1}, {0.5, 0.2}, {0.5, 0.6}, {1.0, 0.3}}, true, true);
  EXPECT_DOUBLE_EQ(steps.calcValue(0.25), 0.2);
  EXPECT_DOUBLE_EQ(steps.calcValue(0.75), 0.3);
  EXPECT_TRUE(std::isfinite(steps.calcValue(0.5)));
}

TEST(ControlSetXml, WarnsAboutTwoNodesAtOneTime) {
  test::LogCapture log;
  const ControlSet set =
      readControlSet(test::getSourcePath("tests/bad_inputs/controls_duplicate_times.xml"));
  EXPECT_TRUE(log.contains("the control jumps from 0.2 to 0.6")) << log.getText();
  EXPECT_TRUE(log.contains("controls_duplicate_times.xml:")) << log.getText();
  ASSERT_EQ(set.controls.size(), 1u);
  EXPECT_DOUBLE_EQ(set.controls[0].calcValue(0.5), 0.6);
}

TEST(ControlConstant, GivesItsValueAtAnyTime) {
  Control c;
  c.type = ControlType::Constant;
  c.value = 0.02;
  EXPECT_DOUBLE_EQ(c.calcValue(-100), 0.02);
  EXPECT_DOUBLE_EQ(c.calcValue(100), 0.02);
}

TEST(Control, NamesItsActuatorWithOrWithoutTheExcitationSuffix) {
  Control c;
  c.name = "psoas_r.excitation";
  EXPECT_EQ(c.getActuatorName(), "psoas_r");
  c.name = "psoas_r";
  EXPECT_EQ(c.getActuatorName(), "psoas_r");
  c.name = ".excitation";
  EXPECT_EQ(c.getActuatorName(), ".excitation");
}

TEST(ControlSetXml, ReadsTheReferenceControls) {
  const ControlSet set =
      readControlSet(test::getReferencePath("leg39_fd_locked_three", "leg39_controls_three.xml"));
  EXPECT_EQ(set.name, "leg39_controls_three");
  ASSERT_EQ(set.controls.size(), 9u);
  const Control& bifemsh = set.controls[set.findControl("bifemsh_r.excitation")];
  EXPECT_TRUE(bifemsh.useSteps);
  EXPECT_DOUBLE_EQ(bifemsh.defaultMin, 0);
  ASSERT_EQ(bifemsh.xNodes.size(), 3u);
  EXPECT_DOUBLE_EQ(bifemsh.xNodes[1].t, 0.25);
  EXPECT_DOUBLE_EQ(bifemsh.calcValue(0.2), 0.0);
  EXPECT_DOUBLE_EQ(bifemsh.calcValue(0.3), 1.0);
}

TEST(ControlSetXml, WritingBackGivesTheSameContent) {
  for (const auto& [folder, file] : std::vector<std::pair<std::string, std::string>>{
           {"leg39_fd_locked_psoas", "leg39_controls_psoas.xml"},
           {"leg39_fd_from_cmc", "leg39_CMC_controls.xml"}}) {
    const ControlSet original = readControlSet(test::getReferencePath(folder, file));
    const std::string text = formatControlSet(original);
    const ControlSet back = parseControlSet(text, "written.xml");
    EXPECT_EQ(back, original) << file;
    EXPECT_EQ(formatControlSet(back), text) << file << ": a second write differs";
  }
}

TEST(ControlSetXml, KeepsEveryPropertyAndConstantControls) {
  ControlSet set;
  set.name = "all properties";
  Control a = makeLinear({{0.1, 0.2}, {0.3, 0.1234567890123456789}}, true, false);
  a.isModelControl = false;
  a.defaultMin = -0.5;
  a.defaultMax = 2;
  a.filterOn = true;
  a.minNodes = {{0, 0.01}};
  a.maxNodes = {{0, 0.9}, {1, 0.8}};
  a.kp = 50;
  a.kv = 7;
  set.controls.push_back(a);
  Control b;
  b.type = ControlType::Constant;
  b.name = "tib_ant_r";
  b.value = 0.3;
  set.controls.push_back(b);
  EXPECT_EQ(parseControlSet(formatControlSet(set), "x.xml"), set);
}

TEST(ControlSetXml, RefusesDecreasingNodeTimesWithTheLine) {
  const std::string text =
      "<OpenSimDocument Version=\"40000\"><ControlSet name=\"c\"><objects>\n"
      "<ControlLinear name=\"m\"><x_nodes>\n"
      "<ControlLinearNode><t>0.5</t><value>1</value></ControlLinearNode>\n"
      "<ControlLinearNode><t>0.2</t><value>1</value></ControlLinearNode>\n"
      "</x_nodes></ControlLinear></objects></ControlSet></OpenSimDocument>\n";
  try {
    parseControlSet(text, "bad.xml");
    FAIL() << "decreasing times accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.xml:4"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("must not decrease"), std::string::npos) << e.what();
  }
}

TEST(ControlSetXml, RefusesUnknownControlTypes) {
  EXPECT_THROW(parseControlSet("<ControlSet><objects><ControlSpline name=\"m\"/></objects>"
                               "</ControlSet>",
                               "x.xml"),
               Error);
}

TEST(ControlSetStorage, MakesOneLinearControlPerColumn) {
  const std::string text =
      "controls\nversion=1\nnRows=3\nnColumns=3\ninDegrees=no\nendheader\n"
      "time\tpsoas_r\ttib_ant_r.excitation\n"
      "0.0\t0.1\t0.5\n0.1\t0.3\t0.5\n0.2\t0.2\t0.4\n";
  const ControlSet set = makeControlSetFromTable(parseStorage(text, "c.sto"));
  ASSERT_EQ(set.controls.size(), 2u);
  EXPECT_EQ(set.controls[0].name, "psoas_r");
  EXPECT_EQ(set.controls[1].getActuatorName(), "tib_ant_r");
  EXPECT_FALSE(set.controls[0].useSteps);
  EXPECT_TRUE(set.controls[0].extrapolate);
  EXPECT_DOUBLE_EQ(set.controls[0].calcValue(0.05), 0.2);
  EXPECT_DOUBLE_EQ(set.controls[0].calcValue(0.3), 0.1);  // extrapolated
}

TEST(ControlSetStorage, ReadsStoFilesByName) {
  const std::string dir = test::makeOutputDir("control_set_sto");
  const std::string path = dir + "/controls.sto";
  test::writeFile(path,
                  "controls\nversion=1\nnRows=2\nnColumns=2\ninDegrees=no\nendheader\n"
                  "time\tpsoas_r\n0\t0.25\n1\t0.75\n");
  const ControlSet set = readControlsFile(path);
  ASSERT_EQ(set.controls.size(), 1u);
  EXPECT_DOUBLE_EQ(set.controls[0].calcValue(0.5), 0.5);
}

}  // namespace
}  // namespace kinesim
