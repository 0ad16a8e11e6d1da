// Which tool a setup file is for: the element inside <OpenSimDocument>.
#pragma once

#include <string>

namespace kinesim {

// "InverseKinematicsTool", "InverseDynamicsTool", "ForwardTool", ... Throws
// kinesim::Error if the file is missing or malformed.
std::string findToolElementName(const std::string& setupPath);

}  // namespace kinesim
