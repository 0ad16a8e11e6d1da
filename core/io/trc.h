// .trc marker files (section 6.1 of the OpenSim reference): read with units
// converted to metres, and written back.
#pragma once

#include <array>
#include <map>
#include <string>
#include <vector>

namespace kinesim {

using Vec3d = std::array<double, 3>;

struct MarkerData {
  std::string sourcePath;
  std::vector<std::string> markerNames;  // file column order
  std::vector<double> times;             // seconds, from the Time column
  std::vector<int> frameNumbers;         // the Frame# column (informational)
  // positions[frame][marker], in metres; a missing marker is NaN in all three.
  std::vector<std::vector<Vec3d>> positions;
  // The 8 header keys as read (DataRate ... OrigNumFrames), and the header
  // line ("PathFileType 4 ...").
  std::map<std::string, std::string> metadata;
  std::string headerLine;
  std::string fileUnits = "m";  // as in the file ("mm", "m", "cm", ...)
  double unitsToMetres = 1.0;   // factor applied on read

  int getNumFrames() const { return static_cast<int>(times.size()); }
  int getNumMarkers() const { return static_cast<int>(markerNames.size()); }
  int findMarker(const std::string& name) const;  // -1 if absent
  double getDataRate() const;                     // from metadata, NaN if absent
};

// Returns the metres-per-unit factor for a Units text (mm, cm, m and their
// spellings), or throws kinesim::Error naming the file and the unit.
double getLengthUnitScale(const std::string& units, const std::string& pathForMessages);

// Throws kinesim::Error "<file>:<line>: what is wrong; what to do" for any
// input that is not a valid .trc (never crashes on garbage). Beyond OpenSim's
// reader it also checks NumFrames against the rows, that times increase, that
// marker names are unique, and it reads a last marker written as trailing
// empty fields as missing. A marker is missing (NaN x3) if any of its fields
// is empty or NaN; any other text that is not a number is an error. Blank
// lines are skipped anywhere after the header. Frame# is not checked (-1 in
// frameNumbers where it is not a whole number).
MarkerData readTrc(const std::string& path);
MarkerData parseTrc(const std::string& text, const std::string& pathForMessages);

// Writes OpenSim's layout in the given units (positions are converted from
// metres) with 16 significant digits, atomically (temp file + rename).
// NumFrames, NumMarkers and Units are computed; the other header values come
// from `metadata` or OpenSim's defaults (DataRate derived from the times if
// absent). A missing marker is written as three empty fields. The first line
// is `headerLine`, or "PathFileType 4 (X/Y/Z) <file name>" if it is empty.
void writeTrc(const std::string& path, const MarkerData& data, const std::string& units = "mm");

}  // namespace kinesim
