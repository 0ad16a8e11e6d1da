#include "tools/forward/tree_dynamics.h"

#include <algorithm>

#include "core/error.h"
#include "core/model/topology.h"

namespace kinesim {

namespace {

using SimTK::cross;
using SimTK::dot;
using SimTK::Vec3;

SimTK::Mat33 makeInertiaMatrix(const std::array<double, 6>& i) {
  // Ixx Iyy Izz Ixy Ixz Iyz.
  return SimTK::Mat33(i[0], i[3], i[4], i[3], i[1], i[5], i[4], i[5], i[2]);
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
      const SimTK::MassProperties mp =
          model.getMobilizedBody(static_cast<int>(b)).getBodyMassProperties(model.getDefaultState());
      body.mass = mp.getMass();
      body.massCenter = mp.getMassCenter();
      body.centralInertia = mp.calcCentralInertia().toMat33();
    } else if (d.mass > SimTK::SignificantReal) {  // massless bodies carry no inertia, as in Model
      body.mass = d.mass;
      body.massCenter = d.massCenter;
      body.centralInertia = makeInertiaMatrix(d.inertia);
    }
  }
  for (const JointTreeEntry& e : calcJointTree(m)) {
    const JointDescription& j = m.joints[e.joint];
    Joint joint;
    joint.inboard = e.inboardBody;
    joint.outboard = e.outboardBody;
    joint.X_PF = j.parentFrame.X_BF;
    joint.X_MB = ~j.childFrame.X_BF;
    if (j.type == JointType::Weld || (j.type == JointType::Custom && j.coordinates.empty())) {
      joint.weld = true;
    } else if (j.type == JointType::Pin || j.type == JointType::Slider) {
      Axis& a = joint.axes[j.type == JointType::Pin ? 0 : 3];
      a.direction = SimTK::UnitVec3(j.type == JointType::Pin ? Vec3(0, 0, 1) : Vec3(1, 0, 0));
      a.identity = true;
      a.numArguments = 1;
      a.arguments[0] = j.coordinates[0];
    } else {
      for (int k = 0; k < 6; ++k) {
        const TransformAxisDescription& d = j.spatialTransform[k];
        Axis& a = joint.axes[k];
        a.direction = SimTK::UnitVec3(d.axis);
        a.function = d.function;
        if (!a.function) continue;
        a.numArguments = std::min(static_cast<int>(d.coordinates.size()),
                                  a.function->getArgumentSize());
        for (int i = 0; i < a.numArguments; ++i) a.arguments[i] = d.coordinates[i];
      }
    }
    joints_.push_back(joint);
  }
  jw_.assign(bodies_.size() * std::max(ni_, 1), Vec3(0));
  jv_.assign(bodies_.size() * std::max(ni_, 1), Vec3(0));
  axisColumns_.assign(6 * std::max(ni_, 1), 0.0);
}

void TreeDynamics::evaluateAxis(const Axis& axis, const double* q, const double* qdot,
                                const double* qddotBias, const double* C, double& s, double& sdot,
                                double& sddot, double* sdotColumns) const {
  std::fill(sdotColumns, sdotColumns + ni_, 0.0);
  s = sdot = sddot = 0;
  if (axis.identity) {
    const int c = axis.arguments[0];
    s = q[c];
    sdot = qdot[c];
    sddot = qddotBias[c];
    for (int i = 0; i < ni_; ++i) sdotColumns[i] = C[c * ni_ + i];
    return;
  }
  if (!axis.function) return;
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
  for (const Joint& j : joints_) {
    const Body& P = bodies_[j.inboard];
    Body& B = bodies_[j.outboard];
    const Vec3* JwP = &jw_[j.inboard * ni_];
    const Vec3* JvP = &jv_[j.inboard * ni_];
    Vec3* JwB = &jw_[j.outboard * ni_];
    Vec3* JvB = &jv_[j.outboard * ni_];

    // The mobilizer's relative motion in F: X_FM, its velocity (ω, v of M's
    // origin), the acceleration at θ̈ = 0 and the velocity columns per θ̇_i.
    SimTK::Rotation R_FM;
    Vec3 p_FM(0), w_FM(0), v_FM(0), wdot_FM(0), vdot_FM(0);
    Vec3 wCol[32], vCol[32];
    const int nc = std::min(ni_, 32);
    for (int i = 0; i < nc; ++i) wCol[i] = vCol[i] = Vec3(0);
    if (!j.weld) {
      double s[6], sd[6], sdd[6];
      for (int k = 0; k < 6; ++k)
        evaluateAxis(j.axes[k], q, qdot, qddotBias, C, s[k], sd[k], sdd[k], cols + k * ni_);
      const SimTK::Rotation R0(s[0], j.axes[0].direction);
      const SimTK::Rotation R01 = R0 * SimTK::Rotation(s[1], j.axes[1].direction);
      R_FM = R01 * SimTK::Rotation(s[2], j.axes[2].direction);
      // Rotation axes as carried by the rotations before them, and their
      // rates.
      const Vec3 b0 = Vec3(j.axes[0].direction);
      const Vec3 b1 = R0 * Vec3(j.axes[1].direction);
      const Vec3 b2 = R01 * Vec3(j.axes[2].direction);
      const Vec3 w0 = b0 * sd[0];
      const Vec3 b1dot = cross(w0, b1);
      const Vec3 b2dot = cross(w0 + b1 * sd[1], b2);
      const Vec3 t3 = Vec3(j.axes[3].direction), t4 = Vec3(j.axes[4].direction),
                 t5 = Vec3(j.axes[5].direction);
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
    const SimTK::Rotation R_GF = P.R * j.X_PF.R();
    const Vec3 r_F = P.p + P.R * j.X_PF.p();
    const Vec3 r_M = r_F + R_GF * p_FM;
    const SimTK::Rotation R_GM = R_GF * R_FM;
    B.R = R_GM * j.X_MB.R();
    B.p = r_M + R_GM * j.X_MB.p();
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

void TreeDynamics::addInertialForces(const SimTK::Vec3& gravity, double* M, double* rhs) const {
  Vec3 Jc[32], IJw[32];
  const int nc = std::min(ni_, 32);
  for (size_t b = 1; b < bodies_.size(); ++b) {
    const Body& B = bodies_[b];
    if (B.mass == 0) continue;
    const Vec3* Jw = &jw_[b * ni_];
    const Vec3* Jv = &jv_[b * ni_];
    const Vec3 rho = B.R * B.massCenter;
    const Vec3 a_c = B.a + cross(B.alpha, rho) + cross(B.w, cross(B.w, rho));
    const SimTK::Mat33 I = B.R * B.centralInertia * ~B.R;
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

void TreeDynamics::addPointForce(int body, const SimTK::Vec3& x, const SimTK::Vec3& F,
                                 double* rhs) const {
  if (body == 0) return;
  const Vec3* Jw = &jw_[body * ni_];
  const Vec3* Jv = &jv_[body * ni_];
  const Vec3 r = x - bodies_[body].p;
  // F · (Jv + Jw × r) = F · Jv + Jw · (r × F).
  const Vec3 moment = cross(r, F);
  for (int i = 0; i < ni_; ++i) rhs[i] += dot(F, Jv[i]) + dot(Jw[i], moment);
}

}  // namespace kinesim
