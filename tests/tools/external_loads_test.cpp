#include "tools/external_loads.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "core/io/storage.h"
#include "support/test_paths.h"
#include "tools/id/id_test_util.h"

namespace kinesim {
namespace {

TEST(ExternalLoads, ReadsOpenSimsLayout) {
  const ExternalLoadsDescription d = readExternalLoads(test::getIdDataPath("pendulum_loads.xml"));
  EXPECT_EQ(d.name, "pendulum_loads");
  EXPECT_EQ(d.getDataFilePath(), test::getIdDataPath("pendulum_grf.mot"));
  ASSERT_EQ(d.forces.size(), 2u);
  EXPECT_EQ(d.forces[0].name, "push");
  EXPECT_EQ(d.forces[0].appliedToBody, "arm");
  EXPECT_EQ(d.forces[0].forceIdentifier, "push_force_v");
  EXPECT_EQ(d.forces[0].pointIdentifier, "push_force_p");
  EXPECT_EQ(d.forces[0].torqueIdentifier, "push_torque_");
  EXPECT_EQ(d.forces[1].forceExpressedInBody, "arm");
  EXPECT_EQ(d.forces[1].torqueIdentifier, "");
}

TEST(ExternalLoads, DataAreFunctionsOfTime) {
  const auto model = test::loadPendulum();
  const ExternalLoads loads = loadExternalLoads(*model, test::getIdDataPath("pendulum_loads.xml"));
  ASSERT_EQ(loads.getNumForces(), 2);
  // 11 rows: cubic GCV splines, exact on the linear force; extrapolated
  // beyond the data.
  for (double t : {0.0, 0.25, 0.55, 1.0, 1.2}) {
    EXPECT_NEAR(loads.getForceAtTime(0, t)[1], 10 + 4 * t, 1e-9) << t;
    EXPECT_NEAR(loads.getTorqueAtTime(0, t)[2], 2, 1e-9) << t;
    EXPECT_NEAR(loads.getPointAtTime(1, t)[0], 1, 1e-9) << t;
  }
}

ExternalLoadsDescription describe(const std::string& force) {
  return parseExternalLoads(
      "<OpenSimDocument><ExternalLoads name=\"l\"><objects>\n" + force +
          "\n</objects><datafile>grf.mot</datafile></ExternalLoads></OpenSimDocument>",
      test::getIdDataPath("inline.xml"));
}

std::string bindError(const std::string& force) {
  const auto model = test::loadPendulum();
  const ExternalLoadsDescription d = describe(force);
  const Table data = readStorage(test::getIdDataPath("pendulum_grf.mot"));
  try {
    ExternalLoads loads(*model, d, data);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(ExternalLoads, IdentifiersMustMatchExactlyThreeColumns) {
  const std::string two = bindError(
      "<ExternalForce name=\"f\"><applied_to_body>arm</applied_to_body>"
      "<force_identifier>push_force_v</force_identifier>"
      "<point_identifier>push_force_p</point_identifier>"
      "<torque_identifier>push_torque_</torque_identifier></ExternalForce>");
  EXPECT_EQ(two, "");
  const std::string many = bindError(
      "<ExternalForce name=\"f\"><applied_to_body>arm</applied_to_body>"
      "<force_identifier>push_</force_identifier></ExternalForce>");
  EXPECT_NE(many.find("'push_' must start the labels of exactly 3 columns"), std::string::npos)
      << many;
  EXPECT_NE(many.find("matches 9"), std::string::npos) << many;
  const std::string none = bindError(
      "<ExternalForce name=\"f\"><applied_to_body>arm</applied_to_body>"
      "<force_identifier>ground_force_v</force_identifier></ExternalForce>");
  EXPECT_NE(none.find("matches 0."), std::string::npos) << none;
}

TEST(ExternalLoads, UnknownBodiesAreNamed) {
  const std::string e = bindError(
      "<ExternalForce name=\"f\"><applied_to_body>calcn_r</applied_to_body>"
      "<force_identifier>push_force_v</force_identifier></ExternalForce>");
  EXPECT_NE(e.find("applied_to_body 'calcn_r' is not a body"), std::string::npos) << e;
  EXPECT_NE(e.find("ground arm"), std::string::npos) << e;
}

TEST(ExternalLoads, MalformedEntriesAreRefused) {
  std::string e;
  try {
    describe("<ExternalForce name=\"f\"><applied_to_body>arm</applied_to_body></ExternalForce>");
  } catch (const Error& x) {
    e = x.what();
  }
  EXPECT_NE(e.find("names neither a force nor a torque"), std::string::npos) << e;
  e.clear();
  try {
    describe(
        "<ExternalForce name=\"f\"><applied_to_body>arm</applied_to_body>"
        "<point_identifier>p</point_identifier><torque_identifier>t</torque_identifier>"
        "</ExternalForce>");
  } catch (const Error& x) {
    e = x.what();
  }
  EXPECT_NE(e.find("gives a point but no force"), std::string::npos) << e;
  e.clear();
  try {
    parseExternalLoads("<OpenSimDocument><ExternalLoads/></OpenSimDocument>", "x.xml");
  } catch (const Error& x) {
    e = x.what();
  }
  EXPECT_NE(e.find("no <datafile>"), std::string::npos) << e;
}

TEST(ExternalLoads, SwitchedOffForcesAreLeftOut) {
  const auto model = test::loadPendulum();
  const ExternalLoadsDescription d = describe(
      "<ExternalForce name=\"f\"><appliesForce>false</appliesForce>"
      "<applied_to_body>arm</applied_to_body>"
      "<force_identifier>push_force_v</force_identifier></ExternalForce>");
  const ExternalLoads loads(*model, d, readStorage(test::getIdDataPath("pendulum_grf.mot")));
  EXPECT_EQ(loads.getNumForces(), 0);
}

}  // namespace
}  // namespace kinesim
