// Test helper: an OdeSystem made of lambdas, so each test states its ODE in
// a few lines.
#pragma once

#include <functional>
#include <utility>

#include "core/cvode/ode_system.h"

namespace kinesim::cvode::test {

class LambdaOde : public OdeSystem {
 public:
  using Derivative = std::function<bool(double t, const double* y, double* ydot)>;
  using StepHandler = std::function<StepAction(double t, double* y)>;

  LambdaOde(int size, Derivative derivative, StepHandler handler = nullptr)
      : size_(size), derivative_(std::move(derivative)), handler_(std::move(handler)) {}

  int getSize() const override { return size_; }
  bool calcDerivative(double t, const double* y, double* ydot) override {
    return derivative_(t, y, ydot);
  }
  StepAction handleStep(double t, double* y) override {
    ++handledSteps;
    return handler_ ? handler_(t, y) : StepAction::Continue;
  }

  long handledSteps = 0;

 private:
  int size_;
  Derivative derivative_;
  StepHandler handler_;
};

}  // namespace kinesim::cvode::test
