#include "core/muscles/wrap_ellipsoid.h"

#include <cmath>

#include "core/muscles/wrap_math.h"

namespace kinesim {

namespace {

using SimTK::Vec3;

constexpr double kTiny = 0.00000001;      // tangent search: stop below this squared residual
constexpr double kMuBlendMin = 0.7073;    // at or below: all fan (above cos 45 degrees)
constexpr double kMuBlendMax = 0.9;       // at or above: all Frans
constexpr int kNumFanSamples = 300;       // OpenSim: fewer samples give more jitter
constexpr double kSvBoundaryBlend = 0.3;  // fade the Frans result out near the chord's ends
constexpr double kSurfaceStep = 0.001;    // surface path pieces of 1 mm (metres assumed)
constexpr int kMaxSurfaceSegments = 499;

inline double square(double x) { return x * x; }

// Closest point of the ellipse (x/a)^2 + (y/b)^2 = 1 to (u, v) (Eberly),
// with OpenSim's special cases near the axes. Always writes x and y.
double closestPointToEllipse(double a, double b, double u, double v, double& x, double& y) {
  const double a2 = a * a, b2 = b * b;
  const double a2u2 = a2 * (u * u), b2v2 = b2 * (v * v);
  const bool nearXOrigin = wrap::isEqualWithinRoundoff(0.0, u);
  const bool nearYOrigin = wrap::isEqualWithinRoundoff(0.0, v);
  if (nearXOrigin && nearYOrigin) {
    if (a < b) {
      x = (u < 0.0 ? -a : a);
      y = v;
      return a;
    }
    x = u;
    y = (v < 0.0 ? -b : b);
    return b;
  }
  if (nearXOrigin) {
    if (a >= b || std::fabs(v) >= b - a2 / b) {
      x = u;
      y = (v >= 0 ? b : -b);
      return std::fabs(y - v);
    }
    y = b2 * v / (b2 - a2);
    const double dy = y - v;
    const double ydb = y / b;
    x = a * std::sqrt(std::fabs(1 - ydb * ydb));
    return std::sqrt(x * x + dy * dy);
  }
  if (nearYOrigin) {
    if (b >= a || std::fabs(u) >= a - b2 / a) {
      x = (u >= 0 ? a : -a);
      y = v;
      return std::fabs(x - u);
    }
    x = a2 * u / (a2 - b2);
    const double dx = x - u;
    const double xda = x / a;
    y = b * std::sqrt(std::fabs(1 - xda * xda));
    return std::sqrt(dx * dx + y * y);
  }
  double t = 0.0;
  if (!((u / a) * (u / a) + (v / b) * (v / b) < 1.0)) t = std::max(a, b) * std::sqrt(u * u + v * v);
  double P = 0, Q = 0;
  for (int i = 0; i < 64; ++i) {
    P = t + a2;
    Q = t + b2;
    const double P2 = P * P, Q2 = Q * Q;
    const double f = P2 * Q2 - a2u2 * Q2 - b2v2 * P2;
    if (std::fabs(f) < 1e-09) break;
    const double fp = 2.0 * (P * Q * (P + Q) - a2u2 * Q - b2v2 * P);
    t -= f / fp;
  }
  x = a2 * u / P;
  y = b2 * v / Q;
  const double dx = x - u, dy = y - v;
  return std::sqrt(dx * dx + dy * dy);
}

}  // namespace

double findClosestPointOnEllipsoid(const Vec3& dimensions, double a, double b, double c, double u,
                                   double v, double w, Vec3& closest, int specialAxis) {
  if (specialAxis < 0) {
    // Near more than one coordinate plane: the narrowest cross-section.
    const double uvw[3] = {u, v, w};
    double minRadiiSum = SimTK::Infinity;
    for (int i = 0; i < 3; ++i) {
      if (!wrap::isEqualWithinRoundoff(0.0, uvw[i])) continue;
      double sum = 0;
      for (int j = 0; j < 3; ++j)
        if (j != i) sum += dimensions[j];
      if (minRadiiSum > sum) {
        specialAxis = i;
        minRadiiSum = sum;
      }
    }
  }
  if (specialAxis == 0) {
    closest[0] = u;
    return closestPointToEllipse(b, c, v, w, closest[1], closest[2]);
  }
  if (specialAxis == 1) {
    closest[1] = v;
    return closestPointToEllipse(c, a, w, u, closest[2], closest[0]);
  }
  if (specialAxis == 2) {
    closest[2] = w;
    return closestPointToEllipse(a, b, u, v, closest[0], closest[1]);
  }
  const double a2 = a * a, b2 = b * b, c2 = c * c;
  const double a2u2 = a2 * (u * u), b2v2 = b2 * (v * v), c2w2 = c2 * (w * w);
  double t = 0.0;
  if (!((u / a) * (u / a) + (v / b) * (v / b) + (w / c) * (w / c) < 1.0))
    t = std::max(std::max(a, b), c) * std::sqrt(u * u + v * v + w * w);
  for (int i = 0; i < 64; ++i) {
    const double P = t + a2, Q = t + b2, R = t + c2;
    const double P2 = P * P, Q2 = Q * Q, R2 = R * R;
    const double f = P2 * Q2 * R2 - a2u2 * Q2 * R2 - b2v2 * P2 * R2 - c2w2 * P2 * Q2;
    if (std::fabs(f) < 1e-09) {
      closest[0] = a2 * u / P;
      closest[1] = b2 * v / Q;
      closest[2] = c2 * w / R;
      return (closest - Vec3(u, v, w)).norm();
    }
    const double PQ = P * Q, PR = P * R, QR = Q * R, PQR = P * Q * R;
    const double fp = 2.0 * (PQR * (QR + PR + PQ) - a2u2 * QR * (Q + R) - b2v2 * PR * (P + R) -
                             c2w2 * PQ * (P + Q));
    t -= f / fp;
  }
  return -1.0;  // OpenSim leaves the output as it was
}

namespace {

// The residuals of the tangent-point conditions for r (with the multiplier
// d): r in the plane (vs, vs4), on the surface, and the tangent plane at r
// (normal nr) through both r and p.
struct TangentResiduals {
  double e[4];
  double sumSquares() const { return square(e[0]) + square(e[1]) + square(e[2]) + square(e[3]); }
};

TangentResiduals calcTangentResiduals(const Vec3& r, double d, const Vec3& p, const Vec3& m,
                                      const Vec3& a, const Vec3& vs, double vs4) {
  Vec3 nr;
  for (int i = 0; i < 3; ++i) nr[i] = 2.0 * (r[i] - m[i]) / square(a[i]);
  TangentResiduals res;
  res.e[0] = (~vs * r) + vs4;
  res.e[1] = -1.0;
  for (int i = 0; i < 3; ++i) res.e[1] += square((r[i] - m[i]) / a[i]);
  res.e[2] = (~nr * r) + d;
  res.e[3] = (~nr * p) + d;
  return res;
}

// OpenSim's calcTangentPoint: moves r (starting at c1) within the plane
// until the line from p touches the ellipsoid there. A Levenberg-Marquardt
// style search (diagonal boosted by 1 + alpha, steps of 1/16, damped near
// the line p-centre, then extended by doubling while the residual falls).
void findTangentPoint(double pe, Vec3& r, const Vec3& p, const Vec3& m, const Vec3& a,
                      const Vec3& vs, double vs4) {
  if (std::fabs(pe) < 0.0001) {  // p is on the surface: it is its own tangent point
    r = p;
    return;
  }
  constexpr int kMaxIterations = 50, kMaxInner = 1000;
  double alpha = 0.01;
  Vec3 nr;
  for (int i = 0; i < 3; ++i) nr[i] = 2.0 * (r[i] - m[i]) / square(a[i]);
  double d = -(~nr * r);
  TangentResiduals res = calcTangentResiduals(r, d, p, m, a, vs, vs4);
  double ssqo = res.sumSquares();
  double ssq = ssqo;
  for (int nit = 0; ssq > kTiny && nit < kMaxIterations; ++nit) {
    SimTK::Mat44 J;
    for (int i = 0; i < 3; ++i) {
      J[i][0] = vs[i];
      J[i][1] = 2.0 * (r[i] - m[i]) / square(a[i]);
      J[i][2] = 2.0 * (2.0 * r[i] - m[i]) / square(a[i]);
      J[i][3] = 2.0 * p[i] / square(a[i]);
    }
    J[3][0] = 0.0;
    J[3][1] = 0.0;
    J[3][2] = 1.0;
    J[3][3] = 1.0;
    Vec3 pr = p - r, pm = p - m;
    wrap::normalizeOrZero(pr, pr);
    wrap::normalizeOrZero(pm, pm);
    const double pcos = ~pr * pm;
    const double damping = pcos > 0.1 ? 1.0 - std::pow(pcos, 100) : 1.0;
    double g[4];
    for (int i = 0; i < 4; ++i) {
      g[i] = 0.0;
      for (int j = 0; j < 4; ++j) g[i] -= J[i][j] * res.e[j];
    }
    SimTK::Mat44 JJt;
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) {
        JJt[i][j] = 0.0;
        for (int k = 0; k < 4; ++k) JJt[i][j] += J[i][k] * J[j][k];
      }
    double diag[4];
    for (int i = 0; i < 4; ++i) diag[i] = JJt[i][i];

    // Grow alpha until a step lowers the residual (steps accumulate).
    double step[4] = {0, 0, 0, 0};
    for (int inner = 0; ssq >= ssqo && inner < kMaxInner; ++inner) {
      for (int i = 0; i < 4; ++i) JJt[i][i] = diag[i] * (1.0 + alpha);
      const SimTK::Mat44 inv = JJt.invert();
      for (int i = 0; i < 4; ++i) {
        step[i] = 0.0;
        for (int j = 0; j < 4; ++j) step[i] += damping * inv[i][j] * g[j] / 16.0;
      }
      for (int i = 0; i < 3; ++i) r[i] += step[i];
      d += step[3];
      res = calcTangentResiduals(r, d, p, m, a, vs, vs4);
      ssqo = ssq;
      ssq = res.sumSquares();
      alpha *= 4.0;
    }
    alpha /= 8.0;

    // Then keep going that way, doubling, while it helps; undo the last.
    double factor = 0.5;
    for (int inner = 0; ssq <= ssqo && inner < kMaxInner; ++inner) {
      factor *= 2.0;
      for (int i = 0; i < 3; ++i) r[i] += step[i] * factor;
      d += step[3] * factor;
      res = calcTangentResiduals(r, d, p, m, a, vs, vs4);
      ssqo = ssq;
      ssq = res.sumSquares();
    }
    for (int i = 0; i < 3; ++i) r[i] -= step[i] * factor;
    d -= step[3] * factor;
    res = calcTangentResiduals(r, d, p, m, a, vs, vs4);
    ssq = res.sumSquares();
    ssqo = ssq;
  }
}

// The cut of the plane (vs, vs4) through the ellipsoid from r1 to r2 (the
// long way round when farSide), as points every 1 mm of the chord r1-r2 and
// the sum of their distances, in scaled coordinates (factor: the scale).
void sampleSurfacePath(const Vec3& r1, const Vec3& r2, const Vec3& m, const Vec3& a, const Vec3& vs,
                       double vs4, bool farSide, double factor, WrapLineResult& out) {
  const double chord = (r1 - r2).norm() / factor;
  out.surfacePoints.clear();
  if (chord < kSurfaceStep) {
    // Too short to sample: the chord is the surface path.
    out.surfacePoints.push_back(r1);
    out.surfacePoints.push_back(r2);
    out.length = chord * factor;
    return;
  }
  // OpenSim gives up when the count of pieces is not positive, which happens
  // only for a NaN chord (degenerate tangent points): no surface points, so
  // the path takes it as no wrap.
  const double steps = chord / kSurfaceStep;
  if (!(steps >= 1.0)) {
    out.length = chord;
    return;
  }
  const int numSegments = std::min(static_cast<int>(steps), kMaxSurfaceSegments);

  // Rays from a0, where the plane crosses the coordinate axis it is most
  // normal to, turned from r1 towards r2 in the plane.
  int imax = 0;
  for (int i = 1; i < 3; ++i)
    if (std::fabs(vs[i]) > std::fabs(vs[imax])) imax = i;
  Vec3 u(0);
  u[imax] = 1.0;
  const double mu = (-(~vs * m) - vs4) / (~vs * u);
  const Vec3 a0 = m + mu * u;
  Vec3 ar1 = r1 - a0, ar2 = r2 - a0;
  wrap::normalizeOrZero(ar1, ar1);
  wrap::normalizeOrZero(ar2, ar2);
  const double phi0 = wrap::acosClamped(~ar1 * ar2);
  const double dphi =
      farSide ? -(2 * SimTK_PI - phi0) / static_cast<double>(numSegments) : phi0 / numSegments;
  Vec3 vsz = ar1 % ar2;
  wrap::normalizeOrZero(vsz, vsz);
  const Vec3 vsy = vsz % ar1;

  out.surfacePoints.push_back(r1);
  for (int i = 0; i < numSegments - 1; ++i) {
    const double phi = (i + 1) * dphi;
    const double c = std::cos(phi), s = std::sin(phi);
    Vec3 ray;
    for (int j = 0; j < 3; ++j) ray[j] = ar1[j] * c + vsy[j] * s;
    // Where the ray from a0 leaves the ellipsoid.
    Vec3 f1, f2;
    for (int j = 0; j < 3; ++j) {
      f1[j] = ray[j] / a[j];
      f2[j] = (a0[j] - m[j]) / a[j];
    }
    const double qa = ~f1 * f1;
    const double qb = 2.0 * (~f1 * f2);
    const double qc = (~f2 * f2) - 1.0;
    const double along = (-qb + std::sqrt(square(qb) - 4.0 * qa * qc)) / (2.0 * qa);
    out.surfacePoints.push_back(a0 + along * ray);
  }
  out.surfacePoints.push_back(r2);
  out.length = 0.0;
  for (int i = 0; i < numSegments; ++i)
    out.length += (out.surfacePoints[i + 1] - out.surfacePoints[i]).norm();
}

}  // namespace

