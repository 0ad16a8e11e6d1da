#include "core/signal/padding.h"

#include <algorithm>
#include <string>

#include "core/error.h"

namespace kinesim::signal {

void padSignal(const double* x, int n, int pad, double* out) {
  if (pad < 0)
    throw Error("padSignal: the pad size is " + std::to_string(pad) + "; it must be >= 0.");
  std::copy(x, x + n, out + pad);
  if (pad == 0) return;
  if (n < 2)
    throw Error("padSignal: cannot pad a signal of " + std::to_string(n) +
                " sample(s); reflection needs at least 2.");
  // [begin, end) is the part of out filled so far. Each round reflects as many
  // points as the filled part can supply (all but its end point), so a pad
  // longer than the signal grows in several rounds.
  int begin = pad, end = pad + n;
  while (begin > 0) {
    const int k = std::min(begin, end - begin - 1);
    const double first = out[begin], last = out[end - 1];
    for (int j = 1; j <= k; ++j) {
      out[begin - j] = 2.0 * first - out[begin + j];
      out[end - 1 + j] = 2.0 * last - out[end - 1 - j];
    }
    begin -= k;
    end += k;
  }
}

std::vector<double> padSignal(const std::vector<double>& x, int pad) {
  const int n = static_cast<int>(x.size());
  std::vector<double> out(static_cast<size_t>(getPaddedSize(n, pad)));
  padSignal(x.data(), n, pad, out.data());
  return out;
}

}  // namespace kinesim::signal
