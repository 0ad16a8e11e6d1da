// A segment over a WrapCylinder: the cylinder's axis is the object frame's z
// axis, centred at the origin, of the given radius and length. The surface
// path is a helix from r1 to r2, of length sqrt((R theta)^2 + dz^2).
//
// OpenSim's algorithm (WrapCylinder.cpp): tangent points of the projections
// onto a cross-section, slid along the axis to the plane through the two end
// points and the "apex" of the cylinder between them; then, for paths with
// more than one PathWrap only, up to 100 passes that slide them further
// until the straight parts meet the helix within 0.1 degree.
#pragma once

#include "core/muscles/wrap_object.h"

namespace kinesim {

// p1, p2 in the cylinder's frame. singleWrap: the path has exactly one
// PathWrap (OpenSim then skips the tangency passes).
WrapStatus wrapLineOverCylinder(double radius, double length, const WrapQuadrant& quadrant,
                                bool singleWrap, const SimTK::Vec3& p1, const SimTK::Vec3& p2,
                                WrapLineResult& out);

}  // namespace kinesim
