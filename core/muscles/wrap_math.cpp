#include "core/muscles/wrap_math.h"

namespace kinesim::wrap {

namespace {
// Tolerance of the segment-plane test (OpenSim's LINE_EPSILON).
constexpr double kLineEpsilon = 0.00001;
}  // namespace

double calcDistanceSquaredPointToLine(const SimTK::Vec3& point, const SimTK::Vec3& linePoint,
                                      const SimTK::Vec3& direction) {
  const SimTK::Vec3 toLine = linePoint - point;
  const SimTK::Vec3 n = direction.normalize();
  return (toLine - (~toLine * n) * n).normSqr();
}

void findClosestPointOnLine(const SimTK::Vec3& point, const SimTK::Vec3& linePoint,
                            const SimTK::Vec3& direction, SimTK::Vec3& closest, double& t) {
  SimTK::Vec3 toPoint = point - linePoint;
  SimTK::Vec3 unit = direction;
  const double distance = normalizeOrZero(toPoint, toPoint);
  const double scale = normalizeOrZero(unit, unit);
  t = (~toPoint * unit) * distance;
  closest = linePoint + t * unit;
  t = t / scale;
}

bool intersectLines(const SimTK::Vec3& p1, const SimTK::Vec3& p2, const SimTK::Vec3& p3,
                    const SimTK::Vec3& p4, SimTK::Vec3& near1, double& s, SimTK::Vec3& near2,
                    double& t) {
  SimTK::Vec3 u1 = p2 - p1;
  const double len1 = normalizeOrZero(u1, u1);
  SimTK::Vec3 u2 = p4 - p3;
  const double len2 = normalizeOrZero(u2, u2);
  const SimTK::Vec3 cross = u1 % u2;
  const double denom = cross.normSqr();
  if (isEqualWithinRoundoff(denom, 0.0)) {
    s = t = SimTK::NaN;
    return false;
  }
  // Cramer's rule on (p3 - p1, direction, u1 x u2): the determinant with the
  // other line's direction in the middle row gives each parameter.
  SimTK::Mat33 m;
  m[0] = (p3 - p1).transpose();
  m[1] = u1.transpose();
  m[2] = cross.transpose();
  t = SimTK::det(m) / denom;
  near2 = p3 + t * u2;
  m[1] = u2.transpose();
  s = SimTK::det(m) / denom;
  near1 = p1 + s * u1;
  s /= len1;
  t /= len2;
  return true;
}

bool intersectSegmentPlane(const SimTK::Vec3& a, const SimTK::Vec3& b, const SimTK::Vec3& n,
                           double d, SimTK::Vec3& crossing) {
  const SimTK::Vec3 ab = b - a;
  const double along = ~ab * n;
  if (std::fabs(along) < kLineEpsilon) return false;
  const double t = (-d - n[0] * a[0] - n[1] * a[1] - n[2] * a[2]) / along;
  if (t < -kLineEpsilon || t > 1.0 + kLineEpsilon) return false;
  crossing = a + t * ab;
  return true;
}

}  // namespace kinesim::wrap
