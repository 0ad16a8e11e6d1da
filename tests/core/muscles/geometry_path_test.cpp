// Paths with wrap objects, on small models: tangent points inserted in the
// path, lengths, lengthening speeds, forces and moment arms. The pulley and
// perpendicular-wrap cases are those of OpenSim's own tests
// (OpenSim/Tests/Wrapping/testWrapping.cpp testWrapCylinder and
// testWrappingAlgorithm.cpp), with the values they assert.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "core/kinematics/kinematics.h"
#include "core/model/model.h"
#include "core/model/osim_reader.h"
#include "core/muscles/geometry_path.h"
#include "core/muscles/wrap_cylinder.h"
#include "core/muscles/wrap_sphere.h"

namespace kinesim {
namespace {

using SimTK::Vec3;

std::string vec(const Vec3& v) {
  std::ostringstream o;
  o.precision(17);
  o << v[0] << " " << v[1] << " " << v[2];
  return o.str();
}

std::string wrapXml(const std::string& type, const std::string& name, const std::string& size,
                    const Vec3& rotation = Vec3(0), const std::string& quadrant = "all",
                    bool active = true) {
  return "<" + type + " name=\"" + name + "\"><active>" + (active ? "true" : "false") +
         "</active><xyz_body_rotation>" + vec(rotation) +
         "</xyz_body_rotation><translation>0 0 0</translation><quadrant>" + quadrant +
         "</quadrant>" + size + "</" + type + ">";
}

struct PathPointSpec {
  std::string body;  // "ground" or "a"
  Vec3 location;
};

struct PathWrapSpec {
  std::string object;
  std::string range = "-1 -1";
};

struct MuscleSpec {
  std::string name;
  std::vector<PathPointSpec> points;
  std::vector<PathWrapSpec> wraps;
};

// Ground and one body "a" on a pin joint about z through the ground origin
// (coordinate q), with wrap objects on ground and on "a", and muscles.
std::unique_ptr<Model> makeModel(const std::string& groundWraps, const std::string& bodyWraps,
                                 const std::vector<MuscleSpec>& muscles) {
  std::string text = R"(<?xml version="1.0"?>
<OpenSimDocument Version="40000"><Model name="wraps"><Ground name="ground">
<WrapObjectSet><objects>)" +
                     groundWraps +
                     R"(</objects></WrapObjectSet></Ground>
<BodySet><objects><Body name="a"><mass>1</mass><mass_center>0 0 0</mass_center>
<inertia>0.1 0.1 0.1 0 0 0</inertia><WrapObjectSet><objects>)" +
                     bodyWraps + R"(</objects></WrapObjectSet></Body></objects></BodySet>
<JointSet><objects><PinJoint name="pin">
<socket_parent_frame>/ground</socket_parent_frame><socket_child_frame>/bodyset/a</socket_child_frame>
<coordinates><Coordinate name="q"><range>-4 4</range></Coordinate></coordinates>
</PinJoint></objects></JointSet><ForceSet><objects>)";
  for (const MuscleSpec& m : muscles) {
    text += "<Thelen2003Muscle name=\"" + m.name + "\"><GeometryPath><PathPointSet><objects>";
    for (size_t i = 0; i < m.points.size(); ++i)
      text += "<PathPoint name=\"" + m.name + std::to_string(i) + "\"><socket_parent_frame>" +
              (m.points[i].body == "ground" ? "/ground" : "/bodyset/" + m.points[i].body) +
              "</socket_parent_frame><location>" + vec(m.points[i].location) +
              "</location></PathPoint>";
    text += "</objects></PathPointSet><PathWrapSet><objects>";
    for (const PathWrapSpec& w : m.wraps)
      text += "<PathWrap><wrap_object>" + w.object +
              "</wrap_object><method>hybrid</method><range>" + w.range + "</range></PathWrap>";
    text += "</objects></PathWrapSet></GeometryPath></Thelen2003Muscle>";
  }
  text += "</objects></ForceSet></Model></OpenSimDocument>";
  OsimReadOptions o;
  o.logWarnings = false;
  o.findMeshes = false;
  return std::make_unique<Model>(parseOsim(text, "wraps.osim", o));
}

void pose(const Model& model, SimTK::State& s, double q) {
  setCoordinateValueRaw(model, s, 0, q);
  model.getSystem().realize(s, SimTK::Stage::Position);
}

