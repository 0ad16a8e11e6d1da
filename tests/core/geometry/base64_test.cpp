#include "core/geometry/base64.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace kinesim {
namespace {

std::string getError(std::string_view text) {
  try {
    decodeBase64(text);
  } catch (const Error& e) {
    return e.what();
  }
  ADD_FAILURE() << "'" << text << "' decoded without error";
  return "";
}

TEST(Base64Test, DecodesEveryPaddingForm) {
  EXPECT_EQ(decodeBase64(""), "");
  EXPECT_EQ(decodeBase64("TWFu"), "Man");
  EXPECT_EQ(decodeBase64("TWE="), "Ma");
  EXPECT_EQ(decodeBase64("TQ=="), "M");
  EXPECT_EQ(decodeBase64("TWE"), "Ma");  // unpadded endings are accepted
  EXPECT_EQ(decodeBase64("TQ"), "M");
}

TEST(Base64Test, DecodesAllByteValues) {
  // "AAECAwQF...+/w==" is bytes 0..255 in order.
  std::string all;
  for (int i = 0; i < 256; ++i) all.push_back(static_cast<char>(i));
  const std::string encoded =
      "AAECAwQFBgcICQoLDA0ODxAREhMUFRYXGBkaGxwdHh8gISIjJCUmJygpKissLS4vMDEyMzQ1Njc4OTo7PD0+P0BBQk"
      "NERUZHSElKS0xNTk9QUVJTVFVWV1hZWltcXV5fYGFiY2RlZmdoaWprbG1ub3BxcnN0dXZ3eHl6e3x9fn+AgYKDhIWG"
      "h4iJiouMjY6PkJGSk5SVlpeYmZqbnJ2en6ChoqOkpaanqKmqq6ytrq+wsbKztLW2t7i5uru8vb6/wMHCw8TFxsfIyc"
      "rLzM3Oz9DR0tPU1dbX2Nna29zd3t/g4eLj5OXm5+jp6uvs7e7v8PHy8/T19vf4+fr7/P3+/w==";
  EXPECT_EQ(decodeBase64(encoded), all);
}

TEST(Base64Test, SkipsWhitespace) { EXPECT_EQ(decodeBase64("  TW\nFu\r\n\tTW E=  "), "ManMa"); }

// VTK encodes a compressed array's header and data as two padded runs.
TEST(Base64Test, ConcatenatesSeparatelyPaddedRuns) {
  EXPECT_EQ(decodeBase64("TQ==TWE=TWFu"), "MMaMan");
  EXPECT_EQ(decodeBase64("TWE=TQ=="), "MaM");
}

TEST(Base64Test, RejectsCharactersOutsideTheAlphabet) {
  const std::string m = getError("TWFu!WFu");
  EXPECT_NE(m.find("'!'"), std::string::npos) << m;
  EXPECT_NE(m.find("character 5"), std::string::npos) << m;
  EXPECT_NE(getError(std::string("TW\0u", 4)).find("byte 0x00"), std::string::npos);
  EXPECT_NE(getError("TW-u").find("not a base64 character"), std::string::npos);
}

TEST(Base64Test, RejectsMisplacedPaddingAndCutText) {
  EXPECT_NE(getError("T=").find("misplaced '='"), std::string::npos);
  EXPECT_NE(getError("=TWFu").find("misplaced '='"), std::string::npos);
  EXPECT_NE(getError("TQ=TWFu").find("incomplete padding"), std::string::npos);
  EXPECT_NE(getError("TWFuT").find("ends in the middle"), std::string::npos);
}

}  // namespace
}  // namespace kinesim
