// The Thelen2003Muscle curves: known points, continuity where pieces meet,
// analytic derivatives against central differences, the force-velocity
// relation's shape and its Newton inversion.
#include "core/muscles/thelen2003_curves.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

namespace kinesim {
namespace {

// The leg39 models' parameters (opensim-reference.md 7.4) and OpenSim's
// defaults, so each property is exercised at two values.
constexpr double kLegActiveShape = 0.5, kLegPassiveShape = 4, kLegMuscleStrain = 0.6;
constexpr double kDefaultActiveShape = 0.45, kDefaultPassiveShape = 5;

double centralDifference(const std::function<double(double)>& f, double x, double h = 1e-6) {
  return (f(x + h) - f(x - h)) / (2 * h);
}

TEST(Thelen2003Curves, ActiveForceLengthIsAGaussianOfTheGivenWidth) {
  for (double gamma : {kLegActiveShape, kDefaultActiveShape}) {
    EXPECT_EQ(calcThelenActiveForceLength(1, gamma), 1.0);
    EXPECT_EQ(calcThelenActiveForceLengthDerivative(1, gamma), 0.0);
    // exp(-1) one "width" sqrt(gamma) either side of optimal.
    const double w = std::sqrt(gamma);
    EXPECT_NEAR(calcThelenActiveForceLength(1 + w, gamma), std::exp(-1.0), 1e-15);
    EXPECT_NEAR(calcThelenActiveForceLength(1 - w, gamma), std::exp(-1.0), 1e-15);
    EXPECT_NEAR(calcThelenActiveForceLength(0.5, gamma), std::exp(-0.25 / gamma), 1e-15);
    EXPECT_GT(calcThelenActiveForceLength(3, gamma), 0);  // never zero
    for (double l : {0.3, 0.7, 0.95, 1.2, 1.6}) {
      auto f = [&](double x) { return calcThelenActiveForceLength(x, gamma); };
      EXPECT_NEAR(calcThelenActiveForceLengthDerivative(l, gamma), centralDifference(f, l), 1e-8)
          << "l = " << l;
    }
  }
}

TEST(Thelen2003Curves, PassiveForceIsZeroUpToOptimalAndOneAtFmaxMuscleStrain) {
  for (double k : {kLegPassiveShape, kDefaultPassiveShape}) {
    EXPECT_EQ(calcThelenPassiveForceLength(1, kLegMuscleStrain, k), 0.0);
    EXPECT_EQ(calcThelenPassiveForceLength(0.6, kLegMuscleStrain, k), 0.0);
    EXPECT_EQ(calcThelenPassiveForceLengthDerivative(0.9, kLegMuscleStrain, k), 0.0);
    EXPECT_NEAR(calcThelenPassiveForceLength(1 + kLegMuscleStrain, kLegMuscleStrain, k), 1.0,
                1e-14);
    EXPECT_NEAR(calcThelenPassiveForceLength(1.3, 0.5, k),
                (std::exp(0.6 * k) - 1) / (std::exp(k) - 1), 1e-14);
    for (double l : {1.05, 1.3, 1.6, 1.9}) {
      auto f = [&](double x) { return calcThelenPassiveForceLength(x, kLegMuscleStrain, k); };
      EXPECT_NEAR(calcThelenPassiveForceLengthDerivative(l, kLegMuscleStrain, k),
                  centralDifference(f, l), 1e-7)
          << "l = " << l;
    }
  }
}

TEST(Thelen2003Curves, TendonConstantsMatchTheExactExpressions) {
  // opensim-reference.md section 9 (leg39's 0.033) and 2.3 (the default 0.04).
  const ThelenTendonCurve leg = makeThelenTendonCurve(0.033);
  EXPECT_NEAR(leg.toeStrain, 0.020084313, 5e-10);
  EXPECT_NEAR(leg.linearStiffness, 51.874901, 5e-7);
  const ThelenTendonCurve def = makeThelenTendonCurve(0.04);
  EXPECT_NEAR(def.toeStrain, 0.0243446, 5e-8);
  EXPECT_NEAR(def.linearStiffness, 42.7968, 5e-5);
  // Thelen's paper rounds the toe strain to 0.609 e0.
  EXPECT_NEAR(leg.toeStrain / 0.033, 0.6086, 1e-4);
}

TEST(Thelen2003Curves, TendonForceIsContinuousWithContinuousSlopeAndOneAtFmaxStrain) {
  for (double e0 : {0.033, 0.04, 0.1}) {
    const ThelenTendonCurve c = makeThelenTendonCurve(e0);
    EXPECT_EQ(calcThelenTendonForce(0, c), 0.0);
    EXPECT_EQ(calcThelenTendonForce(-0.01, c), 0.0);
    EXPECT_EQ(calcThelenTendonForceDerivative(-0.01, c), 0.0);
    EXPECT_NEAR(calcThelenTendonForce(e0, c), 1.0, 1e-14) << e0;
    // The toe ends at F_toe; both pieces agree there in value and slope.
    const double toe = c.toeStrain;
    EXPECT_NEAR(calcThelenTendonForce(toe, c), kThelenTendonToeForce, 1e-15);
    const double below = calcThelenTendonForce(toe * (1 - 1e-12), c);
    const double above = calcThelenTendonForce(toe * (1 + 1e-12), c);
    EXPECT_NEAR(below, above, 1e-11);
    const double toeSlope = calcThelenTendonForceDerivative(toe, c);  // toe piece (x <= toe)
    EXPECT_NEAR(toeSlope, c.linearStiffness, 1e-10 * c.linearStiffness) << e0;
    EXPECT_EQ(calcThelenTendonForceDerivative(toe * 1.001, c), c.linearStiffness);
    for (double x : {0.2 * toe, 0.7 * toe, 1.3 * toe, 2 * e0}) {
      auto f = [&](double s) { return calcThelenTendonForce(s, c); };
      EXPECT_NEAR(calcThelenTendonForceDerivative(x, c), centralDifference(f, x, 1e-8),
                  1e-6 * c.linearStiffness)
          << "e0 = " << e0 << ", strain = " << x;
    }
  }
}

TEST(Thelen2003Curves, EnergiesIntegrateTheCurves) {
  const ThelenTendonCurve c = makeThelenTendonCurve(0.033);
  EXPECT_EQ(calcThelenTendonEnergy(-0.01, c), 0.0);
  EXPECT_EQ(calcThelenPassiveFiberEnergy(0.9, kLegMuscleStrain, kLegPassiveShape), 0.0);
  for (double x : {0.005, 0.015, 0.025, 0.05}) {
    auto e = [&](double s) { return calcThelenTendonEnergy(s, c); };
    EXPECT_NEAR(centralDifference(e, x, 1e-7), calcThelenTendonForce(x, c), 1e-8) << x;
  }
  for (double l : {1.1, 1.4, 1.7}) {
    auto e = [&](double s) {
      return calcThelenPassiveFiberEnergy(s, kLegMuscleStrain, kLegPassiveShape);
    };
    EXPECT_NEAR(centralDifference(e, l),
                calcThelenPassiveForceLength(l, kLegMuscleStrain, kLegPassiveShape), 1e-8)
        << l;
  }
}

struct FvCase {
  double a, fal;
  ThelenForceVelocityCurve curve;
};

std::vector<FvCase> fvCases() {
  const ThelenForceVelocityCurve leg{0.3, 1.8, 0.95};
  const ThelenForceVelocityCurve def{0.25, 1.4, 0.95};
  std::vector<FvCase> cases;
  for (const auto& c : {leg, def})
    for (double a : {0.01, 0.3, 1.0})
      for (double fal : {1.0, 0.6}) cases.push_back({a, fal, c});
  return cases;
}

TEST(Thelen2003Curves, ForceVelocityKnownPoints) {
  for (const FvCase& k : fvCases()) {
    const double A = k.a * k.fal, gain = 0.25 + 0.75 * k.a;
    const ThelenForceVelocityCurve& c = k.curve;
    EXPECT_NEAR(calcThelenNormFiberVelocity(k.a, k.fal, A, c), 0, 1e-16);  // isometric
    // Zero force: the maximum shortening speed, -vmax at full activation.
    EXPECT_NEAR(calcThelenNormFiberVelocity(k.a, k.fal, 0, c), -gain, 1e-15);
    // Thelen eq. 6-7 inside the interval, written out independently.
    const double Fs = 0.4 * A;
    EXPECT_NEAR(calcThelenNormFiberVelocity(k.a, k.fal, Fs, c), gain * (Fs - A) / (A + Fs / c.af),
                1e-14);
    const double Fl = 1.2 * A;
    const double bl = (2 + 2 / c.af) * (A * c.flen - Fl) / (c.flen - 1);
    EXPECT_NEAR(calcThelenNormFiberVelocity(k.a, k.fal, Fl, c), gain * (Fl - A) / bl, 1e-12);
  }
}

TEST(Thelen2003Curves, ForceVelocityIsIncreasingAndContinuousAtTheExtensions) {
  for (const FvCase& k : fvCases()) {
    const double A = k.a * k.fal;
    const ThelenForceVelocityCurve& c = k.curve;
    auto v = [&](double F) { return calcThelenNormFiberVelocity(k.a, k.fal, F, c); };
    auto dv = [&](double F) { return calcThelenNormFiberVelocityDerivative(k.a, k.fal, F, c); };
    double previous = v(-0.5 * A);
    for (int i = 1; i <= 2000; ++i) {
      const double F = -0.5 * A + i * (3 * c.flen * A) / 2000;
      const double now = v(F);
      EXPECT_GT(now, previous) << "F = " << F;
      EXPECT_GT(dv(F), 0) << "F = " << F;
      previous = now;
    }
    // The linear pieces meet the curve in value and slope at 0 and at the
    // threshold.
    for (double F0 : {0.0, c.linearExtrapThreshold * A * c.flen}) {
      const double e = 1e-9 * A;
      EXPECT_NEAR(v(F0 - e), v(F0 + e), 1e-7 * (1 + std::abs(v(F0)))) << F0;
      EXPECT_NEAR(dv(F0 - e), dv(F0 + e), 1e-6 * dv(F0)) << F0;
    }
    // Away from the joints the slope is the derivative of the velocity.
    for (double F : {-0.3 * A, 0.2 * A, 0.8 * A, 1.1 * A, 1.5 * A, 2.5 * A}) {
      EXPECT_NEAR(dv(F), centralDifference(v, F, 1e-7 * A), 1e-6 * dv(F)) << F;
    }
  }
}

TEST(Thelen2003Curves, ForceVelocityInversionInvertsTheCurve) {
  for (const FvCase& k : fvCases()) {
    const ThelenForceVelocityCurve& c = k.curve;
    const double A = k.a * k.fal;
    const double fastest = -(0.25 + 0.75 * k.a);
    for (int i = 0; i <= 40; ++i) {
      const double target = fastest + i * (1.5 - fastest) / 40;
      const ThelenForceVelocityInverse r =
          calcThelenForceVelocityMultiplier(k.a, k.fal, target, 1e-12, 100, c);
      ASSERT_TRUE(r.converged) << target;
      EXPECT_LT(r.iterations, 30);
      EXPECT_NEAR(calcThelenNormFiberVelocity(k.a, k.fal, r.multiplier * A, c), target, 1e-9)
          << "a = " << k.a << ", velocity " << target;
    }
    // Round trip from the multiplier side.
    for (double fv : {0.05, 0.5, 1.0, 1.3, 1.7}) {
      const double vel = calcThelenNormFiberVelocity(k.a, k.fal, fv * A, c);
      const ThelenForceVelocityInverse r =
          calcThelenForceVelocityMultiplier(k.a, k.fal, vel, 1e-12, 100, c);
      EXPECT_NEAR(r.multiplier, fv, 1e-9) << fv;
    }
    // Isometric: f_V = 1 without a step. Faster than the zero-force speed:
    // the multiplier is floored at 0.
    const ThelenForceVelocityInverse iso =
        calcThelenForceVelocityMultiplier(k.a, k.fal, 0, 1e-12, 100, c);
    EXPECT_EQ(iso.multiplier, 1.0);
    EXPECT_EQ(iso.iterations, 1);
    EXPECT_EQ(
        calcThelenForceVelocityMultiplier(k.a, k.fal, 1.5 * fastest, 1e-12, 100, c).multiplier,
        0.0);
  }
  // No active force (f_AL underflowed): cannot invert.
  const ThelenForceVelocityInverse bad =
      calcThelenForceVelocityMultiplier(0.5, 0.0, 0.1, 1e-8, 100, {0.3, 1.8, 0.95});
  EXPECT_FALSE(bad.converged);
  EXPECT_TRUE(std::isnan(bad.multiplier));
}

}  // namespace
}  // namespace kinesim
