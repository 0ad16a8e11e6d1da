// FastKinematics against Simbody: body transforms, station locations and
// station Jacobians (∂x/∂q) at random poses, for every joint type, offset
// frames with orientations, multi-argument and spline axis functions, a
// reversed joint, and leg39 itself. Agreement to 1e-12 means the IK inner
// loop and the Simbody system describe the same model.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/kinematics/fast_kinematics.h"
#include "core/kinematics/kinematics.h"
#include "core/model/model.h"
#include "core/model/osim_reader.h"
#include "support/test_paths.h"

namespace kinesim {
namespace {

std::string body(const std::string& name) {
  return "<Body name=\"" + name +
         "\"><mass>1</mass><mass_center>0.01 -0.02 0.03</mass_center>"
         "<inertia>0.1 0.1 0.1 0 0 0</inertia></Body>\n";
}

// A joint between two bodies with rotated and shifted offset frames.
std::string joint(const std::string& type, const std::string& name, const std::string& parent,
                  const std::string& child, const std::string& coordinates,
                  const std::string& extra = "") {
  return "<" + type + " name=\"" + name + "\"><socket_parent_frame>" + name +
         "_p</socket_parent_frame><socket_child_frame>" + name +
         "_c</socket_child_frame><coordinates>" + coordinates +
         "</coordinates><frames>"
         "<PhysicalOffsetFrame name=\"" +
         name + "_p\"><socket_parent>" + parent +
         "</socket_parent><translation>0.1 -0.2 0.05</translation>"
         "<orientation>0.3 -0.2 0.7</orientation></PhysicalOffsetFrame>"
         "<PhysicalOffsetFrame name=\"" +
         name + "_c\"><socket_parent>" + child +
         "</socket_parent><translation>-0.03 0.15 0.02</translation>"
         "<orientation>-0.4 0.1 0.25</orientation></PhysicalOffsetFrame>"
         "</frames>" +
         extra + "</" + type + ">\n";
}

std::string coords(const std::string& prefix, int n) {
  std::string s;
  for (int i = 0; i < n; ++i)
    s += "<Coordinate name=\"" + prefix + std::to_string(i) + "\"><range>-3 3</range></Coordinate>";
  return s;
}

// rotation1: 2 a + 0.1; rotation2: spline of b; rotation3: linear in a and b;
// translation1: spline of a; translation2: constant; translation3: cubic of c.
const char* kSpatialTransform = R"(<SpatialTransform>
<TransformAxis name="rotation1"><coordinates>cu0</coordinates><axis>0.3 0.2 1</axis>
  <LinearFunction name="function"><coefficients>2 0.1</coefficients></LinearFunction></TransformAxis>
<TransformAxis name="rotation2"><coordinates>cu1</coordinates><axis>0 1 0.2</axis>
  <SimmSpline name="function"><x>-3 -1 0 1 3</x><y>-1 -0.5 0.2 0.4 1.5</y></SimmSpline></TransformAxis>
<TransformAxis name="rotation3"><coordinates>cu0 cu1</coordinates><axis>1 0 0</axis>
  <LinearFunction name="function"><coefficients>0.5 -0.7 0.05</coefficients></LinearFunction></TransformAxis>
<TransformAxis name="translation1"><coordinates>cu0</coordinates><axis>1 0 0</axis>
  <SimmSpline name="function"><x>-3 0 3</x><y>-0.1 0.02 0.2</y></SimmSpline></TransformAxis>
<TransformAxis name="translation2"><coordinates></coordinates><axis>0 1 0</axis>
  <Constant name="function"><value>0.04</value></Constant></TransformAxis>
<TransformAxis name="translation3"><coordinates>cu2</coordinates><axis>0.2 0 1</axis>
  <PolynomialFunction name="function"><coefficients>0.01 -0.02 0.3 0.01</coefficients></PolynomialFunction></TransformAxis>
</SpatialTransform>)";

std::string makeZooModel() {
  std::string s = R"(<?xml version="1.0"?>
<OpenSimDocument Version="40000"><Model name="zoo"><Ground name="ground"/><BodySet><objects>
)";
  for (int i = 1; i <= 10; ++i) s += body("b" + std::to_string(i));
  s += "</objects></BodySet><JointSet><objects>\n";
  s += joint("FreeJoint", "free", "/ground", "/bodyset/b1", coords("fr", 6));
  s += joint("BallJoint", "ball", "/bodyset/b1", "/bodyset/b2", coords("ba", 3));
  s += joint("GimbalJoint", "gimbal", "/bodyset/b2", "/bodyset/b3", coords("gi", 3));
  s += joint("UniversalJoint", "universal", "/bodyset/b3", "/bodyset/b4", coords("un", 2));
  s += joint("PinJoint", "pin", "/bodyset/b4", "/bodyset/b5", coords("pi", 1));
  s += joint("SliderJoint", "slider", "/bodyset/b5", "/bodyset/b6", coords("sl", 1));
  s += joint("PlanarJoint", "planar", "/bodyset/b6", "/bodyset/b7", coords("pl", 3));
  s += joint("CustomJoint", "custom", "/bodyset/b7", "/bodyset/b8", coords("cu", 3),
             kSpatialTransform);
  // b9 is the parent of a joint whose child b8 is already in the tree: the
  // builder reverses it.
  std::string reversed = kSpatialTransform;
  for (const char* from : {"cu0", "cu1", "cu2"}) {
    const std::string f = from;
    for (size_t at = reversed.find(f); at != std::string::npos; at = reversed.find(f))
      reversed.replace(at, f.size(), "rv" + f.substr(2));
  }
  s += joint("CustomJoint", "reversed", "/bodyset/b9", "/bodyset/b8", coords("rv", 3), reversed);
  s += joint("WeldJoint", "weld", "/bodyset/b9", "/bodyset/b10", "");
  s += "</objects></JointSet></Model></OpenSimDocument>\n";
  return s;
}

