// A large synthetic .trc for the reader's size test and its benchmark
// (bench/io_bench): `frames` frames of `markers` markers at 1000 Hz in
// millimetres, marker m's coordinate k of frame f being
// -500 + (f % 997) * 0.731 + (3 m + k) * 1.37 (written with 7 decimals).
#pragma once

#include <charconv>
#include <string>

namespace kinesim::test {

inline double getSyntheticTrcValue(int frame, int coordinate) {
  return -500.0 + (frame % 997) * 0.731 + coordinate * 1.37;
}

inline std::string makeSyntheticTrcText(int frames, int markers) {
  std::string text =
      "PathFileType\t4\t(X/Y/Z)\tbig.trc\n"
      "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\tOrigDataRate\t"
      "OrigDataStartFrame\tOrigNumFrames\n"
      "1000\t1000\t" +
      std::to_string(frames) + "\t" + std::to_string(markers) + "\tmm\t1000\t1\t" +
      std::to_string(frames) + "\nFrame#\tTime";
  for (int m = 0; m < markers; ++m) text += "\tM" + std::to_string(m) + "\t\t";
  text += "\n\t";
  for (int m = 1; m <= markers; ++m)
    text += "\tX" + std::to_string(m) + "\tY" + std::to_string(m) + "\tZ" + std::to_string(m);
  text += "\n\n";
  text.reserve(text.size() + static_cast<size_t>(frames) * markers * 3 * 13);
  char buf[64];
  for (int f = 0; f < frames; ++f) {
    text += std::to_string(f + 1) + "\t" + std::to_string(f * 0.001);
    for (int c = 0; c < markers * 3; ++c) {
      buf[0] = '\t';
      const auto res = std::to_chars(buf + 1, buf + sizeof(buf), getSyntheticTrcValue(f, c),
                                     std::chars_format::fixed, 7);
      text.append(buf, res.ptr);
    }
    text += '\n';
  }
  return text;
}

}  // namespace kinesim::test
