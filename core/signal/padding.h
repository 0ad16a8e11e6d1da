// Reflect-and-negate padding of a sampled signal, as OpenSim pads data
// before its low-pass filter (Storage::pad / Signal::Pad; section 4.3 of the
// OpenSim reference). Each side gets points mirrored through the end point:
//   before: s[-k]      = 2 x[0]   - x[k]
//   after:  s[n-1 + k] = 2 x[n-1] - x[n-1-k]
// so the padded signal keeps the end values and end slopes. A pad longer
// than the signal is built up in rounds, each reflecting the signal padded so
// far, as OpenSim does.
#pragma once

#include <vector>

namespace kinesim::signal {

// Number of samples after padding n samples with `pad` on each side.
inline int getPaddedSize(int n, int pad) { return n + 2 * pad; }

// Writes the padded signal into out (getPaddedSize(n, pad) values; out must
// not overlap x). Throws kinesim::Error if n < 2 while pad > 0, or pad < 0.
void padSignal(const double* x, int n, int pad, double* out);
std::vector<double> padSignal(const std::vector<double>& x, int pad);

}  // namespace kinesim::signal
