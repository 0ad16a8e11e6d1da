// Base64 decoding for VTK's binary .vtp data. VTK encodes a compressed
// array's header and its data as two separately padded base64 runs, so the
// decoder accepts padding in the middle and carries on: the result is the
// concatenation of the runs' bytes.
#pragma once

#include <string>
#include <string_view>

namespace kinesim {

// Decodes `text`, skipping ASCII whitespace. Throws kinesim::Error (without a
// file name; callers add it) on a character outside the base64 alphabet, on
// misplaced padding or on a dangling final character.
std::string decodeBase64(std::string_view text);

}  // namespace kinesim
