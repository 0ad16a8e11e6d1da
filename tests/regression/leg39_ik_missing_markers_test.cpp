// The swing data with gaps, and in metres:
// - R.Thigh.Front blanked (empty fields) in frames 10-12 and R.Shank.Rear
//   written as NaN in frames 15-16. The tool completes; untouched frames are
//   unchanged (each frame is solved to rounding level, so the warm start
//   leaves no trace); an affected frame is exactly the solve without that
//   marker; its error report counts the marker as in use with error 0 (RMS
//   over all 9 markers, as OpenSim does).
// - The same data written in metres instead of millimetres: the same poses.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "core/io/trc.h"
#include "support/test_paths.h"
#include "tools/ik/ik_results.h"
#include "tools/ik/ik_settings.h"
#include "tools/ik/ik_solver.h"
#include "tools/ik/ik_test_support.h"
#include "tools/ik/ik_tool.h"

namespace kinesim {
namespace {

// Replaces a marker's three fields with "NaN" in the given data rows.
std::string writeNaNText(const std::string& trc, int markerColumn, const std::vector<int>& rows) {
  std::istringstream in(trc);
  std::string out, line;
  for (int n = 0; std::getline(in, line); ++n) {
    std::vector<std::string> fields;
    std::stringstream ss(line);
    for (std::string f; std::getline(ss, f, '\t');) fields.push_back(f);
    // Data rows start with the frame number (row + 1).
    if (n >= 5 && !fields.empty() && !fields[0].empty()) {
      const int row = std::stoi(fields[0]) - 1;
      if (std::find(rows.begin(), rows.end(), row) != rows.end()) {
        for (int k = 0; k < 3; ++k) fields[2 + 3 * markerColumn + k] = "NaN";
        line.clear();
        for (size_t i = 0; i < fields.size(); ++i) line += (i ? "\t" : "") + fields[i];
      }
    }
    out += line + "\n";
  }
  return out;
}

struct Case {
  std::string dir;
  InverseKinematicsSettings settings;
  std::unique_ptr<Model> model;
  Case() {
    dir = test::copyReferenceCase("leg39_ik", "leg39_ik_missing_markers");
    settings = readInverseKinematicsSettings(dir + "/leg39_swing_IK_Setup.xml");
    model = loadIKModel(settings);
  }
  // Runs the setup with another marker file, through a saved setup file.
  InverseKinematicsResults runWith(const std::string& markerFile, const std::string& tag) const {
    InverseKinematicsSettings s = settings;
    s.markerFile = markerFile;
    s.outputMotionFile = "leg39_swing_" + tag + "_ik.mot";
    s.name = "leg39_" + tag;
    const std::string setup = dir + "/" + tag + "_Setup.xml";
    writeInverseKinematicsSettings(setup, s);
    const InverseKinematicsSettings again = readInverseKinematicsSettings(setup);
    InverseKinematicsResults r = run(again, *model);
    writeInverseKinematicsResults(again, r);
    return r;
  }
};

TEST(Leg39IKMissingMarkers, GapsAndNaNsUseTheRemainingMarkers) {
  const Case c;
  const ModelDescription& m = c.model->getDescription();
  MarkerData data = readTrc(c.dir + "/leg39_swing.trc");
  const int thighFront = data.findMarker("R.Thigh.Front");
  const int shankRear = data.findMarker("R.Shank.Rear");
  for (int row : {10, 11, 12})
    data.positions[row][thighFront] = {SimTK::NaN, SimTK::NaN, SimTK::NaN};
  writeTrc(c.dir + "/gaps_blank.trc", data);
  test::writeFile(c.dir + "/leg39_swing_gaps.trc",
                  writeNaNText(test::readFile(c.dir + "/gaps_blank.trc"), shankRear, {15, 16}));
  // The file really has empty fields and NaN text.
  const std::string text = test::readFile(c.dir + "/leg39_swing_gaps.trc");
  EXPECT_NE(text.find("\tNaN\tNaN\tNaN\t"), std::string::npos);
  EXPECT_NE(text.find("\t\t\t\t"), std::string::npos);

  const InverseKinematicsResults base = c.runWith("leg39_swing.trc", "base");
  test::LogCapture log;
  const InverseKinematicsResults gaps = c.runWith("leg39_swing_gaps.trc", "gaps");
  ASSERT_EQ(gaps.solution.frames.size(), 28u);
  EXPECT_FALSE(log.contains("[error]"));

  const std::vector<int> affected = {10, 11, 12, 15, 16};
  double untouched = 0;
  for (int f = 0; f < 28; ++f) {
    const bool hit = std::find(affected.begin(), affected.end(), f) != affected.end();
    double d = 0;
    for (size_t k = 0; k < m.coordinates.size(); ++k)
      d = std::max(d, std::fabs(test::toReportedUnits(m, k,
                                                      gaps.solution.frames[f].coordinates[k] -
                                                          base.solution.frames[f].coordinates[k])));
    if (hit)
      EXPECT_GT(d, 1e-4) << "frame " << f << " should move without its marker";
    else
      untouched = std::max(untouched, d);
  }
  EXPECT_LT(untouched, 1e-6);
  std::printf("untouched frames differ by at most %.3g (deg or mm)\n", untouched);

  // An affected frame is the solve without that marker.
  for (int f : affected) {
    const std::string missing = f < 13 ? "R.Thigh.Front" : "R.Shank.Rear";
    std::vector<IKTask> tasks = c.settings.tasks;
    for (IKTask& t : tasks)
      if (t.name == missing) t.apply = false;
    InverseKinematicsSolver without(*c.model, readTrc(c.dir + "/leg39_swing.trc"), Table(), tasks,
                                    c.settings.constraintWeight, "without");
    const IKFrame ref = without.solveFrame(f, base.solution.frames[f].coordinates);
    for (size_t k = 0; k < m.coordinates.size(); ++k)
      EXPECT_LT(std::fabs(test::toReportedUnits(
                    m, k, ref.coordinates[k] - gaps.solution.frames[f].coordinates[k])),
                1e-6)
          << m.coordinates[k].name << " frame " << f;
    // Reported errors: the missing marker counts, with error 0.
    const IKFrame& g = gaps.solution.frames[f];
    EXPECT_NEAR(g.totalSquaredError, ref.totalSquaredError, 1e-12);
    EXPECT_NEAR(g.rmsError, std::sqrt(g.totalSquaredError / 9), 1e-15);
  }
  // The written error file has all 28 rows.
  EXPECT_EQ(gaps.markerErrors.getNumRows(), 28);
}

TEST(Leg39IKMissingMarkers, MetresGiveTheSamePoses) {
  const Case c;
  const ModelDescription& m = c.model->getDescription();
  const MarkerData data = readTrc(c.dir + "/leg39_swing.trc");
  EXPECT_EQ(data.fileUnits, "mm");
  writeTrc(c.dir + "/leg39_swing_m.trc", data, "m");
  EXPECT_EQ(readTrc(c.dir + "/leg39_swing_m.trc").fileUnits, "m");
  const InverseKinematicsResults mm = c.runWith("leg39_swing.trc", "mm");
  const InverseKinematicsResults metres = c.runWith("leg39_swing_m.trc", "metres");
  double worst = 0;
  for (int f = 0; f < 28; ++f)
    for (size_t k = 0; k < m.coordinates.size(); ++k)
      worst = std::max(
          worst, std::fabs(test::toReportedUnits(m, k,
                                                 mm.solution.frames[f].coordinates[k] -
                                                     metres.solution.frames[f].coordinates[k])));
  EXPECT_LT(worst, 1e-8);
  std::printf("metres vs millimetres: largest difference %.3g (deg or mm)\n", worst);
}

}  // namespace
}  // namespace kinesim
