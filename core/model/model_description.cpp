#include "core/model/model_description.h"

namespace kinesim {

const char* getMotionTypeName(MotionType type) {
  switch (type) {
    case MotionType::Rotational:
      return "rotational";
    case MotionType::Translational:
      return "translational";
    case MotionType::Coupled:
      return "coupled";
  }
  return "rotational";
}

const char* getJointTypeName(JointType type) {
  switch (type) {
    case JointType::Custom:
      return "CustomJoint";
    case JointType::Weld:
      return "WeldJoint";
    case JointType::Pin:
      return "PinJoint";
    case JointType::Slider:
      return "SliderJoint";
    case JointType::Universal:
      return "UniversalJoint";
    case JointType::Gimbal:
      return "GimbalJoint";
    case JointType::Ball:
      return "BallJoint";
    case JointType::Free:
      return "FreeJoint";
    case JointType::Planar:
      return "PlanarJoint";
  }
  return "CustomJoint";
}

const char* getMuscleModelName(MuscleModel model) {
  switch (model) {
    case MuscleModel::Thelen2003:
      return "Thelen2003Muscle";
    case MuscleModel::Millard2012Equilibrium:
      return "Millard2012EquilibriumMuscle";
  }
  return "Thelen2003Muscle";
}

SimTK::Transform WrapObjectDescription::getTransformInBody() const {
  SimTK::Rotation R;
  R.setRotationToBodyFixedXYZ(xyzBodyRotation);
  return SimTK::Transform(R, translation);
}

namespace {
template <class T>
int findByName(const std::vector<T>& items, const std::string& name) {
  for (size_t i = 0; i < items.size(); ++i)
    if (items[i].name == name) return static_cast<int>(i);
  return -1;
}
}  // namespace

int ModelDescription::findBody(const std::string& n) const { return findByName(bodies, n); }
int ModelDescription::findJoint(const std::string& n) const { return findByName(joints, n); }
int ModelDescription::findCoordinate(const std::string& n) const {
  return findByName(coordinates, n);
}
int ModelDescription::findMarker(const std::string& n) const { return findByName(markers, n); }
int ModelDescription::findMuscle(const std::string& n) const { return findByName(muscles, n); }
int ModelDescription::findWrapObject(const std::string& n) const {
  return findByName(wrapObjects, n);
}

std::string ModelDescription::getCoordinatePath(int c) const {
  const CoordinateDescription& cd = coordinates[c];
  return "/jointset/" + joints[cd.joint].name + "/" + cd.name;
}

bool ModelDescription::isDependent(int c) const {
  if (coordinates[c].freeToSatisfyConstraints) return true;
  for (const CouplerDescription& k : couplers)
    if (k.enforced && k.dependentCoordinate == c) return true;
  return false;
}

bool ModelDescription::isFree(int c) const {
  const CoordinateDescription& cd = coordinates[c];
  return !cd.locked && !(cd.prescribed && cd.prescribedFunction) && !isDependent(c);
}

int ModelDescription::getNumFreeCoordinates() const {
  int n = 0;
  for (int c = 0; c < static_cast<int>(coordinates.size()); ++c) n += isFree(c) ? 1 : 0;
  return n;
}

int ModelDescription::getNumMeshes() const {
  int n = 0;
  for (const BodyDescription& b : bodies)
    for (const GeometryDescription& g : b.geometry) n += g.shape == GeometryShape::Mesh ? 1 : 0;
  return n;
}

int ModelDescription::getNumMeshesFound() const {
  int n = 0;
  for (const BodyDescription& b : bodies)
    for (const GeometryDescription& g : b.geometry)
      n += (g.shape == GeometryShape::Mesh && !g.resolvedPath.empty()) ? 1 : 0;
  return n;
}

bool ModelDescription::isFullyLoaded() const {
  for (const UnsupportedComponent& u : unsupported)
    if (u.affectsDynamics) return false;
  return true;
}

int ModelDescription::getNumOpenSimStateVariables() const {
  return 2 * static_cast<int>(coordinates.size()) + 2 * static_cast<int>(muscles.size());
}

int ModelDescription::getNumIndependentStates() const {
  return 2 * getNumFreeCoordinates() + 2 * static_cast<int>(muscles.size());
}

}  // namespace kinesim
