// Allocation-free forward kinematics straight from a ModelDescription, for
// inner loops that pose a model thousands of times a second (inverse
// kinematics): body transforms in ground as functions of the coordinate
// values, and their first derivatives with respect to each coordinate.
//
// It evaluates the same transforms Simbody's mobilizers do (X_GB = X_GP ·
// X_PF · X_FM(q) · X_BM⁻¹, section 1.6 of the OpenSim reference; a reversed
// joint uses X_FM(q)⁻¹), without building a Simbody state. Every joint type
// is expressed as a CustomJoint spatial transform (three rotation axes and
// three translation axes, each driven by a function of the coordinates), so
// one code path serves them all; Ball and Free joints use Euler angles as
// OpenSim sets them. tests/core/kinematics/fast_kinematics_test.cpp checks it
// against Simbody (positions and Jacobians, 1e-12) so the two cannot drift.
//
// Not thread-safe: an evaluator holds its last pose. Use one per thread.
#pragma once

#include <array>
#include <vector>

#include <SimTKcommon.h>

#include "core/functions/function.h"
#include "core/model/model_description.h"

namespace kinesim {

class FastKinematics {
 public:
  // Throws kinesim::Error (from calcJointTree) if the bodies do not form a
  // tree rooted at ground.
  explicit FastKinematics(const ModelDescription& model);

  int getNumBodies() const { return static_cast<int>(bodyTransforms_.size()); }
  int getNumCoordinates() const { return numCoordinates_; }

  // Poses the model at q (getNumCoordinates() values, model coordinate order).
  // With derivatives, also computes for every coordinate c the motion it
  // gives its joint's outboard side: ∂x/∂q_c = v0_c + w_c × x for any point x
  // (in ground) fixed on a body the coordinate moves.
  void calcPose(const double* q, bool withDerivatives);

  const SimTK::Transform& getBodyTransform(int body) const { return bodyTransforms_[body]; }
  SimTK::Vec3 findStationLocation(int body, const SimTK::Vec3& stationInBody) const {
    return bodyTransforms_[body] * stationInBody;
  }

  // Valid after calcPose(q, true).
  const SimTK::Vec3& getAngularDerivative(int coordinate) const { return angular_[coordinate]; }
  const SimTK::Vec3& getLinearDerivative(int coordinate) const { return linear_[coordinate]; }
  // ∂x/∂q_c for a point x in ground fixed on `body`; zero unless the
  // coordinate moves the body.
  SimTK::Vec3 calcStationDerivative(int coordinate, const SimTK::Vec3& pointInGround) const {
    return linear_[coordinate] + SimTK::cross(angular_[coordinate], pointInGround);
  }
  // The coordinates that move a body: those of its joint and of every joint
  // between it and ground (tree order, ground side first).
  const std::vector<int>& getCoordinatesMovingBody(int body) const {
    return bodyCoordinates_[body];
  }
  // Writes the 3 x getNumCoordinates() matrix ∂x/∂q (column-major: column c
  // at dxdq[3c]) for the station; columns of coordinates that do not move the
  // body are zero. Valid after calcPose(q, true).
  void calcStationJacobian(int body, const SimTK::Vec3& stationInBody, double* dxdq) const;

 private:
  // One axis of a spatial transform: s = slope * q + offset for a linear
  // function of one coordinate (every fixed-layout joint and most
  // CustomJoint axes), or s = f(args) for any other function.
  struct Axis {
    SimTK::UnitVec3 direction{1, 0, 0};
    bool used = false;  // false: s is always 0
    bool linear = true;
    int linearCoordinate = -1;  // model index; -1 with linear: constant offset
    int linearSlot = -1;        // its joint-local slot
    double slope = 0;
    double offset = 0;
    FunctionPtr function;
    std::vector<int> arguments;       // model coordinate indices
    std::vector<int> argumentSlots;   // the same as joint-local slots
  };
  struct Joint {
    int inboardBody = 0;
    int outboardBody = 0;
    bool reversed = false;
    SimTK::Transform X_inF;      // mobilizer F frame in the inboard body
    SimTK::Transform X_Mout;     // outboard body in the mobilizer M frame (X_BM⁻¹)
    std::array<Axis, 6> axes;    // rotation1..3, translation1..3
    std::vector<int> coordinates;  // model indices, mobilizer order (slots)
  };

  void addJoint(const ModelDescription& model, int jointIndex, bool reversed, int inboard,
                int outboard);
  // X_FM(q) of the joint as defined (not reversed) and, if asked, the
  // angular and linear velocity columns (in F, at M's origin) per slot.
  void calcJointTransform(const Joint& joint, const double* q, bool withDerivatives,
                          SimTK::Transform& X_FM, SimTK::Vec3* w, SimTK::Vec3* v) const;

  int numCoordinates_ = 0;
  std::vector<Joint> joints_;  // tree order
  std::vector<SimTK::Transform> bodyTransforms_;
  std::vector<std::vector<int>> bodyCoordinates_;
  std::vector<SimTK::Vec3> angular_;
  std::vector<SimTK::Vec3> linear_;
};

}  // namespace kinesim
