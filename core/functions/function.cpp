// The Function base defaults and the adapter that lets Simbody evaluate our
// functions. The adapter sits inside Simbody's position, velocity and
// acceleration realizations (FunctionBased mobilizers, CoordinateCoupler), so
// it never allocates: arguments go through a small stack buffer and
// derivative components are passed as a pointer and a count.
#include "core/functions/function.h"

#include <SimTKcommon.h>

#include <string>
#include <utility>

#include "core/error.h"

namespace kinesim {

double Function::calcPartialDerivative(const int* derivComponents, int derivOrder,
                                       const double* x) const {
  // Subclasses written against the std::vector form get this for free.
  return calcDerivative(std::vector<int>(derivComponents, derivComponents + derivOrder), x);
}

double Function::calcDerivative1(double x) const {
  static constexpr int kComponents[1] = {0};
  return calcPartialDerivative(kComponents, 1, &x);
}

double Function::calcDerivative2(double x) const {
  static constexpr int kComponents[2] = {0, 0};
  return calcPartialDerivative(kComponents, 2, &x);
}

namespace {

// Up to this many arguments live on the stack (joint axes and couplers use
// one to three); more falls back to the heap.
constexpr int kStackArguments = 8;

// The number of entries of x. Vector::size() asserts its way through three
// out-of-line calls in Debian's assert-enabled Simbody; one is enough.
int getLength(const SimTK::Vector& x) {
  return static_cast<int>(x.SimTK::MatrixBase<double>::nelt());
}

// Copies the first n entries of a SimTK::Vector into contiguous storage.
class ArgumentBuffer {
 public:
  ArgumentBuffer(const SimTK::Vector& x, int n) {
    double* out = stack_;
    if (n > kStackArguments) {
      heap_.resize(n);
      out = heap_.data();
    }
    for (int i = 0; i < n; ++i) out[i] = x[i];
    data_ = out;
  }
  const double* getData() const { return data_; }

 private:
  double stack_[kStackArguments] = {};
  std::vector<double> heap_;
  const double* data_ = nullptr;
};

class SimbodyFunctionAdapter final : public SimTK::Function_<double> {
 public:
  SimbodyFunctionAdapter(FunctionPtr f, int argumentSize)
      : f_(std::move(f)),
        argumentSize_(argumentSize),
        ownArguments_(f_->getArgumentSize()),
        maxOrder_(f_->getMaxDerivativeOrder()) {}

  double calcValue(const SimTK::Vector& x) const override {
    checkArguments(x);
    const ArgumentBuffer args(x, ownArguments_);
    return f_->calcValue(args.getData());
  }

  double calcDerivative(const SimTK::Array_<int>& derivComponents,
                        const SimTK::Vector& x) const override {
    return calcDerivativeOf(derivComponents.cdata(), static_cast<int>(derivComponents.size()), x);
  }

  // Simbody's base class offers this overload non-virtually (it wraps the
  // std::vector in an Array_ view); ours goes straight to the data.
  double calcDerivative(const std::vector<int>& derivComponents, const SimTK::Vector& x) const {
    return calcDerivativeOf(derivComponents.data(), static_cast<int>(derivComponents.size()), x);
  }

  int getArgumentSize() const override { return argumentSize_; }
  int getMaxDerivativeOrder() const override { return maxOrder_; }
  SimbodyFunctionAdapter* clone() const override { return new SimbodyFunctionAdapter(*this); }

 private:
  void checkArguments(const SimTK::Vector& x) const {
    if (ownArguments_ > 0 && getLength(x) < ownArguments_) {
      throw Error(f_->getTypeName() + " expects " + std::to_string(ownArguments_) +
                  " arguments but Simbody passed " + std::to_string(getLength(x)) + ".");
    }
  }

  double calcDerivativeOf(const int* components, int order, const SimTK::Vector& x) const {
    for (int i = 0; i < order; ++i) {
      if (components[i] < 0 || components[i] >= argumentSize_) {
        throw Error(f_->getTypeName() + ": derivative component " + std::to_string(components[i]) +
                    " is outside the " + std::to_string(argumentSize_) + " arguments.");
      }
      // f does not read the padding arguments, so it is constant along them.
      if (components[i] >= ownArguments_) return 0.0;
    }
    checkArguments(x);
    const ArgumentBuffer args(x, ownArguments_);
    return f_->calcPartialDerivative(components, order, args.getData());
  }

  FunctionPtr f_;
  int argumentSize_;
  int ownArguments_;
  int maxOrder_;
};

}  // namespace

SimTK::Function_<double>* makeSimbodyFunction(FunctionPtr f) {
  if (!f) throw Error("makeSimbodyFunction: no function given.");
  const int n = f->getArgumentSize();
  return new SimbodyFunctionAdapter(std::move(f), n);
}

SimTK::Function_<double>* makeSimbodyFunction(FunctionPtr f, int argumentSize) {
  if (!f) throw Error("makeSimbodyFunction: no function given.");
  if (argumentSize < f->getArgumentSize()) {
    throw Error("makeSimbodyFunction: " + f->getTypeName() + " reads " +
                std::to_string(f->getArgumentSize()) + " arguments, more than the " +
                std::to_string(argumentSize) + " requested.");
  }
  return new SimbodyFunctionAdapter(std::move(f), argumentSize);
}

}  // namespace kinesim
