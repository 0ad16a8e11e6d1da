// The Simbody adapter: the same numbers through SimTK::Function_, argument
// padding, and real use by a FunctionBased mobilizer and a CoordinateCoupler
// (whose constructors assert the argument count and derivative order).
#include "core/functions/function.h"

#include <gtest/gtest.h>

#include <Simbody.h>

#include <memory>
#include <vector>

#include "core/error.h"
#include "core/functions/function_types.h"

namespace kinesim {
namespace {

using SimTK::Array_;
using SimTK::Vector;

std::unique_ptr<SimTK::Function_<double>> adapt(FunctionPtr f) {
  return std::unique_ptr<SimTK::Function_<double>>(makeSimbodyFunction(std::move(f)));
}

FunctionPtr sampleSpline() {
  return makeSimmSpline(
      {-2.0944, -1.22173, -0.523599, -0.349066, -0.174533, 0.159149, 2.0944},
      {-0.496039, -0.479137, -0.468338, -0.466695, -0.465521, -0.463953, -0.464817});
}

TEST(SimbodyAdapter, GivesTheSameNumbersAsTheFunction) {
  const FunctionPtr f = sampleSpline();
  const auto s = adapt(f);
  EXPECT_EQ(s->getArgumentSize(), 1);
  EXPECT_EQ(s->getMaxDerivativeOrder(), 2);
  for (double q : {-3.0, -1.0, 0.0, 0.1, 2.5}) {
    const Vector x(1, q);
    EXPECT_EQ(s->calcValue(x), f->calcValue(q)) << q;
    EXPECT_EQ(s->calcDerivative(Array_<int>(1, 0), x), f->calcDerivative1(q)) << q;
    EXPECT_EQ(s->calcDerivative(Array_<int>(2, 0), x), f->calcDerivative2(q)) << q;
    EXPECT_EQ(s->calcDerivative(std::vector<int>{0, 0}, x), f->calcDerivative2(q)) << q;
  }
}

TEST(SimbodyAdapter, PassesEveryArgumentAndMixedPartial) {
  const FunctionPtr f = makeLinearFunction({2.0, -3.0, 0.5});
  const auto s = adapt(f);
  ASSERT_EQ(s->getArgumentSize(), 2);
  Vector x(2);
  x[0] = 1.5;
  x[1] = 0.25;
  EXPECT_DOUBLE_EQ(s->calcValue(x), 2.0 * 1.5 - 3.0 * 0.25 + 0.5);
  EXPECT_EQ(s->calcDerivative(std::vector<int>{0}, x), 2.0);
  EXPECT_EQ(s->calcDerivative(std::vector<int>{1}, x), -3.0);
  EXPECT_EQ(s->calcDerivative(std::vector<int>{0, 1}, x), 0.0);
  EXPECT_THROW(s->calcDerivative(std::vector<int>{2}, x), Error);
}

TEST(SimbodyAdapter, ConstantTakesAnEmptyArgumentVector) {
  const auto s = adapt(makeConstant(0.125));
  EXPECT_EQ(s->getArgumentSize(), 0);
  EXPECT_EQ(s->calcValue(Vector(0)), 0.125);
}

TEST(SimbodyAdapter, PadsArgumentsTheFunctionDoesNotRead) {
  std::unique_ptr<SimTK::Function_<double>> c(makeSimbodyFunction(makeConstant(3.0), 1));
  EXPECT_EQ(c->getArgumentSize(), 1);
  EXPECT_EQ(c->calcValue(Vector(1, 0.7)), 3.0);
  EXPECT_EQ(c->calcDerivative(std::vector<int>{0}, Vector(1, 0.7)), 0.0);

  const FunctionPtr f = sampleSpline();
  std::unique_ptr<SimTK::Function_<double>> s(makeSimbodyFunction(f, 2));
  Vector x(2);
  x[0] = 0.1;
  x[1] = 9.0;
  EXPECT_EQ(s->calcValue(x), f->calcValue(0.1));
  EXPECT_EQ(s->calcDerivative(std::vector<int>{0}, x), f->calcDerivative1(0.1));
  EXPECT_EQ(s->calcDerivative(std::vector<int>{1}, x), 0.0);
  EXPECT_EQ(s->calcDerivative(std::vector<int>{0, 1}, x), 0.0);
  EXPECT_THROW(makeSimbodyFunction(makeLinearFunction({1, 1, 0}), 1), Error);
}

TEST(SimbodyAdapter, CloneSharesTheFunction) {
  const FunctionPtr f = sampleSpline();
  const auto s = adapt(f);
  std::unique_ptr<SimTK::Function_<double>> copy(s->clone());
  EXPECT_EQ(copy->calcValue(Vector(1, 0.3)), f->calcValue(0.3));
}

// A FunctionBased mobilizer with one coordinate: rotation about X by q,
// translations x = spline(q), y = -2 * poly(q), z = 0.1.
TEST(SimbodyAdapter, DrivesAFunctionBasedMobilizer) {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter(system);
  const SimTK::Body::Rigid body(SimTK::MassProperties(1.0, SimTK::Vec3(0), SimTK::Inertia(1)));
  const FunctionPtr spline = sampleSpline();
  const FunctionPtr scaled = makeMultiplierFunction(makePolynomialFunction({1.0, 0.0, 0.5}), -2.0);
  std::vector<const SimTK::Function*> functions{makeSimbodyFunction(makeLinearFunction({1.0, 0.0})),
                                                makeSimbodyFunction(makeConstant(0)),
                                                makeSimbodyFunction(makeConstant(0)),
                                                makeSimbodyFunction(spline),
                                                makeSimbodyFunction(scaled),
                                                makeSimbodyFunction(makeConstant(0.1))};
  std::vector<std::vector<int>> coordinates{{0}, {}, {}, {0}, {0}, {}};
  SimTK::MobilizedBody::FunctionBased mobod(matter.updGround(), body, 1, functions, coordinates);
  SimTK::State state = system.realizeTopology();
  const double q = 0.3;
  mobod.setOneQ(state, 0, q);
  mobod.setOneU(state, 0, 1.0);
  system.realize(state, SimTK::Stage::Acceleration);

  const SimTK::Transform& X_FM = mobod.getMobilizerTransform(state);
  EXPECT_NEAR(X_FM.p()[0], spline->calcValue(q), 1e-15);
  EXPECT_NEAR(X_FM.p()[1], scaled->calcValue(q), 1e-15);
  EXPECT_NEAR(X_FM.p()[2], 0.1, 1e-15);
  // With u = 1 the linear velocity is the functions' first derivatives.
  const SimTK::SpatialVec& V_FM = mobod.getMobilizerVelocity(state);
  EXPECT_NEAR(V_FM[1][0], spline->calcDerivative1(q), 1e-14);
  EXPECT_NEAR(V_FM[1][1], scaled->calcDerivative1(q), 1e-14);
  EXPECT_NEAR(V_FM[0][0], 1.0, 1e-14);
}

// q0 - 2 q1 = 0 through a two-argument LinearFunction.
TEST(SimbodyAdapter, DrivesACoordinateCoupler) {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter(system);
  const SimTK::Body::Rigid body(SimTK::MassProperties(1.0, SimTK::Vec3(0), SimTK::Inertia(1)));
  SimTK::MobilizedBody::Pin first(matter.updGround(), body);
  SimTK::MobilizedBody::Pin second(first, body);
  SimTK::Array_<SimTK::MobilizedBodyIndex> bodies{first.getMobilizedBodyIndex(),
                                                  second.getMobilizedBodyIndex()};
  SimTK::Array_<SimTK::MobilizerQIndex> qs{SimTK::MobilizerQIndex(0), SimTK::MobilizerQIndex(0)};
  SimTK::Constraint::CoordinateCoupler coupler(
      matter, makeSimbodyFunction(makeLinearFunction({1.0, -2.0, 0.0})), bodies, qs);
  SimTK::State state = system.realizeTopology();
  first.setOneQ(state, 0, 0.4);
  second.setOneQ(state, 0, 0.1);
  system.realize(state, SimTK::Stage::Position);
  EXPECT_NEAR(coupler.getPositionErrorsAsVector(state)[0], 0.2, 1e-15);
}

}  // namespace
}  // namespace kinesim
