// OpenSim's low-pass preparation of a table of samples, as its inverse
// dynamics tool runs it on coordinates (Storage::pad(n/2) then
// Storage::lowpassIIR; section 4.3 of the OpenSim reference):
//  1. pad every column and the time column by floor(n/2) reflected, negated
//     samples at each end (padding.h), so times run past both ends;
//  2. if the padded times are not uniform, resample every column at the
//     smallest time step with quintic GCV splines (resample.h);
//  3. filter each column forward and backward with the third-order
//     Butterworth low-pass (butterworth.h).
// The padded rows are kept: OpenSim fits its splines to them.
#pragma once

#include <vector>

#include "core/io/table.h"

namespace kinesim::signal {

struct TableFilterReport {
  int inputRows = 0;
  int paddedRows = 0;
  bool resampled = false;
  double timeStep = 0;         // the step the filter assumed (s)
  bool stepLimited = false;    // resampling step widened (kMaxResampleSize)
  double requestedCutoff = 0;  // Hz
  double cutoff = 0;           // Hz, after clamping below Nyquist
  bool cutoffClamped = false;
};

// Pads, resamples if needed and low-pass filters the given columns of `in`
// (indices into in's columns); the result holds only those columns, in that
// order, with their labels, and in's name and metadata. Throws
// kinesim::Error naming the problem for fewer than 2 rows, rows that are not
// strictly increasing in time, non-finite values, or a padded table too
// short for the filter.
Table padAndLowpass(const Table& in, const std::vector<int>& columns, double cutoff,
                    TableFilterReport* report = nullptr);

}  // namespace kinesim::signal
