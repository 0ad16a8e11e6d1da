// The Simbody system built from a ModelDescription: one MobilizedBody per
// joint (built out from ground), lock and prescribed-motion constraints per
// coordinate, one CoordinateCoupler per enforced coupler, and gravity.
// Coordinates keep the description's order; this class maps them to Simbody's
// q and u indices.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Simbody.h>

#include "core/model/model_description.h"
#include "core/model/muscle_system.h"
#include "core/model/topology.h"

namespace kinesim {

struct ModelBuildOptions {
  // Build CustomJoints with Simbody's own FunctionBased mobilizer (what
  // OpenSim uses) instead of our faster SpatialTransformMobilizer. Both give
  // the same kinematics; tests use this to prove it.
  bool useSimbodyFunctionBased = false;
};

class Model {
 public:
  // Builds and realizes the topology. Throws kinesim::Error with the file and
  // line of the element that cannot be built.
  explicit Model(ModelDescription description, const ModelBuildOptions& options = {});
  ~Model();
  Model(const Model&) = delete;
  Model& operator=(const Model&) = delete;

  const ModelDescription& getDescription() const { return description_; }
  const std::string& getName() const { return description_.name; }

  const SimTK::MultibodySystem& getSystem() const { return *system_; }
  SimTK::MultibodySystem& updSystem() { return *system_; }
  const SimTK::SimbodyMatterSubsystem& getMatter() const { return *matter_; }
  SimTK::SimbodyMatterSubsystem& updMatter() { return *matter_; }
  SimTK::GeneralForceSubsystem& updForces() { return *forces_; }
  const SimTK::GeneralForceSubsystem& getForces() const { return *forces_; }

  int getNumBodies() const { return static_cast<int>(description_.bodies.size()); }
  int getNumCoordinates() const { return static_cast<int>(description_.coordinates.size()); }
  int getNumMarkers() const { return static_cast<int>(description_.markers.size()); }
  int getNumMuscles() const { return static_cast<int>(description_.muscles.size()); }

  // Simbody handles for bodies (index 0 is ground) and coordinates.
  SimTK::MobilizedBodyIndex getMobilizedBodyIndex(int body) const { return bodyMobod_[body]; }
  const SimTK::MobilizedBody& getMobilizedBody(int body) const {
    return matter_->getMobilizedBody(bodyMobod_[body]);
  }
  SimTK::MobilizedBodyIndex getCoordinateMobilizedBodyIndex(int c) const {
    return coordinates_[c].mobod;
  }
  SimTK::MobilizerQIndex getCoordinateMobilizerQIndex(int c) const {
    return coordinates_[c].mobilizerQ;
  }
  // Indices into the system's q and u vectors (valid for every state of this
  // system; the tree has no quaternions, so q and u line up).
  SimTK::QIndex getCoordinateQIndex(int c) const { return coordinates_[c].q; }
  SimTK::UIndex getCoordinateUIndex(int c) const { return coordinates_[c].u; }
  // The coordinate held by system q index i, or -1.
  int findCoordinateForQIndex(int q) const;

  // Coordinates in multibody-tree order (OpenSim's order for ID output).
  const std::vector<int>& getCoordinatesInTreeOrder() const { return treeOrderCoordinates_; }
  const std::vector<JointTreeEntry>& getJointTree() const { return tree_; }

  // The lock constraint of a coordinate (enabled when locked), the coupler
  // constraint of description coupler k (invalid if not enforced) and the
  // prescribed-motion constraint (invalid if none).
  SimTK::ConstraintIndex getLockConstraintIndex(int c) const { return coordinates_[c].lock; }
  SimTK::ConstraintIndex getCouplerConstraintIndex(int k) const { return couplers_[k]; }
  SimTK::ConstraintIndex getPrescribedConstraintIndex(int c) const {
    return coordinates_[c].prescribed;
  }
  bool hasConstraints() const;

  // The state OpenSim starts from (section 3.7): default q and u, locks on at
  // their default values, then dependent coordinates assembled onto the
  // constraints with every free coordinate kept at its default. Realized to
  // Position. Copy it to work on.
  const SimTK::State& getDefaultState() const { return defaultState_; }

