// A segment over a WrapSphere centred at the object frame's origin. The
// surface path is a great-circle arc from r1 to r2, of length R times the
// angle between them.
//
// OpenSim's algorithm (WrapSphere.cpp): only a segment that passes through
// the sphere wraps; the tangent points are those of the lines from each end
// in the plane through both ends and the centre. OpenSim quirks kept because
// they change results: a far-side wrap (quadrant-limited) gets the arc
// length -R (2 pi - angle), a negative number; a segment passing within 1e-5
// (relative) of the centre gets NaN tangent points and is never chosen; and
// with a quadrant and both ends on its side, the "passes through" test
// compares the distance from p1 to the line's point nearest the centre, in
// metres, with 1.
#pragma once

#include "core/muscles/wrap_object.h"

namespace kinesim {

// p1, p2 in the sphere's frame.
WrapStatus wrapLineOverSphere(double radius, const WrapQuadrant& quadrant, const SimTK::Vec3& p1,
                              const SimTK::Vec3& p2, WrapLineResult& out);

}  // namespace kinesim
