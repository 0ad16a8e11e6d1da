// The closed-form types: Constant, LinearFunction (one and two arguments),
// PolynomialFunction, MultiplierFunction, Sine and StepFunction.
#include "core/functions/function_types.h"

#include <gtest/gtest.h>

#include <SimTKcommon.h>

#include <cmath>
#include <vector>

#include "core/error.h"
#include "tests/core/functions/derivative_check.h"

namespace kinesim {
namespace {

TEST(Constant, IsItsValueWithZeroDerivativesAndNoArguments) {
  const FunctionPtr f = makeConstant(-0.25);
  EXPECT_EQ(f->getTypeName(), "Constant");
  EXPECT_EQ(f->getArgumentSize(), 0);
  EXPECT_EQ(f->calcValue(nullptr), -0.25);
  EXPECT_EQ(f->calcValue(3.0), -0.25);
  EXPECT_EQ(f->calcDerivative1(3.0), 0.0);
  EXPECT_EQ(f->calcDerivative2(3.0), 0.0);
  EXPECT_EQ(f->calcDerivative({0, 0, 0, 0}, nullptr), 0.0);
}

TEST(LinearFunction, OneArgumentIsSlopeThenIntercept) {
  const FunctionPtr f = makeLinearFunction({-2.0, 0.5});
  EXPECT_EQ(f->getArgumentSize(), 1);
  EXPECT_DOUBLE_EQ(f->calcValue(3.0), -5.5);
  EXPECT_EQ(f->calcDerivative1(3.0), -2.0);
  EXPECT_EQ(f->calcDerivative2(3.0), 0.0);
}

TEST(LinearFunction, TwoArgumentsSumEachSlopeTimesItsArgumentPlusTheIntercept) {
  const FunctionPtr f = makeLinearFunction({2.0, -3.0, 0.5});
  ASSERT_EQ(f->getArgumentSize(), 2);
  const double x[2] = {1.5, 0.25};
  EXPECT_DOUBLE_EQ(f->calcValue(x), 2.0 * 1.5 - 3.0 * 0.25 + 0.5);
  EXPECT_EQ(f->calcDerivative({0}, x), 2.0);
  EXPECT_EQ(f->calcDerivative({1}, x), -3.0);
  for (const std::vector<int>& c : {std::vector<int>{0, 0}, {0, 1}, {1, 0}, {1, 1}})
    EXPECT_EQ(f->calcDerivative(c, x), 0.0);
  test::expectDerivativesMatchDifferences(*f, {1.5, 0.25});
  EXPECT_THROW(f->calcDerivative({2}, x), Error);
}

TEST(LinearFunction, MatchesSimbodysLinearToTheBit) {
  const std::vector<double> c{0.1, -0.7, 1e-3, 0.3};
  const FunctionPtr f = makeLinearFunction(c);
  const SimTK::Function::Linear reference(SimTK::Vector(4, c.data()));
  const double x[3] = {0.3, -1.7, 12.5};
  EXPECT_EQ(f->calcValue(x), reference.calcValue(SimTK::Vector(3, x)));
}

TEST(LinearFunction, NeedsAtLeastASlopeAndAnIntercept) {
  EXPECT_THROW(makeLinearFunction({1.0}), Error);
  EXPECT_THROW(makeLinearFunction({}), Error);
}

TEST(PolynomialFunction, CoefficientsAreHighestPowerFirst) {
  // 2x^3 - x + 4
  const FunctionPtr f = makePolynomialFunction({2.0, 0.0, -1.0, 4.0});
  EXPECT_DOUBLE_EQ(f->calcValue(1.5), 2 * 3.375 - 1.5 + 4);
  EXPECT_DOUBLE_EQ(f->calcDerivative1(1.5), 6 * 2.25 - 1);
  EXPECT_DOUBLE_EQ(f->calcDerivative2(1.5), 12 * 1.5);
  EXPECT_DOUBLE_EQ(f->calcDerivative({0, 0, 0}, std::vector<double>{1.5}.data()), 12.0);
  EXPECT_EQ(f->calcDerivative({0, 0, 0, 0}, std::vector<double>{1.5}.data()), 0.0);
  for (double x : {-2.0, 0.0, 0.7, 3.0}) test::expectDerivativesMatchDifferences(*f, {x});
}

TEST(PolynomialFunction, MatchesSimbodysPolynomialToTheBit) {
  // Rajagopal's knee polynomial.
  const std::vector<double> c{0.010832094539863, -0.025218325501241, -0.032847810398851998,
                              0.079100011967026998, -1.4732523509004629e-08};
  const FunctionPtr f = makePolynomialFunction(c);
  const SimTK::Function::Polynomial reference(SimTK::Vector(5, c.data()));
  for (double x : {-0.3, 0.4, 1.9}) {
    const SimTK::Vector v(1, x);
    EXPECT_EQ(f->calcValue(x), reference.calcValue(v)) << x;
    EXPECT_EQ(f->calcDerivative1(x), reference.calcDerivative(std::vector<int>{0}, v)) << x;
    EXPECT_EQ(f->calcDerivative2(x), reference.calcDerivative(std::vector<int>{0, 0}, v)) << x;
  }
}

TEST(MultiplierFunction, ScalesValueAndDerivatives) {
  const FunctionPtr g = makeSimmSpline({-1.0, 0.0, 0.5, 2.0}, {0.3, -0.1, 0.2, 0.9});
  const FunctionPtr f = makeMultiplierFunction(g, -2.5);
  EXPECT_EQ(f->getTypeName(), "MultiplierFunction");
  EXPECT_EQ(f->getMaxDerivativeOrder(), g->getMaxDerivativeOrder());
  for (double x : {-2.0, -0.4, 0.25, 1.1, 3.0}) {
    EXPECT_EQ(f->calcValue(x), -2.5 * g->calcValue(x)) << x;
    EXPECT_EQ(f->calcDerivative1(x), -2.5 * g->calcDerivative1(x)) << x;
    EXPECT_EQ(f->calcDerivative2(x), -2.5 * g->calcDerivative2(x)) << x;
    test::expectDerivativesMatchDifferences(*f, {x});
  }
}

TEST(MultiplierFunction, TakesItsArgumentsFromTheScaledFunction) {
  const FunctionPtr f = makeMultiplierFunction(makeLinearFunction({1.0, 2.0, 0.0}), 3.0);
  ASSERT_EQ(f->getArgumentSize(), 2);
  const double x[2] = {0.5, 0.25};
  EXPECT_DOUBLE_EQ(f->calcValue(x), 3.0);
  EXPECT_EQ(f->calcDerivative({1}, x), 6.0);
  EXPECT_EQ(makeMultiplierFunction(makeConstant(2.0), 1.0)->getArgumentSize(), 0);
  EXPECT_THROW(makeMultiplierFunction(nullptr, 1.0), Error);
}

TEST(Sine, IsAmplitudeSineOfOmegaXPlusPhaseWithOffset) {
  const FunctionPtr f = makeSine(2.0, 3.0, 0.5, -1.0);
  for (double x : {-1.0, 0.0, 0.4, 2.0}) {
    EXPECT_DOUBLE_EQ(f->calcValue(x), 2.0 * std::sin(3.0 * x + 0.5) - 1.0) << x;
    EXPECT_NEAR(f->calcDerivative1(x), 6.0 * std::cos(3.0 * x + 0.5), 1e-12) << x;
    EXPECT_NEAR(f->calcDerivative2(x), -18.0 * std::sin(3.0 * x + 0.5), 1e-12) << x;
    EXPECT_NEAR(f->calcDerivative({0, 0, 0}, &x), -54.0 * std::cos(3.0 * x + 0.5), 1e-11) << x;
    test::expectDerivativesMatchDifferences(*f, {x});
  }
}

TEST(StepFunction, IsSimbodysQuinticStep) {
  const FunctionPtr f = makeStepFunction(0.2, 0.7, 1.0, 3.0);
  const SimTK::Function::Step reference(1.0, 3.0, 0.2, 0.7);
  for (double x : {-1.0, 0.2, 0.3, 0.45, 0.69, 0.7, 2.0}) {
    const SimTK::Vector v(1, x);
    EXPECT_EQ(f->calcValue(x), reference.calcValue(v)) << x;
    EXPECT_EQ(f->calcDerivative1(x), reference.calcDerivative(std::vector<int>{0}, v)) << x;
    EXPECT_EQ(f->calcDerivative2(x), reference.calcDerivative(std::vector<int>{0, 0}, v)) << x;
  }
  EXPECT_EQ(f->calcValue(0.0), 1.0);
  EXPECT_EQ(f->calcValue(1.0), 3.0);
  EXPECT_DOUBLE_EQ(f->calcValue(0.45), 2.0);  // halfway
  for (double x : {0.25, 0.45, 0.6}) test::expectDerivativesMatchDifferences(*f, {x});
  EXPECT_THROW(makeStepFunction(1.0, 1.0, 0.0, 1.0), Error);
}

TEST(Functions, NaNArgumentsGiveNaNWithoutFaulting) {
  // Missing marker data can reach the functions as NaN; the segment searches
  // must not run off their arrays.
  const std::vector<double> x{0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0};
  const std::vector<double> y{0.0, 1.0, 0.5, 2.0, 1.0, 0.0, 1.0};
  for (const FunctionPtr& f :
       {makeSimmSpline(x, y), makeSimmSpline({0.0, 1.0}, {0.0, 1.0}),
        makePiecewiseLinearFunction(x, y), makePiecewiseLinearFunction({0.0, 1.0}, {0.0, 1.0}),
        makePiecewiseConstantFunction(x, y), makePiecewiseConstantFunction({0.0}, {1.0}),
        makeGCVSpline(3, x, y), makePolynomialFunction({1.0, 2.0}), makeSine(1, 1, 0, 0)}) {
    EXPECT_TRUE(std::isnan(f->calcValue(NAN))) << f->getTypeName();
  }
  EXPECT_TRUE(std::isnan(makeSimmSpline(x, y)->calcDerivative1(NAN)));
  EXPECT_TRUE(std::isnan(makeGCVSpline(3, x, y)->calcDerivative2(NAN)));
}

TEST(Functions, DerivativeOrderZeroIsRejected) {
  for (const FunctionPtr& f :
       {makeConstant(1.0), makeLinearFunction({1.0, 0.0}), makePolynomialFunction({1.0}),
        makeSine(1, 1, 0, 0), makeStepFunction(0, 1, 0, 1)}) {
    EXPECT_THROW(f->calcDerivative({}, std::vector<double>{0.5}.data()), Error) << f->getTypeName();
  }
}

}  // namespace
}  // namespace kinesim
