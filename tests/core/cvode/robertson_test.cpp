// The stiff Robertson chemical kinetics problem (CVODE's own classic example),
// with its well-known solution at t = 40: BDF with the dense solver must get
// it in few steps, with finite-difference and analytic Jacobians alike.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/cvode/integrator.h"

namespace kinesim::cvode {
namespace {

class Robertson : public OdeSystem {
 public:
  explicit Robertson(bool analyticJacobian) : analytic_(analyticJacobian) {}
  int getSize() const override { return 3; }
  bool calcDerivative(double, const double* y, double* ydot) override {
    ydot[0] = -0.04 * y[0] + 1e4 * y[1] * y[2];
    ydot[2] = 3e7 * y[1] * y[1];
    ydot[1] = -ydot[0] - ydot[2];
    return true;
  }
  bool providesJacobian() const override { return analytic_; }
  bool calcJacobian(double, const double* y, const double*, double* j) override {
    auto at = [j](int row, int column) -> double& { return j[row + 3 * column]; };
    at(0, 0) = -0.04;
    at(0, 1) = 1e4 * y[2];
    at(0, 2) = 1e4 * y[1];
    at(2, 1) = 6e7 * y[1];
    for (int c = 0; c < 3; ++c) at(1, c) = -at(0, c) - at(2, c);
    return true;
  }

 private:
  bool analytic_;
};

Options robertsonOptions() {
  Options options;
  options.relativeTolerance = 1e-4;
  // y2 is of order 1e-5: it needs its own, much smaller absolute tolerance.
  options.absoluteTolerances = {1e-8, 1e-14, 1e-6};
  return options;
}

Result solve(bool analyticJacobian, double y[3]) {
  Robertson system(analyticJacobian);
  y[0] = 1;
  y[1] = y[2] = 0;
  const Result result = integrate(system, 0, 40, y, robertsonOptions());
  std::printf("Robertson (%s Jacobian): y = %.6g %.6g %.6g; %ld steps, %ld f, %ld J, %ld etf\n",
              analyticJacobian ? "analytic" : "finite-difference", y[0], y[1], y[2], result.steps,
              result.derivativeEvaluations, result.jacobianEvaluations, result.errorTestFailures);
  return result;
}

void expectKnownSolution(const double y[3]) {
  EXPECT_NEAR(y[0], 0.7158, 2e-4);
  EXPECT_NEAR(y[1], 9.185e-6, 3e-9);
  EXPECT_NEAR(y[2], 0.2842, 2e-4);
  EXPECT_NEAR(y[0] + y[1] + y[2], 1.0, 1e-6);  // mass is conserved
}

TEST(RobertsonTest, BdfWithFiniteDifferenceJacobianMatchesKnownSolution) {
  double y[3];
  const Result result = solve(false, y);
  expectKnownSolution(y);
  EXPECT_FALSE(result.cancelled);
  EXPECT_EQ(result.finalTime, 40.0);
  // Stiff: an explicit method would need ~1e5 steps here.
  EXPECT_LT(result.steps, 300);
  EXPECT_GT(result.jacobianEvaluations, 0);
  EXPECT_EQ(result.restarts, 0);
}

TEST(RobertsonTest, AnalyticJacobianGivesTheSameAnswerWithFewerEvaluations) {
  double yFd[3], yAnalytic[3];
  const Result fd = solve(false, yFd);
  const Result analytic = solve(true, yAnalytic);
  expectKnownSolution(yAnalytic);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(yAnalytic[i], yFd[i], 1e-4 * std::abs(yFd[i]) + 1e-10);
  EXPECT_GT(analytic.jacobianEvaluations, 0);
  EXPECT_LT(analytic.derivativeEvaluations, fd.derivativeEvaluations);
}

}  // namespace
}  // namespace kinesim::cvode
