#include "tools/id/force_selection.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "core/model/osim_reader.h"
#include "id_test_util.h"
#include "support/test_paths.h"

namespace kinesim {
namespace {

std::unique_ptr<Model> loadLeg39() {
  OsimReadOptions o;
  o.findMeshes = false;
  o.logWarnings = false;
  return loadModel(test::getSharedPath("reference/leg39_id/leg39.osim"), o);
}

TEST(ForceSelection, MusclesLeftInAreAClearError) {
  const auto leg = loadLeg39();
  const ForceSelection none = selectForces(*leg, {});
  EXPECT_EQ(none.included.size(), 9u);
  EXPECT_EQ(none.includedButNotSimulated.size(), 9u);
  std::string e;
  try {
    requireSimulatedForces(*leg, none, "setup.xml");
  } catch (const Error& x) {
    e = x.what();
  }
  EXPECT_NE(e.find("setup.xml: 9 force(s)"), std::string::npos) << e;
  EXPECT_NE(e.find("muscle forces are not simulated yet"), std::string::npos) << e;
  EXPECT_NE(e.find("<forces_to_exclude>Muscles</forces_to_exclude>"), std::string::npos) << e;
  EXPECT_NE(e.find("psoas_r"), std::string::npos) << e;
}

TEST(ForceSelection, KeywordsAnyCase) {
  const auto leg = loadLeg39();
  for (const char* k : {"Muscles", "muscles", "ALL", "actuators"}) {
    const ForceSelection s = selectForces(*leg, {k});
    EXPECT_TRUE(s.included.empty()) << k;
    EXPECT_NO_THROW(requireSimulatedForces(*leg, s, "x")) << k;
  }
}

TEST(ForceSelection, NamesAndGroups) {
  const auto p = test::loadPendulum();
  EXPECT_EQ(selectForces(*p, {}).included, std::vector<std::string>{"swing_motor"});
  EXPECT_TRUE(selectForces(*p, {"motors"}).included.empty());
  EXPECT_TRUE(selectForces(*p, {"swing_motor"}).included.empty());
  EXPECT_TRUE(selectForces(*p, {"Actuators"}).included.empty());
  // Muscles does not cover a coordinate actuator, and the message says All.
  const ForceSelection s = selectForces(*p, {"Muscles"});
  std::string e;
  try {
    requireSimulatedForces(*p, s, "x");
  } catch (const Error& x) {
    e = x.what();
  }
  EXPECT_NE(e.find("<forces_to_exclude>All</forces_to_exclude>"), std::string::npos) << e;
  test::LogCapture log;
  selectForces(*p, {"no_such_force"});
  EXPECT_TRUE(log.contains("no force or force group named 'no_such_force'")) << log.getText();
}

}  // namespace
}  // namespace kinesim
