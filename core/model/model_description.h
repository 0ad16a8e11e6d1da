// The plain description of a model, as read from an .osim file: bodies,
// joints, coordinates, constraints, markers, muscles and their paths. It is
// data only; core/model/model.h builds the Simbody system from it. The GUI
// edits a description and rebuilds the system from it.
//
// Units are SI (m, kg, rad, N, s) throughout. Index 0 of `bodies` is ground.
#pragma once

#include <array>
#include <string>
#include <vector>

#include <SimTKcommon.h>

#include "core/functions/function.h"

namespace kinesim {

// Whether a coordinate is an angle, a length or something else; decides the
// degree conversion of files and the _moment/_force suffix of ID output.
enum class MotionType { Rotational, Translational, Coupled };
const char* getMotionTypeName(MotionType type);

// A frame resolved to the body it is fixed on.
struct FrameRef {
  int body = 0;           // index into ModelDescription::bodies (0 = ground)
  SimTK::Transform X_BF;  // the frame in that body
  std::string path;       // the path as written in the file, for messages
};

enum class GeometryShape { Mesh, Brick, Sphere, Cylinder, Ellipsoid };

// Display geometry attached to a frame.
struct GeometryDescription {
  std::string name;
  GeometryShape shape = GeometryShape::Mesh;
  FrameRef frame;
  std::string meshFile;      // as named in the model
  std::string resolvedPath;  // where it was found ("" if not found)
  SimTK::Vec3 scaleFactors{1, 1, 1};
  SimTK::Vec3 color{1, 1, 1};
  double opacity = 1;
  SimTK::Vec3 dimensions{0};  // half-lengths (Brick), radius (Sphere: x), ...
};

struct BodyDescription {
  std::string name;
  double mass = 0;
  SimTK::Vec3 massCenter{0};
  // Ixx Iyy Izz Ixy Ixz Iyz about the mass center, in body axes.
  std::array<double, 6> inertia{};
  std::vector<GeometryDescription> geometry;
  int xmlLine = 0;
  std::string getPath() const { return name == "ground" ? "/ground" : "/bodyset/" + name; }
};

struct CoordinateDescription {
  std::string name;
  int joint = -1;  // index into ModelDescription::joints
  MotionType motionType = MotionType::Rotational;
  double defaultValue = 0;
  double defaultSpeed = 0;
  double rangeMin = -10;
  double rangeMax = 10;
  bool clamped = false;
  bool locked = false;
  bool prescribed = false;
  FunctionPtr prescribedFunction;  // of time
  bool freeToSatisfyConstraints = false;
  int xmlLine = 0;
};

// One axis of a CustomJoint's SpatialTransform.
struct TransformAxisDescription {
  std::vector<int> coordinates;  // model coordinate indices, the function's arguments in order
  SimTK::Vec3 axis{0, 0, 1};     // in the parent offset frame, not normalized
  FunctionPtr function;          // null means Constant 0
};

enum class JointType { Custom, Weld, Pin, Slider, Universal, Gimbal, Ball, Free, Planar };
const char* getJointTypeName(JointType type);

struct JointDescription {
  std::string name;
  JointType type = JointType::Custom;
  FrameRef parentFrame;  // F, on the parent body
  FrameRef childFrame;   // M, on the child body
  // Model coordinate indices of this joint, in mobilizer order.
  std::vector<int> coordinates;
  // rotation1..3 then translation1..3 (CustomJoint only).
  std::array<TransformAxisDescription, 6> spatialTransform;
  int xmlLine = 0;
  int getParentBody() const { return parentFrame.body; }
  int getChildBody() const { return childFrame.body; }
};

// q_dep = scale * f(q_ind...).
struct CouplerDescription {
  std::string name;
  bool enforced = true;
  FunctionPtr function;
  std::vector<int> independentCoordinates;
  int dependentCoordinate = -1;
  double scaleFactor = 1;
  int xmlLine = 0;
};

struct MarkerDescription {
  std::string name;
  FrameRef frame;
  SimTK::Vec3 location{0};  // in `frame`
  bool fixed = false;
  // The location in the frame's base body (X_BF * location).
  SimTK::Vec3 getLocationInBody() const { return frame.X_BF * location; }
};

enum class PathPointType { Fixed, Conditional, Moving };

struct PathPointDescription {
  std::string name;
  PathPointType type = PathPointType::Fixed;
  FrameRef frame;
  SimTK::Vec3 location{0};  // in `frame` (Fixed, Conditional)
  // Conditional: active when rangeMin - 1e-5 <= q <= rangeMax + 1e-5.
  int coordinate = -1;
  double rangeMin = 0;
  double rangeMax = 0;
  // Moving: location = (fx(qx), fy(qy), fz(qz)), q clamped to its range.
  std::array<FunctionPtr, 3> locationFunctions;
  std::array<int, 3> locationCoordinates{-1, -1, -1};
};

enum class WrapType { Cylinder, Sphere, Ellipsoid, Torus };

struct WrapObjectDescription {
  std::string name;
  WrapType type = WrapType::Cylinder;
  int body = 0;
  bool active = true;
  SimTK::Vec3 xyzBodyRotation{0};  // body-fixed X-Y-Z
  SimTK::Vec3 translation{0};
  std::string quadrant = "all";
  double radius = 0.05;
  double length = 1.0;
  SimTK::Vec3 dimensions{0};  // ellipsoid semi-axes
  double innerRadius = 0;
  double outerRadius = 0;
  SimTK::Transform getTransformInBody() const;
};

struct PathWrapDescription {
  std::string wrapObjectName;
  int wrapObject = -1;  // index into ModelDescription::wrapObjects
  std::string method = "hybrid";
  int rangeBegin = -1;  // 1-based path point indices; -1 = whole path
  int rangeEnd = -1;
};

struct GeometryPathDescription {
  std::vector<PathPointDescription> points;
  std::vector<PathWrapDescription> wraps;
  SimTK::Vec3 color{0.8, 0.1, 0.1};
};

enum class MuscleModel { Thelen2003, Millard2012Equilibrium };
const char* getMuscleModelName(MuscleModel model);

// Thelen2003Muscle properties, with OpenSim's defaults.
struct ThelenParameters {
  double fmaxTendonStrain = 0.04;
  double fmaxMuscleStrain = 0.6;
  double kShapeActive = 0.45;
  double kShapePassive = 5.0;
  double af = 0.25;
  double flen = 1.4;
  double fvLinearExtrapThreshold = 0.95;
  double maximumPennationAngle = 1.4706289056333368;  // acos(0.1)
  double activationTimeConstant = 0.015;
  double deactivationTimeConstant = 0.050;
  double minimumActivation = 0.01;
};

// Millard2012EquilibriumMuscle properties, with OpenSim's defaults (the
// curves' own parameters are kept as their defaults; description only).
struct MillardParameters {
  double fiberDamping = 0.1;
  double defaultActivation = 0.05;
  double activationTimeConstant = 0.01;
  double deactivationTimeConstant = 0.04;
  double minimumActivation = 0.01;
  double maximumPennationAngle = 1.4706289056333368;
  bool ignoreTendonCompliance = false;
  bool ignoreActivationDynamics = false;
};

struct MuscleDescription {
  std::string name;
  MuscleModel model = MuscleModel::Thelen2003;
  bool appliesForce = true;
  double minControl = 0.01;
  double maxControl = 1;
  GeometryPathDescription path;
  double optimalForce = 1;
  double maxIsometricForce = 1000;
  double optimalFiberLength = 0.1;
  double tendonSlackLength = 0.2;
  double pennationAngleAtOptimal = 0;
  double maxContractionVelocity = 10;
  bool ignoreTendonCompliance = false;
  bool ignoreActivationDynamics = false;
  double defaultActivation = 0.05;
  double defaultFiberLength = 0.1;
  ThelenParameters thelen;
  MillardParameters millard;
  int xmlLine = 0;
  std::string getPath() const { return "/forceset/" + name; }
};

// Generalized force = control * optimalForce on one coordinate.
struct CoordinateActuatorDescription {
  std::string name;
  int coordinate = -1;
  double optimalForce = 1;
  double minControl = -SimTK::Infinity;
  double maxControl = SimTK::Infinity;
  bool appliesForce = true;
  int xmlLine = 0;
};

// A path actuator: tension = control * optimalForce along its path.
struct PathActuatorDescription {
  std::string name;
  GeometryPathDescription path;
  double optimalForce = 1;
  double minControl = -SimTK::Infinity;
  double maxControl = SimTK::Infinity;
  bool appliesForce = true;
  int xmlLine = 0;
};

// A passive spring along a path: tension = stiffness * max(0, L - resting)
// * (1 + dissipation * dL/dt).
struct PathSpringDescription {
  std::string name;
  GeometryPathDescription path;
  double restingLength = 0;
  double stiffness = 0;
  double dissipation = 0;
  bool appliesForce = true;
  int xmlLine = 0;
};

// OpenSim's CoordinateLimitForce: smooth springs beyond two limits plus
// damping near them. Values as in the file: for a rotational coordinate the
// limits and transition are in degrees and the stiffnesses per degree.
struct CoordinateLimitForceDescription {
  std::string name;
  int coordinate = -1;
  double upperStiffness = 1;
  double upperLimit = 0;
  double lowerStiffness = 1;
  double lowerLimit = 0;
  double damping = 0.001;
  double transition = 0.1;
  bool computeDissipationEnergy = false;
  bool appliesForce = true;
  int xmlLine = 0;
};

// A ForceSet member as listed in the file (any type), for exclusion by name,
// type or group (ID's forces_to_exclude).
struct ForceEntry {
  std::string name;
  std::string typeName;  // element name, e.g. "Thelen2003Muscle"
  bool isMuscle = false;
  bool isActuator = false;  // muscles, coordinate and path actuators
};

// A named group of ForceSet members (<groups><ObjectGroup>).
struct ForceGroup {
  std::string name;
  std::vector<std::string> members;
};

// A component present in the file that Kinesim does not model. Reported in
// a warning; the model is "not fully loaded" if any exist.
struct UnsupportedComponent {
  std::string typeName;  // the element name, e.g. "HuntCrossleyForce"
  std::string name;      // its name attribute
  int xmlLine = 0;
  bool affectsDynamics = true;  // false for display/analysis-only components
};

struct ModelDescription {
  std::string name;
  std::string sourcePath;  // the .osim file
  int fileVersion = 0;     // OpenSimDocument Version
  SimTK::Vec3 gravity{0, -9.80665, 0};
  std::string credits;
  std::string publications;
  std::string lengthUnits = "meters";
  std::string forceUnits = "N";

