// Inverse kinematics on the leg39 swing (28 frames, the tutorial setup,
// constraint weight 20): frames per second in-process with the model and
// the markers already loaded (single thread), the fast re-solve of all
// frames after a task-weight change (what the GUI does while the user edits
// weights), the optional simbody_assembler method for comparison, and the
// whole `kinesim-cmd run-tool leg39_swing_IK_Setup.xml` (process start
// included). OpenSim 4.6 takes about 8.8 ms per frame here (246 ms for the
// 28 frames) and 0.35 s for the whole command.
//
// The inputs are the tutorial's (data/leg39 holds the same setup and marker
// file), copied from ../shared/reference/leg39_ik into /tmp so that the
// command's outputs land outside the source tree.
#include <benchmark/benchmark.h>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "bench/bench_support.h"
#include "core/model/osim_reader.h"
#include "tools/ik/ik_command.h"
#include "tools/ik/ik_settings.h"
#include "tools/ik/ik_solver.h"
#include "tools/ik/ik_tool.h"

namespace {

namespace fs = std::filesystem;
const std::string kDir = std::string(KINESIM_SHARED_DIR) + "/reference/leg39_ik/";

// A copy of the case in /tmp (the command writes next to its setup).
std::string makeScratchCopy() {
  static std::string dir;
  if (!dir.empty()) return dir;
  dir = (fs::temp_directory_path() / ("kinesim_ik_bench_" + std::to_string(::getpid()))).string();
  fs::create_directories(dir);
  std::atexit([] {
    std::error_code ec;
    fs::remove_all(dir, ec);
  });
  for (const char* f : {"leg39.osim", "leg39_swing.trc", "leg39_swing_IK_Setup.xml"}) {
    fs::copy_file(kDir + f, dir + "/" + f, fs::copy_options::overwrite_existing);
    fs::permissions(dir + "/" + f, fs::perms::owner_read | fs::perms::owner_write);
  }
  return dir;
}

struct Loaded {
  kinesim::InverseKinematicsSettings settings;
  std::unique_ptr<kinesim::Model> model;
  std::unique_ptr<kinesim::InverseKinematicsSolver> solver;
  explicit Loaded(kinesim::IKSolverMethod method = kinesim::IKSolverMethod::Fast) {
    settings =
        kinesim::readInverseKinematicsSettings(makeScratchCopy() + "/leg39_swing_IK_Setup.xml");
    settings.solver = method;
    model = kinesim::loadIKModel(settings);
    solver = std::make_unique<kinesim::InverseKinematicsSolver>(
        *model, kinesim::loadIKMarkers(settings), kinesim::Table(), settings);
  }
};

// Each iteration runs `before`, then solves every frame; counts frames/s.
template <class Before>
void solveAllFramesEachIteration(benchmark::State& st, Loaded& l, Before&& before) {
  long frames = 0;
  for (auto _ : st) {
    before();
    const kinesim::IKSolution s = l.solver->solve();
    frames += static_cast<long>(s.frames.size());
    benchmark::DoNotOptimize(s.frames.back().coordinates[0]);
  }
  st.counters["frames_per_s"] =
      benchmark::Counter(static_cast<double>(frames), benchmark::Counter::kIsRate);
}

// All 28 frames, model and markers in memory: what solve() costs.
void BM_IkInProcess(benchmark::State& st) {
  Loaded l;
  solveAllFramesEachIteration(st, l, [] {});
}
BENCHMARK(BM_IkInProcess)->Unit(benchmark::kMicrosecond);

// The GUI's live re-solve: change the toe weight (100 <-> 1, the tutorial's
// exercise), which rebuilds the problem, then solve all frames again.
void BM_IkResolveAfterWeightChange(benchmark::State& st) {
  Loaded l;
  bool low = false;
  solveAllFramesEachIteration(st, l, [&] {
    low = !low;
    l.solver->setTaskWeight(kinesim::IKTaskType::Marker, "R.Toe.Tip", low ? 1.0 : 100.0);
  });
}
BENCHMARK(BM_IkResolveAfterWeightChange)->Unit(benchmark::kMicrosecond);

// The same frames by Simbody's Assembler set up as OpenSim sets it up.
void BM_IkSimbodyAssemblerInProcess(benchmark::State& st) {
  Loaded l(kinesim::IKSolverMethod::SimbodyAssembler);
  solveAllFramesEachIteration(st, l, [] {});
}
BENCHMARK(BM_IkSimbodyAssemblerInProcess)->Unit(benchmark::kMillisecond);

// The command in-process: read the setup, load model and markers, solve,
// write the motion and the errors.
void BM_IkCommandInProcess(benchmark::State& st) {
  const std::string setup = makeScratchCopy() + "/leg39_swing_IK_Setup.xml";
  for (auto _ : st) benchmark::DoNotOptimize(kinesim::runInverseKinematicsFromSetup(setup));
}
BENCHMARK(BM_IkCommandInProcess)->Unit(benchmark::kMillisecond);

// The whole command as a user runs it, process start included.
void BM_IkCommandProcess(benchmark::State& st) {
  const fs::path cmd = KINESIM_CMD_PATH;
  if (!fs::exists(cmd)) {
    st.SkipWithError("kinesim-cmd is not built");
    return;
  }
  const std::string setup = makeScratchCopy() + "/leg39_swing_IK_Setup.xml";
  for (auto _ : st) {
    if (!kinesim::bench::runToolCommand(cmd.string(), setup)) {
      st.SkipWithError("kinesim-cmd failed");
      return;
    }
  }
}
BENCHMARK(BM_IkCommandProcess)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
