// SimmSpline (and NaturalCubicSpline, which OpenSim 4 reads as a SimmSpline):
// the leg39 coupler values from our reference port, polynomial reproduction,
// OpenSim's end rules and the derivatives.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/functions/function_types.h"
#include "core/functions/function_xml.h"
#include "support/test_paths.h"
#include "tests/core/functions/derivative_check.h"

namespace kinesim {
namespace {

using tinyxml2::XMLElement;

// The coupler functions of leg39.osim, by dependent coordinate.
std::map<std::string, FunctionPtr> readLeg39Couplers() {
  const xml::Document d =
      xml::loadDocument(test::getSharedPath("opensim-models/Models/Leg39/leg39.osim"));
  std::map<std::string, FunctionPtr> out;
  std::vector<const XMLElement*> stack{d.getRoot()};
  while (!stack.empty()) {
    const XMLElement* e = stack.back();
    stack.pop_back();
    if (std::string(e->Name()) == "CoordinateCouplerConstraint") {
      const XMLElement* fe = findFunctionElement(e, "coupled_coordinates_function");
      EXPECT_NE(fe, nullptr) << xml::describe(d, e);
      if (fe) out[xml::readString(e, "dependent_coordinate_name")] = readFunction(d, fe);
      continue;
    }
    for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement())
      stack.push_back(c);
  }
  return out;
}

TEST(SimmSpline, Leg39CouplersMatchTheReferencePortAtKneeZero) {
  const auto couplers = readLeg39Couplers();
  ASSERT_EQ(couplers.size(), 5u);
  for (const auto& [name, f] : couplers) EXPECT_EQ(f->getTypeName(), "SimmSpline") << name;
  // Tolerances are half a unit in the last digit the port printed.
  EXPECT_NEAR(couplers.at("tib_tx_r")->calcValue(0.0), -0.00528183066, 5e-12);
  EXPECT_NEAR(couplers.at("tib_ty_r")->calcValue(0.0), -0.46460623, 5e-9);
  EXPECT_NEAR(couplers.at("pat_angle_r")->calcValue(0.0), -0.00116913331, 5e-12);
  EXPECT_NEAR(couplers.at("pat_tx_r")->calcValue(0.0), 0.0557369, 5e-8);
  EXPECT_NEAR(couplers.at("pat_ty_r")->calcValue(0.0), -0.0255086, 5e-8);
  EXPECT_NEAR(couplers.at("tib_ty_r")->calcValue(-1.0), -0.47514592, 5e-9);
}

TEST(SimmSpline, Leg39CouplerDerivativesMatchFiniteDifferences) {
  for (const auto& [name, f] : readLeg39Couplers()) {
    SCOPED_TRACE(name);
    for (double q : {-1.9, -1.0, -0.3, 0.05, 0.12, 0.5, 1.7})
      test::expectDerivativesMatchDifferences(*f, {q});
  }
}

double parabola(double x) { return 2 * x * x - 3 * x + 1; }
double parabolaSlope(double x) { return 4 * x - 3; }

TEST(SimmSpline, ThreePointsReproduceAParabola) {
  const std::vector<double> x{-1.0, 0.5, 2.0};
  std::vector<double> y;
  for (double v : x) y.push_back(parabola(v));
  const FunctionPtr f = makeSimmSpline(x, y);
  for (double v : {-1.0, -0.7, 0.0, 0.5, 1.3, 1.99, 2.0}) {
    EXPECT_NEAR(f->calcValue(v), parabola(v), 1e-13) << v;
    EXPECT_NEAR(f->calcDerivative1(v), parabolaSlope(v), 1e-12) << v;
    EXPECT_NEAR(f->calcDerivative2(v), 4.0, 1e-12) << v;
  }
  // Beyond the ends: straight lines with the end slopes, no curvature.
  for (double v : {-3.0, -1.5}) {
    EXPECT_NEAR(f->calcValue(v), parabola(-1) + (v + 1) * parabolaSlope(-1), 1e-12) << v;
    EXPECT_NEAR(f->calcDerivative1(v), parabolaSlope(-1), 1e-12) << v;
    EXPECT_EQ(f->calcDerivative2(v), 0.0) << v;
  }
  for (double v : {2.5, 4.0}) {
    EXPECT_NEAR(f->calcValue(v), parabola(2) + (v - 2) * parabolaSlope(2), 1e-12) << v;
    EXPECT_NEAR(f->calcDerivative1(v), parabolaSlope(2), 1e-12) << v;
    EXPECT_EQ(f->calcDerivative2(v), 0.0) << v;
  }
}

double cubic(double x) { return 0.5 * x * x * x - x * x + 2 * x - 1; }
double cubicSlope(double x) { return 1.5 * x * x - 2 * x + 2; }
double cubicCurvature(double x) { return 3 * x - 2; }

TEST(SimmSpline, FourOrMorePointsReproduceACubic) {
  for (const std::vector<double>& x : {std::vector<double>{-1.0, 0.2, 0.9, 2.5},
                                       std::vector<double>{-2.0, -1.1, 0.0, 0.3, 1.7, 2.0, 3.5}}) {
    SCOPED_TRACE(x.size());
    std::vector<double> y;
    for (double v : x) y.push_back(cubic(v));
    const FunctionPtr f = makeSimmSpline(x, y);
    const double a = x.front();
    const double b = x.back();
    for (double v : {a, a + 0.01, 0.1, 0.5, 1.0, 1.9, b - 0.01, b}) {
      EXPECT_NEAR(f->calcValue(v), cubic(v), 1e-12) << v;
      EXPECT_NEAR(f->calcDerivative1(v), cubicSlope(v), 1e-11) << v;
      EXPECT_NEAR(f->calcDerivative2(v), cubicCurvature(v), 1e-10) << v;
    }
    for (double v : {a - 2.0, a - 0.1}) {
      EXPECT_NEAR(f->calcValue(v), cubic(a) + (v - a) * cubicSlope(a), 1e-11) << v;
      EXPECT_NEAR(f->calcDerivative1(v), cubicSlope(a), 1e-11) << v;
      EXPECT_EQ(f->calcDerivative2(v), 0.0) << v;
    }
    for (double v : {b + 0.1, b + 2.0}) {
      EXPECT_NEAR(f->calcValue(v), cubic(b) + (v - b) * cubicSlope(b), 1e-11) << v;
      EXPECT_NEAR(f->calcDerivative1(v), cubicSlope(b), 1e-11) << v;
      EXPECT_EQ(f->calcDerivative2(v), 0.0) << v;
    }
  }
}

TEST(SimmSpline, TwoPointsAreAStraightLine) {
  const FunctionPtr f = makeSimmSpline({1.0, 3.0}, {2.0, 6.0});
  for (double v : {-1.0, 1.0, 1.5, 3.0, 7.0}) {
    EXPECT_DOUBLE_EQ(f->calcValue(v), 2 * v) << v;
    EXPECT_DOUBLE_EQ(f->calcDerivative1(v), 2.0) << v;
    EXPECT_EQ(f->calcDerivative2(v), 0.0) << v;
  }
}

TEST(SimmSpline, GapsBelowOneTenMillionthAreFlooredAsInOpenSim) {
  // The true slope is 1e9; OpenSim divides by max(1e-7, gap) = 1e-7.
  const FunctionPtr f = makeSimmSpline({0.0, 1e-9}, {0.0, 1.0});
  EXPECT_DOUBLE_EQ(f->calcDerivative1(0.5), 1e7);
  EXPECT_DOUBLE_EQ(f->calcValue(1.0), 1.0 + (1.0 - 1e-9) * 1e7);
}

TEST(SimmSpline, PointsWithinRoundOffOfAnEndReturnTheEndValue) {
  // A steep spline, so evaluating the cubic 1e-13 inside the end would move
  // the value by about 1e-10.
  const std::vector<double> x{0.0, 1.0, 2.0, 3.0};
  const std::vector<double> y{0.0, 1000.0, 1500.0, 4000.0};
  const FunctionPtr f = makeSimmSpline(x, y);
  EXPECT_EQ(f->calcValue(3.0 - 1e-13), 4000.0);
  EXPECT_EQ(f->calcValue(1e-13), 0.0);
  EXPECT_NE(f->calcValue(3.0 - 1e-11), 4000.0);
  // Within the tolerance the derivatives are the end knot's: b and 2c.
  EXPECT_EQ(f->calcDerivative1(3.0 - 1e-13), f->calcDerivative1(3.0));
  EXPECT_EQ(f->calcDerivative2(1e-13), f->calcDerivative2(0.0));
}

TEST(SimmSpline, NaturalCubicSplineIsTheSameSplineUnderItsOwnName) {
  const std::vector<double> x{-2.0944, -1.22173, -0.523599, -0.349066, -0.174533, 0.159149, 2.0944};
  const std::vector<double> y{-0.496039, -0.479137, -0.468338, -0.466695,
                              -0.465521, -0.463953, -0.464817};
  const FunctionPtr simm = makeSimmSpline(x, y);
  const FunctionPtr natural = makeNaturalCubicSpline(x, y);
  EXPECT_EQ(natural->getTypeName(), "NaturalCubicSpline");
  for (double v : {-3.0, -1.0, 0.0, 0.1, 2.5}) {
    EXPECT_EQ(natural->calcValue(v), simm->calcValue(v)) << v;
    EXPECT_EQ(natural->calcDerivative1(v), simm->calcDerivative1(v)) << v;
    EXPECT_EQ(natural->calcDerivative2(v), simm->calcDerivative2(v)) << v;
  }
}

TEST(SimmSpline, DerivativesAboveSecondOrderThrowAsInOpenSim) {
  const FunctionPtr f = makeSimmSpline({0.0, 1.0, 2.0}, {0.0, 1.0, 0.0});
  EXPECT_EQ(f->getMaxDerivativeOrder(), 2);
  EXPECT_THROW(f->calcDerivative({0, 0, 0}, std::vector<double>{0.5}.data()), Error);
  EXPECT_THROW(f->calcDerivative({}, std::vector<double>{0.5}.data()), Error);
}

TEST(SimmSpline, RejectsUnusableKnots) {
  EXPECT_THROW(makeSimmSpline({0.0}, {1.0}), Error);
  EXPECT_THROW(makeSimmSpline({0.0, 1.0}, {1.0}), Error);
  EXPECT_THROW(makeSimmSpline({0.0, 0.0, 1.0}, {1.0, 2.0, 3.0}), Error);
  EXPECT_THROW(makeSimmSpline({0.0, NAN}, {1.0, 2.0}), Error);
  EXPECT_THROW(makeNaturalCubicSpline({1.0, 0.0}, {1.0, 2.0}), Error);
}

}  // namespace
}  // namespace kinesim