double centralDifferenceMomentArm(const Model& model, SimTK::State& s, const MuscleDescription& m,
                                  double q) {
  const double h = 1e-6;
  pose(model, s, q + h);
  const double Lp = calcPathLength(model, s, m.path);
  pose(model, s, q - h);
  const double Lm = calcPathLength(model, s, m.path);
  pose(model, s, q);
  return -(Lp - Lm) / (2 * h);
}

// OpenSim's testWrapCylinder: a cord from ground round a pulley of radius r
// on the pin axis to a point on the body has moment arm r at every angle;
// the pulley fixed on ground or on the body gives the same lengths.
TEST(GeometryPathWrap, PulleyOnThePinAxisHasMomentArmRadius) {
  const double r = 0.25, off = std::sqrt(2.0) * r - 0.05;
  const std::string size = "<radius>0.25</radius><length>0.05</length>";
  const MuscleSpec onGround{
      "g", {{"ground", Vec3(-off, 0, 0)}, {"a", Vec3(off, 0, 0)}}, {{"pulley1"}}};
  const MuscleSpec onBody{
      "b", {{"ground", Vec3(-off, 0, 0)}, {"a", Vec3(off, 0, 0)}}, {{"pulley2"}}};
  const auto model = makeModel(wrapXml("WrapCylinder", "pulley1", size),
                               wrapXml("WrapCylinder", "pulley2", size), {onGround, onBody});
  const ModelDescription& md = model->getDescription();
  SimTK::State s = model->getDefaultState();
  PathWorkspace ws;
  for (int i = 0; i < 10; ++i) {
    const double q = i * SimTK::Pi / 20;
    pose(*model, s, q);
    const double ma1 = calcMomentArm(*model, s, md.muscles[0].path, 0, ws);
    const double ma2 = calcMomentArm(*model, s, md.muscles[1].path, 0, ws);
    EXPECT_NEAR(ma1, r, 1e-14) << q;
    EXPECT_NEAR(ma2, r, 1e-14) << q;
    const double L1 = calcPathLength(*model, s, md.muscles[0].path, ws);
    ASSERT_EQ(ws.points.size(), 4u);
    EXPECT_TRUE(ws.points[1].isWrapPoint() && ws.points[2].isWrapPoint());
    EXPECT_EQ(ws.points[1].body, 0);
    const double L2 = calcPathLength(*model, s, md.muscles[1].path, ws);
    EXPECT_EQ(ws.points[1].body, 1);
    EXPECT_NEAR(L1, L2, 1e-14);
    // By hand: two tangents of length sqrt(off^2 - r^2) and the arc between.
    const double t = std::sqrt(off * off - r * r);
    const double arc = r * (SimTK::Pi - q - 2 * std::acos(r / off));
    EXPECT_NEAR(L1, 2 * t + arc, 1e-14) << q;
    if (i > 0) {
      EXPECT_NEAR(ma1, centralDifferenceMomentArm(*model, s, md.muscles[0], q), 1e-8);
    }
  }
}

// OpenSim's testSingleWrapObjectPerpendicular: from (r - 0.1, r, 0) on
// ground over the object at the origin to (-r, r, 0) on the body; as the body
// turns by q the cord wraps r q more: length 2 r - 0.1 + r q, moment arm -r.
void checkPerpendicularWrap(const std::string& wrapObject, double armTolerance) {
  const double r = 0.5;
  const MuscleSpec m{"m", {{"ground", Vec3(r - 0.1, r, 0)}, {"a", Vec3(-r, r, 0)}}, {{"w"}}};
  const auto model = makeModel(wrapObject, "", {m});
  const MuscleDescription& md = model->getDescription().muscles[0];
  SimTK::State s = model->getDefaultState();
  PathWorkspace ws;
  double worstArm = 0;
  const int n = 100;
  for (int i = 0; i <= n; ++i) {
    const double q = i * SimTK::Pi / (2 * n);
    pose(*model, s, q);
    EXPECT_NEAR(calcPathLength(*model, s, md.path, ws), 2 * r - 0.1 + r * q, 1e-6) << q;
    const double ma = calcMomentArm(*model, s, md.path, 0, ws);
    worstArm = std::max(worstArm, std::fabs(ma + r));
    EXPECT_NEAR(ma, -r, armTolerance) << q;
  }
  std::printf("largest moment arm error %.2e m\n", worstArm);
}

