// Tests of the tinyxml2 helpers (core/io/xml.cpp) that the .osim and setup
// readers use: messages name file, line and element; numbers read as OpenSim
// reads them.
#include "core/io/xml.h"

#include <gtest/gtest.h>

#include <clocale>
#include <cmath>
#include <functional>

#include "core/error.h"
#include "support/comma_locale.h"
#include "support/test_paths.h"

namespace kinesim {
namespace {

std::string getErrorMessage(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  ADD_FAILURE() << "no kinesim::Error thrown";
  return "";
}

#define EXPECT_CONTAINS(text, needle) \
  EXPECT_NE(std::string(text).find(needle), std::string::npos) << "in: " << (text)

const char* const kModel = R"(<?xml version="1.0" encoding="UTF-8" ?>
<OpenSimDocument Version="40000">
  <Model name="leg">
    <gravity> 0 -9.80665   0 </gravity>
    <Body name="pelvis">
      <mass>11.777</mass>
      <count>3</count>
      <fraction>2.5</fraction>
      <visible>true</visible>
      <empty></empty>
      <label>  hello world  </label>
      <short>1 2</short>
      <bad>1.5kg</bad>
    </Body>
    <Body name="femur_r"/>
  </Model>
</OpenSimDocument>
)";

struct XmlDocumentTest : ::testing::Test {
  xml::Document doc = xml::parseDocument(kModel, "leg.osim");
  const tinyxml2::XMLElement* model = xml::findChild(doc.getRoot(), "Model");
  const tinyxml2::XMLElement* body = xml::findChild(model, "Body");
};

TEST_F(XmlDocumentTest, NavigatesElements) {
  EXPECT_EQ(doc.path, "leg.osim");
  EXPECT_STREQ(doc.getRoot()->Name(), "OpenSimDocument");
  ASSERT_NE(model, nullptr);
  EXPECT_EQ(xml::getName(model), "leg");
  const auto bodies = xml::getChildren(model);
  ASSERT_EQ(bodies.size(), 3u);  // gravity and two bodies
  EXPECT_EQ(xml::getName(bodies[2]), "femur_r");
  EXPECT_EQ(xml::getName(bodies[0]), "");
  EXPECT_EQ(xml::findChild(model, "Joint"), nullptr);
  EXPECT_EQ(xml::findChild(nullptr, "Joint"), nullptr);
  EXPECT_TRUE(xml::getChildren(nullptr).empty());
  EXPECT_EQ(xml::getText(xml::findChild(body, "label")), "hello world");
  EXPECT_EQ(xml::getText(xml::findChild(body, "empty")), "");
  EXPECT_EQ(xml::getText(nullptr), "");
}

TEST_F(XmlDocumentTest, DescribeAndFailNameFileLineAndElement) {
  EXPECT_EQ(xml::describe(doc, body), "leg.osim:5: <Body> 'pelvis'");
  EXPECT_EQ(xml::describe(doc, xml::findChild(body, "mass")), "leg.osim:6: <mass>");
  EXPECT_EQ(xml::describe(doc, nullptr), "leg.osim");
  EXPECT_EQ(getErrorMessage([&] { xml::fail(doc, body, "has no mass."); }),
            "leg.osim:5: <Body> 'pelvis': has no mass.");
}

TEST_F(XmlDocumentTest, ReadsChildValuesWithDefaults) {
  EXPECT_EQ(xml::readDouble(doc, body, "mass", 0), 11.777);
  EXPECT_EQ(xml::readDouble(doc, body, "absent", 4.5), 4.5);
  EXPECT_EQ(xml::readDouble(doc, body, "empty", 4.5), 4.5);
  EXPECT_EQ(xml::readInt(doc, body, "count", 0), 3);
  EXPECT_EQ(xml::readInt(doc, body, "absent", -7), -7);
  EXPECT_TRUE(xml::readBool(doc, body, "visible", false));
  EXPECT_FALSE(xml::readBool(doc, body, "absent", false));
  EXPECT_EQ(xml::readString(body, "label"), "hello world");
  EXPECT_EQ(xml::readString(body, "absent", "none"), "none");
  const std::array<double, 3> g = xml::readVec3(doc, model, "gravity", {0, 0, 0});
  EXPECT_EQ(g, (std::array<double, 3>{0, -9.80665, 0}));
  EXPECT_EQ(xml::readVec3(doc, model, "absent", {1, 2, 3}), (std::array<double, 3>{1, 2, 3}));
  EXPECT_EQ(xml::readVector(doc, body, "short", {}), (std::vector<double>{1, 2}));
  EXPECT_EQ(xml::readVector(doc, body, "absent", {9}), (std::vector<double>{9}));
}

TEST_F(XmlDocumentTest, BadValuesAreErrorsAtTheirElement) {
  EXPECT_EQ(getErrorMessage([&] { xml::readDouble(doc, body, "bad", 0); }),
            "leg.osim:13: <bad>: '1.5kg' is not a number.");
  EXPECT_CONTAINS(getErrorMessage([&] { xml::readInt(doc, body, "fraction", 0); }),
                  "leg.osim:8: <fraction>: '2.5' is not a whole number.");
  EXPECT_CONTAINS(getErrorMessage([&] { xml::readBool(doc, body, "mass", false); }),
                  "'11.777' is not true or false.");
  EXPECT_CONTAINS(getErrorMessage([&] {
                    xml::readVec3(doc, body, "short", {0, 0, 0});
                  }),
                  "leg.osim:12: <short>: expected 3 numbers, found 2.");
}

TEST_F(XmlDocumentTest, ParsesNumbersAsOpenSimWritesThem) {
  const auto* e = body;
  EXPECT_EQ(xml::parseNumber(doc, e, "1.5"), 1.5);
  EXPECT_EQ(xml::parseNumber(doc, e, "  -2e3 \n"), -2000.0);
  EXPECT_EQ(xml::parseNumber(doc, e, "+0.25"), 0.25);
  EXPECT_EQ(xml::parseNumber(doc, e, ".5"), 0.5);
  for (const char* s : {"inf", "Inf", "Infinity", "INFINITY", "+inf", "+Infinity"})
    EXPECT_EQ(xml::parseNumber(doc, e, s), HUGE_VAL) << s;
  for (const char* s : {"-inf", "-Infinity"}) EXPECT_EQ(xml::parseNumber(doc, e, s), -HUGE_VAL);
  EXPECT_TRUE(std::isnan(xml::parseNumber(doc, e, "NaN")));
  EXPECT_TRUE(std::isnan(xml::parseNumber(doc, e, "nan")));
  EXPECT_TRUE(std::signbit(xml::parseNumber(doc, e, "-0")));
  for (const char* s : {"", "abc", "1.5.2", "1,5", "--1", "+-1", "1e"})
    EXPECT_CONTAINS(getErrorMessage([&] { xml::parseNumber(doc, e, s); }), "is not a number");
  EXPECT_CONTAINS(getErrorMessage([&] { xml::parseNumber(doc, e, "1e999"); }),
                  "'1e999' is out of the range of a double");
  EXPECT_EQ(xml::parseNumbers(doc, e, " 1 2\n3\t-4 "), (std::vector<double>{1, 2, 3, -4}));
  EXPECT_TRUE(xml::parseNumbers(doc, e, "  ").empty());
  EXPECT_CONTAINS(getErrorMessage([&] { xml::parseNumbers(doc, e, "1 x 3"); }), "'x'");
}

TEST_F(XmlDocumentTest, ParsesBooleans) {
  for (const char* s : {"true", "TRUE", "True", "1", "yes", " true "})
    EXPECT_TRUE(xml::parseBool(doc, body, s)) << s;
  for (const char* s : {"false", "FALSE", "0", "no"}) EXPECT_FALSE(xml::parseBool(doc, body, s));
  EXPECT_CONTAINS(getErrorMessage([&] { xml::parseBool(doc, body, "maybe"); }), "'maybe'");
}

TEST(XmlTest, NumbersDoNotDependOnTheCLocale) {
  // A Qt GUI calls setlocale(LC_ALL, ""): with a German or French locale
  // strtod stops at the '.' of "1.5".
  const test::CommaLocale locale;
  KINESIM_REQUIRE_COMMA_LOCALE(locale);
  const xml::Document doc = xml::parseDocument("<a>1.5 2.25</a>", "l.xml");
  EXPECT_EQ(xml::parseNumbers(doc, doc.getRoot(), xml::getText(doc.getRoot())),
            (std::vector<double>{1.5, 2.25}));
  EXPECT_EQ(xml::formatNumber(0.5), "0.5");
}

TEST(XmlTest, FormatNumberIsShortestRoundTrip) {
  EXPECT_EQ(xml::formatNumber(0.1), "0.1");
  EXPECT_EQ(xml::formatNumber(1.0), "1");
  EXPECT_EQ(xml::formatNumber(-9.80665), "-9.80665");
  EXPECT_EQ(xml::formatNumber(-0.0), "-0");
  EXPECT_EQ(xml::formatNumber(std::nan("")), "NaN");
  EXPECT_EQ(xml::formatNumber(HUGE_VAL), "Infinity");
  EXPECT_EQ(xml::formatNumber(-HUGE_VAL), "-Infinity");
  const xml::Document doc = xml::parseDocument("<a/>", "r.xml");
  for (double v : {1.0 / 3.0, 2.0 / 3.0 * 1e-300, 123456.789e100, 0.017453292519943295}) {
    const std::string s = xml::formatNumber(v);
    EXPECT_EQ(xml::parseNumber(doc, doc.getRoot(), s), v) << s;
  }
  // And what it writes, parseNumber reads, including the special values.
  EXPECT_EQ(xml::parseNumber(doc, doc.getRoot(), xml::formatNumber(-HUGE_VAL)), -HUGE_VAL);
}

TEST(XmlTest, SplitWords) {
  EXPECT_EQ(xml::splitWords("  a b\tc\n d "), (std::vector<std::string>{"a", "b", "c", "d"}));
  EXPECT_TRUE(xml::splitWords(" \n ").empty());
}

TEST(XmlTest, MalformedOrEmptyDocumentsAreErrorsWithALine) {
  EXPECT_CONTAINS(getErrorMessage([] { xml::parseDocument("", "e.osim"); }),
                  "e.osim: the file is empty");
  EXPECT_CONTAINS(getErrorMessage([] { xml::parseDocument(" \n\t", "e.osim"); }),
                  "e.osim: the file is empty");
  const std::string msg =
      getErrorMessage([] { xml::parseDocument("<a>\n<b>\n</a>\n", "bad.osim"); });
  EXPECT_CONTAINS(msg, "bad.osim:");
  EXPECT_CONTAINS(msg, "malformed XML");
  EXPECT_CONTAINS(getErrorMessage([] { xml::parseDocument("<a", "cut.osim"); }), "cut.osim:1:");
  EXPECT_CONTAINS(getErrorMessage([] { xml::parseDocument("<!-- only a comment -->", "c.osim"); }),
                  "c.osim");
}

TEST(XmlTest, LoadDocumentReadsFilesAndNamesMissingOnes) {
  const std::string dir = test::makeOutputDir("xml_load");
  test::writeFile(dir + "/m.osim", kModel);
  const xml::Document doc = xml::loadDocument(dir + "/m.osim");
  EXPECT_EQ(doc.path, dir + "/m.osim");
  EXPECT_EQ(xml::getName(xml::findChild(doc.getRoot(), "Model")), "leg");
  EXPECT_CONTAINS(getErrorMessage([&] { xml::loadDocument(dir + "/none.osim"); }),
                  dir + "/none.osim: cannot open the file");
  // A folder is reported as a folder, not as an empty file.
  EXPECT_CONTAINS(getErrorMessage([&] { xml::loadDocument(dir); }), "is a folder, not a file");
}

}  // namespace
}  // namespace kinesim
