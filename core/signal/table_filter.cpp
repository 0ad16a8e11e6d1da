#include "core/signal/table_filter.h"

#include <cmath>
#include <string>

#include "core/error.h"
#include "core/io/xml.h"
#include "core/signal/butterworth.h"
#include "core/signal/interpolating_spline.h"
#include "core/signal/padding.h"
#include "core/signal/resample.h"

namespace kinesim::signal {

namespace {

void checkInput(const Table& in, const std::vector<int>& columns) {
  const int n = in.getNumRows();
  if (n < 2)
    throw Error("low-pass filter: the table has " + std::to_string(n) +
                " row(s); padding and filtering need at least 2.");
  for (int r = 1; r < n; ++r) {
    if (!(in.getTime(r) > in.getTime(r - 1)))
      throw Error("low-pass filter: time is not strictly increasing at row " +
                  std::to_string(r + 1) + " (t = " + xml::formatNumber(in.getTime(r - 1)) +
                  " then " + xml::formatNumber(in.getTime(r)) + ").");
  }
  for (int c : columns) {
    if (c < 0 || c >= in.getNumColumns())
      throw Error("low-pass filter: column index " + std::to_string(c) + " is out of range.");
    for (int r = 0; r < n; ++r)
      if (!std::isfinite(in.getValue(r, c)))
        throw Error("low-pass filter: column '" + in.getLabels()[c] + "' has the value " +
                    xml::formatNumber(in.getValue(r, c)) + " at row " + std::to_string(r + 1) +
                    " (t = " + xml::formatNumber(in.getTime(r)) + ").");
  }
}

}  // namespace

Table padAndLowpass(const Table& in, const std::vector<int>& columns, double cutoff,
                    TableFilterReport* report) {
  checkInput(in, columns);
  TableFilterReport rep;
  const int n = in.getNumRows();
  const int pad = n / 2;
  rep.inputRows = n;
  rep.requestedCutoff = cutoff;

  // 1. Padding: times and every column alike.
  std::vector<double> times = padSignal(in.getTimes(), pad);
  std::vector<std::vector<double>> data;
  data.reserve(columns.size());
  for (int c : columns) data.push_back(padSignal(in.getColumn(c), pad));
  rep.paddedRows = static_cast<int>(times.size());

  // 2. Resampling onto the smallest step if the padded times are not uniform
  // (a file written with 8 decimals usually is not, by a few 1e-9 s).
  const int np = rep.paddedRows;
  double dt = calcMinTimeStep(times.data(), np);
  if (!isUniformlySampled(times.data(), np)) {
    const double used = limitResampleStep(times.front(), times.back(), dt);
    rep.stepLimited = used != dt;
    dt = used;
    std::vector<double> newTimes = makeUniformTimes(times.front(), times.back(), dt);
    // Quintic splines, all columns in one fit (they share the times).
    std::vector<const double*> columns;
    for (const std::vector<double>& column : data) columns.push_back(column.data());
    const std::vector<FunctionPtr> fits = fitInterpolatingSplines(3, np, times.data(), columns);
    for (size_t k = 0; k < data.size(); ++k) {
      std::vector<double> resampled(newTimes.size());
      for (size_t i = 0; i < newTimes.size(); ++i) resampled[i] = fits[k]->calcValue(newTimes[i]);
      data[k].swap(resampled);
    }
    times.swap(newTimes);
    rep.resampled = true;
  }
  rep.timeStep = dt;

  // 3. The zero-phase Butterworth filter, column by column.
  const ButterworthLowpass filter = designButterworthLowpass(dt, cutoff);
  rep.cutoff = filter.cutoff;
  rep.cutoffClamped = filter.clamped;
  const int rows = static_cast<int>(times.size());
  if (rows < kMinButterworthSamples)
    throw Error("low-pass filter: " + std::to_string(rows) +
                " rows after padding; the filter needs at least " +
                std::to_string(kMinButterworthSamples) + ".");
  std::vector<double> work(static_cast<size_t>(rows));
  for (std::vector<double>& column : data)
    filterForwardBackward(filter, rows, column.data(), column.data(), work.data());

  std::vector<std::string> labels;
  for (int c : columns) labels.push_back(in.getLabels()[c]);
  Table out(labels);
  out.setName(in.getName());
  for (const auto& [key, value] : in.getMetadata()) out.setMetadata(key, value);
  out.setDescription(in.getDescription());
  out.reserveRows(rows);
  std::vector<double> row(columns.size());
  for (int r = 0; r < rows; ++r) {
    for (size_t k = 0; k < data.size(); ++k) row[k] = data[k][r];
    out.appendRow(times[r], row);
  }
  if (report) *report = rep;
  return out;
}

}  // namespace kinesim::signal
