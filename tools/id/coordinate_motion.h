// The coordinate trajectories inverse dynamics follows, prepared from a
// motion table as OpenSim prepares them (sections 4.2-4.4 of the OpenSim
// reference):
//  1. if a cutoff >= 0 is given: pad, resample if needed and low-pass filter
//     (core/signal/table_filter.h);
//  2. if the table is in degrees: columns of Rotational coordinates to
//     radians (matched by name, last path element, or the element before
//     /value or /speed);
//  3. a quintic GCV spline (error variance 0; core/signal/
//     interpolating_spline.h) through each column whose label
//     is exactly a coordinate name; its first and second derivatives are the
//     speeds and accelerations. Coordinates without such a column stay at
//     their default value (with a message);
//  4. the times solved: the prepared rows from the last row at or before
//     max(first time, start) to the last row at or before min(last, end).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "core/functions/function.h"
#include "core/io/table.h"
#include "core/model/model.h"

namespace kinesim {

struct CoordinateTrajectories {
  // One function of time per coordinate, model order.
  std::vector<FunctionPtr> functions;
  std::vector<bool> fromMotion;  // false: held at the default value
  std::vector<double> times;     // the times to solve
  bool filtered = false;
  bool resampled = false;
  int preparedRows = 0;  // rows the splines were fitted to (padded ones included)

  // Values, speeds and accelerations of all coordinates at time t (model
  // order; each array holds getNumCoordinates() values). Does not allocate.
  void evaluate(double t, double* q, double* u, double* udot) const;
};

// `source` names the motion in messages (usually its file). Throws
// kinesim::Error naming the problem for: a table without rows or with too
// few rows for the splines (6, or 4 when filtered since padding doubles
// them), times that are not strictly increasing, NaN or infinite values in a
// column that is used, a time range that misses the data, or a filter or fit
// that fails. Columns that name no coordinate get a warning.
CoordinateTrajectories prepareCoordinateTrajectories(const Model& model, const Table& motion,
                                                     double lowpassCutoff,
                                                     const std::array<double, 2>& timeRange,
                                                     const std::string& source);

}  // namespace kinesim
