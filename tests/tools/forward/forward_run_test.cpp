// Whole forward runs: bad inputs refused before anything is written,
// cancelling and failures keeping partial results under their own names,
// progress in simulated time, reporting intervals, OpenSim's file layout.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "core/io/storage.h"
#include "core/model/osim_reader.h"
#include "forward_test_util.h"
#include "tools/forward/forward_dynamics.h"

namespace kinesim {
namespace {

namespace fs = std::filesystem;

const std::string kFolder = "leg39_fd_locked_psoas";
const std::string kSetup = "leg39_FD_locked_psoas_Setup.xml";
const std::string kSentinel = "earlier results\n";

// A writable copy of the psoas reference case in a fresh folder, with files
// standing for earlier results at the three output paths.
ForwardSettings prepareRun(const std::string& name) {
  const std::string dir = test::makeOutputDir("forward_run_" + name);
  for (const char* f : {"leg39_FD_locked_psoas_Setup.xml", "leg39_locked_pelvis.osim",
                        "leg39_controls_psoas.xml", "leg39_initial_states.sto"})
    fs::copy_file(test::getReferencePath(kFolder, f), dir + "/" + f);
  ForwardSettings s = readForwardSettings(dir + "/" + kSetup);
  for (const std::string& p :
       {s.getStatesOutputPath(), s.getControlsOutputPath(), s.getStatesDegreesOutputPath()})
    test::writeFile(p, kSentinel);
  return s;
}

void replaceInFile(const std::string& path, const std::string& from, const std::string& to) {
  std::string text = test::readFile(path);
  const size_t at = text.find(from);
  ASSERT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
  test::writeFile(path, text);
}

void expectEarlierResultsUntouched(const ForwardSettings& s) {
  for (const std::string& p :
       {s.getStatesOutputPath(), s.getControlsOutputPath(), s.getStatesDegreesOutputPath()})
    EXPECT_EQ(test::readFile(p), kSentinel) << p;
}

int countPartialFiles(const ForwardSettings& s) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(s.getResultsDirectory()))
    n += e.path().filename().string().find(".partial") != std::string::npos;
  return n;
}

std::string runExpectingError(const ForwardSettings& s) {
  try {
    run(s);
  } catch (const Cancelled&) {
    ADD_FAILURE() << "cancelled instead of refusing";
  } catch (const Error& e) {
    return e.what();
  }
  ADD_FAILURE() << "the run did not fail";
  return "";
}

TEST(ForwardRun, AControlForAnUnknownMuscleIsRefusedAndNothingIsWritten) {
  const ForwardSettings s = prepareRun("unknown_muscle");
  replaceInFile(s.resolvePath("leg39_controls_psoas.xml"), "\"psoas_r.excitation\"",
                "\"psoas_l.excitation\"");
  const std::string what = runExpectingError(s);
  EXPECT_NE(what.find("psoas_l.excitation"), std::string::npos) << what;
  expectEarlierResultsUntouched(s);
  EXPECT_EQ(countPartialFiles(s), 0);
}

TEST(ForwardRun, ANaNExcitationIsRefusedAndNothingIsWritten) {
  const ForwardSettings s = prepareRun("nan_excitation");
  replaceInFile(s.resolvePath("leg39_controls_psoas.xml"), "<value>1.0</value>",
                "<value>NaN</value>");
  const std::string what = runExpectingError(s);
  EXPECT_NE(what.find("psoas_r.excitation"), std::string::npos) << what;
  EXPECT_NE(what.find("finite"), std::string::npos) << what;
  expectEarlierResultsUntouched(s);
}

TEST(ForwardRun, ANegativeTimeRangeIsRefusedAndNothingIsWritten) {
  ForwardSettings s = prepareRun("negative_range");
  s.finalTime = s.initialTime - 0.1;
  const std::string what = runExpectingError(s);
  EXPECT_NE(what.find("before initial_time"), std::string::npos) << what;
  expectEarlierResultsUntouched(s);
}

