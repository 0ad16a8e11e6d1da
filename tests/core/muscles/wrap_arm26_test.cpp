// arm26 (opensim-models), whose muscles wrap over a cylinder (TRI, and
// TRIlongglen at the shoulder) and two ellipsoids at the humeral head.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/kinematics/kinematics.h"
#include "core/model/model.h"
#include "core/model/osim_reader.h"
#include "core/muscles/geometry_path.h"
#include "support/test_paths.h"

namespace kinesim {
namespace {

std::unique_ptr<Model> loadArm26() {
  OsimReadOptions o;
  o.findMeshes = false;
  o.logWarnings = false;
  return loadModel(test::getSharedPath("opensim-models/Models/Arm26/arm26.osim"), o);
}

TEST(WrapArm26, Explore) {
  const auto model = loadArm26();
  const ModelDescription& m = model->getDescription();
  SimTK::State s = model->getDefaultState();
  const int elbow = m.findCoordinate("r_elbow_flex");
  const int shoulder = m.findCoordinate("r_shoulder_elev");
  PathWorkspace ws;
  for (double q : {0.0, 0.5, 1.0, 1.5, 2.0, 2.2}) {
    setCoordinateValue(*model, s, elbow, q);
    model->getSystem().realize(s, SimTK::Stage::Position);
    for (const MuscleDescription& md : m.muscles) {
      const double L = calcPathLength(*model, s, md.path, ws);
      int nw = 0;
      for (const ActivePathPoint& p : ws.points) nw += p.isWrapPoint();
      const double r = calcMomentArm(*model, s, md.path, elbow, ws);
      const double rs = calcMomentArm(*model, s, md.path, shoulder, ws);
      const double h = 1e-6;
      setCoordinateValue(*model, s, elbow, q + h);
      model->getSystem().realize(s, SimTK::Stage::Position);
      const double Lp = calcPathLength(*model, s, md.path, ws);
      setCoordinateValue(*model, s, elbow, q - h);
      model->getSystem().realize(s, SimTK::Stage::Position);
      const double Lm = calcPathLength(*model, s, md.path, ws);
      setCoordinateValue(*model, s, elbow, q);
      model->getSystem().realize(s, SimTK::Stage::Position);
      std::printf("q=%.2f %-8s L=%.9f wraps=%d r=%.9f fd=%.9f diff=%.2e rs=%.6f\n", q,
                  md.name.c_str(), L, nw / 2, r, -(Lp - Lm) / (2 * h), r + (Lp - Lm) / (2 * h),
                  rs);
    }
  }
}

}  // namespace
}  // namespace kinesim
