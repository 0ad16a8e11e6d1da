// Helpers shared by the forward dynamics tests: the leg39 models of the
// OpenSim reference runs and their files.
#pragma once

#include <memory>
#include <string>

#include "core/model/model.h"
#include "core/model/osim_reader.h"
#include "support/test_paths.h"

namespace kinesim::test {

// ../shared/reference/<folder>/<file>.
inline std::string getReferencePath(const std::string& folder, const std::string& file) {
  return getSharedPath("reference/" + folder + "/" + file);
}

// tests/data/forward/<name>.
inline std::string getForwardDataPath(const std::string& name) {
  return getSourcePath("tests/data/forward/" + name);
}

inline std::unique_ptr<Model> loadQuietly(const std::string& path) {
  OsimReadOptions o;
  o.findMeshes = false;
  o.logWarnings = false;
  return loadModel(path, o);
}

// leg39 with the pelvis locked (the tutorial's 3-coordinate leg).
inline std::unique_ptr<Model> loadLockedLeg39() {
  return loadQuietly(getReferencePath("leg39_fd_locked_zero", "leg39_locked_pelvis.osim"));
}

// leg39 as shipped: pelvis translations free.
inline std::unique_ptr<Model> loadFreeLeg39() {
  return loadQuietly(getReferencePath("leg39_fd_free_pelvis", "leg39.osim"));
}

}  // namespace kinesim::test
