// PiecewiseLinearFunction and PiecewiseConstantFunction, with OpenSim's slope
// and end rules.
#include <gtest/gtest.h>

#include <vector>

#include "core/error.h"
#include "core/functions/function_types.h"
#include "tests/core/functions/derivative_check.h"

namespace kinesim {
namespace {

TEST(PiecewiseLinearFunction, InterpolatesLinearlyAndExtrapolatesWithTheEndSlopes) {
  const FunctionPtr f = makePiecewiseLinearFunction({0.0, 1.0, 3.0}, {1.0, 3.0, 2.0});
  EXPECT_EQ(f->getTypeName(), "PiecewiseLinearFunction");
  EXPECT_DOUBLE_EQ(f->calcValue(0.5), 2.0);
  EXPECT_DOUBLE_EQ(f->calcValue(2.0), 2.5);
  EXPECT_DOUBLE_EQ(f->calcValue(1.0), 3.0);
  EXPECT_DOUBLE_EQ(f->calcValue(3.0), 2.0);
  EXPECT_DOUBLE_EQ(f->calcDerivative1(0.5), 2.0);
  EXPECT_DOUBLE_EQ(f->calcDerivative1(2.0), -0.5);
  EXPECT_EQ(f->calcDerivative2(2.0), 0.0);
  // Before the start: the first segment's slope.
  EXPECT_DOUBLE_EQ(f->calcValue(-1.0), -1.0);
  EXPECT_DOUBLE_EQ(f->calcDerivative1(-1.0), 2.0);
  // After the end: the last slope repeats the one before it.
  EXPECT_DOUBLE_EQ(f->calcValue(5.0), 1.0);
  EXPECT_DOUBLE_EQ(f->calcDerivative1(5.0), -0.5);
  EXPECT_DOUBLE_EQ(f->calcDerivative1(3.0), -0.5);
  for (double x : {-2.0, 0.3, 1.7, 2.9, 4.0}) test::expectDerivativesMatchDifferences(*f, {x});
}

TEST(PiecewiseLinearFunction, GapsBelowOneTenMillionthAreFlooredAsInOpenSim) {
  const FunctionPtr f = makePiecewiseLinearFunction({0.0, 1e-9}, {0.0, 1.0});
  EXPECT_DOUBLE_EQ(f->calcDerivative1(2.0), 1e7);
}

TEST(PiecewiseLinearFunction, NeedsTwoPoints) {
  EXPECT_THROW(makePiecewiseLinearFunction({0.0}, {1.0}), Error);
  EXPECT_THROW(makePiecewiseLinearFunction({0.0, -1.0}, {1.0, 2.0}), Error);
}

TEST(PiecewiseConstantFunction, HoldsEachValueUntilTheNextPoint) {
  const FunctionPtr f = makePiecewiseConstantFunction({0.0, 1.0, 2.0}, {5.0, 6.0, 7.0});
  EXPECT_EQ(f->calcValue(-3.0), 5.0);
  EXPECT_EQ(f->calcValue(0.0), 5.0);
  EXPECT_EQ(f->calcValue(0.5), 5.0);
  EXPECT_EQ(f->calcValue(1.5), 6.0);
  EXPECT_EQ(f->calcValue(2.0), 7.0);
  EXPECT_EQ(f->calcValue(9.0), 7.0);
  EXPECT_EQ(f->calcDerivative1(0.5), 0.0);
  EXPECT_EQ(f->calcDerivative2(0.5), 0.0);
  for (double x : {-1.0, 0.5, 1.5, 3.0}) test::expectDerivativesMatchDifferences(*f, {x});
  // One point is enough: a constant.
  EXPECT_EQ(makePiecewiseConstantFunction({1.0}, {4.0})->calcValue(0.5), 4.0);
  EXPECT_THROW(makePiecewiseConstantFunction({}, {}), Error);
}

}  // namespace
}  // namespace kinesim
