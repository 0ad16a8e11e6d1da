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
// Hot-loop accessors use the plain types of fast_math.h; the SimTK-typed ones
// convert. Not thread-safe: an evaluator holds its last pose. Use one per
// thread.
#pragma once

#include <array>
#include <vector>

#include <SimTKcommon.h>

#include "core/functions/function.h"
#include "core/kinematics/fast_math.h"
#include "core/model/model_description.h"

namespace kinesim {

class FastKinematics {
 public:
  // Throws kinesim::Error (from calcJointTree) if the bodies do not form a
  // tree rooted at ground.
  explicit FastKinematics(const ModelDescription& model);

  int getNumBodies() const { return static_cast<int>(bodyPoses_.size()); }
  int getNumCoordinates() const { return numCoordinates_; }

  // Poses the model at q (getNumCoordinates() values, model coordinate order).
  // With derivatives (order >= 1), also computes for every coordinate c the
  // motion it gives its joint's outboard side: ∂x/∂q_c = v0_c + w_c × x for
  // any point x (in ground) fixed on a body the coordinate moves. Order 2 adds
  // what second derivatives need (see calcStationSecondDerivative).
  void calcPose(const double* q, int derivativeOrder);
  void calcPose(const double* q, bool withDerivatives) { calcPose(q, withDerivatives ? 1 : 0); }

  SimTK::Transform getBodyTransform(int body) const { return bodyPoses_[body].toSimTK(); }
  const fast::Transform& getBodyPose(int body) const { return bodyPoses_[body]; }
  SimTK::Vec3 findStationLocation(int body, const SimTK::Vec3& stationInBody) const {
    return (bodyPoses_[body] * fast::Vec3(stationInBody)).toSimTK();
  }
  fast::Vec3 findStationLocation(int body, const fast::Vec3& stationInBody) const {
    return bodyPoses_[body] * stationInBody;
  }

  // Valid after calcPose(q, 1 or 2).
  const fast::Vec3& getAngularDerivative(int coordinate) const { return angular_[coordinate]; }
  const fast::Vec3& getLinearDerivative(int coordinate) const { return linear_[coordinate]; }
  // ∂x/∂q_c for a point x in ground fixed on a body the coordinate moves
  // (zero meaning otherwise).
  fast::Vec3 calcStationDerivative(int coordinate, const fast::Vec3& pointInGround) const {
    return linear_[coordinate] + fast::cross(angular_[coordinate], pointInGround);
  }
  // The coordinates that move a body: those of its joint and of every joint
  // between it and ground (tree order, ground side first).
  const std::vector<int>& getCoordinatesMovingBody(int body) const {
    return bodyCoordinates_[body];
  }
  // Writes the 3 x getNumCoordinates() matrix ∂x/∂q (column-major: column c
  // at dxdq[3c]) for the station; columns of coordinates that do not move the
  // body are zero. Valid after calcPose(q, 1 or 2).
  void calcStationJacobian(int body, const SimTK::Vec3& stationInBody, double* dxdq) const;

  // Second derivatives (valid after calcPose(q, 2)). For a point x in ground
  // fixed on a body both coordinates move:
  // - c's joint strictly inboard of d's: ∂²x/∂q_c∂q_d = w_c × ∂x/∂q_d (q_c
  //   carries d's joint rigidly);
  // - both of one joint J, r = x − o_J (o_J its M frame's origin):
  //   ∂²x/∂q_c∂q_d = A_cd × r + w_c × (w_d × r) + P_cd, with A_cd = ∂w_c/∂q_d
  //   and P_cd the rate of change of M's origin velocity (joint-local, from
  //   the axis functions' first and second derivatives);
  // - otherwise 0.
  fast::Vec3 calcStationSecondDerivative(int c, int d, const fast::Vec3& pointInGround) const;
  SimTK::Vec3 calcStationSecondDerivative(int c, int d, const SimTK::Vec3& pointInGround) const {
    return calcStationSecondDerivative(c, d, fast::Vec3(pointInGround)).toSimTK();
  }

