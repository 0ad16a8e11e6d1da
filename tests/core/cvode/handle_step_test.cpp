// handleStep: changing y in place restarts CVODE from the new state (tested
// by projecting a harmonic oscillator onto its circle, and by resets of a
// decay), and Stop cancels the run at that step.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/cvode/integrator.h"
#include "lambda_ode.h"

namespace kinesim::cvode {
namespace {

using test::LambdaOde;

// x' = -y, y' = x from (1, 0): (cos t, sin t), on the unit circle.
bool rotate(double, const double* y, double* ydot) {
  ydot[0] = -y[1];
  ydot[1] = y[0];
  return true;
}

double radius(const double* y) { return std::hypot(y[0], y[1]); }

struct CircleRun {
  Result result;
  double y[2];
  long projections = 0;
  double worstDriftBeforeProjection = 0;  // |r - 1| CVODE's steps produce
  double worstDriftAfterHandling = 0;     // |r - 1| the integration continues from
};

CircleRun runCircle(bool project) {
  CircleRun run;
  run.y[0] = 1;
  run.y[1] = 0;
  LambdaOde system(2, rotate, [&](double, double* y) {
    run.worstDriftBeforeProjection =
        std::max(run.worstDriftBeforeProjection, std::abs(radius(y) - 1));
    StepAction action = StepAction::Continue;
    // Restart only when the drift matters, as a constraint projection would.
    if (project && std::abs(radius(y) - 1) > 1e-12) {
      const double r = radius(y);
      y[0] /= r;
      y[1] /= r;
      ++run.projections;
      action = StepAction::Modified;
    }
    run.worstDriftAfterHandling = std::max(run.worstDriftAfterHandling, std::abs(radius(y) - 1));
    return action;
  });
  Options options;
  options.relativeTolerance = 1e-7;
  options.absoluteTolerance = 1e-9;
  run.result = integrate(system, 0, 10, run.y, options);
  std::printf(
      "circle %s projection: %ld steps, %ld restarts, %ld f, drift %.3g before / %.3g after, "
      "final (%.9f, %.9f) vs (%.9f, %.9f)\n",
      project ? "with" : "without", run.result.steps, run.result.restarts,
      run.result.derivativeEvaluations, run.worstDriftBeforeProjection, run.worstDriftAfterHandling,
      run.y[0], run.y[1], std::cos(10.0), std::sin(10.0));
  return run;
}

TEST(HandleStepTest, ProjectionKeepsTheOscillatorOnItsCircle) {
  const CircleRun free = runCircle(false);
  const CircleRun projected = runCircle(true);
  // Without projection the radius drifts well beyond 1e-10 ...
  EXPECT_GT(free.worstDriftAfterHandling, 1e-8);
  EXPECT_EQ(free.result.restarts, 0);
  // ... with it, every step continues from the circle.
  EXPECT_LT(projected.worstDriftAfterHandling, 1e-10);
  EXPECT_LT(std::abs(radius(projected.y) - 1), 1e-10);
  EXPECT_GT(projected.projections, 0);
  EXPECT_EQ(projected.result.restarts, projected.projections);
  // Restarts must not spoil the phase: still the exact solution.
  EXPECT_NEAR(projected.y[0], std::cos(10.0), 1e-5);
  EXPECT_NEAR(projected.y[1], std::sin(10.0), 1e-5);
  EXPECT_EQ(projected.result.finalTime, 10.0);
  EXPECT_NE(projected.result.message.find(std::to_string(projected.projections) + " restarts"),
            std::string::npos)
      << projected.result.message;
}

TEST(HandleStepTest, RestartContinuesFromTheModifiedState) {
  // y' = -y, reset to 1 whenever it falls below 0.5: after a reset at tr the
  // solution is exp(-(t - tr)).
  double lastReset = 0;
  int resets = 0;
  LambdaOde system(
      1,
      [](double, const double* y, double* ydot) {
        ydot[0] = -y[0];
        return true;
      },
      [&](double t, double* y) {
        EXPECT_NEAR(y[0], std::exp(-(t - lastReset)), 1e-6) << "t = " << t;
        if (y[0] >= 0.5) return StepAction::Continue;
        y[0] = 1;
        lastReset = t;
        ++resets;
        return StepAction::Modified;
      });
  Options options;
  options.relativeTolerance = 1e-8;
  double y[1] = {1};
  const Result result = integrate(system, 0, 5, y, options);
  EXPECT_GE(resets, 7);  // ln 2 = 0.69 per cycle
  EXPECT_EQ(result.restarts, resets);
  EXPECT_NEAR(y[0], std::exp(-(5 - lastReset)), 1e-6);
}

TEST(HandleStepTest, StopCancelsAtThatStep) {
  double stoppedAt = -1;
  LambdaOde system(
      1,
      [](double, const double* y, double* ydot) {
        ydot[0] = -y[0];
        return true;
      },
      [&](double t, double*) {
        EXPECT_LT(stoppedAt, 0) << "handleStep called after Stop";
        if (t < 0.5) return StepAction::Continue;
        stoppedAt = t;
        return StepAction::Stop;
      });
  double y[1] = {1};
  const Result result = integrate(system, 0, 2, y, Options());
  EXPECT_TRUE(result.cancelled);
  EXPECT_EQ(result.finalTime, stoppedAt);
  EXPECT_GE(result.finalTime, 0.5);
  EXPECT_LT(result.finalTime, 2.0);
  EXPECT_EQ(result.steps, system.handledSteps);
  EXPECT_NEAR(y[0], std::exp(-result.finalTime), 1e-6);
  EXPECT_NE(result.message.find("cancelled by handleStep at t = "), std::string::npos)
      << result.message;
}

}  // namespace
}  // namespace kinesim::cvode
