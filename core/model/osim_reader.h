// Reading .osim model files (OpenSimDocument 40000 and later, and the 30000 /
// 20303 layouts of older models) into a ModelDescription.
#pragma once

#include <string>
#include <vector>

#include "core/model/model_description.h"

namespace kinesim {

struct OsimReadOptions {
  // Extra folders searched for meshes after the model's own folder and its
  // Geometry/ subfolder (see findMeshFile).
  std::vector<std::string> meshSearchPaths;
  bool findMeshes = true;
  // Log a warning for each component that is not modelled, and for each mesh
  // that is not found.
  bool logWarnings = true;
};

// Throws kinesim::Error naming the file, the element and its line when the
// file is missing or malformed, or when it needs something Kinesim cannot
// model for kinematics (an unknown joint or constraint type). Components that
// do not affect kinematics (unknown forces, probes, controllers) are listed in
// ModelDescription::unsupported and reported as warnings.
ModelDescription readOsim(const std::string& path, const OsimReadOptions& options = {});
ModelDescription parseOsim(const std::string& text, const std::string& pathForMessages,
                           const OsimReadOptions& options = {});

// Joins a socket path with the path of the component that owns the socket
// ("/jointset/hip_r" + "pelvis_offset"), resolving "." and ".."; absolute
// paths are returned as they are.
std::string resolveComponentPath(const std::string& ownerPath, const std::string& path);

}  // namespace kinesim
