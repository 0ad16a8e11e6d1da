// Simbody's mesh loaders behind guards: we check what makes them misbehave
// before calling them and turn their SimTK exceptions into kinesim::Error.
#pragma once

#include <string>

#include <SimTKcommon.h>

namespace kinesim {

// Each throws kinesim::Error "<path>: cannot read the mesh: <Simbody's reason>".
SimTK::PolygonalMesh loadVtpWithSimbody(const std::string& path);
// `text` is the file's content (already read): parsed from memory.
SimTK::PolygonalMesh loadObjWithSimbody(const std::string& path, const std::string& text);
SimTK::PolygonalMesh loadStlWithSimbody(const std::string& path, const std::string& text);

// Simbody nests its messages ("Error detected by Simbody method ...",
// "(Required condition ... was not met.)"); this keeps the innermost reason on
// one line and shortens long quoted file content.
std::string describeSimbodyError(const std::string& what);

}  // namespace kinesim
