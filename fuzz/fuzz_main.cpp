// The libFuzzer entry point of one target executable: fuzz_<name> is this
// file built with KINESIM_FUZZ_TARGET="<name>" (see fuzz/CMakeLists.txt).
#include <cstdio>
#include <cstdlib>

#include "fuzz/fuzz_targets.h"

#ifndef KINESIM_FUZZ_TARGET
#error "build with -DKINESIM_FUZZ_TARGET=\"<target name>\""
#endif

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const kinesim::fuzz::Target* const target = [] {
    const kinesim::fuzz::Target* t = kinesim::fuzz::findTarget(KINESIM_FUZZ_TARGET);
    if (!t) {
      std::fprintf(stderr, "no fuzz target named '%s' in this build\n", KINESIM_FUZZ_TARGET);
      std::abort();
    }
    return t;
  }();
  target->run(data, size);
  return 0;
}
