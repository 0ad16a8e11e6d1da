#include "tools/id/inertia_correction.h"

namespace kinesim {

InertiaCorrection::InertiaCorrection(const Model& model) : model_(model) {
  const ModelDescription& m = model.getDescription();
  const SimTK::State& s = model.getDefaultState();
  for (int b = 1; b < model.getNumBodies(); ++b) {
    const BodyDescription& body = m.bodies[b];
    if (body.mass <= SimTK::SignificantReal) continue;  // massless: zeroed, as in OpenSim
    const std::array<double, 6>& i = body.inertia;      // xx yy zz xy xz yz
    const SimTK::SymMat33 file(i[0], i[3], i[1], i[4], i[5], i[2]);
    if (SimTK::Inertia::isValidInertiaMatrix(file)) continue;
    const SimTK::MassProperties built = model.getMobilizedBody(b).getBodyMassProperties(s);
    const SimTK::SymMat33 central = built.calcCentralInertia().asSymMat33();
    bodies_.push_back({body.name, model.getMobilizedBodyIndex(b), SimTK::Mat33(file - central)});
  }
}

std::vector<std::string> InertiaCorrection::getBodyNames() const {
  std::vector<std::string> names;
  for (const Entry& e : bodies_) names.push_back(e.name);
  return names;
}

void InertiaCorrection::apply(const SimTK::State& s, const SimTK::Vector_<SimTK::SpatialVec>& A_GB,
                              SimTK::Vector_<SimTK::SpatialVec>& bodyForces) const {
  const SimTK::SimbodyMatterSubsystem& matter = model_.getMatter();
  for (const Entry& e : bodies_) {
    const SimTK::MobilizedBody& body = matter.getMobilizedBody(e.mobod);
    const SimTK::Rotation& R_GB = body.getBodyRotation(s);
    const SimTK::Vec3& w_G = body.getBodyAngularVelocity(s);
    const SimTK::Vec3& a_G = A_GB[e.mobod][0];
    const SimTK::Mat33 dI_G = R_GB.asMat33() * e.dI_B * ~R_GB.asMat33();
    const SimTK::Vec3 moment = dI_G * a_G + w_G % (dI_G * w_G);
    bodyForces[e.mobod][0] -= moment;
  }
}

}  // namespace kinesim
