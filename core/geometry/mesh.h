// Bone meshes: loading .vtp (ascii, binary and appended, zlib-compressed or
// not, as VTK writes them), .obj and .stl into SimTK::PolygonalMesh, and
// finding mesh files the way OpenSim does.
#pragma once

#include <string>
#include <vector>

#include <SimTKcommon.h>

namespace kinesim {

// Loads a mesh file by extension (.vtp, .obj, .stl; case-insensitive).
// Throws kinesim::Error naming the file and what is wrong (missing, empty,
// truncated, malformed, unsupported encoding). A returned mesh has at least
// one vertex, every face has at least 3 vertices, every index is in range and
// every coordinate is finite. It may have no faces: OpenSim's axes.vtp holds
// only lines, which a PolygonalMesh cannot represent (lines and vertex cells
// are skipped). Triangle strips of a .vtp become triangles.
SimTK::PolygonalMesh loadMesh(const std::string& path);

// Finds a mesh named in a model as OpenSim does: as given if absolute, next
// to the model file (the working folder if modelFile is ""), in the model's
// Geometry/ folder, in each of `searchPaths` (in order), in each of
// getGeometrySearchPaths(), then in $OPENSIM_HOME/Geometry if that is set.
// At each place an exact name match is preferred, then a case-insensitive
// one (leg39.osim names fibula_R.vtp; the file is fibula_r.vtp). A '\' in the
// name counts as a separator. Returns the absolute path, or "" if not found.
std::string findMeshFile(const std::string& meshFile, const std::string& modelFile,
                         const std::vector<std::string>& searchPaths = {});

// Search paths configured for the process (thread-safe), in the order they
// are searched: the KINESIM_GEOMETRY_PATH environment variable
// (':'-separated), then the paths added here, the latest added first (as
// OpenSim's ModelVisualizer::addDirToGeometrySearchPaths).
void addGeometrySearchPath(const std::string& dir);
void clearGeometrySearchPaths();  // forgets the added paths, not the variable
std::vector<std::string> getGeometrySearchPaths();

}  // namespace kinesim
