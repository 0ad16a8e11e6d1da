// Matching controls to actuators as OpenSim's ControlSetController does.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "forward_test_util.h"
#include "tools/forward/actuator_controls.h"

namespace kinesim {
namespace {

Control makeConstantLinear(const std::string& name, double value) {
  Control c;
  c.name = name;
  c.xNodes = {{0.0, value}};
  return c;
}

ControlSet makeSet(std::vector<Control> controls) {
  ControlSet s;
  s.controls = std::move(controls);
  return s;
}

TEST(ActuatorControls, MatchesBareAndExcitationNames) {
  const auto model = test::loadLockedLeg39();
  const ActuatorControls c(*model,
                           {{"c.xml", makeSet({makeConstantLinear("psoas_r", 0.3),
                                               makeConstantLinear("tib_ant_r.excitation", 0.7)})}});
  EXPECT_DOUBLE_EQ(c.calcControl(model->findActuator("psoas_r"), 0.1), 0.3);
  EXPECT_DOUBLE_EQ(c.calcControl(model->findActuator("tib_ant_r"), 0.1), 0.7);
  EXPECT_DOUBLE_EQ(c.calcControl(model->findActuator("soleus_r"), 0.1), 0.0);  // no control
}

TEST(ActuatorControls, TheBareNameWinsOverTheExcitationName) {
  const auto model = test::loadLockedLeg39();
  const ActuatorControls c(*model,
                           {{"c.xml", makeSet({makeConstantLinear("psoas_r.excitation", 0.9),
                                               makeConstantLinear("psoas_r", 0.2)})}});
  EXPECT_DOUBLE_EQ(c.calcControl(model->findActuator("psoas_r"), 0.0), 0.2);
}

TEST(ActuatorControls, ControllersAddUp) {
  const auto model = test::loadLockedLeg39();
  const ActuatorControls c(*model, {{"a.xml", makeSet({makeConstantLinear("psoas_r", 0.2)})},
                                    {"b.xml", makeSet({makeConstantLinear("psoas_r", 0.5)})}});
  EXPECT_DOUBLE_EQ(c.calcControl(model->findActuator("psoas_r"), 0.0), 0.7);
}

TEST(ActuatorControls, RefusesAControlForAnUnknownMuscle) {
  const auto model = test::loadLockedLeg39();
  try {
    ActuatorControls c(
        *model, {{"bad_controls.xml", makeSet({makeConstantLinear("psoas_l.excitation", 0.3)})}});
    FAIL() << "unknown muscle accepted";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("bad_controls.xml"), std::string::npos) << what;
    EXPECT_NE(what.find("psoas_l.excitation"), std::string::npos) << what;
    EXPECT_NE(what.find("no actuator of the model"), std::string::npos) << what;
    EXPECT_NE(what.find("psoas_r"), std::string::npos) << what;  // lists the actuators
  }
}

TEST(ActuatorControls, RefusesNaNExcitationsAndEmptyControls) {
  const auto model = test::loadLockedLeg39();
  Control nan;
  nan.name = "psoas_r.excitation";
  nan.xNodes = {{0.0, 0.1}, {0.2, NAN}};
  try {
    ActuatorControls c(*model, {{"nan.xml", makeSet({nan})}});
    FAIL() << "NaN excitation accepted";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("psoas_r.excitation"), std::string::npos) << what;
    EXPECT_NE(what.find("nan"), std::string::npos) << what;
    EXPECT_NE(what.find("t = 0.2"), std::string::npos) << what;
  }
  Control empty;
  empty.name = "psoas_r";
  EXPECT_THROW(ActuatorControls(*model, {{"empty.xml", makeSet({empty})}}), Error);
}

TEST(ActuatorControls, WarnsOncePerControlLeavingZeroToOne) {
  const auto model = test::loadLockedLeg39();
  Control high;
  high.name = "psoas_r";
  high.xNodes = {{0.0, 0.5}, {0.1, 1.5}, {0.2, 2.0}};  // also extrapolated beyond
  Control low = makeConstantLinear("tib_ant_r", -0.1);
  Control fine = makeConstantLinear("soleus_r", 0.4);
  const ActuatorControls c(*model, {{"c.xml", makeSet({high, low, fine})}});
  test::LogCapture log;
  EXPECT_EQ(c.warnOutOfRange(0.0, 0.3), 2);
  EXPECT_TRUE(log.contains("'psoas_r' reaches 2.5 at t = 0.3 s")) << log.getText();
  EXPECT_TRUE(log.contains("'tib_ant_r' reaches -0.1")) << log.getText();
  // Not clamped.
  EXPECT_DOUBLE_EQ(c.calcControl(model->findActuator("psoas_r"), 0.3), 2.5);
}

}  // namespace
}  // namespace kinesim
