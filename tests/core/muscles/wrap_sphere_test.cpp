// WrapSphere against geometry solved by hand: tangent points of lines from
// the end points in their plane through the centre, great-circle arcs.
#include <gtest/gtest.h>

#include <cmath>

#include "core/muscles/wrap_sphere.h"

namespace kinesim {
namespace {

using SimTK::Vec3;

const WrapQuadrant kAll{0, 0};

void expectVecNear(const Vec3& a, const Vec3& b, double tol) {
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(a[i], b[i], tol) << "component " << i;
}

void expectTangent(double R, const Vec3& p, const Vec3& r) {
  EXPECT_NEAR(r.norm(), R, 1e-12);
  // The straight part is perpendicular to the surface normal r / R.
  EXPECT_NEAR(~(r - p).normalize() * r / R, 0, 1e-12);
}

TEST(WrapSphere, SegmentClearOfTheSphereDoesNotWrap) {
  WrapLineResult out;
  EXPECT_EQ(wrapLineOverSphere(1.0, kAll, Vec3(2, 1.5, 0), Vec3(-2, 1.5, 0), out),
            WrapStatus::NoWrap);
  // The line crosses the sphere, but not between the end points.
  EXPECT_EQ(wrapLineOverSphere(1.0, kAll, Vec3(3, 0.5, 0), Vec3(2, 0.5, 0), out),
            WrapStatus::NoWrap);
  // OpenSim's sphere wraps only segments that cross it, whatever the quadrant.
  EXPECT_EQ(wrapLineOverSphere(1.0, WrapQuadrant{1, -1}, Vec3(2, 1.5, 0), Vec3(-2, 1.5, 0), out),
            WrapStatus::NoWrap);
}

// In the plane z = 0, from (+-2, 0.5): tangent points at the angle of p1 plus
// acos(R / |p1|), mirrored for p2; the arc R (pi - 2 angle) over the top.
TEST(WrapSphere, SegmentThroughTheSphereWrapsOverAGreatCircle) {
  const double R = 1.0;
  const Vec3 p1(2, 0.5, 0), p2(-2, 0.5, 0);
  WrapLineResult out;
  // Unconstrained, OpenSim reports "wrapped" (not mandatory) for spheres.
  ASSERT_EQ(wrapLineOverSphere(R, kAll, p1, p2, out), WrapStatus::Wrapped);
  const double a = std::atan2(0.5, 2) + std::acos(R / p1.norm());
  expectVecNear(out.r1, Vec3(std::cos(a), std::sin(a), 0), 1e-12);
  expectVecNear(out.r2, Vec3(-std::cos(a), std::sin(a), 0), 1e-12);
  EXPECT_NEAR(out.length, R * (SimTK::Pi - 2 * a), 1e-12);
  // Surface points: on the sphere, about 2 mm apart, from r1 to r2.
  ASSERT_GE(out.surfacePoints.size(), 3u);
  expectVecNear(out.surfacePoints.front(), out.r1, 1e-15);
  expectVecNear(out.surfacePoints.back(), out.r2, 1e-15);
  for (size_t i = 1; i < out.surfacePoints.size(); ++i) {
    EXPECT_NEAR(out.surfacePoints[i].norm(), R, 1e-12);
    EXPECT_LE((out.surfacePoints[i] - out.surfacePoints[i - 1]).norm(), 0.0021);
    EXPECT_GT(out.surfacePoints[i][1], 0);
  }
}

TEST(WrapSphere, ObliqueSegmentIsTangentOnAGreatCircle) {
  const double R = 0.03;
  const Vec3 p1(0.08, 0.01, -0.03), p2(-0.05, 0.02, 0.06);
  WrapLineResult out;
  ASSERT_EQ(wrapLineOverSphere(R, kAll, p1, p2, out), WrapStatus::Wrapped);
  expectTangent(R, p1, out.r1);
  expectTangent(R, p2, out.r2);
  // A great circle: r1, r2 and both ends lie in one plane through the centre.
  const Vec3 n = (p1 % p2).normalize();
  EXPECT_NEAR(~out.r1 * n, 0, 1e-12);
  EXPECT_NEAR(~out.r2 * n, 0, 1e-12);
  EXPECT_NEAR(out.length, R * std::acos(~out.r1 * out.r2 / (R * R)), 1e-12);
}

// Quadrant -y: a segment passing above the centre must go round below.
TEST(WrapSphere, QuadrantSendsThePathRoundTheOtherSide) {
  const double R = 1.0;
  const Vec3 p1(2, 0.5, 0), p2(-2, 0.5, 0);
  WrapLineResult out;
  ASSERT_EQ(wrapLineOverSphere(R, WrapQuadrant{1, -1}, p1, p2, out), WrapStatus::Wrapped);
  const double a = std::atan2(0.5, 2) - std::acos(R / p1.norm());  // the lower tangents
  expectVecNear(out.r1, Vec3(std::cos(a), std::sin(a), 0), 1e-12);
  expectVecNear(out.r2, Vec3(-std::cos(a), std::sin(a), 0), 1e-12);
  EXPECT_NEAR(out.length, R * (SimTK::Pi + 2 * a), 1e-12);
  for (const Vec3& w : out.surfacePoints) EXPECT_LT(w[1], 0);
  // Quadrant +y allows the side it takes anyway: the unconstrained path
  // (at a tenth of the size: OpenSim compares the distance from p1 to the
  // line's closest point to the centre, in metres, with 1, so this check
  // fails for ends more than 1 m away).
  const double s = 0.1;
  WrapLineResult up;
  ASSERT_EQ(wrapLineOverSphere(s * R, WrapQuadrant{1, 1}, s * p1, s * p2, up),
            WrapStatus::MandatoryWrap);
  EXPECT_NEAR(up.length, s * R * (SimTK::Pi - 2 * (std::atan2(0.5, 2) + std::acos(R / p1.norm()))),
              1e-12);
  EXPECT_EQ(wrapLineOverSphere(R, WrapQuadrant{1, 1}, p1, p2, up), WrapStatus::NoWrap);
}

TEST(WrapSphere, EndPointInsideIsReported) {
  WrapLineResult out;
  EXPECT_EQ(wrapLineOverSphere(1.0, kAll, Vec3(0.5, 0, 0), Vec3(-2, 0.5, 0), out),
            WrapStatus::InsideRadius);
}

// A segment through the centre has no plane: OpenSim falls back on its
// (always NaN) previous tangent points, so the wrap has NaN tangent points
// and a path never chooses it (its length change is NaN).
TEST(WrapSphere, SegmentThroughTheCentreGivesNaNTangentPoints) {
  WrapLineResult out;
  EXPECT_EQ(wrapLineOverSphere(1.0, kAll, Vec3(2, 0, 0), Vec3(-2, 0, 0), out), WrapStatus::Wrapped);
  EXPECT_TRUE(std::isnan(out.r1[0]));
  EXPECT_TRUE(std::isnan(out.r2[0]));
}

}  // namespace
}  // namespace kinesim
