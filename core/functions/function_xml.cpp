// Reading OpenSim function elements. Property defaults are OpenSim's (a
// property missing from the file keeps its C++ default); every problem is
// reported against the function element, with file and line.
#include "core/functions/function_xml.h"

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/functions/function_impl.h"
#include "core/functions/function_types.h"

namespace kinesim {

namespace {

using tinyxml2::XMLElement;

// The element names we read. natCubicSpline is OpenSim's older name for
// NaturalCubicSpline, which OpenSim 4 reads as a SimmSpline.
constexpr const char* kFunctionTypes[] = {"Constant",
                                          "LinearFunction",
                                          "PolynomialFunction",
                                          "SimmSpline",
                                          "NaturalCubicSpline",
                                          "natCubicSpline",
                                          "GCVSpline",
                                          "PiecewiseLinearFunction",
                                          "PiecewiseConstantFunction",
                                          "MultiplierFunction",
                                          "StepFunction",
                                          "Sine"};

std::string listTypes() {
  std::string out;
  for (const char* t : kFunctionTypes) {
    if (std::strcmp(t, "natCubicSpline") == 0) continue;
    if (!out.empty()) out += ", ";
    out += t;
  }
  return out;
}

// Numbers of a list property. SimTK::Vector properties may be written as
// "~[1 2 3]" or "(1,2,3)"; brackets, tildes and commas are separators here.
std::vector<double> readNumbers(const xml::Document& d, const XMLElement* parent, const char* name,
                                const std::vector<double>& fallback) {
  const XMLElement* c = xml::findChild(parent, name);
  if (!c) return fallback;
  std::string text = xml::getText(c);
  for (char& ch : text) {
    if (ch == '~' || ch == '[' || ch == ']' || ch == '(' || ch == ')' || ch == ',') ch = ' ';
  }
  if (xml::splitWords(text).empty()) return fallback;
  return xml::parseNumbers(d, c, text);
}

void failIf(const xml::Document& d, const XMLElement* e, const std::string& problem) {
  if (!problem.empty()) xml::fail(d, e, problem);
}

// x and y of the knot-based types, checked before the factory sees them.
struct Knots {
  std::vector<double> x, y;
};

Knots readKnots(const xml::Document& d, const XMLElement* e, size_t minPoints) {
  Knots k{readNumbers(d, e, "x", {}), readNumbers(d, e, "y", {})};
  failIf(d, e, detail::checkKnots(k.x, k.y, minPoints));
  return k;
}

FunctionPtr readLinear(const xml::Document& d, const XMLElement* e) {
  std::vector<double> c = readNumbers(d, e, "coefficients", {1, 0});
  if (c.size() < 2) {
    xml::fail(d, e,
              "needs N slopes and an intercept in <coefficients> (at least 2 numbers, e.g. "
              "\"1 0\"), found " +
                  std::to_string(c.size()) + ".");
  }
  return makeLinearFunction(std::move(c));
}

FunctionPtr readMultiplier(const xml::Document& d, const XMLElement* e) {
  const XMLElement* inner = findFunctionElement(e, "function");
  if (!inner) {
    xml::fail(d, e,
              "has no function to scale; put one function element (e.g. <Constant>) inside "
              "<function>.");
  }
  FunctionPtr g = readFunction(d, inner);
  return makeMultiplierFunction(std::move(g), xml::readDouble(d, e, "scale", 1.0));
}

FunctionPtr readGCVSpline(const xml::Document& d, const XMLElement* e) {
  // OpenSim's default half_order is 0, which cannot be fitted.
  const int halfOrder = xml::readInt(d, e, "half_order", 0);
  if (halfOrder < 1) {
    xml::fail(d, e,
              "has half_order " + std::to_string(halfOrder) +
                  "; it must be 1 or more (degree = 2*half_order - 1, e.g. 3 for a quintic).");
  }
  const size_t minPoints = 2 * static_cast<size_t>(halfOrder);
  const double errorVariance = xml::readDouble(d, e, "error_variance", 0.0);
  // OpenSim 4 refits from x and y whenever it builds the spline and ignores
  // stored coefficients (which it writes as the fit's output, possibly
  // zeros) and weights (SplineFitter uses unit weights). Files from before y
  // was a property (OpenSim 1.x) carry only x and coefficients.
  std::vector<double> x = readNumbers(d, e, "x", {});
  std::vector<double> y = readNumbers(d, e, "y", {});
  if (!y.empty()) {
    failIf(d, e, detail::checkKnots(x, y, minPoints));
    try {
      return makeGCVSpline(halfOrder, x, y, errorVariance);
    } catch (const Error& err) {
      // Fitting problems (Simbody's) come back as "GCVSpline: ..."; restate
      // them at this element.
      std::string what = err.what();
      const std::string prefix = "GCVSpline: ";
      if (what.compare(0, prefix.size(), prefix) == 0) what.erase(0, prefix.size());
      xml::fail(d, e, what);
    }
  }
  std::vector<double> c = readNumbers(d, e, "coefficients", {});
  if (c.empty()) {
    xml::fail(d, e, "has no <y> values (nor stored <coefficients>) to build the spline from.");
  }
  if (c.size() != x.size()) {
    xml::fail(d, e,
              "has " + std::to_string(x.size()) + " x values but " + std::to_string(c.size()) +
                  " coefficients; there must be one coefficient per x.");
  }
  failIf(d, e, detail::checkAbscissae(x.data(), x.size(), minPoints));
  failIf(d, e, detail::checkFinite("coefficients", c.data(), c.size()));
  return makeGCVSplineFromCoefficients(halfOrder, std::move(x), std::move(c));
}

FunctionPtr readStep(const xml::Document& d, const XMLElement* e) {
  // Defaults from OpenSim's StepFunction::setupProperties.
  const double start = xml::readDouble(d, e, "transition_start_time", 0.99);
  const double end = xml::readDouble(d, e, "transition_end_time", 1.01);
  if (!(start != end) || !std::isfinite(start) || !std::isfinite(end)) {
    xml::fail(d, e,
              "needs finite, different transition_start_time and transition_end_time (found " +
                  xml::formatNumber(start) + " and " + xml::formatNumber(end) + ").");
  }
  return makeStepFunction(start, end, xml::readDouble(d, e, "start_value", 0.0),
                          xml::readDouble(d, e, "end_value", 1.0));
}

}  // namespace

bool isFunctionElement(const char* name) {
  if (!name) return false;
  for (const char* t : kFunctionTypes) {
    if (std::strcmp(t, name) == 0) return true;
  }
  return false;
}

FunctionPtr readFunction(const xml::Document& d, const XMLElement* e) {
  if (!e) throw Error(d.path + ": no function element to read.");
  const std::string type = e->Name();
  if (type == "Constant") return makeConstant(xml::readDouble(d, e, "value", 0.0));
  if (type == "LinearFunction") return readLinear(d, e);
  if (type == "PolynomialFunction") {
    // OpenSim's default is the constant polynomial 1.
    return makePolynomialFunction(readNumbers(d, e, "coefficients", {1}));
  }
  if (type == "MultiplierFunction") return readMultiplier(d, e);
  if (type == "SimmSpline") {
    Knots k = readKnots(d, e, 2);
    return makeSimmSpline(std::move(k.x), std::move(k.y));
  }
  if (type == "NaturalCubicSpline" || type == "natCubicSpline") {
    Knots k = readKnots(d, e, 2);
    return makeNaturalCubicSpline(std::move(k.x), std::move(k.y));
  }
  if (type == "PiecewiseLinearFunction") {
    Knots k = readKnots(d, e, 2);
    return makePiecewiseLinearFunction(std::move(k.x), std::move(k.y));
  }
  if (type == "PiecewiseConstantFunction") {
    Knots k = readKnots(d, e, 1);
    return makePiecewiseConstantFunction(std::move(k.x), std::move(k.y));
  }
  if (type == "GCVSpline") return readGCVSpline(d, e);
  if (type == "StepFunction") return readStep(d, e);
  if (type == "Sine") {
    // Defaults from OpenSim's Sine::constructProperties.
    return makeSine(xml::readDouble(d, e, "amplitude", 1.0), xml::readDouble(d, e, "omega", 1.0),
                    xml::readDouble(d, e, "phase", 0.0), xml::readDouble(d, e, "offset", 0.0));
  }
  xml::fail(d, e, "is not a function type Kinesim reads; use one of " + listTypes() + ".");
}

const XMLElement* findFunctionElement(const XMLElement* parent, const char* propertyName) {
  if (!parent || !propertyName) return nullptr;
  // 3.x (and old-style object properties in 4.x files): a wrapper element
  // named after the property holds the function, whatever its type.
  if (const XMLElement* wrapper = parent->FirstChildElement(propertyName)) {
    if (const XMLElement* inner = wrapper->FirstChildElement()) return inner;
  }
  // 4.x: the function element itself carries name="<propertyName>". Any
  // element so named counts, so an unsupported type is reported rather than
  // silently replaced by a default.
  for (const XMLElement* c = parent->FirstChildElement(); c; c = c->NextSiblingElement()) {
    if (xml::getName(c) == propertyName) return c;
  }
  // Unnamed function elements directly inside the parent. A function named
  // for another property (<SimmSpline name="x_location"> when asked for
  // y_location) is not ours.
  for (const XMLElement* c = parent->FirstChildElement(); c; c = c->NextSiblingElement()) {
    if (isFunctionElement(c->Name()) && xml::getName(c).empty()) return c;
  }
  return nullptr;
}

}  // namespace kinesim
