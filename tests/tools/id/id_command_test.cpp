// kinesim-cmd's entry for ID setups: read, run, write, with OpenSim's layout
// of the output file and relative paths resolved against the setup.
#include "tools/id/id_command.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "core/error.h"
#include "core/io/storage.h"
#include "id_test_util.h"
#include "support/test_paths.h"

namespace kinesim {
namespace {

namespace fs = std::filesystem;

TEST(IdCommand, RunsASetupAndWritesTheForces) {
  const std::string dir = test::makeOutputDir("id_command");
  for (const char* f : {"pendulum.osim", "pendulum_loads.xml", "pendulum_grf.mot"})
    fs::copy_file(test::getIdDataPath(f), dir + "/" + f);
  writeStorage(dir + "/swing.mot",
               test::makeSwingMotion([](double t) { return 0.2 + 0.1 * t; }, 0, 0.05, 21, true));
  test::writeFile(dir + "/setup.xml", R"(<?xml version="1.0" encoding="UTF-8" ?>
<OpenSimDocument Version="40000">
  <InverseDynamicsTool name="pendulum_id">
    <results_directory>Results</results_directory>
    <model_file>pendulum.osim</model_file>
    <time_range>0.1 0.9</time_range>
    <forces_to_exclude>Actuators</forces_to_exclude>
    <external_loads_file>pendulum_loads.xml</external_loads_file>
    <coordinates_file>swing.mot</coordinates_file>
    <lowpass_cutoff_frequency_for_coordinates>6</lowpass_cutoff_frequency_for_coordinates>
    <output_gen_force_file>pendulum_id</output_gen_force_file>
    <joints_to_report_body_forces>shoulder</joints_to_report_body_forces>
    <output_body_forces_file>pendulum_bodies.sto</output_body_forces_file>
  </InverseDynamicsTool>
</OpenSimDocument>
)");
  test::LogCapture log;
  EXPECT_EQ(runInverseDynamicsFromSetup(dir + "/setup.xml"), 0);
  EXPECT_TRUE(log.contains("Running tool pendulum_id...")) << log.getText();
  EXPECT_TRUE(log.contains("Low-pass filtering coordinates data with a cutoff frequency of 6"))
      << log.getText();
  EXPECT_TRUE(log.contains("time frames in")) << log.getText();
  const std::string text = test::readFile(dir + "/Results/pendulum_id.sto");
  EXPECT_EQ(text.rfind("Inverse Dynamics Generalized Forces\nversion=1\nnRows=17\n"
                       "nColumns=2\ninDegrees=no\nendheader\ntime\tswing_moment\n",
                       0),
            0u)
      << text.substr(0, 200);
  const Table bodies = readStorage(dir + "/Results/pendulum_bodies.sto");
  EXPECT_EQ(bodies.getName(), "Inverse Dynamics Body Forces at Specified Joints");
  EXPECT_EQ(bodies.getNumColumns(), 6);
  EXPECT_EQ(bodies.getNumRows(), 17);
}

TEST(IdCommand, MissingInputsAreNamed) {
  const std::string dir = test::makeOutputDir("id_command_missing");
  test::writeFile(dir + "/setup.xml",
                  "<OpenSimDocument><InverseDynamicsTool name=\"x\"><model_file>nope.osim"
                  "</model_file><coordinates_file>ik.mot</coordinates_file>"
                  "</InverseDynamicsTool></OpenSimDocument>");
  std::string e;
  try {
    runInverseDynamicsFromSetup(dir + "/setup.xml");
  } catch (const Error& x) {
    e = x.what();
  }
  EXPECT_NE(e.find("nope.osim"), std::string::npos) << e;
  test::writeFile(dir + "/nocoords.xml",
                  "<OpenSimDocument><InverseDynamicsTool name=\"x\"><model_file>nope.osim"
                  "</model_file></InverseDynamicsTool></OpenSimDocument>");
  e.clear();
  try {
    runInverseDynamicsFromSetup(dir + "/nocoords.xml");
  } catch (const Error& x) {
    e = x.what();
  }
  EXPECT_NE(e.find("no <coordinates_file>"), std::string::npos) << e;
}

}  // namespace
}  // namespace kinesim
