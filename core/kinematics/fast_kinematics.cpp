#include "core/kinematics/fast_kinematics.h"

#include <algorithm>

#include "core/error.h"
#include "core/model/topology.h"

namespace kinesim {

namespace {

const SimTK::UnitVec3 kX(1, 0, 0), kY(0, 1, 0), kZ(0, 0, 1);

// The axes of a fixed-layout joint as a spatial transform: which of the six
// axes each mobilizer coordinate drives, and the axis direction. Simbody's
// Pin turns about Z, its Slider moves along X, Universal is body-fixed X-Y,
// Gimbal and (with Euler angles) Ball are body-fixed X-Y-Z, Free adds a
// translation in F, Planar is Z plus X-Y translation.
struct FixedAxis {
  int axis;  // 0..2 rotation, 3..5 translation
  SimTK::UnitVec3 direction;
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
  bodyTransforms_.assign(model.bodies.size(), SimTK::Transform());
  bodyCoordinates_.assign(model.bodies.size(), {});
  angular_.assign(numCoordinates_, SimTK::Vec3(0));
  linear_.assign(numCoordinates_, SimTK::Vec3(0));
  for (const JointTreeEntry& e : calcJointTree(model))
    addJoint(model, e.joint, e.reversed, e.inboardBody, e.outboardBody);
}

void FastKinematics::addJoint(const ModelDescription& model, int jointIndex, bool reversed,
                              int inboard, int outboard) {
  const JointDescription& j = model.joints[jointIndex];
  Joint joint;
  joint.inboardBody = inboard;
  joint.outboardBody = outboard;
  joint.reversed = reversed;
  // As the Simbody builder does: a reversed joint has its child frame on the
  // inboard body.
  const FrameRef& inFrame = reversed ? j.childFrame : j.parentFrame;
  const FrameRef& outFrame = reversed ? j.parentFrame : j.childFrame;
  joint.X_inF = inFrame.X_BF;
  joint.X_Mout = ~outFrame.X_BF;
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
        a.direction = SimTK::UnitVec3(d.axis);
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

void FastKinematics::calcJointTransform(const Joint& joint, const double* q, bool withDerivatives,
                                        SimTK::Transform& X_FM, SimTK::Vec3* w,
                                        SimTK::Vec3* v) const {
  const int n = static_cast<int>(joint.coordinates.size());
  if (withDerivatives)
    for (int k = 0; k < n; ++k) w[k] = v[k] = SimTK::Vec3(0);
  SimTK::Rotation R;  // identity
  SimTK::Vec3 p(0);
  double args[6];
  for (int i = 0; i < 6; ++i) {
    const Axis& a = joint.axes[i];
    if (!a.used) continue;
    double s;
    if (a.linear) {
      s = a.offset + (a.linearCoordinate >= 0 ? a.slope * q[a.linearCoordinate] : 0.0);
    } else {
      const int na = static_cast<int>(a.arguments.size());
      for (int k = 0; k < na; ++k) args[k] = q[a.arguments[k]];
      s = a.function->calcValue(args);
    }
    if (i < 3) {
      // ω in F gains ṡ times the axis as carried by the earlier rotations.
      if (withDerivatives) {
        const SimTK::Vec3 carried = R * a.direction;
        if (a.linear) {
          if (a.linearSlot >= 0) w[a.linearSlot] += a.slope * carried;
        } else {
          for (int k = 0; k < static_cast<int>(a.arguments.size()); ++k)
            w[a.argumentSlots[k]] += a.function->calcPartialDerivative(&k, 1, args) * carried;
        }
      }
      if (s != 0) R = R * SimTK::Rotation(s, a.direction);
    } else {
      p += s * a.direction;
      if (withDerivatives) {
        if (a.linear) {
          if (a.linearSlot >= 0) v[a.linearSlot] += a.slope * SimTK::Vec3(a.direction);
        } else {
          for (int k = 0; k < static_cast<int>(a.arguments.size()); ++k)
            v[a.argumentSlots[k]] +=
                a.function->calcPartialDerivative(&k, 1, args) * SimTK::Vec3(a.direction);
        }
      }
    }
  }
  X_FM = SimTK::Transform(R, p);
}

void FastKinematics::calcPose(const double* q, bool withDerivatives) {
  bodyTransforms_[0] = SimTK::Transform();
  SimTK::Vec3 w[6], v[6];
  for (const Joint& joint : joints_) {
    SimTK::Transform X_FM;
    calcJointTransform(joint, q, withDerivatives, X_FM, w, v);
    const int n = static_cast<int>(joint.coordinates.size());
    if (joint.reversed) {
      // The mobilizer runs from the joint's child to its parent: X = X_FM⁻¹.
      // Its rates follow from d(Rᵀ) = -[Rᵀω]× Rᵀ and d(-Rᵀp) = Rᵀ(ω×p - v).
      const SimTK::Rotation Rt = ~X_FM.R();
      if (withDerivatives) {
        for (int k = 0; k < n; ++k) {
          const SimTK::Vec3 wk = w[k];
          w[k] = -(Rt * wk);
          v[k] = Rt * (SimTK::cross(wk, X_FM.p()) - v[k]);
        }
      }
      // (A copy first: assigning ~X_FM to X_FM reads what it overwrites.)
      const SimTK::Transform inverse(~X_FM);
      X_FM = inverse;
    }
    const SimTK::Transform X_GF = bodyTransforms_[joint.inboardBody] * joint.X_inF;
    const SimTK::Transform X_GM = X_GF * X_FM;
    bodyTransforms_[joint.outboardBody] = X_GM * joint.X_Mout;
    if (!withDerivatives) continue;
    for (int k = 0; k < n; ++k) {
      const int c = joint.coordinates[k];
      const SimTK::Vec3 wG = X_GF.R() * w[k];
      // v is the rate of M's origin; referred to ground's origin it becomes
      // v0 = v - ω × o_M, so that ∂x/∂q = v0 + ω × x for any point x.
      angular_[c] = wG;
      linear_[c] = X_GF.R() * v[k] - SimTK::cross(wG, X_GM.p());
    }
  }
}

void FastKinematics::calcStationJacobian(int body, const SimTK::Vec3& stationInBody,
                                         double* dxdq) const {
  std::fill(dxdq, dxdq + 3 * numCoordinates_, 0.0);
  const SimTK::Vec3 x = findStationLocation(body, stationInBody);
  for (int c : bodyCoordinates_[body]) {
    const SimTK::Vec3 d = calcStationDerivative(c, x);
    dxdq[3 * c] = d[0];
    dxdq[3 * c + 1] = d[1];
    dxdq[3 * c + 2] = d[2];
  }
}

}  // namespace kinesim
