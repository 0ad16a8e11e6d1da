#include "tools/ik/ik_report.h"

#include <cmath>

#include "core/io/xml.h"
#include "tools/ik/ik_solver.h"

namespace kinesim {

std::string formatIKFrameLine(const IKFrame& f, const std::vector<std::string>& markerNames) {
  const std::string worst =
      f.worstMarker >= 0 && f.worstMarker < static_cast<int>(markerNames.size())
          ? markerNames[f.worstMarker]
          : std::string("none");
  return "Frame " + std::to_string(f.row) + " (t = " + xml::formatNumber(f.time) +
         "):\t total squared error = " + xml::formatNumber(f.totalSquaredError) +
         ", marker error: RMS = " + xml::formatNumber(f.rmsError) +
         ", max = " + xml::formatNumber(f.maxError) + " (" + worst + ")";
}

std::string formatElapsedTime(long long ns) {
  const double seconds = static_cast<double>(ns) * 1e-9;
  const long long rounded = std::llround(seconds);
  std::string s;
  if (seconds > 1)
    s = std::to_string(rounded) + " second(s)";
  else if (ns >= 1000000)
    s = std::to_string(ns / 1000000) + " millisecond(s)";
  else if (ns >= 1000)
    s = std::to_string(ns / 1000) + " microsecond(s)";
  else
    s = std::to_string(ns) + " nanosecond(s)";
  const long long minutes = rounded / 60, hours = minutes / 60;
  if (minutes > 0) {
    s += " (";
    if (hours > 0) s += std::to_string(hours) + " hour(s), ";
    s += std::to_string(minutes % 60) + " minute(s), " + std::to_string(rounded % 60) +
         " second(s))";
  }
  return s;
}

std::string formatIKSummaryLine(int frames, long long ns) {
  return "InverseKinematicsTool completed " + std::to_string(frames) + " frames in " +
         formatElapsedTime(ns) + ".";
}

}  // namespace kinesim
