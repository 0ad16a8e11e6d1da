// Test helpers (header only: the suite compiles *_test.cpp files): tiny
// Simbody pendulums, and the OdeSystem adapter the forward dynamics tool will
// use (derivatives by realizing to Acceleration, projection onto the
// constraints after each step).
#pragma once

#include <Simbody.h>

#include <cmath>

#include "core/cvode/ode_system.h"

namespace kinesim::cvode::test {

constexpr double kGravity = 9.81;
constexpr double kStartAngle = 1.0;  // rad from hanging straight down

// A point mass of 1 kg on a massless 1 m arm, either on a Pin joint, or free
// in space (Translation) held by a Rod constraint: the same motion.
class Pendulum {
 public:
  explicit Pendulum(bool useRodConstraint)
      : rod_(useRodConstraint),
        matter_(system_),
        forces_(system_),
        gravity_(forces_, matter_, -SimTK::YAxis, kGravity) {
    const SimTK::Body::Rigid pointMass(SimTK::MassProperties(1, SimTK::Vec3(0), SimTK::Inertia(0)));
    if (rod_) {
      bob_ = SimTK::MobilizedBody::Translation(matter_.Ground(), SimTK::Transform(), pointMass,
                                               SimTK::Transform());
      SimTK::Constraint::Rod(matter_.Ground(), bob_, 1.0);
    } else {
      // The pin sits 1 m above the mass, so the angle is measured from the
      // downward vertical.
      bob_ = SimTK::MobilizedBody::Pin(matter_.Ground(), SimTK::Transform(), pointMass,
                                       SimTK::Transform(SimTK::Vec3(0, 1, 0)));
    }
    system_.realizeTopology();
  }

  const SimTK::MultibodySystem& getSystem() const { return system_; }

  SimTK::State makeInitialState() const {
    SimTK::State state = system_.getDefaultState();
    if (rod_) {
      bob_.setQToFitTranslation(state,
                                SimTK::Vec3(std::sin(kStartAngle), -std::cos(kStartAngle), 0));
    } else {
      bob_.setOneQ(state, 0, kStartAngle);
    }
    system_.realize(state, SimTK::Stage::Position);
    return state;
  }

  // Of a state realized to Position.
  double getAngle(const SimTK::State& state) const {
    const SimTK::Vec3 r = bob_.getBodyOriginLocation(state);
    return std::atan2(r[0], -r[1]);
  }
  double getConstraintError(const SimTK::State& state) const {
    return std::abs(bob_.getBodyOriginLocation(state).norm() - 1);
  }
  // Realizes a copy to Dynamics, which potential energy needs.
  double getEnergy(SimTK::State state) const {
    system_.realize(state, SimTK::Stage::Dynamics);
    return system_.calcEnergy(state);
  }

 private:
  bool rod_;
  SimTK::MultibodySystem system_;
  SimTK::SimbodyMatterSubsystem matter_;
  SimTK::GeneralForceSubsystem forces_;
  SimTK::Force::Gravity gravity_;
  SimTK::MobilizedBody bob_;
};

class SimbodyOde : public OdeSystem {
 public:
  SimbodyOde(const SimTK::MultibodySystem& system, const SimTK::State& state,
             double projectionAccuracy)
      : system_(system), state_(state), projectionAccuracy_(projectionAccuracy) {}

  int getSize() const override { return state_.getNY(); }

  bool calcDerivative(double t, const double* y, double* ydot) override {
    load(t, y);
    system_.realize(state_, SimTK::Stage::Acceleration);
    const SimTK::Vector& yDot = state_.getYDot();
    for (int i = 0; i < yDot.size(); ++i) ydot[i] = yDot[i];
    return true;
  }

  // Simbody's project() leaves a state that already meets the accuracy alone,
  // so CVODE restarts only when the drift became large enough to correct.
  StepAction handleStep(double t, double* y) override {
    load(t, y);
    system_.project(state_, projectionAccuracy_);
    const SimTK::Vector& projected = state_.getY();
    bool changed = false;
    for (int i = 0; i < projected.size(); ++i) {
      if (projected[i] != y[i]) {
        y[i] = projected[i];
        changed = true;
      }
    }
    if (changed) ++projections;
    system_.realize(state_, SimTK::Stage::Position);
    return changed ? StepAction::Modified : StepAction::Continue;
  }

  const SimTK::State& getState() const { return state_; }
  long projections = 0;

 private:
  void load(double t, const double* y) {
    state_.setTime(t);
    SimTK::Vector& stateY = state_.updY();
    for (int i = 0; i < stateY.size(); ++i) stateY[i] = y[i];
  }

  const SimTK::MultibodySystem& system_;
  SimTK::State state_;
  double projectionAccuracy_;
};

}  // namespace kinesim::cvode::test