  std::vector<BodyDescription> bodies;  // [0] is ground
  std::vector<JointDescription> joints;
  // CoordinateSet order: joint order, then the joint's own order.
  std::vector<CoordinateDescription> coordinates;
  std::vector<CouplerDescription> couplers;
  std::vector<MarkerDescription> markers;
  std::vector<WrapObjectDescription> wrapObjects;
  std::vector<MuscleDescription> muscles;
  std::vector<CoordinateActuatorDescription> coordinateActuators;
  std::vector<PathActuatorDescription> pathActuators;
  std::vector<PathSpringDescription> pathSprings;
  std::vector<CoordinateLimitForceDescription> coordinateLimitForces;
  std::vector<ForceEntry> forceSet;  // every ForceSet member, in file order
  std::vector<ForceGroup> forceGroups;
  std::vector<UnsupportedComponent> unsupported;

  // -1 if absent.
  int findBody(const std::string& name) const;
  int findJoint(const std::string& name) const;
  int findCoordinate(const std::string& name) const;
  int findMarker(const std::string& name) const;
  int findMuscle(const std::string& name) const;
  int findWrapObject(const std::string& name) const;

  // "/jointset/<joint>/<coordinate>".
  std::string getCoordinatePath(int coordinate) const;
  // The coordinate is the dependent of an enforced coupler, or free to satisfy
  // constraints (OpenSim's Coordinate::isDependent).
  bool isDependent(int coordinate) const;
  // Not locked, not prescribed and not dependent: a degree of freedom.
  bool isFree(int coordinate) const;
  int getNumFreeCoordinates() const;
  int getNumMeshesFound() const;
  int getNumMeshes() const;
  // True if every component that affects the model's kinematics or dynamics
  // is described (analysis-only components such as probes may be missing;
  // they are still reported in warnings).
  bool isFullyLoaded() const;
  // OpenSim's number of state variables: 2 per coordinate, 2 per muscle.
  int getNumOpenSimStateVariables() const;
  // Independent states: 2 per free coordinate, 2 per muscle.
  int getNumIndependentStates() const;
};

}  // namespace kinesim
