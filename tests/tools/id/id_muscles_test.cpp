// Muscles that are not excluded are part of the dynamics: with leg39's
// Thelen muscles at the state's default activation and fiber length (as
// OpenSim's ID uses them), the generalized forces change.
#include <gtest/gtest.h>

#include <cmath>

#include "core/io/storage.h"
#include "core/model/osim_reader.h"
#include "support/test_paths.h"
#include "tools/id/id_settings.h"
#include "tools/id/inverse_dynamics.h"

namespace kinesim {
namespace {

TEST(IdMuscles, MusclesLeftInChangeTheResult) {
  const std::string dir = "reference/leg39_id/";
  OsimReadOptions o;
  o.findMeshes = false;
  o.logWarnings = false;
  const auto model = loadModel(test::getSharedPath(dir + "leg39.osim"), o);
  const Table motion = readStorage(test::getSharedPath(dir + "leg39_swing_ik.sto"));
  InverseDynamicsSettings s =
      readInverseDynamicsSettings(test::getSharedPath(dir + "leg39_ID_nofilter_Setup.xml"));
  const InverseDynamicsResults without = run(s, *model, motion);
  s.forcesToExclude.clear();
  const InverseDynamicsResults with = run(s, *model, motion);
  ASSERT_EQ(with.generalizedForces.getNumRows(), without.generalizedForces.getNumRows());
  const int hip = with.generalizedForces.findColumnIndex("hip_angle_r_moment");
  double largest = 0;
  for (int row = 0; row < with.generalizedForces.getNumRows(); ++row)
    largest = std::max(largest, std::fabs(with.generalizedForces.getValue(row, hip) -
                                          without.generalizedForces.getValue(row, hip)));
  EXPECT_GT(largest, 1e-3);
  std::printf("muscles at default states change hip_angle_r_moment by up to %.4g N m\n", largest);
}

}  // namespace
}  // namespace kinesim
