// The messages the inverse kinematics tool logs, in OpenSim's exact form
// (section 3.6 of the OpenSim reference), so logs read the same.
#pragma once

#include <string>
#include <vector>

namespace kinesim {

struct IKFrame;

// "Frame 7 (t = 0.083333333):\t total squared error = 0.0066..., marker
// error: RMS = 0.0271..., max = 0.0574... (R.Heel)". Numbers in shortest
// round-trip form (as std::format "{}"); the frame number is the marker-file
// row. markerNames are the markers in use ("none" if no marker was observed).
std::string formatIKFrameLine(const IKFrame& frame, const std::vector<std::string>& markerNames);

// OpenSim's Stopwatch text: above 1 s "N second(s)" (rounded), else whole
// milliseconds, microseconds or nanoseconds; from a minute on, the minutes
// (and hours) follow in parentheses.
std::string formatElapsedTime(long long nanoseconds);

// "InverseKinematicsTool completed 28 frames in 2 millisecond(s)."
std::string formatIKSummaryLine(int frames, long long nanoseconds);

}  // namespace kinesim
