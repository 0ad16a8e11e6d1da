#include "core/model/osim_reader.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "core/error.h"
#include "core/functions/function_xml.h"
#include "core/io/file_util.h"
#include "core/log.h"
#include "core/model/osim_reader_context.h"

namespace kinesim {
namespace osim {

std::string Context::resolvePath(const std::string& ownerPath, const std::string& path) {
  std::string full = (!path.empty() && path[0] == '/') ? path : ownerPath + "/" + path;
  std::vector<std::string> parts;
  size_t start = 0;
  while (start <= full.size()) {
    const size_t end = full.find('/', start);
    const std::string part =
        full.substr(start, end == std::string::npos ? std::string::npos : end - start);
    if (part == "..") {
      if (!parts.empty()) parts.pop_back();
    } else if (!part.empty() && part != ".") {
      parts.push_back(part);
    }
    if (end == std::string::npos) break;
    start = end + 1;
  }
  std::string out;
  for (const std::string& p : parts) out += "/" + p;
  return out.empty() ? "/" : out;
}

void Context::addBodyFrame(int body) {
  FrameDefinition def;
  def.resolved = true;
  def.ref.body = body;
  def.ref.path = model.bodies[body].getPath();
  frames_[model.bodies[body].getPath()] = def;
}

void Context::addOffsetFrame(const std::string& path, FrameDefinition def) {
  frames_[path] = std::move(def);
}

int Context::findBodyByNameOrPath(const std::string& nameOrPath) const {
  std::string name = nameOrPath;
  const size_t slash = name.find_last_of('/');
  if (slash != std::string::npos) name = name.substr(slash + 1);
  return model.findBody(name);
}

FrameRef Context::resolveFrame(const std::string& absolutePath, const Element* where) {
  auto it = frames_.find(absolutePath);
  if (it == frames_.end()) {
    // Files converted from older versions sometimes name a body by a path
    // that does not match its place (e.g. "../pelvis"); OpenSim finds it by
    // name, and so do we.
    const int body = findBodyByNameOrPath(absolutePath);
    if (body >= 0) {
      FrameRef r;
      r.body = body;
      r.path = absolutePath;
      return r;
    }
    xml::fail(d, where,
              "refers to the frame '" + absolutePath +
                  "', which is not a body or offset frame of this model. Check the name and path.");
  }
  FrameDefinition& def = it->second;
  if (def.resolved) return def.ref;
  if (def.resolving)
    xml::fail(d, def.element,
              "offset frames refer to each other in a cycle through '" + absolutePath + "'.");
  def.resolving = true;
  const FrameRef parent = resolveFrame(def.parentPath, def.element);
  def.ref.body = parent.body;
  def.ref.X_BF = parent.X_BF * def.X_PF;
  def.ref.path = absolutePath;
  def.resolving = false;
  def.resolved = true;
  return def.ref;
}

FrameRef Context::resolveSocket(const Element* owner, const std::string& ownerPath,
                                const char* socketName) {
  const Element* s = xml::findChild(owner, socketName);
  const std::string text = xml::getText(s);
  if (text.empty())
    xml::fail(d, owner,
              std::string("has no <") + socketName + ">; give the frame it is attached to.");
  FrameRef r = resolveFrame(resolvePath(ownerPath, text), s);
  r.path = text;
  return r;
}

int Context::findCoordinate(const std::string& nameOrPath, const Element* where) const {
  std::string name = nameOrPath;
  const size_t slash = name.find_last_of('/');
  if (slash != std::string::npos) name = name.substr(slash + 1);
  const int c = model.findCoordinate(name);
  if (c < 0)
    xml::fail(d, where,
              "refers to the coordinate '" + nameOrPath +
                  "', which is not in the model. Check its name.");
  return c;
}

void Context::addUnsupported(const Element* e, bool affectsDynamics, const std::string& why) {
  UnsupportedComponent u;
  u.typeName = e->Name();
  u.name = xml::getName(e);
  u.xmlLine = e->GetLineNum();
  u.affectsDynamics = affectsDynamics;
  model.unsupported.push_back(u);
  if (options.logWarnings) {
    std::string msg = xml::describe(d, e) + ": not supported by Kinesim; ignored";
    msg += affectsDynamics ? " (simulations will not include its effect)." : ".";
    if (!why.empty()) msg += " " + why;
    log::warn(msg);
  }
}

void Context::warn(const Element* e, const std::string& what) const {
  if (options.logWarnings) log::warn(xml::describe(d, e) + ": " + what);
}

double Context::roundLikeConversion(double v) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%g", v);
  return std::strtod(buf, nullptr);
}

const Element* findSetObjects(const Element* modelElement, const char* setName) {
  return xml::findChild(xml::findChild(modelElement, setName), "objects");
}

const Element* findOldJointElement(const Element* body) {
  const Element* j = xml::findChild(body, "Joint");
  return j ? j->FirstChildElement() : nullptr;
}

// Bodies and ground. 4.x has <Ground>; older files carry a body named
// "ground" inside the BodySet.
void readBodies(Context& c, const Element* m) {
  BodyDescription ground;
  ground.name = "ground";
  if (const Element* g = xml::findChild(m, "Ground")) ground.xmlLine = g->GetLineNum();
  c.model.bodies.push_back(ground);
  c.addBodyFrame(0);

  const Element* objects = findSetObjects(m, "BodySet");
  for (const Element* e : xml::getChildren(objects)) {
    const std::string type = e->Name();
    const std::string name = xml::getName(e);
    if (type != "Body") {
      xml::fail(c.d, e, "is not a Body; Kinesim reads only <Body> in the BodySet.");
    }
    if (name.empty()) xml::fail(c.d, e, "has no name attribute; every body needs a name.");
    if (name == "ground") {
      c.model.bodies[0].xmlLine = e->GetLineNum();
      continue;
    }
    if (c.model.findBody(name) >= 0)
      xml::fail(c.d, e, "duplicates the body name '" + name + "'; body names must be unique.");
    BodyDescription b;
    b.name = name;
    b.xmlLine = e->GetLineNum();
    // Absence is told from a NaN in the file, which must not be reported as
    // a missing mass.
    if (xml::getText(xml::findChild(e, "mass")).empty())
      xml::fail(c.d, e, "has no <mass>; give the body's mass in kg.");
    b.mass = xml::readDouble(c.d, e, "mass", SimTK::NaN);
    if (!(b.mass >= 0) || !std::isfinite(b.mass))
      xml::fail(c.d, xml::findChild(e, "mass"), "must be a finite number >= 0 (kg).");
    const auto com = xml::readVec3(c.d, e, "mass_center", {0, 0, 0});
    b.massCenter = SimTK::Vec3(com[0], com[1], com[2]);
    if (const Element* in = xml::findChild(e, "inertia"); in && !xml::getText(in).empty()) {
      const std::vector<double> v = xml::parseNumbers(c.d, in, xml::getText(in));
      if (v.size() != 6) xml::fail(c.d, in, "needs 6 numbers: Ixx Iyy Izz Ixy Ixz Iyz.");
      for (int i = 0; i < 6; ++i) b.inertia[i] = v[i];
    } else if (xml::findChild(e, "inertia_xx")) {
      // Pre-4.0 layout: separate elements; a missing diagonal becomes 1 and a
      // missing product 0, each rounded as OpenSim's conversion writes them.
      const char* names[6] = {"inertia_xx", "inertia_yy", "inertia_zz",
                              "inertia_xy", "inertia_xz", "inertia_yz"};
      for (int i = 0; i < 6; ++i)
        b.inertia[i] =
            Context::roundLikeConversion(xml::readDouble(c.d, e, names[i], i < 3 ? 1.0 : 0.0));
    }
    for (double v : b.inertia)
      if (!std::isfinite(v)) xml::fail(c.d, e, "has an inertia that is not a finite number.");
    c.model.bodies.push_back(b);
    c.addBodyFrame(static_cast<int>(c.model.bodies.size()) - 1);
  }
}

// Transform of an offset frame in its parent: translation and body-fixed XYZ
// orientation.
SimTK::Transform readOffsetTransform(Context& c, const Element* e, const char* translation,
                                     const char* orientation, bool round) {
  auto t = xml::readVec3(c.d, e, translation, {0, 0, 0});
  auto o = xml::readVec3(c.d, e, orientation, {0, 0, 0});
  if (round) {
    for (double& v : t) v = Context::roundLikeConversion(v);
    for (double& v : o) v = Context::roundLikeConversion(v);
  }
  for (int i = 0; i < 3; ++i)
    if (!std::isfinite(t[i]) || !std::isfinite(o[i]))
      xml::fail(c.d, e, "has a translation or orientation that is not a finite number.");
  SimTK::Rotation R;
  R.setRotationToBodyFixedXYZ(SimTK::Vec3(o[0], o[1], o[2]));
  return SimTK::Transform(R, SimTK::Vec3(t[0], t[1], t[2]));
}

// Registers a <PhysicalOffsetFrame> under `ownerPath`.
static void registerOffsetFrame(Context& c, const Element* f, const std::string& ownerPath) {
  const std::string name = xml::getName(f);
  if (name.empty()) xml::fail(c.d, f, "has no name attribute.");
  const std::string path = ownerPath + "/" + name;
  FrameDefinition def;
  def.element = f;
  const std::string parent = xml::readString(f, "socket_parent");
  if (parent.empty()) xml::fail(c.d, f, "has no <socket_parent>; give the frame it is fixed to.");
  // Socket paths are relative to the component that owns the socket.
  def.parentPath = Context::resolvePath(path, parent);
  def.X_PF = readOffsetTransform(c, f, "translation", "orientation", false);
  c.addOffsetFrame(path, def);
}

static void registerFramesIn(Context& c, const Element* list, const std::string& ownerPath) {
  for (const Element* f : xml::getChildren(list)) {
    const std::string type = f->Name();
    if (type == "PhysicalOffsetFrame") {
      registerOffsetFrame(c, f, ownerPath);
    } else if (type == "Marker" || type == "FrameGeometry") {
      // Handled elsewhere / display only.
    } else {
      c.addUnsupported(f, /*affectsDynamics=*/false);
    }
  }
}

// All offset frames the model declares: inside joints (<frames>), in the
// model's and bodies' <components>.
static void registerFrames(Context& c, const Element* m) {
  for (const Element* j : xml::getChildren(findSetObjects(m, "JointSet")))
    registerFramesIn(c, xml::findChild(j, "frames"), "/jointset/" + xml::getName(j));
  registerFramesIn(c, xml::findChild(m, "components"), "");
  for (const Element* b : xml::getChildren(findSetObjects(m, "BodySet")))
    if (const Element* comps = xml::findChild(b, "components"))
      registerFramesIn(c, comps, "/bodyset/" + xml::getName(b));
}

void readMarkers(Context& c, const Element* m) {
  for (const Element* e : xml::getChildren(findSetObjects(m, "MarkerSet"))) {
    if (std::string(e->Name()) != "Marker") {
      c.addUnsupported(e, false);
      continue;
    }
    MarkerDescription mk;
    mk.name = xml::getName(e);
    if (mk.name.empty()) xml::fail(c.d, e, "has no name attribute.");
    if (c.model.findMarker(mk.name) >= 0)
      xml::fail(c.d, e, "duplicates the marker name '" + mk.name + "'.");
    const std::string owner = "/markerset/" + mk.name;
    if (xml::findChild(e, "socket_parent_frame")) {
      mk.frame = c.resolveSocket(e, owner, "socket_parent_frame");
    } else {
      const std::string body = xml::readString(e, "body");
      if (body.empty()) xml::fail(c.d, e, "has no <socket_parent_frame>; give the body it is on.");
      mk.frame = c.resolveFrame("/bodyset/" + body, xml::findChild(e, "body"));
      if (body == "ground") mk.frame.body = 0;
    }
    const auto loc = xml::readVec3(c.d, e, "location", {0, 0, 0});
    mk.location = SimTK::Vec3(loc[0], loc[1], loc[2]);
    mk.fixed = xml::readBool(c.d, e, "fixed", false);
    c.model.markers.push_back(mk);
  }
}

void readConstraints(Context& c, const Element* m) {
  for (const Element* e : xml::getChildren(findSetObjects(m, "ConstraintSet"))) {
    const std::string type = e->Name();
    if (type != "CoordinateCouplerConstraint") {
      // Any other constraint changes the kinematics; loading without it
      // would give silently wrong poses.
      xml::fail(c.d, e,
                "is a constraint type Kinesim does not support yet (only "
                "CoordinateCouplerConstraint); the model cannot be loaded without it.");
    }
    CouplerDescription k;
    k.name = xml::getName(e);
    k.xmlLine = e->GetLineNum();
    if (xml::findChild(e, "isEnforced"))
      k.enforced = xml::readBool(c.d, e, "isEnforced", true);
    else
      k.enforced = !xml::readBool(c.d, e, "isDisabled", false);
    const Element* fe = findFunctionElement(e, "coupled_coordinates_function");
    if (!fe)
      xml::fail(c.d, e, "has no <coupled_coordinates_function>; give the coupling function.");
    k.function = readFunction(c.d, fe);
    const Element* ind = xml::findChild(e, "independent_coordinate_names");
    for (const std::string& n : xml::splitWords(xml::getText(ind)))
      k.independentCoordinates.push_back(c.findCoordinate(n, ind));
    if (k.independentCoordinates.empty())
      xml::fail(c.d, e, "has no <independent_coordinate_names>.");
    if (k.function->getArgumentSize() != static_cast<int>(k.independentCoordinates.size()))
      xml::fail(c.d, fe,
                "takes " + std::to_string(k.function->getArgumentSize()) +
                    " argument(s) but the coupler lists " +
                    std::to_string(k.independentCoordinates.size()) +
                    " independent coordinate(s).");
    const Element* dep = xml::findChild(e, "dependent_coordinate_name");
    const std::string depName = xml::getText(dep);
    if (depName.empty()) xml::fail(c.d, e, "has no <dependent_coordinate_name>.");
    k.dependentCoordinate = c.findCoordinate(depName, dep);
    for (int i : k.independentCoordinates)
      if (i == k.dependentCoordinate)
        xml::fail(c.d, e, "couples the coordinate '" + depName + "' to itself.");
    k.scaleFactor = xml::readDouble(c.d, e, "scale_factor", 1.0);
    c.model.couplers.push_back(k);
  }
}

void readOtherSets(Context& c, const Element* m) {
  for (const Element* e : xml::getChildren(findSetObjects(m, "ControllerSet")))
    c.addUnsupported(e, true);
  for (const Element* e : xml::getChildren(findSetObjects(m, "ProbeSet")))
    c.addUnsupported(e, false);
  for (const Element* e : xml::getChildren(findSetObjects(m, "ContactGeometrySet")))
    c.addUnsupported(e, false);
  for (const Element* e : xml::getChildren(findSetObjects(m, "ComponentSet")))
    c.addUnsupported(e, true);
}

}  // namespace osim