TEST(GeometryPathWrap, PerpendicularWrapOverCylinder) {
  const std::string size = "<radius>0.5</radius><length>1</length>";
  for (double rz : {0.0, SimTK::Pi / 2, SimTK::Pi, -SimTK::Pi / 2})
    checkPerpendicularWrap(wrapXml("WrapCylinder", "w", size, Vec3(0, 0, rz)), 1e-12);
  checkPerpendicularWrap(wrapXml("WrapCylinder", "w", size, Vec3(0), "+y"), 1e-12);
}

TEST(GeometryPathWrap, PerpendicularWrapOverSphere) {
  const std::string size = "<radius>0.5</radius>";
  for (Vec3 rot : {Vec3(0), Vec3(0, 0, SimTK::Pi / 2), Vec3(0, 0, SimTK::Pi),
                   Vec3(0, SimTK::Pi / 2, 0), Vec3(SimTK::Pi, 0, 0), Vec3(-SimTK::Pi / 2, 0, 0)})
    checkPerpendicularWrap(wrapXml("WrapSphere", "w", size, rot), 1e-12);
  checkPerpendicularWrap(wrapXml("WrapSphere", "w", size, Vec3(0), "+y"), 1e-12);
}

// OpenSim allows 1e-4 here: the ellipsoid's tangent search stops short of
// exact tangency (we see 8e-6 m).
TEST(GeometryPathWrap, PerpendicularWrapOverSphericalEllipsoid) {
  const std::string size = "<dimensions>0.5 0.5 0.5</dimensions>";
  for (double rz : {0.0, SimTK::Pi / 2, SimTK::Pi, -SimTK::Pi / 2})
    checkPerpendicularWrap(wrapXml("WrapEllipsoid", "w", size, Vec3(0, 0, rz)), 2e-5);
  checkPerpendicularWrap(wrapXml("WrapEllipsoid", "w", size, Vec3(0), "+y"), 2e-5);
}

// OpenSim's testEllipsoidWrapLength: over a quarter of the ellipse of
// semi-axes r / cos(angle) and r, down to r below it: 2 r - 0.1 plus a
// quarter of the perimeter (Ramanujan), to 1e-4.
TEST(GeometryPathWrap, EllipsoidQuarterPerimeter) {
  const double r = 0.5;
  for (double angle = 0; angle < SimTK::Pi / 2 - .1; angle += SimTK::Pi / 180 * 5) {
    const double a = r / std::cos(angle), b = r;
    const MuscleSpec m{"m", {{"ground", Vec3(r - .1, r, 0)}, {"a", Vec3(-a, -r, 0)}}, {{"w"}}};
    const auto model = makeModel(
        wrapXml("WrapEllipsoid", "w", "<dimensions>" + vec(Vec3(a, b, 1)) + "</dimensions>"), "",
        {m});
    SimTK::State s = model->getDefaultState();
    model->getSystem().realize(s, SimTK::Stage::Position);
    const double h = (a - b) * (a - b) / ((a + b) * (a + b));
    const double perimeter = SimTK::Pi * (a + b) * (1 + 3 * h / (10 + std::sqrt(4 - 3 * h)));
    EXPECT_NEAR(calcPathLength(*model, s, model->getDescription().muscles[0].path),
                2 * r - 0.1 + perimeter / 4, 1e-4)
        << angle;
  }
}

