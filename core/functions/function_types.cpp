// The closed-form function types: Constant, LinearFunction,
// PolynomialFunction, MultiplierFunction, Sine and StepFunction. OpenSim
// evaluates most of these through Simbody's Function_ classes (Constant,
// Linear, Polynomial, Step); we repeat Simbody's arithmetic in the same order
// so the numbers agree to the last bit. The spline types live in
// simm_spline.cpp, piecewise_functions.cpp and gcv_spline.cpp.
#include "core/functions/function_types.h"

#include <SimTKcommon.h>  // stepAny and its derivatives, for StepFunction

#include <cmath>
#include <limits>
#include <utility>

#include "core/error.h"
#include "core/functions/function_impl.h"

namespace kinesim {

namespace {

using detail::checkDerivativeOrder;
using detail::FunctionBase;

constexpr int kAnyOrder = std::numeric_limits<int>::max();

class ConstantFunction final : public FunctionBase {
 public:
  explicit ConstantFunction(double value) : value_(value) {}
  std::string getTypeName() const override { return "Constant"; }
  // As OpenSim's Constant (a SimTK::Function::Constant with no arguments).
  int getArgumentSize() const override { return 0; }
  int getMaxDerivativeOrder() const override { return kAnyOrder; }
  double calcValue(const double*) const override { return value_; }
  double calcPartialDerivative(const int*, int order, const double*) const override {
    checkDerivativeOrder(*this, order);
    return 0.0;
  }

 private:
  double value_;
};

// f = sum c_i x_i + c_N (Simbody's Function::Linear, which OpenSim uses).
class LinearFunction final : public FunctionBase {
 public:
  explicit LinearFunction(std::vector<double> c) : c_(std::move(c)) {}
  std::string getTypeName() const override { return "LinearFunction"; }
  int getArgumentSize() const override { return static_cast<int>(c_.size()) - 1; }
  int getMaxDerivativeOrder() const override { return kAnyOrder; }
  double calcValue(const double* x) const override {
    const size_t n = c_.size() - 1;
    double value = 0.0;
    for (size_t i = 0; i < n; ++i) value += x[i] * c_[i];
    value += c_[n];
    return value;
  }
  double calcPartialDerivative(const int* components, int order, const double*) const override {
    checkDerivativeOrder(*this, order);
    const int n = getArgumentSize();
    for (int i = 0; i < order; ++i) {
      if (components[i] < 0 || components[i] >= n) {
        throw Error("LinearFunction: derivative component " + std::to_string(components[i]) +
                    " is not one of its " + std::to_string(n) + " arguments.");
      }
    }
    return order == 1 ? c_[components[0]] : 0.0;
  }

 private:
  std::vector<double> c_;  // N slopes, then the intercept
};

// Highest power first, Horner's rule (Simbody's Function::Polynomial).
class PolynomialFunction final : public FunctionBase {
 public:
  explicit PolynomialFunction(std::vector<double> c) : c_(std::move(c)) {}
  std::string getTypeName() const override { return "PolynomialFunction"; }
  int getArgumentSize() const override { return 1; }
  int getMaxDerivativeOrder() const override { return kAnyOrder; }
  double calcValue(const double* x) const override {
    double value = 0.0;
    for (double c : c_) value = value * x[0] + c;
    return value;
  }
  double calcPartialDerivative(const int*, int order, const double* x) const override {
    checkDerivativeOrder(*this, order);
    // d^k/dx^k of c_i x^(n-i) brings the falling factorial (n-i)(n-i-1)...
    const int degree = static_cast<int>(c_.size()) - 1;
    double value = 0.0;
    for (int i = 0; i <= degree - order; ++i) {
      double c = c_[i];
      for (int j = 0; j < order; ++j) c *= degree - i - j;
      value = value * x[0] + c;
    }
    return value;
  }

 private:
  std::vector<double> c_;
};

class MultiplierFunction final : public FunctionBase {
 public:
  MultiplierFunction(FunctionPtr g, double scale) : g_(std::move(g)), scale_(scale) {}
  std::string getTypeName() const override { return "MultiplierFunction"; }
  int getArgumentSize() const override { return g_->getArgumentSize(); }
  int getMaxDerivativeOrder() const override { return g_->getMaxDerivativeOrder(); }
  double calcValue(const double* x) const override { return g_->calcValue(x) * scale_; }
  double calcPartialDerivative(const int* components, int order, const double* x) const override {
    return g_->calcPartialDerivative(components, order, x) * scale_;
  }