TEST(ForwardRun, ANaNInitialStateIsRefusedAndNothingIsWritten) {
  const ForwardSettings s = prepareRun("nan_state");
  replaceInFile(s.resolvePath("leg39_initial_states.sto"), "2.4581866297033073", "nan");
  const std::string what = runExpectingError(s);
  EXPECT_NE(what.find("/jointset/hip_r/hip_angle_r/speed"), std::string::npos) << what;
  expectEarlierResultsUntouched(s);
}

TEST(ForwardRun, InitialStatesWithMissingAndExtraColumnsRunWithMessages) {
  ForwardSettings s = prepareRun("missing_extra_columns");
  const std::string path = s.resolvePath("leg39_initial_states.sto");
  // Rename the hip speed column (so it is both missing and extra).
  replaceInFile(path, "/jointset/hip_r/hip_angle_r/speed", "/jointset/hip_r/hip_angle_r/sped");
  s.finalTime = s.initialTime + 0.01;
  test::LogCapture log;
  const ForwardResults r = run(s);
  EXPECT_TRUE(log.contains("/jointset/hip_r/hip_angle_r/sped")) << log.getText();
  EXPECT_TRUE(log.contains("no column for 19 of 46")) << log.getText();
  // The hip starts at rest (the default speed), projected onto the constraints.
  EXPECT_DOUBLE_EQ(
      r.states.getValue(0, r.states.findColumnIndex("/jointset/hip_r/hip_angle_r/speed")), 0.0);
}

TEST(ForwardRun, ProgressReportsSimulatedTime) {
  ForwardSettings s = prepareRun("progress");
  s.finalTime = 0.05;
  std::vector<double> fractions;
  std::string lastStatus;
  const ForwardResults r = run(s, [&](double f, const std::string& status) {
    fractions.push_back(f);
    lastStatus = status;
    return true;
  });
  ASSERT_FALSE(fractions.empty());
  EXPECT_TRUE(std::is_sorted(fractions.begin(), fractions.end()));
  EXPECT_DOUBLE_EQ(fractions.back(), 1.0);
  EXPECT_EQ(lastStatus, "t = 0.0500 s");
  EXPECT_EQ(static_cast<int>(fractions.size()), r.states.getNumRows() - 1);
  EXPECT_TRUE(r.complete);
}

TEST(ForwardRun, CancellingKeepsWhatWasComputedInAPartialFile) {
  const ForwardSettings s = prepareRun("cancel");
  auto cancelAfter = [](double t) {
    return [t](double, const std::string& status) {
      return std::stod(status.substr(4)) < t;  // "t = 0.1234 s"
    };
  };
  std::string message;
  try {
    run(s, cancelAfter(0.1));
    FAIL() << "not cancelled";
  } catch (const Cancelled& e) {
    message = e.what();
  }
  const std::string dir = s.getResultsDirectory();
  const std::string partial = (fs::path(dir) / (s.name + "_states.partial.sto")).string();
  EXPECT_NE(message.find("cancelled at t = 0.1"), std::string::npos) << message;
  EXPECT_NE(message.find(partial), std::string::npos) << message;
  const Table kept = readStorage(partial);
  EXPECT_GE(kept.getTimes().back(), 0.1);
  EXPECT_LT(kept.getTimes().back(), 0.102);  // within one step
  EXPECT_EQ(kept.getTimes().front(), s.initialTime);
  EXPECT_TRUE(fs::exists(fs::path(dir) / (s.name + "_controls.partial.sto")));
  expectEarlierResultsUntouched(s);
  // A second cancelled run does not overwrite the first one's partial file.
  EXPECT_THROW(run(s, cancelAfter(0.05)), Cancelled);
  EXPECT_EQ(readStorage(partial).getNumRows(), kept.getNumRows());
  EXPECT_LT(
      readStorage((fs::path(dir) / (s.name + "_states.partial.1.sto")).string()).getTimes().back(),
      0.06);
}

