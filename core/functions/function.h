// Functions of one or more arguments with first and second derivatives, as
// OpenSim's .osim files describe them (Constant, LinearFunction, SimmSpline,
// NaturalCubicSpline, PolynomialFunction, MultiplierFunction,
// PiecewiseLinearFunction, GCVSpline, ...). They drive joint axes, couplers,
// moving path points and controls. Immutable once built, so descriptions can
// share them, and safe to evaluate from several threads at once.
#pragma once

#include <memory>
#include <string>
#include <vector>

namespace SimTK {
template <class T>
class Function_;
}

namespace kinesim {

class Function {
 public:
  virtual ~Function() = default;

  // The XML element name this function was read from ("SimmSpline", ...).
  virtual std::string getTypeName() const = 0;
  // How many arguments calcValue reads. Constant reads none (0), as OpenSim's
  // Constant does; one-argument types return 1; LinearFunction returns N.
  virtual int getArgumentSize() const = 0;
  // The highest derivative order calcDerivative accepts (at least 2 for every
  // type here; SimmSpline is 2, as in OpenSim). Orders above it, and order 0,
  // throw kinesim::Error.
  virtual int getMaxDerivativeOrder() const { return 2; }
  // x points at getArgumentSize() values.
  virtual double calcValue(const double* x) const = 0;
  // derivComponents lists the arguments differentiated by, in order: {i} is
  // d f/d x_i, {i, j} is d2 f/(d x_i d x_j). For one-argument functions only
  // the number of components matters (OpenSim's rule).
  virtual double calcDerivative(const std::vector<int>& derivComponents, const double* x) const = 0;
  // The same without a std::vector, for inner loops (the Simbody adapter):
  // derivOrder components at derivComponents. The default forwards to the
  // std::vector form; every built-in type overrides it to avoid allocating.
  virtual double calcPartialDerivative(const int* derivComponents, int derivOrder,
                                       const double* x) const;

  // Convenience for functions of one argument.
  double calcValue(double x) const { return calcValue(&x); }
  double calcDerivative1(double x) const;
  double calcDerivative2(double x) const;
};

using FunctionPtr = std::shared_ptr<const Function>;

// An adapter so Simbody mobilizers, couplers and constraints can evaluate our
// functions. The SimTK::Function holds a reference-counted pointer; the caller
// owns the returned object (Simbody's mobilizers and constraints take it).
// Its getArgumentSize() is f->getArgumentSize(), which Simbody asserts equals
// the number of coordinates it passes.
SimTK::Function_<double>* makeSimbodyFunction(FunctionPtr f);
// The same with an explicit argument count >= f->getArgumentSize(), e.g. a
// Constant on an axis that lists a coordinate. Arguments beyond f's own are
// ignored and derivatives with respect to them are 0.
SimTK::Function_<double>* makeSimbodyFunction(FunctionPtr f, int argumentSize);

}  // namespace kinesim