  // The joint tree, for callers that aggregate over it (IK's Hessian).
  int getNumJoints() const { return static_cast<int>(joints_.size()); }
  int getJointParent(int joint) const { return joints_[joint].parentJoint; }  // -1: on ground
  int getJointOutboardBody(int joint) const { return joints_[joint].outboardBody; }
  const std::vector<int>& getJointCoordinates(int joint) const {
    return joints_[joint].coordinates;
  }
  int getBodyJoint(int body) const { return bodyJoint_[body]; }  // -1 for ground
  int getCoordinateJoint(int coordinate) const { return coordinateJoint_[coordinate]; }
  int getCoordinateSlot(int coordinate) const { return coordinateSlot_[coordinate]; }
  // o_J: the origin of the joint's M frame in ground (after calcPose).
  const fast::Vec3& getJointOrigin(int joint) const { return jointOrigins_[joint]; }
  // A_cd and P_cd above for two coordinates of one joint (in ground).
  const fast::Vec3& getJointAngularSecondDerivative(int c, int d) const {
    return jointAngular2_[coordinateJoint_[c]][6 * coordinateSlot_[c] + coordinateSlot_[d]];
  }
  const fast::Vec3& getJointLinearSecondDerivative(int c, int d) const {
    return jointLinear2_[coordinateJoint_[c]][6 * coordinateSlot_[c] + coordinateSlot_[d]];
  }
  // True if joint a lies between joint b and ground (a != b).
  bool isJointInboardOf(int a, int b) const { return jointInboard_[a * joints_.size() + b]; }

 private:
  // One axis of a spatial transform: s = slope * q + offset for a linear
  // function of one coordinate (every fixed-layout joint and most
  // CustomJoint axes), or s = f(args) for any other function.
  struct Axis {
    fast::Vec3 direction{1, 0, 0};  // unit
    bool used = false;              // false: s is always 0
    bool linear = true;
    int linearCoordinate = -1;  // model index; -1 with linear: constant offset
    int linearSlot = -1;        // its joint-local slot
    double slope = 0;
    double offset = 0;
    FunctionPtr function;
    std::vector<int> arguments;      // model coordinate indices
    std::vector<int> argumentSlots;  // the same as joint-local slots
  };
  struct Joint {
    int parentJoint = -1;
    int inboardBody = 0;
    int outboardBody = 0;
    bool reversed = false;
    fast::Transform X_inF;         // mobilizer F frame in the inboard body
    fast::Transform X_Mout;        // outboard body in the mobilizer M frame (X_BM⁻¹)
    std::array<Axis, 6> axes;      // rotation1..3, translation1..3
    std::vector<int> coordinates;  // model indices, mobilizer order (slots)
  };

  // Per-slot rates of a joint in its F frame: angular velocity columns w,
  // M-origin velocity columns v, and (order 2) their derivatives
  // dw[6k+l] = ∂w_k/∂q_l, dv[6k+l] = ∂v_k/∂q_l.
  struct JointRates {
    fast::Vec3 w[6], v[6];
    fast::Vec3 dw[36], dv[36];
  };

  void addJoint(const ModelDescription& model, int jointIndex, bool reversed, int inboard,
                int outboard);
  // X_FM(q) of the joint as defined (not reversed) and its rates up to the
  // given order.
  void calcJointTransform(const Joint& joint, const double* q, int order, fast::Transform& X_FM,
                          JointRates& rates) const;
  // The mobilizer's transform (inverted for a reversed joint) and rates.
  void calcMobilizerTransform(const Joint& joint, const double* q, int order, fast::Transform& X,
                              JointRates& rates);

  int numCoordinates_ = 0;
  std::vector<Joint> joints_;  // tree order
  std::vector<fast::Transform> bodyPoses_;
  std::vector<std::vector<int>> bodyCoordinates_;
  std::vector<fast::Vec3> angular_;
  std::vector<fast::Vec3> linear_;
  std::vector<int> bodyJoint_;
  std::vector<int> coordinateJoint_;
  std::vector<int> coordinateSlot_;
  std::vector<char> jointInboard_;  // joints x joints
  std::vector<fast::Vec3> jointOrigins_;
  std::vector<std::array<fast::Vec3, 36>> jointAngular2_;
  std::vector<std::array<fast::Vec3, 36>> jointLinear2_;
  JointRates rates_, ratesPlus_, ratesMinus_;  // workspace
  std::vector<double> qWork_;                  // finite differences of reversed joints
};

}  // namespace kinesim
