#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "core/geometry/mesh.h"
#include "support/test_paths.h"

namespace kinesim {
namespace {

namespace fs = std::filesystem;

const char* const kLeg39Meshes[] = {"sacrum.vtp",  "pelvis.vtp",   "l_pelvis.vtp", "femur_r.vtp",
                                    "tibia_r.vtp", "fibula_R.vtp", "pat.vtp",      "talus.vtp",
                                    "foot.vtp",    "bofoot.vtp"};

std::string getLeg39() { return test::getSharedPath("opensim-models/Models/Leg39/leg39.osim"); }
std::string getGeometryDir() {
  return fs::path(test::getSharedPath("opensim-models/Geometry")).lexically_normal().string();
}

void touch(const fs::path& p) {
  fs::create_directories(p.parent_path());
  test::writeFile(p.string(), "x");
}

// Clears the process-wide search paths around each test.
class MeshFindTest : public ::testing::Test {
 protected:
  void SetUp() override { clearGeometrySearchPaths(); }
  void TearDown() override { clearGeometrySearchPaths(); }
};

TEST_F(MeshFindTest, FindsLeg39MeshesInTheSearchPath) {
  for (const char* name : kLeg39Meshes) {
    const std::string found = findMeshFile(name, getLeg39(), {getGeometryDir()});
    ASSERT_FALSE(found.empty()) << name;
    EXPECT_TRUE(fs::is_regular_file(found)) << found;
    EXPECT_EQ(fs::path(found).parent_path().string(), getGeometryDir()) << found;
  }
  // Without the search path nothing is found (the model folder has no meshes).
  EXPECT_EQ(findMeshFile("femur_r.vtp", getLeg39()), "");
}

TEST_F(MeshFindTest, FibulaIsFoundIgnoringCase) {
  ASSERT_FALSE(fs::exists(getGeometryDir() + "/fibula_R.vtp"));
  EXPECT_EQ(findMeshFile("fibula_R.vtp", getLeg39(), {getGeometryDir()}),
            getGeometryDir() + "/fibula_r.vtp");
  EXPECT_EQ(findMeshFile("FEMUR_R.VTP", getLeg39(), {getGeometryDir()}),
            getGeometryDir() + "/femur_r.vtp");
}

TEST_F(MeshFindTest, ConfiguredSearchPathsAreUsed) {
  EXPECT_EQ(findMeshFile("pat.vtp", getLeg39()), "");
  addGeometrySearchPath(getGeometryDir());
  EXPECT_EQ(findMeshFile("pat.vtp", getLeg39()), getGeometryDir() + "/pat.vtp");
}

TEST_F(MeshFindTest, SearchOrderIsOpenSims) {
  const fs::path root = test::makeOutputDir("mesh_find_order");
  const fs::path model = root / "model" / "arm.osim";
  touch(model);
  touch(root / "model" / "bone.vtp");
  touch(root / "model" / "Geometry" / "bone.vtp");
  touch(root / "model" / "Geometry" / "only_in_geometry.vtp");
  touch(root / "first" / "bone.vtp");
  touch(root / "first" / "in_both.vtp");
  touch(root / "second" / "in_both.vtp");
  touch(root / "second" / "only_second.vtp");
  touch(root / "added" / "in_both.vtp");
  const std::vector<std::string> paths = {(root / "first").string(), (root / "second").string()};

  // Next to the model wins over Geometry/ and the search paths.
  EXPECT_EQ(findMeshFile("bone.vtp", model.string(), paths), (root / "model/bone.vtp").string());
  EXPECT_EQ(findMeshFile("only_in_geometry.vtp", model.string(), paths),
            (root / "model/Geometry/only_in_geometry.vtp").string());
  // Search paths in order, then the configured ones.
  EXPECT_EQ(findMeshFile("in_both.vtp", model.string(), paths),
            (root / "first/in_both.vtp").string());
  EXPECT_EQ(findMeshFile("only_second.vtp", model.string(), paths),
            (root / "second/only_second.vtp").string());
  addGeometrySearchPath((root / "added").string());
  EXPECT_EQ(findMeshFile("in_both.vtp", model.string()), (root / "added/in_both.vtp").string());
  // A relative name with a folder, and an absolute name taken as is.
  EXPECT_EQ(findMeshFile("Geometry/bone.vtp", model.string()),
            (root / "model/Geometry/bone.vtp").string());
  EXPECT_EQ(findMeshFile((root / "second/only_second.vtp").string(), model.string()),
            (root / "second/only_second.vtp").string());
  EXPECT_EQ(findMeshFile((root / "nowhere/bone.vtp").string(), model.string(), paths), "");
  EXPECT_EQ(findMeshFile("missing.vtp", model.string(), paths), "");
  EXPECT_EQ(findMeshFile("", model.string(), paths), "");
}

// At each place an exact match wins over a case-insensitive one, and a
// case-insensitive match at an earlier place wins over an exact one later.
TEST_F(MeshFindTest, CaseFallbackIsPerPlace) {
  const fs::path root = test::makeOutputDir("mesh_find_case");
  const fs::path model = root / "model" / "arm.osim";
  touch(model);
  touch(root / "model" / "Geometry" / "hand.vtp");
  touch(root / "model" / "Geometry" / "Radius.vtp");
  touch(root / "search" / "HAND.vtp");
  touch(root / "search" / "radius.vtp");
  const std::vector<std::string> paths = {(root / "search").string()};
  EXPECT_EQ(findMeshFile("HAND.vtp", model.string(), paths),
            (root / "model/Geometry/hand.vtp").string());
  EXPECT_EQ(findMeshFile("Radius.vtp", model.string(), paths),
            (root / "model/Geometry/Radius.vtp").string());
  // Folders too, and '\' as written by Windows tools.
  EXPECT_EQ(findMeshFile("geometry/RADIUS.vtp", model.string()),
            (root / "model/Geometry/Radius.vtp").string());
  EXPECT_EQ(findMeshFile("Geometry\\hand.vtp", model.string()),
            (root / "model/Geometry/hand.vtp").string());
  // An absolute name gets the fallback too.
  EXPECT_EQ(findMeshFile((root / "SEARCH/Hand.vtp").string(), ""),
            (root / "search/HAND.vtp").string());
  // A folder of that name is not a mesh.
  fs::create_directories(root / "model" / "folder.vtp");
  EXPECT_EQ(findMeshFile("folder.vtp", model.string()), "");
}

TEST_F(MeshFindTest, EnvironmentPathsComeBeforeAddedOnesAndLatestAddedFirst) {
  ::setenv("KINESIM_GEOMETRY_PATH", "/env/one::/env/two", 1);
  addGeometrySearchPath("/added/first");
  addGeometrySearchPath("/added/second");
  EXPECT_EQ(getGeometrySearchPaths(),
            (std::vector<std::string>{"/env/one", "/env/two", "/added/second", "/added/first"}));
  ::unsetenv("KINESIM_GEOMETRY_PATH");
  clearGeometrySearchPaths();
  EXPECT_TRUE(getGeometrySearchPaths().empty());
}

TEST_F(MeshFindTest, OpenSimHomeGeometryIsTheLastPlace) {
  const fs::path root = test::makeOutputDir("mesh_find_home");
  touch(root / "home" / "Geometry" / "skull.vtp");
  touch(root / "model" / "m.osim");
  ::setenv("OPENSIM_HOME", (root / "home").c_str(), 1);
  EXPECT_EQ(findMeshFile("skull.vtp", (root / "model/m.osim").string()),
            (root / "home/Geometry/skull.vtp").string());
  ::unsetenv("OPENSIM_HOME");
  EXPECT_EQ(findMeshFile("skull.vtp", (root / "model/m.osim").string()), "");
}

}  // namespace
}  // namespace kinesim
