// .sto/.mot storage files (section 6.2 of the OpenSim reference): the legacy
// version-1 format (and version-less SIMM .mot) and the OpenSim 4 table format
// (version=3). Readers report errors with file, line and what is wrong.
#pragma once

#include <string>

#include "core/io/table.h"

namespace kinesim {

// Reads either format. Metadata "inDegrees" is "yes"/"no" as the file says
// (a version-less .mot is always in degrees, as OpenSim reads it).
Table readStorage(const std::string& path);
Table parseStorage(const std::string& text, const std::string& pathForMessages);

struct StorageWriteOptions {
  int precision = 8;        // digits after the point: "%{8+p}.{p}lf"
  bool simmHeader = false;  // the SIMM block of *_states_degrees.mot
};

// Writes the legacy version-1 format exactly as OpenSim's Storage does:
// name line, version=1, nRows, nColumns, inDegrees, description, endheader,
// labels, then rows. Written to a temporary file in the same folder, then
// renamed into place, so a failure never leaves a half-written file.
void writeStorage(const std::string& path, const Table& table,
                  const StorageWriteOptions& options = {});
std::string formatStorage(const Table& table, const StorageWriteOptions& options = {});

}  // namespace kinesim
