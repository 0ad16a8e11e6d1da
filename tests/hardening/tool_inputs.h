// Inputs for whole tool runs, written into a test's output folder: long
// marker files made from the leg39 swing, and setups naming them.
#pragma once

#include <string>

namespace kinesim::test {

// A .trc of `frames` frames at 60 Hz: the 28 frames of data/leg39/
// leg39_swing.trc played forward and back again (so the motion is
// continuous), with their text copied as it is. Returns the file's size.
size_t writeLongSwingTrc(const std::string& path, int frames);

// An InverseKinematicsTool setup at `setupPath` for leg39 and `markerFile`
// (absolute), with the tasks of data/leg39/leg39_swing_IK_Setup.xml, writing
// <name>_ik.sto and <name>_ik_marker_errors.sto next to the setup.
void writeLeg39IKSetup(const std::string& setupPath, const std::string& markerFile,
                       const std::string& name);

// An InverseDynamicsTool setup at `setupPath` for tests/data/id/pendulum.osim
// with its external loads and a 1 s swing of 101 rows (written next to the
// setup as pendulum_swing.sto), writing <name>_id.sto.
void writePendulumIDSetup(const std::string& setupPath, const std::string& name);

}  // namespace kinesim::test
