// Exponential decay y_i' = -k_i y_i against its exact solution: accuracy
// follows the tolerances, for BDF and Adams, and the one-step Integrator's
// stepping and interpolation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "core/cvode/integrator.h"
#include "lambda_ode.h"

namespace kinesim::cvode {
namespace {

using test::LambdaOde;

// Rates from slow to fairly stiff.
const std::vector<double> kRates = {0.5, 5.0, 50.0};

LambdaOde makeDecay() {
  return LambdaOde(3, [](double, const double* y, double* ydot) {
    for (int i = 0; i < 3; ++i) ydot[i] = -kRates[i] * y[i];
    return true;
  });
}

double exact(int i, double t) { return std::exp(-kRates[i] * t); }

// Largest error relative to the tolerance's scale (rtol * |y| + atol).
double errorAt(double t, const double* y, double tolerance) {
  double worst = 0;
  for (int i = 0; i < 3; ++i) {
    const double scale = tolerance * std::abs(exact(i, t)) + tolerance;
    worst = std::max(worst, std::abs(y[i] - exact(i, t)) / scale);
  }
  return worst;
}

TEST(DecayTest, ErrorFollowsTheTolerances) {
  LambdaOde system = makeDecay();
  double previousError = 1e300;
  long previousSteps = 0;
  for (double tolerance : {1e-4, 1e-6, 1e-8, 1e-10}) {
    Options options;
    options.relativeTolerance = options.absoluteTolerance = tolerance;
    double y[3] = {1, 1, 1};
    const Result result = integrate(system, 0, 2, y, options);
    double absoluteError = 0;
    for (int i = 0; i < 3; ++i)
      absoluteError = std::max(absoluteError, std::abs(y[i] - exact(i, 2)));
    const double scaled = errorAt(2, y, tolerance);
    std::printf("tol %g: max |error| %.3g (%.3g x tol), %ld steps, %ld f\n", tolerance,
                absoluteError, scaled, result.steps, result.derivativeEvaluations);
    // CVODE controls the local error; the global error stays within a small
    // multiple of the tolerance for this well-conditioned problem.
    EXPECT_LT(scaled, 10.0) << "tolerance " << tolerance;
    EXPECT_LT(absoluteError, previousError) << "tolerance " << tolerance;
    EXPECT_GT(result.steps, previousSteps) << "tolerance " << tolerance;
    previousError = absoluteError;
    previousSteps = result.steps;
  }
}

TEST(DecayTest, AdamsIsAccurateToo) {
  LambdaOde system = makeDecay();
  Options options;
  options.method = Method::Adams;
  options.relativeTolerance = options.absoluteTolerance = 1e-8;
  double y[3] = {1, 1, 1};
  const Result result = integrate(system, 0, 2, y, options);
  EXPECT_LT(errorAt(2, y, 1e-8), 10.0);
  EXPECT_GT(result.lastOrder, 0);
}

TEST(DecayTest, HandleStepSeesEveryAcceptedStepInOrder) {
  std::vector<double> times;
  LambdaOde system(
      1,
      [](double, const double* y, double* ydot) {
        ydot[0] = -y[0];
        return true;
      },
      [&](double t, double* y) {
        times.push_back(t);
        EXPECT_NEAR(y[0], std::exp(-t), 1e-6);
        return StepAction::Continue;
      });
  Options options;
  options.relativeTolerance = options.absoluteTolerance = 1e-8;
  options.maxStep = 0.01;
  double y[1] = {1};
  const Result result = integrate(system, 0, 1, y, options);
  ASSERT_EQ(static_cast<long>(times.size()), result.steps);
  EXPECT_EQ(times.back(), 1.0);  // the stop time is hit exactly
  double previous = 0, longest = 0;
  for (double t : times) {
    EXPECT_GT(t, previous);
    longest = std::max(longest, t - previous);
    previous = t;
  }
  EXPECT_LE(longest, 0.01 * (1 + 1e-12));
  EXPECT_GE(result.steps, 100);
  EXPECT_LE(result.lastStepSize, 0.01 * (1 + 1e-12));
  EXPECT_NE(result.message.find("reached t = 1 s"), std::string::npos) << result.message;
}

TEST(DecayTest, OneStepIntegratorAndInterpolation) {
  LambdaOde system = makeDecay();
  Options options;
  options.relativeTolerance = options.absoluteTolerance = 1e-9;
  const double y0[3] = {1, 1, 1};
  Integrator integrator(system, 0, y0, options);
  EXPECT_EQ(integrator.getSize(), 3);
  EXPECT_EQ(integrator.getTime(), 0.0);
  int steps = 0;
  double worstInterpolated = 0;
  while (integrator.getTime() < 0.5) {
    const double before = integrator.getTime();
    const double t = integrator.step(0.5);
    ++steps;
    EXPECT_GT(t, before);
    EXPECT_EQ(t, integrator.getTime());
    // Larger than at the end: the first steps run at low order.
    EXPECT_LT(errorAt(t, integrator.getState(), 1e-9), 25.0);
    double y[3];
    const double middle = 0.5 * (before + t);
    integrator.interpolate(middle, y);
    worstInterpolated = std::max(worstInterpolated, errorAt(middle, y, 1e-9));
  }
  std::printf("one-step: %d steps to t = 0.5, worst interpolation error %.3g x tol\n", steps,
              worstInterpolated);
  EXPECT_EQ(integrator.getTime(), 0.5);
  EXPECT_EQ(integrator.getStatistics().steps, steps);
  EXPECT_LT(worstInterpolated, 25.0);
  EXPECT_EQ(integrator.step(0.5), 0.5);  // already there: no step
  EXPECT_EQ(integrator.getStatistics().steps, steps);
  double y[3];
  EXPECT_THROW(integrator.interpolate(0.75, y), CvodeError);  // beyond the last step
  EXPECT_THROW(integrator.step(0.25), CvodeError);            // backwards
  // Continuing to a later stop time works after reaching the first one.
  while (integrator.getTime() < 1.0) integrator.step(1.0);
  EXPECT_LT(errorAt(1.0, integrator.getState(), 1e-9), 25.0);
}

TEST(DecayTest, ZeroLengthIntervalTakesNoStep) {
  LambdaOde system = makeDecay();
  double y[3] = {1, 2, 3};
  const Result result = integrate(system, 1.5, 1.5, y, Options());
  EXPECT_EQ(result.steps, 0);
  EXPECT_EQ(result.finalTime, 1.5);
  EXPECT_EQ(y[1], 2.0);
  EXPECT_EQ(system.handledSteps, 0);
}

}  // namespace
}  // namespace kinesim::cvode
