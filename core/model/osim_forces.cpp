// The ForceSet (muscles, coordinate actuators), muscle paths and wrap
// objects, in the 4.x and pre-4.0 layouts.
#include <cmath>

#include "core/functions/function_xml.h"
#include "core/model/osim_reader_context.h"

namespace kinesim::osim {

namespace {

// The frame a path point or wrap-carrying element is attached to: 4.x
// socket_parent_frame, or pre-4.0 <body>.
FrameRef readAttachment(Context& c, const Element* e, const std::string& ownerPath) {
  if (xml::findChild(e, "socket_parent_frame"))
    return c.resolveSocket(e, ownerPath, "socket_parent_frame");
  const Element* be = xml::findChild(e, "body");
  const std::string body = xml::getText(be);
  if (body.empty()) xml::fail(c.d, e, "has no <socket_parent_frame>; give the body it is on.");
  FrameRef r = c.resolveFrame(body == "ground" ? "/ground" : "/bodyset/" + body, be);
  r.path = body;
  return r;
}

// A coordinate socket: 4.x socket_<name> holding a path, or pre-4.0 <name>.
int readCoordinateSocket(Context& c, const Element* e, const std::string& name) {
  const Element* s = xml::findChild(e, ("socket_" + name).c_str());
  if (!s) s = xml::findChild(e, name.c_str());
  const std::string text = xml::getText(s);
  if (text.empty()) return -1;
  return c.findCoordinate(text, s);
}

PathPointDescription readPathPoint(Context& c, const Element* e, const std::string& ownerPath) {
  PathPointDescription p;
  p.name = xml::getName(e);
  const std::string type = e->Name();
  const std::string path = ownerPath + "/" + p.name;
  p.frame = readAttachment(c, e, path);
  const auto loc = xml::readVec3(c.d, e, "location", {0, 0, 0});
  p.location = SimTK::Vec3(loc[0], loc[1], loc[2]);
  if (type == "PathPoint") {
    p.type = PathPointType::Fixed;
  } else if (type == "ConditionalPathPoint") {
    p.type = PathPointType::Conditional;
    p.coordinate = readCoordinateSocket(c, e, "coordinate");
    const std::vector<double> r = xml::readVector(c.d, e, "range", {0, 0});
    if (r.size() != 2) xml::fail(c.d, xml::findChild(e, "range"), "needs two numbers: min max.");
    p.rangeMin = r[0];
    p.rangeMax = r[1];
  } else if (type == "MovingPathPoint") {
    p.type = PathPointType::Moving;
    const char* axes[3] = {"x", "y", "z"};
    for (int k = 0; k < 3; ++k) {
      const std::string fn = std::string(axes[k]) + "_location";
      if (const Element* fe = findFunctionElement(e, fn.c_str()))
        p.locationFunctions[k] = readFunction(c.d, fe);
      p.locationCoordinates[k] = readCoordinateSocket(c, e, std::string(axes[k]) + "_coordinate");
      if (!p.locationFunctions[k])
        xml::fail(c.d, e, "has no <" + fn + "> function; a moving point needs all three.");
    }
  } else {
    xml::fail(c.d, e,
              "is a path point type Kinesim does not support (PathPoint, ConditionalPathPoint, "
              "MovingPathPoint); the muscle's path cannot be computed without it.");
  }
  return p;
}

GeometryPathDescription readGeometryPath(Context& c, const Element* owner,
                                         const std::string& ownerPath) {
  GeometryPathDescription gp;
  const Element* path = xml::findChild(owner, "GeometryPath");
  if (!path) xml::fail(c.d, owner, "has no <GeometryPath>; a muscle needs a path.");
  const std::string pathPath =
      ownerPath + "/" + (xml::getName(path).empty() ? "geometrypath" : xml::getName(path));
  const Element* points = findSetObjects(path, "PathPointSet");
  for (const Element* e : xml::getChildren(points))
    gp.points.push_back(readPathPoint(c, e, pathPath));
  if (gp.points.size() < 2)
    xml::fail(c.d, path,
              "has " + std::to_string(gp.points.size()) +
                  " path point(s); a path needs at least two (an origin and an insertion).");
  for (const Element* e : xml::getChildren(findSetObjects(path, "PathWrapSet"))) {
    if (std::string(e->Name()) != "PathWrap") {
      c.addUnsupported(e, true);
      continue;
    }
    PathWrapDescription w;
    w.wrapObjectName = xml::readString(e, "wrap_object");
    w.wrapObject = c.model.findWrapObject(w.wrapObjectName);
    if (w.wrapObject < 0)
      xml::fail(
          c.d, e,
          "names the wrap object '" + w.wrapObjectName + "', which no body of the model carries.");
    w.method = xml::readString(e, "method", "hybrid");
    if (w.method.empty()) w.method = "hybrid";
    const std::vector<double> r = xml::readVector(c.d, e, "range", {-1, -1});
    if (r.size() != 2) xml::fail(c.d, xml::findChild(e, "range"), "needs two numbers.");
    w.rangeBegin = static_cast<int>(r[0]);
    w.rangeEnd = static_cast<int>(r[1]);
    gp.wraps.push_back(w);
  }
  if (const Element* ap = xml::findChild(path, "Appearance")) {
    const auto col = xml::readVec3(c.d, ap, "color", {0.8, 0.1, 0.1});
    gp.color = SimTK::Vec3(col[0], col[1], col[2]);
  } else if (const Element* dc = xml::findChild(path, "default_color")) {
    const auto col = xml::readVec3(c.d, path, "default_color", {0.8, 0.1, 0.1});
    gp.color = SimTK::Vec3(col[0], col[1], col[2]);
    (void)dc;
  }
  return gp;
}

// appliesForce in 4.x; isDisabled (inverted) before.
bool readAppliesForce(Context& c, const Element* e) {
  if (xml::findChild(e, "appliesForce")) return xml::readBool(c.d, e, "appliesForce", true);
  return !xml::readBool(c.d, e, "isDisabled", false);
}

// min_control / max_control with the pre-30513 rule: 0 and 1 written by old
// files mean "use the default".
void readControlBounds(Context& c, const Element* e, double& minControl, double& maxControl) {
  double mn = xml::readDouble(c.d, e, "min_control", SimTK::NaN);
  double mx = xml::readDouble(c.d, e, "max_control", SimTK::NaN);
  if (c.version < 30513) {
    if (mn == 0.0) mn = SimTK::NaN;
    if (mx == 1.0) mx = SimTK::NaN;
  }
  if (!std::isnan(mn)) minControl = mn;
  if (!std::isnan(mx)) maxControl = mx;
}

void requirePositive(Context& c, const Element* e, const char* name, double v) {
  if (!(v > 0) || !std::isfinite(v))
    xml::fail(c.d, xml::findChild(e, name) ? xml::findChild(e, name) : e,
              std::string(name) + " must be a positive number, not " + xml::formatNumber(v) + ".");
}

MuscleDescription readMuscle(Context& c, const Element* e, MuscleModel model) {
  MuscleDescription m;
  m.name = xml::getName(e);
  m.model = model;
  m.xmlLine = e->GetLineNum();
  if (m.name.empty()) xml::fail(c.d, e, "has no name attribute.");
  if (c.model.findMuscle(m.name) >= 0) xml::fail(c.d, e, "duplicates the muscle name.");
  m.appliesForce = readAppliesForce(c, e);
  m.path = readGeometryPath(c, e, "/forceset/" + m.name);
  m.optimalForce = xml::readDouble(c.d, e, "optimal_force", 1.0);
  m.maxIsometricForce = xml::readDouble(c.d, e, "max_isometric_force", 1000.0);
  m.optimalFiberLength = xml::readDouble(c.d, e, "optimal_fiber_length", 0.1);
  m.tendonSlackLength = xml::readDouble(c.d, e, "tendon_slack_length", 0.2);
  m.pennationAngleAtOptimal =
      xml::readDouble(c.d, e,
                      xml::findChild(e, "pennation_angle_at_optimal") ? "pennation_angle_at_optimal"
                                                                      : "pennation_angle",
                      0.0);
  m.maxContractionVelocity = xml::readDouble(c.d, e, "max_contraction_velocity", 10.0);
  m.ignoreTendonCompliance = xml::readBool(c.d, e, "ignore_tendon_compliance", false);
  m.ignoreActivationDynamics = xml::readBool(c.d, e, "ignore_activation_dynamics", false);
  m.defaultActivation = xml::readDouble(c.d, e, "default_activation", 0.05);
  // OpenSim's constructor sets the default fiber length to the *default*
  // optimal fiber length (0.1 m), not the muscle's own.
  m.defaultFiberLength = xml::readDouble(c.d, e, "default_fiber_length", 0.1);
  requirePositive(c, e, "max_isometric_force", m.maxIsometricForce);
  requirePositive(c, e, "optimal_fiber_length", m.optimalFiberLength);
  requirePositive(c, e, "tendon_slack_length", m.tendonSlackLength);
  requirePositive(c, e, "max_contraction_velocity", m.maxContractionVelocity);
  if (!(m.pennationAngleAtOptimal >= 0 && m.pennationAngleAtOptimal < SimTK::Pi / 2))
    xml::fail(c.d, e, "pennation_angle_at_optimal must be in [0, pi/2) radians.");

  if (model == MuscleModel::Thelen2003) {
    ThelenParameters& t = m.thelen;
    t.fmaxTendonStrain = xml::readDouble(c.d, e, "FmaxTendonStrain", t.fmaxTendonStrain);
    t.fmaxMuscleStrain = xml::readDouble(c.d, e, "FmaxMuscleStrain", t.fmaxMuscleStrain);
    t.kShapeActive = xml::readDouble(c.d, e, "KshapeActive", t.kShapeActive);
    t.kShapePassive = xml::readDouble(c.d, e, "KshapePassive", t.kShapePassive);
    t.af = xml::readDouble(c.d, e, "Af", t.af);
    t.flen = xml::readDouble(c.d, e, "Flen", t.flen);
    t.fvLinearExtrapThreshold =
        xml::readDouble(c.d, e, "fv_linear_extrap_threshold", t.fvLinearExtrapThreshold);
    t.maximumPennationAngle =
        xml::readDouble(c.d, e, "maximum_pennation_angle", t.maximumPennationAngle);
    t.activationTimeConstant =
        xml::readDouble(c.d, e, "activation_time_constant", t.activationTimeConstant);
    t.deactivationTimeConstant =
        xml::readDouble(c.d, e, "deactivation_time_constant", t.deactivationTimeConstant);
    t.minimumActivation = xml::readDouble(c.d, e, "minimum_activation", t.minimumActivation);
    requirePositive(c, e, "FmaxTendonStrain", t.fmaxTendonStrain);
    requirePositive(c, e, "FmaxMuscleStrain", t.fmaxMuscleStrain);
    requirePositive(c, e, "KshapeActive", t.kShapeActive);
    requirePositive(c, e, "KshapePassive", t.kShapePassive);
    requirePositive(c, e, "Af", t.af);
    requirePositive(c, e, "activation_time_constant", t.activationTimeConstant);
    requirePositive(c, e, "deactivation_time_constant", t.deactivationTimeConstant);
    if (!(t.flen > 1)) xml::fail(c.d, e, "Flen must be greater than 1.");
    if (!(t.fvLinearExtrapThreshold > 1 / t.flen))
      xml::fail(c.d, e, "fv_linear_extrap_threshold must be greater than 1/Flen.");
    if (!(t.minimumActivation >= 0.01))
      xml::fail(c.d, e, "minimum_activation must be at least 0.01 for a Thelen2003Muscle.");
    if (m.ignoreTendonCompliance || m.ignoreActivationDynamics)
      xml::fail(c.d, e,
                "sets ignore_tendon_compliance or ignore_activation_dynamics, which a "
                "Thelen2003Muscle does not support (as in OpenSim); set them to false.");
    // Thelen's min_control defaults to its minimum activation.
    m.minControl = t.minimumActivation;
    readControlBounds(c, e, m.minControl, m.maxControl);
    if (m.minControl < t.minimumActivation)
      xml::fail(c.d, e,
                "min_control " + xml::formatNumber(m.minControl) + " is below minimum_activation " +
                    xml::formatNumber(t.minimumActivation) + "; raise min_control.");
  } else {
    MillardParameters& p = m.millard;
    p.fiberDamping = xml::readDouble(c.d, e, "fiber_damping", p.fiberDamping);
    p.activationTimeConstant =
        xml::readDouble(c.d, e, "activation_time_constant", p.activationTimeConstant);
    p.deactivationTimeConstant =
        xml::readDouble(c.d, e, "deactivation_time_constant", p.deactivationTimeConstant);
    p.minimumActivation = xml::readDouble(c.d, e, "minimum_activation", p.minimumActivation);
    p.maximumPennationAngle =
        xml::readDouble(c.d, e, "maximum_pennation_angle", p.maximumPennationAngle);
    p.defaultActivation = m.defaultActivation;
    p.ignoreTendonCompliance = m.ignoreTendonCompliance;
    p.ignoreActivationDynamics = m.ignoreActivationDynamics;
    m.minControl = 0;
    readControlBounds(c, e, m.minControl, m.maxControl);
  }
  return m;
}

CoordinateActuatorDescription readCoordinateActuator(Context& c, const Element* e) {
  CoordinateActuatorDescription a;
  a.name = xml::getName(e);
  a.xmlLine = e->GetLineNum();
  a.appliesForce = readAppliesForce(c, e);
  const Element* ce = xml::findChild(e, "coordinate");
  const std::string coord = xml::getText(ce);
  if (coord.empty()) xml::fail(c.d, e, "has no <coordinate>; name the coordinate it drives.");
  a.coordinate = c.findCoordinate(coord, ce);
  a.optimalForce = xml::readDouble(c.d, e, "optimal_force", 1.0);
  readControlBounds(c, e, a.minControl, a.maxControl);
  return a;
}

PathActuatorDescription readPathActuator(Context& c, const Element* e) {
  PathActuatorDescription a;
  a.name = xml::getName(e);
  a.xmlLine = e->GetLineNum();
  a.appliesForce = readAppliesForce(c, e);
  a.path = readGeometryPath(c, e, "/forceset/" + a.name);
  a.optimalForce = xml::readDouble(c.d, e, "optimal_force", 1.0);
  readControlBounds(c, e, a.minControl, a.maxControl);
  return a;
}

PathSpringDescription readPathSpring(Context& c, const Element* e) {
  PathSpringDescription p;
  p.name = xml::getName(e);
  p.xmlLine = e->GetLineNum();
  p.appliesForce = readAppliesForce(c, e);
  p.path = readGeometryPath(c, e, "/forceset/" + p.name);
  p.restingLength = xml::readDouble(c.d, e, "resting_length", 0.0);
  p.stiffness = xml::readDouble(c.d, e, "stiffness", 0.0);
  p.dissipation = xml::readDouble(c.d, e, "dissipation", 0.0);
  return p;
}

CoordinateLimitForceDescription readCoordinateLimitForce(Context& c, const Element* e) {
  CoordinateLimitForceDescription f;
  f.name = xml::getName(e);
  f.xmlLine = e->GetLineNum();
  f.appliesForce = readAppliesForce(c, e);
  const Element* ce = xml::findChild(e, "coordinate");
  const std::string coord = xml::getText(ce);
  if (coord.empty()) xml::fail(c.d, e, "has no <coordinate>; name the coordinate it limits.");
  f.coordinate = c.findCoordinate(coord, ce);
  f.upperStiffness = xml::readDouble(c.d, e, "upper_stiffness", f.upperStiffness);
  f.upperLimit = xml::readDouble(c.d, e, "upper_limit", f.upperLimit);
  f.lowerStiffness = xml::readDouble(c.d, e, "lower_stiffness", f.lowerStiffness);
  f.lowerLimit = xml::readDouble(c.d, e, "lower_limit", f.lowerLimit);
  f.damping = xml::readDouble(c.d, e, "damping", f.damping);
  f.transition = xml::readDouble(c.d, e, "transition", f.transition);
  f.computeDissipationEnergy =
      xml::readBool(c.d, e, "compute_dissipation_energy", f.computeDissipationEnergy);
  if (!(f.lowerLimit <= f.upperLimit))
    xml::fail(c.d, e, "lower_limit must not be above upper_limit.");
  return f;
}

WrapObjectDescription readWrapObject(Context& c, const Element* e, int body, bool& known) {
  WrapObjectDescription w;
  const std::string type = e->Name();
  known = true;
  if (type == "WrapCylinder") {
    w.type = WrapType::Cylinder;
    w.radius = xml::readDouble(c.d, e, "radius", 1.0);
    w.length = xml::readDouble(c.d, e, "length", 1.0);
  } else if (type == "WrapSphere") {
    w.type = WrapType::Sphere;
    w.radius = xml::readDouble(c.d, e, "radius", 0.05);
  } else if (type == "WrapEllipsoid") {
    w.type = WrapType::Ellipsoid;
    const auto dims = xml::readVec3(c.d, e, "dimensions", {0.05, 0.05, 0.05});
    w.dimensions = SimTK::Vec3(dims[0], dims[1], dims[2]);
  } else if (type == "WrapTorus") {
    w.type = WrapType::Torus;
    w.innerRadius = xml::readDouble(c.d, e, "inner_radius", 0.01);
    w.outerRadius = xml::readDouble(c.d, e, "outer_radius", 0.05);
  } else {
    known = false;
    return w;
  }
  w.name = xml::getName(e);
  w.body = body;
  w.active = xml::readBool(c.d, e, "active", true);
  const auto r = xml::readVec3(c.d, e, "xyz_body_rotation", {0, 0, 0});
  const auto t = xml::readVec3(c.d, e, "translation", {0, 0, 0});
  w.xyzBodyRotation = SimTK::Vec3(r[0], r[1], r[2]);
  w.translation = SimTK::Vec3(t[0], t[1], t[2]);
  w.quadrant = xml::readString(e, "quadrant", "all");
  if (w.quadrant.empty() || w.quadrant == "Unassigned") w.quadrant = "all";
  return w;
}

void readWrapSet(Context& c, const Element* owner, int body) {
  for (const Element* e : xml::getChildren(findSetObjects(owner, "WrapObjectSet"))) {
    bool known = false;
    WrapObjectDescription w = readWrapObject(c, e, body, known);
    if (!known) {
      c.addUnsupported(e, true);
      continue;
    }
    if (c.model.findWrapObject(w.name) >= 0)
      xml::fail(c.d, e, "duplicates the wrap object name '" + w.name + "'.");
    c.model.wrapObjects.push_back(w);
  }
}

}  // namespace

void readWrapObjects(Context& c, const Element* m) {
  if (const Element* g = xml::findChild(m, "Ground")) readWrapSet(c, g, 0);
  for (const Element* b : xml::getChildren(findSetObjects(m, "BodySet"))) {
    const int body = c.model.findBody(xml::getName(b));
    readWrapSet(c, b, body < 0 ? 0 : body);
  }
}

void readForces(Context& c, const Element* m) {
  for (const Element* e : xml::getChildren(findSetObjects(m, "ForceSet"))) {
    const std::string type = e->Name();
    ForceEntry entry;
    entry.name = xml::getName(e);
    entry.typeName = type;
    entry.isMuscle = type.find("Muscle") != std::string::npos;
    entry.isActuator = entry.isMuscle || type == "CoordinateActuator" || type == "PathActuator" ||
                       type == "PointActuator" || type == "TorqueActuator" ||
                       type == "ActivationCoordinateActuator" || type == "McKibbenActuator";
    c.model.forceSet.push_back(entry);
    if (type == "Thelen2003Muscle") {
      c.model.muscles.push_back(readMuscle(c, e, MuscleModel::Thelen2003));
    } else if (type == "Millard2012EquilibriumMuscle") {
      c.model.muscles.push_back(readMuscle(c, e, MuscleModel::Millard2012Equilibrium));
    } else if (type == "CoordinateActuator") {
      c.model.coordinateActuators.push_back(readCoordinateActuator(c, e));
    } else if (type == "PathActuator") {
      c.model.pathActuators.push_back(readPathActuator(c, e));
    } else if (type == "PathSpring") {
      c.model.pathSprings.push_back(readPathSpring(c, e));
    } else if (type == "CoordinateLimitForce") {
      c.model.coordinateLimitForces.push_back(readCoordinateLimitForce(c, e));
    } else {
      c.addUnsupported(e, true);
    }
  }
  const Element* groups = xml::findChild(xml::findChild(m, "ForceSet"), "groups");
  for (const Element* g : xml::getChildren(groups)) {
    ForceGroup fg;
    fg.name = xml::getName(g);
    fg.members = xml::splitWords(xml::readString(g, "members"));
    c.model.forceGroups.push_back(fg);
  }
}

}  // namespace kinesim::osim