std::unique_ptr<Model> buildModel(const std::string& text) {
  OsimReadOptions o;
  o.findMeshes = false;
  o.logWarnings = false;
  return std::make_unique<Model>(parseOsim(text, "zoo.osim", o));
}

// ∂x/∂q from Simbody: the station Jacobian is ∂v/∂u; with q̇ = N u,
// ∂x/∂q = (∂v/∂u) N⁻¹ (N is the identity except for Ball and Free).
std::vector<double> calcSimbodyStationJacobian(const Model& model, const SimTK::State& s,
                                               int bodyIndex, const SimTK::Vec3& station) {
  const SimTK::SimbodyMatterSubsystem& matter = model.getMatter();
  SimTK::Matrix JS;
  matter.calcStationJacobian(s, model.getMobilizedBodyIndex(bodyIndex), station, JS);
  const int nc = model.getNumCoordinates();
  std::vector<double> out(3 * nc, 0.0);
  for (int row = 0; row < 3; ++row) {
    SimTK::Vector in(s.getNU()), dq(s.getNQ());
    for (int u = 0; u < s.getNU(); ++u) in[u] = JS(row, u);
    matter.multiplyByNInv(s, true, in, dq);
    for (int c = 0; c < nc; ++c) out[3 * c + row] = dq[model.getCoordinateQIndex(c)];
  }
  return out;
}

// Compares every body transform, a station on every body and its Jacobian.
double compareAtRandomPoses(const Model& model, int poses, double tolerance) {
  FastKinematics fast(model.getDescription());
  const int nc = model.getNumCoordinates();
  EXPECT_EQ(fast.getNumCoordinates(), nc);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-1.2, 1.2);
  SimTK::State s = model.getDefaultState();
  std::vector<double> q(nc), J(3 * nc);
  const SimTK::Vec3 station(0.12, -0.07, 0.05);
  double worst = 0;
  for (int pose = 0; pose < poses; ++pose) {
    for (int c = 0; c < nc; ++c) q[c] = angle(rng);
    setCoordinateValuesRaw(model, s, q);
    model.getSystem().realize(s, SimTK::Stage::Position);
    fast.calcPose(q.data(), true);
    for (int b = 1; b < model.getNumBodies(); ++b) {
      const SimTK::Transform& X = getBodyTransformInGround(model, s, b);
      const SimTK::Transform& Y = fast.getBodyTransform(b);
      for (int i = 0; i < 3; ++i) {
        worst = std::max(worst, std::fabs(X.p()[i] - Y.p()[i]));
        for (int k = 0; k < 3; ++k) worst = std::max(worst, std::fabs(X.R()[i][k] - Y.R()[i][k]));
      }
      const SimTK::Vec3 x = X * station;
      const SimTK::Vec3 y = fast.findStationLocation(b, station);
      for (int i = 0; i < 3; ++i) worst = std::max(worst, std::fabs(x[i] - y[i]));
      const std::vector<double> ref = calcSimbodyStationJacobian(model, s, b, station);
      fast.calcStationJacobian(b, station, J.data());
      for (int i = 0; i < 3 * nc; ++i) {
        EXPECT_NEAR(J[i], ref[i], tolerance)
            << "body " << model.getDescription().bodies[b].name << " coordinate "
            << model.getDescription().coordinates[i / 3].name << " axis " << i % 3;
        worst = std::max(worst, std::fabs(J[i] - ref[i]));
      }
    }
  }
  return worst;
}

