// Failures: messages name the time and the cause; exceptions thrown by the
// system come back unchanged; recoverable failures are retried; invalid
// options are rejected before CVODE sees them.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>

#include "core/cvode/integrator.h"
#include "lambda_ode.h"

namespace kinesim::cvode {
namespace {

using test::LambdaOde;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// What integrate() throws, as text; fails the test if it does not throw.
std::string failureOf(OdeSystem& system, double tFinal, double* y, const Options& options = {}) {
  try {
    integrate(system, 0, tFinal, y, options);
  } catch (const CvodeError& e) {
    return e.what();
  }
  ADD_FAILURE() << "integrate() did not throw";
  return "";
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(FailureTest, NaNDerivativeNamesTimeComponentAndCause) {
  LambdaOde system(2, [](double t, const double* y, double* ydot) {
    ydot[0] = -y[0];
    ydot[1] = t > 0.3 ? kNaN : -2 * y[1];
    return true;
  });
  double y[2] = {1, 1};
  const std::string message = failureOf(system, 1, y);
  std::printf("NaN derivative: %s\n", message.c_str());
  EXPECT_TRUE(contains(message, "CVODE failed at t = 0.3")) << message;
  // CVODE shrinks its steps to stay short of t = 0.3 until t stops advancing.
  EXPECT_TRUE(contains(message, "step size fell below the round-off of t")) << message;
  EXPECT_TRUE(contains(message, "y'[1] = nan")) << message;
  EXPECT_TRUE(contains(message, "(step size ")) << message;
  // y is left at the last accepted state, on the exact solution.
  EXPECT_NEAR(y[0], std::exp(-0.3), 1e-4);
  EXPECT_FALSE(std::isnan(y[1]));
}

TEST(FailureTest, NaNAtTheStartIsAFirstEvaluationFailure) {
  LambdaOde system(1, [](double, const double*, double* ydot) {
    ydot[0] = kNaN;
    return true;
  });
  double y[1] = {1};
  const std::string message = failureOf(system, 1, y);
  EXPECT_TRUE(contains(message, "CVODE failed at t = 0 s")) << message;
  EXPECT_TRUE(contains(message, "failed at the first evaluation")) << message;
  EXPECT_EQ(y[0], 1.0);
}

TEST(FailureTest, ErrorTestFailureAtTheMinimumStepIsReported) {
  LambdaOde system(1, [](double t, const double*, double* ydot) {
    ydot[0] = 50 * std::cos(50 * t);
    return true;
  });
  Options options;
  options.relativeTolerance = 1e-10;
  options.absoluteTolerance = 1e-12;
  options.minStep = 0.5;  // far too coarse for a 50 rad/s oscillation
  double y[1] = {0};
  const std::string message = failureOf(system, 10, y, options);
  std::printf("error test: %s\n", message.c_str());
  EXPECT_TRUE(contains(message, "CVODE failed at t = 0 s: the error test failed repeatedly"))
      << message;
  EXPECT_TRUE(contains(message, "[CV_ERR_FAILURE] (step size 0.5)")) << message;
}

TEST(FailureTest, ReturningFalseIsRetriedWithSmallerSteps) {
  int failuresLeft = 3;
  LambdaOde system(1, [&](double t, const double* y, double* ydot) {
    if (t > 0.5 && failuresLeft > 0) {
      --failuresLeft;
      return false;
    }
    ydot[0] = -y[0];
    return true;
  });
  double y[1] = {1};
  const Result result = integrate(system, 0, 1, y, Options());
  EXPECT_EQ(failuresLeft, 0);
  EXPECT_NEAR(y[0], std::exp(-1.0), 1e-6);
  EXPECT_EQ(result.finalTime, 1.0);
}

TEST(FailureTest, PersistentFalseFailsWithAMessage) {
  LambdaOde system(1, [](double t, const double* y, double* ydot) {
    ydot[0] = -y[0];
    return t <= 0.25;
  });
  double y[1] = {1};
  const std::string message = failureOf(system, 1, y);
  EXPECT_TRUE(contains(message, "CVODE failed at t = 0.25")) << message;
  EXPECT_TRUE(contains(message, "calcDerivative returned false at t = 0.25")) << message;
}

TEST(FailureTest, ExceptionsFromTheSystemPropagateUnchanged) {
  struct ModelBroke : std::logic_error {
    using std::logic_error::logic_error;
  };
  double lastStep = 0;
  LambdaOde system(
      1,
      [](double t, const double* y, double* ydot) {
        if (t > 0.1) throw ModelBroke("muscle fibre length went negative");
        ydot[0] = -y[0];
        return true;
      },
      [&](double t, double*) {
        lastStep = t;
        return StepAction::Continue;
      });
  double y[1] = {1};
  try {
    integrate(system, 0, 1, y, Options());
    FAIL() << "no exception";
  } catch (const ModelBroke& e) {
    EXPECT_STREQ(e.what(), "muscle fibre length went negative");
  }
  // y is the last accepted state.
  EXPECT_GT(lastStep, 0);
  EXPECT_LE(lastStep, 0.1);
  EXPECT_NEAR(y[0], std::exp(-lastStep), 1e-5);
}

TEST(FailureTest, ExceptionsFromHandleStepPropagate) {
  LambdaOde system(
      1,
      [](double, const double* y, double* ydot) {
        ydot[0] = -y[0];
        return true;
      },
      [](double t, double*) -> StepAction {
        if (t > 0.2) throw std::runtime_error("report file is full");
        return StepAction::Continue;
      });
  double y[1] = {1};
  EXPECT_THROW(integrate(system, 0, 1, y, Options()), std::runtime_error);
}

TEST(FailureTest, MaxStepsIsEnforced) {
  LambdaOde system(1, [](double, const double* y, double* ydot) {
    ydot[0] = -y[0];
    return true;
  });
  Options options;
  options.maxSteps = 10;
  options.maxStep = 0.01;
  double y[1] = {1};
  const std::string message = failureOf(system, 1, y, options);
  EXPECT_TRUE(contains(message, "took maxSteps = 10 steps without reaching t = 1 s")) << message;
  EXPECT_EQ(system.handledSteps, 10);
}

TEST(FailureTest, InvalidOptionsAndStatesAreRejected) {
  LambdaOde system(2, [](double, const double* y, double* ydot) {
    ydot[0] = y[1];
    ydot[1] = -y[0];
    return true;
  });
  auto rejected = [&](Options options, const std::string& part, double tFinal = 1, double y1 = 0) {
    double y[2] = {1, y1};
    const std::string message = failureOf(system, tFinal, y, options);
    EXPECT_TRUE(contains(message, part)) << message;
  };
  Options o;
  o.relativeTolerance = -1;
  rejected(o, "relative tolerance must be finite and >= 0 (got -1)");
  o = Options();
  o.absoluteTolerances = {1e-6};
  rejected(o, "absoluteTolerances needs one value per state (2) (got 1)");
  o = Options();
  o.relativeTolerance = 0;
  o.absoluteTolerance = 0;
  rejected(o, "must be > 0 when the relative tolerance is 0");
  o = Options();
  o.minStep = 0.1;
  o.maxStep = 0.01;
  rejected(o, "minStep must not exceed maxStep");
  o = Options();
  o.maxOrder = 6;
  rejected(o, "maxOrder must be 0 (default) or 1 to 5");
  rejected(Options(), "the final time must be finite and >= t0", -1);
  rejected(Options(), "the initial state y0[1] = nan is not finite", 1, kNaN);

  LambdaOde empty(0, [](double, const double*, double*) { return true; });
  double none[1] = {0};
  EXPECT_TRUE(contains(failureOf(empty, 1, none), "at least one state"));
}

TEST(FailureTest, ModifiedStateMustBeFinite) {
  LambdaOde system(
      1,
      [](double, const double* y, double* ydot) {
        ydot[0] = -y[0];
        return true;
      },
      [](double, double* y) {
        y[0] = kNaN;
        return StepAction::Modified;
      });
  double y[1] = {1};
  const std::string message = failureOf(system, 1, y);
  EXPECT_TRUE(contains(message, "restart state at t = ")) << message;
}

}  // namespace
}  // namespace kinesim::cvode
