// The equivalent spatial force at a joint (OpenSim's
// Joint::calcEquivalentSpatialForce, which the inverse dynamics tool reports
// for joints_to_report_body_forces): the force and torque on the child
// body's joint frame, expressed in ground, that would produce the joint's
// generalized forces.
//
// For the mobilizer's nu generalized forces f and its hinge matrix H (the
// columns of H_FM: angular part Hw, linear part Hv, in the parent's joint
// frame F), the minimum-norm least-squares solutions Fv = pinv(Hv^T) f and
// Fw = pinv(Hw^T) f are formed. If both can contribute, the more effective
// one (|H^T F| / |F| larger) accounts for f first and the other takes what
// is left; the pair is then re-expressed from F into ground. Mobilizers
// of other coordinates of the same joint add their own equivalent forces.
#pragma once

#include <string>
#include <vector>

#include <Simbody.h>

#include "core/model/model.h"

namespace kinesim {

class JointBodyForces {
 public:
  // `joints`: joint names or "All" (any case). Unknown names get a warning,
  // as in OpenSim.
  JointBodyForces(const Model& model, const std::vector<std::string>& joints);

  bool isEmpty() const { return joints_.empty(); }
  // <joint>_<child frame name>_FX, _FY, _FZ, _MX, _MY, _MZ per joint.
  std::vector<std::string> getLabels() const;
  // residual: generalized forces indexed by system u (as Simbody returns
  // them); state realized to Position. Writes 6 values per joint.
  void calc(const SimTK::State& s, const SimTK::Vector& residual, double* out) const;

 private:
  struct Entry {
    std::string label;
    std::vector<SimTK::MobilizedBodyIndex> mobods;  // child's first, then others
  };
  const Model& model_;
  std::vector<Entry> joints_;
};

}  // namespace kinesim
