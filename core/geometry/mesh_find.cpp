// findMeshFile and the geometry search paths (declared in mesh.h).
#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <optional>

#include "core/geometry/mesh.h"
#include "core/log.h"

namespace kinesim {

namespace {

namespace fs = std::filesystem;

std::mutex gSearchPathMutex;
std::vector<std::string> gAddedSearchPaths;  // in the order they were added

std::string toLower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

bool isFile(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec);
}

// Walks `relative` from `base`, taking each component as spelled if it
// exists, else the entry of the folder whose name matches ignoring case (the
// first in name order, if several do). Models written on Windows or macOS
// often spell names differently from the files.
std::optional<fs::path> findIgnoringCase(const fs::path& base, const fs::path& relative) {
  fs::path at = base;
  for (const fs::path& part : relative) {
    if (part.empty() || part == ".") continue;
    std::error_code ec;
    if (part == ".." || fs::exists(at / part, ec)) {
      at /= part;
      continue;
    }
    const std::string wanted = toLower(part.string());
    std::string match;
    for (fs::directory_iterator it(at, ec), end; !ec && it != end; it.increment(ec)) {
      const std::string name = it->path().filename().string();
      if (toLower(name) == wanted && (match.empty() || name < match)) match = name;
    }
    if (match.empty()) return std::nullopt;
    at /= match;
  }
  if (!isFile(at)) return std::nullopt;
  return at;
}

// One place of the search: the exact name first, then ignoring case.
std::optional<fs::path> findAt(const fs::path& base, const fs::path& relative) {
  if (isFile(base / relative)) return base / relative;
  return findIgnoringCase(base, relative);
}

std::string makeResult(const fs::path& p) {
  std::error_code ec;
  const fs::path absolute = fs::absolute(p, ec);
  return (ec ? p : absolute).lexically_normal().string();
}

}  // namespace

// The order is OpenSim's (ModelVisualizer::findGeometryFile): an absolute
// name is the only place looked at; otherwise the model's folder, its
// Geometry/ subfolder, each search path, and last $OPENSIM_HOME/Geometry.
std::string findMeshFile(const std::string& meshFile, const std::string& modelFile,
                         const std::vector<std::string>& searchPaths) {
  if (meshFile.empty()) return "";
  // Simbody's Pathname, which OpenSim uses, takes '\' as a separator too.
  std::string name = meshFile;
  std::replace(name.begin(), name.end(), '\\', '/');
  const fs::path mesh(name);
  if (mesh.is_absolute()) {
    const auto found = findAt(mesh.root_path(), mesh.relative_path());
    return found ? makeResult(*found) : "";
  }

  std::error_code ec;
  fs::path modelDir = modelFile.empty() ? fs::current_path(ec)
                                        : fs::absolute(fs::path(modelFile), ec).parent_path();
  std::vector<fs::path> places{modelDir, modelDir / "Geometry"};
  for (const std::string& dir : searchPaths) {
    if (!dir.empty()) places.emplace_back(dir);
  }
  for (const std::string& dir : getGeometrySearchPaths()) places.emplace_back(dir);
  if (const char* home = std::getenv("OPENSIM_HOME"); home && *home) {
    places.push_back(fs::path(home) / "Geometry");
  }

  for (const fs::path& place : places) {
    if (const auto found = findAt(place, mesh)) return makeResult(*found);
  }
  std::string tried;
  for (const fs::path& place : places) tried += "\n  " + (place / mesh).string();
  log::debug("Mesh file '" + meshFile + "' not found; tried (each also ignoring case):" + tried);
  return "";
}

void addGeometrySearchPath(const std::string& dir) {
  if (dir.empty()) return;
  std::lock_guard<std::mutex> lock(gSearchPathMutex);
  gAddedSearchPaths.push_back(dir);
}

void clearGeometrySearchPaths() {
  std::lock_guard<std::mutex> lock(gSearchPathMutex);
  gAddedSearchPaths.clear();
}

std::vector<std::string> getGeometrySearchPaths() {
  std::vector<std::string> out;
  if (const char* env = std::getenv("KINESIM_GEOMETRY_PATH")) {
    const std::string list = env;
    size_t start = 0;
    while (start <= list.size()) {
      const size_t colon = std::min(list.find(':', start), list.size());
      if (colon > start) out.push_back(list.substr(start, colon - start));
      start = colon + 1;
    }
  }
  // Latest added first, as OpenSim searches its added folders.
  std::lock_guard<std::mutex> lock(gSearchPathMutex);
  out.insert(out.end(), gAddedSearchPaths.rbegin(), gAddedSearchPaths.rend());
  return out;
}

}  // namespace kinesim