  SimTK::ForceIndex getGravityForceIndex() const { return gravityIndex_; }

  // ForceSet members the Simbody system applies (see ModelDescription::
  // forceSet): Thelen2003 muscles, coordinate and path actuators. A member
  // that is described but not simulated (e.g. a Millard muscle) must not be
  // silently dropped by a tool: check isForceSimulated and report it.
  bool isForceSimulated(const std::string& name) const;
  // Disables or enables a simulated ForceSet member in a state (Instance
  // stage). Throws kinesim::Error for a name that is not simulated.
  void setForceEnabled(SimTK::State& s, const std::string& name, bool enabled) const;

  // Actuators (simulated muscles, coordinate and path actuators) in ForceSet
  // order; their controls come from the control function (0 without one).
  int getNumActuators() const { return static_cast<int>(muscleData_->actuators.size()); }
  const ActuatorInfo& getActuator(int a) const { return muscleData_->actuators[a]; }
  int findActuator(const std::string& name) const;
  // Not thread-safe with a running simulation of this model: set it first.
  void setControlFunction(ControlFunction controls) { muscleData_->controls = std::move(controls); }
  double getControl(int actuator, double t) const { return muscleData_->getControl(actuator, t); }

  // Simulated muscles and their two states (in the state's z).
  bool isMuscleSimulated(int muscle) const { return muscleSlot_[muscle] >= 0; }
  double getActivation(const SimTK::State& s, int muscle) const;
  void setActivation(SimTK::State& s, int muscle, double activation) const;
  double getFiberLength(const SimTK::State& s, int muscle) const;
  void setFiberLength(SimTK::State& s, int muscle, double fiberLength) const;
  const Thelen2003Muscle& getThelenMuscle(int muscle) const {
    return muscleData_->thelen[muscleSlot_[muscle]];
  }
  // The muscle's lengths, velocities and forces at a state (realizes it to
  // Velocity).
  void calcMuscleDynamics(const SimTK::State& s, int muscle, Thelen2003Muscle::Dynamics& out) const;
  // Sets each force-applying muscle's fiber length to its equilibrium with
  // the tendon at the state's activation, q and u (OpenSim's
  // equilibrateMuscles). Tries every muscle, then throws the first error.
  void equilibrateMuscles(SimTK::State& s) const;
  SimTK::SubsystemIndex getMuscleSubsystemIndex() const { return muscleData_->subsystem; }

 private:
  struct CoordinateMap {
    SimTK::MobilizedBodyIndex mobod;
    SimTK::MobilizerQIndex mobilizerQ;
    SimTK::QIndex q;
    SimTK::UIndex u;
    SimTK::ConstraintIndex lock;
    SimTK::ConstraintIndex prescribed;
  };

  void buildMobilizedBodies();
  void buildConstraints();
  void buildActuators();
  void initializeDefaultState();

  ModelDescription description_;
  ModelBuildOptions options_;
  std::unique_ptr<SimTK::MultibodySystem> system_;
  // Handles to subsystems the system owns.
  std::unique_ptr<SimTK::SimbodyMatterSubsystem> matter_;
  std::unique_ptr<SimTK::GeneralForceSubsystem> forces_;
  SimTK::ForceIndex gravityIndex_;
  std::vector<JointTreeEntry> tree_;
  std::vector<SimTK::MobilizedBodyIndex> bodyMobod_;
  std::vector<CoordinateMap> coordinates_;
  std::vector<SimTK::ConstraintIndex> couplers_;
  std::vector<int> treeOrderCoordinates_;
  std::vector<int> qToCoordinate_;
  std::vector<std::pair<std::string, SimTK::ForceIndex>> simulatedForces_;
  std::unique_ptr<MuscleSystemData> muscleData_;
  std::vector<int> muscleSlot_;  // description muscle -> z slot, -1 if not simulated
  SimTK::State defaultState_;
};

// Loads an .osim file into a built model (see readOsim for the options).
struct OsimReadOptions;
std::unique_ptr<Model> loadModel(const std::string& path);
std::unique_ptr<Model> loadModel(const std::string& path, const OsimReadOptions& options);

}  // namespace kinesim
