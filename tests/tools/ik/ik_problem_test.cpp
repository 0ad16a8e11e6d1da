// Which markers IK uses and with what weight, the coordinate references, and
// the warnings and errors for tasks the model or the data lack (section 3.2
// and 3.3 of the OpenSim reference).
#include <gtest/gtest.h>

#include "core/error.h"
#include "core/functions/function_types.h"
#include "core/io/trc.h"
#include "core/model/model.h"
#include "core/model/osim_reader.h"
#include "support/test_paths.h"
#include "tools/ik/ik_problem.h"
#include "tools/ik/ik_settings.h"

namespace kinesim {
namespace {

struct Leg39 {
  std::unique_ptr<Model> model;
  MarkerData markers;
  Leg39() {
    OsimReadOptions o;
    o.findMeshes = false;
    o.logWarnings = false;
    model = loadModel(test::getSourcePath("models/leg39/leg39.osim"), o);
    markers = readTrc(test::getSourcePath("data/leg39/leg39_swing.trc"));
  }
};

IKTask markerTask(const std::string& name, double weight, bool apply = true) {
  IKTask t;
  t.name = name;
  t.weight = weight;
  t.apply = apply;
  return t;
}

IKTask coordinateTask(const std::string& name, double weight, IKCoordinateValueType type,
                      double value = 0) {
  IKTask t;
  t.type = IKTaskType::Coordinate;
  t.name = name;
  t.weight = weight;
  t.valueType = type;
  t.value = value;
  return t;
}

std::vector<std::string> namesOf(const InverseKinematicsProblem& p) {
  std::vector<std::string> n;
  for (const IKMarkerGoal& g : p.markers) n.push_back(g.name);
  return n;
}

TEST(IKProblem, TutorialTasksSelectNineMarkersInFileOrder) {
  const Leg39 leg;
  const InverseKinematicsSettings s =
      readInverseKinematicsSettings(test::getSourcePath("data/leg39/leg39_swing_IK_Setup.xml"));
  test::LogCapture log;
  const InverseKinematicsProblem p =
      buildInverseKinematicsProblem(*leg.model, leg.markers, nullptr, s.tasks, 20, "setup.xml");
  const std::vector<std::string> expected = {"R.Thigh.Upper", "R.Thigh.Front", "R.Thigh.Rear",
                                             "R.Shank.Upper", "R.Shank.Front", "R.Shank.Rear",
                                             "R.Heel",        "R.Midfoot.Lat", "R.Toe.Tip"};
  EXPECT_EQ(namesOf(p), expected);
  double total = 0;
  for (const IKMarkerGoal& g : p.markers) total += g.weight;
  EXPECT_NEAR(total, 106.02, 1e-12);
  EXPECT_EQ(p.markers.back().weight, 100);
  // Each goal knows its file column and its body point.
  const IKMarkerGoal& heel = p.markers[6];
  EXPECT_EQ(leg.markers.markerNames[heel.fileColumn], "R.Heel");
  EXPECT_EQ(heel.body, leg.model->getDescription().findBody("calcn_r"));
  EXPECT_NEAR(heel.stationInBody[1], 0.057641, 1e-12);
  // The other 32 file columns are simply not selected: no warning.
  EXPECT_EQ(log.getText(), "");
  EXPECT_TRUE(p.coordinateGoals.empty());
}

TEST(IKProblem, WithoutMarkerTasksEveryModelMarkerInTheFileIsUsed) {
  const Leg39 leg;
  test::LogCapture log;
  const InverseKinematicsProblem p =
      buildInverseKinematicsProblem(*leg.model, leg.markers, nullptr, {}, 20, "setup.xml");
  ASSERT_EQ(p.markers.size(), 12u);
  EXPECT_EQ(p.markers[0].name, "R.ASIS");
  for (const IKMarkerGoal& g : p.markers) EXPECT_EQ(g.weight, 1);
  // The file's other markers are named in one warning.
  EXPECT_TRUE(log.contains("the model has no marker for 29 marker(s)")) << log.getText();
  EXPECT_TRUE(log.contains("L.Thigh.Upper")) << log.getText();
}

TEST(IKProblem, UnusableTasksWarnAndAreIgnored) {
  const Leg39 leg;
  MarkerData data = leg.markers;
  // A model marker the file lacks.
  data.markerNames[data.findMarker("R.Heel")] = "R.Heel.Renamed";
  test::LogCapture log;
  const InverseKinematicsProblem p = buildInverseKinematicsProblem(
      *leg.model, data, nullptr,
      {markerTask("R.Thigh.Upper", 1), markerTask("R.Thigh.Front", 1),
       markerTask("R.Shank.Upper", 1), markerTask("R.Shank.Front", 0),
       markerTask("Not.A.Marker", 5), markerTask("R.Heel", 1), markerTask("R.Toe.Tip", 1, false),
       coordinateTask("no_such_coordinate", 1, IKCoordinateValueType::DefaultValue)},
      20, "setup.xml");
  EXPECT_EQ(namesOf(p), (std::vector<std::string>{"R.Thigh.Upper", "R.Thigh.Front", "R.Shank.Upper",
                                                  "R.Shank.Front"}));
  // A weight-0 task keeps its marker in use (reported, not fitted).
  EXPECT_EQ(p.markers[3].weight, 0);
  EXPECT_TRUE(
      log.contains("setup.xml: the IKMarkerTask 'Not.A.Marker' names a marker the model "
                   "does not have; the task is ignored."))
      << log.getText();
  EXPECT_TRUE(log.contains("the IKMarkerTask 'R.Heel' has no column in the marker file"))
      << log.getText();
  EXPECT_TRUE(log.contains("'no_such_coordinate' names a coordinate the model does not have"))
      << log.getText();
  EXPECT_FALSE(log.contains("R.Toe.Tip")) << "apply=false is as if absent";
}

TEST(IKProblem, FewMarkersWarnAndNoneFails) {
  const Leg39 leg;
  {
    test::LogCapture log;
    buildInverseKinematicsProblem(*leg.model, leg.markers, nullptr,
                                  {markerTask("R.Heel", 1), markerTask("R.Toe.Tip", 1)}, 20,
                                  "s.xml");
    EXPECT_TRUE(log.contains("only 2 marker(s) in use")) << log.getText();
  }
  try {
    buildInverseKinematicsProblem(*leg.model, leg.markers, nullptr,
                                  {markerTask("Nothing", 1), markerTask("L.Heel", 1)}, 20, "s.xml");
    FAIL() << "no usable marker must fail";
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("s.xml: no marker can be used"), std::string::npos) << m;
    EXPECT_NE(m.find("in an applied IKMarkerTask"), std::string::npos) << m;
  }
}

TEST(IKProblem, CoordinateReferences) {
  const Leg39 leg;
  const ModelDescription& m = leg.model->getDescription();
  // A coordinate file in degrees (OpenSim's convention for from_file).
  Table coords({"hip_angle_r", "pelvis_tx"});
  coords.setInDegrees(true);
  for (int i = 0; i < 8; ++i) coords.appendRow(0.1 * i, {10.0 * i, 0.01 * i});
  const InverseKinematicsProblem p = buildInverseKinematicsProblem(
      *leg.model, leg.markers, &coords,
      {markerTask("R.Heel", 1), markerTask("R.Toe.Tip", 1), markerTask("R.Shank.Upper", 1),
       markerTask("R.Thigh.Upper", 1),
       coordinateTask("knee_angle_r", 2, IKCoordinateValueType::ManualValue, -0.5),
       coordinateTask("ankle_angle_r", 3, IKCoordinateValueType::DefaultValue),
       coordinateTask("hip_angle_r", 4, IKCoordinateValueType::FromFile),
       coordinateTask("pelvis_tx", 5, IKCoordinateValueType::FromFile),
       coordinateTask("subtalar_angle_r", 6, IKCoordinateValueType::ManualValue, 0.2),
       coordinateTask("pelvis_ty", 0, IKCoordinateValueType::DefaultValue)},
      20, "s.xml");
  // Weight 0 drops a goal; a locked coordinate with a task is held instead.
  ASSERT_EQ(p.coordinateGoals.size(), 4u);
  EXPECT_EQ(p.coordinateGoals[0].coordinate, m.findCoordinate("knee_angle_r"));
  EXPECT_EQ(p.coordinateGoals[0].reference->calcValue(0.3), -0.5);  // no degree conversion
  EXPECT_EQ(p.coordinateGoals[1].reference->calcValue(0.3), 0.0);   // its default
  EXPECT_NEAR(p.coordinateGoals[2].reference->calcValue(0.3), 30 * SimTK::Pi / 180, 1e-9);
  EXPECT_NEAR(p.coordinateGoals[3].reference->calcValue(0.3), 0.03, 1e-9);  // metres as is
  EXPECT_TRUE(p.lockedWithTask[m.findCoordinate("subtalar_angle_r")]);
  EXPECT_FALSE(p.lockedWithTask[m.findCoordinate("mtp_angle_r")]);
  // from_file without data, or without the column: clear errors.
  const std::vector<IKTask> fromFile = {
      markerTask("R.Heel", 1), coordinateTask("knee_angle_r", 1, IKCoordinateValueType::FromFile)};
  try {
    buildInverseKinematicsProblem(*leg.model, leg.markers, nullptr, fromFile, 20, "s.xml");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("no coordinate_file is given"), std::string::npos);
  }
  try {
    buildInverseKinematicsProblem(*leg.model, leg.markers, &coords, fromFile, 20, "s.xml");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("has no column 'knee_angle_r'"), std::string::npos);
  }
}

}  // namespace
}  // namespace kinesim
