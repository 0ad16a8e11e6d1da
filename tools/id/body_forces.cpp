#include "tools/id/body_forces.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cctype>

#include "core/log.h"

namespace kinesim {

namespace {

std::string upper(std::string s) {
  for (char& ch : s) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  return s;
}

// The last element of a frame path ("../femur_r_offset" -> "femur_r_offset").
std::string frameName(const std::string& path) {
  const size_t slash = path.rfind('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

SimTK::SpatialVec calcForMobilizedBody(const SimTK::SimbodyMatterSubsystem& matter,
                                       const SimTK::State& s, SimTK::MobilizedBodyIndex mbx,
                                       const SimTK::Vector& residual) {
  const SimTK::MobilizedBody& mobod = matter.getMobilizedBody(mbx);
  const int nu = mobod.getNumU(s);
  if (nu == 0) return SimTK::SpatialVec(SimTK::Vec3(0), SimTK::Vec3(0));
  const int u0 = mobod.getFirstUIndex(s);
  Eigen::MatrixXd HwT(nu, 3), HvT(nu, 3);
  Eigen::VectorXd f(nu);
  for (int i = 0; i < nu; ++i) {
    f[i] = residual[u0 + i];
    const SimTK::SpatialVec h = mobod.getH_FMCol(s, SimTK::MobilizerUIndex(i));
    for (int k = 0; k < 3; ++k) {
      HwT(i, k) = h[0][k];
      HvT(i, k) = h[1][k];
    }
  }
  // Minimum-norm least-squares pseudo-inverses.
  const Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> force(HvT), torque(HwT);
  Eigen::Vector3d Fv = Eigen::Vector3d::Zero(), Fw = Eigen::Vector3d::Zero();
  if (force.rank() > 0) Fv = force.solve(f);
  if (torque.rank() > 0) Fw = torque.solve(f);
  const Eigen::VectorXd fv = HvT * Fv, fw = HwT * Fw;
  if (fv.norm() > SimTK::SignificantReal && fw.norm() > SimTK::SignificantReal) {
    // The more effective of the two accounts for f first.
    if (fw.norm() / Fw.norm() > fv.norm() / Fv.norm())
      Fv = force.solve(f - fw);
    else
      Fw = torque.solve(f - fv);
  }
  // From the parent's joint frame F to the parent body, then to ground.
  const SimTK::Rotation& R_PF = mobod.getInboardFrame(s).R();
  const SimTK::Rotation& R_GP = mobod.getParentMobilizedBody().getBodyRotation(s);
  const SimTK::Vec3 torque_G = R_GP * (R_PF * SimTK::Vec3(Fw[0], Fw[1], Fw[2]));
  const SimTK::Vec3 force_G = R_GP * (R_PF * SimTK::Vec3(Fv[0], Fv[1], Fv[2]));
  return SimTK::SpatialVec(torque_G, force_G);
}

}  // namespace

JointBodyForces::JointBodyForces(const Model& model, const std::vector<std::string>& joints)
    : model_(model) {
  const ModelDescription& m = model.getDescription();
  std::vector<int> chosen;
  for (const std::string& name : joints) {
    if (upper(name) == "ALL") {
      chosen.clear();
      for (size_t j = 0; j < m.joints.size(); ++j) chosen.push_back(static_cast<int>(j));
      break;
    }
    const int j = m.findJoint(name);
    if (j < 0) {
      log::warn("joints_to_report_body_forces: model '" + m.name + "' has no joint named '" + name +
                "'; no body forces for it.");
      continue;
    }
    chosen.push_back(j);
  }
  for (int j : chosen) {
    const JointDescription& jd = m.joints[j];
    Entry e;
    e.label = jd.name + "_" + frameName(jd.childFrame.path);
    e.mobods.push_back(model.getMobilizedBodyIndex(jd.getChildBody()));
    for (int c : jd.coordinates) {
      const SimTK::MobilizedBodyIndex mb = model.getCoordinateMobilizedBodyIndex(c);
      if (std::find(e.mobods.begin(), e.mobods.end(), mb) == e.mobods.end()) e.mobods.push_back(mb);
    }
    joints_.push_back(std::move(e));
  }
}

std::vector<std::string> JointBodyForces::getLabels() const {
  std::vector<std::string> labels;
  for (const Entry& e : joints_)
    for (const char* suffix : {"_FX", "_FY", "_FZ", "_MX", "_MY", "_MZ"})
      labels.push_back(e.label + suffix);
  return labels;
}

void JointBodyForces::calc(const SimTK::State& s, const SimTK::Vector& residual,
                           double* out) const {
  const SimTK::SimbodyMatterSubsystem& matter = model_.getMatter();
  for (size_t j = 0; j < joints_.size(); ++j) {
    SimTK::SpatialVec F(SimTK::Vec3(0), SimTK::Vec3(0));
    for (SimTK::MobilizedBodyIndex mb : joints_[j].mobods)
      F += calcForMobilizedBody(matter, s, mb, residual);
    for (int k = 0; k < 3; ++k) {
      out[6 * j + k] = F[1][k];
      out[6 * j + 3 + k] = F[0][k];
    }
  }
}

}  // namespace kinesim