ModelDescription parseOsim(const std::string& text, const std::string& pathForMessages,
                           const OsimReadOptions& options) {
  const xml::Document d = xml::parseDocument(text, pathForMessages);
  const tinyxml2::XMLElement* root = d.getRoot();
  const tinyxml2::XMLElement* m = root;
  int version = 0;
  if (std::string(root->Name()) == "OpenSimDocument") {
    version = root->IntAttribute("Version", 0);
    m = root->FirstChildElement("Model");
    if (!m) xml::fail(d, root, "holds no <Model>; this is not an OpenSim model file.");
  } else if (std::string(root->Name()) != "Model") {
    xml::fail(d, root, "is not an OpenSim model; expected <OpenSimDocument> holding a <Model>.");
  }

  ModelDescription model;
  model.sourcePath = pathForMessages;
  model.fileVersion = version;
  model.name = xml::getName(m);
  const auto g = xml::readVec3(d, m, "gravity", {0, -9.80665, 0});
  model.gravity = SimTK::Vec3(g[0], g[1], g[2]);
  model.credits = xml::readString(m, "credits");
  model.publications = xml::readString(m, "publications");
  model.lengthUnits = xml::readString(m, "length_units", "meters");
  model.forceUnits = xml::readString(m, "force_units", "N");
  if (!model.lengthUnits.empty() && model.lengthUnits != "meters" && model.lengthUnits != "m")
    log::warn(xml::describe(d, xml::findChild(m, "length_units")) + ": length units '" +
              model.lengthUnits + "' are read as metres, as OpenSim does.");

  osim::Context c(d, options, model);
  c.version = version > 0 ? version : 40000;
  osim::readBodies(c, m);
  osim::registerFrames(c, m);
  osim::readJoints(c, m);
  osim::readConstraints(c, m);
  osim::readMarkers(c, m);
  osim::readWrapObjects(c, m);
  osim::readForces(c, m);
  osim::readOtherSets(c, m);
  osim::readGeometry(c, m);
  return model;
}

std::string resolveComponentPath(const std::string& ownerPath, const std::string& path) {
  return osim::Context::resolvePath(ownerPath, path);
}

ModelDescription readOsim(const std::string& path, const OsimReadOptions& options) {
  // A file that cannot be XML is refused before it is read whole.
  FileExpectation expect;
  expect.kind = "an OpenSim model (.osim)";
  expect.startsWith = "<";
  return parseOsim(readTextFile(path, expect), path, options);
}

}  // namespace kinesim
