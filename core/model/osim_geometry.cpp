// Display geometry of bodies and frames (4.x attached_geometry, pre-4.0
// VisibleObject), and where their mesh files are.
#include "core/geometry/mesh.h"
#include "core/model/osim_reader_context.h"

namespace kinesim::osim {

namespace {

SimTK::Vec3 toVec3(const std::array<double, 3>& a) { return SimTK::Vec3(a[0], a[1], a[2]); }

void locateMesh(Context& c, const Element* e, GeometryDescription& g) {
  if (g.shape != GeometryShape::Mesh || !c.options.findMeshes) return;
  g.resolvedPath = findMeshFile(g.meshFile, c.model.sourcePath, c.options.meshSearchPaths);
  if (g.resolvedPath.empty())
    c.warn(e, "mesh file '" + g.meshFile +
                  "' was not found next to the model, in its Geometry folder or in the geometry "
                  "search paths; it is not drawn.");
}

// One element of a 4.x attached_geometry list, owned by the frame at
// `ownerPath`.
void readAttachedGeometry(Context& c, const Element* e, const std::string& ownerPath,
                          std::vector<GeometryDescription>& out) {
  const std::string type = e->Name();
  GeometryDescription g;
  g.name = xml::getName(e);
  if (type == "Mesh") {
    g.shape = GeometryShape::Mesh;
    g.meshFile = xml::readString(e, "mesh_file");
    if (g.meshFile.empty()) return;
  } else if (type == "Brick") {
    g.shape = GeometryShape::Brick;
    g.dimensions = toVec3(xml::readVec3(c.d, e, "half_lengths", {0.1, 0.1, 0.1}));
  } else if (type == "Sphere") {
    g.shape = GeometryShape::Sphere;
    const double r = xml::readDouble(c.d, e, "radius", 0.1);
    g.dimensions = SimTK::Vec3(r, r, r);
  } else if (type == "Cylinder") {
    g.shape = GeometryShape::Cylinder;
    g.dimensions = SimTK::Vec3(xml::readDouble(c.d, e, "radius", 0.5),
                               xml::readDouble(c.d, e, "half_height", 0.5), 0);
  } else if (type == "Ellipsoid") {
    g.shape = GeometryShape::Ellipsoid;
    g.dimensions = toVec3(xml::readVec3(c.d, e, "radii", {0.5, 0.5, 0.5}));
  } else {
    return;  // other shapes (arrows, frame axes, contact meshes) are decoration
  }
  const std::string path = ownerPath + "/" + g.name;
  if (xml::findChild(e, "socket_frame"))
    g.frame = c.resolveSocket(e, path, "socket_frame");
  else
    g.frame = c.resolveFrame(ownerPath, e);
  g.scaleFactors = toVec3(xml::readVec3(c.d, e, "scale_factors", {1, 1, 1}));
  if (const Element* ap = xml::findChild(e, "Appearance")) {
    g.color = toVec3(xml::readVec3(c.d, ap, "color", {1, 1, 1}));
    g.opacity = xml::readDouble(c.d, ap, "opacity", 1.0);
    if (!xml::readBool(c.d, ap, "visible", true)) g.opacity = 0;
  }
  locateMesh(c, e, g);
  out.push_back(g);
}

// Pre-4.0 VisibleObject: geometry_files, or a GeometrySet of DisplayGeometry.
void readVisibleObject(Context& c, const Element* body, int bodyIndex,
                       std::vector<GeometryDescription>& out) {
  const Element* vo = xml::findChild(body, "VisibleObject");
  if (!vo) return;
  const SimTK::Vec3 scale = toVec3(xml::readVec3(c.d, vo, "scale_factors", {1, 1, 1}));
  auto add = [&](const Element* e, const std::string& file, SimTK::Vec3 extraScale) {
    GeometryDescription g;
    g.name = file;
    g.meshFile = file;
    g.frame.body = bodyIndex;
    g.frame.path = c.model.bodies[bodyIndex].getPath();
    g.scaleFactors =
        SimTK::Vec3(scale[0] * extraScale[0], scale[1] * extraScale[1], scale[2] * extraScale[2]);
    locateMesh(c, e, g);
    out.push_back(g);
  };
  for (const std::string& f : xml::splitWords(xml::readString(vo, "geometry_files")))
    add(xml::findChild(vo, "geometry_files"), f, SimTK::Vec3(1, 1, 1));
  for (const Element* dg : xml::getChildren(findSetObjects(vo, "GeometrySet"))) {
    const std::string file = xml::readString(dg, "geometry_file");
    if (file.empty()) continue;
    const size_t before = out.size();
    add(dg, file, toVec3(xml::readVec3(c.d, dg, "scale_factors", {1, 1, 1})));
    if (out.size() > before) {
      GeometryDescription& g = out.back();
      g.color = toVec3(xml::readVec3(c.d, dg, "color", {1, 1, 1}));
      g.opacity = xml::readDouble(c.d, dg, "opacity", 1.0);
      // transform: three body-fixed XYZ angles then a translation.
      const std::vector<double> t = xml::readVector(c.d, dg, "transform", {0, 0, 0, 0, 0, 0});
      if (t.size() == 6) {
        SimTK::Rotation R;
        R.setRotationToBodyFixedXYZ(SimTK::Vec3(t[0], t[1], t[2]));
        g.frame.X_BF = SimTK::Transform(R, SimTK::Vec3(t[3], t[4], t[5]));
      }
    }
  }
}

}  // namespace

void readGeometry(Context& c, const Element* m) {
  if (const Element* g = xml::findChild(m, "Ground"))
    for (const Element* e : xml::getChildren(xml::findChild(g, "attached_geometry")))
      readAttachedGeometry(c, e, "/ground", c.model.bodies[0].geometry);
  for (const Element* b : xml::getChildren(findSetObjects(m, "BodySet"))) {
    const int body = c.model.findBody(xml::getName(b));
    if (body < 0) continue;
    std::vector<GeometryDescription>& out = c.model.bodies[body].geometry;
    for (const Element* e : xml::getChildren(xml::findChild(b, "attached_geometry")))
      readAttachedGeometry(c, e, c.model.bodies[body].getPath(), out);
    readVisibleObject(c, b, body, out);
  }
  // Geometry on offset frames (in joints) is drawn with the frame's body.
  for (const Element* j : xml::getChildren(findSetObjects(m, "JointSet"))) {
    const std::string jointPath = "/jointset/" + xml::getName(j);
    for (const Element* f : xml::getChildren(xml::findChild(j, "frames"))) {
      const std::string framePath = jointPath + "/" + xml::getName(f);
      std::vector<GeometryDescription> found;
      for (const Element* e : xml::getChildren(xml::findChild(f, "attached_geometry")))
        readAttachedGeometry(c, e, framePath, found);
      for (GeometryDescription& g : found) c.model.bodies[g.frame.body].geometry.push_back(g);
    }
  }
}

}  // namespace kinesim::osim
