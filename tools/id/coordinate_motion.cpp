#include "tools/id/coordinate_motion.h"

#include <cmath>

#include <SimTKcommon.h>

#include "core/error.h"
#include "core/functions/function_types.h"
#include "core/io/xml.h"
#include "core/log.h"
#include "core/signal/interpolating_spline.h"
#include "core/signal/resample.h"
#include "core/signal/table_filter.h"

namespace kinesim {

namespace {

// GCVSPL needs 2 * halfOrder points for a quintic (halfOrder 3).
constexpr int kSplineHalfOrder = 3;
constexpr int kMinSplineRows = 2 * kSplineHalfOrder;
// Padding by floor(n/2) per side turns 4 rows into 8, enough for the spline.
constexpr int kMinFilteredRows = 4;

std::string describeTime(const Table& t, int row) {
  return "row " + std::to_string(row + 1) + " (t = " + xml::formatNumber(t.getTime(row)) + ")";
}

// The coordinate a column names for degree conversion: its label, its last
// path element, or the element before a trailing /value or /speed.
int findCoordinateByPath(const ModelDescription& m, const std::string& label) {
  const int exact = m.findCoordinate(label);
  if (exact >= 0) return exact;
  std::string path = label;
  for (const char* suffix : {"/value", "/speed"}) {
    const std::string s(suffix);
    if (path.size() > s.size() && path.compare(path.size() - s.size(), s.size(), s) == 0) {
      path.resize(path.size() - s.size());
      break;
    }
  }
  const size_t slash = path.rfind('/');
  return m.findCoordinate(slash == std::string::npos ? path : path.substr(slash + 1));
}

void checkTimes(const Table& motion, const std::string& source) {
  for (int r = 1; r < motion.getNumRows(); ++r) {
    if (!(motion.getTime(r) > motion.getTime(r - 1)))
      throw Error(source + ": time must increase from row to row, but " + describeTime(motion, r) +
                  " follows " + describeTime(motion, r - 1) +
                  ". Sort the rows or remove repeated times.");
  }
  for (int r = 0; r < motion.getNumRows(); ++r)
    if (!std::isfinite(motion.getTime(r)))
      throw Error(source + ": the time of row " + std::to_string(r + 1) + " is not a number.");
}

void checkValues(const Table& motion, const std::vector<int>& columns, const std::string& source) {
  for (int c : columns)
    for (int r = 0; r < motion.getNumRows(); ++r)
      if (!std::isfinite(motion.getValue(r, c)))
        throw Error(source + ": column '" + motion.getLabels()[c] + "' has the value " +
                    xml::formatNumber(motion.getValue(r, c)) + " at " + describeTime(motion, r) +
                    "; inverse dynamics needs a number in every used column.");
}

}  // namespace

void CoordinateTrajectories::evaluate(double t, double* q, double* u, double* udot) const {
  for (size_t c = 0; c < functions.size(); ++c) {
    const Function& f = *functions[c];
    q[c] = f.calcValue(t);
    u[c] = f.calcDerivative1(t);
    udot[c] = f.calcDerivative2(t);
  }
}

CoordinateTrajectories prepareCoordinateTrajectories(const Model& model, const Table& motion,
                                                     double lowpassCutoff,
                                                     const std::array<double, 2>& timeRange,
                                                     const std::string& source) {
  const ModelDescription& m = model.getDescription();
  const bool filter = lowpassCutoff >= 0;
  const int rows = motion.getNumRows();
  const int needed = filter ? kMinFilteredRows : kMinSplineRows;
  if (rows < needed)
    throw Error(source + ": " + std::to_string(rows) +
                " row(s) of coordinates; inverse dynamics "
                "fits quintic splines and needs at least " +
                std::to_string(needed) + " rows" +
                (filter ? " (the filter's padding doubles them)." : " without filtering."));
  checkTimes(motion, source);

  // Which columns drive which coordinate (exact names only, as OpenSim's
  // spline lookup); the others are reported.
  std::vector<int> used;  // motion columns, in motion order
  std::vector<int> usedCoordinate;
  for (int col = 0; col < motion.getNumColumns(); ++col) {
    const std::string& label = motion.getLabels()[col];
    const int exact = m.findCoordinate(label);
    if (exact >= 0) {
      used.push_back(col);
      usedCoordinate.push_back(exact);
      continue;
    }
    const int byPath = findCoordinateByPath(m, label);
    if (byPath >= 0) {
      log::warn(source + ": column '" + label + "' names coordinate '" +
                m.coordinates[byPath].name +
                "' by a path; inverse dynamics (like OpenSim's) follows only columns labelled "
                "with the bare coordinate name, so this column is not used. Relabel it '" +
                m.coordinates[byPath].name + "' to use it.");
    } else {
      log::warn(source + ": column '" + label + "' is not a coordinate of model '" + m.name +
                "'; ignored.");
    }
  }
  checkValues(motion, used, source);

  CoordinateTrajectories out;
  out.filtered = filter;
  Table prepared;
  if (filter) {
    log::info("Low-pass filtering coordinates data with a cutoff frequency of " +
              xml::formatNumber(lowpassCutoff) + " Hz...");
    signal::TableFilterReport report;
    prepared = signal::padAndLowpass(motion, used, lowpassCutoff, &report);
    if (report.resampled)
      log::info(source + ": time steps are not uniform; resampled at the smallest step, " +
                xml::formatNumber(report.timeStep) + " s, before filtering.");
    if (report.stepLimited)
      log::warn(source + ": resampling step widened to " + xml::formatNumber(report.timeStep) +
                " s to stay within " + std::to_string(signal::kMaxResampleSize) + " samples.");
    if (report.cutoffClamped)
      log::warn(source + ": the cutoff " + xml::formatNumber(lowpassCutoff) +
                " Hz is not below half the sampling rate; using " +
                xml::formatNumber(report.cutoff) + " Hz (0.49 of the sampling rate).");
    out.resampled = report.resampled;
  } else {
    std::vector<std::string> labels;
    for (int col : used) labels.push_back(motion.getLabels()[col]);
    prepared = Table(labels);
    prepared.reserveRows(rows);
    std::vector<double> row(used.size());
    for (int r = 0; r < rows; ++r) {
      for (size_t k = 0; k < used.size(); ++k) row[k] = motion.getValue(r, used[k]);
      prepared.appendRow(motion.getTime(r), row);
    }
  }
  out.preparedRows = prepared.getNumRows();

  // Degrees to radians for Rotational coordinates, once, only if the table
  // says it is in degrees.
  if (motion.isInDegrees()) {
    const double toRadians = static_cast<double>(SimTK_DEGREE_TO_RADIAN);
    for (size_t k = 0; k < used.size(); ++k) {
      if (m.coordinates[usedCoordinate[k]].motionType != MotionType::Rotational) continue;
      for (int r = 0; r < prepared.getNumRows(); ++r)
        prepared.updValue(r, static_cast<int>(k)) *= toRadians;
    }
  }

  // Splines for coordinates with a column, defaults for the rest.
  out.functions.assign(m.coordinates.size(), nullptr);
  out.fromMotion.assign(m.coordinates.size(), false);
  const std::vector<double>& times = prepared.getTimes();
  // One quintic spline per column (a repeated label: the first column wins),
  // all fitted in one GCVSPL call since they share the times.
  std::vector<std::vector<double>> values;
  std::vector<const double*> columns;
  std::vector<int> fitted;  // coordinate of each fitted column
  for (size_t k = 0; k < used.size(); ++k) {
    const int c = usedCoordinate[k];
    if (out.fromMotion[c]) continue;
    out.fromMotion[c] = true;
    values.push_back(prepared.getColumn(static_cast<int>(k)));
    fitted.push_back(c);
  }
  for (const std::vector<double>& v : values) columns.push_back(v.data());
  try {
    const std::vector<FunctionPtr> splines = signal::fitInterpolatingSplines(
        kSplineHalfOrder, prepared.getNumRows(), times.data(), columns);
    for (size_t k = 0; k < fitted.size(); ++k) out.functions[fitted[k]] = splines[k];
  } catch (const Error& e) {
    throw Error(source + ": " + e.what());
  }
  for (size_t c = 0; c < m.coordinates.size(); ++c) {
    if (out.functions[c]) continue;
    out.functions[c] = makeConstant(m.coordinates[c].defaultValue);
    log::info(source + ": no column for coordinate '" + m.coordinates[c].name +
              "'; it stays at its default value, " +
              xml::formatNumber(m.coordinates[c].defaultValue) + ".");
  }

  // The rows solved (OpenSim's findIndex on the prepared table).
  const double first = times.front(), last = times.back();
  const double start = std::max(first, timeRange[0]);
  const double final = std::min(last, timeRange[1]);
  if (start > final)
    throw Error(source + ": the time range " + xml::formatNumber(timeRange[0]) + " to " +
                xml::formatNumber(timeRange[1]) +
                " s does not overlap the coordinates, which run "
                "from " +
                xml::formatNumber(first) + " to " + xml::formatNumber(last) + " s.");
  const int begin = prepared.findLastRowAtOrBefore(start);
  const int end = prepared.findLastRowAtOrBefore(final);
  out.times.assign(times.begin() + begin, times.begin() + end + 1);
  return out;
}

}  // namespace kinesim
