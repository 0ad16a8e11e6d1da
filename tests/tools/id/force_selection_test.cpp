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

// The pendulum with a Millard muscle added, a type Kinesim describes but
// does not simulate.
std::unique_ptr<Model> loadPendulumWithMillardMuscle() {
  std::string text = test::readFile(test::getIdDataPath("pendulum.osim"));
  const std::string muscle = R"(<Millard2012EquilibriumMuscle name="biceps">
  <GeometryPath><PathPointSet><objects>
    <PathPoint name="origin"><socket_parent_frame>/ground</socket_parent_frame><location>0 0.1 0</location></PathPoint>
    <PathPoint name="insertion"><socket_parent_frame>/bodyset/arm</socket_parent_frame><location>0.3 0 0</location></PathPoint>
  </objects></PathPointSet></GeometryPath>
</Millard2012EquilibriumMuscle>
)";
  text.insert(text.find("<CoordinateActuator"), muscle);
  OsimReadOptions o;
  o.findMeshes = false;
  o.logWarnings = false;
  return std::make_unique<Model>(parseOsim(text, test::getIdDataPath("pendulum_millard.osim"), o));
}

TEST(ForceSelection, NothingExcludedIncludesEveryMember) {
  const auto leg = loadLeg39();
  const ForceSelection none = selectForces(*leg, {});
  EXPECT_EQ(none.included.size(), 9u);
  // leg39's Thelen muscles are simulated: no error.
  EXPECT_TRUE(none.includedButNotSimulated.empty());
  EXPECT_NO_THROW(requireSimulatedForces(*leg, none, "setup.xml"));
}

TEST(ForceSelection, UnsimulatedMembersLeftInAreAClearError) {
  const auto p = loadPendulumWithMillardMuscle();
  const ForceSelection s = selectForces(*p, {"Actuators"});
  EXPECT_TRUE(s.included.empty());  // a muscle is an actuator
  const ForceSelection in = selectForces(*p, {"motors"});
  ASSERT_EQ(in.includedButNotSimulated, std::vector<std::string>{"biceps"});
  std::string e;
  try {
    requireSimulatedForces(*p, in, "setup.xml");
  } catch (const Error& x) {
    e = x.what();
  }
  EXPECT_NE(e.find("setup.xml: 1 force(s)"), std::string::npos) << e;
  EXPECT_NE(e.find("muscle forces are not simulated yet"), std::string::npos) << e;
  EXPECT_NE(e.find("biceps (Millard2012EquilibriumMuscle)"), std::string::npos) << e;
  EXPECT_NE(e.find("<forces_to_exclude>Muscles</forces_to_exclude>"), std::string::npos) << e;
  EXPECT_NO_THROW(requireSimulatedForces(*p, selectForces(*p, {"Muscles"}), "x"));
}

TEST(ForceSelection, KeywordsAnyCase) {
  const auto leg = loadLeg39();
  for (const char* k : {"Muscles", "muscles", "ALL", "actuators"})
    EXPECT_TRUE(selectForces(*leg, {k}).included.empty()) << k;
}

TEST(ForceSelection, NamesAndGroups) {
  const auto p = test::loadPendulum();
  EXPECT_EQ(selectForces(*p, {}).included, std::vector<std::string>{"swing_motor"});
  EXPECT_TRUE(selectForces(*p, {"motors"}).included.empty());
  EXPECT_TRUE(selectForces(*p, {"swing_motor"}).included.empty());
  EXPECT_TRUE(selectForces(*p, {"Actuators"}).included.empty());
  EXPECT_EQ(selectForces(*p, {"Muscles"}).included, std::vector<std::string>{"swing_motor"});
  test::LogCapture log;
  selectForces(*p, {"no_such_force"});
  EXPECT_TRUE(log.contains("no force or force group named 'no_such_force'")) << log.getText();
}

}  // namespace
}  // namespace kinesim
