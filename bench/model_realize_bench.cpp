// Cost of Simbody realizations of leg39, with our CustomJoint mobilizer and
// with Simbody's FunctionBased one (what OpenSim uses): the inner loop of IK,
// ID and forward dynamics.
#include <benchmark/benchmark.h>

#include "core/model/model.h"
#include "core/model/osim_reader.h"

namespace {

std::unique_ptr<kinesim::Model> makeLeg39(bool functionBased) {
  kinesim::OsimReadOptions o;
  o.findMeshes = false;
  o.logWarnings = false;
  kinesim::ModelBuildOptions b;
  b.useSimbodyFunctionBased = functionBased;
  return std::make_unique<kinesim::Model>(
      kinesim::readOsim(std::string(KINESIM_SOURCE_DIR) + "/models/leg39/leg39.osim", o), b);
}

void realizeTo(benchmark::State& st, bool functionBased, SimTK::Stage stage) {
  const auto model = makeLeg39(functionBased);
  SimTK::State s = model->getDefaultState();
  double q = 0;
  for (auto _ : st) {
    q += 1e-6;
    s.updQ()[model->getCoordinateQIndex(5)] = -0.5 + q;  // knee
    s.updU()[model->getCoordinateUIndex(5)] = 1.0;
    model->getSystem().realize(s, stage);
    benchmark::DoNotOptimize(s.getQ()[0]);
  }
}

void BM_Position_Ours(benchmark::State& st) { realizeTo(st, false, SimTK::Stage::Position); }
void BM_Position_FunctionBased(benchmark::State& st) {
  realizeTo(st, true, SimTK::Stage::Position);
}
void BM_Acceleration_Ours(benchmark::State& st) {
  realizeTo(st, false, SimTK::Stage::Acceleration);
}
void BM_Acceleration_FunctionBased(benchmark::State& st) {
  realizeTo(st, true, SimTK::Stage::Acceleration);
}

BENCHMARK(BM_Position_Ours);
BENCHMARK(BM_Position_FunctionBased);
BENCHMARK(BM_Acceleration_Ours);
BENCHMARK(BM_Acceleration_FunctionBased);

}  // namespace

BENCHMARK_MAIN();
