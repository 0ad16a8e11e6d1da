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
// target is 45 ms in-process and 0.1 s for the whole command.
#include <benchmark/benchmark.h>

#include <memory>
#include <string>

#include "core/log.h"
#include "core/model/osim_reader.h"
#include "tools/forward/forward_dynamics.h"
#include "tools/forward/forward_settings.h"

namespace {

using kinesim::ForwardFormulation;
using kinesim::ForwardIntegratorMethod;

std::string setupPath(const std::string& which) {
  return std::string(KINESIM_SHARED_DIR) + "/reference/leg39_fd_locked_" + which +
         "/leg39_FD_locked_" + which + "_Setup.xml";
}

void simulate(benchmark::State& st, const std::string& which, ForwardIntegratorMethod method,
              ForwardFormulation formulation) {
  kinesim::ForwardSettings s = kinesim::readForwardSettings(setupPath(which));
  s.integrator = method;
  s.formulation = formulation;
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
void BM_Psoas_RKMerson_FullFormulation(benchmark::State& st) {
  simulate(st, "psoas", ForwardIntegratorMethod::RungeKuttaMerson, ForwardFormulation::Full);
}

BENCHMARK(BM_Zero_RKMerson)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Zero_RKFeldberg)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Zero_CVODE)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Psoas_RKMerson)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Psoas_RKFeldberg)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Psoas_CVODE)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Psoas_RKMerson_FullFormulation)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
