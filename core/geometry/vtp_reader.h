// Reads VTK PolyData (.vtp) meshes. Plain ascii files (every .vtp that
// OpenSim ships) go to Simbody's PolygonalMesh::loadVtpFile after we have
// checked their structure ourselves (Simbody's XML parser crashes on some
// malformed input and its messages are hard to read). What Simbody lacks is
// decoded here: format="binary" (base64) and format="appended" (base64 or
// raw) DataArrays, zlib compression with UInt32 or UInt64 headers, either
// byte order, and triangle <Strips>.
#pragma once

#include <string>

#include <SimTKcommon.h>

namespace kinesim {

// `text` is the whole file; `path` is used for messages and, for plain ascii
// files, handed to Simbody. Reads the first <Piece> only, as OpenSim does.
// Throws kinesim::Error naming the file, the element and its line.
SimTK::PolygonalMesh readVtpMesh(const std::string& path, const std::string& text);

}  // namespace kinesim
