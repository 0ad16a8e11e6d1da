// The low-pass filter OpenSim applies to coordinates before inverse dynamics
// (Signal::LowpassIIR; section 4.3 of the OpenSim reference): a third-order
// Butterworth IIR filter from the bilinear transform with pre-warping, run
// forward and then backward so it has no phase lag (an effective sixth
// order with a gain of 1/2 at the cutoff).
#pragma once

namespace kinesim::signal {

struct ButterworthLowpass {
  // y_i = a0 x_i + a1 x_i-1 + a2 x_i-2 + a3 x_i-3 - b1 y_i-1 - b2 y_i-2 - b3 y_i-3
  double a[4] = {0, 0, 0, 0};
  double b[4] = {1, 0, 0, 0};  // b[0] is 1
  double cutoff = 0;           // Hz, after any clamping
  bool clamped = false;        // the requested cutoff was at or above Nyquist
};

// Coefficients for sample interval dt (s) and cutoff frequency (Hz). A cutoff
// at or above half the sampling rate is lowered to 0.49 / dt (clamped = true),
// as OpenSim does; the caller reports it. Throws kinesim::Error for dt <= 0 or
// a negative or non-finite cutoff.
ButterworthLowpass designButterworthLowpass(double dt, double cutoff);

// The smallest number of samples the filter accepts.
constexpr int kMinButterworthSamples = 4;

// Filters n samples forward and backward. Each pass starts from its first
// three inputs copied unchanged, as OpenSim's does. x and y may be the same
// array; work holds n doubles (distinct from both). Throws kinesim::Error if
// n < kMinButterworthSamples. No allocation.
void filterForwardBackward(const ButterworthLowpass& f, int n, const double* x, double* y,
                           double* work);

}  // namespace kinesim::signal
