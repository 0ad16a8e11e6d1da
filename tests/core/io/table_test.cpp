// Tests of the time-series Table (core/io/table.cpp).
#include "core/io/table.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>

#include "core/error.h"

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

Table makeTable(const std::vector<double>& times) {
  Table t({"a", "b"});
  for (size_t i = 0; i < times.size(); ++i)
    t.appendRow(times[i], {static_cast<double>(i), 10.0 * static_cast<double>(i)});
  return t;
}

TEST(TableTest, StoresRowsAndColumns) {
  Table t({"q1", "q2", "q3"});
  t.setName("Coordinates");
  EXPECT_EQ(t.getName(), "Coordinates");
  EXPECT_EQ(t.getNumColumns(), 3);
  EXPECT_EQ(t.getNumRows(), 0);
  t.reserveRows(10);
  t.appendRow(0.0, {1, 2, 3});
  const double row[3] = {4, 5, 6};
  t.appendRow(0.5, row);
  ASSERT_EQ(t.getNumRows(), 2);
  EXPECT_EQ(t.getTimes(), (std::vector<double>{0.0, 0.5}));
  EXPECT_EQ(t.getTime(1), 0.5);
  EXPECT_EQ(t.getValue(1, 2), 6.0);
  EXPECT_EQ(t.getRow(1)[0], 4.0);
  t.updValue(0, 1) = 20;
  EXPECT_EQ(t.getValue(0, 1), 20.0);
  EXPECT_EQ(t.getColumn(1), (std::vector<double>{20, 5}));
  EXPECT_EQ(t.getColumn("q3"), (std::vector<double>{3, 6}));
  EXPECT_EQ(t.findColumnIndex("q2"), 1);
  EXPECT_EQ(t.findColumnIndex("q9"), -1);
  EXPECT_TRUE(t.hasColumn("q1"));
  EXPECT_FALSE(t.hasColumn("Q1"));
  t.setTime(1, 0.75);
  EXPECT_EQ(t.getTime(1), 0.75);
}

TEST(TableTest, ReportsMisuseAsErrors) {
  Table t({"a", "b"});
  t.setName("demo");
  EXPECT_CONTAINS(getErrorMessage([&] { t.appendRow(0, {1.0}); }),
                  "a row of 1 values was appended to a table of 2 columns");
  t.appendRow(0, {1, 2});
  EXPECT_CONTAINS(getErrorMessage([&] {
                    t.setLabels({"x", "y"});
                  }),
                  "table 'demo': cannot replace the column labels");
  EXPECT_CONTAINS(getErrorMessage([&] { t.getColumn("zz"); }), "no column 'zz'");
  EXPECT_CONTAINS(getErrorMessage([&] { t.getColumn(2); }), "column index 2 is out of range");
  EXPECT_CONTAINS(getErrorMessage([&] {
                    t.appendColumn("c", {1, 2});
                  }),
                  "column 'c' has 2 values but the table has 1 rows");
}

TEST(TableTest, SetLabelsBeforeRows) {
  Table t;
  t.setLabels({"x"});
  t.appendRow(1.0, {2.0});
  EXPECT_EQ(t.getLabels(), std::vector<std::string>{"x"});
}

TEST(TableTest, AppendColumnKeepsTheOtherValues) {
  Table t = makeTable({0, 1, 2});
  t.appendColumn("c", {7, 8, 9});
  ASSERT_EQ(t.getNumColumns(), 3);
  for (int r = 0; r < 3; ++r) {
    EXPECT_EQ(t.getValue(r, 0), r);
    EXPECT_EQ(t.getValue(r, 1), 10.0 * r);
    EXPECT_EQ(t.getValue(r, 2), 7.0 + r);
  }
  t.appendRow(3, {3, 30, 10});
  EXPECT_EQ(t.getColumn("c").back(), 10.0);
  Table empty;
  empty.appendColumn("only", {});
  EXPECT_EQ(empty.getNumColumns(), 1);
}

TEST(TableTest, MetadataAndDescription) {
  Table t({"a"});
  EXPECT_FALSE(t.isInDegrees());  // absent means radians
  t.setInDegrees(true);
  EXPECT_EQ(t.getMetadata("inDegrees"), "yes");
  EXPECT_TRUE(t.isInDegrees());
  t.setInDegrees(false);
  EXPECT_EQ(t.getMetadata("inDegrees"), "no");
  t.setMetadata("DataRate", "60");
  EXPECT_EQ(t.getMetadata("DataRate"), "60");
  EXPECT_EQ(t.getMetadata("Units", "m"), "m");
  EXPECT_EQ(t.getMetadata().size(), 2u);
  t.setDescription({"", "line"});
  EXPECT_EQ(t.getDescription(), (std::vector<std::string>{"", "line"}));
}

TEST(TableTest, FindNearestRowTiesGoToTheLaterRow) {
  const Table t = makeTable({0.0, 0.5, 1.0, 2.0});
  EXPECT_EQ(t.findNearestRow(-5), 0);
  EXPECT_EQ(t.findNearestRow(0.0), 0);
  EXPECT_EQ(t.findNearestRow(0.2), 0);
  EXPECT_EQ(t.findNearestRow(0.25), 1);  // halfway: the later row
  EXPECT_EQ(t.findNearestRow(0.3), 1);
  EXPECT_EQ(t.findNearestRow(0.5), 1);
  EXPECT_EQ(t.findNearestRow(1.5), 3);  // halfway again
  EXPECT_EQ(t.findNearestRow(1.49), 2);
  EXPECT_EQ(t.findNearestRow(2.0), 3);
  EXPECT_EQ(t.findNearestRow(99), 3);
  EXPECT_EQ(makeTable({3.0}).findNearestRow(0), 0);
  EXPECT_CONTAINS(getErrorMessage([] { Table({"a"}).findNearestRow(0); }), "no rows");
}

TEST(TableTest, FindLastRowAtOrBefore) {
  const Table t = makeTable({0.0, 0.5, 1.0, 2.0});
  EXPECT_EQ(t.findLastRowAtOrBefore(-1), 0);  // before the first row
  EXPECT_EQ(t.findLastRowAtOrBefore(0.0), 0);
  EXPECT_EQ(t.findLastRowAtOrBefore(0.49), 0);
  EXPECT_EQ(t.findLastRowAtOrBefore(0.5), 1);  // exactly on a row
  EXPECT_EQ(t.findLastRowAtOrBefore(1.99), 2);
  EXPECT_EQ(t.findLastRowAtOrBefore(2.0), 3);
  EXPECT_EQ(t.findLastRowAtOrBefore(50), 3);
  // As OpenSim's linear search: a NaN time compares false, so the last row.
  EXPECT_EQ(t.findLastRowAtOrBefore(std::numeric_limits<double>::quiet_NaN()), 3);
  EXPECT_EQ(Table({"a"}).findLastRowAtOrBefore(0), -1);
}

}  // namespace
}  // namespace kinesim
