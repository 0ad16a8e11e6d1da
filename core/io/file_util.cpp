#include "core/io/file_util.h"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "core/error.h"

namespace kinesim {

namespace fs = std::filesystem;

namespace {

constexpr size_t kBinarySniffBytes = 64 * 1024;
constexpr size_t kHeaderSniffBytes = 1024 * 1024;

std::string formatMiB(std::uintmax_t bytes) {
  return std::to_string((bytes + (1 << 20) - 1) >> 20) + " MiB";
}

// Opens a regular file and returns its size; devices and pipes are refused
// because their "content" may never end.
std::uintmax_t openRegularFile(const std::string& path, std::ifstream& in, std::uintmax_t maxBytes,
                               const std::string& kind) {
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (fs::is_directory(status)) throw Error(path + ": is a folder, not a file.");
  if (fs::exists(status) && !fs::is_regular_file(status))
    throw Error(path + ": is not a regular file (a device, pipe or socket); give the path of " +
                (kind.empty() ? std::string("a file") : kind) + ".");
  in.open(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot open the file (missing or not readable).");
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) throw Error(path + ": cannot read the size of the file (" + ec.message() + ").");
  if (size > maxBytes)
    throw Error(path + ": the file is " + formatMiB(size) + ", more than the " +
                formatMiB(maxBytes) + " " + (kind.empty() ? std::string("a file") : kind) +
                " can reasonably be; is it the right file?");
  return size;
}

// Reads straight into one string of the file's size: a stream buffer and its
// copy would need up to three times the file in memory.
std::string readAll(const std::string& path, std::ifstream& in, std::uintmax_t size) {
  std::string text(static_cast<size_t>(size), '\0');
  in.read(text.data(), static_cast<std::streamsize>(size));
  text.resize(static_cast<size_t>(in.gcount()));
  // A file still being written may have grown since its size was taken.
  char more[65536];
  while (in.read(more, sizeof(more)) || in.gcount() > 0)
    text.append(more, static_cast<size_t>(in.gcount()));
  if (in.bad()) throw Error(path + ": reading the file failed.");
  return text;
}

// The checks of `expect` on the first bytes of the file.
void checkStart(const std::string& path, std::ifstream& in, std::uintmax_t size,
                const FileExpectation& expect) {
  const size_t want = static_cast<size_t>(std::min<std::uintmax_t>(
      size, expect.withinFirstMiB.empty() ? kBinarySniffBytes : kHeaderSniffBytes));
  std::string head(want, '\0');
  in.read(head.data(), static_cast<std::streamsize>(want));
  head.resize(static_cast<size_t>(in.gcount()));
  in.clear();
  in.seekg(0);
  const std::string kind = expect.kind.empty() ? std::string("this kind of file") : expect.kind;
  if (!expect.binaryAllowed) {
    const size_t zero = head.find('\0', 0);
    if (zero != std::string::npos && zero < kBinarySniffBytes)
      throw Error(path + ": the file holds binary data (a zero byte at offset " +
                  std::to_string(zero) + "), not the text of " + kind +
                  "; is it the right file? (Text must be UTF-8 or ASCII.)");
  }
  if (!expect.startsWith.empty()) {
    size_t at = head.compare(0, 3, "\xEF\xBB\xBF") == 0 ? 3 : 0;
    at = head.find_first_not_of(" \t\r\n", at);
    if (at != std::string::npos && head.compare(at, expect.startsWith.size(), expect.startsWith)) {
      std::string found;
      for (size_t i = at; i < head.size() && found.size() < 20; ++i) {
        const unsigned char c = static_cast<unsigned char>(head[i]);
        if (c == '\n' || c == '\r') break;
        found += c == '\t' ? ' ' : (c >= 0x20 && c < 0x7f) ? static_cast<char>(c) : '?';
      }
      throw Error(path + ": the file must start with " + expect.startsWith + " (found '" + found +
                  "'); is it " + kind + "?");
    }
  }
  if (!expect.withinFirstMiB.empty() && size > kHeaderSniffBytes &&
      head.find(expect.withinFirstMiB) == std::string::npos)
    throw Error(path + ": the first MiB of this " + formatMiB(size) + " file holds no '" +
                expect.withinFirstMiB + "'; it is not " + kind + ", or its header is damaged.");
}

}  // namespace

std::string readTextFile(const std::string& path) {
  FileExpectation anything;
  anything.binaryAllowed = true;
  return readTextFile(path, anything);
}

std::string readTextFile(const std::string& path, const FileExpectation& expect) {
  std::ifstream in;
  const std::uintmax_t size = openRegularFile(path, in, expect.maxBytes, expect.kind);
  if (!expect.binaryAllowed || !expect.startsWith.empty() || !expect.withinFirstMiB.empty())
    checkStart(path, in, size, expect);
  return readAll(path, in, size);
}

void checkNoZeroByte(std::string_view text, const std::string& path, const std::string& kind) {
  const size_t zero = text.find('\0');
  if (zero == std::string_view::npos) return;
  const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + zero, '\n'));
  throwError(path, line,
             "holds binary data (a zero byte at offset " + std::to_string(zero) +
                 "), not the text of " + kind + "; the file is damaged or not the right file.");
}

void writeFileAtomically(const std::string& path, const std::string& content) {
  static std::atomic<unsigned> counter{0};
  const fs::path target(path);
  fs::path dir = target.parent_path();
  if (dir.empty()) dir = ".";
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    fs::create_directories(dir, ec);
    if (ec)
      throw Error(path + ": cannot create the folder " + dir.string() + " (" + ec.message() + ").");
  }
  const fs::path tmp = dir / ("." + target.filename().string() + ".tmp" +
                              std::to_string(::getpid()) + "_" + std::to_string(counter++));
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw Error(path + ": cannot write in the folder " + dir.string() + ".");
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.flush();
    if (!out) {
      out.close();
      fs::remove(tmp, ec);
      throw Error(path + ": writing failed (disk full?); the previous file is untouched.");
    }
  }
  fs::rename(tmp, target, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw Error(path + ": cannot replace the file (" + ec.message() + ").");
  }
}

std::string resolveRelativeTo(const std::string& baseFile, const std::string& relative) {
  if (relative.empty()) return relative;
  const fs::path rel(relative);
  if (rel.is_absolute()) return relative;
  const fs::path base = fs::path(baseFile).parent_path();
  if (base.empty()) return relative;
  return (base / rel).lexically_normal().string();
}

}  // namespace kinesim
