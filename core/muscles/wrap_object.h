// Wrapping one straight path segment over one wrap object, as OpenSim's
// WrapObject::wrapPathSegment does: the segment's end points are taken into
// the object's frame, the surface (cylinder, sphere, ellipsoid) finds the
// two tangent points and the path over the surface between them, and the
// results come back in the frame of the body that carries the object.
//
// The surfaces are ports of OpenSim's algorithms (opensim-core
// OpenSim/Simulation/Wrap/WrapCylinder.cpp, WrapSphere.cpp,
// WrapEllipsoid.cpp), including their approximations, so that lengths and
// moment arms match OpenSim's.
#pragma once

#include <string>
#include <vector>

#include <SimTKcommon.h>

#include "core/model/model_description.h"

namespace kinesim {

// OpenSim's WrapObject::WrapAction, in its order (the values matter: the
// path keeps the last status of each wrap for its swap rule).
enum class WrapStatus {
  NoWrap = 0,        // the segment misses the object (or is not allowed to wrap)
  InsideRadius = 1,  // an end point is inside the object
  Wrapped = 2,       // the segment wraps, but another segment may wrap better
  MandatoryWrap = 3  // the segment passes through the object: it must wrap
};

// The side of the object on which wrapping is allowed: none (sign 0), or
// where coordinate `axis` of the object frame has sign `sign`.
struct WrapQuadrant {
  int axis = 0;
  int sign = 0;
};
// From the quadrant property: "all" (and "Unassigned", ""), "x"/"+x"/"X"/"+X",
// "-x"/"-X" and the same for y and z. Throws kinesim::Error otherwise.
WrapQuadrant parseWrapQuadrant(const std::string& quadrant);

// PathWrap's method, used by the ellipsoid only.
enum class WrapMethod { Hybrid, Midpoint, Axial };
// "hybrid", "midpoint", "axial" (also capitalized or upper case); "" and
// "Unassigned" mean hybrid. Throws kinesim::Error otherwise.
WrapMethod parseWrapMethod(const std::string& method);

struct WrapSettings {
  WrapMethod method = WrapMethod::Hybrid;
  // The path has exactly one PathWrap. OpenSim (since PR #3125) then skips
  // the cylinder's tangency passes. (When a script also turns the model's
  // visualization off, OpenSim keeps only two surface points; the numbers
  // are the same, so that case needs no setting here.)
  bool singleWrap = false;
};

// One segment over one object. Points are in the object's frame inside the
// surface functions and in the carrying body's frame after wrapSegment.
struct WrapLineResult {
  WrapStatus status = WrapStatus::NoWrap;
  SimTK::Vec3 r1{SimTK::NaN};  // tangent point nearer the segment's first point
  SimTK::Vec3 r2{SimTK::NaN};  // tangent point nearer its second point
  double length = 0;           // along the surface from r1 to r2
  // The surface path from r1 towards r2 as OpenSim samples it for drawing
  // (for the sphere a correctly turned arc: OpenSim's own sphere points are
  // mis-scaled, see wrap_sphere.cpp). Reused between calls: its capacity is
  // kept.
  std::vector<SimTK::Vec3> surfacePoints;
  // OpenSim's aFlag: true when r1, r2 and the surface points were set.
  bool pointsSet = false;
};

// Wraps the segment p1-p2 (both in the frame of the body carrying `object`)
// over it. Fills `out` (r1, r2, surface points in the body frame when the
// status is Wrapped or MandatoryWrap) and returns the status. Throws
// kinesim::Error for a WrapTorus (not computed yet) and for a bad quadrant.
WrapStatus wrapSegment(const WrapObjectDescription& object, const WrapSettings& settings,
                       const SimTK::Vec3& p1, const SimTK::Vec3& p2, WrapLineResult& out);

}  // namespace kinesim