TEST(FastKinematics, MatchesSimbodyForEveryJointType) {
  const auto model = buildModel(makeZooModel());
  // The reversed joint really is reversed in the tree.
  bool sawReversed = false;
  for (const JointTreeEntry& e : model->getJointTree()) sawReversed = sawReversed || e.reversed;
  EXPECT_TRUE(sawReversed);
  const double worst = compareAtRandomPoses(*model, 25, 1e-12);
  EXPECT_LT(worst, 1e-12);
  std::printf("largest difference from Simbody (zoo model): %.3g\n", worst);
}

TEST(FastKinematics, MatchesSimbodyOnLeg39) {
  OsimReadOptions o;
  o.findMeshes = false;
  o.logWarnings = false;
  const auto model = loadModel(test::getSourcePath("models/leg39/leg39.osim"), o);
  const double worst = compareAtRandomPoses(*model, 50, 1e-12);
  EXPECT_LT(worst, 1e-12);
  std::printf("largest difference from Simbody (leg39): %.3g\n", worst);
}

// ∂²x/∂q_c∂q_d against central differences of the analytic Jacobian, for
// every pair of coordinates, on every body (the reversed joint's own terms
// come from differences inside FastKinematics, hence the looser bound).
TEST(FastKinematics, SecondDerivativesMatchDifferencesOfTheJacobian) {
  const auto model = buildModel(makeZooModel());
  FastKinematics fast(model->getDescription()), probe(model->getDescription());
  const int nc = model->getNumCoordinates();
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> angle(-1.0, 1.0);
  const SimTK::Vec3 station(0.05, 0.11, -0.08);
  std::vector<double> q(nc), Jp(3 * nc), Jm(3 * nc);
  double worst = 0;
  for (int pose = 0; pose < 5; ++pose) {
    for (int c = 0; c < nc; ++c) q[c] = angle(rng);
    fast.calcPose(q.data(), 2);
    for (int b = 1; b < model->getNumBodies(); ++b) {
      const SimTK::Vec3 x = fast.findStationLocation(b, station);
      const std::vector<int>& moving = fast.getCoordinatesMovingBody(b);
      for (int d : moving) {
        const double h = 1e-6;
        std::vector<double> qp = q, qm = q;
        qp[d] += h;
        qm[d] -= h;
        probe.calcPose(qp.data(), 1);
        probe.calcStationJacobian(b, station, Jp.data());
        probe.calcPose(qm.data(), 1);
        probe.calcStationJacobian(b, station, Jm.data());
        for (int c : moving) {
          const SimTK::Vec3 a = fast.calcStationSecondDerivative(c, d, x);
          for (int i = 0; i < 3; ++i) {
            const double ref = (Jp[3 * c + i] - Jm[3 * c + i]) / (2 * h);
            EXPECT_NEAR(a[i], ref, 2e-7) << "body b" << b << " d2x/dq" << c << "dq" << d;
            worst = std::max(worst, std::fabs(a[i] - ref));
          }
        }
      }
    }
  }
  std::printf("largest second-derivative difference from differences: %.3g\n", worst);
}

TEST(FastKinematics, PoseWithoutDerivativesGivesTheSameTransforms) {
  const auto model = buildModel(makeZooModel());
  FastKinematics a(model->getDescription()), b(model->getDescription());
  std::vector<double> q(model->getNumCoordinates(), 0.3);
  a.calcPose(q.data(), true);
  b.calcPose(q.data(), false);
  for (int i = 0; i < a.getNumBodies(); ++i) {
    const SimTK::Vec3 d = a.getBodyTransform(i).p() - b.getBodyTransform(i).p();
    EXPECT_EQ(d.norm(), 0.0);
  }
  // Coordinates moving a body run from ground outwards.
  const int b8 = model->getDescription().findBody("b8");
  EXPECT_EQ(a.getCoordinatesMovingBody(b8).size(), 6u + 3 + 3 + 2 + 1 + 1 + 3 + 3);
  EXPECT_TRUE(a.getCoordinatesMovingBody(0).empty());
}

}  // namespace
}  // namespace kinesim
