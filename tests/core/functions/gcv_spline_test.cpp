// GCVSpline: fitted by Simbody's SplineFitter exactly as OpenSim does,
// interpolating quintic samples, GCVSPL's extrapolation outside the data, the
// stored-coefficient form and the sizes the inverse-dynamics tool uses.
#include <gtest/gtest.h>

#include <SimTKmath.h>

#include <cmath>
#include <random>
#include <vector>

#include "core/error.h"
#include "core/functions/function_types.h"
#include "tests/core/functions/derivative_check.h"

namespace kinesim {
namespace {

double quintic(double t) {
  return 1 + 2 * t - t * t + 0.5 * std::pow(t, 3) - 0.2 * std::pow(t, 4) + 0.05 * std::pow(t, 5);
}
double quinticSlope(double t) {
  return 2 - 2 * t + 1.5 * t * t - 0.8 * std::pow(t, 3) + 0.25 * std::pow(t, 4);
}
double quinticCurvature(double t) { return -2 + 3 * t - 2.4 * t * t + std::pow(t, 3); }

struct Samples {
  std::vector<double> x, y;
};

Samples sampleQuintic(int n, double a, double b) {
  Samples s;
  for (int i = 0; i < n; ++i) {
    const double t = a + (b - a) * i / (n - 1);
    s.x.push_back(t);
    s.y.push_back(quintic(t));
  }
  return s;
}

TEST(GCVSpline, InterpolatesAQuinticsSamplesNearTheMiddle) {
  // 61 samples on [0, 3]; the natural end conditions only disturb the ends.
  const Samples s = sampleQuintic(61, 0.0, 3.0);
  const FunctionPtr f = makeGCVSpline(3, s.x, s.y);
  EXPECT_EQ(f->getTypeName(), "GCVSpline");
  for (double t : {1.2, 1.37, 1.5, 1.61, 1.8}) {
    EXPECT_NEAR(f->calcValue(t), quintic(t), 1e-11) << t;
    EXPECT_NEAR(f->calcDerivative1(t), quinticSlope(t), 1e-9) << t;
    EXPECT_NEAR(f->calcDerivative2(t), quinticCurvature(t), 1e-7) << t;
  }
  // At the samples it passes through the data (error variance 0).
  for (int i = 0; i < 61; i += 7) EXPECT_NEAR(f->calcValue(s.x[i]), s.y[i], 1e-12) << i;
  for (double t : {0.13, 1.37, 2.81}) test::expectDerivativesMatchDifferences(*f, {t});
}

TEST(GCVSpline, GivesSimbodysSplineFitterNumbersInsideTheData) {
  const Samples s = sampleQuintic(28, -1.0, 2.0);
  const FunctionPtr f = makeGCVSpline(3, s.x, s.y);
  const SimTK::Vector x(28, s.x.data()), y(28, s.y.data());
  SimTK::Spline reference =
      SimTK::SplineFitter<SimTK::Real>::fitFromErrorVariance(5, x, y, 0.0).getSpline();
  for (double t : {-1.0, -0.55, 0.0, 0.4321, 1.99, 2.0}) {
    EXPECT_EQ(f->calcValue(t), reference.calcValue(t)) << t;
    EXPECT_EQ(f->calcDerivative1(t), reference.calcDerivative(1, t)) << t;
    EXPECT_EQ(f->calcDerivative2(t), reference.calcDerivative(2, t)) << t;
  }
}

TEST(GCVSpline, ContinuesAsAPolynomialOfDegreeHalfOrderMinusOneOutsideTheData) {
  // GCVSPL's splder, which OpenSim's release builds reach outside the data:
  // a quintic natural spline goes on as a quadratic (value, slope and
  // curvature continuous; third derivative 0).
  const Samples s = sampleQuintic(40, 0.0, 2.0);
  const FunctionPtr f = makeGCVSpline(3, s.x, s.y);
  for (double end : {0.0, 2.0}) {
    const double v = f->calcValue(end);
    const double d1 = f->calcDerivative1(end);
    const double d2 = f->calcDerivative2(end);
    for (double dt : {1e-9, 0.05, 0.5, 3.0}) {
      const double t = end == 0.0 ? -dt : end + dt;
      const double u = t - end;
      EXPECT_NEAR(f->calcValue(t), v + d1 * u + 0.5 * d2 * u * u, 1e-9 * (1 + u * u)) << t;
      EXPECT_NEAR(f->calcDerivative1(t), d1 + d2 * u, 1e-9 * (1 + std::abs(u))) << t;
      EXPECT_NEAR(f->calcDerivative2(t), d2, 1e-9) << t;
      EXPECT_EQ(f->calcDerivative({0, 0, 0}, &t), 0.0) << t;
    }
  }
  // A cubic (half order 2) goes on as a straight line.
  const FunctionPtr cubic = makeGCVSpline(2, s.x, s.y);
  EXPECT_NEAR(cubic->calcDerivative2(2.5), 0.0, 1e-12);
  EXPECT_NEAR(cubic->calcValue(2.5), cubic->calcValue(2.0) + 0.5 * cubic->calcDerivative1(2.0),
              1e-10);
}

TEST(GCVSpline, StoredCoefficientsGiveTheSameSpline) {
  const Samples s = sampleQuintic(30, 0.0, 1.5);
  const SimTK::Vector x(30, s.x.data()), y(30, s.y.data());
  SimTK::Spline fitted =
      SimTK::SplineFitter<SimTK::Real>::fitFromErrorVariance(5, x, y, 0.0).getSpline();
  const SimTK::Vector& c = fitted.getControlPointValues();
  const FunctionPtr stored =
      makeGCVSplineFromCoefficients(3, s.x, std::vector<double>(&c[0], &c[0] + c.size()));
  const FunctionPtr refit = makeGCVSpline(3, s.x, s.y);
  for (double t : {-0.5, 0.0, 0.3, 0.77, 1.5, 2.0}) {
    EXPECT_EQ(stored->calcValue(t), refit->calcValue(t)) << t;
    EXPECT_EQ(stored->calcDerivative1(t), refit->calcDerivative1(t)) << t;
    EXPECT_EQ(stored->calcDerivative2(t), refit->calcDerivative2(t)) << t;
  }
  EXPECT_THROW(makeGCVSplineFromCoefficients(3, s.x, {1.0, 2.0}), Error);
}

TEST(GCVSpline, NegativeErrorVarianceSmoothsByCrossValidation) {
  std::mt19937 random(7);
  std::normal_distribution<double> noise(0.0, 0.01);
  Samples s = sampleQuintic(50, 0.0, 2.0);
  for (double& v : s.y) v += noise(random);
  const FunctionPtr smooth = makeGCVSpline(3, s.x, s.y, -1.0);
  const SimTK::Vector x(50, s.x.data()), y(50, s.y.data());
  SimTK::Spline reference = SimTK::SplineFitter<SimTK::Real>::fitFromGCV(5, x, y).getSpline();
  double worstFromData = 0;
  for (int i = 0; i < 50; ++i) {
    EXPECT_EQ(smooth->calcValue(s.x[i]), reference.calcValue(s.x[i])) << i;
    worstFromData = std::max(worstFromData, std::abs(smooth->calcValue(s.x[i]) - s.y[i]));
  }
  EXPECT_GT(worstFromData, 1e-3);  // it does not pass through the noise
}

// The sample counts ID meets (a swing, a trial, a long trial); the time each
// fit takes is measured by bench/io_bench (BM_GCVSplineFit).
TEST(GCVSpline, FitsTheSampleCountsOfInverseDynamics) {
  for (int n : {28, 101, 1000}) {
    const Samples s = sampleQuintic(n, 0.0, 2.5);
    const FunctionPtr f = makeGCVSpline(3, n, s.x.data(), s.y.data());
    EXPECT_NEAR(f->calcValue(1.2345), quintic(1.2345), 1e-7) << n;
    EXPECT_NEAR(f->calcDerivative1(1.2345), quinticSlope(1.2345), 1e-5) << n;
  }
}

TEST(GCVSpline, RejectsTooFewOrUnorderedSamples) {
  EXPECT_THROW(makeGCVSpline(3, {0, 1, 2, 3, 4}, {0, 1, 2, 3, 4}), Error);  // needs 6
  EXPECT_THROW(makeGCVSpline(3, {0, 1, 2, 2, 4, 5}, {0, 1, 2, 3, 4, 5}), Error);
  EXPECT_THROW(makeGCVSpline(3, {0, 1, 2, 3, 4, 5}, {0, 1, 2}), Error);
  EXPECT_THROW(makeGCVSpline(0, {0, 1}, {0, 1}), Error);
  EXPECT_NO_THROW(makeGCVSpline(1, {0, 1}, {0, 1}));
}

}  // namespace
}  // namespace kinesim
