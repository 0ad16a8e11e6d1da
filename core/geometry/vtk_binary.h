// VTK's binary array layout, shared by format="binary" (base64 inside the
// DataArray) and format="appended" (in <AppendedData>). After any base64
// decoding an array is a header followed by its data:
//   uncompressed: [byte count] [data]
//   compressed:   [#blocks] [block size] [last block size or 0]
//                 [compressed size of each block...] [zlib blocks...]
// Header words are UInt32, or UInt64 with header_type="UInt64", in the file's
// byte order.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace kinesim {

struct VtkBinaryLayout {
  int headerWordSize = 4;  // 4 (UInt32, the default) or 8 (UInt64)
  bool bigEndian = false;  // byte_order="BigEndian"
  bool zlib = false;       // compressor="vtkZLibDataCompressor"
};

// Returns the array's uncompressed bytes (still in the file's byte order).
// `stored` may extend past the array (appended data holds every array one
// after another); `consumed`, if given, receives the bytes the array used.
// Throws kinesim::Error (without a file name; callers add it) if the header
// is cut short or inconsistent, or a zlib block is corrupt.
std::string decodeVtkBinaryArray(std::string_view stored, const VtkBinaryLayout& layout,
                                 size_t* consumed = nullptr);

// Reads one unsigned integer word of `size` bytes (1, 2, 4 or 8).
unsigned long long readVtkWord(const char* bytes, int size, bool bigEndian);

}  // namespace kinesim
