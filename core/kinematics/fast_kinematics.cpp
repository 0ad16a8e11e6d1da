#include "core/kinematics/fast_kinematics.h"

#include <algorithm>

#include "core/error.h"
#include "core/model/topology.h"

namespace kinesim {

namespace {

const fast::Vec3 kX(1, 0, 0), kY(0, 1, 0), kZ(0, 0, 1);

// The axes of a fixed-layout joint as a spatial transform: which of the six
// axes each mobilizer coordinate drives, and the axis direction. Simbody's
// Pin turns about Z, its Slider moves along X, Universal is body-fixed X-Y,
// Gimbal and (with Euler angles) Ball are body-fixed X-Y-Z, Free adds a
// translation in F, Planar is Z plus X-Y translation.
struct FixedAxis {
  int axis;  // 0..2 rotation, 3..5 translation
  fast::Vec3 direction;
};

std::vector<FixedAxis> getFixedLayout(JointType type) {
  switch (type) {
    case JointType::Pin:
      return {{0, kZ}};
    case JointType::Slider:
      return {{3, kX}};
    case JointType::Universal:
      return {{0, kX}, {1, kY}};
    case JointType::Gimbal:
    case JointType::Ball:
      return {{0, kX}, {1, kY}, {2, kZ}};
    case JointType::Free:
      return {{0, kX}, {1, kY}, {2, kZ}, {3, kX}, {4, kY}, {5, kZ}};
    case JointType::Planar:
      return {{0, kZ}, {3, kX}, {4, kY}};
    case JointType::Weld:
    case JointType::Custom:
      break;
  }
  return {};
}

bool isLinearOfOne(const FunctionPtr& f, size_t numCoordinates) {
  return f && numCoordinates == 1 && f->getTypeName() == "LinearFunction" &&
         f->getArgumentSize() == 1;
}

}  // namespace

FastKinematics::FastKinematics(const ModelDescription& model) {
  numCoordinates_ = static_cast<int>(model.coordinates.size());
  bodyPoses_.assign(model.bodies.size(), fast::Transform());
  bodyCoordinates_.assign(model.bodies.size(), {});
  bodyJoint_.assign(model.bodies.size(), -1);
  angular_.assign(numCoordinates_, fast::Vec3());
  linear_.assign(numCoordinates_, fast::Vec3());
  coordinateJoint_.assign(numCoordinates_, -1);
  coordinateSlot_.assign(numCoordinates_, -1);
  qWork_.assign(numCoordinates_, 0.0);
  for (const JointTreeEntry& e : calcJointTree(model))
    addJoint(model, e.joint, e.reversed, e.inboardBody, e.outboardBody);
  const size_t nj = joints_.size();
  jointInboard_.assign(nj * nj, 0);
  for (size_t b = 0; b < nj; ++b)
    for (int a = joints_[b].parentJoint; a >= 0; a = joints_[a].parentJoint)
      jointInboard_[a * nj + b] = 1;
  jointOrigins_.assign(nj, fast::Vec3());
  jointAngular2_.assign(nj, {});
  jointLinear2_.assign(nj, {});
}

void FastKinematics::addJoint(const ModelDescription& model, int jointIndex, bool reversed,
                              int inboard, int outboard) {
  const JointDescription& j = model.joints[jointIndex];
  Joint joint;
  joint.inboardBody = inboard;
  joint.outboardBody = outboard;
  joint.reversed = reversed;
  joint.parentJoint = bodyJoint_[inboard];
  const int index = static_cast<int>(joints_.size());
  bodyJoint_[outboard] = index;
  for (size_t k = 0; k < j.coordinates.size(); ++k) {
    coordinateJoint_[j.coordinates[k]] = index;
    coordinateSlot_[j.coordinates[k]] = static_cast<int>(k);
  }
  // As the Simbody builder does: a reversed joint has its child frame on the
  // inboard body.
  const FrameRef& inFrame = reversed ? j.childFrame : j.parentFrame;
  const FrameRef& outFrame = reversed ? j.parentFrame : j.childFrame;
  joint.X_inF = fast::Transform(inFrame.X_BF);
  joint.X_Mout = fast::inverse(fast::Transform(outFrame.X_BF));
  joint.coordinates = j.coordinates;
  if (joint.coordinates.size() > 6)
    throw Error(formatLocation(model.sourcePath, j.xmlLine) + ": the joint '" + j.name +
                "' has more than 6 coordinates.");
  auto slotOf = [&](int c) {
    const auto it = std::find(joint.coordinates.begin(), joint.coordinates.end(), c);
    return static_cast<int>(it - joint.coordinates.begin());
  };

  if (j.type == JointType::Custom) {
    // A CustomJoint without coordinates is built as a weld (see Model).
    if (!joint.coordinates.empty()) {
      for (int k = 0; k < 6; ++k) {
        const TransformAxisDescription& d = j.spatialTransform[k];
        Axis& a = joint.axes[k];
        const SimTK::UnitVec3 unit(d.axis);
        a.direction = fast::Vec3(unit[0], unit[1], unit[2]);
        if (!d.function) continue;
        if (d.function->getTypeName() == "Constant") {
          a.offset = d.function->calcValue(nullptr);
          a.used = a.offset != 0;
        } else if (isLinearOfOne(d.function, d.coordinates.size())) {
          const double zero = 0;
          const int first = 0;
          a.used = true;
          a.linearCoordinate = d.coordinates[0];
          a.linearSlot = slotOf(a.linearCoordinate);
          a.slope = d.function->calcPartialDerivative(&first, 1, &zero);
          a.offset = d.function->calcValue(&zero);
        } else {
          a.used = true;
          a.linear = false;
          a.function = d.function;
          a.arguments = d.coordinates;
          for (int c : d.coordinates) a.argumentSlots.push_back(slotOf(c));
        }
      }
    }
  } else {
    const std::vector<FixedAxis> layout = getFixedLayout(j.type);
    for (size_t k = 0; k < layout.size() && k < joint.coordinates.size(); ++k) {
      Axis& a = joint.axes[layout[k].axis];
      a.direction = layout[k].direction;
      a.used = true;
      a.linearCoordinate = joint.coordinates[k];
      a.linearSlot = static_cast<int>(k);
      a.slope = 1;
    }
  }

  bodyCoordinates_[outboard] = bodyCoordinates_[inboard];
  for (int c : joint.coordinates) bodyCoordinates_[outboard].push_back(c);
  joints_.push_back(std::move(joint));
}

void FastKinematics::calcJointTransform(const Joint& joint, const double* q, int order,
                                        fast::Transform& X_FM, JointRates& jr) const {
  const int n = static_cast<int>(joint.coordinates.size());
  if (order >= 1)
    for (int k = 0; k < n; ++k) jr.w[k] = jr.v[k] = fast::Vec3();
  if (order >= 2)
    for (int k = 0; k < n; ++k)
      for (int l = 0; l < n; ++l) jr.dw[6 * k + l] = jr.dv[6 * k + l] = fast::Vec3();
  fast::Mat33 R;  // identity
  bool rotated = false;
  fast::Vec3 p;
  double args[6];
  double ds[6];    // ∂s/∂q per slot
  double dds[36];  // ∂²s/∂q∂q per slot pair
  for (int i = 0; i < 6; ++i) {
    const Axis& a = joint.axes[i];
    if (!a.used) continue;
    double s;
    if (order >= 1) std::fill(ds, ds + n, 0.0);
    bool curved = false;  // any second derivative of s
    if (order >= 2 && !a.linear) {
      std::fill(dds, dds + 6 * n, 0.0);
      curved = true;
    }
    if (a.linear) {
      s = a.offset + (a.linearCoordinate >= 0 ? a.slope * q[a.linearCoordinate] : 0.0);
      if (order >= 1 && a.linearSlot >= 0) ds[a.linearSlot] = a.slope;
    } else {
      const int na = static_cast<int>(a.arguments.size());
      for (int k = 0; k < na; ++k) args[k] = q[a.arguments[k]];
      s = a.function->calcValue(args);
      for (int k = 0; order >= 1 && k < na; ++k) {
        ds[a.argumentSlots[k]] += a.function->calcPartialDerivative(&k, 1, args);
        for (int l = 0; order >= 2 && l < na; ++l) {
          const int kl[2] = {k, l};
          dds[6 * a.argumentSlots[k] + a.argumentSlots[l]] +=
              a.function->calcPartialDerivative(kl, 2, args);
        }
      }
    }
    if (i < 3) {
      // ω in F gains ṡ times the axis as carried by the earlier rotations;
      // that carried axis turns with the earlier axes' rates (w so far).
      const fast::Vec3 carried = rotated ? R * a.direction : a.direction;
      if (order >= 2) {
        for (int k = 0; k < n; ++k) {
          if (ds[k] != 0)
            for (int l = 0; l < n; ++l)
              if (!fast::isZero(jr.w[l])) jr.dw[6 * k + l] += ds[k] * fast::cross(jr.w[l], carried);
          if (curved)
            for (int l = 0; l < n; ++l)
              if (dds[6 * k + l] != 0) jr.dw[6 * k + l] += dds[6 * k + l] * carried;
        }
      }
      if (order >= 1)
        for (int k = 0; k < n; ++k)
          if (ds[k] != 0) jr.w[k] += ds[k] * carried;
      if (s != 0) {
        R = rotated ? R * fast::rotationAbout(a.direction, s) : fast::rotationAbout(a.direction, s);
        rotated = true;
      }
    } else {
      // Translations are along fixed axes of F.
      const fast::Vec3& axis = a.direction;
      p += s * axis;
      if (order >= 1)
        for (int k = 0; k < n; ++k)
          if (ds[k] != 0) jr.v[k] += ds[k] * axis;
      if (curved)
        for (int k = 0; k < n; ++k)
          for (int l = 0; l < n; ++l)
            if (dds[6 * k + l] != 0) jr.dv[6 * k + l] += dds[6 * k + l] * axis;
    }
  }
  X_FM = fast::Transform(R, p);
}

void FastKinematics::calcMobilizerTransform(const Joint& joint, const double* q, int order,
                                            fast::Transform& X, JointRates& jr) {
  if (!joint.reversed) {
    calcJointTransform(joint, q, order, X, jr);
    return;
  }
  // The mobilizer runs from the joint's child to its parent: X = X_FM⁻¹. Its
  // rates follow from d(Rᵀ) = -[Rᵀω]× Rᵀ and d(-Rᵀp) = Rᵀ(ω×p - v).
  const int n = static_cast<int>(joint.coordinates.size());
  fast::Transform X_FM;
  calcJointTransform(joint, q, order >= 1 ? 1 : 0, X_FM, jr);
  for (int k = 0; order >= 1 && k < n; ++k) {
    const fast::Vec3 wk = jr.w[k];
    jr.w[k] = -fast::multiplyTransposed(X_FM.R, wk);
    jr.v[k] = fast::multiplyTransposed(X_FM.R, fast::cross(wk, X_FM.p) - jr.v[k]);
  }
  X = fast::inverse(X_FM);
  if (order < 2) return;
  // Second derivatives of the inverse by central differences of its rates
  // (reversed joints are rare; accurate to ~1e-9, ample for a Hessian).
  const double h = 1e-5;
  std::copy(q, q + numCoordinates_, qWork_.begin());
  JointRates& plus = ratesPlus_;
  JointRates& minus = ratesMinus_;
  fast::Transform unused;
  for (int l = 0; l < n; ++l) {
    const int c = joint.coordinates[l];
    qWork_[c] = q[c] + h;
    calcMobilizerTransform(joint, qWork_.data(), 1, unused, plus);
    qWork_[c] = q[c] - h;
    calcMobilizerTransform(joint, qWork_.data(), 1, unused, minus);
    qWork_[c] = q[c];
    for (int k = 0; k < n; ++k) {
      jr.dw[6 * k + l] = (0.5 / h) * (plus.w[k] - minus.w[k]);
      jr.dv[6 * k + l] = (0.5 / h) * (plus.v[k] - minus.v[k]);
    }
  }
}

void FastKinematics::calcPose(const double* q, int order) {
  bodyPoses_[0] = fast::Transform();
  JointRates& jr = rates_;
  for (size_t j = 0; j < joints_.size(); ++j) {
    const Joint& joint = joints_[j];
    fast::Transform X_FM;
    calcMobilizerTransform(joint, q, order, X_FM, jr);
    const int n = static_cast<int>(joint.coordinates.size());
    const fast::Transform X_GF = bodyPoses_[joint.inboardBody] * joint.X_inF;
    const fast::Transform X_GM = X_GF * X_FM;
    bodyPoses_[joint.outboardBody] = X_GM * joint.X_Mout;
    jointOrigins_[j] = X_GM.p;
    if (order < 1) continue;
    const fast::Mat33& R_GF = X_GF.R;
    for (int k = 0; k < n; ++k) {
      const int c = joint.coordinates[k];
      const fast::Vec3 wG = R_GF * jr.w[k];
      // v is the rate of M's origin; referred to ground's origin it becomes
      // v0 = v - ω × o_M, so that ∂x/∂q = v0 + ω × x for any point x.
      angular_[c] = wG;
      linear_[c] = R_GF * jr.v[k] - fast::cross(wG, X_GM.p);
    }
    if (order < 2) continue;
    for (int k = 0; k < n; ++k) {
      for (int l = 0; l < n; ++l) {
        const fast::Vec3& dw = jr.dw[6 * k + l];
        const fast::Vec3& dv = jr.dv[6 * k + l];
        jointAngular2_[j][6 * k + l] = fast::isZero(dw) ? dw : R_GF * dw;
        jointLinear2_[j][6 * k + l] = fast::isZero(dv) ? dv : R_GF * dv;
      }
    }
  }
}

fast::Vec3 FastKinematics::calcStationSecondDerivative(int c, int d, const fast::Vec3& x) const {
  const int jc = coordinateJoint_[c], jd = coordinateJoint_[d];
  if (jc == jd) {
    const fast::Vec3 r = x - jointOrigins_[jc];
    return fast::cross(getJointAngularSecondDerivative(c, d), r) +
           fast::cross(angular_[c], fast::cross(angular_[d], r)) +
           getJointLinearSecondDerivative(c, d);
  }
  if (isJointInboardOf(jc, jd)) return fast::cross(angular_[c], calcStationDerivative(d, x));
  if (isJointInboardOf(jd, jc)) return fast::cross(angular_[d], calcStationDerivative(c, x));
  return fast::Vec3();
}

void FastKinematics::calcStationJacobian(int body, const SimTK::Vec3& stationInBody,
                                         double* dxdq) const {
  std::fill(dxdq, dxdq + 3 * numCoordinates_, 0.0);
  const fast::Vec3 x = findStationLocation(body, fast::Vec3(stationInBody));
  for (int c : bodyCoordinates_[body]) {
    const fast::Vec3 d = calcStationDerivative(c, x);
    dxdq[3 * c] = d.x;
    dxdq[3 * c + 1] = d.y;
    dxdq[3 * c + 2] = d.z;
  }
}

}  // namespace kinesim
