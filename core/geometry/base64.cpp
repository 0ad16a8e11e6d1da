#include "core/geometry/base64.h"

#include <array>
#include <cstdint>

#include "core/error.h"

namespace kinesim {

namespace {

constexpr int kInvalid = -1;
constexpr int kSpace = -2;
constexpr int kPad = -3;

// One table look-up per character: the decoder runs over whole meshes.
constexpr std::array<int8_t, 256> makeTable() {
  std::array<int8_t, 256> t{};
  for (auto& v : t) v = kInvalid;
  const char* alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  for (int i = 0; i < 64; ++i) t[static_cast<unsigned char>(alphabet[i])] = static_cast<int8_t>(i);
  for (char c : {' ', '\t', '\n', '\r', '\f', '\v'}) t[static_cast<unsigned char>(c)] = kSpace;
  t['='] = kPad;
  return t;
}
constexpr std::array<int8_t, 256> kTable = makeTable();

std::string describeChar(unsigned char c) {
  if (c >= 0x21 && c < 0x7f) return std::string("'") + static_cast<char>(c) + "'";
  static const char* hex = "0123456789abcdef";
  return std::string("byte 0x") + hex[c >> 4] + hex[c & 15];
}

}  // namespace

std::string decodeBase64(std::string_view text) {
  std::string out;
  out.reserve(text.size() / 4 * 3 + 3);
  uint32_t quantum = 0;  // sextets gathered so far, most significant first
  int count = 0;         // sextets in `quantum` (0..3)
  int padding = 0;       // '=' still expected to close a padded quantum
  for (size_t i = 0; i < text.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    const int v = kTable[c];
    if (v == kSpace) continue;
    if (v == kInvalid) {
      throw Error("invalid base64 data: " + describeChar(c) + " at character " +
                  std::to_string(i + 1) + " is not a base64 character.");
    }
    if (v == kPad) {
      if (padding > 0) {
        --padding;
        continue;
      }
      // A padded quantum holds 2 sextets (one byte, "==") or 3 (two bytes, "=").
      if (count < 2) {
        throw Error("invalid base64 data: misplaced '=' at character " + std::to_string(i + 1) +
                    ".");
      }
      if (count == 2) {
        out.push_back(static_cast<char>(quantum >> 4));
        padding = 1;
      } else {
        out.push_back(static_cast<char>(quantum >> 10));
        out.push_back(static_cast<char>(quantum >> 2));
      }
      quantum = 0;
      count = 0;
      continue;
    }
    if (padding > 0) {
      throw Error("invalid base64 data: incomplete padding before character " +
                  std::to_string(i + 1) + ".");
    }
    quantum = (quantum << 6) | static_cast<uint32_t>(v);
    if (++count == 4) {
      out.push_back(static_cast<char>(quantum >> 16));
      out.push_back(static_cast<char>(quantum >> 8));
      out.push_back(static_cast<char>(quantum));
      quantum = 0;
      count = 0;
    }
  }
  // Unpadded endings are accepted (some writers drop the '='); a lone sextet
  // cannot hold a byte, so it means the text was cut.
  if (count == 1) throw Error("invalid base64 data: the text ends in the middle of a byte.");
  if (count == 2) out.push_back(static_cast<char>(quantum >> 4));
  if (count == 3) {
    out.push_back(static_cast<char>(quantum >> 10));
    out.push_back(static_cast<char>(quantum >> 2));
  }
  return out;
}

}  // namespace kinesim
