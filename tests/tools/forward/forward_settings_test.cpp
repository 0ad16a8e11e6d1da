// Reading and writing ForwardTool setup files.
#include <gtest/gtest.h>

#include "core/error.h"
#include "forward_test_util.h"
#include "tools/forward/forward_settings.h"

namespace kinesim {
namespace {

const std::string kMinimal =
    "<OpenSimDocument Version=\"40000\"><ForwardTool name=\"fd\">"
    "<model_file>m.osim</model_file>%s</ForwardTool></OpenSimDocument>";

std::string withBody(const std::string& body) {
  std::string s = kMinimal;
  s.replace(s.find("%s"), 2, body);
  return s;
}

TEST(ForwardSettings, ReadsTheReferenceSetup) {
  const std::string path =
      test::getReferencePath("leg39_fd_locked_psoas", "leg39_FD_locked_psoas_Setup.xml");
  const ForwardSettings s = readForwardSettings(path);
  EXPECT_EQ(s.name, "leg39_FD_locked_psoas");
  EXPECT_EQ(s.modelFile, "leg39_locked_pelvis.osim");
  EXPECT_EQ(s.resultsDirectory, "./");
  EXPECT_EQ(s.outputPrecision, 16);
  EXPECT_DOUBLE_EQ(s.initialTime, -0.03333333);
  EXPECT_DOUBLE_EQ(s.finalTime, 0.41666667);
  EXPECT_TRUE(s.solveForEquilibriumForAuxiliaryStates);
  // Left at OpenSim's defaults in the file.
  EXPECT_EQ(s.maximumNumberOfIntegratorSteps, 20000);
  EXPECT_DOUBLE_EQ(s.maximumIntegratorStepSize, 1);
  EXPECT_DOUBLE_EQ(s.minimumIntegratorStepSize, 1e-8);
  EXPECT_DOUBLE_EQ(s.integratorErrorTolerance, 1e-5);
  ASSERT_EQ(s.controllers.size(), 1u);
  EXPECT_EQ(s.controllers[0].controlsFile, "leg39_controls_psoas.xml");
  EXPECT_TRUE(s.controllers[0].enabled);
  EXPECT_EQ(s.statesFile, "leg39_initial_states.sto");
  EXPECT_EQ(s.integrator, ForwardIntegratorMethod::RungeKuttaMerson);  // OpenSim setups
  EXPECT_EQ(s.resolvePath(s.statesFile),
            test::getReferencePath("leg39_fd_locked_psoas", "leg39_initial_states.sto"));
  EXPECT_EQ(
      s.getStatesOutputPath(),
      test::getSharedPath("reference/leg39_fd_locked_psoas/leg39_FD_locked_psoas_states.sto"));
}

TEST(ForwardSettings, WritingAndReadingBackGivesTheSameSettings) {
  ForwardSettings s = readForwardSettings(
      test::getReferencePath("leg39_fd_locked_psoas", "leg39_FD_locked_psoas_Setup.xml"));
  EXPECT_EQ(parseForwardSettings(formatForwardSettings(s), s.setupPath), s);
  // Kinesim's own elements survive too.
  s.integrator = ForwardIntegratorMethod::Cvode;
  s.reportInterval = 0.01;
  s.formulation = ForwardFormulation::Full;
  s.controllers.push_back({"second", "more.sto", false});
  const std::string text = formatForwardSettings(s);
  EXPECT_NE(text.find("<integrator>CVODE</integrator>"), std::string::npos);
  EXPECT_EQ(parseForwardSettings(text, s.setupPath), s);
}

TEST(ForwardSettings, WritesNoKinesimElementsAtTheirDefaults) {
  const std::string text = formatForwardSettings(ForwardSettings());
  EXPECT_EQ(text.find("<integrator>"), std::string::npos);
  EXPECT_EQ(text.find("<report_interval>"), std::string::npos);
  EXPECT_EQ(text.find("<formulation>"), std::string::npos);
}

TEST(ForwardSettings, ReadsTheIntegratorChoice) {
  EXPECT_EQ(parseForwardSettings(withBody("<integrator>RungeKuttaFeldberg</integrator>"), "x.xml")
                .integrator,
            ForwardIntegratorMethod::RungeKuttaFeldberg);
  EXPECT_EQ(parseForwardSettings(withBody("<integrator>cvode</integrator>"), "x.xml").integrator,
            ForwardIntegratorMethod::Cvode);
  EXPECT_THROW(parseForwardSettings(withBody("<integrator>Euler</integrator>"), "x.xml"), Error);
}

TEST(ForwardSettings, ConvertsATopLevelControlsFile) {
  const ForwardSettings s =
      parseForwardSettings(withBody("<controls_file>old_controls.xml</controls_file>"), "x.xml");
  ASSERT_EQ(s.controllers.size(), 1u);
  EXPECT_EQ(s.controllers[0].controlsFile, "old_controls.xml");
}

TEST(ForwardSettings, ReadsPre40ControllerFlags) {
  const ForwardSettings s = parseForwardSettings(
      withBody("<ControllerSet><objects><ControlSetController name=\"c\">"
               "<isDisabled>true</isDisabled><controls_file>c.xml</controls_file>"
               "</ControlSetController><PrescribedController name=\"p\"/></objects>"
               "</ControllerSet>"),
      "x.xml");
  ASSERT_EQ(s.controllers.size(), 1u);
  EXPECT_FALSE(s.controllers[0].enabled);
  ASSERT_EQ(s.unsupportedControllers.size(), 1u);
  EXPECT_NE(s.unsupportedControllers[0].find("PrescribedController"), std::string::npos);
}

TEST(ForwardSettings, RefusesANegativeTimeRange) {
  try {
    parseForwardSettings(withBody("<initial_time>0.5</initial_time><final_time>0.1</final_time>"),
                         "setup.xml");
    FAIL() << "accepted a final time before the initial time";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("setup.xml"), std::string::npos) << what;
    EXPECT_NE(what.find("before <initial_time>"), std::string::npos) << what;
  }
}

TEST(ForwardSettings, RefusesBadNumbers) {
  EXPECT_THROW(parseForwardSettings(
                   withBody("<integrator_error_tolerance>0</integrator_error_tolerance>"), "x.xml"),
               Error);
  EXPECT_THROW(
      parseForwardSettings(
          withBody("<minimum_integrator_step_size>2</minimum_integrator_step_size>"), "x.xml"),
      Error);
  EXPECT_THROW(parseForwardSettings(withBody("<final_time>NaN</final_time>"), "x.xml"), Error);
  EXPECT_THROW(parseForwardSettings(withBody("<report_interval>-1</report_interval>"), "x.xml"),
               Error);
}

TEST(ForwardSettings, WarnsAboutElementsItDoesNotUse) {
  test::LogCapture log;
  parseForwardSettings(withBody("<something_else>1</something_else>"), "x.xml");
  EXPECT_TRUE(log.contains("<something_else>")) << log.getText();
}

TEST(ForwardSettings, RefusesOtherTools) {
  EXPECT_THROW(
      parseForwardSettings("<OpenSimDocument><InverseDynamicsTool/></OpenSimDocument>", "x.xml"),
      Error);
}

}  // namespace
}  // namespace kinesim
