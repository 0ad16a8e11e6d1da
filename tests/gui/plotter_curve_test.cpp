// The plotter's data: curves taken from tables and the CSV format.
#include "app/plotter/plot_curve.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/error.h"

namespace kinesim {
namespace {

TEST(PlotCurve, CurvesAreTheTablesColumns) {
  Table t(std::vector<std::string>{"x", "y"});
  t.appendRow(0.5, std::vector<double>{1, 2});
  t.appendRow(0.75, std::vector<double>{3, 4});
  const std::vector<PlotCurve> c = makeTableCurves(t, "x", {"y", "time"});
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[0].x, (std::vector<double>{1, 3}));
  EXPECT_EQ(c[0].y, (std::vector<double>{2, 4}));
  EXPECT_EQ(c[1].y, (std::vector<double>{0.5, 0.75}));
  EXPECT_THROW(makeTableCurves(t, "z", {"y"}), Error);
}

TEST(PlotCurve, CsvRoundTripsEveryDouble) {
  std::vector<PlotCurve> curves(2);
  curves[0] = {"a", "time", {0.1, 0.2, 1.0 / 3.0}, {-1e-300, 5e-324, 123456789.123456789}};
  curves[1] = {"b", "knee", {-0.0}, {std::numeric_limits<double>::infinity()}};
  const std::string text = formatPlotCsv(curves);
  EXPECT_EQ(text.substr(0, text.find('\n')), "time,a,knee,b");
  const std::vector<PlotCurve> back = parsePlotCsv(text, "x.csv");
  EXPECT_EQ(back, curves);
  EXPECT_TRUE(std::signbit(back[1].x[0]));
  // NaN survives too (compared apart: NaN != NaN).
  curves[1].y[0] = std::nan("");
  EXPECT_TRUE(std::isnan(parsePlotCsv(formatPlotCsv(curves), "x.csv")[1].y[0]));
}

TEST(PlotCurve, CsvRefusesWhatItCannotHold) {
  std::vector<PlotCurve> curves(1);
  curves[0] = {"a,b", "time", {1}, {2}};
  EXPECT_THROW(formatPlotCsv(curves), Error);
  try {
    parsePlotCsv("time,a\n1,2\n1,x\n", "bad.csv");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.csv:3"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parsePlotCsv("time,a,b\n", "odd.csv"), Error);
  EXPECT_THROW(parsePlotCsv("time,a\n1,2,3\n", "cells.csv"), Error);
}

}  // namespace
}  // namespace kinesim
