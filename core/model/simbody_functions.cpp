#include "core/model/simbody_functions.h"

#include <array>
#include <string>

#include "core/error.h"
#include "core/functions/function_types.h"

namespace kinesim {

namespace {

// Copies a SimTK vector into a small stack array: these run inside Simbody's
// realizations, so no heap allocation per call.
constexpr int kMaxArgs = 8;

class CouplerFunction : public SimTK::Function {
 public:
  CouplerFunction(FunctionPtr f, int n, double scale) : f_(std::move(f)), n_(n), scale_(scale) {
    if (n_ > kMaxArgs)
      throw Error("a coupler function takes " + std::to_string(n_) +
                  " arguments; Kinesim supports up to " + std::to_string(kMaxArgs) + ".");
  }
  double calcValue(const SimTK::Vector& x) const override {
    std::array<double, kMaxArgs> a{};
    for (int i = 0; i < n_; ++i) a[i] = x[i];
    return scale_ * f_->calcValue(a.data()) - x[n_];
  }
  double calcDerivative(const SimTK::Array_<int>& d, const SimTK::Vector& x) const override {
    // Derivatives involving the dependent argument: d/dq_dep = -1, all
    // higher ones 0.
    for (int i : d)
      if (i == n_) return d.size() == 1 ? -1.0 : 0.0;
    std::array<double, kMaxArgs> a{};
    for (int i = 0; i < n_; ++i) a[i] = x[i];
    return scale_ * f_->calcPartialDerivative(d.cdata(), static_cast<int>(d.size()), a.data());
  }
  int getArgumentSize() const override { return n_ + 1; }
  int getMaxDerivativeOrder() const override { return 2; }

 private:
  FunctionPtr f_;
  int n_;
  double scale_;
};

}  // namespace

SimTK::Function* makeAxisFunction(FunctionPtr f, int numArguments) {
  if (numArguments > kMaxArgs)
    throw Error("a joint axis or coupler function takes " + std::to_string(numArguments) +
                " arguments; Kinesim supports up to " + std::to_string(kMaxArgs) + ".");
  return makeSimbodyFunction(f ? std::move(f) : makeConstant(0.0), numArguments);
}

SimTK::Function* makeCouplerFunction(FunctionPtr f, int numIndependent, double scale) {
  return new CouplerFunction(std::move(f), numIndependent, scale);
}

SimTK::Function* makeTimeFunction(FunctionPtr f) { return makeSimbodyFunction(std::move(f), 1); }

}  // namespace kinesim
