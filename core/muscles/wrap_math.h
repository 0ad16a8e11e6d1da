// Small geometric helpers the wrap surfaces share: closest points on lines,
// line-line and segment-plane intersections, and the sign and round-off
// conventions of OpenSim's wrapping code (OpenSim/Simulation/Wrap/WrapMath and
// Common/SimmMacros). The surfaces must use these exact conventions to
// reproduce OpenSim's tangent points, including in degenerate cases.
#pragma once

#include <SimTKcommon.h>

namespace kinesim::wrap {

// OpenSim's round-off threshold for "equal" (SimmMacros ROUNDOFF_ERROR).
constexpr double kRoundoffError = 0.0000000000002;

// +1 for zero and positive numbers, -1 otherwise (also for NaN).
inline int getSign(double x) { return x >= 0.0 ? 1 : -1; }

// |a - b| <= kRoundoffError. False when both are the same infinity (the
// difference is NaN); OpenSim's ellipsoid relies on that.
inline bool isEqualWithinRoundoff(double a, double b) { return std::fabs(a - b) <= kRoundoffError; }

// Writes v / |v| into out (zero if |v| < Eps) and returns |v|. out may be v.
inline double normalizeOrZero(const SimTK::Vec3& v, SimTK::Vec3& out) {
  const double mag = v.norm();
  if (mag >= SimTK::Eps)
    out = v.scalarMultiply(1.0 / mag);
  else
    out = SimTK::Vec3(0);
  return mag;
}

inline double calcDistanceSquared(const SimTK::Vec3& a, const SimTK::Vec3& b) {
  return (a - b).normSqr();
}

// Squared distance from a point to the line through linePoint along
// direction (direction need not be unit length).
double calcDistanceSquaredPointToLine(const SimTK::Vec3& point, const SimTK::Vec3& linePoint,
                                      const SimTK::Vec3& direction);

// The point of the line (linePoint, direction) closest to point, and its
// parameter t along the line (closest = linePoint + t * direction).
void findClosestPointOnLine(const SimTK::Vec3& point, const SimTK::Vec3& linePoint,
                            const SimTK::Vec3& direction, SimTK::Vec3& closest, double& t);

// Closest points of the lines p1-p2 and p3-p4: near1 = p1 + s (p2 - p1) and
// near2 = p3 + t (p4 - p3). Returns false for parallel lines, leaving near1
// and near2 untouched and s = t = NaN.
bool intersectLines(const SimTK::Vec3& p1, const SimTK::Vec3& p2, const SimTK::Vec3& p3,
                    const SimTK::Vec3& p4, SimTK::Vec3& near1, double& s, SimTK::Vec3& near2,
                    double& t);

// Where segment a-b crosses the plane n.x + d = 0 (within 1e-5 of its ends).
// False if it does not or is parallel to it.
bool intersectSegmentPlane(const SimTK::Vec3& a, const SimTK::Vec3& b, const SimTK::Vec3& n,
                           double d, SimTK::Vec3& crossing);

// acos clamped to [-1, 1]: OpenSim takes acos of dot products of unit
// vectors that can round to just above 1 and would return NaN there; the
// clamp changes nothing else (a NaN argument stays NaN).
inline double acosClamped(double c) { return std::acos(c > 1.0 ? 1.0 : (c < -1.0 ? -1.0 : c)); }

}  // namespace kinesim::wrap
