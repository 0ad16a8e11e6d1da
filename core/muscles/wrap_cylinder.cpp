#include "core/muscles/wrap_cylinder.h"

#include <cmath>

#include "core/muscles/wrap_math.h"

namespace kinesim {

namespace {

using SimTK::Vec3;
using wrap::getSign;

// The axis as OpenSim writes it: through (0, 0, -1) along +z.
const Vec3 kAxisPoint(0.0, 0.0, -1.0);
const Vec3 kAxis(0.0, 0.0, 1.0);
constexpr int kMaxTangencyPasses = 100;
// Straight parts must meet the helix within this angle (OpenSim's comment
// says 1 degree; the value is 0.1 degree).
const double kTangencyThreshold = 0.1 * SimTK_DEGREE_TO_RADIAN;
// Surface points every 2 mm (OpenSim assumes metres).
constexpr double kSurfaceStep = 0.002;

// The two lines from p that touch the cylinder within the cross-section
// through p touch it at a and b; foot is p's projection on the axis and
// distance p's distance from the axis.
void findCrossSectionTangents(double radius, const Vec3& p, Vec3& foot, double& distance, Vec3& a,
                              Vec3& b) {
  double t;
  wrap::findClosestPointOnLine(p, kAxisPoint, kAxis, foot, t);
  Vec3 radial = p - foot;
  distance = wrap::normalizeOrZero(radial, radial);
  const double sinTheta = radius / distance;
  double d = radius * sinTheta;
  const Vec3 base = foot + d * radial;
  d = std::sqrt(radius * radius - d * d);
  const Vec3 side = kAxis % radial;
  a = base + d * side;
  b = base - d * side;
}

// OpenSim's tangency correction: if the straight part p-r and the helix
// leaving r at w differ in their angle to the axis by more than the
// threshold, slide r along the axis (overshooting by half) and report it.
bool adjustTangentPoint(const Vec3& p, Vec3& r, const Vec3& w) {
  Vec3 toR = r - p;
  Vec3 toW = w - r;
  wrap::normalizeOrZero(toR, toR);
  wrap::normalizeOrZero(toW, toW);
  // Plain acos: a NaN here (vectors along the axis) means "no correction",
  // as in OpenSim.
  const double alpha = std::acos(~toR * kAxis);
  const double omega = std::acos(~toW * kAxis);
  if (!(std::fabs(alpha - omega) > kTangencyThreshold)) return false;
  Vec3 pOnLine, wOnLine;
  double t;
  wrap::findClosestPointOnLine(p, r, kAxis, pOnLine, t);
  wrap::findClosestPointOnLine(w, r, kAxis, wOnLine, t);
  Vec3 nearPW(SimTK::NaN), nearAxial(SimTK::NaN);
  double s, u;
  wrap::intersectLines(p, w, pOnLine, wOnLine, nearPW, s, nearAxial, u);
  r = r + 1.5 * (nearAxial - r);
  return true;
}

// The helix from out.r1 to out.r2 (the long way round when longWrap), its
// length and surface points every 2 mm. Paths with more than one PathWrap
// also get OpenSim's tangency passes, which move r1 and r2.
void makeSpiralPath(double radius, const Vec3& p1, const Vec3& p2, bool longWrap, bool singleWrap,
                    WrapLineResult& out) {
  const double sense = longWrap ? -1.0 : 1.0;
  int passes = 0;
  for (;;) {
    out.surfacePoints.clear();
    Vec3 a1, a2;
    double t;
    wrap::findClosestPointOnLine(out.r1, kAxisPoint, kAxis, a1, t);
    wrap::findClosestPointOnLine(out.r2, kAxisPoint, kAxis, a2, t);
    const Vec3 axial = a2 - a1;
    const double axialDistance = axial.norm();
    Vec3 u = out.r1 - a1;
    Vec3 v = out.r2 - a2;
    for (int i = 0; i < 3; ++i) {
      u[i] /= radius;
      v[i] /= radius;
    }
    // Clamped: OpenSim's acos gives NaN when r1 and r2 are on one line
    // along the axis and the cosine rounds above 1; the arc is 0 there.
    double theta = wrap::acosClamped((~u * v) / (u.norm() * v.norm()));
    if (longWrap) theta = 2.0 * SimTK_PI - theta;
    const double x = radius * theta;
    const double y = axialDistance;
    out.length = std::sqrt(x * x + y * y);

    Vec3 turnAxis = u % v;
    wrap::normalizeOrZero(turnAxis, turnAxis);
    // The helix at fraction f: u turned by f theta about turnAxis, moved f of
    // the way along the axis.
    auto pointAt = [&, u, a1, axial, turnAxis](double f) {
      SimTK::Rotation R;
      R.setRotationFromAngleAboutNonUnitVector(sense * f * theta, turnAxis);
      const Vec3 turned = R * u;
      Vec3 w;
      for (int i = 0; i < 3; ++i) w[i] = a1[i] + radius * turned[i] + f * axial[i];
      return w;
    };

    int numSegments = static_cast<int>(out.length / kSurfaceStep);
    if (numSegments < 1) numSegments = 1;
    bool restart = false;
    for (int i = 0; i < numSegments; ++i) {
      const double f = static_cast<double>(i) / numSegments;
      const Vec3 w = pointAt(f);
      if (i == 1 && passes < kMaxTangencyPasses && !singleWrap) {
        const bool moved1 = adjustTangentPoint(p1, out.r1, w);
        const bool moved2 = adjustTangentPoint(p2, out.r2, pointAt(1.0 - f));
        if (moved1 || moved2) {
          ++passes;
          restart = true;
          break;
        }
      }
      out.surfacePoints.push_back(w);
    }
    if (!restart) return;
  }
}

// Which preliminary tangent points to use when wrapping is limited to one
// side, and whether the wrap then goes round the far side of the apex.
// OpenSim's case table, kept as it is.
void chooseConstrainedTangents(const WrapQuadrant& q, const Vec3& r1a, const Vec3& r1b,
                               const Vec3& r2a, const Vec3& r2b, double alpha, double beta,
                               WrapLineResult& out, bool& farSide) {
  const bool onA1 = getSign(r1a[q.axis]) == q.sign;
  const bool onB1 = getSign(r1b[q.axis]) == q.sign;
  const bool onA2 = getSign(r2a[q.axis]) == q.sign;
  const bool onB2 = getSign(r2b[q.axis]) == q.sign;
  const bool alphaLarger = alpha > beta;
  auto useBA = [&](bool far) {
    out.r1 = r1b;
    out.r2 = r2a;
    farSide = far;
  };
  auto useAB = [&](bool far) {
    out.r1 = r1a;
    out.r2 = r2b;
    farSide = far;
  };
  if (onA1 && onB1) {
    if (onA2)
      useBA(!alphaLarger);
    else
      useAB(alphaLarger);
  } else if (onA1) {
    useAB(alphaLarger);
  } else if (onB1) {
    useBA(!alphaLarger);
  } else if (onA2) {
    useBA(!alphaLarger);
  } else if (onB2) {
    useAB(alphaLarger);
  } else if (alphaLarger) {
    useAB(true);  // none of the four is on the active side
  } else {
    useBA(true);
  }
}

}  // namespace

WrapStatus wrapLineOverCylinder(double radius, double length, const WrapQuadrant& quadrant,
                                bool singleWrap, const SimTK::Vec3& p1, const SimTK::Vec3& p2,
                                WrapLineResult& out) {
  const double rr = radius * radius;
  const bool constrained = quadrant.sign != 0;
  // OpenSim starts from its previous wrap times a factor that is always NaN
  // (WrapResult copies reset it), so nothing carries over between calls.
  out.r1 = out.r2 = Vec3(SimTK::NaN);
  out.length = 0.0;
  out.surfacePoints.clear();
  out.pointsSet = false;

  if (wrap::calcDistanceSquaredPointToLine(p1, kAxisPoint, kAxis) < rr ||
      wrap::calcDistanceSquaredPointToLine(p2, kAxisPoint, kAxis) < rr)
    return WrapStatus::InsideRadius;

  // Closest approach of the segment to the cylinder's axis segment: decides
  // whether the segment passes through the cylinder.
  const Vec3 axisStart(0.0, 0.0, -0.5 * length);
  const Vec3 axisEnd(0.0, 0.0, 0.5 * length);
  Vec3 nearSegment(SimTK::NaN), nearAxis(SimTK::NaN);
  double tSegment, tAxis;
  wrap::intersectLines(p1, p2, axisStart, axisEnd, nearSegment, tSegment, nearAxis, tAxis);
  const bool crosses =
      wrap::calcDistanceSquared(nearSegment, nearAxis) < rr && tSegment > 0.0 && tSegment < 1.0;

  WrapStatus status = WrapStatus::Wrapped;
  if (!constrained) {
    if (!crosses) return WrapStatus::NoWrap;
    status = WrapStatus::MandatoryWrap;
  }

  Vec3 foot1, foot2, r1a, r1b, r2a, r2b;
  double dist1, dist2;
  findCrossSectionTangents(radius, p1, foot1, dist1, r1a, r1b);
  findCrossSectionTangents(radius, p2, foot2, dist2, r2a, r2b);

  bool farSide = false;
  bool longWrap = false;
  if (constrained) {
    const int s1 = getSign(p1[quadrant.axis]);
    const int s2 = getSign(p2[quadrant.axis]);
    if (s1 == quadrant.sign || s2 == quadrant.sign) {
      // An end on the allowed side: a crossing must wrap; otherwise the
      // segment may wrap only if its ends are on opposite sides and its
      // closest approach to the axis is on the forbidden side.
      if (crosses)
        status = WrapStatus::MandatoryWrap;
      else if (s1 != s2 && getSign(nearSegment[quadrant.axis]) != quadrant.sign)
        status = WrapStatus::Wrapped;
      else
        return WrapStatus::NoWrap;
    }
    const Vec3 m1a = r1a - foot1, m1b = r1b - foot1;
    const Vec3 m2a = r2a - foot2, m2b = r2b - foot2;
    // Plain acos: NaN makes both comparisons false, as in OpenSim.
    const double alpha = std::acos((~m1a * m2b) / (m1a.norm() * m2b.norm()));
    const double beta = std::acos((~m1b * m2a) / (m1b.norm() * m2a.norm()));
    chooseConstrainedTangents(quadrant, r1a, r1b, r2a, r2b, alpha, beta, out, farSide);
    // A long wrap (more than half way round) when the tangent points lie on
    // the side away from where the straight parts head.
    const Vec3 towardsSurface = (out.r1 - p1) + (out.r2 - p2);
    const Vec3 fromAxis = (out.r1 - foot1) + (out.r2 - foot2);
    if ((~fromAxis * towardsSurface) < 0.0) longWrap = true;
  } else {
    // Unconstrained: the pair of candidates closest in direction.
    Vec3 m1a = r1a - foot1, m1b = r1b - foot1, m2a = r2a - foot2, m2b = r2b - foot2;
    wrap::normalizeOrZero(m1a, m1a);
    wrap::normalizeOrZero(m1b, m1b);
    wrap::normalizeOrZero(m2a, m2a);
    wrap::normalizeOrZero(m2b, m2b);
    const double aa = ~m1a * m2a, ab = ~m1a * m2b, ba = ~m1b * m2a, bb = ~m1b * m2b;
    if (aa > ab && aa > ba && aa > bb) {
      out.r1 = r1a;
      out.r2 = r2a;
    } else if (ab > ba && ab > bb) {
      out.r1 = r1a;
      out.r2 = r2b;
    } else if (ba > bb) {
      out.r1 = r1b;
      out.r2 = r2a;
    } else {
      out.r1 = r1b;
      out.r2 = r2b;
    }
  }

  // The apex: the cylinder's edge facing the point of the segment that
  // divides it in the ratio of the end points' distances from the axis (or
  // the opposite edge for a far-side wrap).
  double t = dist1 / (dist1 + dist2);
  const Vec3 mid = p1 + t * (p2 - p1);
  Vec3 axisPoint;
  wrap::findClosestPointOnLine(mid, kAxisPoint, kAxis, axisPoint, t);
  Vec3 l1 = p1 - axisPoint, l2 = p2 - axisPoint;
  wrap::normalizeOrZero(l1, l1);
  wrap::normalizeOrZero(l2, l2);
  // As OpenSim: a UnitVec3 (divided by its norm), then normalized again
  // (which zeroes it if the cross product was zero).
  const Vec3 cross12 = l1 % l2;
  Vec3 normal = cross12 / cross12.norm();
  wrap::normalizeOrZero(normal, normal);
  Vec3 toward1 = kAxis % normal, toward2 = normal % kAxis;
  wrap::normalizeOrZero(toward1, toward1);
  wrap::normalizeOrZero(toward2, toward2);
  const Vec3 apex1 = axisPoint + radius * toward1;
  const Vec3 apex2 = axisPoint + radius * toward2;
  const bool nearer1 =
      wrap::calcDistanceSquared(mid, apex1) < wrap::calcDistanceSquared(mid, apex2);
  const Vec3& apex = (farSide ? !nearer1 : nearer1) ? apex1 : apex2;

  // Slide r1 and r2 along the axis to the plane through p1, p2 and the apex,
  // unless that moves them past the other end's cross-section.
  Vec3 u1 = p1 - apex, u2 = p2 - apex;
  wrap::normalizeOrZero(u1, u1);
  wrap::normalizeOrZero(u2, u2);
  const Vec3 crossApex = u1 % u2;
  const Vec3 planeNormal = crossApex / crossApex.norm();
  const double d = -p1[0] * planeNormal[0] - p1[1] * planeNormal[1] - p1[2] * planeNormal[2];
  Vec3 r1p, r2p;
  const bool cut1 = wrap::intersectSegmentPlane(out.r1 - 10.0 * kAxis, out.r1 + 10.0 * kAxis,
                                                planeNormal, d, r1p);
  const bool cut2 = wrap::intersectSegmentPlane(out.r2 - 10.0 * kAxis, out.r2 + 10.0 * kAxis,
                                                planeNormal, d, r2p);
  // OpenSim projects onto the line through foot1 with direction foot2 (a
  // point, used as a direction): the axis, unless foot2 is the origin.
  if (cut1) {
    Vec3 onAxis;
    wrap::findClosestPointOnLine(r1p, foot1, foot2, onAxis, t);
    if (wrap::calcDistanceSquared(onAxis, foot2) < wrap::calcDistanceSquared(foot1, foot2))
      out.r1 = r1p;
  }
  if (cut2) {
    Vec3 onAxis;
    wrap::findClosestPointOnLine(r2p, foot1, foot2, onAxis, t);
    if (wrap::calcDistanceSquared(onAxis, foot1) < wrap::calcDistanceSquared(foot2, foot1))
      out.r2 = r2p;
  }

  // Both tangent points beyond the cylinder's ends: no wrap.
  const double halfLength = length / 2.0;
  if ((out.r1[2] < -halfLength || out.r1[2] > halfLength) &&
      (out.r2[2] < -halfLength || out.r2[2] > halfLength))
    return WrapStatus::NoWrap;

  makeSpiralPath(radius, p1, p2, longWrap, singleWrap, out);
  out.pointsSet = true;
  return status;
}

}  // namespace kinesim
