// Reading function elements: every type with OpenSim's defaults, the 3.x and
// 4.x layouts (fixture and real models), and one test per malformed case,
// each checking that the message names the file, line and element.
#include "core/functions/function_xml.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/error.h"
#include "core/functions/function_types.h"
#include "support/test_paths.h"

namespace kinesim {
namespace {

using tinyxml2::XMLElement;

// The one function element inside <Test> (first child).
FunctionPtr readOne(const std::string& body, const std::string& path = "inline.osim") {
  const xml::Document d = xml::parseDocument("<Test>" + body + "</Test>", path);
  return readFunction(d, d.getRoot()->FirstChildElement());
}

TEST(ReadFunction, Constant) {
  EXPECT_EQ(readOne("<Constant><value>2.5</value></Constant>")->calcValue(0.3), 2.5);
  EXPECT_EQ(readOne("<Constant/>")->calcValue(0.3), 0.0);
}

TEST(ReadFunction, LinearFunctionWithDefaultAndTwoArguments) {
  const FunctionPtr standard = readOne("<LinearFunction name=\"function\"/>");
  EXPECT_EQ(standard->calcValue(0.7), 0.7);  // default coefficients 1 0
  const FunctionPtr two =
      readOne("<LinearFunction><coefficients>1 2 3</coefficients></LinearFunction>");
  ASSERT_EQ(two->getArgumentSize(), 2);
  const double x[2] = {10.0, 100.0};
  EXPECT_EQ(two->calcValue(x), 213.0);
}

TEST(ReadFunction, PolynomialFunctionHighestPowerFirst) {
  const FunctionPtr f =
      readOne("<PolynomialFunction><coefficients>1 0 -2</coefficients></PolynomialFunction>");
  EXPECT_DOUBLE_EQ(f->calcValue(3.0), 7.0);
  EXPECT_EQ(readOne("<PolynomialFunction/>")->calcValue(5.0), 1.0);  // OpenSim's default {1}
  // SimTK::Vector text form.
  EXPECT_DOUBLE_EQ(
      readOne("<PolynomialFunction><coefficients>~[1,0,-2]</coefficients></PolynomialFunction>")
          ->calcValue(3.0),
      7.0);
}

TEST(ReadFunction, SplinesAndPiecewiseTypes) {
  const std::string knots = "<x>0 1 2 3</x><y>0 1 8 27</y>";
  const FunctionPtr simm = readOne("<SimmSpline>" + knots + "</SimmSpline>");
  EXPECT_EQ(simm->getTypeName(), "SimmSpline");
  EXPECT_NEAR(simm->calcValue(1.5), 3.375, 1e-12);  // reproduces x^3
  const FunctionPtr natural = readOne("<NaturalCubicSpline>" + knots + "</NaturalCubicSpline>");
  EXPECT_EQ(natural->calcValue(1.5), simm->calcValue(1.5));
  const FunctionPtr old = readOne("<natCubicSpline>" + knots + "</natCubicSpline>");
  EXPECT_EQ(old->calcValue(1.5), simm->calcValue(1.5));
  EXPECT_DOUBLE_EQ(
      readOne("<PiecewiseLinearFunction>" + knots + "</PiecewiseLinearFunction>")->calcValue(1.5),
      4.5);
  EXPECT_EQ(readOne("<PiecewiseConstantFunction>" + knots + "</PiecewiseConstantFunction>")
                ->calcValue(1.5),
            1.0);
}

TEST(ReadFunction, MultiplierFunctionScalesItsFunction) {
  const FunctionPtr f = readOne(
      "<MultiplierFunction name=\"function\"><function><SimmSpline><x>0 1 2</x><y>0 1 4</y>"
      "</SimmSpline></function><scale>-0.5</scale></MultiplierFunction>");
  EXPECT_NEAR(f->calcValue(1.5), -0.5 * 2.25, 1e-12);
  const FunctionPtr unscaled = readOne(
      "<MultiplierFunction><function><Constant><value>3</value></Constant></function>"
      "</MultiplierFunction>");
  EXPECT_EQ(unscaled->calcValue(0.0), 3.0);  // scale defaults to 1
}

TEST(ReadFunction, GCVSplineRefitsFromXAndYAsOpenSim4Does) {
  std::string x, y;
  for (int i = 0; i < 12; ++i) {
    const double t = 0.1 * i;
    x += " " + xml::formatNumber(t);
    y += " " + xml::formatNumber(t * t * t - t);
  }
  // The stored coefficients are deliberately wrong: OpenSim 4 ignores them.
  const FunctionPtr f = readOne(
      "<GCVSpline><half_order>3</half_order><error_variance>0"
      "</error_variance><x>" +
      x + "</x><y>" + y +
      "</y><weights>1 1 1 1 1 1 1 1 1 1 1 1</weights>"
      "<coefficients>0 0 0 0 0 0 0 0 0 0 0 0</coefficients></GCVSpline>");
  EXPECT_EQ(f->getTypeName(), "GCVSpline");
  EXPECT_NEAR(f->calcValue(0.55), 0.55 * 0.55 * 0.55 - 0.55, 1e-5);
}

TEST(ReadFunction, GCVSplineFromStoredCoefficientsWhenThereIsNoY) {
  std::vector<double> xs, ys;
  std::string x;
  for (int i = 0; i < 8; ++i) {
    xs.push_back(0.2 * i);
    ys.push_back(std::sin(0.2 * i));
    x += " " + xml::formatNumber(xs.back());
  }
  // The coefficients of a spline of the same half order through the data
  // are its values at the knots only for degree 1; use that to keep the
  // fixture readable.
  std::string c;
  for (double v : ys) c += " " + xml::formatNumber(v);
  const FunctionPtr f = readOne("<GCVSpline><half_order>1</half_order><x>" + x +
                                "</x><coefficients>" + c + "</coefficients></GCVSpline>");
  EXPECT_NEAR(f->calcValue(0.3), 0.5 * (ys[1] + ys[2]), 1e-12);
}

TEST(ReadFunction, StepFunctionAndSineWithOpenSimDefaults) {
  const FunctionPtr step = readOne("<StepFunction/>");
  EXPECT_EQ(step->calcValue(0.9), 0.0);
  EXPECT_DOUBLE_EQ(step->calcValue(1.0), 0.5);  // halfway between 0.99 and 1.01
  EXPECT_EQ(step->calcValue(1.1), 1.0);
  const FunctionPtr custom = readOne(
      "<StepFunction><transition_start_time>0</transition_start_time>"
      "<transition_end_time>2</transition_end_time><start_value>1</start_value>"
      "<end_value>3</end_value></StepFunction>");
  EXPECT_DOUBLE_EQ(custom->calcValue(1.0), 2.0);
  EXPECT_DOUBLE_EQ(readOne("<Sine/>")->calcValue(0.5), std::sin(0.5));
  EXPECT_DOUBLE_EQ(readOne("<Sine><amplitude>2</amplitude><omega>3</omega><phase>0.1</phase>"
                           "<offset>1</offset></Sine>")
                       ->calcValue(0.5),
                   2 * std::sin(1.6) + 1);
}

TEST(IsFunctionElement, KnowsTheTypesItReads) {
  for (const char* t : {"Constant", "LinearFunction", "PolynomialFunction", "MultiplierFunction",
                        "SimmSpline", "NaturalCubicSpline", "PiecewiseLinearFunction",
                        "PiecewiseConstantFunction", "GCVSpline", "StepFunction", "Sine"})
    EXPECT_TRUE(isFunctionElement(t)) << t;
  EXPECT_FALSE(isFunctionElement("coordinates"));
  EXPECT_FALSE(isFunctionElement("ExpressionBasedFunction"));
  EXPECT_FALSE(isFunctionElement(nullptr));
}

// The fixture's parents, by name.
const XMLElement* findCase(const xml::Document& d, const std::string& name) {
  for (const XMLElement* c = d.getRoot()->FirstChildElement(); c; c = c->NextSiblingElement())
    if (xml::getName(c) == name) return c;
  ADD_FAILURE() << "no case " << name;
  return nullptr;
}

TEST(FindFunctionElement, AcceptsThe3xAnd4xLayouts) {
  const xml::Document d =
      xml::loadDocument(test::getSourcePath("tests/data/functions/layouts.xml"));
  const std::pair<const char*, const char*> cases[] = {
      {"axis_3x", "function"},
      {"axis_4x", "function"},
      {"multiplier_wrapped", "function"},
      {"multiplier_direct", "function"},
      {"multiplier_named", "function"},
      {"coupler_wrapped", "coupled_coordinates_function"},
      {"coupler_named", "coupled_coordinates_function"}};
  for (const auto& [name, property] : cases) {
    const XMLElement* parent = findCase(d, name);
    ASSERT_NE(parent, nullptr);
    const XMLElement* fe = findFunctionElement(parent, property);
    ASSERT_NE(fe, nullptr) << name;
    EXPECT_DOUBLE_EQ(readFunction(d, fe)->calcValue(0.5), parent->DoubleAttribute("expect"))
        << name;
  }
}

TEST(FindFunctionElement, KeepsEachMovingPathPointFunctionToItsProperty) {
  const xml::Document d =
      xml::loadDocument(test::getSourcePath("tests/data/functions/layouts.xml"));
  for (const char* name : {"moving_3x", "moving_4x"}) {
    const XMLElement* p = findCase(d, name);
    ASSERT_NE(p, nullptr);
    const XMLElement* fx = findFunctionElement(p, "x_location");
    const XMLElement* fy = findFunctionElement(p, "y_location");
    ASSERT_NE(fx, nullptr) << name;
    ASSERT_NE(fy, nullptr) << name;
    EXPECT_EQ(findFunctionElement(p, "z_location"), nullptr) << name;
    const double expectX = std::string(name) == "moving_3x" ? 2.0 : 3.0;
    const double expectY = std::string(name) == "moving_3x" ? 1.0 : 4.0;
    EXPECT_DOUBLE_EQ(readFunction(d, fx)->calcValue(0.5), expectX) << name;
    EXPECT_DOUBLE_EQ(readFunction(d, fy)->calcValue(0.5), expectY) << name;
  }
}

TEST(FindFunctionElement, ReturnsNullWhenAbsentAndFindsUnsupportedTypes) {
  const xml::Document d =
      xml::loadDocument(test::getSourcePath("tests/data/functions/layouts.xml"));
  EXPECT_EQ(findFunctionElement(findCase(d, "axis_missing"), "function"), nullptr);
  EXPECT_EQ(findFunctionElement(nullptr, "function"), nullptr);
  // Found, so the reader reports it instead of a silent default.
  const XMLElement* fe = findFunctionElement(findCase(d, "axis_unsupported"), "function");
  ASSERT_NE(fe, nullptr);
  EXPECT_THROW(readFunction(d, fe), Error);
}

TEST(FindFunctionElement, ReadsLeg6Dof9MuscMultiplierFunctions) {
  const xml::Document d = xml::loadDocument(
      test::getSharedPath("opensim-models/Models/Leg6Dof9Musc/leg6dof9musc.osim"));
  // knee_r's translation1: MultiplierFunction(SimmSpline) with scale 1.
  const XMLElement* axis = nullptr;
  std::vector<const XMLElement*> stack{d.getRoot()};
  while (!stack.empty() && !axis) {
    const XMLElement* e = stack.back();
    stack.pop_back();
    if (std::string(e->Name()) == "CustomJoint" && xml::getName(e) == "knee_r") {
      for (const XMLElement* t = e->FirstChildElement("SpatialTransform")->FirstChildElement(); t;
           t = t->NextSiblingElement())
        if (xml::getName(t) == "translation1") axis = t;
    }
    for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement())
      stack.push_back(c);
  }
  ASSERT_NE(axis, nullptr);
  const XMLElement* fe = findFunctionElement(axis, "function");
  ASSERT_NE(fe, nullptr);
  EXPECT_STREQ(fe->Name(), "MultiplierFunction");
  const FunctionPtr f = readFunction(d, fe);
  const FunctionPtr spline = makeSimmSpline(
      {-2.0944, -1.74533, -1.39626, -1.0472, -0.698132, -0.349066, -0.174533, 0.197344, 0.337395,
       0.490178, 1.52146, 2.0944},
      {-0.0037561, 0.00210107, 0.00482424, 0.00481249, 0.00248841, -0.00117378, -0.00363871,
       -0.00613534, -0.00637949, -0.00654265, -0.00637949, -0.00616234});
  for (double q : {-1.5, 0.0, 0.3}) EXPECT_EQ(f->calcValue(q), spline->calcValue(q)) << q;
}

// Malformed input: the message must name the file, the line and the element.
// Each snippet puts the offending element on line 3.
void expectError(const std::string& element, const std::string& needle) {
  const std::string text = "<Test>\n<Padding/>\n" + element + "\n</Test>";
  const xml::Document d = xml::parseDocument(text, "broken.osim");
  const XMLElement* e = d.getRoot()->FirstChildElement()->NextSiblingElement();
  try {
    readFunction(d, e);
    ADD_FAILURE() << "no error for " << element;
  } catch (const Error& err) {
    const std::string what = err.what();
    EXPECT_NE(what.find("broken.osim:3:"), std::string::npos) << what;
    EXPECT_NE(what.find("<" + std::string(e->Name()) + ">"), std::string::npos) << what;
    EXPECT_NE(what.find(needle), std::string::npos) << what;
  }
}

TEST(ReadFunctionErrors, UnknownType) {
  expectError("<ExpressionBasedFunction name=\"function\"/>", "not a function type");
}

TEST(ReadFunctionErrors, XAndYLengthsDiffer) {
  expectError("<SimmSpline><x>0 1 2</x><y>0 1</y></SimmSpline>", "3 x values but 2 y values");
}

TEST(ReadFunctionErrors, TooFewPoints) {
  expectError("<SimmSpline><x>0</x><y>0</y></SimmSpline>", "at least 2 points");
  expectError("<PiecewiseLinearFunction><x></x><y></y></PiecewiseLinearFunction>",
              "at least 2 points");
  expectError("<GCVSpline><half_order>3</half_order><x>0 1 2 3 4</x><y>0 1 2 3 4</y></GCVSpline>",
              "at least 6 points");
}

TEST(ReadFunctionErrors, NonIncreasingX) {
  expectError("<SimmSpline><x>0 1 1 2</x><y>0 1 2 3</y></SimmSpline>", "strictly increasing");
  expectError("<NaturalCubicSpline><x>0 2 1</x><y>0 1 2</y></NaturalCubicSpline>",
              "strictly increasing");
}

TEST(ReadFunctionErrors, NaNX) {
  expectError("<PiecewiseLinearFunction><x>0 NaN 2</x><y>0 1 2</y></PiecewiseLinearFunction>",
              "x[1] is NaN");
}

TEST(ReadFunctionErrors, MissingNestedFunction) {
  expectError("<MultiplierFunction><scale>2</scale></MultiplierFunction>", "no function to scale");
  expectError("<MultiplierFunction><function></function></MultiplierFunction>",
              "no function to scale");
}

TEST(ReadFunctionErrors, WrongCoefficientCounts) {
  expectError("<LinearFunction><coefficients>2</coefficients></LinearFunction>",
              "at least 2 numbers");
  expectError(
      "<GCVSpline><half_order>1</half_order><x>0 1 2</x><coefficients>1 2</coefficients>"
      "</GCVSpline>",
      "3 x values but 2 coefficients");
}

TEST(ReadFunctionErrors, GCVSplineWithoutDataOrHalfOrder) {
  expectError("<GCVSpline><half_order>3</half_order><x>0 1 2 3 4 5</x></GCVSpline>", "no <y>");
  expectError("<GCVSpline><x>0 1</x><y>0 1</y></GCVSpline>", "half_order 0");
}

TEST(ReadFunctionErrors, EqualStepTimes) {
  expectError(
      "<StepFunction><transition_start_time>1</transition_start_time>"
      "<transition_end_time>1</transition_end_time></StepFunction>",
      "different");
}

TEST(ReadFunctionErrors, NestedErrorsNameTheNestedElement) {
  const std::string text =
      "<Test>\n<MultiplierFunction>\n<function>\n<SimmSpline><x>0 1</x><y>0</y></SimmSpline>\n"
      "</function>\n</MultiplierFunction>\n</Test>";
  const xml::Document d = xml::parseDocument(text, "nested.osim");
  try {
    readFunction(d, d.getRoot()->FirstChildElement());
    ADD_FAILURE() << "no error";
  } catch (const Error& err) {
    EXPECT_NE(std::string(err.what()).find("nested.osim:4: <SimmSpline>"), std::string::npos)
        << err.what();
  }
}

TEST(ReadFunctionErrors, TextThatIsNotANumberNamesItsElement) {
  const xml::Document d = xml::parseDocument(
      "<Test>\n<SimmSpline>\n<x>0 one</x><y>0 1</y></SimmSpline></Test>", "t.osim");
  try {
    readFunction(d, d.getRoot()->FirstChildElement());
    ADD_FAILURE() << "no error";
  } catch (const Error& err) {
    EXPECT_NE(std::string(err.what()).find("t.osim:3: <x>"), std::string::npos) << err.what();
  }
}

}  // namespace
}  // namespace kinesim
