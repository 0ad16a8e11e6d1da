// A segment over a WrapSphere centred at the object frame's origin. The
// surface path is a great-circle arc from r1 to r2, of length R times the
// angle between them.
//
// OpenSim's algorithm (WrapSphere.cpp): only a segment that passes through
// the sphere wraps; the tangent points are those of the lines from each end
// in the plane through both ends and the centre. Two OpenSim quirks are
// kept because they change lengths: a far-side wrap (quadrant-limited) gets
// the arc length -R (2 pi - angle), a negative number, and a segment passing
// within 1e-5 (relative) of the centre gives NaN and is never chosen.
#pragma once

#include "core/muscles/wrap_object.h"

namespace kinesim {

// p1, p2 in the sphere's frame.
WrapStatus wrapLineOverSphere(double radius, const WrapQuadrant& quadrant, const SimTK::Vec3& p1,
                              const SimTK::Vec3& p2, WrapLineResult& out);

}  // namespace kinesim
