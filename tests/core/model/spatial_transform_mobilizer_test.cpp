// Our CustomJoint mobilizer must give exactly what Simbody's FunctionBased
// mobilizer (OpenSim's) gives: transforms, velocities, accelerations and
// inverse-dynamics forces, on models whose transforms use linear functions
// (leg39) and splines of the knee angle (leg6dof9musc).
#include "core/model/spatial_transform_mobilizer.h"

#include <gtest/gtest.h>

#include <random>

#include "core/model/model.h"
#include "core/model/osim_reader.h"
#include "support/test_paths.h"

namespace kinesim {
namespace {

ModelDescription read(const std::string& relative) {
  OsimReadOptions o;
  o.findMeshes = false;
  o.logWarnings = false;
  return readOsim(test::getSharedPath(relative), o);
}

void compareModels(const std::string& relative) {
  const ModelDescription d = read(relative);
  ModelBuildOptions simbody;
  simbody.useSimbodyFunctionBased = true;
  Model ours(d);
  Model theirs(d, simbody);
  ASSERT_EQ(ours.getNumCoordinates(), theirs.getNumCoordinates());
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> uni(-1, 1);
  for (int trial = 0; trial < 20; ++trial) {
    SimTK::State a = ours.getDefaultState();
    SimTK::State b = theirs.getDefaultState();
    SimTK::Vector udot(a.getNU());
    for (int c = 0; c < ours.getNumCoordinates(); ++c) {
      const double q = uni(rng), u = 3 * uni(rng), ud = 10 * uni(rng);
      a.updQ()[ours.getCoordinateQIndex(c)] = q;
      b.updQ()[theirs.getCoordinateQIndex(c)] = q;
      a.updU()[ours.getCoordinateUIndex(c)] = u;
      b.updU()[theirs.getCoordinateUIndex(c)] = u;
      udot[ours.getCoordinateUIndex(c)] = ud;
    }
    ASSERT_EQ(a.getQ().size(), b.getQ().size());
    ours.getSystem().realize(a, SimTK::Stage::Acceleration);
    theirs.getSystem().realize(b, SimTK::Stage::Acceleration);
    for (int body = 1; body < ours.getNumBodies(); ++body) {
      const SimTK::Transform& Xa = ours.getMobilizedBody(body).getBodyTransform(a);
      const SimTK::Transform& Xb = theirs.getMobilizedBody(body).getBodyTransform(b);
      EXPECT_LT((Xa.p() - Xb.p()).norm(), 1e-12) << relative << " body " << body;
      EXPECT_LT((Xa.R().asMat33() - Xb.R().asMat33()).norm(), 1e-12);
      const SimTK::SpatialVec& Va = ours.getMobilizedBody(body).getBodyVelocity(a);
      const SimTK::SpatialVec& Vb = theirs.getMobilizedBody(body).getBodyVelocity(b);
      EXPECT_LT((Va[0] - Vb[0]).norm() + (Va[1] - Vb[1]).norm(), 1e-11);
      const SimTK::SpatialVec& Aa = ours.getMobilizedBody(body).getBodyAcceleration(a);
      const SimTK::SpatialVec& Ab = theirs.getMobilizedBody(body).getBodyAcceleration(b);
      EXPECT_LT((Aa[0] - Ab[0]).norm() + (Aa[1] - Ab[1]).norm(), 1e-8)
          << relative << " body " << body << " trial " << trial;
    }
    // Inverse dynamics with the same applied forces (gravity) and udot.
    SimTK::Vector ta, tb;
    const SimTK::Vector_<SimTK::SpatialVec>& Fa =
        ours.getSystem().getRigidBodyForces(a, SimTK::Stage::Dynamics);
    const SimTK::Vector_<SimTK::SpatialVec>& Fb =
        theirs.getSystem().getRigidBodyForces(b, SimTK::Stage::Dynamics);
    ours.getMatter().calcResidualForceIgnoringConstraints(a, SimTK::Vector(a.getNU(), 0.0), Fa,
                                                          udot, ta);
    theirs.getMatter().calcResidualForceIgnoringConstraints(b, SimTK::Vector(b.getNU(), 0.0), Fb,
                                                            udot, tb);
    for (int i = 0; i < ta.size(); ++i) EXPECT_NEAR(ta[i], tb[i], 1e-8 * (1 + std::fabs(tb[i])));
  }
}

TEST(SpatialTransformMobilizer, MatchesSimbodyFunctionBasedOnLeg39) {
  compareModels("opensim-models/Models/Leg39/leg39.osim");
}

TEST(SpatialTransformMobilizer, MatchesSimbodyFunctionBasedOnSplineDrivenKnee) {
  compareModels("opensim-models/Models/Leg6Dof9Musc/leg6dof9musc.osim");
}

TEST(SpatialTransformMobilizer, MatchesSimbodyFunctionBasedOnFullBodyModel) {
  compareModels("opensim-models/Models/Gait2392_Simbody/gait2392_thelen2003muscle.osim");
}

}  // namespace
}  // namespace kinesim
