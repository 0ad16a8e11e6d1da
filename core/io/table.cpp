#include "core/io/table.h"

#include <algorithm>

#include "core/error.h"

namespace kinesim {

namespace {

std::string describeTable(const std::string& name) {
  return name.empty() ? std::string("table") : "table '" + name + "'";
}

}  // namespace

void Table::setLabels(std::vector<std::string> labels) {
  // The data are stored row-major with one value per label: changing the
  // labels of a table that has rows would silently reinterpret its values.
  if (!times_.empty())
    throw Error(describeTable(name_) + ": cannot replace the column labels of a table that has " +
                std::to_string(times_.size()) + " rows; set the labels before adding rows.");
  labels_ = std::move(labels);
}

int Table::findColumnIndex(const std::string& label) const {
  for (size_t i = 0; i < labels_.size(); ++i)
    if (labels_[i] == label) return static_cast<int>(i);
  return -1;
}

std::vector<double> Table::getColumn(int column) const {
  if (column < 0 || column >= getNumColumns())
    throw Error(describeTable(name_) + ": column index " + std::to_string(column) +
                " is out of range (the table has " + std::to_string(getNumColumns()) +
                " columns).");
  std::vector<double> out(times_.size());
  for (size_t r = 0; r < times_.size(); ++r) out[r] = data_[index(static_cast<int>(r), column)];
  return out;
}

std::vector<double> Table::getColumn(const std::string& label) const {
  const int c = findColumnIndex(label);
  if (c < 0)
    throw Error(describeTable(name_) + ": no column '" + label +
                "'; check the column labels of the file.");
  return getColumn(c);
}

void Table::appendRow(double time, const std::vector<double>& values) {
  if (values.size() != labels_.size())
    throw Error(describeTable(name_) + ": a row of " + std::to_string(values.size()) +
                " values was appended to a table of " + std::to_string(labels_.size()) +
                " columns.");
  appendRow(time, values.data());
}

void Table::appendRow(double time, const double* values) {
  times_.push_back(time);
  data_.insert(data_.end(), values, values + labels_.size());
}

void Table::reserveRows(int n) {
  if (n <= 0) return;
  times_.reserve(static_cast<size_t>(n));
  data_.reserve(static_cast<size_t>(n) * labels_.size());
}

void Table::appendColumn(const std::string& label, const std::vector<double>& values) {
  if (values.size() != times_.size())
    throw Error(describeTable(name_) + ": column '" + label + "' has " +
                std::to_string(values.size()) + " values but the table has " +
                std::to_string(times_.size()) + " rows.");
  // Row-major storage: rebuild with one more value per row. Columns are added
  // while results are assembled, never in a per-frame loop.
  const size_t oldWidth = labels_.size();
  std::vector<double> data;
  data.reserve(times_.size() * (oldWidth + 1));
  for (size_t r = 0; r < times_.size(); ++r) {
    const auto rowBegin = data_.begin() + static_cast<std::ptrdiff_t>(r * oldWidth);
    data.insert(data.end(), rowBegin, rowBegin + static_cast<std::ptrdiff_t>(oldWidth));
    data.push_back(values[r]);
  }
  data_ = std::move(data);
  labels_.push_back(label);
}

std::string Table::getMetadata(const std::string& key, const std::string& fallback) const {
  const auto it = metadata_.find(key);
  return it == metadata_.end() ? fallback : it->second;
}

int Table::findNearestRow(double time) const {
  if (times_.empty())
    throw Error(describeTable(name_) + ": cannot find the row nearest to time " +
                std::to_string(time) + " in a table with no rows.");
  // As OpenSim's getNearestRowIndexForTime: the first row at or after `time`,
  // unless the row before it is strictly nearer (so ties go to the later row).
  const auto it = std::lower_bound(times_.begin(), times_.end(), time);
  if (it == times_.end()) return getNumRows() - 1;
  if (it == times_.begin()) return 0;
  const auto before = std::prev(it);
  const auto chosen = (*it - time) <= (time - *before) ? it : before;
  return static_cast<int>(chosen - times_.begin());
}

int Table::findLastRowAtOrBefore(double time) const {
  if (times_.empty()) return -1;  // as Storage::findIndex on an empty storage
  // The first row strictly after `time`, minus one; a NaN time finds the last
  // row, as OpenSim's linear search does.
  const auto it = std::upper_bound(times_.begin(), times_.end(), time);
  const int i = static_cast<int>(it - times_.begin()) - 1;
  return i < 0 ? 0 : i;
}

}  // namespace kinesim
