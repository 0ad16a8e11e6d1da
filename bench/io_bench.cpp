// File readers and the GCV spline at the sizes users meet: a 100,000-frame
// .trc, a 100,000-row states table written and read back, leg39's ten
// meshes, and GCV fits of a swing, a trial and a long trial. (The tests check
// what these produce; this measures how long it takes.)
#include <benchmark/benchmark.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/functions/function_types.h"
#include "core/geometry/mesh.h"
#include "core/io/storage.h"
#include "core/io/trc.h"
#include "tests/support/synthetic_trc.h"

namespace {

void BM_ParseTrc(benchmark::State& st) {
  const std::string text = kinesim::test::makeSyntheticTrcText(100000, 41);
  for (auto _ : st) benchmark::DoNotOptimize(kinesim::parseTrc(text, "big.trc").getNumFrames());
  st.counters["MB"] = static_cast<double>(text.size()) / 1e6;
}
BENCHMARK(BM_ParseTrc)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_StorageRoundTrip(benchmark::State& st) {
  std::vector<std::string> labels;
  for (int c = 0; c < 46; ++c) labels.push_back("c" + std::to_string(c));
  kinesim::Table t(labels);
  std::vector<double> row(46);
  for (int r = 0; r < 100000; ++r) {
    for (int c = 0; c < 46; ++c) row[c] = std::sin(r * 0.001 + c);
    t.appendRow(r * 0.001, row);
  }
  kinesim::StorageWriteOptions options;
  options.precision = 16;
  for (auto _ : st) {
    const std::string text = kinesim::formatStorage(t, options);
    benchmark::DoNotOptimize(kinesim::parseStorage(text, "big.sto").getNumRows());
  }
}
BENCHMARK(BM_StorageRoundTrip)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_LoadLeg39Meshes(benchmark::State& st) {
  const std::string model = std::string(KINESIM_SOURCE_DIR) + "/models/leg39/leg39.osim";
  std::vector<std::string> paths;
  for (const char* name : {"sacrum.vtp", "pelvis.vtp", "l_pelvis.vtp", "femur_r.vtp", "tibia_r.vtp",
                           "fibula_R.vtp", "pat.vtp", "talus.vtp", "foot.vtp", "bofoot.vtp"})
    paths.push_back(kinesim::findMeshFile(name, model, {}));
  for (auto _ : st) {
    int faces = 0;
    for (const std::string& p : paths) faces += kinesim::loadMesh(p).getNumFaces();
    benchmark::DoNotOptimize(faces);
  }
}
BENCHMARK(BM_LoadLeg39Meshes)->Unit(benchmark::kMillisecond);

void BM_GCVSplineFit(benchmark::State& st) {
  const int n = static_cast<int>(st.range(0));
  std::vector<double> x(n), y(n);
  for (int i = 0; i < n; ++i) {
    x[i] = 2.5 * i / (n - 1);
    y[i] = std::sin(3 * x[i]) + 0.001 * std::cos(97.0 * i);
  }
  for (auto _ : st) benchmark::DoNotOptimize(kinesim::makeGCVSpline(3, n, x.data(), y.data()));
}
BENCHMARK(BM_GCVSplineFit)->Arg(28)->Arg(101)->Arg(1000)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
