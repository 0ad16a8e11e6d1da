// .trc: parseTrc on the bytes; an accepted file must keep readTrc's promises
// (one time per frame, increasing and finite; each marker either present with
// finite metres or missing as NaN x3; unique names), and writing it back with
// writeTrc must give a file that reads back as the same markers.
#include <cmath>
#include <set>

#include "core/io/trc.h"
#include "fuzz/fuzz_support.h"

namespace kinesim::fuzz {

namespace {

constexpr const char* kTarget = "trc";

void checkMarkerData(const MarkerData& d) {
  const size_t frames = d.times.size();
  check(d.positions.size() == frames && d.frameNumbers.size() == frames, kTarget,
        "times, frame numbers and positions disagree in length");
  check(std::set<std::string>(d.markerNames.begin(), d.markerNames.end()).size() ==
            d.markerNames.size(),
        kTarget, "duplicate marker names were accepted");
  check(d.unitsToMetres > 0 && std::isfinite(d.unitsToMetres), kTarget, "bad unit factor");
  for (size_t f = 0; f < frames; ++f) {
    check(std::isfinite(d.times[f]), kTarget, "a non-finite time was accepted");
    check(f == 0 || d.times[f] > d.times[f - 1], kTarget, "times that do not increase");
    check(d.positions[f].size() == d.markerNames.size(), kTarget, "a frame of the wrong width");
    for (const Vec3d& p : d.positions[f]) {
      const int nans = std::isnan(p[0]) + std::isnan(p[1]) + std::isnan(p[2]);
      check(nans == 0 || nans == 3, kTarget, "a marker that is partly missing");
      check(nans == 3 || (std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2])),
            kTarget, "an infinite marker coordinate was accepted");
    }
  }
}

// Same markers and frames, positions equal to the 16 digits writeTrc keeps
// (absolutely close for subnormal values, which have fewer digits).
void checkSame(const MarkerData& a, const MarkerData& b) {
  check(a.markerNames == b.markerNames, kTarget, "round trip changed the marker names");
  check(a.times.size() == b.times.size(), kTarget, "round trip changed the number of frames");
  for (size_t f = 0; f < a.times.size(); ++f)
    for (size_t m = 0; m < a.markerNames.size(); ++m)
      for (int k = 0; k < 3; ++k) {
        const double x = a.positions[f][m][k], y = b.positions[f][m][k];
        const bool same =
            (std::isnan(x) && std::isnan(y)) ||
            std::fabs(x - y) <= 1e-13 * std::fmax(std::fabs(x), std::fabs(y)) + 1e-300;
        check(same, kTarget,
              "round trip changed frame " + std::to_string(f + 1) + " marker '" + a.markerNames[m] +
                  "'");
      }
}

}  // namespace

Outcome runTrc(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  MarkerData markers;
  const Outcome read =
      runReader(kTarget, {"input.trc"}, [&] { markers = parseTrc(text, "/fuzz/input.trc"); });
  if (read == Outcome::Rejected) return read;
  checkMarkerData(markers);

  // The writer may refuse what it cannot write faithfully (names with
  // spaces, ...), with a clear error; what it writes must read back.
  const std::string path = getScratchDir() + "/roundtrip.trc";
  const Outcome written =
      runReader(kTarget, {"roundtrip.trc"}, [&] { writeTrc(path, markers, markers.fileUnits); });
  if (written == Outcome::Rejected) return read;
  MarkerData back;
  try {
    back = readTrc(path);
  } catch (const std::exception& e) {
    reportFinding(kTarget, std::string("writeTrc wrote a file readTrc rejects: ") + e.what());
  }
  checkSame(markers, back);
  return read;
}

}  // namespace kinesim::fuzz
