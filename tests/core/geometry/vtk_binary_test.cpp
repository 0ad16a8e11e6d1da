#include "core/geometry/vtk_binary.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace kinesim {
namespace {

// zlib.compress(b"0123456789abcdef" * 4): 64 bytes in 27.
const std::string kSixteen = "0123456789abcdef";
const std::string kBlock(
    "\x78\x9c\x33\x30\x34\x32\x36\x31\x35\x33\xb7\xb0\x4c\x4c\x4a\x4e\x49\x4d\x33\x20\x91\x0f\x00"
    "\x22\x8a\x11\x89",
    27);

std::string word32(uint32_t v, bool big = false) {
  std::string s(4, '\0');
  for (int i = 0; i < 4; ++i) s[big ? 3 - i : i] = static_cast<char>(v >> (8 * i));
  return s;
}
std::string word64(uint64_t v) {
  std::string s(8, '\0');
  for (int i = 0; i < 8; ++i) s[i] = static_cast<char>(v >> (8 * i));
  return s;
}

std::string getError(const std::string& stored, const VtkBinaryLayout& layout) {
  try {
    decodeVtkBinaryArray(stored, layout);
  } catch (const Error& e) {
    return e.what();
  }
  ADD_FAILURE() << "decoded without error";
  return "";
}

TEST(VtkBinaryTest, ReadsWordsInEitherByteOrder) {
  const char bytes[] = {'\x01', '\x02', '\x03', '\x04'};
  EXPECT_EQ(readVtkWord(bytes, 4, false), 0x04030201u);
  EXPECT_EQ(readVtkWord(bytes, 4, true), 0x01020304u);
  EXPECT_EQ(readVtkWord(bytes, 2, false), 0x0201u);
}

TEST(VtkBinaryTest, DecodesUncompressedArraysWithEitherHeader) {
  size_t used = 0;
  EXPECT_EQ(decodeVtkBinaryArray(word32(5) + "hello" + "next array", {}, &used), "hello");
  EXPECT_EQ(used, 9u);
  VtkBinaryLayout wide;
  wide.headerWordSize = 8;
  EXPECT_EQ(decodeVtkBinaryArray(word64(3) + "abc", wide), "abc");
  VtkBinaryLayout big;
  big.bigEndian = true;
  EXPECT_EQ(decodeVtkBinaryArray(word32(2, true) + "xy", big), "xy");
}

TEST(VtkBinaryTest, DecodesZlibBlocks) {
  VtkBinaryLayout z;
  z.zlib = true;
  // One block: VTK writes the block size (32768) and the real last size.
  EXPECT_EQ(decodeVtkBinaryArray(word32(1) + word32(32768) + word32(64) + word32(27) + kBlock, z),
            std::string(kSixteen + kSixteen + kSixteen + kSixteen));
  // Two full blocks: the last block size is 0.
  size_t used = 0;
  const std::string two = word32(2) + word32(64) + word32(0) + word32(27) + word32(27);
  EXPECT_EQ(decodeVtkBinaryArray(two + kBlock + kBlock + "trailing", z, &used).size(), 128u);
  EXPECT_EQ(used, two.size() + 54);
  z.headerWordSize = 8;
  EXPECT_EQ(decodeVtkBinaryArray(word64(1) + word64(64) + word64(64) + word64(27) + kBlock, z)
                .substr(0, 16),
            kSixteen);
  z.headerWordSize = 4;
  EXPECT_EQ(decodeVtkBinaryArray(word32(0) + word32(32768) + word32(0), z), "");
}

TEST(VtkBinaryTest, ReportsTruncatedAndInconsistentHeaders) {
  EXPECT_NE(getError("ab", {}).find("header is missing"), std::string::npos);
  EXPECT_NE(getError(word32(10) + "short", {}).find("says 10 bytes follow but only 5"),
            std::string::npos);
  VtkBinaryLayout z;
  z.zlib = true;
  EXPECT_NE(getError(word32(1) + word32(64), z).find("cut short"), std::string::npos);
  EXPECT_NE(getError(word32(1000000) + word32(64) + word32(0) + "x", z).find("too short"),
            std::string::npos);
  EXPECT_NE(getError(word32(1) + word32(64) + word32(0) + word32(99) + kBlock, z)
                .find("runs past the end"),
            std::string::npos);
  EXPECT_NE(getError(word32(1) + word32(64) + word32(65) + word32(27) + kBlock, z)
                .find("larger than its block size"),
            std::string::npos);
  // A header claiming 4 GB from 27 bytes is rejected before allocating.
  EXPECT_NE(getError(word32(1) + word32(0xffffffffu) + word32(0) + word32(27) + kBlock, z)
                .find("header is corrupt"),
            std::string::npos);
}

TEST(VtkBinaryTest, ReportsCorruptZlibData) {
  VtkBinaryLayout z;
  z.zlib = true;
  std::string bad = kBlock;
  bad[5] = static_cast<char>(bad[5] ^ 0x55);
  const std::string m = getError(word32(1) + word32(64) + word32(64) + word32(27) + bad, z);
  EXPECT_NE(m.find("zlib block 1 of 1 cannot be inflated"), std::string::npos) << m;
  // The header says 60 bytes but the block inflates to 64.
  const std::string n = getError(word32(1) + word32(60) + word32(60) + word32(27) + kBlock, z);
  EXPECT_NE(n.find("cannot be inflated"), std::string::npos) << n;
  // Cut inside the block.
  const std::string t =
      getError(word32(1) + word32(64) + word32(64) + word32(20) + kBlock.substr(0, 20), z);
  EXPECT_NE(t.find("cannot be inflated"), std::string::npos) << t;
}

}  // namespace
}  // namespace kinesim
