// Rajagopal2016 (opensim-models): 80 muscles, 40 wrap objects (cylinders,
// ellipsoids), many paths with several PathWraps. A smoke
// test of the whole wrapping machinery on a full model: finite lengths, no
// jumps, and moment arms that are -dL/dq with the tangent points held on
// their bodies.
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

std::unique_ptr<Model> loadRajagopal() {
  OsimReadOptions o;
  o.findMeshes = false;
  o.logWarnings = false;
  return loadModel(test::getSharedPath("opensim-models/Models/Rajagopal/Rajagopal2016.osim"), o);
}

// Over each coordinate's range in steps of 2 mrad, no length changes faster
// than 0.1 m/rad (a wrap switching with a jump would show as 0.5 m/rad or
// more at this step).
TEST(WrapRajagopal, LengthsAreFiniteAndContinuous) {
  const auto model = loadRajagopal();
  const ModelDescription& m = model->getDescription();
  PathWorkspace ws;
  int wrappedEvaluations = 0;
  for (const char* name :
       {"knee_angle_r", "hip_flexion_r", "hip_adduction_r", "ankle_angle_r", "elbow_flex_r"}) {
    SimTK::State s = model->getDefaultState();
    const int c = m.findCoordinate(name);
    ASSERT_GE(c, 0) << name;
    const CoordinateDescription& cd = m.coordinates[c];
    const double h = 0.002;
    std::vector<double> previous(m.muscles.size());
    for (double q = cd.rangeMin; q <= cd.rangeMax; q += h) {
      setCoordinateValue(*model, s, c, q);
      model->getSystem().realize(s, SimTK::Stage::Position);
      for (size_t k = 0; k < m.muscles.size(); ++k) {
        const double L = calcPathLength(*model, s, m.muscles[k].path, ws);
        ASSERT_TRUE(std::isfinite(L)) << m.muscles[k].name << " at " << name << " = " << q;
        for (const ActivePathPoint& p : ws.points)
          if (p.isWrapPoint()) {
            ++wrappedEvaluations;
            break;
          }
        if (q > cd.rangeMin) {
          EXPECT_LT(std::fabs(L - previous[k]) / h, 0.1)
              << m.muscles[k].name << " at " << name << " = " << q;
        }
        previous[k] = L;
      }
    }
  }
  std::printf("%d path evaluations wrapped\n", wrappedEvaluations);
  EXPECT_GT(wrappedEvaluations, 10000);
}

// The forces at the tangent points give -dL/dq with the tangent points held
// on their bodies (checked by central differences), for every muscle about
// every free coordinate it crosses.
TEST(WrapRajagopal, MomentArmsAreFrozenPathDerivatives) {
  const auto model = loadRajagopal();
  const ModelDescription& m = model->getDescription();
  SimTK::State s = model->getDefaultState();
  const char* coords[] = {"hip_flexion_r", "knee_angle_r", "ankle_angle_r", "elbow_flex_r"};
  setCoordinateValue(*model, s, m.findCoordinate("hip_flexion_r"), 0.6);
  setCoordinateValue(*model, s, m.findCoordinate("knee_angle_r"), 0.9);
  setCoordinateValue(*model, s, m.findCoordinate("elbow_flex_r"), 1.2);
  model->getSystem().realize(s, SimTK::Stage::Position);
  PathWorkspace ws;
  double worst = 0;
  int compared = 0;
  for (const MuscleDescription& md : m.muscles) {
    for (const char* name : coords) {
      const int c = m.findCoordinate(name);
      SimTK::State t = s;
      model->getSystem().realize(t, SimTK::Stage::Position);
      const double r = calcMomentArm(*model, t, md.path, c, ws);
      std::vector<ActivePathPoint> points = ws.points;
      // Move along the coupling vector (knee couplers follow).
      const SimTK::Vector C = calcCouplingVector(*model, t, c);
      auto frozenLength = [&](double h) {
        SimTK::State u = t;
        u.updQ() += h * C;
        model->getSystem().realize(u, SimTK::Stage::Position);
        std::vector<ActivePathPoint> moved = points;
        for (ActivePathPoint& p : moved) {
          if (!p.isWrapPoint() && md.path.points[p.pointIndex].type == PathPointType::Moving)
            return SimTK::NaN;  // a point that slides on its body: not comparable here
          p.locationInGround = getBodyTransformInGround(*model, u, p.body) * p.locationInBody;
        }
        return calcPathLength(moved);
      };
      const double h = 1e-6;
      const double frozen = -(frozenLength(h) - frozenLength(-h)) / (2 * h);
      if (std::isnan(frozen)) continue;
      worst = std::max(worst, std::fabs(r - frozen));
      ++compared;
      EXPECT_NEAR(r, frozen, 1e-8) << md.name << " about " << name;
    }
  }
  std::printf("largest |moment arm + frozen dL/dq|: %.2e m over %d pairs\n", worst, compared);
  EXPECT_GT(compared, 200);
}

}  // namespace
}  // namespace kinesim
