#include "core/geometry/vtk_binary.h"

#include <cstdint>
#include <limits>
#include <vector>

#include <zlib.h>

#include "core/error.h"

namespace kinesim {

namespace {

// zlib cannot expand data by more than about 1032:1, so a header claiming
// more is corrupt; checking this first keeps a damaged header from making us
// allocate gigabytes.
constexpr unsigned long long kMaxZlibRatio = 1032;

std::string describeZlibError(int rc) {
  switch (rc) {
    case Z_DATA_ERROR:
      return "the compressed data is corrupt";
    case Z_BUF_ERROR:
      return "the block is truncated or inflates to a size other than the header says";
    case Z_MEM_ERROR:
      return "out of memory";
    default:
      return "zlib error " + std::to_string(rc);
  }
}

std::string decodeCompressed(std::string_view stored, const VtkBinaryLayout& layout,
                             size_t* consumed) {
  const size_t ws = static_cast<size_t>(layout.headerWordSize);
  if (stored.size() < 3 * ws) {
    throw Error("the compression header is cut short (" + std::to_string(stored.size()) +
                " bytes; the file is truncated?).");
  }
  auto word = [&](size_t i) {
    return readVtkWord(stored.data() + i * ws, layout.headerWordSize, layout.bigEndian);
  };
  const unsigned long long numBlocks = word(0);
  const unsigned long long blockSize = word(1);
  const unsigned long long lastSize = word(2);
  if (numBlocks > (stored.size() - 3 * ws) / ws) {
    throw Error("the compression header lists " + std::to_string(numBlocks) +
                " blocks but the data is too short for that (file truncated or header "
                "corrupt).");
  }
  if (numBlocks > 0 && blockSize == 0)
    throw Error("the compression header gives a block size of 0.");
  if (lastSize > blockSize) {
    throw Error("the compression header's last block (" + std::to_string(lastSize) +
                " bytes) is larger than its block size (" + std::to_string(blockSize) + ").");
  }
  const size_t dataStart = (3 + numBlocks) * ws;
  std::vector<unsigned long long> compressedSizes(numBlocks);
  unsigned long long totalCompressed = 0;
  for (unsigned long long b = 0; b < numBlocks; ++b) {
    compressedSizes[b] = word(3 + b);
    if (compressedSizes[b] > stored.size() - dataStart - totalCompressed) {
      throw Error("compressed block " + std::to_string(b + 1) + " of " + std::to_string(numBlocks) +
                  " runs past the end of the data (file truncated?).");
    }
    totalCompressed += compressedSizes[b];
  }
  // Uncompressed size: all blocks full except the last when lastSize != 0.
  unsigned long long total = 0;
  if (numBlocks > 0) {
    const unsigned long long last = lastSize ? lastSize : blockSize;
    if (numBlocks - 1 > (std::numeric_limits<unsigned long long>::max() - last) / blockSize) {
      throw Error("the compression header's sizes overflow.");
    }
    total = (numBlocks - 1) * blockSize + last;
  }
  if (total > kMaxZlibRatio * totalCompressed + 64 * numBlocks) {
    throw Error("the compression header claims " + std::to_string(total) + " bytes from " +
                std::to_string(totalCompressed) + " compressed bytes; the header is corrupt.");
  }

  std::string out(total, '\0');
  size_t in = dataStart;
  size_t at = 0;
  for (unsigned long long b = 0; b < numBlocks; ++b) {
    const unsigned long long want = (b + 1 == numBlocks && lastSize) ? lastSize : blockSize;
    uLongf got = static_cast<uLongf>(want);
    const int rc = uncompress(reinterpret_cast<Bytef*>(&out[at]), &got,
                              reinterpret_cast<const Bytef*>(stored.data() + in),
                              static_cast<uLong>(compressedSizes[b]));
    if (rc != Z_OK || got != want) {
      throw Error(
          "zlib block " + std::to_string(b + 1) + " of " + std::to_string(numBlocks) +
          " cannot be inflated: " +
          (rc != Z_OK ? describeZlibError(rc)
                      : "it holds " + std::to_string(got) + " bytes, not " + std::to_string(want)) +
          ".");
    }
    in += compressedSizes[b];
    at += want;
  }
  if (consumed) *consumed = in;
  return out;
}

}  // namespace

unsigned long long readVtkWord(const char* bytes, int size, bool bigEndian) {
  unsigned long long v = 0;
  for (int i = 0; i < size; ++i) {
    const int from = bigEndian ? i : size - 1 - i;
    v = (v << 8) | static_cast<unsigned char>(bytes[from]);
  }
  return v;
}

std::string decodeVtkBinaryArray(std::string_view stored, const VtkBinaryLayout& layout,
                                 size_t* consumed) {
  if (layout.zlib) return decodeCompressed(stored, layout, consumed);
  const size_t ws = static_cast<size_t>(layout.headerWordSize);
  if (stored.size() < ws) {
    throw Error("the array's byte-count header is missing (" + std::to_string(stored.size()) +
                " bytes; the file is truncated?).");
  }
  const unsigned long long count =
      readVtkWord(stored.data(), layout.headerWordSize, layout.bigEndian);
  if (count > stored.size() - ws) {
    throw Error("the array header says " + std::to_string(count) + " bytes follow but only " +
                std::to_string(stored.size() - ws) + " do (file truncated or header corrupt).");
  }
  if (consumed) *consumed = ws + count;
  return std::string(stored.substr(ws, count));
}

}  // namespace kinesim
