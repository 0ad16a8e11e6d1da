#include "core/io/file_util.h"

#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

#include "core/error.h"

namespace kinesim {

namespace fs = std::filesystem;

std::string readTextFile(const std::string& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw Error(path + ": is a folder, not a file.");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot open the file (missing or not readable).");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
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
