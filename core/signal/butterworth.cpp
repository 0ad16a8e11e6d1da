#include "core/signal/butterworth.h"

#include <cmath>
#include <string>

#include <SimTKcommon.h>

#include "core/error.h"
#include "core/io/xml.h"

namespace kinesim::signal {

ButterworthLowpass designButterworthLowpass(double dt, double cutoff) {
  if (!(dt > 0) || !std::isfinite(dt))
    throw Error("Butterworth filter: the sample interval is " + xml::formatNumber(dt) +
                " s; it must be positive.");
  if (!(cutoff >= 0) || !std::isfinite(cutoff))
    throw Error("Butterworth filter: the cutoff frequency is " + xml::formatNumber(cutoff) +
                " Hz; it must be a finite number >= 0.");
  ButterworthLowpass f;
  const double sampleRate = 1 / dt;
  if (cutoff >= 0.5 * sampleRate) {
    cutoff = 0.49 * sampleRate;
    f.clamped = true;
  }
  f.cutoff = cutoff;
  // Pre-warped analog cutoff for the bilinear transform. The angular cutoff
  // is formed in long double (SimTK_PI is a long double literal) and rounded
  // once, the way OpenSim's arithmetic rounds it.
  const double wc = static_cast<double>(2 * SimTK_PI * cutoff);
  const double w = std::tan(wc * dt / 2.0);
  const double w2 = w * w, w3 = w * w * w;
  const double d = (w + 1) * (w * w + w + 1.0);
  f.a[0] = w3 / d;
  f.a[1] = 3 * w3 / d;
  f.a[2] = 3 * w3 / d;
  f.a[3] = w3 / d;
  f.b[1] = (3 * w3 + 2 * w2 - 2 * w - 3) / d;
  f.b[2] = (3 * w3 - 2 * w2 - 2 * w + 3) / d;
  f.b[3] = (w - 1) * (w2 - w + 1) / d;
  return f;
}

void filterForwardBackward(const ButterworthLowpass& f, int n, const double* x, double* y,
                           double* work) {
  if (n < kMinButterworthSamples)
    throw Error("Butterworth filter: " + std::to_string(n) + " sample(s); it needs at least " +
                std::to_string(kMinButterworthSamples) + ".");
  const double *a = f.a, *b = f.b;
  // Forward pass into work.
  for (int i = 0; i < 3; ++i) work[i] = x[i];
  for (int i = 3; i < n; ++i)
    work[i] = a[0] * x[i] + a[1] * x[i - 1] + a[2] * x[i - 2] + a[3] * x[i - 3] -
              b[1] * work[i - 1] - b[2] * work[i - 2] - b[3] * work[i - 3];
  // Backward pass: the same recursion on the time-reversed signal, written
  // straight into reversed positions instead of reversing twice.
  for (int i = n - 1; i >= n - 3; --i) y[i] = work[i];
  for (int i = n - 4; i >= 0; --i)
    y[i] = a[0] * work[i] + a[1] * work[i + 1] + a[2] * work[i + 2] + a[3] * work[i + 3] -
           b[1] * y[i + 1] - b[2] * y[i + 2] - b[3] * y[i + 3];
}

}  // namespace kinesim::signal
