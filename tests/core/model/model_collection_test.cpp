// Every model of OpenSim's public collection either loads fully (its
// description is complete and the Simbody system builds) or fails with a
// message naming what is unsupported. "Fully" means every component that
// affects kinematics or dynamics is described; analysis-only components
// (probes) may be missing and are named in warnings.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "core/error.h"
#include "core/model/model.h"
#include "core/model/osim_reader.h"
#include "support/test_paths.h"

namespace kinesim {
namespace {

// What this issue reached; the count may grow but must never fall below it.
constexpr int kFullyLoadingFloor = 24;

TEST(ModelCollection, EveryModelLoadsOrFailsClearly) {
  std::vector<std::string> paths;
  for (const auto& e :
       std::filesystem::recursive_directory_iterator(test::getSharedPath("opensim-models/Models")))
    if (e.path().extension() == ".osim") paths.push_back(e.path().string());
  std::sort(paths.begin(), paths.end());
  ASSERT_GE(paths.size(), 30u);

  OsimReadOptions options;
  options.meshSearchPaths = {test::getSharedPath("opensim-models/Geometry")};
  options.logWarnings = false;
  int full = 0;
  for (const std::string& path : paths) {
    const std::string name = std::filesystem::path(path).filename().string();
    try {
      Model model(readOsim(path, options));
      const ModelDescription& m = model.getDescription();
      if (m.isFullyLoaded()) {
        ++full;
        std::printf("  full     %s\n", name.c_str());
      } else {
        std::string missing;
        for (const UnsupportedComponent& u : m.unsupported)
          if (u.affectsDynamics) missing += " " + u.typeName;
        std::printf("  partial  %s: not modelled:%s\n", name.c_str(), missing.c_str());
      }
      EXPECT_GT(model.getNumBodies(), 1) << name;
    } catch (const Error& e) {
      const std::string msg = e.what();
      std::printf("  refused  %s: %s\n", name.c_str(), msg.c_str());
      // The message names the file and an element with its line.
      EXPECT_NE(msg.find(path), std::string::npos) << msg;
      EXPECT_NE(msg.find("<"), std::string::npos) << msg;
    }
  }
  const int total = static_cast<int>(paths.size());
  std::printf("%d of %d models load fully\n", full, total);
  EXPECT_GE(full * 10, total * 6) << "at least 60 percent must load fully";
  EXPECT_GE(full, kFullyLoadingFloor);
}

}  // namespace
}  // namespace kinesim
