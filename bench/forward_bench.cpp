// Forward simulation of the leg39 swing (the OpenSim reference setups
// leg39_fd_locked_zero and leg39_fd_locked_psoas, tolerance 1e-5): the
// integration alone, for each integrator, in the free-coordinate
// formulation (the tool's default) and, for RK-Merson, in the full one
// (OpenSim's: every coordinate, Simbody's constraint projection).
//
// Counters: steps (taken), attempts, derivative evaluations, simulated
// seconds per wall-clock second (sim_per_wall), and microseconds per
// derivative evaluation. OpenSim 4.6 takes 0.95 s for the whole psoas
// command on this machine kind (0.83 s integrating, 1,033 attempts); the
// target is 45 ms in-process and 0.1 s for the whole command, both timed
// here too (BM_Psoas_WholeRunInProcess, BM_Psoas_WholeCommand: a real
// `kinesim-cmd run-tool` process on a scratch copy of the case).
#include <benchmark/benchmark.h>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "bench/bench_support.h"
#include "core/log.h"
#include "core/model/osim_reader.h"
#include "tools/forward/forward_dynamics.h"
#include "tools/forward/forward_settings.h"
#include "tools/forward/independent_dynamics.h"

namespace {

using kinesim::ForwardFormulation;
using kinesim::ForwardIntegratorMethod;

std::string setupPath(const std::string& which) {
  return std::string(KINESIM_SHARED_DIR) + "/reference/leg39_fd_locked_" + which +
         "/leg39_FD_locked_" + which + "_Setup.xml";
}

// A copy of the psoas case in a scratch folder (results are written there).
std::string makeScratchCopy(const std::string& name) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("kinesim_forward_bench_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string from = std::string(KINESIM_SHARED_DIR) + "/reference/leg39_fd_locked_psoas/";
  for (const char* f : {"leg39_FD_locked_psoas_Setup.xml", "leg39_locked_pelvis.osim",
                        "leg39_controls_psoas.xml", "leg39_initial_states.sto"})
    fs::copy_file(from + f, dir / f);
  return dir.string();
}

void simulate(benchmark::State& st, const std::string& which, ForwardIntegratorMethod method,
              ForwardFormulation formulation, const std::string& externalLoads = "") {
  kinesim::ForwardSettings s = kinesim::readForwardSettings(setupPath(which));
  s.integrator = method;
  s.formulation = formulation;
  s.externalLoadsFile = externalLoads;
  kinesim::OsimReadOptions o;
  o.findMeshes = false;
  o.logWarnings = false;
  std::unique_ptr<kinesim::Model> model = kinesim::loadModel(s.resolvePath(s.modelFile), o);
  kinesim::log::ScopedSink quiet([](kinesim::LogLevel, const std::string&) {},
                                 kinesim::LogLevel::Error);
  kinesim::ForwardResults r;
  double integrationSeconds = 0;
  for (auto _ : st) {
    r = kinesim::run(s, *model);
    integrationSeconds += r.integrationSeconds;
    benchmark::DoNotOptimize(r.states.getNumRows());
  }
  const double perRun = integrationSeconds / st.iterations();
  st.counters["steps"] = static_cast<double>(r.statistics.stepsTaken);
  st.counters["attempts"] = static_cast<double>(r.statistics.stepsAttempted);
  st.counters["evals"] = static_cast<double>(r.statistics.derivativeEvaluations);
  st.counters["integrate_ms"] = perRun * 1e3;
  st.counters["sim_per_wall"] = (s.finalTime - s.initialTime) / perRun;
  st.counters["us_per_eval"] = perRun * 1e6 / r.statistics.derivativeEvaluations;
}

void BM_Zero_RKMerson(benchmark::State& st) {
  simulate(st, "zero", ForwardIntegratorMethod::RungeKuttaMerson, ForwardFormulation::Independent);
}
void BM_Zero_RKFeldberg(benchmark::State& st) {
  simulate(st, "zero", ForwardIntegratorMethod::RungeKuttaFeldberg,
           ForwardFormulation::Independent);
}
void BM_Zero_CVODE(benchmark::State& st) {
  simulate(st, "zero", ForwardIntegratorMethod::Cvode, ForwardFormulation::Independent);
}
void BM_Psoas_RKMerson(benchmark::State& st) {
  simulate(st, "psoas", ForwardIntegratorMethod::RungeKuttaMerson, ForwardFormulation::Independent);
}
void BM_Psoas_RKFeldberg(benchmark::State& st) {
  simulate(st, "psoas", ForwardIntegratorMethod::RungeKuttaFeldberg,
           ForwardFormulation::Independent);
}
void BM_Psoas_CVODE(benchmark::State& st) {
  simulate(st, "psoas", ForwardIntegratorMethod::Cvode, ForwardFormulation::Independent);
}
// With the three loads of the forward tests (tests/data/forward/
// leg39_loads.xml): what applying external loads costs per evaluation.
void BM_Psoas_RKMerson_ExternalLoads(benchmark::State& st) {
  simulate(st, "psoas", ForwardIntegratorMethod::RungeKuttaMerson, ForwardFormulation::Independent,
           std::string(KINESIM_SOURCE_DIR) + "/tests/data/forward/leg39_loads.xml");
}
void BM_Psoas_RKMerson_FullFormulation(benchmark::State& st) {
  simulate(st, "psoas", ForwardIntegratorMethod::RungeKuttaMerson, ForwardFormulation::Full);
}

// The whole psoas case in-process as the command does it: read the setup,
// load the model, read controls and initial states, integrate (RK-Merson,
// OpenSim's), write the three result files (to a scratch folder).
void BM_Psoas_WholeRunInProcess(benchmark::State& st) {
  const std::string out = makeScratchCopy("inprocess");
  kinesim::log::ScopedSink quiet([](kinesim::LogLevel, const std::string&) {},
                                 kinesim::LogLevel::Error);
  long steps = 0;
  for (auto _ : st) {
    const kinesim::ForwardSettings s =
        kinesim::readForwardSettings(out + "/leg39_FD_locked_psoas_Setup.xml");
    const kinesim::ForwardResults r = kinesim::run(s);
    kinesim::writeForwardResults(s, r);
    steps = r.statistics.stepsTaken;
  }
  st.counters["steps"] = static_cast<double>(steps);
}

// The whole `kinesim-cmd run-tool leg39_FD_locked_psoas_Setup.xml` command
// (process start, everything above, exit), on a scratch copy of the case.
void BM_Psoas_WholeCommand(benchmark::State& st) {
  const std::string out = makeScratchCopy("command");
  const std::string setup = out + "/leg39_FD_locked_psoas_Setup.xml";
  for (auto _ : st) {
    const auto start = std::chrono::steady_clock::now();
    const bool ok = kinesim::bench::runToolCommand(KINESIM_CMD_PATH, setup);
    st.SetIterationTime(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    if (!ok) {
      st.SkipWithError("kinesim-cmd run-tool failed");
      break;
    }
  }
}

// ---- Where a derivative evaluation's time goes ------------------------------
// The free-coordinate derivative (IndependentDynamics::calcDerivative) of the
// locked leg39 at the psoas case's initial state, whole and stage by stage
// with the same public pieces it is made of; and the same derivative as
// Simbody computes it on the full system (realize to Acceleration, its
// constraint solve included), what the full formulation and OpenSim pay.
struct DerivativeFixture {
  std::unique_ptr<kinesim::Model> model;
  std::unique_ptr<kinesim::IndependentDynamics> dynamics;
  SimTK::State state;
  std::vector<double> y, ydot;
  DerivativeFixture() {
    kinesim::OsimReadOptions o;
    o.findMeshes = false;
    o.logWarnings = false;
    model = kinesim::loadModel(std::string(KINESIM_SHARED_DIR) +
                                   "/reference/leg39_fd_locked_psoas/leg39_locked_pelvis.osim",
                               o);
    state = model->getDefaultState();
    model->equilibrateMuscles(state);
    dynamics = std::make_unique<kinesim::IndependentDynamics>(*model, nullptr);
    y.resize(dynamics->getSize());
    ydot.resize(dynamics->getSize());
    dynamics->initializeFrom(state, y.data());
    for (int i = 0; i < dynamics->getNumIndependent(); ++i)
      y[dynamics->getNumIndependent() + i] = 1;
  }
};

DerivativeFixture& getFixture() {
  static DerivativeFixture f;
  return f;
}

void BM_Derivative_Whole(benchmark::State& st) {
  DerivativeFixture& f = getFixture();
  for (auto _ : st) {
    f.dynamics->calcDerivative(0.0, f.y.data(), f.ydot.data());
    benchmark::DoNotOptimize(f.ydot.data());
  }
}

// The stages, each on its own (the later ones reuse the earlier's results).
void BM_Derivative_Stages(benchmark::State& st) {
  DerivativeFixture& f = getFixture();
  const kinesim::Model& model = *f.model;
  const kinesim::ModelDescription& d = model.getDescription();
  const kinesim::CoordinateElimination& elim = f.dynamics->getElimination();
  const int ni = elim.getNumIndependent(), nc = elim.getNumCoordinates();
  kinesim::TreeDynamics tree(model, ni);
  std::vector<kinesim::PathEvaluator> paths;
  for (const kinesim::MuscleDescription& m : d.muscles) paths.emplace_back(d, m.path);
  std::vector<double> q(nc), qdot(nc), bias(nc), C(nc * ni), M(ni * ni), rhs(ni);
  const double* theta = f.y.data();
  const double* thetaDot = f.y.data() + ni;
  const double* z = f.y.data() + 2 * ni;
  const int reps = 2000;
  double tElim = 0, tKin = 0, tInertia = 0, tPaths = 0, tMuscles = 0, tForces = 0, tSolve = 0;
  using Clock = std::chrono::steady_clock;
  auto since = [](Clock::time_point a) {
    return std::chrono::duration<double>(Clock::now() - a).count();
  };
  std::vector<double> lengths(paths.size()), speeds(paths.size()), tensions(paths.size());
  for (auto _ : st) {
    for (int r = 0; r < reps; ++r) {
      auto t0 = Clock::now();
      elim.calcCoordinates(theta, thetaDot, q.data(), qdot.data(), bias.data(), C.data());
      tElim += since(t0);
      t0 = Clock::now();
      tree.calcKinematics(q.data(), qdot.data(), bias.data(), C.data());
      tKin += since(t0);
      t0 = Clock::now();
      std::fill(M.begin(), M.end(), 0.0);
      std::fill(rhs.begin(), rhs.end(), 0.0);
      tree.addInertialForces(d.gravity, M.data(), rhs.data());
      tInertia += since(t0);
      t0 = Clock::now();
      for (size_t k = 0; k < paths.size(); ++k)
        paths[k].calcLengthAndSpeed(tree, q.data(), qdot.data(), lengths[k], speeds[k]);
      tPaths += since(t0);
      t0 = Clock::now();
      kinesim::Thelen2003Muscle::Dynamics dyn;
      for (size_t k = 0; k < paths.size(); ++k) {
        model.getThelenMuscle(static_cast<int>(k))
            .calcDynamics(z[2 * k], z[2 * k + 1], lengths[k], speeds[k], dyn);
        tensions[k] = dyn.tendonForce;
      }
      tMuscles += since(t0);
      t0 = Clock::now();
      for (size_t k = 0; k < paths.size(); ++k)
        paths[k].addForces(tree, C.data(), tensions[k], rhs.data());
      tForces += since(t0);
      t0 = Clock::now();
      kinesim::solveSymmetricPositiveDefinite(ni, M.data(), rhs.data());
      tSolve += since(t0);
      benchmark::DoNotOptimize(rhs.data());
    }
  }
  const double n = static_cast<double>(st.iterations()) * reps / 1e6;  // -> microseconds
  st.counters["us_eliminate"] = tElim / n;
  st.counters["us_tree_kinematics"] = tKin / n;
  st.counters["us_mass_matrix_gravity"] = tInertia / n;
  st.counters["us_muscle_paths"] = tPaths / n;
  st.counters["us_thelen"] = tMuscles / n;
  st.counters["us_path_forces"] = tForces / n;
  st.counters["us_solve"] = tSolve / n;
}

void BM_Derivative_SimbodyFullSystem(benchmark::State& st) {
  DerivativeFixture& f = getFixture();
  SimTK::State s = f.state;
  for (int i = 0; i < s.getNU(); ++i) s.updU()[i] = 1;
  const SimTK::System& system = f.model->getSystem();
  for (auto _ : st) {
    s.updQ();  // invalidates Position and above
    system.realize(s, SimTK::Stage::Acceleration);
    benchmark::DoNotOptimize(s.getUDot()[0]);
  }
}

BENCHMARK(BM_Derivative_Whole)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Derivative_Stages)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Derivative_SimbodyFullSystem)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Zero_RKMerson)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Zero_RKFeldberg)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Zero_CVODE)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Psoas_RKMerson)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Psoas_RKFeldberg)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Psoas_CVODE)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Psoas_RKMerson_ExternalLoads)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Psoas_RKMerson_FullFormulation)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_Psoas_WholeRunInProcess)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Psoas_WholeCommand)->Unit(benchmark::kMillisecond)->UseManualTime()->Iterations(10);

}  // namespace

BENCHMARK_MAIN();
