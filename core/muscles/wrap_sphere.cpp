#include "core/muscles/wrap_sphere.h"

#include <cmath>

#include "core/muscles/wrap_math.h"

namespace kinesim {

namespace {

using SimTK::Vec3;
using wrap::getSign;

constexpr double kSurfaceStep = 0.002;  // surface points every 2 mm

// The two points where lines from p touch the sphere within the plane of
// normal n through p and the centre. Built as OpenSim does: the direction to
// the centre turned by +-asin(R/|p|) in that plane, times the tangent length.
void findTangents(double radius, const Vec3& p, const Vec3& n, Vec3& a, Vec3& b) {
  Vec3 y = -p;
  wrap::normalizeOrZero(y, y);
  const Vec3 z = n % y;
  const double distance = p.norm();
  const double angle = std::asin(radius / distance);
  const double c = std::cos(angle), s = std::sin(angle);
  for (int i = 0; i < 3; ++i) {
    a[i] = p[i] + (y[i] * c + z[i] * -s) * distance * c;
    b[i] = p[i] + (y[i] * c + z[i] * s) * distance * c;
  }
}

// Points of the arc from r1 turned by `angle` about `axis` (through the
// centre), every 2 mm, r1 and r2 included. OpenSim's own points are not
// used for drawing: it turns them by the angle in radians times pi/180, so
// they bunch up at r1 and the drawn path cuts through the sphere.
void sampleArc(const Vec3& r1, const Vec3& r2, const Vec3& axis, double angle, double length,
               std::vector<Vec3>& points) {
  points.clear();
  points.push_back(r1);
  const double steps = std::fabs(length) / kSurfaceStep;
  const int numSegments = std::isfinite(steps) ? std::max(1, static_cast<int>(steps)) : 1;
  SimTK::Rotation R;
  for (int i = 1; i < numSegments; ++i) {
    R.setRotationFromAngleAboutNonUnitVector(angle * i / numSegments, axis);
    points.push_back(R * r1);
  }
  points.push_back(r2);
}

}  // namespace

WrapStatus wrapLineOverSphere(double radius, const WrapQuadrant& quadrant, const SimTK::Vec3& p1,
                              const SimTK::Vec3& p2, WrapLineResult& out) {
  // Nothing carries over from the previous wrap (see the cylinder).
  out.r1 = out.r2 = Vec3(SimTK::NaN);
  out.length = 0.0;
  out.surfacePoints.clear();
  out.pointsSet = true;  // OpenSim's flag starts true here
  WrapStatus status = WrapStatus::Wrapped;
  bool farSide = false;

  if (p1.norm() < radius || p2.norm() < radius) return WrapStatus::InsideRadius;

  // Where the line p2 + l (p1 - p2) meets the sphere: both crossings must
  // lie strictly between the end points.
  const Vec3 p21 = p1 - p2;
  const Vec3 toCentre = -p2;
  const double a = ~p21 * p21;
  const double b = -2.0 * (~toCentre * p21);
  const double c = (~toCentre * toCentre) - radius * radius;
  const double disc = b * b - 4.0 * a * c;
  if (disc < 0.0) {
    out.pointsSet = false;
    return WrapStatus::NoWrap;
  }
  const double l1 = (-b + std::sqrt(disc)) / (2.0 * a);
  const double l2 = (-b - std::sqrt(disc)) / (2.0 * a);
  if (!(0.0 < l1 && l1 < 1.0) || !(0.0 < l2 && l2 < 1.0) || l1 < l2) {
    out.pointsSet = false;
    return WrapStatus::NoWrap;
  }

  Vec3 direction, toP2;
  wrap::normalizeOrZero(p21, direction);
  wrap::normalizeOrZero(p2, toP2);
  const Vec3 h = direction % toP2;
  // A line through the centre has no plane of its own: OpenSim then uses
  // its previous tangent points, which are always NaN (see the cylinder).
  if (!(h.norm() < 0.00001)) {
    Vec3 n;
    wrap::normalizeOrZero(h, n);
    Vec3 r1a, r1b, r2a, r2b;
    findTangents(radius, p1, n, r1a, r1b);
    findTangents(radius, p2, n, r2a, r2b);
    Vec3 m1a, m1b, m2a, m2b;
    wrap::normalizeOrZero(r1a, m1a);
    wrap::normalizeOrZero(r1b, m1b);
    wrap::normalizeOrZero(r2a, m2a);
    wrap::normalizeOrZero(r2b, m2b);

    // The pair closest in direction; the others are the alternatives for
    // the flip below.
    const Vec3 *other1, *other2;
    const double j1 = ~m1a * m2a, j2 = ~m1a * m2b, j3 = ~m1b * m2a, j4 = ~m1b * m2b;
    if (j1 > j2 && j1 > j3 && j1 > j4) {
      out.r1 = r1a, out.r2 = r2a, other1 = &r1b, other2 = &r2b;
    } else if (j2 > j3 && j2 > j4) {
      out.r1 = r1a, out.r2 = r2b, other1 = &r1b, other2 = &r2a;
    } else if (j3 > j4) {
      out.r1 = r1b, out.r2 = r2a, other1 = &r1a, other2 = &r2b;
    } else {
      out.r1 = r1b, out.r2 = r2b, other1 = &r1a, other2 = &r2a;
    }

    if (quadrant.sign != 0) {
      const int ax = quadrant.axis;
      const int s1 = getSign(p1[ax]), s2 = getSign(p2[ax]);
      if (s1 == quadrant.sign || s2 == quadrant.sign) {
        // The closest point of the line to the centre decides, as for the
        // cylinder (OpenSim's parameter runs from p1 towards p2 here).
        Vec3 closest;
        double t;
        wrap::findClosestPointOnLine(Vec3(0), p1, direction, closest, t);
        t = -t;
        if (closest.normSqr() < radius * radius && t > 0.0 && t < 1.0)
          status = WrapStatus::MandatoryWrap;
        else if (s1 != s2 && getSign(closest[ax]) != quadrant.sign)
          status = WrapStatus::Wrapped;
        else
          return WrapStatus::NoWrap;
      }
      if (s1 != quadrant.sign || s2 != quadrant.sign) {
        Vec3 side(0);
        side[ax] = quadrant.sign;
        // The tangent point of each end nearer the centre direction...
        Vec3 towardCentre = -p1 - p2;
        wrap::normalizeOrZero(towardCentre, towardCentre);
        if ((~m1a * towardCentre) > (~m1b * towardCentre)) {
          out.r1 = r1a, other1 = &r1b;
        } else {
          out.r1 = r1b, other1 = &r1a;
        }
        if ((~m2a * towardCentre) > (~m2b * towardCentre)) {
          out.r2 = r2a, other2 = &r2b;
        } else {
          out.r2 = r2b, other2 = &r2a;
        }
        // ...flipped to the others if the straight parts head to the
        // forbidden side.
        Vec3 heading = (out.r1 - p1) + (out.r2 - p2);
        wrap::normalizeOrZero(heading, heading);
        if ((~heading * side) < 0.0) {
          out.r1 = *other1;
          out.r2 = *other2;
        }
        // Far side: the tangent points lie away from where the straight
        // parts head.
        heading = (out.r1 - p1) + (out.r2 - p2);
        const Vec3 fromCentre = out.r1 + out.r2;
        if ((~fromCentre * heading) < 0.0) farSide = true;
      }
    }
  }

  Vec3 n1, n2;
  wrap::normalizeOrZero(out.r1, n1);
  wrap::normalizeOrZero(out.r2, n2);
  // Clamped: the cosine of nearly equal directions can round above 1.
  double angle = wrap::acosClamped(~n1 * n2);
  // OpenSim's sign: a far-side arc gets a negative angle, hence a negative
  // length (kept to give OpenSim's path lengths).
  if (farSide) angle = -(2 * SimTK_PI - angle);
  out.length = radius * angle;
  Vec3 axis = n1 % n2;
  wrap::normalizeOrZero(axis, axis);
  sampleArc(out.r1, out.r2, axis, angle, out.length, out.surfacePoints);
  return status;
}

}  // namespace kinesim
