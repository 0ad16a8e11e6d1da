// arm26 (opensim-models), whose muscles wrap over the cylinder TRI at the
// elbow, the cylinder TRIlongglen at the shoulder and the ellipsoids
// TRIlonghh and BIClonghh at the humeral head.
//
// No OpenSim output for arm26's lengths or moment arms was found (opensim-core
// has arm26 static-optimization and inverse-dynamics references only), so
// these tests check continuity, -dL/dq, and plausible values from the
// model's published source (Holzbaur et al. 2005: elbow flexor moment arms
// up to about 5 cm, the triceps' about -2 cm).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>

#include "core/kinematics/kinematics.h"
#include "core/model/model.h"
#include "core/model/osim_reader.h"
#include "core/muscles/geometry_path.h"
#include "support/test_paths.h"

namespace kinesim {
namespace {

std::unique_ptr<Model> loadArm26() {
  OsimReadOptions o;
  o.findMeshes = false;
  o.logWarnings = false;
  return loadModel(test::getSharedPath("opensim-models/Models/Arm26/arm26.osim"), o);
}

struct Arm26 {
  std::unique_ptr<Model> model = loadArm26();
  const ModelDescription& m = model->getDescription();
  const int shoulder = m.findCoordinate("r_shoulder_elev");
  const int elbow = m.findCoordinate("r_elbow_flex");
  SimTK::State s = model->getDefaultState();
  PathWorkspace ws;

