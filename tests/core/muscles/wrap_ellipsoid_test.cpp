// WrapEllipsoid: in a principal plane the wrap is the 2D ellipse's, whose
// tangent points and arc length are solved here by hand; off it, the
// tangent points must still be tangent and on the surface.
#include <gtest/gtest.h>

#include <cmath>

#include "core/muscles/wrap_ellipsoid.h"

namespace kinesim {
namespace {

using SimTK::Vec3;

const WrapQuadrant kAll{0, 0};
const WrapMethod kMethods[] = {WrapMethod::Hybrid, WrapMethod::Midpoint, WrapMethod::Axial};

// The tangent point from p (z = 0) on the ellipse of semi-axes a, b with
// the larger y: (a cos t, b sin t) with (px/a) cos t + (py/b) sin t = 1.
// Returned in [0, 2 pi).
double upperTangentAngle(double a, double b, const Vec3& p) {
  const double A = p[0] / a, B = p[1] / b;
  const double phi = std::atan2(B, A), d = std::acos(1 / std::hypot(A, B));
  const double t = std::sin(phi + d) > std::sin(phi - d) ? phi + d : phi - d;
  return std::fmod(t + 4 * SimTK::Pi, 2 * SimTK::Pi);
}

// Arc length of the ellipse from angle t1 to t2 (Simpson's rule).
double ellipseArc(double a, double b, double t1, double t2) {
  const int n = 20000;
  auto f = [&](double t) { return std::hypot(a * std::sin(t), b * std::cos(t)); };
  const double h = (t2 - t1) / n;
  double sum = f(t1) + f(t2);
  for (int i = 1; i < n; ++i) sum += f(t1 + i * h) * (i % 2 ? 4 : 2);
  return sum * h / 3;
}

// Cosine between the straight part p-r and the surface normal at r.
double tangencyError(const Vec3& radii, const Vec3& p, const Vec3& r) {
  Vec3 n;
  for (int i = 0; i < 3; ++i) n[i] = r[i] / (radii[i] * radii[i]);
  return ~(r - p).normalize() * n.normalize();
}

double surfaceError(const Vec3& radii, const Vec3& r) {
  double e = -1;
  for (int i = 0; i < 3; ++i) e += std::pow(r[i] / radii[i], 2);
  return e;
}

TEST(WrapEllipsoid, SegmentClearOfTheEllipsoidDoesNotWrap) {
  const Vec3 radii(0.06, 0.03, 0.04);
  WrapLineResult out;
  for (WrapMethod m : kMethods) {
    EXPECT_EQ(wrapLineOverEllipsoid(radii, kAll, m, Vec3(0.1, 0.035, 0), Vec3(-0.1, 0.035, 0), out),
              WrapStatus::NoWrap);
    // The line crosses, but not between the ends.
    EXPECT_EQ(wrapLineOverEllipsoid(radii, kAll, m, Vec3(0.2, 0.01, 0), Vec3(0.1, 0.01, 0), out),
              WrapStatus::NoWrap);
  }
}

// In the plane z = 0 every method's wrapping plane is z = 0: the tangent
// points are the ellipse's, and the length its arc between them.
TEST(WrapEllipsoid, InAPrincipalPlaneItIsTheEllipsesWrap) {
  const Vec3 radii(0.06, 0.03, 0.04);
  const Vec3 p1(0.1, 0.01, 0), p2(-0.1, 0.012, 0);
  const double t1 = upperTangentAngle(radii[0], radii[1], p1);
  const double t2 = upperTangentAngle(radii[0], radii[1], p2);
  const Vec3 r1(radii[0] * std::cos(t1), radii[1] * std::sin(t1), 0);
  const Vec3 r2(radii[0] * std::cos(t2), radii[1] * std::sin(t2), 0);
  const double arc = ellipseArc(radii[0], radii[1], t1, t2);
  for (WrapMethod m : kMethods) {
    WrapLineResult out;
    ASSERT_EQ(wrapLineOverEllipsoid(radii, kAll, m, p1, p2, out), WrapStatus::MandatoryWrap);
    EXPECT_LT((out.r1 - r1).norm(), 1e-6);
    EXPECT_LT((out.r2 - r2).norm(), 1e-6);
    // The surface path is a polyline of 1 mm chords, slightly shorter.
    EXPECT_NEAR(out.length, arc, 2e-6);
    EXPECT_LT(out.length, arc);
    std::printf("method %d: tangent points off by %.2e, %.2e m; length %.9f vs arc %.9f\n",
                static_cast<int>(m), (out.r1 - r1).norm(), (out.r2 - r2).norm(), out.length, arc);
    ASSERT_EQ(out.surfacePoints.size(), static_cast<size_t>((r1 - r2).norm() / 0.001) + 1);
    // The tangent search stops at a squared residual of 1e-8 (in the
    // scaled coordinates): r1 and r2 are on the surface to about 1e-7.
    for (const Vec3& w : out.surfacePoints) {
      EXPECT_NEAR(surfaceError(radii, w), 0, 1e-6);
      EXPECT_NEAR(w[2], 0, 1e-12);
      EXPECT_GT(w[1], 0);
    }
  }
}

// Off the principal planes: tangent and on the surface, for each method.
TEST(WrapEllipsoid, ObliqueSegmentIsTangentForEachMethod) {
  const Vec3 radii(0.035, 0.02, 0.02);
  const Vec3 p1(0.05, 0.012, -0.02), p2(-0.04, 0.004, 0.03);
  double lengths[3];
  for (WrapMethod m : kMethods) {
    WrapLineResult out;
    ASSERT_EQ(wrapLineOverEllipsoid(radii, kAll, m, p1, p2, out), WrapStatus::MandatoryWrap);
    // To the tangent search's tolerance (a squared residual of 1e-8 in
    // coordinates scaled to the ellipsoid's size).
    EXPECT_NEAR(surfaceError(radii, out.r1), 0, 1e-4);
    EXPECT_NEAR(surfaceError(radii, out.r2), 0, 1e-4);
    EXPECT_NEAR(tangencyError(radii, p1, out.r1), 0, 1e-5);
    EXPECT_NEAR(tangencyError(radii, p2, out.r2), 0, 1e-5);
    // r1, r2 and the ends lie in one plane (the wrapping plane).
    const Vec3 n = ((p1 - p2) % (p1 - out.r1)).normalize();
    EXPECT_NEAR(~(out.r2 - p2) * n, 0, 1e-6);
    lengths[static_cast<int>(m)] = out.length;
    std::printf("method %d: length %.9f, tangency %.1e %.1e, surface %.1e\n", static_cast<int>(m),
                out.length, tangencyError(radii, p1, out.r1), tangencyError(radii, p2, out.r2),
                surfaceError(radii, out.r1));
  }
  // The methods choose different planes here.
  EXPECT_GT(std::fabs(lengths[0] - lengths[1]), 1e-7);
}

// Quadrant +y: a segment passing below the centre goes round over the top.
TEST(WrapEllipsoid, QuadrantSendsThePathRoundTheOtherSide) {
  const Vec3 radii(0.06, 0.03, 0.04);
  const Vec3 p1(0.1, -0.01, 0), p2(-0.1, -0.012, 0);
  WrapLineResult free, up;
  ASSERT_EQ(wrapLineOverEllipsoid(radii, kAll, WrapMethod::Hybrid, p1, p2, free),
            WrapStatus::MandatoryWrap);
  for (const Vec3& w : free.surfacePoints) EXPECT_LT(w[1], 0);
  ASSERT_EQ(wrapLineOverEllipsoid(radii, WrapQuadrant{1, 1}, WrapMethod::Hybrid, p1, p2, up),
            WrapStatus::MandatoryWrap);
  for (const Vec3& w : up.surfacePoints) EXPECT_GT(w[1], 0);
  const double t1 = upperTangentAngle(radii[0], radii[1], p1);
  const double t2 = upperTangentAngle(radii[0], radii[1], p2);
  EXPECT_LT((up.r1 - Vec3(radii[0] * std::cos(t1), radii[1] * std::sin(t1), 0)).norm(), 1e-6);
  EXPECT_LT((up.r2 - Vec3(radii[0] * std::cos(t2), radii[1] * std::sin(t2), 0)).norm(), 1e-6);
  EXPECT_NEAR(up.length, ellipseArc(radii[0], radii[1], t1, t2), 2e-6);
  EXPECT_GT(up.length, free.length);
}

TEST(WrapEllipsoid, EndPointInsideIsReported) {
  WrapLineResult out;
  EXPECT_EQ(wrapLineOverEllipsoid(Vec3(0.06, 0.03, 0.04), kAll, WrapMethod::Hybrid,
                                  Vec3(0.05, 0, 0), Vec3(-0.1, 0.01, 0), out),
            WrapStatus::InsideRadius);
}

// Eberly's closest point: on the surface, and the offset along the normal.
TEST(WrapEllipsoid, ClosestPointIsAlongTheNormal) {
  const Vec3 radii(1.4, 0.8, 0.8);  // scaled as the wrap does (sum 3)
  const Vec3 points[] = {{2, 0.5, 0.3}, {0.3, 0.2, -0.1}, {0, 1.5, 0}, {0.5, 0, 0.2}};
  for (const Vec3& p : points) {
    Vec3 x(SimTK::NaN);
    const double d =
        findClosestPointOnEllipsoid(radii, radii[0], radii[1], radii[2], p[0], p[1], p[2], x);
    ASSERT_GE(d, 0);
    // Newton stops when the sixth-degree polynomial is below 1e-9.
    EXPECT_NEAR(surfaceError(radii, x), 0, 1e-6) << p;
    EXPECT_NEAR((p - x).norm(), d, 1e-12);
    Vec3 n;
    for (int i = 0; i < 3; ++i) n[i] = x[i] / (radii[i] * radii[i]);
    EXPECT_NEAR(((p - x).normalize() % n.normalize()).norm(), 0, 1e-6) << p;
  }
}

}  // namespace
}  // namespace kinesim
