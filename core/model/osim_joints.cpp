// Joints and their coordinates, in the 4.x layout (<JointSet>) and the
// pre-4.0 layout (a <Joint> inside each child body).
#include <cmath>

#include "core/functions/function_types.h"
#include "core/functions/function_xml.h"
#include "core/model/osim_reader_context.h"
#include "core/model/topology.h"

namespace kinesim::osim {

namespace {

struct JointKind {
  const char* element;
  JointType type;
  int numCoordinates;  // -1: as many as the file lists (CustomJoint)
};

const JointKind kJointKinds[] = {
    {"CustomJoint", JointType::Custom, -1},
    {"WeldJoint", JointType::Weld, 0},
    {"PinJoint", JointType::Pin, 1},
    {"SliderJoint", JointType::Slider, 1},
    {"UniversalJoint", JointType::Universal, 2},
    {"GimbalJoint", JointType::Gimbal, 3},
    {"BallJoint", JointType::Ball, 3},
    {"FreeJoint", JointType::Free, 6},
    {"PlanarJoint", JointType::Planar, 3},
};

const JointKind* findJointKind(const std::string& element) {
  for (const JointKind& k : kJointKinds)
    if (element == k.element) return &k;
  return nullptr;
}

// Motion types of the fixed-layout joints, coordinate by coordinate.
MotionType getFixedMotionType(JointType type, int i) {
  switch (type) {
    case JointType::Slider:
      return MotionType::Translational;
    case JointType::Free:
      return i < 3 ? MotionType::Rotational : MotionType::Translational;
    case JointType::Planar:
      return i == 0 ? MotionType::Rotational : MotionType::Translational;
    default:
      return MotionType::Rotational;
  }
}

CoordinateDescription readCoordinate(Context& c, const Element* e, int joint) {
  CoordinateDescription cd;
  cd.name = xml::getName(e);
  cd.joint = joint;
  cd.xmlLine = e->GetLineNum();
  if (cd.name.empty()) xml::fail(c.d, e, "has no name attribute.");
  if (c.model.findCoordinate(cd.name) >= 0)
    xml::fail(c.d, e,
              "duplicates the coordinate name '" + cd.name +
                  "'; coordinate names must be unique in a model.");
  cd.defaultValue = xml::readDouble(c.d, e, "default_value", 0.0);
  cd.defaultSpeed = xml::readDouble(c.d, e, "default_speed_value", 0.0);
  const std::vector<double> range = xml::readVector(c.d, e, "range", {-10, 10});
  if (range.size() != 2) xml::fail(c.d, xml::findChild(e, "range"), "needs two numbers: min max.");
  cd.rangeMin = range[0];
  cd.rangeMax = range[1];
  if (!(cd.rangeMin <= cd.rangeMax))
    xml::fail(c.d, xml::findChild(e, "range"), "has its minimum above its maximum.");
  cd.clamped = xml::readBool(c.d, e, "clamped", false);
  cd.locked = xml::readBool(c.d, e, "locked", false);
  cd.prescribed = xml::readBool(c.d, e, "prescribed", false);
  cd.freeToSatisfyConstraints = xml::readBool(c.d, e, "is_free_to_satisfy_constraints", false);
  if (const Element* pf = findFunctionElement(e, "prescribed_function"))
    cd.prescribedFunction = readFunction(c.d, pf);
  if (cd.prescribed && !cd.prescribedFunction) cd.prescribed = false;
  if (!std::isfinite(cd.defaultValue) || !std::isfinite(cd.defaultSpeed))
    xml::fail(c.d, e, "has a default value or speed that is not a finite number.");
  if (cd.clamped && (cd.defaultValue < cd.rangeMin - SimTK::SqrtEps ||
                     cd.defaultValue > cd.rangeMax + SimTK::SqrtEps))
    xml::fail(c.d, e,
              "is clamped but its default_value " + xml::formatNumber(cd.defaultValue) +
                  " is outside its range [" + xml::formatNumber(cd.rangeMin) + ", " +
                  xml::formatNumber(cd.rangeMax) + "]; fix the default or the range.");
  return cd;
}

bool isUnitSlopeLinear(const FunctionPtr& f) {
  if (!f || f->getTypeName() != "LinearFunction" || f->getArgumentSize() != 1) return false;
  const double slope = f->calcDerivative1(0.0);
  return slope == 1.0 || slope == -1.0;
}

const char* const kAxisNames[6] = {"rotation1",    "rotation2",    "rotation3",
                                   "translation1", "translation2", "translation3"};

// Reads the SpatialTransform of a CustomJoint whose coordinates (in file
// order) are `fileCoordinates` (model indices); reorders the joint's
// coordinates by first appearance and works out their motion types.
void readSpatialTransform(Context& c, const Element* jointElement, JointDescription& j,
                          const std::vector<int>& fileCoordinates) {
  const Element* st = xml::findChild(jointElement, "SpatialTransform");
  const SimTK::Vec3 defaultAxes[6] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1},
                                      {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  std::vector<const Element*> axisElements(6, nullptr);
  for (const Element* a : xml::getChildren(st)) {
    if (std::string(a->Name()) != "TransformAxis") continue;
    const std::string n = xml::getName(a);
    for (int k = 0; k < 6; ++k)
      if (n == kAxisNames[k]) axisElements[k] = a;
  }
  std::vector<int> order;
  for (int k = 0; k < 6; ++k) {
    TransformAxisDescription& ax = j.spatialTransform[k];
    ax.axis = defaultAxes[k];
    const Element* a = axisElements[k];
    if (!a) continue;
    const Element* ce = xml::findChild(a, "coordinates");
    for (const std::string& n : xml::splitWords(xml::getText(ce))) {
      int idx = -1;
      for (int fc : fileCoordinates)
        if (c.model.coordinates[fc].name == n) idx = fc;
      if (idx < 0)
        xml::fail(c.d, ce ? ce : a,
                  "names the coordinate '" + n + "', which is not a coordinate of the joint '" +
                      j.name + "'.");
      ax.coordinates.push_back(idx);
      bool seen = false;
      for (int o : order) seen = seen || o == idx;
      if (!seen) order.push_back(idx);
    }
    const auto axis =
        xml::readVec3(c.d, a, "axis", {defaultAxes[k][0], defaultAxes[k][1], defaultAxes[k][2]});
    ax.axis = SimTK::Vec3(axis[0], axis[1], axis[2]);
    if (!(ax.axis.norm() > 0) || !std::isfinite(ax.axis.norm()))
      xml::fail(c.d, a, "has a zero or non-finite axis.");
    if (const Element* fe = findFunctionElement(a, "function")) {
      ax.function = readFunction(c.d, fe);
      const int nargs = ax.function->getArgumentSize();
      const bool constant = ax.function->getTypeName() == "Constant";
      if (!constant && nargs != static_cast<int>(ax.coordinates.size()))
        xml::fail(c.d, fe,
                  "takes " + std::to_string(nargs) + " argument(s) but the axis lists " +
                      std::to_string(ax.coordinates.size()) + " coordinate(s).");
      if (!constant && ax.coordinates.empty()) ax.function = nullptr;
    } else if (ax.coordinates.size() == 1) {
      ax.function = makeLinearFunction({1.0, 0.0});
    } else if (ax.coordinates.size() > 1) {
      xml::fail(c.d, a, "lists several coordinates but gives no function to combine them.");
    }
  }
  // Rotation axes pairwise non-collinear, and translation axes likewise.
  for (int base : {0, 3}) {
    for (int p = 0; p < 3; ++p) {
      for (int q = p + 1; q < 3; ++q) {
        const SimTK::Vec3 a = j.spatialTransform[base + p].axis.normalize();
        const SimTK::Vec3 b = j.spatialTransform[base + q].axis.normalize();
        if (SimTK::cross(a, b).norm() < 1e-5)
          xml::fail(c.d, st ? st : jointElement,
                    std::string("has collinear axes ") + kAxisNames[base + p] + " and " +
                        kAxisNames[base + q] + "; the three " +
                        (base == 0 ? "rotation" : "translation") + " axes must be independent.");
      }
    }
  }
  // Coordinates not used by any axis keep their file order after the others.
  for (int fc : fileCoordinates) {
    bool seen = false;
    for (int o : order) seen = seen || o == fc;
    if (!seen) order.push_back(fc);
  }
  j.coordinates = order;
  for (int ci : j.coordinates) {
    MotionType type = MotionType::Coupled;
    bool used = false;
    for (int k = 0; k < 6 && type == MotionType::Coupled; ++k) {
      const TransformAxisDescription& ax = j.spatialTransform[k];
      for (int a : ax.coordinates) {
        if (a != ci) continue;
        used = true;
        if (isUnitSlopeLinear(ax.function))
          type = k < 3 ? MotionType::Rotational : MotionType::Translational;
      }
    }
    c.model.coordinates[ci].motionType = used ? type : MotionType::Rotational;
  }
}

// Adds coordinates read from `list` (a <coordinates> or <CoordinateSet>
// <objects> element) to the model; returns their indices in file order.
std::vector<int> addCoordinates(Context& c, const Element* list, int joint) {
  std::vector<int> out;
  for (const Element* e : xml::getChildren(list)) {
    if (std::string(e->Name()) != "Coordinate") continue;
    c.model.coordinates.push_back(readCoordinate(c, e, joint));
    out.push_back(static_cast<int>(c.model.coordinates.size()) - 1);
  }
  return out;
}

void readJointBody(Context& c, const Element* e, JointDescription& j, const Element* coordList) {
  const JointKind* kind = findJointKind(e->Name());
  if (!kind)
    xml::fail(c.d, e,
              "is a joint type Kinesim does not support (supported: CustomJoint, PinJoint, "
              "WeldJoint, SliderJoint, BallJoint, FreeJoint, PlanarJoint, UniversalJoint, "
              "GimbalJoint); the model cannot be loaded without it.");
  j.type = kind->type;
  const int jointIndex = static_cast<int>(c.model.joints.size());
  std::vector<int> coords = addCoordinates(c, coordList, jointIndex);
  if (kind->numCoordinates >= 0) {
    if (static_cast<int>(coords.size()) > kind->numCoordinates)
      xml::fail(c.d, e,
                "lists " + std::to_string(coords.size()) + " coordinates; a " + kind->element +
                    " has " + std::to_string(kind->numCoordinates) + ".");
    // OpenSim creates the coordinates a file leaves out, with default names.
    while (static_cast<int>(coords.size()) < kind->numCoordinates) {
      CoordinateDescription cd;
      cd.name = j.name + "_coord_" + std::to_string(coords.size());
      cd.joint = jointIndex;
      cd.xmlLine = e->GetLineNum();
      c.model.coordinates.push_back(cd);
      coords.push_back(static_cast<int>(c.model.coordinates.size()) - 1);
    }
    for (size_t i = 0; i < coords.size(); ++i)
      c.model.coordinates[coords[i]].motionType =
          getFixedMotionType(kind->type, static_cast<int>(i));
    j.coordinates = coords;
  } else {
    readSpatialTransform(c, e, j, coords);
  }
}

void readNewJoints(Context& c, const Element* m) {
  for (const Element* e : xml::getChildren(findSetObjects(m, "JointSet"))) {
    JointDescription j;
    j.name = xml::getName(e);
    j.xmlLine = e->GetLineNum();
    if (j.name.empty()) xml::fail(c.d, e, "has no name attribute.");
    if (c.model.findJoint(j.name) >= 0) xml::fail(c.d, e, "duplicates the joint name.");
    const std::string path = "/jointset/" + j.name;
    j.parentFrame = c.resolveSocket(e, path, "socket_parent_frame");
    j.childFrame = c.resolveSocket(e, path, "socket_child_frame");
    readJointBody(c, e, j, xml::findChild(e, "coordinates"));
    c.model.joints.push_back(std::move(j));
  }
}

// Pre-4.0: the joint sits in its child body, names its parent body and
// carries the two frames as location/orientation pairs.
void readOldJoints(Context& c, const Element* m) {
  const bool round = c.version < 30505;
  for (const Element* b : xml::getChildren(findSetObjects(m, "BodySet"))) {
    const std::string bodyName = xml::getName(b);
    if (bodyName == "ground") continue;
    const Element* e = findOldJointElement(b);
    if (!e) continue;
    JointDescription j;
    j.name = xml::getName(e);
    j.xmlLine = e->GetLineNum();
    if (j.name.empty()) j.name = bodyName + "_joint";
    const std::string parentName = xml::readString(e, "parent_body");
    const int parent = c.model.findBody(parentName);
    if (parent < 0)
      xml::fail(c.d, e,
                "names the parent body '" + parentName + "', which is not in the model's BodySet.");
    const int child = c.model.findBody(bodyName);
    const bool old = c.version < 30500;
    j.parentFrame.body = parent;
    j.parentFrame.X_BF =
        readOffsetTransform(c, e, "location_in_parent", "orientation_in_parent", round);
    j.parentFrame.path = c.model.bodies[parent].getPath();
    j.childFrame.body = child;
    j.childFrame.X_BF = readOffsetTransform(
        c, e, old && xml::findChild(e, "location_in_child") ? "location_in_child" : "location",
        old && xml::findChild(e, "orientation_in_child") ? "orientation_in_child" : "orientation",
        round);
    j.childFrame.path = c.model.bodies[child].getPath();
    if (xml::readBool(c.d, e, "reverse", false)) std::swap(j.parentFrame, j.childFrame);
    readJointBody(c, e, j, findSetObjects(e, "CoordinateSet"));
    c.model.joints.push_back(std::move(j));
  }
}

}  // namespace

void readJoints(Context& c, const Element* m) {
  if (xml::findChild(m, "JointSet"))
    readNewJoints(c, m);
  else
    readOldJoints(c, m);
  // Bodies must form a tree from ground; report the first problem with its line.
  calcJointTree(c.model);
}

}  // namespace kinesim::osim
