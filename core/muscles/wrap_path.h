// OpenSim's GeometryPath::applyWrapObjects: inserting wrap tangent points
// into a path's active points.
//
// The PathWraps are applied in list order. Each first removes its previous
// tangent points; if its object is active, it tries every segment between
// the first and last active points of its range (PathWrap range, 1-based,
// values below 1 meaning the path's ends), skipping segments between two
// tangent points of one object. The first segment that must wrap (it passes
// through the object) is taken; otherwise, of the segments that can wrap,
// the one whose length grows least. Its tangent points are inserted with the
// surface length. With two or more PathWraps the whole pass repeats, up to
// 8 times, until the path length changes by less than 0.5 mm; after the
// first pass, if the first PathWrap did not wrap and the second had an end
// point inside its object, the first two swap order.
//
// OpenSim starts each surface from its previous result scaled by a factor
// that copying a WrapResult always resets to NaN, so its "previous wrap"
// never changes a result (the ellipsoid's c1 survives only when a
// closest-point iteration fails, which we do not reproduce): no state is
// kept between calls.
//
// Where OpenSim's tangent points are not exact (the ellipsoid's in general;
// the cylinder's when the path is not perpendicular to the axis, and for a
// path with a single PathWrap OpenSim skips the cylinder's tangency passes),
// its force-based moment arm differs slightly from -dL/dq; we keep OpenSim's
// numbers.
#pragma once

#include "core/muscles/geometry_path.h"

namespace kinesim {

// ws.points holds the path's active points and ws.active their flags (one
// per path point). Inserts the tangent points and fills ws.wraps.
void applyWrapObjects(const Model& model, const SimTK::State& s,
                      const GeometryPathDescription& path, PathWorkspace& ws);

}  // namespace kinesim