// A leg whose foot has no mass: nothing resists the ankle muscles, so the
// ankle's acceleration is not finite and the integration must stop.
TEST(ForwardRun, AnIntegratorFailureNamesTheTimeAndTheState) {
  for (ForwardIntegratorMethod method :
       {ForwardIntegratorMethod::RungeKuttaMerson, ForwardIntegratorMethod::Cvode}) {
    ForwardSettings s = prepareRun(std::string("failure_") + getForwardIntegratorName(method));
    s.integrator = method;
    OsimReadOptions o;
    o.findMeshes = false;
    o.logWarnings = false;
    ModelDescription d = readOsim(s.resolvePath(s.modelFile), o);
    for (const char* b : {"talus_r", "calcn_r", "toes_r"}) {
      BodyDescription& body = d.bodies[d.findBody(b)];
      body.mass = 0;
      body.inertia = {0, 0, 0, 0, 0, 0};
    }
    Model model(d);
    try {
      run(s, model);
      FAIL() << "a massless foot integrated";
    } catch (const ForwardIntegrationError& e) {
      const std::string what = e.what();
      std::printf("%s\n", what.c_str());
      EXPECT_NE(what.find("failed at t = "), std::string::npos) << what;
      EXPECT_NE(what.find("nothing resists the motion of ankle_angle_r"), std::string::npos)
          << what;
      EXPECT_NE(what.find(".partial.sto"), std::string::npos) << what;
    }
    expectEarlierResultsUntouched(s);
  }
}

// CVODE held to a minimum step far too large for the accuracy asked fails
// its error test at that step size and says when.
TEST(ForwardRun, AStepBelowTheMinimumStopsWithTheTime) {
  ForwardSettings s = prepareRun("minimum_step");
  s.integrator = ForwardIntegratorMethod::Cvode;
  s.integratorErrorTolerance = 1e-12;
  s.minimumIntegratorStepSize = 0.02;
  s.maximumIntegratorStepSize = 0.05;
  try {
    run(s);
    FAIL() << "integrated with steps of 0.02 s at accuracy 1e-12";
  } catch (const ForwardIntegrationError& e) {
    const std::string what = e.what();
    std::printf("%s\n", what.c_str());
    EXPECT_NE(what.find("CVODE integrator failed at t = "), std::string::npos) << what;
    EXPECT_GE(e.getTime(), s.initialTime);
  }
  expectEarlierResultsUntouched(s);
}

TEST(ForwardRun, ReportsAtAFixedIntervalWhenAsked) {
  for (ForwardIntegratorMethod method :
       {ForwardIntegratorMethod::RungeKuttaMerson, ForwardIntegratorMethod::Cvode}) {
    ForwardSettings s = prepareRun(std::string("interval_") + getForwardIntegratorName(method));
    s.integrator = method;
    s.reportInterval = 0.05;
    const ForwardResults r = run(s);
    ASSERT_EQ(r.states.getNumRows(), 10) << getForwardIntegratorName(method);  // 0.45 s / 0.05 + 1
    for (int i = 0; i < r.states.getNumRows() - 1; ++i)
      EXPECT_NEAR(r.states.getTime(i), s.initialTime + 0.05 * i, 1e-12);
    EXPECT_DOUBLE_EQ(r.states.getTimes().back(), s.finalTime);
    EXPECT_EQ(r.controls.getNumRows(), r.states.getNumRows());
  }
}