WrapStatus wrapLineOverEllipsoid(const Vec3& radii, const WrapQuadrant& quadrant, WrapMethod method,
                                 const Vec3& p1In, const Vec3& p2In, WrapLineResult& out) {
  // Nothing carries over from the previous wrap: OpenSim's starting r1, r2
  // are NaN (see the cylinder) and c1, sv are always recomputed (its c1
  // survives only if a closest-point iteration fails, see below).
  out.r1 = out.r2 = Vec3(SimTK::NaN);
  out.length = 0.0;
  out.surfacePoints.clear();
  out.pointsSet = false;

  // Work in coordinates scaled to the ellipsoid's size (the algorithm is
  // tuned for values near 1).
  const double factor = 3.0 / radii.sum();
  const Vec3 m(0);
  Vec3 p1, p2, a;
  for (int i = 0; i < 3; ++i) {
    p1[i] = p1In[i] * factor;
    p2[i] = p2In[i] * factor;
    a[i] = radii[i] * factor;
  }
  double p1e = -1.0, p2e = -1.0;
  for (int i = 0; i < 3; ++i) {
    p1e += square((p1[i] - m[i]) / a[i]);
    p2e += square((p2[i] - m[i]) / a[i]);
  }
  if (p1e < -0.0001 || p2e < -0.0001) return WrapStatus::InsideRadius;

  const Vec3 p21 = p1 - p2;
  Vec3 p1m = p1 - m, p2m = p2 - m;
  wrap::normalizeOrZero(p1m, p1m);
  wrap::normalizeOrZero(p2m, p2m);
  // Ends in the same direction from the centre: no wrap.
  if (std::fabs((~p1m * p2m) - 1.0) < 0.0001) return WrapStatus::NoWrap;

  // Where the line p2 + l (p1 - p2) crosses the surface; both crossings
  // must lie strictly between the ends.
  Vec3 f1, f2;
  for (int i = 0; i < 3; ++i) {
    f1[i] = p21[i] / a[i];
    f2[i] = (p2[i] - m[i]) / a[i];
  }
  const double qa = ~f1 * f1;
  const double qb = 2.0 * (~f1 * f2);
  const double qc = (~f2 * f2) - 1.0;
  const double disc = square(qb) - 4.0 * qa * qc;
  if (disc < 0.0) return WrapStatus::NoWrap;
  const double l1 = (-qb + std::sqrt(disc)) / (2.0 * qa);
  const double l2 = (-qb - std::sqrt(disc)) / (2.0 * qa);
  if (!(0.0 < l1 && l1 < 1.0) || !(0.0 < l2 && l2 < 1.0)) return WrapStatus::NoWrap;
  Vec3 r1 = p2 + l1 * p21;
  Vec3 r2 = p2 + l2 * p21;

  // ---- The wrapping plane: find c1 ----
  const Vec3 r12 = r2 - r1;
  Vec3 mu;
  wrap::normalizeOrZero(p21, mu);
  // Frans: for each axis, where the line crosses the plane where that
  // coordinate is 0 (sv), and its closest surface point in that plane (c1).
  double t[3];
  Vec3 sv3[3], c13[3];
  for (int i = 0; i < 3; ++i) {
    mu[i] = std::fabs(mu[i]);
    t[i] = (m[i] - r1[i]) / r12[i];
    for (int j = 0; j < 3; ++j) sv3[i][j] = r1[j] + t[i] * r12[j];
    c13[i] = Vec3(SimTK::NaN);
    findClosestPointOnEllipsoid(radii, a[0], a[1], a[2], sv3[i][0], sv3[i][1], sv3[i][2], c13[i],
                                i);
  }
  int best = 0;  // the axis most parallel to the line
  for (int i = 1; i < 3; ++i)
    if (mu[i] > mu[best]) best = i;

  // OpenSim's c1 starts as its previous wrap's c1 and is kept where a
  // closest-point iteration below fails to converge; we start from NaN.
  Vec3 c1(SimTK::NaN), sv(SimTK::NaN);
  // -infinity means "no fan used"; OpenSim's later equality test against
  // -infinity is never true (the difference is NaN), which we keep.
  double fanWeight = -SimTK::Infinity;
  if (method == WrapMethod::Hybrid || method == WrapMethod::Axial) {
    if (method == WrapMethod::Hybrid && mu[best] > kMuBlendMin) {
      // A Frans sv near or beyond the chord's ends lies outside the
      // ellipsoid and can point c1 the wrong way: fade Frans out there.
      double s = 1.0;
      if (t[best] < 0.0 || t[best] > 1.0)
        s = 0.0;
      else if (t[best] < kSvBoundaryBlend)
        s = t[best] / kSvBoundaryBlend;
      else if (t[best] > (1.0 - kSvBoundaryBlend))
        s = (1.0 - t[best]) / kSvBoundaryBlend;
      if (s < 1.0) mu[best] = kMuBlendMin + s * (mu[best] - kMuBlendMin);
    }
    if (method == WrapMethod::Axial || mu[best] > kMuBlendMin) {
      c1 = c13[best];
      sv = sv3[best];
    }
    if (method == WrapMethod::Hybrid && mu[best] < kMuBlendMax) {
      // The fan: average direction from points of the chord to their
      // closest surface points. OpenSim reuses its Frans buffers here; a
      // failed closest-point iteration keeps the previous sample's point.
      Vec3 mid;
      for (int i = 0; i < 3; ++i) mid[i] = r1[i] + 0.5 * r12[i];
      Vec3 bladeSum(0, 0, 0);
      Vec3& sample = sv3[0];
      Vec3& onSurface = c13[0];
      for (int i = 1; i < kNumFanSamples - 1; ++i) {
        const double tt = static_cast<double>(i) / kNumFanSamples;
        for (int j = 0; j < 3; ++j) sample[j] = r1[j] + tt * r12[j];
        findClosestPointOnEllipsoid(radii, a[0], a[1], a[2], sample[0], sample[1], sample[2],
                                    onSurface);
        Vec3 blade;
        for (int k = 0; k < 3; ++k) blade[k] = onSurface[k] - sample[k];
        wrap::normalizeOrZero(blade, blade);
        for (int j = 0; j < 3; ++j) bladeSum[j] += blade[j];
      }
      wrap::normalizeOrZero(bladeSum, bladeSum);
      Vec3 fanPoint;
      for (int i = 0; i < 3; ++i) fanPoint[i] = mid[i] + bladeSum[i];
      if (mu[best] <= kMuBlendMin) {
        findClosestPointOnEllipsoid(radii, a[0], a[1], a[2], fanPoint[0], fanPoint[1], fanPoint[2],
                                    c1);
        sv = mid;
        fanWeight = 1.0;
      } else {
        const double tt = (mu[best] - kMuBlendMin) / (kMuBlendMax - kMuBlendMin);
        const double oneMinusT = 1.0 - tt;
        Vec3& fanC1 = c13[1];
        findClosestPointOnEllipsoid(radii, a[0], a[1], a[2], fanPoint[0], fanPoint[1], fanPoint[2],
                                    fanC1);
        Vec3 blended;
        for (int i = 0; i < 3; ++i) {
          blended[i] = tt * c1[i] + oneMinusT * fanC1[i];
          sv[i] = tt * sv[i] + oneMinusT * mid[i];
        }
        findClosestPointOnEllipsoid(radii, a[0], a[1], a[2], blended[0], blended[1], blended[2],
                                    c1);
        fanWeight = oneMinusT;
      }
    }
  } else {  // midpoint
    for (int i = 0; i < 3; ++i) sv[i] = r1[i] + 0.5 * (r2[i] - r1[i]);
    findClosestPointOnEllipsoid(radii, a[0], a[1], a[2], sv[0], sv[1], sv[2], c1);
  }

  // Start the tangent points at c1, so they stay on c1's side (axial: only
  // when Frans's sv is inside the chord).
  const bool startAtC1 = method != WrapMethod::Axial || (t[best] > 0.0 && t[best] < 1.0);
  if (startAtC1) r1 = r2 = c1;

  // Limited to one side: mirror c1 onto it, then pull it back towards the
  // dividing plane by the fan's weight.
  if (quadrant.sign != 0) {
    const int ax = quadrant.axis;
    if (wrap::getSign(c1[ax] - m[ax]) != quadrant.sign) {
      const Vec3 original = c1;
      c1[ax] = -c1[ax];
      r1 = r2 = c1;
      if (wrap::isEqualWithinRoundoff(fanWeight, -SimTK::Infinity))
        fanWeight = 1.0 - (mu[best] - kMuBlendMin) / (kMuBlendMax - kMuBlendMin);
      if (fanWeight > 1.0) fanWeight = 1.0;
      if (fanWeight > 0.0) {
        const double bisection = (original[ax] + c1[ax]) / 2.0;
        c1[ax] = c1[ax] + fanWeight * (bisection - c1[ax]);
        const Vec3 target = c1;
        findClosestPointOnEllipsoid(radii, a[0], a[1], a[2], target[0], target[1], target[2], c1);
      }
    }
  }

  // The plane through p1, p2 and c1.
  const Vec3 p1c1 = p1 - c1;
  Vec3 vs = p21 % p1c1;
  wrap::normalizeOrZero(vs, vs);
  const double vs4 = -(~vs * c1);
  findTangentPoint(p1e, r1, p1, m, a, vs, vs4);
  findTangentPoint(p2e, r2, p2, m, a, vs, vs4);

  bool farSide = false;
  for (;;) {
    sampleSurfacePath(r1, r2, m, a, vs, vs4, farSide, factor, out);
    if (quadrant.sign == 0 || out.surfacePoints.size() <= 2 || farSide) break;
    // Limited to one side: if the path leaves a tangent point back towards
    // its end point, it went the wrong way round; take the far side.
    const Vec3& w1 = out.surfacePoints[1];
    const Vec3& w2 = out.surfacePoints[out.surfacePoints.size() - 2];
    Vec3 r1p1 = p1 - r1, r1w1 = w1 - r1, r2p2 = p2 - r2, r2w2 = w2 - r2;
    wrap::normalizeOrZero(r1p1, r1p1);
    wrap::normalizeOrZero(r1w1, r1w1);
    wrap::normalizeOrZero(r2p2, r2p2);
    wrap::normalizeOrZero(r2w2, r2w2);
    if (!((~r1p1 * r1w1) > 0.0 || (~r2p2 * r2w2) > 0.0)) break;
    farSide = true;
  }

  // Back to unscaled coordinates.
  out.length /= factor;
  for (Vec3& p : out.surfacePoints) p *= (1.0 / factor);
  for (int i = 0; i < 3; ++i) {
    out.r1[i] = r1[i] / factor;
    out.r2[i] = r2[i] / factor;
  }
  out.pointsSet = true;
  return WrapStatus::MandatoryWrap;
}

}  // namespace kinesim
