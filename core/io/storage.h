// .sto/.mot storage files (section 6.2 of the OpenSim reference): the legacy
// version-1 format (and version-less SIMM .mot) and the OpenSim 4 table format
// (version=3). Readers report errors with file, line and what is wrong.
#pragma once

#include <string>

#include "core/io/table.h"

namespace kinesim {

// Reads either format; throws kinesim::Error "<file>:<line>: ..." for input
// that is not a valid storage file (never crashes on garbage).
// - Header key=value lines (and SIMM "key value" lines: datarows, range, ...)
//   become metadata; the first other line is the name, later ones the
//   description (blank lines included, so a file is written back unchanged).
//   The SIMM block of a *_states_degrees.mot is metadata, not description.
// - Metadata "inDegrees" is "yes"/"no" (yes/y in the file mean yes; a
//   version-less .mot is always in degrees, as OpenSim reads it).
// - Legacy files must give nRows and nColumns, and must have exactly that
//   many rows and labels; every row must have one value per label. version=3
//   files are read to the end (nRows not checked) and must be DataType=double.
// - The labels must start with "time". Exception: a version-less SIMM file
//   with a `range` line and no time column gets times spread over the range.
// - A second label line right after the first (OpenSim 4.6 CMC's damaged
//   *_states.sto) is taken as the real one, with a warning; nRows/nColumns
//   are then ignored.
// - Numbers: nan, -nan, inf, Infinity, -0 are read as such.
Table readStorage(const std::string& path);
Table parseStorage(const std::string& text, const std::string& pathForMessages);

struct StorageWriteOptions {
  int precision = 8;        // digits after the point: "%{8+p}.{p}lf"
  bool simmHeader = false;  // the SIMM block of *_states_degrees.mot
};

// Writes the legacy version-1 format exactly as OpenSim's Storage does
// (byte-identical to OpenSim 4.6's outputs): name line, version=1, nRows,
// nColumns (time included), inDegrees, the optional SIMM block, description
// lines, endheader, tab-separated labels, then rows of "%{8+p}.{p}lf" numbers
// separated by tabs, '\n' line ends. Other metadata is not written (Storage
// does not either). Formatting does not depend on the C locale. Throws
// kinesim::Error for tables that could not be read back (labels with spaces,
// a description line "endheader", ...). writeStorage writes to a temporary
// file in the same folder, then renames it into place, so a failure never
// leaves a half-written file.
void writeStorage(const std::string& path, const Table& table,
                  const StorageWriteOptions& options = {});
std::string formatStorage(const Table& table, const StorageWriteOptions& options = {});

}  // namespace kinesim
