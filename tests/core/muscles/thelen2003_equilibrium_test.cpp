// Thelen2003Muscle::calcEquilibriumFiberLength (OpenSim's
// computeInitialFiberEquilibrium) on every leg39 muscle over a range of path
// lengths, speeds and activations; its minimum-length fallback and its errors.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "core/error.h"
#include "core/model/osim_reader.h"
#include "core/muscles/thelen2003_muscle.h"
#include "support/test_paths.h"

namespace kinesim {
namespace {

const ModelDescription& leg39() {
  static const ModelDescription model = [] {
    OsimReadOptions o;
    o.findMeshes = false;
    o.logWarnings = false;
    return readOsim(test::getSourcePath("models/leg39/leg39.osim"), o);
  }();
  return model;
}

const MuscleDescription& leg39Muscle(const std::string& name) {
  const int i = leg39().findMuscle(name);
  if (i < 0) throw std::runtime_error("leg39 has no muscle " + name);
  return leg39().muscles[i];
}

// Slack tendon plus the optimal fiber along it: the middle of the range.
double getNominalLength(const MuscleDescription& d) {
  return d.tendonSlackLength + d.optimalFiberLength * std::cos(d.pennationAngleAtOptimal);
}

TEST(Thelen2003Equilibrium, BalancesFiberAndTendonForEveryLeg39Muscle) {
  ASSERT_EQ(leg39().muscles.size(), 9u);
  int solved = 0, tooShort = 0;
  for (const MuscleDescription& desc : leg39().muscles) {
    const Thelen2003Muscle m(desc);
    const ThelenParameters& t = desc.thelen;
    const ThelenTendonCurve tendon = makeThelenTendonCurve(t.fmaxTendonStrain);
    const double fo = desc.maxIsometricForce;
    const double tol = std::max(1e-8 * fo, 10 * SimTK::SignificantReal);
    // The nominal length +-20%, and fibers of 0.5 and 1.5 optimal lengths
    // along a slack tendon.
    const double alongTendon = desc.optimalFiberLength * std::cos(desc.pennationAngleAtOptimal);
    std::vector<double> lengths;
    for (double scale : {0.8, 0.9, 1.0, 1.1, 1.2})
      lengths.push_back(scale * getNominalLength(desc));
    for (double scale : {0.5, 1.5}) lengths.push_back(desc.tendonSlackLength + scale * alongTendon);
    for (double ml : lengths) {
      for (double speed : {-0.5, 0.0, 0.5}) {
        for (double a : {0.05, 0.5, 1.0}) {
          const std::string where = desc.name + " at length " + std::to_string(ml) + ", speed " +
                                    std::to_string(speed) + ", a " + std::to_string(a);
          Thelen2003Muscle::Equilibrium eq;
          const double l = m.calcEquilibriumFiberLength(a, ml, speed, &eq);
          if (ml <= desc.tendonSlackLength) {
            // med_gas_r at 0.8: shorter than its slack tendon, nothing can
            // balance the fiber's force; it ends at its minimum length.
            EXPECT_TRUE(eq.atMinimumFiberLength) << where;
            EXPECT_EQ(l, m.getMinimumFiberLength()) << where;
            ++tooShort;
            continue;
          }
          ASSERT_FALSE(eq.atMinimumFiberLength) << where;
          EXPECT_EQ(eq.fiberLength, l);
          EXPECT_EQ(eq.tolerance, tol);
          EXPECT_LT(std::abs(eq.error), tol) << where;
          EXPECT_LE(eq.iterations, 20) << where;
          EXPECT_GT(l, m.getMinimumFiberLength()) << where;

          // Recompute the balance from the curves alone:
          // (a f_AL f_V + f_PE) cos(phi) F_o = f_SE F_o.
          const double phi = m.calcPennationAngle(l);
          const double n = l / desc.optimalFiberLength;
          const double strain = (ml - l * std::cos(phi)) / desc.tendonSlackLength - 1;
          const double fal = calcThelenActiveForceLength(n, t.kShapeActive);
          const double fpe = calcThelenPassiveForceLength(n, t.fmaxMuscleStrain, t.kShapePassive);
          const double fse = calcThelenTendonForce(strain, tendon);
          const double fiberAlongTendon =
              (a * fal * eq.forceVelocityMultiplier + fpe) * std::cos(phi) * fo;
          EXPECT_LT(std::abs(fiberAlongTendon - fse * fo), tol) << where;
          EXPECT_NEAR(eq.tendonForce, fse * fo, 1e-9 * fo) << where;
          EXPECT_NEAR(eq.passiveForce, fpe * fo, 1e-9 * fo) << where;

          // The state this gives: the muscle's own velocity at that fiber
          // length is the one the equilibrium assumed (same f_V up to the
          // force tolerance), and with a still path the fiber is still.
          Thelen2003Muscle::Dynamics d;
          m.calcDynamics(a, l, ml, speed, d);
          EXPECT_FALSE(d.fiberClamped) << where;
          const double fvTolerance = tol / (fo * a * fal * std::cos(phi)) + 1e-12;
          EXPECT_NEAR(d.forceVelocityMultiplier, eq.forceVelocityMultiplier, fvTolerance) << where;
          if (eq.forceVelocityMultiplier > 0) {
            EXPECT_NEAR(d.fiberVelocity, eq.fiberVelocity, 1e-5) << where;
          } else {
            // The fiber's share of the speed is faster than it can shorten
            // at this activation (f_V floored at 0): it shortens at its
            // zero-force speed, -(0.25 + 0.75 a) v_max l_o.
            EXPECT_LT(eq.fiberVelocity, d.fiberVelocity) << where;
            EXPECT_NEAR(d.normFiberVelocity, -(0.25 + 0.75 * a), 1e-5) << where;
          }
          if (speed == 0) {
            EXPECT_EQ(eq.forceVelocityMultiplier, 1.0) << where;
            EXPECT_EQ(eq.fiberVelocity, 0.0) << where;
            EXPECT_LT(std::abs(d.fiberVelocity), 1e-6) << where;
            EXPECT_NEAR(d.tendonVelocity, 0, 1e-6) << where;
          }
          ++solved;
        }
      }
    }
  }
  EXPECT_EQ(tooShort, 1 * 3 * 3);  // med_gas_r at 0.8 of nominal
  EXPECT_EQ(solved + tooShort, 9 * 7 * 3 * 3);
}

TEST(Thelen2003Equilibrium, ShareOfThePathSpeedFollowsTheStiffnesses) {
  // Lengthening path, a tendon in its linear region: the fiber takes the
  // tendon's share K_T / (K_M + K_T) of the speed (along the tendon).
  const MuscleDescription& desc = leg39Muscle("soleus_r");
  const Thelen2003Muscle m(desc);
  const double ml = 1.05 * getNominalLength(desc), speed = 0.3;
  Thelen2003Muscle::Equilibrium eq;
  const double l = m.calcEquilibriumFiberLength(0.6, ml, speed, &eq);
  Thelen2003Muscle::Dynamics d;
  m.calcDynamics(0.6, l, ml, speed, d);
  EXPECT_GT(d.fiberVelocity, 0);
  EXPECT_GT(d.tendonVelocity, 0);
  EXPECT_NEAR(d.fiberVelocityAlongTendon + d.tendonVelocity, speed, 1e-12);
  const double km = d.fiberStiffnessAlongTendon, kt = d.tendonStiffness;
  ASSERT_GT(km, 0);
  EXPECT_NEAR(d.tendonVelocity, km / (km + kt) * speed, 1e-3 * speed);
}

TEST(Thelen2003Equilibrium, TooShortAPathLeavesThePennatedFiberAtItsMinimumLength) {
  const MuscleDescription& desc = leg39Muscle("soleus_r");
  const Thelen2003Muscle m(desc);
  // Shorter than the slack tendon: no fiber length can balance the forces.
  Thelen2003Muscle::Equilibrium eq;
  const double l = m.calcEquilibriumFiberLength(0.05, 0.95 * desc.tendonSlackLength, 0, &eq);
  EXPECT_TRUE(eq.atMinimumFiberLength);
  EXPECT_EQ(l, m.getMinimumFiberLength());
  EXPECT_EQ(eq.iterations, 20);
  EXPECT_GT(std::abs(eq.error), eq.tolerance);
  EXPECT_EQ(eq.tendonForce, 0.0);  // slack
  const std::string w = m.formatMinimumFiberLengthWarning(l);
  EXPECT_NE(w.find("'soleus_r' is at its minimum fiber length of 0.0"), std::string::npos) << w;
  // The state it gives is clamped: the fiber does not shorten below it.
  Thelen2003Muscle::Dynamics d;
  m.calcDynamics(0.05, l, 0.95 * desc.tendonSlackLength, 0, d);
  EXPECT_TRUE(d.fiberClamped);
  EXPECT_EQ(d.fiberVelocity, 0.0);

  // Just long enough to pull the tendon taut if the fiber could go below its
  // minimum (to about half of it, at maximum pennation): the Newton steps are
  // floored at the minimum, so that is where it stays.
  const double ml = desc.tendonSlackLength + 0.5 * m.getMinimumFiberLengthAlongTendon();
  EXPECT_EQ(m.calcEquilibriumFiberLength(0.05, ml, 0, &eq), m.getMinimumFiberLength());
  EXPECT_TRUE(eq.atMinimumFiberLength);

  // An unpennated fiber's minimum is 0: it does not go negative to pull its
  // slack tendon taut.
  const MuscleDescription& straight = leg39Muscle("bifemlh_r");
  const Thelen2003Muscle sm(straight);
  EXPECT_EQ(sm.calcEquilibriumFiberLength(0.05, 0.95 * straight.tendonSlackLength, 0, &eq), 0.0);
  EXPECT_TRUE(eq.atMinimumFiberLength);
}

TEST(Thelen2003Equilibrium, ActivationIsClampedAsOpenSimReadsIt) {
  const MuscleDescription& desc = leg39Muscle("tib_ant_r");
  const Thelen2003Muscle m(desc);
  const double ml = getNominalLength(desc);
  EXPECT_EQ(m.calcEquilibriumFiberLength(0.0, ml, 0.1),
            m.calcEquilibriumFiberLength(0.01, ml, 0.1));
  EXPECT_EQ(m.calcEquilibriumFiberLength(1.5, ml, 0.1), m.calcEquilibriumFiberLength(1, ml, 0.1));
}

TEST(Thelen2003Equilibrium, FailureNamesTheMuscleAndWhatFailed) {
  const MuscleDescription& desc = leg39Muscle("med_gas_r");
  const Thelen2003Muscle m(desc);
  const double ml = 1.1 * getNominalLength(desc);
  // No Newton steps allowed: the first guess does not balance the forces.
  try {
    m.calcEquilibriumFiberLength(0.5, ml, 0, nullptr, 0);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    const std::string s = e.what();
    EXPECT_NE(s.find("Thelen2003Muscle 'med_gas_r': cannot find the equilibrium fiber length"),
              std::string::npos)
        << s;
    EXPECT_NE(s.find("after 0 Newton iterations"), std::string::npos) << s;
    EXPECT_NE(s.find("N exceeds the tolerance"), std::string::npos) << s;
  }
  // A path so long that the active force-length curve underflows to 0: the
  // force-velocity relation cannot be inverted.
  try {
    m.calcEquilibriumFiberLength(0.5, 3.0, 0);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    const std::string s = e.what();
    EXPECT_NE(s.find("'med_gas_r'"), std::string::npos) << s;
    EXPECT_NE(s.find("force-velocity inversion did not converge"), std::string::npos) << s;
  }
}

}  // namespace
}  // namespace kinesim