  void pose(double shoulderAngle, double elbowAngle) {
    setCoordinateValueRaw(*model, s, shoulder, shoulderAngle);
    setCoordinateValueRaw(*model, s, elbow, elbowAngle);
    model->getSystem().realize(s, SimTK::Stage::Position);
  }
  double length(int muscle) { return calcPathLength(*model, s, m.muscles[muscle].path, ws); }
  int countWraps(int muscle) {
    length(muscle);
    int n = 0;
    for (const ActivePathPoint& p : ws.points) n += p.isWrapPoint();
    return n / 2;
  }
  // -dL/dq by central differences (h = 1e-6 rad).
  double differenceMomentArm(int muscle, int coordinate, double shoulderAngle, double elbowAngle) {
    const double h = 1e-6;
    const double sh = coordinate == shoulder ? h : 0, el = coordinate == elbow ? h : 0;
    pose(shoulderAngle + sh, elbowAngle + el);
    const double Lp = length(muscle);
    pose(shoulderAngle - sh, elbowAngle - el);
    const double Lm = length(muscle);
    pose(shoulderAngle, elbowAngle);
    return -(Lp - Lm) / (2 * h);
  }
};

const double kElbowMax = 2.26893;

// Which wraps are in use, and on which body their tangent points sit.
TEST(WrapArm26, WrapsWhereTheModelSaysTheyShould) {
  Arm26 a;
  const int TRIlong = a.m.findMuscle("TRIlong"), TRIlat = a.m.findMuscle("TRIlat");
  const int BIClong = a.m.findMuscle("BIClong"), BRA = a.m.findMuscle("BRA");
  const int humerus = a.m.findBody("r_humerus");
  a.pose(0, 0);
  EXPECT_EQ(a.countWraps(BRA), 1);      // over TRI, in front, when the elbow is straight
  EXPECT_EQ(a.countWraps(BIClong), 1);  // over BIClonghh
  EXPECT_EQ(a.ws.points[2].body, humerus);
  EXPECT_EQ(a.ws.points[3].body, humerus);
  // BIClonghh's range is points 2-3: its tangent points sit between them.
  EXPECT_EQ(a.ws.points[1].pointIndex, 1);
  EXPECT_EQ(a.ws.points[4].pointIndex, 2);
  EXPECT_EQ(a.countWraps(TRIlat), 0);
  a.pose(0, 2.0);
  EXPECT_EQ(a.countWraps(TRIlat), 1);  // round the back of the elbow when it bends
  EXPECT_EQ(a.countWraps(TRIlong), 1);
  EXPECT_EQ(a.countWraps(BRA), 0);
  EXPECT_TRUE(a.ws.wraps.size() >= 1 && !a.ws.wraps[0].wrapped);
}

// No jumps: over the elbow's range in steps of 0.5 mrad, at three shoulder
// angles, no length changes faster than 0.1 m/rad (a wrap switching on or off
// with a jump would show as about 2 m/rad or more at this step; the largest
// moment arm here is about 0.05 m).
TEST(WrapArm26, LengthsAreContinuousOverTheElbowRange) {
  Arm26 a;
  const double h = 0.0005;
  const int steps = static_cast<int>(kElbowMax / h);
  for (double shoulderAngle : {0.0, 0.8, 1.6}) {
    std::vector<double> previous(a.m.muscles.size());
    double worst = 0;
    for (int i = 0; i <= steps; ++i) {
      a.pose(shoulderAngle, i * h);
      for (size_t k = 0; k < a.m.muscles.size(); ++k) {
        const double L = a.length(static_cast<int>(k));
        ASSERT_TRUE(std::isfinite(L)) << a.m.muscles[k].name;
        if (i > 0) {
          const double slope = std::fabs(L - previous[k]) / h;
          worst = std::max(worst, slope);
          EXPECT_LT(slope, 0.1) << a.m.muscles[k].name << " at elbow " << i * h;
        }
        previous[k] = L;
      }
    }
    std::printf("shoulder %.1f: steepest length change %.4f m/rad\n", shoulderAngle, worst);
  }
}

// The path length with its points frozen on their bodies as they are at the
// current pose (tangent points included, surface lengths kept): what the
// forces at the tangent points see (arm26 has no moving or conditional
// points).
double frozenLength(Arm26& a, std::vector<ActivePathPoint> points, double shoulderAngle,
                    double elbowAngle) {
  a.pose(shoulderAngle, elbowAngle);
  for (ActivePathPoint& p : points)
    p.locationInGround = getBodyTransformInGround(*a.model, a.s, p.body) * p.locationInBody;
  return calcPathLength(points);
}

// The moment arm (OpenSim's, from the forces at the tangent points) is
// -dL/dq with the tangent points held on their bodies, to 1e-8 m. Against
// the true -dL/dq: equal to 1e-6 m (in fact about 1e-10) where the path does
// not wrap, but not where it does, because OpenSim's tangent points are not
// exact geodesic ones: the cylinder's are slid along the axis by a
// construction (and a path with one PathWrap skips the tangency passes,
// which stop at 0.1 degree against a 2 mm chord), and the ellipsoid's lie in
// a plane chosen by a blend of heuristics. OpenSim's own test
// (testMomentArms.cpp) compares the two to 1e-3 only. We keep OpenSim's
// numbers; the differences seen are bounded here.
TEST(WrapArm26, MomentArmsAgainstLengthDerivatives) {
  Arm26 a;
  double worstFrozen = 0, worstUnwrapped = 0, worstEllipsoid = 0, worstCylinder = 0;
  const double h = 1e-6;
  for (double shoulderAngle : {0.0, 0.8, 1.6}) {
    for (double elbowAngle : {0.0, 0.3, 0.8, 1.2, 1.6, 2.0, 2.2}) {
      for (int k = 0; k < static_cast<int>(a.m.muscles.size()); ++k) {
        for (int c : {a.shoulder, a.elbow}) {
          a.pose(shoulderAngle, elbowAngle);
          const double r = calcMomentArm(*a.model, a.s, a.m.muscles[k].path, c, a.ws);
          const std::vector<ActivePathPoint> points = a.ws.points;
          bool onCylinder = false, onEllipsoid = false;
          for (const ActivePathPoint& p : points) {
            if (!p.isWrapPoint()) continue;
            const WrapType type = a.m.wrapObjects[p.wrapObject].type;
            onCylinder |= type == WrapType::Cylinder;
            onEllipsoid |= type == WrapType::Ellipsoid;
          }
          const double sh = c == a.shoulder ? h : 0, el = c == a.elbow ? h : 0;
          const double frozen = -(frozenLength(a, points, shoulderAngle + sh, elbowAngle + el) -
                                  frozenLength(a, points, shoulderAngle - sh, elbowAngle - el)) /
                                (2 * h);
          const double fd = a.differenceMomentArm(k, c, shoulderAngle, elbowAngle);
          const std::string where = a.m.muscles[k].name + " about " + a.m.coordinates[c].name +
                                    " at " + std::to_string(shoulderAngle) + ", " +
                                    std::to_string(elbowAngle);
          worstFrozen = std::max(worstFrozen, std::fabs(r - frozen));
          EXPECT_NEAR(r, frozen, 1e-8) << where;
          const double err = std::fabs(r - fd);
          if (onCylinder) {
            worstCylinder = std::max(worstCylinder, err);
            EXPECT_LT(err, 2e-3) << where;
          } else if (onEllipsoid) {
            worstEllipsoid = std::max(worstEllipsoid, err);
            EXPECT_LT(err, 4e-4) << where;
          } else {
            worstUnwrapped = std::max(worstUnwrapped, err);
            EXPECT_LT(err, 1e-6) << where;
          }
        }
      }
    }
  }
  std::printf(
      "moment arm vs -dL/dq with tangent points frozen: %.2e m; vs -dL/dq: %.2e m unwrapped, "
      "%.2e m over ellipsoids only, %.2e m over cylinders\n",
      worstFrozen, worstUnwrapped, worstEllipsoid, worstCylinder);
}

// Signs and sizes as the model's source describes them.
TEST(WrapArm26, MomentArmsArePlausible) {
  Arm26 a;
  a.pose(0, SimTK::Pi / 2);
  auto arm = [&](const char* muscle, int c) {
    return calcMomentArm(*a.model, a.s, a.m.muscles[a.m.findMuscle(muscle)].path, c, a.ws);
  };
  for (const char* flexor : {"BIClong", "BICshort", "BRA"}) {
    EXPECT_GT(arm(flexor, a.elbow), 0.015) << flexor;
    EXPECT_LT(arm(flexor, a.elbow), 0.06) << flexor;
  }
  for (const char* extensor : {"TRIlong", "TRIlat", "TRImed"}) {
    EXPECT_LT(arm(extensor, a.elbow), -0.01) << extensor;
    EXPECT_GT(arm(extensor, a.elbow), -0.035) << extensor;
  }
  EXPECT_LT(arm("TRIlong", a.shoulder), 0);  // extends the shoulder
  EXPECT_GT(arm("BIClong", a.shoulder), 0);  // flexes it
  for (const char* oneJoint : {"TRIlat", "TRImed", "BRA"})
    EXPECT_NEAR(arm(oneJoint, a.shoulder), 0, 1e-12) << oneJoint;
}

// Lengthening speed: tangent points move with their body, so it is the
// moment arms times the speeds (with a minus sign).
TEST(WrapArm26, LengtheningSpeedIsMomentArmTimesSpeed) {
  Arm26 a;
  for (double elbowAngle : {0.1, 1.9}) {
    a.pose(0.7, elbowAngle);
    setCoordinateSpeedRaw(*a.model, a.s, a.shoulder, 0.4);
    setCoordinateSpeedRaw(*a.model, a.s, a.elbow, -1.3);
    a.model->getSystem().realize(a.s, SimTK::Stage::Velocity);
    for (const MuscleDescription& md : a.m.muscles) {
      const double speed = calcPathLengtheningSpeed(*a.model, a.s, md.path, a.ws);
      const double rs = calcMomentArm(*a.model, a.s, md.path, a.shoulder, a.ws);
      const double re = calcMomentArm(*a.model, a.s, md.path, a.elbow, a.ws);
      EXPECT_NEAR(speed, -(rs * 0.4 + re * -1.3), 1e-12) << md.name;
    }
  }
}

// For the record: the cost of a path length with wrapping, at two poses
// where most muscles wrap.
TEST(WrapArm26, EvaluationCost) {
  Arm26 a;
  for (auto [shoulderAngle, elbowAngle] : {std::pair{0.0, 0.3}, std::pair{1.6, 2.0}}) {
    a.pose(shoulderAngle, elbowAngle);
    for (int k = 0; k < static_cast<int>(a.m.muscles.size()); ++k) {
      const int wraps = a.countWraps(k);
      const int n = 2000;
      const auto t0 = std::chrono::steady_clock::now();
      double sum = 0;
      for (int i = 0; i < n; ++i) sum += a.length(k);
      const double us =
          std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count() /
          n;
      EXPECT_TRUE(std::isfinite(sum));
      std::printf("pose %.1f, %.1f: %-8s %d wrap(s) in use: %.2f us per length\n", shoulderAngle,
                  elbowAngle, a.m.muscles[k].name.c_str(), wraps, us);
    }
  }
}

}  // namespace
}  // namespace kinesim
