// The parts of the Simbody system that make muscles and actuators act: a
// subsystem holding each simulated muscle's two states (activation, fiber
// length) in the State's z, and one Force::Custom per actuator so tools can
// enable and disable them one by one (ID's forces_to_exclude). Private to
// core/model; Model exposes what tools need.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <Simbody.h>

#include "core/model/model_description.h"
#include "core/muscles/thelen2003_muscle.h"

namespace kinesim {

class Model;

// An actuator's control at a time: (actuator index, t) -> control.
using ControlFunction = std::function<double(int actuator, double time)>;

enum class ActuatorKind { ThelenMuscle, CoordinateActuator, PathActuator };

struct ActuatorInfo {
  std::string name;
  ActuatorKind kind = ActuatorKind::ThelenMuscle;
  int descriptionIndex = -1;  // into muscles / coordinateActuators / pathActuators
  int muscleSlot = -1;        // simulated muscles: index of its two z's / 2
  SimTK::ForceIndex force;
};

// Shared by the subsystem and the force elements; owned by the Model.
struct MuscleSystemData {
  const Model* model = nullptr;
  std::vector<ActuatorInfo> actuators;   // ForceSet order
  std::vector<int> muscleActuator;       // slot -> actuator index
  std::vector<Thelen2003Muscle> thelen;  // slot -> muscle model
  SimTK::SubsystemIndex subsystem;
  mutable SimTK::CacheEntryIndex zdotCache;  // std::vector<double>, 2 per slot
  ControlFunction controls;                  // null: every control is 0
  double getControl(int actuator, double t) const { return controls ? controls(actuator, t) : 0.0; }
};

// Adds the muscle-state subsystem and the actuator forces to the system.
// Call before realizeTopology.
void addMuscleSystem(SimTK::MultibodySystem& system, SimTK::GeneralForceSubsystem& forces,
                     MuscleSystemData& data);

}  // namespace kinesim