TEST(ForwardRun, WritesOpenSimsLayout) {
  ForwardSettings s = prepareRun("layout");
  s.finalTime = s.initialTime + 0.02;
  const ForwardResults r = run(s);
  writeForwardResults(s, r);
  const std::string reference = test::getSharedPath("reference/" + kFolder + "/opensim_results/");
  const auto header = [](const std::string& path) {
    std::ifstream in(path);
    std::string line, out;
    while (std::getline(in, line)) {
      if (line.rfind("nRows=", 0) == 0 || line.rfind("datarows", 0) == 0 ||
          line.rfind("range", 0) == 0)
        continue;
      out += line + "\n";
      if (line.rfind("time\t", 0) == 0) break;
    }
    return out;
  };
  for (const std::string& f :
       {s.name + "_states.sto", s.name + "_controls.sto", s.name + "_states_degrees.mot"})
    EXPECT_EQ(header((fs::path(s.getResultsDirectory()) / f).string()), header(reference + f)) << f;
  // The first row is OpenSim's first row: the same projected initial state.
  const Table ours = readStorage(s.getStatesOutputPath());
  const Table theirs = readStorage(reference + s.name + "_states.sto");
  for (int c = 0; c < ours.getNumColumns(); ++c)
    EXPECT_NEAR(ours.getValue(0, c), theirs.getValue(0, c), 1e-14) << ours.getLabels()[c];
}

}  // namespace
}  // namespace kinesim

namespace kinesim {
namespace {

// A run leaves no trace in the model: its control function is cleared when
// the run ends, so a second run on the same model (the excitation editor
// re-simulates on every edit) gives the same numbers as the first and never
// sees the first run's controls after they are gone.
// external_loads_file: the loads change the motion (the knee angle at 0.2 s
// by more than a milliradian; it is -0.19 rad with them, -0.73 without), and
// the full formulation, which
// does not apply them, refuses them with the file named and leaves earlier
// results untouched.
TEST(ForwardRun, ExternalLoadsChangeTheMotionAndTheFullFormulationRefusesThem) {
  ForwardSettings s = prepareRun("external_loads");
  s.finalTime = 0.2;
  const ForwardResults without = run(s);
  for (const char* f : {"leg39_loads.xml", "leg39_loads.mot"})
    fs::copy_file(test::getForwardDataPath(f), s.getResultsDirectory() + "/" + f);
  s.externalLoadsFile = "leg39_loads.xml";
  const ForwardResults with = run(s);
  const int knee = with.states.findColumnIndex("/jointset/knee_r/knee_angle_r/value");
  ASSERT_GE(knee, 0);
  const double a = with.states.getValue(with.states.getNumRows() - 1, knee);
  const double b = without.states.getValue(without.states.getNumRows() - 1, knee);
  std::printf("knee at 0.2 s: %.6f rad with the loads, %.6f without\n", a, b);
  EXPECT_GT(std::fabs(a - b), 1e-3);

  ForwardSettings full = prepareRun("external_loads_full");
  for (const char* f : {"leg39_loads.xml", "leg39_loads.mot"})
    fs::copy_file(test::getForwardDataPath(f), full.getResultsDirectory() + "/" + f);
  full.externalLoadsFile = "leg39_loads.xml";
  full.formulation = ForwardFormulation::Full;
  const std::string message = runExpectingError(full);
  EXPECT_NE(message.find("leg39_loads.xml"), std::string::npos) << message;
  EXPECT_NE(message.find("free-coordinate formulation only"), std::string::npos) << message;
  expectEarlierResultsUntouched(full);
}

TEST(ForwardRun, RunsOnOneModelAreIndependent) {
  ForwardSettings s = prepareRun("same_model");
  s.finalTime = 0.1;
  OsimReadOptions o;
  o.findMeshes = false;
  o.logWarnings = false;
  const std::unique_ptr<Model> model = loadModel(s.resolvePath(s.modelFile), o);
  const ForwardResults first = run(s, *model, {});
  const int psoas = model->findActuator("psoas_r");
  ASSERT_GE(psoas, 0);
  EXPECT_EQ(model->getControl(psoas, 0.05), 0.0) << "the run's controls were left installed";
  const ForwardResults second = run(s, *model, {});
  ASSERT_EQ(second.states.getNumRows(), first.states.getNumRows());
  for (int r = 0; r < first.states.getNumRows(); ++r)
    for (int c = 0; c < first.states.getNumColumns(); ++c)
      ASSERT_EQ(second.states.getValue(r, c), first.states.getValue(r, c)) << r << " " << c;
}

}  // namespace
}  // namespace kinesim
