#include "app/plotter/plot_curve.h"

#include <algorithm>
#include <charconv>
#include <sstream>

#include "core/error.h"
#include "core/io/file_util.h"
#include "core/io/xml.h"

namespace kinesim {

std::vector<PlotCurve> makeTableCurves(const Table& table, const std::string& xColumn,
                                       const std::vector<std::string>& yColumns) {
  const std::string tableName = table.getName().empty() ? "the table" : "'" + table.getName() + "'";
  auto column = [&](const std::string& label) {
    if (label == kTimeColumn) return table.getTimes();
    if (!table.hasColumn(label))
      throw Error("Plot: " + tableName + " has no column '" + label + "'.");
    return table.getColumn(label);
  };
  const std::vector<double> x = column(xColumn);
  std::vector<PlotCurve> curves;
  for (const std::string& label : yColumns) {
    PlotCurve c;
    c.name = label;
    c.xLabel = xColumn;
    c.x = x;
    c.y = column(label);
    curves.push_back(std::move(c));
  }
  return curves;
}

namespace {

void checkCsvName(const std::string& name) {
  if (name.find_first_of(",\"\r\n") != std::string::npos)
    throw Error("Plot CSV: the curve name '" + name +
                "' holds a comma, quote or line break; rename the curve before exporting.");
}

std::vector<std::string> splitCells(const std::string& line) {
  std::vector<std::string> cells;
  std::string::size_type from = 0;
  while (true) {
    const auto comma = line.find(',', from);
    cells.push_back(line.substr(from, comma - from));
    if (comma == std::string::npos) break;
    from = comma + 1;
  }
  return cells;
}

}  // namespace

std::string formatPlotCsv(const std::vector<PlotCurve>& curves) {
  std::string out;
  size_t rows = 0;
  for (size_t k = 0; k < curves.size(); ++k) {
    checkCsvName(curves[k].name);
    checkCsvName(curves[k].xLabel);
    if (curves[k].x.size() != curves[k].y.size())
      throw Error("Plot CSV: curve '" + curves[k].name + "' has " +
                  std::to_string(curves[k].x.size()) + " x values and " +
                  std::to_string(curves[k].y.size()) + " y values.");
    out += (k ? "," : "") + curves[k].xLabel + "," + curves[k].name;
    rows = std::max(rows, curves[k].x.size());
  }
  out += "\n";
  for (size_t r = 0; r < rows; ++r) {
    for (size_t k = 0; k < curves.size(); ++k) {
      if (k) out += ",";
      if (r < curves[k].x.size())
        out += xml::formatNumber(curves[k].x[r]) + "," + xml::formatNumber(curves[k].y[r]);
      else
        out += ",";
    }
    out += "\n";
  }
  return out;
}

std::vector<PlotCurve> parsePlotCsv(const std::string& text, const std::string& path) {
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line)) throw Error(path + ":1: empty file; expected a plot CSV header.");
  if (!line.empty() && line.back() == '\r') line.pop_back();
  const std::vector<std::string> header = splitCells(line);
  if (header.size() % 2 != 0)
    throw Error(path + ":1: the header has " + std::to_string(header.size()) +
                " cells; a plot CSV has two (x label, curve name) per curve.");
  std::vector<PlotCurve> curves(header.size() / 2);
  for (size_t k = 0; k < curves.size(); ++k) {
    curves[k].xLabel = header[2 * k];
    curves[k].name = header[2 * k + 1];
  }
  int lineNumber = 1;
  while (std::getline(in, line)) {
    ++lineNumber;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const std::vector<std::string> cells = splitCells(line);
    if (cells.size() != header.size())
      throw Error(path + ":" + std::to_string(lineNumber) + ": " + std::to_string(cells.size()) +
                  " cells, the header has " + std::to_string(header.size()) + ".");
    for (size_t k = 0; k < curves.size(); ++k) {
      const std::string& xs = cells[2 * k];
      const std::string& ys = cells[2 * k + 1];
      if (xs.empty() && ys.empty()) continue;
      double v[2];
      const std::string* s[2] = {&xs, &ys};
      for (int i = 0; i < 2; ++i) {
        const char* b = s[i]->data();
        const char* e = b + s[i]->size();
        const auto [stop, ec] = std::from_chars(b, e, v[i]);
        if (ec != std::errc() || stop != e)
          throw Error(path + ":" + std::to_string(lineNumber) + ": '" + *s[i] +
                      "' is not a number (curve '" + curves[k].name + "').");
      }
      curves[k].x.push_back(v[0]);
      curves[k].y.push_back(v[1]);
    }
  }
  return curves;
}

void writePlotCsv(const std::string& path, const std::vector<PlotCurve>& curves) {
  writeFileAtomically(path, formatPlotCsv(curves));
}

}  // namespace kinesim
