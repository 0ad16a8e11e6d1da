// Reading .osim files into a ModelDescription: leg39's structure, the rules
// for coordinates, couplers and muscles, and clear errors on bad input.
#include "core/model/osim_reader.h"

#include "core/model/model.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "support/test_paths.h"

namespace kinesim {
namespace {

OsimReadOptions sharedGeometry() {
  OsimReadOptions o;
  o.meshSearchPaths = {test::getSharedPath("opensim-models/Geometry")};
  return o;
}

std::string errorOf(const std::string& text, const std::string& name = "bad.osim") {
  try {
    OsimReadOptions o;
    o.logWarnings = false;
    parseOsim(text, name, o);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(OsimReader, Leg39Structure) {
  const ModelDescription m =
      readOsim(test::getSharedPath("opensim-models/Models/Leg39/leg39.osim"), sharedGeometry());
  EXPECT_EQ(m.name, "leg39");
  EXPECT_EQ(m.fileVersion, 40000);
  EXPECT_EQ(m.bodies.size(), 8u);  // ground + 7
  EXPECT_EQ(m.joints.size(), 7u);
  EXPECT_EQ(m.coordinates.size(), 14u);
  EXPECT_EQ(m.couplers.size(), 5u);
  EXPECT_EQ(m.muscles.size(), 9u);
  EXPECT_EQ(m.markers.size(), 12u);
  EXPECT_TRUE(m.isFullyLoaded());
  EXPECT_EQ(m.getNumMeshes(), 10);
  EXPECT_EQ(m.getNumMeshesFound(), 10);

  std::vector<std::string> freeCoords, locked, coupled;
  for (int c = 0; c < static_cast<int>(m.coordinates.size()); ++c) {
    if (m.coordinates[c].locked)
      locked.push_back(m.coordinates[c].name);
    else if (m.isDependent(c))
      coupled.push_back(m.coordinates[c].name);
    else if (m.isFree(c))
      freeCoords.push_back(m.coordinates[c].name);
  }
  EXPECT_EQ(freeCoords, (std::vector<std::string>{"pelvis_tx", "pelvis_ty", "pelvis_tz",
                                                  "hip_angle_r", "knee_angle_r", "ankle_angle_r"}));
  EXPECT_EQ(locked, (std::vector<std::string>{"pelvis_tilt", "subtalar_angle_r", "mtp_angle_r"}));
  EXPECT_EQ(coupled.size(), 5u);
  for (const CouplerDescription& k : m.couplers) {
    ASSERT_EQ(k.independentCoordinates.size(), 1u);
    EXPECT_EQ(m.coordinates[k.independentCoordinates[0]].name, "knee_angle_r");
  }
  EXPECT_EQ(m.getNumOpenSimStateVariables(), 46);
  EXPECT_EQ(m.getNumIndependentStates(), 30);

  // Motion types from the transforms: all leg39 coordinates are linear with
  // slope 1, so rotations are rotational and translations translational.
  EXPECT_EQ(m.coordinates[m.findCoordinate("pat_angle_r")].motionType, MotionType::Rotational);
  EXPECT_EQ(m.coordinates[m.findCoordinate("tib_tx_r")].motionType, MotionType::Translational);

  // Body and joint data as the reference tables give them.
  const BodyDescription& femur = m.bodies[m.findBody("femur_r")];
  EXPECT_DOUBLE_EQ(femur.mass, 8.54926632);
  EXPECT_DOUBLE_EQ(femur.massCenter[1], -0.199543);
  EXPECT_DOUBLE_EQ(femur.inertia[0], 0.169564);
  const JointDescription& hip = m.joints[m.findJoint("hip_r")];
  EXPECT_EQ(m.bodies[hip.getParentBody()].name, "pelvis");
  EXPECT_NEAR(hip.parentFrame.X_BF.p()[2], 0.0873398, 1e-12);
  const JointDescription& ankle = m.joints[m.findJoint("ankle_r")];
  EXPECT_NEAR(ankle.spatialTransform[0].axis[2], 0.979, 1e-12);

  // Muscle parameters, with Thelen's defaults where the file is silent.
  const MuscleDescription& psoas = m.muscles[m.findMuscle("psoas_r")];
  EXPECT_DOUBLE_EQ(psoas.maxIsometricForce, 2342);
  EXPECT_DOUBLE_EQ(psoas.thelen.fmaxTendonStrain, 0.033);
  EXPECT_DOUBLE_EQ(psoas.thelen.af, 0.3);
  EXPECT_DOUBLE_EQ(psoas.minControl, 0.01);
  EXPECT_DOUBLE_EQ(psoas.defaultActivation, 0.05);
  EXPECT_DOUBLE_EQ(psoas.defaultFiberLength, 0.1);
  ASSERT_EQ(psoas.path.points.size(), 5u);
  EXPECT_EQ(psoas.path.points[2].type, PathPointType::Conditional);
  EXPECT_EQ(m.coordinates[psoas.path.points[2].coordinate].name, "hip_angle_r");
  const MuscleDescription& rf = m.muscles[m.findMuscle("rect_fem_r")];
  EXPECT_EQ(rf.path.points[2].type, PathPointType::Moving);
  EXPECT_EQ(m.coordinates[rf.path.points[2].locationCoordinates[0]].name, "knee_angle_r");

  const MarkerDescription& heel = m.markers[m.findMarker("R.Heel")];
  EXPECT_EQ(m.bodies[heel.frame.body].name, "calcn_r");
  EXPECT_DOUBLE_EQ(heel.location[1], 0.057641);
}

TEST(OsimReader, ResolvesRelativePaths) {
  EXPECT_EQ(resolveComponentPath("/jointset/hip_r", "pelvis_offset"),
            "/jointset/hip_r/pelvis_offset");
  EXPECT_EQ(resolveComponentPath("/bodyset/b/geom", ".."), "/bodyset/b");
  EXPECT_EQ(resolveComponentPath("/x/y", "/bodyset/pelvis"), "/bodyset/pelvis");
  EXPECT_EQ(resolveComponentPath("/a/b/c", "../../d"), "/a/d");
}

const char* kTwoBodyHeader = R"(<?xml version="1.0"?>
<OpenSimDocument Version="40000"><Model name="m"><Ground name="ground"/>
<BodySet><objects>
<Body name="a"><mass>1</mass><mass_center>0 0 0</mass_center><inertia>1 1 1 0 0 0</inertia></Body>
</objects></BodySet>
)";

std::string twoBody(const std::string& rest) {
  return std::string(kTwoBodyHeader) + rest + "</Model></OpenSimDocument>";
}

const char* kPin = R"(<JointSet><objects><PinJoint name="j">
<socket_parent_frame>/ground</socket_parent_frame><socket_child_frame>/bodyset/a</socket_child_frame>
<coordinates><Coordinate name="q"><range>-1 1</range><clamped>true</clamped></Coordinate></coordinates>
</PinJoint></objects></JointSet>)";

TEST(OsimReader, SmallModelLoads) {
  OsimReadOptions o;
  o.logWarnings = false;
  const ModelDescription m = parseOsim(twoBody(kPin), "small.osim", o);
  ASSERT_EQ(m.joints.size(), 1u);
  EXPECT_EQ(m.joints[0].type, JointType::Pin);
  EXPECT_EQ(m.coordinates[0].name, "q");
  EXPECT_TRUE(m.coordinates[0].clamped);
}

TEST(OsimReader, ErrorsNameFileElementAndLine) {
  EXPECT_NE(errorOf("").find("bad.osim"), std::string::npos);
  EXPECT_NE(errorOf("").find("empty"), std::string::npos);
  EXPECT_NE(errorOf("<OpenSimDocument><Model name=\"m\">").find("malformed XML"),
            std::string::npos);
  EXPECT_NE(errorOf("<Foo/>").find("not an OpenSim model"), std::string::npos);
  EXPECT_NE(errorOf("<OpenSimDocument Version=\"40000\"/>").find("holds no <Model>"),
            std::string::npos);
  // A body with no joint.
  const std::string noJoint = errorOf(twoBody(""));
  EXPECT_NE(noJoint.find("bad.osim:4"), std::string::npos) << noJoint;
  EXPECT_NE(noJoint.find("'a' has no joint"), std::string::npos) << noJoint;
  // A joint whose parent frame does not exist.
  std::string missingParent = kPin;
  missingParent.replace(missingParent.find("/ground"), 7, "/bodyset/nothere");
  const std::string mp = errorOf(twoBody(missingParent));
  EXPECT_NE(mp.find("'/bodyset/nothere'"), std::string::npos) << mp;
  EXPECT_NE(mp.find("bad.osim:7"), std::string::npos) << mp;
  // A body missing its mass.
  std::string noMass = twoBody(kPin);
  noMass.replace(noMass.find("<mass>1</mass>"), 14, "");
  EXPECT_NE(errorOf(noMass).find("has no <mass>"), std::string::npos);
  // A clamped default outside its range.
  std::string outside = twoBody(kPin);
  outside.replace(outside.find("<range>"), 7, "<default_value>3</default_value><range>");
  EXPECT_NE(errorOf(outside).find("outside its range"), std::string::npos);
  // An unknown constraint type changes kinematics: refuse with its name.
  const std::string weld = errorOf(
      twoBody(std::string(kPin) +
              "<ConstraintSet><objects><WeldConstraint name=\"w\"/></objects></ConstraintSet>"));
  EXPECT_NE(weld.find("<WeldConstraint> 'w'"), std::string::npos) << weld;
  // A coupler naming a coordinate that does not exist.
  const std::string coupler =
      errorOf(twoBody(std::string(kPin) +
                      R"(<ConstraintSet><objects><CoordinateCouplerConstraint name="k">
      <coupled_coordinates_function><LinearFunction><coefficients>1 0</coefficients></LinearFunction></coupled_coordinates_function>
      <independent_coordinate_names>q</independent_coordinate_names>
      <dependent_coordinate_name>zz</dependent_coordinate_name></CoordinateCouplerConstraint></objects></ConstraintSet>)"));
  EXPECT_NE(coupler.find("'zz'"), std::string::npos) << coupler;
  // A coupler without a function.
  const std::string nofn =
      errorOf(twoBody(std::string(kPin) +
                      R"(<ConstraintSet><objects><CoordinateCouplerConstraint name="k">
      <independent_coordinate_names>q</independent_coordinate_names>
      <dependent_coordinate_name>q</dependent_coordinate_name></CoordinateCouplerConstraint></objects></ConstraintSet>)"));
  EXPECT_NE(nofn.find("coupled_coordinates_function"), std::string::npos) << nofn;
  // An unknown joint type.
  std::string ellipsoid = twoBody(kPin);
  ellipsoid.replace(ellipsoid.find("<PinJoint"), 9, "<EllipsoidJoint");
  ellipsoid.replace(ellipsoid.find("</PinJoint>"), 11, "</EllipsoidJoint>");
  EXPECT_NE(errorOf(ellipsoid).find("joint type Kinesim does not support"), std::string::npos);
}

TEST(OsimReader, CyclicJointsAreRefused) {
  const std::string text =
      R"(<OpenSimDocument Version="40000"><Model name="m"><Ground name="ground"/>
<BodySet><objects>
<Body name="a"><mass>1</mass><inertia>1 1 1 0 0 0</inertia></Body>
<Body name="b"><mass>1</mass><inertia>1 1 1 0 0 0</inertia></Body>
</objects></BodySet><JointSet><objects>
<PinJoint name="j0"><socket_parent_frame>/ground</socket_parent_frame><socket_child_frame>/bodyset/a</socket_child_frame></PinJoint>
<PinJoint name="j1"><socket_parent_frame>/bodyset/a</socket_parent_frame><socket_child_frame>/bodyset/b</socket_child_frame></PinJoint>
<PinJoint name="j2"><socket_parent_frame>/bodyset/b</socket_parent_frame><socket_child_frame>/bodyset/a</socket_child_frame></PinJoint>
</objects></JointSet></Model></OpenSimDocument>)";
  const std::string e = errorOf(text);
  EXPECT_NE(e.find("'j2' closes a loop"), std::string::npos) << e;
  EXPECT_NE(e.find("bad.osim:8"), std::string::npos) << e;
}

TEST(OsimReader, UnknownForceIsAWarningNotAFailure) {
  test::LogCapture log;
  const ModelDescription m = parseOsim(
      twoBody(std::string(kPin) +
              "<ForceSet><objects><HuntCrossleyForce name=\"contact\"/></objects></ForceSet>"),
      "w.osim");
  ASSERT_EQ(m.unsupported.size(), 1u);
  EXPECT_EQ(m.unsupported[0].typeName, "HuntCrossleyForce");
  EXPECT_FALSE(m.isFullyLoaded());
  EXPECT_TRUE(log.contains("w.osim:9: <HuntCrossleyForce> 'contact': not supported"))
      << log.getText();
}

TEST(OsimReader, MuscleWithOnePointIsRefused) {
  const std::string text = twoBody(std::string(kPin) + R"(<ForceSet><objects>
<Thelen2003Muscle name="m1"><GeometryPath><PathPointSet><objects>
<PathPoint name="p"><socket_parent_frame>/bodyset/a</socket_parent_frame><location>0 0 0</location></PathPoint>
</objects></PathPointSet></GeometryPath></Thelen2003Muscle></objects></ForceSet>)");
  const std::string e = errorOf(text);
  EXPECT_NE(e.find("1 path point(s)"), std::string::npos) << e;
}

}  // namespace
}  // namespace kinesim

namespace kinesim {
namespace {

// The same model in the pre-4.0 layout (a fixture written by
// scripts/make_osim30000_fixture.py from the 4.0 file) gives the same
// description and the same kinematics.
TEST(OsimReader, Version30000LayoutMatchesVersion40000) {
  OsimReadOptions o;
  o.findMeshes = false;
  o.logWarnings = false;
  const ModelDescription v4 = readOsim(test::getSourcePath("models/leg39/leg39.osim"), o);
  const ModelDescription v3 = readOsim(test::getSourcePath("tests/data/model/leg39_30000.osim"), o);
  EXPECT_EQ(v3.fileVersion, 30000);
  ASSERT_EQ(v3.bodies.size(), v4.bodies.size());
  ASSERT_EQ(v3.joints.size(), v4.joints.size());
  ASSERT_EQ(v3.coordinates.size(), v4.coordinates.size());
  ASSERT_EQ(v3.couplers.size(), v4.couplers.size());
  ASSERT_EQ(v3.markers.size(), v4.markers.size());
  ASSERT_EQ(v3.muscles.size(), v4.muscles.size());
  EXPECT_TRUE(v3.isFullyLoaded());
  for (size_t c = 0; c < v4.coordinates.size(); ++c) {
    EXPECT_EQ(v3.coordinates[c].name, v4.coordinates[c].name);
    EXPECT_EQ(v3.coordinates[c].locked, v4.coordinates[c].locked);
    EXPECT_EQ(v3.coordinates[c].motionType, v4.coordinates[c].motionType);
    EXPECT_EQ(v3.isDependent(static_cast<int>(c)), v4.isDependent(static_cast<int>(c)));
  }
  for (size_t b = 0; b < v4.bodies.size(); ++b)
    for (int i = 0; i < 6; ++i) EXPECT_DOUBLE_EQ(v3.bodies[b].inertia[i], v4.bodies[b].inertia[i]);
  // Pre-30513 files wrote min_control 0, which means "the default" (0.01).
  for (const MuscleDescription& m : v3.muscles) {
    EXPECT_DOUBLE_EQ(m.minControl, 0.01) << m.name;
    EXPECT_DOUBLE_EQ(m.maxControl, 1.0) << m.name;
    EXPECT_EQ(m.path.points.size(), v4.muscles[v3.findMuscle(m.name)].path.points.size());
  }
  Model a(v3), b(v4);
  SimTK::State sa = a.getDefaultState(), sb = b.getDefaultState();
  const double pose[14] = {0,     0.03, -1.13, 0.04,   0.2, -0.9, 0.004,
                           -0.47, 0.3,  0.045, -0.023, 0.1, 0,    0};
  for (int c = 0; c < 14; ++c) {
    sa.updQ()[a.getCoordinateQIndex(c)] = pose[c];
    sb.updQ()[b.getCoordinateQIndex(c)] = pose[c];
  }
  a.getSystem().realize(sa, SimTK::Stage::Position);
  b.getSystem().realize(sb, SimTK::Stage::Position);
  for (int mk = 0; mk < a.getNumMarkers(); ++mk) {
    const MarkerDescription& m3 = v3.markers[mk];
    const SimTK::Vec3 pa =
        a.getMobilizedBody(m3.frame.body).getBodyTransform(sa) * m3.getLocationInBody();
    const MarkerDescription& m4 = v4.markers[mk];
    const SimTK::Vec3 pb =
        b.getMobilizedBody(m4.frame.body).getBodyTransform(sb) * m4.getLocationInBody();
    EXPECT_LT((pa - pb).norm(), 1e-12) << m3.name;
  }
}

// Truncating a real model anywhere gives an error or a model, never a crash.
TEST(OsimReader, TruncatedFilesFailCleanly) {
  const std::string text = test::readFile(test::getSourcePath("models/leg39/leg39.osim"));
  OsimReadOptions o;
  o.findMeshes = false;
  o.logWarnings = false;
  int errors = 0;
  for (size_t n = 0; n < text.size(); n += 997) {
    try {
      parseOsim(text.substr(0, n), "cut.osim", o);
    } catch (const Error& e) {
      ++errors;
      EXPECT_NE(std::string(e.what()).find("cut.osim"), std::string::npos) << e.what();
    }
  }
  EXPECT_GT(errors, 100);
}

}  // namespace
}  // namespace kinesim
