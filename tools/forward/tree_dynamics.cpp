#include "tools/forward/tree_dynamics.h"

#include <algorithm>

#include "core/error.h"
#include "core/model/topology.h"

namespace kinesim {

namespace {

using fast::cross;
using fast::dot;
using fast::Mat33;
using fast::Vec3;

constexpr int kMaxColumns = 32;

Mat33 makeInertiaMatrix(const std::array<double, 6>& i) {
  // Ixx Iyy Izz Ixy Ixz Iyz.
  Mat33 r;
  const double m[9] = {i[0], i[3], i[4], i[3], i[1], i[5], i[4], i[5], i[2]};
  std::copy(m, m + 9, r.m);
  return r;
}

}  // namespace

std::string TreeDynamics::findUnsupportedReason(const ModelDescription& m) {
  for (const JointTreeEntry& e : calcJointTree(m)) {
    const JointDescription& j = m.joints[e.joint];
    if (e.reversed) return "the joint '" + j.name + "' is reversed (its child is nearer ground)";
    switch (j.type) {
      case JointType::Custom:
      case JointType::Weld:
      case JointType::Pin:
      case JointType::Slider:
        break;
      default:
        return "the joint '" + j.name + "' is a " + getJointTypeName(j.type) + " joint";
    }
    if (j.type == JointType::Custom)
      for (const TransformAxisDescription& a : j.spatialTransform)
        if (a.function && a.function->getArgumentSize() > 6)
          return "an axis of the joint '" + j.name + "' has a function of more than 6 arguments";
  }
  if (m.getNumFreeCoordinates() > kMaxColumns)
    return "it has more than " + std::to_string(kMaxColumns) + " free coordinates";
  return "";
}

TreeDynamics::TreeDynamics(const Model& model, int numIndependent, bool useBuiltInertia)
    : ni_(numIndependent) {
  const ModelDescription& m = model.getDescription();
  const std::string why = findUnsupportedReason(m);
  if (!why.empty()) throw Error(m.sourcePath + ": the tree is not supported: " + why + ".");
  bodies_.assign(m.bodies.size(), Body());
  for (size_t b = 1; b < m.bodies.size(); ++b) {
    Body& body = bodies_[b];
    const BodyDescription& d = m.bodies[b];
    if (useBuiltInertia) {
      const SimTK::MassProperties mp = model.getMobilizedBody(static_cast<int>(b))
                                           .getBodyMassProperties(model.getDefaultState());
      body.mass = mp.getMass();
      body.massCenter = Vec3(mp.getMassCenter());
      body.centralInertia = Mat33(mp.calcCentralInertia().toMat33());
    } else if (d.mass > SimTK::SignificantReal) {  // massless bodies carry no inertia, as in Model
      body.mass = d.mass;
      body.massCenter = Vec3(d.massCenter);
      body.centralInertia = makeInertiaMatrix(d.inertia);
    }
  }
  for (const JointTreeEntry& e : calcJointTree(m)) {
    const JointDescription& j = m.joints[e.joint];
    Joint joint;
    joint.inboard = e.inboardBody;
    joint.outboard = e.outboardBody;
    joint.X_PF = fast::Transform(j.parentFrame.X_BF);
    joint.X_MB = fast::Transform(~j.childFrame.X_BF);
    joint.identityR_PF = fast::isIdentity(joint.X_PF.R);
    joint.identityR_MB = fast::isIdentity(joint.X_MB.R);
    if (j.type == JointType::Weld || (j.type == JointType::Custom && j.coordinates.empty())) {
      joint.weld = true;
    } else if (j.type == JointType::Pin || j.type == JointType::Slider) {
      Axis& a = joint.axes[j.type == JointType::Pin ? 0 : 3];
      a.direction = j.type == JointType::Pin ? Vec3(0, 0, 1) : Vec3(1, 0, 0);
      a.linear = true;
      a.constant = false;
      a.numArguments = 1;
      a.arguments[0] = j.coordinates[0];
    } else {
      for (int k = 0; k < 6; ++k) {
        const TransformAxisDescription& d = j.spatialTransform[k];
        Axis& a = joint.axes[k];
        a.direction = Vec3(SimTK::Vec3(SimTK::UnitVec3(d.axis)));  // normalized as Simbody does
        a.function = d.function;
        if (!a.function) continue;
        a.numArguments =
            std::min(static_cast<int>(d.coordinates.size()), a.function->getArgumentSize());
        for (int i = 0; i < a.numArguments; ++i) a.arguments[i] = d.coordinates[i];
        a.constant = a.numArguments == 0;
        const double zeros[6] = {0, 0, 0, 0, 0, 0};
        if (a.constant) a.value = a.function->calcValue(zeros);
        if (a.numArguments == 1 && a.function->getTypeName() == "LinearFunction") {
          // The usual CustomJoint axis: no function calls in the inner loop.
          const int first = 0;
          a.linear = true;
          a.slope = a.function->calcPartialDerivative(&first, 1, zeros);
          a.offset = a.function->calcValue(zeros);
        }
      }
    }
    joint.coordinates = j.coordinates;
    joint.locked = !joint.weld;
    for (int c : j.coordinates) joint.locked = joint.locked && m.coordinates[c].locked;
    joint.cachedQ.assign(j.coordinates.size(), 0.0);
    joints_.push_back(joint);
    // A body moves if its joint has a coordinate that is not locked, or its
    // inboard body moves.
    bool moves = bodies_[e.inboardBody].moves;
    for (int c : j.coordinates) moves = moves || !m.coordinates[c].locked;
    bodies_[e.outboardBody].moves = moves;
  }
  const size_t n = std::max(ni_, 1);
  jw_.assign(bodies_.size() * n, Vec3());
  jv_.assign(bodies_.size() * n, Vec3());
  axisColumns_.assign(6 * n, 0.0);
}

void TreeDynamics::evaluateAxis(const Axis& axis, const double* q, const double* qdot,
                                const double* qddotBias, const double* C, double& s, double& sdot,
                                double& sddot, double* sdotColumns) const {
  std::fill(sdotColumns, sdotColumns + ni_, 0.0);
  sdot = sddot = 0;
  if (axis.constant) {
    s = axis.value;
    return;
  }
  if (axis.linear) {
    const int c = axis.arguments[0];
    s = axis.slope * q[c] + axis.offset;
    sdot = axis.slope * qdot[c];
    sddot = axis.slope * qddotBias[c];
    for (int i = 0; i < ni_; ++i) sdotColumns[i] = axis.slope * C[c * ni_ + i];
    return;
  }
  double x[6] = {0, 0, 0, 0, 0, 0};
  const int na = axis.numArguments;
  for (int k = 0; k < na; ++k) x[k] = q[axis.arguments[k]];
  s = axis.function->calcValue(x);
  for (int k = 0; k < na; ++k) {
    const int ck = axis.arguments[k];
    const double dk = axis.function->calcPartialDerivative(&k, 1, x);
    sdot += dk * qdot[ck];
    sddot += dk * qddotBias[ck];
    for (int i = 0; i < ni_; ++i) sdotColumns[i] += dk * C[ck * ni_ + i];
    for (int l = 0; l < na; ++l) {
      const int kl[2] = {k, l};
      sddot += axis.function->calcPartialDerivative(kl, 2, x) * qdot[ck] * qdot[axis.arguments[l]];
    }
  }
}

void TreeDynamics::calcKinematics(const double* q, const double* qdot, const double* qddotBias,
                                  const double* C) {
  double* cols = axisColumns_.data();
  const int nc = ni_;
  Vec3 wCol[kMaxColumns], vCol[kMaxColumns];
  for (const Joint& j : joints_) {
    const Body& P = bodies_[j.inboard];
    Body& B = bodies_[j.outboard];
    const Vec3* JwP = &jw_[j.inboard * ni_];
    const Vec3* JvP = &jv_[j.inboard * ni_];
    Vec3* JwB = &jw_[j.outboard * ni_];
    Vec3* JvB = &jv_[j.outboard * ni_];

    // The mobilizer's relative motion in F: X_FM, its velocity (ω, v of M's
    // origin), the acceleration at θ̈ = 0 and the velocity columns per θ̇_i.
    Mat33 R_FM;
    Vec3 p_FM, w_FM, v_FM, wdot_FM, vdot_FM;
    for (int i = 0; i < nc; ++i) wCol[i] = vCol[i] = Vec3();
    if (j.locked) {
      // Constant X_FM: recomputed only if a locked value changed. A body
      // fixed to a body at rest is at rest too: nothing to do once done.
      bool same = j.cached;
      for (size_t k = 0; same && k < j.coordinates.size(); ++k)
        same = j.cachedQ[k] == q[j.coordinates[k]];
      if (same && !B.moves) continue;
      if (!same) {
        double s[6], sd[6], sdd[6];
        for (int k = 0; k < 6; ++k)
          evaluateAxis(j.axes[k], q, qdot, qddotBias, C, s[k], sd[k], sdd[k], cols + k * ni_);
        j.cachedR_FM = fast::rotationAbout(j.axes[0].direction, s[0]) *
                       fast::rotationAbout(j.axes[1].direction, s[1]) *
                       fast::rotationAbout(j.axes[2].direction, s[2]);
        j.cachedP_FM =
            s[3] * j.axes[3].direction + s[4] * j.axes[4].direction + s[5] * j.axes[5].direction;
        for (size_t k = 0; k < j.coordinates.size(); ++k) j.cachedQ[k] = q[j.coordinates[k]];
        j.cached = true;
      }
      R_FM = j.cachedR_FM;
      p_FM = j.cachedP_FM;
    } else if (!j.weld) {
      double s[6], sd[6], sdd[6];
      for (int k = 0; k < 6; ++k)
        evaluateAxis(j.axes[k], q, qdot, qddotBias, C, s[k], sd[k], sdd[k], cols + k * ni_);
      // Zero angles (the usual second and third rotation) cost nothing.
      const Mat33 R0 = fast::rotationAbout(j.axes[0].direction, s[0]);
      const Mat33 R01 = s[1] == 0 ? R0 : R0 * fast::rotationAbout(j.axes[1].direction, s[1]);
      R_FM = s[2] == 0 ? R01 : R01 * fast::rotationAbout(j.axes[2].direction, s[2]);
      // Rotation axes as carried by the rotations before them, and their
      // rates.
      const Vec3 b0 = j.axes[0].direction;
      const Vec3 b1 = R0 * j.axes[1].direction;
      const Vec3 b2 = R01 * j.axes[2].direction;
      const Vec3 w0 = b0 * sd[0];
      const Vec3 b1dot = cross(w0, b1);
      const Vec3 b2dot = cross(w0 + b1 * sd[1], b2);
      const Vec3& t3 = j.axes[3].direction;
      const Vec3& t4 = j.axes[4].direction;
      const Vec3& t5 = j.axes[5].direction;
      p_FM = s[3] * t3 + s[4] * t4 + s[5] * t5;
      w_FM = w0 + b1 * sd[1] + b2 * sd[2];
      v_FM = t3 * sd[3] + t4 * sd[4] + t5 * sd[5];
      wdot_FM = b1dot * sd[1] + b2dot * sd[2] + b0 * sdd[0] + b1 * sdd[1] + b2 * sdd[2];
      vdot_FM = t3 * sdd[3] + t4 * sdd[4] + t5 * sdd[5];
      for (int i = 0; i < nc; ++i) {
        wCol[i] = b0 * cols[i] + b1 * cols[ni_ + i] + b2 * cols[2 * ni_ + i];
        vCol[i] = t3 * cols[3 * ni_ + i] + t4 * cols[4 * ni_ + i] + t5 * cols[5 * ni_ + i];
      }
    }

    // Into ground: F is fixed on the inboard body P, M on the outboard B.
    const Mat33 R_GF = j.identityR_PF ? P.R : P.R * j.X_PF.R;
    const Vec3 r_F = P.p + P.R * j.X_PF.p;
    const Vec3 r_M = r_F + R_GF * p_FM;
    const Mat33 R_GM = R_GF * R_FM;
    B.R = j.identityR_MB ? R_GM : R_GM * j.X_MB.R;
    B.p = r_M + R_GM * j.X_MB.p;
    const Vec3 wRel = R_GF * w_FM;
    const Vec3 vRel = R_GF * v_FM;
    const Vec3 d = r_M - P.p;  // P's origin to M's origin
    const Vec3 e = B.p - r_M;  // M's origin to B's origin
    B.w = P.w + wRel;
    const Vec3 v_M = P.v + cross(P.w, d) + vRel;
    B.v = v_M + cross(B.w, e);
    B.alpha = P.alpha + R_GF * wdot_FM + cross(P.w, wRel);
    const Vec3 a_M = P.a + cross(P.alpha, d) + cross(P.w, cross(P.w, d)) + 2.0 * cross(P.w, vRel) +
                     R_GF * vdot_FM;
    B.a = a_M + cross(B.alpha, e) + cross(B.w, cross(B.w, e));
    for (int i = 0; i < nc; ++i) {
      JwB[i] = JwP[i] + R_GF * wCol[i];
      JvB[i] = JvP[i] + cross(JwP[i], d) + R_GF * vCol[i] + cross(JwB[i], e);
    }
  }
}

void TreeDynamics::addInertialForces(const SimTK::Vec3& gravityVec, double* M, double* rhs) const {
  const Vec3 gravity(gravityVec);
  Vec3 Jc[kMaxColumns], IJw[kMaxColumns];
  const int nc = ni_;
  for (size_t b = 1; b < bodies_.size(); ++b) {
    const Body& B = bodies_[b];
    if (B.mass == 0 || !B.moves) continue;  // a body at rest adds nothing
    const Vec3* Jw = &jw_[b * ni_];
    const Vec3* Jv = &jv_[b * ni_];
    const Vec3 rho = B.R * B.massCenter;
    const Vec3 a_c = B.a + cross(B.alpha, rho) + cross(B.w, cross(B.w, rho));
    const Mat33 I = B.R * B.centralInertia * transpose(B.R);
    const Vec3 f = B.mass * (gravity - a_c);
    const Vec3 tau = -(I * B.alpha + cross(B.w, I * B.w));
    for (int i = 0; i < nc; ++i) {
      Jc[i] = Jv[i] + cross(Jw[i], rho);
      IJw[i] = I * Jw[i];
      rhs[i] += dot(Jc[i], f) + dot(Jw[i], tau);
    }
    for (int i = 0; i < nc; ++i)
      for (int k = 0; k < nc; ++k)
        M[i * ni_ + k] += B.mass * dot(Jc[i], Jc[k]) + dot(Jw[i], IJw[k]);
  }
}

void TreeDynamics::addPointForce(int body, const Vec3& x, const Vec3& F, double* rhs) const {
  if (body == 0) return;
  const Vec3* Jw = &jw_[body * ni_];
  const Vec3* Jv = &jv_[body * ni_];
  // F · (Jv + Jw × r) = F · Jv + Jw · (r × F).
  const Vec3 moment = cross(x - bodies_[body].p, F);
  for (int i = 0; i < ni_; ++i) rhs[i] += dot(F, Jv[i]) + dot(Jw[i], moment);
}

void TreeDynamics::addBodyTorque(int body, const Vec3& T, double* rhs) const {
  if (body == 0) return;
  const Vec3* Jw = &jw_[body * ni_];
  for (int i = 0; i < ni_; ++i) rhs[i] += dot(Jw[i], T);
}

}  // namespace kinesim