 private:
  FunctionPtr g_;
  double scale_;
};

// OpenSim's Sine: amplitude*sin(omega*x + phase) + offset; its n-th
// derivative is amplitude*omega^n*sin(omega*x + phase + n*pi/2).
class SineFunction final : public FunctionBase {
 public:
  SineFunction(double amplitude, double omega, double phase, double offset)
      : amplitude_(amplitude), omega_(omega), phase_(phase), offset_(offset) {}
  std::string getTypeName() const override { return "Sine"; }
  int getArgumentSize() const override { return 1; }
  int getMaxDerivativeOrder() const override { return 10; }  // as OpenSim declares
  double calcValue(const double* x) const override {
    return amplitude_ * std::sin(omega_ * x[0] + phase_) + offset_;
  }
  double calcPartialDerivative(const int*, int order, const double* x) const override {
    checkDerivativeOrder(*this, order);
    return amplitude_ * std::pow(omega_, order) *
           std::sin(omega_ * x[0] + phase_ + order * SimTK::Pi / 2);
  }

 private:
  double amplitude_, omega_, phase_, offset_;
};

// OpenSim's StepFunction is Simbody's Function::Step: startValue up to
// startTime, endValue from endTime on, and Simbody's quintic smooth step
// (zero slope and curvature at both ends) between them.
class StepFunction final : public FunctionBase {
 public:
  StepFunction(double startTime, double endTime, double startValue, double endValue)
      : x0_(startTime),
        x1_(endTime),
        y0_(startValue),
        y1_(endValue),
        yRange_(endValue - startValue),
        oneOverXRange_(1 / (endTime - startTime)),
        sign_(SimTK::sign(oneOverXRange_)) {}
  std::string getTypeName() const override { return "StepFunction"; }
  int getArgumentSize() const override { return 1; }
  int getMaxDerivativeOrder() const override { return 3; }  // as Simbody's Step
  double calcValue(const double* x) const override {
    if ((x[0] - x0_) * sign_ <= 0) return y0_;
    if ((x[0] - x1_) * sign_ >= 0) return y1_;
    return y0_ + SimTK::stepAny(0, 1, x0_, oneOverXRange_, x[0]) * yRange_;
  }
  double calcPartialDerivative(const int*, int order, const double* x) const override {
    checkDerivativeOrder(*this, order);
    if ((x[0] - x0_) * sign_ <= 0 || (x[0] - x1_) * sign_ >= 0) return 0.0;
    switch (order) {
      case 1:
        return SimTK::dstepAny(1, x0_, oneOverXRange_, x[0]) * yRange_;
      case 2:
        return SimTK::d2stepAny(1, x0_, oneOverXRange_, x[0]) * yRange_;
      default:
        return SimTK::d3stepAny(1, x0_, oneOverXRange_, x[0]) * yRange_;
    }
  }

 private:
  double x0_, x1_, y0_, y1_, yRange_, oneOverXRange_, sign_;
};

}  // namespace

FunctionPtr makeConstant(double value) { return std::make_shared<ConstantFunction>(value); }

FunctionPtr makeLinearFunction(std::vector<double> coefficients) {
  if (coefficients.size() < 2) {
    throw Error(
        "LinearFunction: needs N slopes and an intercept (at least 2 coefficients), found " +
        std::to_string(coefficients.size()) + ".");
  }
  return std::make_shared<LinearFunction>(std::move(coefficients));
}

FunctionPtr makePolynomialFunction(std::vector<double> coefficients) {
  if (coefficients.empty())
    throw Error("PolynomialFunction: needs at least 1 coefficient, found 0.");
  return std::make_shared<PolynomialFunction>(std::move(coefficients));
}

FunctionPtr makeMultiplierFunction(FunctionPtr g, double scale) {
  if (!g) throw Error("MultiplierFunction: no function to scale.");
  return std::make_shared<MultiplierFunction>(std::move(g), scale);
}

FunctionPtr makeSine(double amplitude, double omega, double phase, double offset) {
  return std::make_shared<SineFunction>(amplitude, omega, phase, offset);
}

FunctionPtr makeStepFunction(double startTime, double endTime, double startValue, double endValue) {
  if (!(startTime != endTime) || !std::isfinite(startTime) || !std::isfinite(endTime)) {
    throw Error("StepFunction: transition_start_time (" + std::to_string(startTime) +
                ") and transition_end_time (" + std::to_string(endTime) +
                ") must be finite and different.");
  }
  return std::make_shared<StepFunction>(startTime, endTime, startValue, endValue);
}

}  // namespace kinesim
