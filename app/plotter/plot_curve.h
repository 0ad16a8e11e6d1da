// The data of the plotter's curves, kept apart from the widgets: each curve
// is a name and its (x, y) points, taken as they are from a table (no
// resampling, no arithmetic), and the CSV file the plotter exports.
#pragma once

#include <string>
#include <vector>

#include "core/io/table.h"

namespace kinesim {

struct PlotCurve {
  std::string name;    // legend text, e.g. "knee_angle_r" or "rect_fem_r.MomentArm"
  std::string xLabel;  // "time" or the x column's label
  std::vector<double> x;
  std::vector<double> y;
  bool operator==(const PlotCurve& o) const {
    return name == o.name && xLabel == o.xLabel && x == o.x && y == o.y;
  }
};

// The x column name meaning the table's time.
inline const char* kTimeColumn = "time";

// One curve per y column, against time (xColumn "time") or another column
// of the same table; the values are the table's own. Throws kinesim::Error
// naming the table and the column that is not there.
std::vector<PlotCurve> makeTableCurves(const Table& table, const std::string& xColumn,
                                       const std::vector<std::string>& yColumns);

// CSV with two columns per curve, headed "<xLabel>" and "<name>", one row
// per point (blank cells where a curve is shorter),
// numbers in their shortest exact form so that reading the file gives the
// same doubles. Names must not hold commas, quotes or line breaks (throws
// kinesim::Error otherwise).
std::string formatPlotCsv(const std::vector<PlotCurve>& curves);
// Reads formatPlotCsv's output back; throws kinesim::Error naming the line.
std::vector<PlotCurve> parsePlotCsv(const std::string& text, const std::string& pathForMessages);
// Atomic (writeFileAtomically).
void writePlotCsv(const std::string& path, const std::vector<PlotCurve>& curves);

}  // namespace kinesim
