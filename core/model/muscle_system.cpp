#include "core/model/muscle_system.h"

#include "core/kinematics/kinematics.h"
#include "core/model/model.h"
#include "core/muscles/geometry_path.h"

namespace kinesim {

namespace {

using ZDotCache = SimTK::Value<std::vector<double>>;

std::vector<double>& updZDotCache(const MuscleSystemData& data, const SimTK::State& s) {
  return ZDotCache::downcast(s.updCacheEntry(data.subsystem, data.zdotCache)).upd();
}

// Holds the muscle states (a, l_M per simulated muscle) and sets their
// derivatives from what the muscle forces computed at the Dynamics stage.
class MuscleStateGuts : public SimTK::Subsystem::Guts {
 public:
  explicit MuscleStateGuts(MuscleSystemData& data) : Guts("Muscle states", "1"), data_(&data) {}
  Guts* cloneImpl() const override { return new MuscleStateGuts(*this); }

  int realizeSubsystemTopologyImpl(SimTK::State& s) const override {
    const ModelDescription& m = data_->model->getDescription();
    const int n = static_cast<int>(data_->muscleActuator.size());
    SimTK::Vector z(2 * n);
    for (int slot = 0; slot < n; ++slot) {
      const MuscleDescription& md =
          m.muscles[data_->actuators[data_->muscleActuator[slot]].descriptionIndex];
      z[2 * slot] = md.defaultActivation;
      z[2 * slot + 1] = md.defaultFiberLength;
    }
    s.allocateZ(getMySubsystemIndex(), z);
    data_->zdotCache = s.allocateCacheEntry(getMySubsystemIndex(), SimTK::Stage::Topology,
                                            new ZDotCache(std::vector<double>(2 * n, 0.0)));
    return 0;
  }

  int realizeSubsystemAccelerationImpl(const SimTK::State& s) const override {
    SimTK::Vector& zdot = s.updZDot(getMySubsystemIndex());
    const std::vector<double>& computed = updZDotCache(*data_, s);
    const SimTK::GeneralForceSubsystem& forces = data_->model->getForces();
    for (size_t slot = 0; slot < data_->muscleActuator.size(); ++slot) {
      const ActuatorInfo& a = data_->actuators[data_->muscleActuator[slot]];
      const bool on = !forces.isForceDisabled(s, a.force);
      zdot[2 * slot] = on ? computed[2 * slot] : 0.0;
      zdot[2 * slot + 1] = on ? computed[2 * slot + 1] : 0.0;
    }
    return 0;
  }

 private:
  MuscleSystemData* data_;
};

class ThelenMuscleForce : public SimTK::Force::Custom::Implementation {
 public:
  ThelenMuscleForce(const MuscleSystemData& data, int actuator)
      : data_(&data), actuator_(actuator) {}

  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                 SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector& mobilityForces) const override {
    const ActuatorInfo& a = data_->actuators[actuator_];
    const Model& model = *data_->model;
    const MuscleDescription& md = model.getDescription().muscles[a.descriptionIndex];
    const Thelen2003Muscle& muscle = data_->thelen[a.muscleSlot];
    const SimTK::Vector& z = s.getZ(data_->subsystem);
    const double activation = z[2 * a.muscleSlot];
    const double fiberLength = z[2 * a.muscleSlot + 1];
    // The path (and its wraps) is computed once for length, speed and forces.
    thread_local PathWorkspace ws;
    calcActivePathPoints(model, s, md.path, ws);
    const double length = calcPathLength(ws.points);
    const double speed = calcComputedPathLengtheningSpeed(model, s, md.path, ws);
    Thelen2003Muscle::Dynamics dyn;
    muscle.calcDynamics(activation, fiberLength, length, speed, dyn);
    addInComputedPathForces(model, s, md.path, dyn.tendonForce, bodyForces, mobilityForces, ws);
    std::vector<double>& zdot = updZDotCache(*data_, s);
    const double excitation = data_->getControl(actuator_, s.getTime());
    zdot[2 * a.muscleSlot] = muscle.calcActivationDerivative(excitation, activation);
    zdot[2 * a.muscleSlot + 1] = dyn.fiberVelocity;
  }
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }

 private:
  const MuscleSystemData* data_;
  int actuator_;
};

class CoordinateActuatorForce : public SimTK::Force::Custom::Implementation {
 public:
  CoordinateActuatorForce(const MuscleSystemData& data, int actuator)
      : data_(&data), actuator_(actuator) {}
  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>&,
                 SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector& mobilityForces) const override {
    const ActuatorInfo& a = data_->actuators[actuator_];
    const CoordinateActuatorDescription& d =
        data_->model->getDescription().coordinateActuators[a.descriptionIndex];
    mobilityForces[data_->model->getCoordinateUIndex(d.coordinate)] +=
        data_->getControl(actuator_, s.getTime()) * d.optimalForce;
  }
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }

 private:
  const MuscleSystemData* data_;
  int actuator_;
};

class PathActuatorForce : public SimTK::Force::Custom::Implementation {
 public:
  PathActuatorForce(const MuscleSystemData& data, int actuator)
      : data_(&data), actuator_(actuator) {}
  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                 SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector& mobilityForces) const override {
    const ActuatorInfo& a = data_->actuators[actuator_];
    const PathActuatorDescription& d =
        data_->model->getDescription().pathActuators[a.descriptionIndex];
    const double tension = data_->getControl(actuator_, s.getTime()) * d.optimalForce;
    thread_local PathWorkspace ws;
    addInPathForces(*data_->model, s, d.path, tension, bodyForces, mobilityForces, ws);
  }
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }

 private:
  const MuscleSystemData* data_;
  int actuator_;
};

}  // namespace

void addMuscleSystem(SimTK::MultibodySystem& system, SimTK::GeneralForceSubsystem& forces,
                     MuscleSystemData& data) {
  SimTK::Subsystem sub;
  sub.adoptSubsystemGuts(new MuscleStateGuts(data));
  data.subsystem = system.adoptSubsystem(sub);
  const ModelDescription& m = data.model->getDescription();
  for (size_t i = 0; i < data.actuators.size(); ++i) {
    ActuatorInfo& a = data.actuators[i];
    SimTK::Force::Custom::Implementation* impl = nullptr;
    bool applies = true;
    switch (a.kind) {
      case ActuatorKind::ThelenMuscle:
        impl = new ThelenMuscleForce(data, static_cast<int>(i));
        applies = m.muscles[a.descriptionIndex].appliesForce;
        break;
      case ActuatorKind::CoordinateActuator:
        impl = new CoordinateActuatorForce(data, static_cast<int>(i));
        applies = m.coordinateActuators[a.descriptionIndex].appliesForce;
        break;
      case ActuatorKind::PathActuator:
        impl = new PathActuatorForce(data, static_cast<int>(i));
        applies = m.pathActuators[a.descriptionIndex].appliesForce;
        break;
    }
    SimTK::Force::Custom force(forces, impl);
    force.setDisabledByDefault(!applies);
    a.force = force.getForceIndex();
  }
}

}  // namespace kinesim
