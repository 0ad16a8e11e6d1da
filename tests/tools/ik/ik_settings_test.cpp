// Reading and writing InverseKinematicsTool setups: the tutorial's 30000
// file, a 40000 file with every property, the round trip, path resolution,
// and clear errors for malformed setups.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "support/test_paths.h"
#include "tools/ik/ik_settings.h"

namespace kinesim {
namespace {

std::string errorOf(const std::string& text, const std::string& path = "bad_setup.xml") {
  try {
    parseInverseKinematicsSettings(text, path);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

std::string setup(const std::string& body) {
  return "<?xml version=\"1.0\"?>\n<OpenSimDocument Version=\"40000\">\n"
         "<InverseKinematicsTool name=\"t\">\n" +
         body + "\n</InverseKinematicsTool>\n</OpenSimDocument>\n";
}

const char* kFullSetup = R"(<?xml version="1.0" encoding="UTF-8" ?>
<OpenSimDocument Version="40000">
  <InverseKinematicsTool name="subject01_ik">
    <results_directory>Results</results_directory>
    <model_file>../models/leg39.osim</model_file>
    <constraint_weight>Infinity</constraint_weight>
    <accuracy>1e-6</accuracy>
    <IKTaskSet name="tasks">
      <objects>
        <IKMarkerTask name="R.Toe.Tip"><apply>true</apply><weight>100</weight></IKMarkerTask>
        <IKMarkerTask name="R.Heel"><apply>false</apply><weight>0.5</weight></IKMarkerTask>
        <IKCoordinateTask name="subtalar_angle_r">
          <apply>true</apply><weight>1000</weight>
          <value_type>manual_value</value_type><value>0.1</value>
        </IKCoordinateTask>
        <IKCoordinateTask name="hip_angle_r">
          <apply>true</apply><weight>2.5</weight><value_type>from_file</value_type>
        </IKCoordinateTask>
        <IKCoordinateTask name="ankle_angle_r"><weight>1</weight></IKCoordinateTask>
      </objects>
      <groups/>
    </IKTaskSet>
    <marker_file>trials/walk.trc</marker_file>
    <coordinate_file>trials/walk_coordinates.mot</coordinate_file>
    <time_range> 0.1 0.4</time_range>
    <report_errors>false</report_errors>
    <output_motion_file>Results/walk_ik.mot</output_motion_file>
    <report_marker_locations>true</report_marker_locations>
  </InverseKinematicsTool>
</OpenSimDocument>
)";

TEST(IKSettings, ReadsTheTutorialSetup) {
  test::LogCapture log;
  const InverseKinematicsSettings s = readInverseKinematicsSettings(
      test::getSharedPath("reference/leg39_ik/leg39_swing_IK_Setup.xml"));
  EXPECT_EQ(s.name, "leg39_IKTool");
  EXPECT_EQ(s.modelFile, "leg39.osim");
  EXPECT_EQ(s.markerFile, "leg39_swing.trc");
  EXPECT_EQ(s.coordinateFile, "");
  EXPECT_EQ(s.outputMotionFile, "leg39_swing_ik.sto");
  EXPECT_EQ(s.resultsDirectory, "");
  EXPECT_EQ(s.constraintWeight, 20);
  EXPECT_EQ(s.accuracy, 1e-5);  // written 1e-005
  EXPECT_EQ(s.taskSetName, "leg39_IK");
  ASSERT_EQ(s.tasks.size(), 9u);
  const char* names[9] = {"R.Thigh.Upper", "R.Thigh.Front", "R.Thigh.Rear",
                          "R.Shank.Upper", "R.Shank.Front", "R.Shank.Rear",
                          "R.Heel",        "R.Midfoot.Lat", "R.Toe.Tip"};
  const double weights[9] = {1, 1, 1, 1, 1, 1, 0.01, 0.01, 100};
  for (int i = 0; i < 9; ++i) {
    EXPECT_EQ(s.tasks[i].type, IKTaskType::Marker);
    EXPECT_EQ(s.tasks[i].name, names[i]);
    EXPECT_TRUE(s.tasks[i].apply);
    EXPECT_EQ(s.tasks[i].weight, weights[i]);
  }
  // The empty time_range is ignored with a warning, as OpenSim does.
  EXPECT_TRUE(std::isinf(s.timeRange[0]) && s.timeRange[0] < 0);
  EXPECT_TRUE(std::isinf(s.timeRange[1]) && s.timeRange[1] > 0);
  EXPECT_TRUE(log.contains("<time_range> is empty")) << log.getText();
  EXPECT_TRUE(s.reportErrors);
  EXPECT_FALSE(s.reportMarkerLocations);
}

TEST(IKSettings, ReadsEveryProperty) {
  const InverseKinematicsSettings s = parseInverseKinematicsSettings(kFullSetup, "/data/ik.xml");
  EXPECT_EQ(s.name, "subject01_ik");
  EXPECT_TRUE(std::isinf(s.constraintWeight));
  EXPECT_EQ(s.accuracy, 1e-6);
  ASSERT_EQ(s.tasks.size(), 5u);
  EXPECT_FALSE(s.tasks[1].apply);
  EXPECT_EQ(s.tasks[2].type, IKTaskType::Coordinate);
  EXPECT_EQ(s.tasks[2].valueType, IKCoordinateValueType::ManualValue);
  EXPECT_EQ(s.tasks[2].value, 0.1);
  EXPECT_EQ(s.tasks[3].valueType, IKCoordinateValueType::FromFile);
  // Defaults: apply true, value_type default_value, value 0.
  EXPECT_TRUE(s.tasks[4].apply);
  EXPECT_EQ(s.tasks[4].valueType, IKCoordinateValueType::DefaultValue);
  EXPECT_EQ(s.timeRange[0], 0.1);
  EXPECT_EQ(s.timeRange[1], 0.4);
  EXPECT_FALSE(s.reportErrors);
  EXPECT_TRUE(s.reportMarkerLocations);
  ASSERT_NE(s.findTask(IKTaskType::Coordinate, "hip_angle_r"), nullptr);
  EXPECT_EQ(s.findTask(IKTaskType::Marker, "hip_angle_r"), nullptr);
  // Paths resolve against the setup's folder.
  EXPECT_EQ(s.resolvePath(s.modelFile), "/models/leg39.osim");
  EXPECT_EQ(s.resolvePath(s.markerFile), "/data/trials/walk.trc");
  EXPECT_EQ(s.getOutputMotionPath(), "/data/Results/walk_ik.mot");
  EXPECT_EQ(s.getMarkerErrorsPath(), "/data/Results/subject01_ik_ik_marker_errors.sto");
  EXPECT_EQ(s.getMarkerLocationsPath(), "/data/Results/subject01_ik_ik_model_marker_locations.sto");
}

TEST(IKSettings, DefaultsFollowOpenSim) {
  const InverseKinematicsSettings s = parseInverseKinematicsSettings(setup(""), "/x/s.xml");
  EXPECT_TRUE(std::isinf(s.constraintWeight));  // strict constraints
  EXPECT_EQ(s.accuracy, 1e-5);
  EXPECT_TRUE(s.reportErrors);
  EXPECT_FALSE(s.reportMarkerLocations);
  EXPECT_TRUE(s.tasks.empty());
  // An empty results_directory is the setup's folder.
  EXPECT_EQ(s.getMarkerErrorsPath(), "/x/t_ik_marker_errors.sto");
  // "Unassigned" is OpenSim's empty file name.
  const InverseKinematicsSettings u = parseInverseKinematicsSettings(
      setup("<coordinate_file>Unassigned</coordinate_file>"), "s.xml");
  EXPECT_EQ(u.coordinateFile, "");
}

TEST(IKSettings, SavingAndRereadingGivesTheSameSettings) {
  const std::string dir = test::makeOutputDir("ik_settings_round_trip");
  for (const InverseKinematicsSettings& original :
       {readInverseKinematicsSettings(test::getSourcePath("data/leg39/leg39_swing_IK_Setup.xml")),
        parseInverseKinematicsSettings(kFullSetup, dir + "/full.xml")}) {
    const std::string path = dir + "/" + original.name + "_saved.xml";
    writeInverseKinematicsSettings(path, original);
    const InverseKinematicsSettings again = readInverseKinematicsSettings(path);
    EXPECT_EQ(again, original) << test::readFile(path);
    // And the text is stable: writing the re-read settings gives the same file.
    EXPECT_EQ(formatInverseKinematicsSettings(again), test::readFile(path));
  }
  // Infinity is written as OpenSim writes it.
  const InverseKinematicsSettings full = parseInverseKinematicsSettings(kFullSetup, "f.xml");
  const std::string text = formatInverseKinematicsSettings(full);
  EXPECT_NE(text.find("<constraint_weight>Inf</constraint_weight>"), std::string::npos) << text;
  EXPECT_NE(text.find("<OpenSimDocument Version=\"40000\">"), std::string::npos);
}

TEST(IKSettings, TasksCanComeFromAnotherFile) {
  const std::string dir = test::makeOutputDir("ik_settings_task_file");
  test::writeFile(dir + "/tasks.xml", R"(<OpenSimDocument Version="40000"><IKTaskSet name="leg">
<objects><IKMarkerTask name="R.Heel"><weight>2</weight></IKMarkerTask></objects></IKTaskSet>
</OpenSimDocument>)");
  test::writeFile(dir + "/setup.xml", setup("<IKTaskSet file=\"tasks.xml\"/>"));
  const InverseKinematicsSettings s = readInverseKinematicsSettings(dir + "/setup.xml");
  ASSERT_EQ(s.tasks.size(), 1u);
  EXPECT_EQ(s.tasks[0].name, "R.Heel");
  EXPECT_EQ(s.tasks[0].weight, 2);
  EXPECT_EQ(s.taskSetName, "leg");
}

TEST(IKSettings, MalformedSetupsGiveClearErrors) {
  // A weight that is negative, not a number, or NaN: file, line, element.
  const std::string negative =
      errorOf(setup("<IKTaskSet><objects>\n<IKMarkerTask name=\"R.Heel\"><weight>-1</weight>"
                    "</IKMarkerTask></objects></IKTaskSet>"));
  EXPECT_NE(negative.find("bad_setup.xml:5"), std::string::npos) << negative;
  EXPECT_NE(negative.find("weight -1"), std::string::npos) << negative;
  EXPECT_NE(negative.find(">= 0"), std::string::npos) << negative;
  const std::string word =
      errorOf(setup("<IKTaskSet><objects><IKMarkerTask name=\"R.Heel\"><weight>heavy</weight>"
                    "</IKMarkerTask></objects></IKTaskSet>"));
  EXPECT_NE(word.find("'heavy' is not a number"), std::string::npos) << word;
  const std::string nan =
      errorOf(setup("<IKTaskSet><objects><IKCoordinateTask name=\"q\"><weight>NaN</weight>"
                    "</IKCoordinateTask></objects></IKTaskSet>"));
  EXPECT_NE(nan.find("weight NaN"), std::string::npos) << nan;
  // Bad time ranges.
  EXPECT_NE(errorOf(setup("<time_range>0.5</time_range>")).find("needs two numbers"),
            std::string::npos);
  EXPECT_NE(errorOf(setup("<time_range>0.5 0.1</time_range>")).find("not a time range"),
            std::string::npos);
  EXPECT_NE(errorOf(setup("<time_range>start end</time_range>")).find("'start' is not a number"),
            std::string::npos);
  // Constraint weight and accuracy.
  EXPECT_NE(errorOf(setup("<constraint_weight>-20</constraint_weight>")).find("constraint_weight"),
            std::string::npos);
  EXPECT_NE(errorOf(setup("<accuracy>0</accuracy>")).find("accuracy"), std::string::npos);
  // Unknown value_type, duplicated task, task without a name.
  EXPECT_NE(errorOf(setup("<IKTaskSet><objects><IKCoordinateTask name=\"q\"><value_type>"
                          "guess</value_type></IKCoordinateTask></objects></IKTaskSet>"))
                .find("'guess' is not a value_type"),
            std::string::npos);
  EXPECT_NE(errorOf(setup("<IKTaskSet><objects><IKMarkerTask name=\"a\"/><IKMarkerTask "
                          "name=\"a\"/></objects></IKTaskSet>"))
                .find("listed twice"),
            std::string::npos);
  EXPECT_NE(
      errorOf(setup("<IKTaskSet><objects><IKMarkerTask/></objects></IKTaskSet>")).find("no name"),
      std::string::npos);
  // Another tool's setup, a missing file, broken XML.
  EXPECT_NE(errorOf("<OpenSimDocument><InverseDynamicsTool/></OpenSimDocument>")
                .find("not an inverse kinematics setup"),
            std::string::npos);
  try {
    readInverseKinematicsSettings("/nonexistent/setup.xml");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/setup.xml"), std::string::npos);
  }
  EXPECT_NE(errorOf("<OpenSimDocument><InverseKinematicsTool>").find("malformed XML"),
            std::string::npos);
}

TEST(IKSettings, SolverMethodIsReadWrittenAndChecked) {
  // Absent (every OpenSim setup) or "fast": Kinesim's own solver.
  EXPECT_EQ(parseInverseKinematicsSettings(setup(""), "s.xml").solver, IKSolverMethod::Fast);
  EXPECT_EQ(parseInverseKinematicsSettings(setup("<solver>fast</solver>"), "s.xml").solver,
            IKSolverMethod::Fast);
  InverseKinematicsSettings s =
      parseInverseKinematicsSettings(setup("<solver>simbody_assembler</solver>"), "s.xml");
  EXPECT_EQ(s.solver, IKSolverMethod::SimbodyAssembler);
  // Written only when it is not the default, so OpenSim setups stay as they were.
  EXPECT_NE(formatInverseKinematicsSettings(s).find("<solver>simbody_assembler</solver>"),
            std::string::npos);
  EXPECT_EQ(parseInverseKinematicsSettings(formatInverseKinematicsSettings(s), "s.xml"), s);
  s.solver = IKSolverMethod::Fast;
  EXPECT_EQ(formatInverseKinematicsSettings(s).find("<solver"), std::string::npos);
  EXPECT_NE(s, parseInverseKinematicsSettings(setup("<solver>simbody_assembler</solver>"), "s"));
  // Anything else names the line and the choices.
  const std::string e = errorOf(setup("\n<solver>ipopt</solver>"));
  EXPECT_NE(e.find("bad_setup.xml:"), std::string::npos) << e;
  EXPECT_NE(e.find("'ipopt' is not a solver; use fast"), std::string::npos) << e;
  EXPECT_NE(e.find("simbody_assembler"), std::string::npos) << e;
}

TEST(IKSettings, WeightsMustBeFiniteNumbers) {
  // Infinite, overflowing, empty-looking or comma-decimal weights, in marker
  // and coordinate tasks alike, each name the task element and the value.
  const std::string inf =
      errorOf(setup("<IKTaskSet><objects><IKMarkerTask name=\"R.Heel\"><weight>Infinity</weight>"
                    "</IKMarkerTask></objects></IKTaskSet>"));
  EXPECT_NE(inf.find("has the weight Inf"), std::string::npos) << inf;
  EXPECT_NE(inf.find("finite number >= 0"), std::string::npos) << inf;
  const std::string huge =
      errorOf(setup("<IKTaskSet><objects><IKCoordinateTask name=\"knee_angle_r\"><weight>1e999"
                    "</weight></IKCoordinateTask></objects></IKTaskSet>"));
  EXPECT_NE(huge.find("bad_setup.xml:"), std::string::npos) << huge;
  EXPECT_NE(huge.find("'1e999' is out of the range of a double"), std::string::npos) << huge;
  const std::string comma =
      errorOf(setup("<IKTaskSet><objects><IKMarkerTask name=\"R.Heel\"><weight>0,5</weight>"
                    "</IKMarkerTask></objects></IKTaskSet>"));
  EXPECT_NE(comma.find("'0,5' is not a number"), std::string::npos) << comma;
  const std::string coordinate =
      errorOf(setup("<IKTaskSet><objects>\n\n<IKCoordinateTask name=\"hip_angle_r\">"
                    "<weight>-0.5</weight></IKCoordinateTask></objects></IKTaskSet>"));
  EXPECT_NE(coordinate.find("bad_setup.xml:6"), std::string::npos) << coordinate;
  EXPECT_NE(coordinate.find("has the weight -0.5"), std::string::npos) << coordinate;
  // A weight of 0 is allowed: it turns the task off.
  EXPECT_EQ(errorOf(setup("<IKTaskSet><objects><IKMarkerTask name=\"R.Heel\"><weight>0</weight>"
                          "</IKMarkerTask></objects></IKTaskSet>")),
            "");
}

TEST(IKSettings, ValidationCatchesWhatCodeSets) {
  InverseKinematicsSettings s;
  s.setupFile = "gui.xml";
  IKTask t;
  t.name = "R.Heel";
  t.weight = -2;
  s.tasks.push_back(t);
  try {
    validateInverseKinematicsSettings(s);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("'R.Heel' has the weight -2"), std::string::npos)
        << e.what();
  }
  s.tasks[0].weight = 1;
  s.timeRange = {0.4, 0.1};
  EXPECT_THROW(validateInverseKinematicsSettings(s), Error);
  s.timeRange = {0.1, 0.4};
  EXPECT_NO_THROW(validateInverseKinematicsSettings(s));
  // Writing refuses invalid settings rather than saving them.
  s.constraintWeight = std::nan("");
  EXPECT_THROW(writeInverseKinematicsSettings(test::makeOutputDir("ik_invalid") + "/s.xml", s),
               Error);
}

}  // namespace
}  // namespace kinesim
