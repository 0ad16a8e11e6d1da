#include "core/muscles/wrap_object.h"

#include "core/error.h"
#include "core/muscles/wrap_cylinder.h"
#include "core/muscles/wrap_ellipsoid.h"
#include "core/muscles/wrap_sphere.h"

namespace kinesim {

WrapQuadrant parseWrapQuadrant(const std::string& q) {
  if (q.empty() || q == "all" || q == "ALL" || q == "All" || q == "Unassigned") return {0, 0};
  // "x", "+x", "X", "+X", "-x", "-X" and the same for y and z.
  const bool signed_ = q[0] == '-' || q[0] == '+';
  if (q.size() == (signed_ ? 2u : 1u)) {
    const char c = q.back();
    const int axis = (c == 'x' || c == 'X')   ? 0
                     : (c == 'y' || c == 'Y') ? 1
                     : (c == 'z' || c == 'Z') ? 2
                                              : -1;
    if (axis >= 0) return {axis, q[0] == '-' ? -1 : 1};
  }
  throw Error("The wrap quadrant '" + q +
              "' is not one of all, x, +x, -x, y, +y, -y, z, +z, -z (capitals allowed).");
}

WrapMethod parseWrapMethod(const std::string& m) {
  if (m.empty() || m == "hybrid" || m == "Hybrid" || m == "HYBRID" || m == "Unassigned")
    return WrapMethod::Hybrid;
  if (m == "midpoint" || m == "Midpoint" || m == "MIDPOINT") return WrapMethod::Midpoint;
  if (m == "axial" || m == "Axial" || m == "AXIAL") return WrapMethod::Axial;
  throw Error("The wrapping method '" + m + "' is not one of hybrid, midpoint or axial.");
}

WrapStatus wrapSegment(const WrapObjectDescription& object, const WrapSettings& settings,
                       const SimTK::Vec3& p1, const SimTK::Vec3& p2, WrapLineResult& out) {
  // The object's pose in its body; the surfaces work in the object's frame.
  const SimTK::Transform X_BW = object.getTransformInBody();
  const SimTK::Vec3 q1 = X_BW.shiftBaseStationToFrame(p1);
  const SimTK::Vec3 q2 = X_BW.shiftBaseStationToFrame(p2);
  const WrapQuadrant quadrant = parseWrapQuadrant(object.quadrant);
  out.pointsSet = false;
  switch (object.type) {
    case WrapType::Cylinder:
      out.status = wrapLineOverCylinder(object.radius, object.length, quadrant, settings.singleWrap,
                                        q1, q2, out);
      break;
    case WrapType::Sphere:
      out.status = wrapLineOverSphere(object.radius, quadrant, q1, q2, out);
      break;
    case WrapType::Ellipsoid:
      out.status = wrapLineOverEllipsoid(object.dimensions, quadrant, settings.method, q1, q2, out);
      break;
    case WrapType::Torus:
      throw Error("The wrap object '" + object.name +
                  "' is a WrapTorus, which Kinesim does not compute yet; paths that use it "
                  "cannot be computed.");
  }
  // As OpenSim: results come back to the body frame only when the surface
  // set them and reported something other than "no wrap".
  if (out.pointsSet && out.status != WrapStatus::NoWrap) {
    out.r1 = X_BW.shiftFrameStationToBase(out.r1);
    out.r2 = X_BW.shiftFrameStationToBase(out.r2);
    for (SimTK::Vec3& p : out.surfacePoints) p = X_BW.shiftFrameStationToBase(p);
  }
  return out.status;
}

}  // namespace kinesim
