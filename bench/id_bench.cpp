// Inverse dynamics on the leg39 swing (OpenSim's IK motion, the three
// reference setups): frames per second in-process with the filter and the
// splines included, the frame loop alone, heap allocations per frame, and
// the whole kinesim-cmd command (process start included) when the binary is
// built. OpenSim 4.6 takes 0.083-0.096 s for the whole command here.
#include <benchmark/benchmark.h>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <new>
#include <vector>

#include "bench/bench_support.h"
#include "core/io/storage.h"
#include "core/log.h"
#include "core/model/osim_reader.h"
#include "tools/id/coordinate_motion.h"
#include "tools/id/force_selection.h"
#include "tools/id/id_command.h"
#include "tools/id/id_settings.h"
#include "tools/id/id_solver.h"
#include "tools/id/inverse_dynamics.h"

// Counts heap allocations, to show what the frame loop makes. GCC cannot
// see that the replaced new and delete below pair malloc with free, and
// warns at every inlined use; the pairing is correct.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
static std::atomic<long> gAllocations{0};
void* operator new(std::size_t n) {
  ++gAllocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace {

namespace fs = std::filesystem;
const std::string kDir = std::string(KINESIM_SHARED_DIR) + "/reference/leg39_id/";

const char* setupName(int index) {
  static const char* names[] = {"lp6", "lp12", "nofilter"};
  return names[index];
}

std::string setupPath(int index) { return kDir + "leg39_ID_" + setupName(index) + "_Setup.xml"; }

std::unique_ptr<kinesim::Model> loadLeg39() {
  kinesim::OsimReadOptions o;
  o.findMeshes = false;
  o.logWarnings = false;
  return kinesim::loadModel(kDir + "leg39.osim", o);
}

// run() with the model and motion in memory: coordinate preparation (pad,
// resample, filter, splines) and every frame.
void BM_IdInProcess(benchmark::State& st) {
  const auto model = loadLeg39();
  const kinesim::Table motion = kinesim::readStorage(kDir + "leg39_swing_ik.sto");
  const kinesim::InverseDynamicsSettings s =
      kinesim::readInverseDynamicsSettings(setupPath(static_cast<int>(st.range(0))));
  long frames = 0;
  for (auto _ : st) {
    const kinesim::InverseDynamicsResults r = kinesim::run(s, *model, motion);
    frames += r.frames;
    benchmark::DoNotOptimize(r.generalizedForces.getValue(0, 0));
  }
  st.counters["frames_per_s"] =
      benchmark::Counter(static_cast<double>(frames), benchmark::Counter::kIsRate);
  st.SetLabel(setupName(static_cast<int>(st.range(0))));
}
BENCHMARK(BM_IdInProcess)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond);

// The frame loop alone (splines evaluated, system realized, residual), and
// the heap allocations it makes per frame.
void BM_IdFrame(benchmark::State& st) {
  const auto model = loadLeg39();
  const kinesim::Table motion = kinesim::readStorage(kDir + "leg39_swing_ik.sto");
  const kinesim::InverseDynamicsSettings s = kinesim::readInverseDynamicsSettings(setupPath(0));
  const kinesim::CoordinateTrajectories m = kinesim::prepareCoordinateTrajectories(
      *model, motion, s.lowpassCutoffFrequency, s.timeRange, "leg39_swing_ik.sto");
  kinesim::InverseDynamicsSolver solver(*model, kinesim::selectForces(*model, s.forcesToExclude),
                                        nullptr);
  const int n = model->getNumCoordinates();
  std::vector<double> q(n), u(n), udot(n), tau(n);
  size_t k = 0;
  long allocations = 0, frames = 0;
  for (auto _ : st) {
    const double t = m.times[k];
    k = (k + 1) % m.times.size();
    const long before = gAllocations.load();
    m.evaluate(t, q.data(), u.data(), udot.data());
    solver.solve(t, q.data(), u.data(), udot.data(), tau.data());
    allocations += gAllocations.load() - before;
    ++frames;
    benchmark::DoNotOptimize(tau[5]);
  }
  st.counters["frames_per_s"] =
      benchmark::Counter(static_cast<double>(frames), benchmark::Counter::kIsRate);
  st.counters["allocs_per_frame"] = static_cast<double>(allocations) / std::max(frames, 1L);
}
BENCHMARK(BM_IdFrame)->Unit(benchmark::kMicrosecond);

// A copy of the reference folder in /tmp, so outputs land outside ../shared.
std::string makeScratchCopy() {
  static std::string dir;
  if (!dir.empty()) return dir;
  dir = (fs::temp_directory_path() / ("kinesim_id_bench_" + std::to_string(::getpid()))).string();
  fs::create_directories(dir);
  std::atexit([] {
    std::error_code ec;
    fs::remove_all(dir, ec);
  });
  for (const char* f : {"leg39.osim", "leg39_swing_ik.sto", "leg39_ID_lp6_Setup.xml",
                        "leg39_ID_lp12_Setup.xml", "leg39_ID_nofilter_Setup.xml"})
    fs::copy_file(kDir + f, dir + "/" + f, fs::copy_options::overwrite_existing);
  return dir;
}

// The command in-process: read the setup, load the model, run, write.
void BM_IdCommandInProcess(benchmark::State& st) {
  const std::string dir = makeScratchCopy();
  const std::string setup =
      dir + "/leg39_ID_" + setupName(static_cast<int>(st.range(0))) + "_Setup.xml";
  for (auto _ : st) benchmark::DoNotOptimize(kinesim::runInverseDynamicsFromSetup(setup));
  st.SetLabel(setupName(static_cast<int>(st.range(0))));
}
BENCHMARK(BM_IdCommandInProcess)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

// The whole command as a user runs it: kinesim-cmd run-tool SETUP, process
// start included (the binary next to this program's build folder).
void BM_IdCommandProcess(benchmark::State& st) {
  const fs::path self = fs::read_symlink("/proc/self/exe");
  const fs::path cmd = self.parent_path().parent_path() / "tools" / "kinesim-cmd";
  if (!fs::exists(cmd)) {
    st.SkipWithError("kinesim-cmd is not built");
    return;
  }
  const std::string dir = makeScratchCopy();
  const std::string setup =
      dir + "/leg39_ID_" + setupName(static_cast<int>(st.range(0))) + "_Setup.xml";
  for (auto _ : st) {
    if (!kinesim::bench::runToolCommand(cmd.string(), setup)) {
      st.SkipWithError("kinesim-cmd failed");
      return;
    }
  }
  st.SetLabel(setupName(static_cast<int>(st.range(0))));
}
BENCHMARK(BM_IdCommandProcess)
    ->Arg(0)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