// Lengthening speed: the tangent points move with their body, so it is
// exactly -(moment arm) * qdot, and the derivative of the length.
TEST(GeometryPathWrap, LengtheningSpeedAndForces) {
  const double r = 0.25, off = 0.4;
  const MuscleSpec m{"m", {{"ground", Vec3(-off, 0.1, 0)}, {"a", Vec3(off, 0.05, 0)}}, {{"p"}}};
  const auto model = makeModel(
      wrapXml("WrapCylinder", "p", "<radius>0.25</radius><length>0.05</length>"), "", {m});
  const MuscleDescription& md = model->getDescription().muscles[0];
  SimTK::State s = model->getDefaultState();
  PathWorkspace ws;
  for (double q : {0.2, 0.5, 0.8}) {
    pose(*model, s, q);
    setCoordinateSpeedRaw(*model, s, 0, 0.7);
    model->getSystem().realize(s, SimTK::Stage::Velocity);
    const double speed = calcPathLengtheningSpeed(*model, s, md.path, ws);
    const double ma = calcMomentArm(*model, s, md.path, 0, ws);
    EXPECT_NEAR(speed, -ma * 0.7, 1e-14);
    EXPECT_NEAR(ma, centralDifferenceMomentArm(*model, s, md, q), 1e-8);

    // The tension pulls the body at the insertion towards the second
    // tangent point; the arc itself (on ground) applies nothing.
    SimTK::Vector_<SimTK::SpatialVec> bodyForces(model->getMatter().getNumBodies(),
                                                 SimTK::SpatialVec(0));
    SimTK::Vector mobilityForces(s.getNU(), 0.0);
    addInPathForces(*model, s, md.path, 10.0, bodyForces, mobilityForces, ws);
    ASSERT_EQ(ws.points.size(), 4u);
    const Vec3 ins = ws.points[3].locationInGround, r2 = ws.points[2].locationInGround;
    const Vec3 F = bodyForces[model->getMobilizedBodyIndex(1)][1];
    EXPECT_NEAR((F - 10.0 * (r2 - ins).normalize()).norm(), 0, 1e-12);
    // Its moment about the pin is the tension times the pulley radius.
    EXPECT_NEAR(bodyForces[model->getMobilizedBodyIndex(1)][0][2], 10.0 * r, 1e-12);

    // Computing the path once, then speed and forces from it, is the same
    // (the central difference above left the state at Position).
    model->getSystem().realize(s, SimTK::Stage::Velocity);
    PathWorkspace once;
    calcActivePathPoints(*model, s, md.path, once);
    EXPECT_EQ(calcPathLength(once.points), calcPathLength(*model, s, md.path));
    EXPECT_EQ(calcComputedPathLengtheningSpeed(*model, s, md.path, once), speed);
    SimTK::Vector_<SimTK::SpatialVec> sameForces(model->getMatter().getNumBodies(),
                                                 SimTK::SpatialVec(0));
    SimTK::Vector sameMobility(s.getNU(), 0.0);
    addInComputedPathForces(*model, s, md.path, 10.0, sameForces, sameMobility, once);
    for (int b = 0; b < sameForces.size(); ++b) EXPECT_EQ(sameForces[b], bodyForces[b]);
  }
}

// Only segments between the first and last active points of a PathWrap's
// range are considered; inactive objects are skipped.
TEST(GeometryPathWrap, RangeAndInactiveObjects) {
  // Segment 1-2 crosses the cylinder, segment 2-3 does not.
  const std::vector<PathPointSpec> points = {{"ground", Vec3(0.2, 0.02, 0)},
                                             {"ground", Vec3(-0.2, 0.02, 0)},
                                             {"ground", Vec3(-0.2, 0.5, 0)}};
  const std::string size = "<radius>0.05</radius><length>0.2</length>";
  const auto model = makeModel(wrapXml("WrapCylinder", "c", size) +
                                   wrapXml("WrapCylinder", "off", size, Vec3(0), "all", false),
                               "",
                               {{"whole", points, {{"c"}}},
                                {"first", points, {{"c", "1 2"}}},
                                {"second", points, {{"c", "2 3"}}},
                                {"inactive", points, {{"off"}}}});
  const ModelDescription& md = model->getDescription();
  SimTK::State s = model->getDefaultState();
  model->getSystem().realize(s, SimTK::Stage::Position);
  PathWorkspace ws;
  const double straight = 0.4 + 0.48;
  WrapLineResult alone;
  wrapLineOverCylinder(0.05, 0.2, WrapQuadrant{}, true, points[0].location, points[1].location,
                       alone);
  const double wrapped = (points[0].location - alone.r1).norm() + alone.length +
                         (alone.r2 - points[1].location).norm() + 0.48;
  EXPECT_NEAR(calcPathLength(*model, s, md.muscles[0].path, ws), wrapped, 1e-15);
  ASSERT_EQ(ws.points.size(), 5u);
  EXPECT_EQ(ws.points[0].pointIndex, 0);
  EXPECT_EQ(ws.points[1].pathWrap, 0);
  EXPECT_EQ(ws.points[2].pathWrap, 0);
  EXPECT_EQ(ws.points[3].pointIndex, 1);
  EXPECT_NEAR(ws.points[2].surfaceLength, alone.length, 1e-15);
  EXPECT_NEAR(calcPathLength(*model, s, md.muscles[1].path, ws), wrapped, 1e-15);
  EXPECT_NEAR(calcPathLength(*model, s, md.muscles[2].path, ws), straight, 1e-15);
  EXPECT_EQ(ws.points.size(), 3u);
  EXPECT_FALSE(ws.wraps[0].wrapped);
  EXPECT_NEAR(calcPathLength(*model, s, md.muscles[3].path, ws), straight, 1e-15);
  EXPECT_EQ(ws.points.size(), 3u);
}

