// WrapCylinder: geometry solvable by hand, and OpenSim's own solutions
// (opensim-core OpenSim/Tests/Wrapping/testWrapCylinder.cpp, values its
// authors copied from OpenSim 4.5, asserted there to 1e-9).
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "core/muscles/wrap_cylinder.h"

namespace kinesim {
namespace {

using SimTK::Vec3;

const WrapQuadrant kAll{0, 0};

void expectVecNear(const Vec3& a, const Vec3& b, double tol) {
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(a[i], b[i], tol) << "component " << i;
}

// The helix through r1 and r2 (short way round unless longWrap): its length.
double helixLength(double radius, const Vec3& r1, const Vec3& r2, bool longWrap) {
  const double a1 = std::atan2(r1[1], r1[0]), a2 = std::atan2(r2[1], r2[0]);
  double theta = std::fabs(std::remainder(a2 - a1, 2 * SimTK::Pi));
  if (longWrap) theta = 2 * SimTK::Pi - theta;
  return std::sqrt(std::pow(radius * theta, 2) + std::pow(r2[2] - r1[2], 2));
}

TEST(WrapCylinder, LineClearOfTheCylinderDoesNotWrap) {
  WrapLineResult out;
  EXPECT_EQ(wrapLineOverCylinder(1.0, 10.0, kAll, true, Vec3(2, 1.5, 0), Vec3(-2, 1.5, 0), out),
            WrapStatus::NoWrap);
  EXPECT_EQ(wrapLineOverCylinder(1.0, 10.0, kAll, true, Vec3(2, 1.01, -1), Vec3(-2, 1.01, 1), out),
            WrapStatus::NoWrap);
  EXPECT_FALSE(out.pointsSet);
  EXPECT_TRUE(out.surfacePoints.empty());
}

TEST(WrapCylinder, MatchesOpenSimsSolutions) {
  struct Case {
    Vec3 p1, p2, r1, r2;
    double length;
  };
  // Radius 1, length 10, all quadrants.
  const Case cases[] = {
      {{2, 0.9, 0},
       {-2, 1.0, 0},
       {0.0505759009075089, 0.998720220205536, 0},
       {0, 1, 0},
       0.0505974872969326},
      {{2, -2, 0},
       {-2, 2.1, 0},
       {0.911437827766147, 0.411437827766148, 0.},
       {0.441911556159668, 0.897058624913969, 0.},
       0.689036814042993},
  };
  for (const Case& c : cases) {
    for (bool reversed : {false, true}) {
      WrapLineResult out;
      const Vec3& a = reversed ? c.p2 : c.p1;
      const Vec3& b = reversed ? c.p1 : c.p2;
      ASSERT_EQ(wrapLineOverCylinder(1.0, 10.0, kAll, true, a, b, out), WrapStatus::MandatoryWrap);
      expectVecNear(out.r1, reversed ? c.r2 : c.r1, 1e-9);
      expectVecNear(out.r2, reversed ? c.r1 : c.r2, 1e-9);
      EXPECT_NEAR(out.length, c.length, 1e-9);
    }
  }
}

// A segment crossing the cylinder obliquely: tangent points on the surface,
// straight parts perpendicular to the surface normal there, and the helix
// length sqrt((R theta)^2 + dz^2).
TEST(WrapCylinder, ObliqueSegmentIsTangentAndHelixLengthHolds) {
  const double R = 0.5;
  const Vec3 p1(1.5, 0.2, -0.3), p2(-1.2, 0.3, 0.3);
  double lengths[2];
  for (bool singleWrap : {true, false}) {
    WrapLineResult out;
    ASSERT_EQ(wrapLineOverCylinder(R, 4.0, kAll, singleWrap, p1, p2, out),
              WrapStatus::MandatoryWrap);
    for (const Vec3* r : {&out.r1, &out.r2}) {
      EXPECT_NEAR(std::hypot((*r)[0], (*r)[1]), R, 1e-12);
    }
    const Vec3 n1 = Vec3(out.r1[0], out.r1[1], 0) / R, n2 = Vec3(out.r2[0], out.r2[1], 0) / R;
    EXPECT_NEAR(~(out.r1 - p1).normalize() * n1, 0, 1e-12);
    EXPECT_NEAR(~(p2 - out.r2).normalize() * n2, 0, 1e-12);
    EXPECT_NEAR(out.length, helixLength(R, out.r1, out.r2, false), 1e-12);
    // The path wraps the side the segment passes (y > 0 at x = 0).
    EXPECT_GT(out.r1[1] + out.r2[1], 0);
    // Surface points: on the surface, from r1 towards r2, 2 mm apart.
    ASSERT_EQ(out.surfacePoints.size(), static_cast<size_t>(out.length / 0.002));
    expectVecNear(out.surfacePoints.front(), out.r1, 1e-12);
    for (const Vec3& w : out.surfacePoints) EXPECT_NEAR(std::hypot(w[0], w[1]), R, 1e-12);

    // How well the straight part continues the helix at r1: both have
    // tangent projections on the cross-section, so compare their slopes
    // along the axis. Equal for a geodesic; OpenSim's estimate (and its
    // tangency passes for paths with several PathWraps, which aim at the
    // first 2 mm chord of the helix) are within about 0.1 degree.
    const double a1 = std::atan2(out.r1[1], out.r1[0]), a2 = std::atan2(out.r2[1], out.r2[0]);
    const double turn = std::remainder(a2 - a1, 2 * SimTK::Pi);
    const double helixSlope = std::atan2(out.r2[2] - out.r1[2], R * std::fabs(turn));
    const Vec3 d1 = out.r1 - p1;
    const double lineSlope = std::atan2(d1[2], std::hypot(d1[0], d1[1]));
    const double mismatch = std::fabs(helixSlope - lineSlope) * 180 / SimTK::Pi;
    EXPECT_LT(mismatch, 0.1);
    std::printf("single wrap %d: slope of straight part vs helix at r1 differ by %.4f degrees\n",
                singleWrap, mismatch);
    lengths[singleWrap] = out.length;
  }
  // The tangency passes move the tangent points (OpenSim runs them only for
  // paths with several PathWraps).
  EXPECT_GT(std::fabs(lengths[0] - lengths[1]), 1e-6);
}

// Quadrant +y: a segment passing below the axis must go round over the top.
TEST(WrapCylinder, QuadrantSendsThePathRoundTheOtherSide) {
  const double R = 1.0;
  const Vec3 p1(2, -0.5, 0), p2(-2, -0.5, 0);
  WrapLineResult free, up, down;
  ASSERT_EQ(wrapLineOverCylinder(R, 10, kAll, true, p1, p2, free), WrapStatus::MandatoryWrap);
  for (const Vec3& w : free.surfacePoints) EXPECT_LT(w[1], 0);
  // By hand: from p1 = (2, -0.5) the tangent points lie at the angle of p1
  // plus or minus acos(R / |p1|); p2 mirrors p1 in x.
  const double d = std::sqrt(4.25);
  const double lower = std::atan2(-0.5, 2) - std::acos(R / d);
  EXPECT_NEAR(free.length, R * (SimTK::Pi - 2 * std::fabs(lower)), 1e-12);

  ASSERT_EQ(wrapLineOverCylinder(R, 10, WrapQuadrant{1, 1}, true, p1, p2, up), WrapStatus::Wrapped);
  const double upper = std::atan2(-0.5, 2) + std::acos(R / d);
  expectVecNear(up.r1, Vec3(std::cos(upper), std::sin(upper), 0), 1e-12);
  expectVecNear(up.r2, Vec3(-std::cos(upper), std::sin(upper), 0), 1e-12);
  EXPECT_NEAR(up.length, R * (SimTK::Pi - 2 * upper), 1e-12);
  for (const Vec3& w : up.surfacePoints) EXPECT_GT(w[1], 0);

  // Quadrant -y allows the side it wraps anyway: the same path.
  ASSERT_EQ(wrapLineOverCylinder(R, 10, WrapQuadrant{1, -1}, true, p1, p2, down),
            WrapStatus::MandatoryWrap);
  EXPECT_NEAR(down.length, free.length, 1e-12);
  expectVecNear(down.r1, free.r1, 1e-12);

  // Both ends on the allowed side and the segment clear: no wrap.
  EXPECT_EQ(
      wrapLineOverCylinder(R, 10, WrapQuadrant{1, 1}, true, Vec3(2, 1.5, 0), Vec3(-2, 1.5, 0), up),
      WrapStatus::NoWrap);
}

TEST(WrapCylinder, EndPointInsideIsReported) {
  WrapLineResult out;
  EXPECT_EQ(wrapLineOverCylinder(1.0, 10, kAll, true, Vec3(0.5, 0, 0), Vec3(-2, 0.5, 0), out),
            WrapStatus::InsideRadius);
  EXPECT_EQ(wrapLineOverCylinder(1.0, 10, kAll, true, Vec3(2, 0.5, 0), Vec3(0, 0.9, 3), out),
            WrapStatus::InsideRadius);
}

TEST(WrapCylinder, PathBeyondTheEndsDoesNotWrap) {
  WrapLineResult out;
  EXPECT_EQ(wrapLineOverCylinder(1.0, 1.0, kAll, true, Vec3(2, 0.5, 3), Vec3(-2, 0.5, 3), out),
            WrapStatus::NoWrap);
  EXPECT_EQ(wrapLineOverCylinder(1.0, 8.0, kAll, true, Vec3(2, 0.5, 3), Vec3(-2, 0.5, 3), out),
            WrapStatus::MandatoryWrap);
}

// wrapSegment takes points in the body frame and returns results there.
TEST(WrapCylinder, ObjectPoseInItsBodyIsApplied) {
  WrapObjectDescription w;
  w.type = WrapType::Cylinder;
  w.radius = 1.0;
  w.length = 10.0;
  w.xyzBodyRotation = Vec3(0.3, -0.2, 0.5);
  w.translation = Vec3(0.1, 0.2, 0.3);
  const SimTK::Transform X = w.getTransformInBody();
  WrapLineResult local, body;
  const Vec3 p1(2, -2, 0), p2(-2, 2.1, 0);
  wrapLineOverCylinder(1.0, 10.0, kAll, true, p1, p2, local);
  ASSERT_EQ(wrapSegment(w, WrapSettings{WrapMethod::Hybrid, true}, X * p1, X * p2, body),
            WrapStatus::MandatoryWrap);
  expectVecNear(body.r1, X * local.r1, 1e-12);
  expectVecNear(body.r2, X * local.r2, 1e-12);
  EXPECT_NEAR(body.length, local.length, 1e-12);
  expectVecNear(body.surfacePoints.back(), X * local.surfacePoints.back(), 1e-12);
  EXPECT_THROW(parseWrapQuadrant("w"), Error);
  EXPECT_EQ(parseWrapQuadrant("-Z").axis, 2);
  EXPECT_EQ(parseWrapQuadrant("-Z").sign, -1);
  EXPECT_EQ(parseWrapQuadrant("+x").sign, 1);
  EXPECT_EQ(parseWrapQuadrant("all").sign, 0);
}

}  // namespace
}  // namespace kinesim
