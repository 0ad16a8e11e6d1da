// Rigid-body dynamics of the model's tree in the free coordinates θ alone
// (ForwardFormulation::Independent). Given the full coordinates as functions
// of θ (coordinate_elimination.h: q, q̇ = C θ̇ and the bias b of q̈), it
// propagates from ground, joint by joint, each body's pose, its spatial
// velocity, the Jacobian of that velocity with respect to θ̇, and its
// acceleration at θ̈ = 0. The equations of motion in θ are then
//
//   M(θ) θ̈ = Σ_bodies Jcᵀ m (g − a_c) + Jωᵀ (−I α − ω × I ω) + Jᵀ F_applied,
//   M = Σ_bodies m Jcᵀ Jc + Jωᵀ I Jω,
//
// the constraint-free form of what Simbody solves with Lagrange multipliers
// (c is the mass center, a_c and α the accelerations at θ̈ = 0, I the
// central inertia in ground).
//
// Joints are OpenSim's CustomJoint spatial transform (three body-fixed
// rotations, then three translations in the parent frame, each a function
// of the joint's coordinates), as core/model/spatial_transform_mobilizer.h
// defines it for Simbody, plus Weld, Pin and Slider. Mass properties are the
// file's, as OpenSim's release build uses them (Debian's Simbody had to
// change invalid ones; see core/model/model.cpp), unless asked to use the
// built model's.
//
// Allocation-free after construction. Not thread-safe: it holds the last
// kinematics.
#pragma once

#include <string>
#include <vector>

#include <Simbody.h>

#include "core/kinematics/fast_math.h"
#include "core/model/model.h"

namespace kinesim {

class TreeDynamics {
 public:
  // Why this model's tree is not supported ("" if it is): reversed joints,
  // joint types other than CustomJoint, Weld, Pin and Slider.
  static std::string findUnsupportedReason(const ModelDescription& model);

  // numIndependent is the size of θ. With useBuiltInertia, the mass
  // properties are those of `model`'s Simbody bodies (for comparing with
  // Simbody), else the file's.
  TreeDynamics(const Model& model, int numIndependent, bool useBuiltInertia = false);

  int getNumBodies() const { return static_cast<int>(bodies_.size()); }
  int getNumIndependent() const { return ni_; }

  // Poses, velocities, Jacobians and bias accelerations of every body from
  // full coordinates q, speeds qdot, the q̈ bias and C (row-major,
  // coordinates x θ), as CoordinateElimination gives them.
  void calcKinematics(const double* q, const double* qdot, const double* qddotBias,
                      const double* C);

  // Adds the mass matrix (ni x ni, row-major) to M and the generalized
  // inertial and gravity forces to rhs.
  void addInertialForces(const SimTK::Vec3& gravity, double* M, double* rhs) const;

  // Body kinematics in ground (body 0 is ground).
  const fast::Mat33& getRotation(int body) const { return bodies_[body].R; }
  const fast::Vec3& getOrigin(int body) const { return bodies_[body].p; }
  fast::Vec3 findStationLocation(int body, const fast::Vec3& inBody) const {
    return bodies_[body].p + bodies_[body].R * inBody;
  }
  // Velocity of the point at x (ground) fixed on the body.
  fast::Vec3 calcStationVelocity(int body, const fast::Vec3& x) const {
    return bodies_[body].v + fast::cross(bodies_[body].w, x - bodies_[body].p);
  }
  // Adds the generalized force of force F (ground) applied at the point x
  // (ground) fixed on the body: rhs_i += F · ∂x/∂θ_i.
  void addPointForce(int body, const fast::Vec3& x, const fast::Vec3& F, double* rhs) const;
  // Adds the generalized force of the torque T (ground) on the body:
  // rhs_i += T · ∂ω/∂θ̇_i.
  void addBodyTorque(int body, const fast::Vec3& T, double* rhs) const;

 private:
  struct Axis {
    fast::Vec3 direction{1, 0, 0};  // unit
    FunctionPtr function;           // null: the constant 0
    bool constant = true;           // s never changes (null or Constant): s = value
    double value = 0;
    int numArguments = 0;                         // arguments the function reads
    int arguments[6] = {-1, -1, -1, -1, -1, -1};  // model coordinate indices
    bool linear = false;  // s = slope * q[arguments[0]] + offset (Pin, Slider,
    double slope = 1;     // and a CustomJoint axis's LinearFunction of one coordinate)
    double offset = 0;
  };
  struct Joint {
    int inboard = 0;
    int outboard = 0;
    fast::Transform X_PF;       // F in the inboard body
    fast::Transform X_MB;       // the outboard body in M (X_BM⁻¹)
    bool identityR_PF = false;  // OpenSim's offset frames are often unrotated
    bool identityR_MB = false;
    Axis axes[6];
    bool weld = false;
    // Every coordinate of the joint is locked: X_FM is constant (kept from
    // the last q it was computed for) and the joint adds no motion.
    bool locked = false;
    std::vector<int> coordinates;
    mutable std::vector<double> cachedQ;
    mutable bool cached = false;
    mutable fast::Mat33 cachedR_FM;
    mutable fast::Vec3 cachedP_FM;
  };
  struct Body {
    double mass = 0;
    bool moves = false;          // some free or coupled coordinate moves it
    fast::Vec3 massCenter;       // in the body
    fast::Mat33 centralInertia;  // about the mass center, body axes
    fast::Mat33 R;               // R_GB
    fast::Vec3 p, w, v;          // origin, angular velocity, origin velocity
    fast::Vec3 alpha, a;         // accelerations at θ̈ = 0
  };

  void evaluateAxis(const Axis& axis, const double* q, const double* qdot, const double* qddotBias,
                    const double* C, double& s, double& sdot, double& sddot,
                    double* sdotColumns) const;

  int ni_ = 0;
  std::vector<Joint> joints_;  // tree order
  std::vector<Body> bodies_;   // description order, [0] ground
  // Per body, ni Jacobian columns: angular and origin-linear velocity per
  // unit θ̇_i.
  std::vector<fast::Vec3> jw_, jv_;
  mutable std::vector<double> axisColumns_;  // 6 x ni scratch
};

}  // namespace kinesim
