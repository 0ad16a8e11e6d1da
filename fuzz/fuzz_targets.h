// The fuzz targets: one per reader of the files users bring (.trc, .sto/.mot,
// .osim, meshes, tool setups, external loads). Each takes any bytes and must
// return normally. A kinesim::Error is the expected answer to bad input; its
// message must name the file. Anything else is a finding: another exception,
// a crash, a sanitizer report, a hang, or a result that breaks the reader's
// documented promises (checked after every accepted input).
//
// The libFuzzer executables (fuzz/fuzz_main.cpp, built with KINESIM_FUZZ=ON)
// and the replay of the regression corpus in the normal test suite
// (tests/hardening/) call the same functions, so a fixed finding stays fixed
// in every build.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace kinesim::fuzz {

enum class Outcome { Accepted, Rejected };

struct Target {
  // Also the folder of its inputs: fuzz/regressions/<name>/, fuzz/dict/<name>.dict.
  const char* name;
  Outcome (*run)(const uint8_t* data, size_t size);
};

// Every target this build has (the tools' targets only when their libraries
// exist), in a fixed order.
const std::vector<Target>& getTargets();
const Target* findTarget(const std::string& name);

// The individual targets (fuzz/targets/*.cpp).
Outcome runTrc(const uint8_t* data, size_t size);
Outcome runStorage(const uint8_t* data, size_t size);
Outcome runOsim(const uint8_t* data, size_t size);
Outcome runVtp(const uint8_t* data, size_t size);
Outcome runStl(const uint8_t* data, size_t size);
Outcome runObj(const uint8_t* data, size_t size);
Outcome runIKSetup(const uint8_t* data, size_t size);
Outcome runIDSetup(const uint8_t* data, size_t size);
Outcome runExternalLoads(const uint8_t* data, size_t size);
Outcome runFDSetup(const uint8_t* data, size_t size);
Outcome runControlSet(const uint8_t* data, size_t size);

}  // namespace kinesim::fuzz
