// A time series: a time column plus labeled double columns, with metadata
// (key=value pairs of the file header, e.g. inDegrees, DataRate, Units).
#pragma once

#include <map>
#include <string>
#include <vector>

namespace kinesim {

class Table {
 public:
  Table() = default;
  explicit Table(std::vector<std::string> labels) : labels_(std::move(labels)) {}

  // The table's name (first header line of a .sto/.mot file).
  const std::string& getName() const { return name_; }
  void setName(std::string name) { name_ = std::move(name); }

  int getNumRows() const { return static_cast<int>(times_.size()); }
  int getNumColumns() const { return static_cast<int>(labels_.size()); }  // without time
  const std::vector<std::string>& getLabels() const { return labels_; }
  // Only when the table has no rows (throws kinesim::Error otherwise).
  void setLabels(std::vector<std::string> labels);
  // -1 if absent.
  int findColumnIndex(const std::string& label) const;
  bool hasColumn(const std::string& label) const { return findColumnIndex(label) >= 0; }

  const std::vector<double>& getTimes() const { return times_; }
  double getTime(int row) const { return times_[row]; }
  double getValue(int row, int column) const { return data_[index(row, column)]; }
  double& updValue(int row, int column) { return data_[index(row, column)]; }
  const double* getRow(int row) const { return data_.data() + index(row, 0); }
  std::vector<double> getColumn(int column) const;
  // Throws kinesim::Error if the label is absent.
  std::vector<double> getColumn(const std::string& label) const;

  // values.size() must equal getNumColumns() (throws kinesim::Error if not).
  void appendRow(double time, const std::vector<double>& values);
  // Reads getNumColumns() values from `values`.
  void appendRow(double time, const double* values);
  void reserveRows(int n);
  void setTime(int row, double time) { times_[row] = time; }
  // values.size() must equal getNumRows() (throws kinesim::Error if not).
  void appendColumn(const std::string& label, const std::vector<double>& values);

  // Metadata (header key=value pairs). inDegrees is kept as metadata "inDegrees"
  // with value "yes" or "no".
  const std::map<std::string, std::string>& getMetadata() const { return metadata_; }
  void setMetadata(const std::string& key, const std::string& value) { metadata_[key] = value; }
  std::string getMetadata(const std::string& key, const std::string& fallback = "") const;
  bool isInDegrees() const { return getMetadata("inDegrees") == "yes"; }
  void setInDegrees(bool yes) { setMetadata("inDegrees", yes ? "yes" : "no"); }

  // Free-text description lines of a legacy header (between the keys and
  // endheader). Kept so files read and written back keep them.
  const std::vector<std::string>& getDescription() const { return description_; }
  void setDescription(std::vector<std::string> lines) { description_ = std::move(lines); }

  // Row nearest in time (ties to the later row), as OpenSim's
  // getNearestRowIndexForTime. Times must be sorted. Throws kinesim::Error if
  // the table has no rows.
  int findNearestRow(double time) const;
  // Index of the last row with time <= t (0 if t precedes the first row), as
  // OpenSim's Storage::findIndex. Times must be sorted. -1 if there are no rows.
  int findLastRowAtOrBefore(double time) const;

 private:
  size_t index(int row, int column) const {
    return static_cast<size_t>(row) * labels_.size() + static_cast<size_t>(column);
  }
  std::string name_;
  std::vector<std::string> labels_;
  std::vector<double> times_;
  std::vector<double> data_;  // row-major
  std::map<std::string, std::string> metadata_;
  std::vector<std::string> description_;
};

}  // namespace kinesim
