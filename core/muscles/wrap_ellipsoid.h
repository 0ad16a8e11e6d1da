// A segment over a WrapEllipsoid centred at the object frame's origin with
// semi-axes `radii` along its x, y, z axes.
//
// OpenSim's algorithm (WrapEllipsoid.cpp), in coordinates scaled by
// 3 / (sum of the radii): only a segment whose line crosses the ellipsoid
// between its ends wraps (always as a mandatory wrap). A point c1 on the
// surface fixes the wrapping plane through the two ends: by the "Frans"
// closed form (the crossing of the line with the plane where the coordinate
// most parallel to it is 0, projected onto the surface) for method axial, by
// the projection of the chord's midpoint for method midpoint, and for hybrid
// by blending that with a "fan" (the average direction from 298 points of
// the chord to their closest surface points) as the line turns away from a
// coordinate axis. Tangent points are then found in that plane by a damped
// Gauss-Newton search, and the surface path is the plane's cut through the
// ellipsoid, sampled every 1 mm (at most 499 pieces); its length is the sum
// of those chords.
#pragma once

#include "core/muscles/wrap_object.h"

namespace kinesim {

// p1, p2 in the ellipsoid's frame.
WrapStatus wrapLineOverEllipsoid(const SimTK::Vec3& radii, const WrapQuadrant& quadrant,
                                 WrapMethod method, const SimTK::Vec3& p1, const SimTK::Vec3& p2,
                                 WrapLineResult& out);

// The point of the ellipsoid (x/a)^2 + (y/b)^2 + (z/c)^2 = 1 closest to
// (u, v, w) by Eberly's Newton iteration (Graphics Gems IV), as OpenSim
// computes it: points within round-off of a coordinate plane are solved in
// that plane's ellipse (specialAxis picks the plane; -1 lets the function
// choose, preferring the narrowest cross-section of `dimensions`). Returns
// the distance, or -1 without touching `closest` if the iteration fails.
double findClosestPointOnEllipsoid(const SimTK::Vec3& dimensions, double a, double b, double c,
                                   double u, double v, double w, SimTK::Vec3& closest,
                                   int specialAxis = -1);

}  // namespace kinesim