// Two PathWraps on different segments: each inserts its tangent points in
// order, and the cylinder (no longer a single-wrap path) gets OpenSim's
// tangency passes.
TEST(GeometryPathWrap, TwoWrapsOnTwoSegments) {
  const std::vector<PathPointSpec> points = {{"ground", Vec3(0.15, 0.02, -0.03)},
                                             {"ground", Vec3(-0.12, 0.03, 0.03)},
                                             {"ground", Vec3(-0.12, 0.5, 0)}};
  const Vec3 sphereAt(-0.12, 0.25, 0.01);
  const std::string cylinder =
      "<WrapCylinder name=\"c\"><radius>0.05</radius><length>0.4</length></WrapCylinder>";
  const std::string sphere = "<WrapSphere name=\"s\"><translation>" + vec(sphereAt) +
                             "</translation><radius>0.04</radius></WrapSphere>";
  const auto model = makeModel(cylinder + sphere, "", {{"m", points, {{"c"}, {"s"}}}});
  SimTK::State s = model->getDefaultState();
  model->getSystem().realize(s, SimTK::Stage::Position);
  PathWorkspace ws;
  const double L = calcPathLength(*model, s, model->getDescription().muscles[0].path, ws);
  ASSERT_EQ(ws.points.size(), 7u);
  const int expected[7][2] = {{0, -1}, {-1, 0}, {-1, 0}, {1, -1}, {-1, 1}, {-1, 1}, {2, -1}};
  for (int i = 0; i < 7; ++i) {
    EXPECT_EQ(ws.points[i].pointIndex, expected[i][0]) << i;
    EXPECT_EQ(ws.points[i].pathWrap, expected[i][1]) << i;
  }
  WrapLineResult c, sp;
  wrapLineOverCylinder(0.05, 0.4, WrapQuadrant{}, false, points[0].location, points[1].location, c);
  wrapLineOverSphere(0.04, WrapQuadrant{}, points[1].location - sphereAt,
                     points[2].location - sphereAt, sp);
  const double byHand = (points[0].location - c.r1).norm() + c.length +
                        (c.r2 - points[1].location).norm() +
                        (points[1].location - (sp.r1 + sphereAt)).norm() + sp.length +
                        (sp.r2 + sphereAt - points[2].location).norm();
  EXPECT_NEAR(L, byHand, 1e-15);
  WrapLineResult single;
  wrapLineOverCylinder(0.05, 0.4, WrapQuadrant{}, true, points[0].location, points[1].location,
                       single);
  EXPECT_GT(std::fabs(single.length - c.length), 1e-9);
}

// The drawn path: from the origin over the surface points to the insertion.
TEST(GeometryPathWrap, PolylineFollowsTheSurface) {
  const double r = 0.25, off = 0.4;
  const MuscleSpec m{"m", {{"ground", Vec3(-off, 0.1, 0)}, {"a", Vec3(off, 0.05, 0)}}, {{"p"}}};
  const auto model = makeModel(
      wrapXml("WrapCylinder", "p", "<radius>0.25</radius><length>0.05</length>"), "", {m});
  SimTK::State s = model->getDefaultState();
  pose(*model, s, 0.8);
  PathWorkspace ws;
  calcActivePathPoints(*model, s, model->getDescription().muscles[0].path, ws);
  std::vector<Vec3> line;
  calcPathPolylineInGround(*model, s, ws, line);
  ASSERT_GT(line.size(), 10u);
  EXPECT_EQ(line.front(), ws.points.front().locationInGround);
  EXPECT_EQ(line.back(), ws.points.back().locationInGround);
  EXPECT_EQ(line[1], ws.points[1].locationInGround);
  EXPECT_EQ(line[line.size() - 2], ws.points[2].locationInGround);
  double polyline = 0;
  for (size_t i = 2; i + 2 < line.size(); ++i) {
    EXPECT_NEAR(std::hypot(line[i][0], line[i][1]), r, 1e-12);
    polyline += (line[i] - line[i - 1]).norm();
  }
  polyline += (line[line.size() - 2] - line[line.size() - 3]).norm();
  EXPECT_NEAR(polyline, ws.points[2].surfaceLength, 1e-5);
}

}  // namespace
}  // namespace kinesim
