// Comparing forward-dynamics trajectories: ours against OpenSim's at
// OpenSim's output times. Two variable-step runs do not share step times, so
// ours is interpolated at each of OpenSim's times: cubic Hermite for
// coordinate values (their speeds are the derivatives, so the interpolation
// error is O(h^4), far below the tolerances), linear for everything else.
#pragma once

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/io/table.h"

namespace kinesim::test {

// Interpolates `column` of `t` at time `time` (within its time range).
inline double interpolateColumn(const Table& t, int column, double time) {
  const std::vector<double>& times = t.getTimes();
  if (time <= times.front()) return t.getValue(0, column);
  if (time >= times.back()) return t.getValue(t.getNumRows() - 1, column);
  const int i =
      static_cast<int>(std::upper_bound(times.begin(), times.end(), time) - times.begin()) - 1;
  const double t0 = times[i], t1 = times[i + 1], h = t1 - t0;
  const double s = (time - t0) / h;
  const std::string& label = t.getLabels()[column];
  const bool isValue = label.size() > 6 && label.compare(label.size() - 6, 6, "/value") == 0;
  const double y0 = t.getValue(i, column), y1 = t.getValue(i + 1, column);
  if (!isValue) return y0 + s * (y1 - y0);
  const int speed = t.findColumnIndex(label.substr(0, label.size() - 6) + "/speed");
  const double d0 = t.getValue(i, speed) * h, d1 = t.getValue(i + 1, speed) * h;
  const double s2 = s * s, s3 = s2 * s;
  return (2 * s3 - 3 * s2 + 1) * y0 + (s3 - 2 * s2 + s) * d0 + (-2 * s3 + 3 * s2) * y1 +
         (s3 - s2) * d1;
}

struct ColumnDifference {
  std::string label;
  double worst = 0;  // largest |ours - reference| (in the column's units x scale)
  double atTime = 0;
  double oursAtEnd = 0, referenceAtEnd = 0;
};

// Largest difference of a column between `ours` (interpolated) and
// `reference` over the reference's rows, scaled (e.g. 180/pi for degrees).
inline ColumnDifference compareColumn(const Table& ours, const Table& reference,
                                      const std::string& label, double scale) {
  ColumnDifference d;
  d.label = label;
  const int co = ours.findColumnIndex(label), cr = reference.findColumnIndex(label);
  if (co < 0 || cr < 0) {
    d.worst = INFINITY;
    return d;
  }
  for (int r = 0; r < reference.getNumRows(); ++r) {
    const double t = reference.getTime(r);
    const double diff =
        std::fabs(interpolateColumn(ours, co, t) - reference.getValue(r, cr)) * scale;
    if (diff > d.worst) {
      d.worst = diff;
      d.atTime = t;
    }
  }
  d.oursAtEnd = ours.getValue(ours.getNumRows() - 1, co) * scale;
  d.referenceAtEnd = reference.getValue(reference.getNumRows() - 1, cr) * scale;
  return d;
}

// Largest difference over all columns of two runs of ours (e.g. two
// integrators), each scaled: rotational columns in degrees, others as they
// are; returns the worst column.
inline ColumnDifference compareRuns(const Table& a, const Table& b,
                                    const std::vector<std::string>& labels,
                                    const std::vector<double>& scales) {
  ColumnDifference worst;
  for (size_t i = 0; i < labels.size(); ++i) {
    const ColumnDifference d = compareColumn(a, b, labels[i], scales[i]);
    if (d.worst >= worst.worst) worst = d;
  }
  return worst;
}

}  // namespace kinesim::test
