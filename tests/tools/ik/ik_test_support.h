// Helpers shared by the IK unit tests and the leg39 IK regression tests:
// writable copies of the reference cases (../shared is read-only and the
// tool writes next to its setup) and OpenSim's motion files as poses.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <SimTKcommon.h>

#include "core/io/table.h"
#include "core/model/model_description.h"
#include "support/test_paths.h"

namespace kinesim::test {

// Copies the input files of ../shared/reference/<caseDir> (not its
// opensim_results/) into a fresh output folder; returns that folder.
inline std::string copyReferenceCase(const std::string& caseDir, const std::string& outputName) {
  namespace fs = std::filesystem;
  const std::string out = makeOutputDir(outputName);
  for (const fs::directory_entry& e :
       fs::directory_iterator(getSharedPath("reference/" + caseDir))) {
    if (!e.is_regular_file()) continue;
    const fs::path target = fs::path(out) / e.path().filename();
    fs::copy_file(e.path(), target, fs::copy_options::overwrite_existing);
    fs::permissions(target, fs::perms::owner_read | fs::perms::owner_write);
  }
  return out;
}

// The rows of a coordinates table (OpenSim's IK output, rotational columns
// in degrees) as poses in model order, in rad and m.
inline std::vector<std::vector<double>> readPoses(const Table& motion, const ModelDescription& m) {
  std::vector<std::vector<double>> poses(motion.getNumRows(),
                                         std::vector<double>(m.coordinates.size()));
  for (size_t c = 0; c < m.coordinates.size(); ++c) {
    const int col = motion.findColumnIndex(m.coordinates[c].name);
    const bool rotational = m.coordinates[c].motionType == MotionType::Rotational;
    for (int row = 0; row < motion.getNumRows(); ++row) {
      const double v = col >= 0 ? motion.getValue(row, col) : SimTK::NaN;
      poses[row][c] = rotational && motion.isInDegrees() ? v * SimTK::Pi / 180 : v;
    }
  }
  return poses;
}

// A coordinate difference in the units people read: degrees or millimetres.
inline double toReportedUnits(const ModelDescription& m, int coordinate, double difference) {
  return m.coordinates[coordinate].motionType == MotionType::Rotational
             ? difference * 180 / SimTK::Pi
             : difference * 1000;
}

}  // namespace kinesim::test
