// .osim: parseOsim on the bytes, then the Simbody system built from the
// description, as loadModel does. Both halves must answer bad input with a
// kinesim::Error (Model wraps Simbody's own exceptions); an accepted model's
// default state must hold finite coordinates.
#include <cmath>

#include "core/model/model.h"
#include "core/model/osim_reader.h"
#include "fuzz/fuzz_support.h"

namespace kinesim::fuzz {

namespace {
constexpr const char* kTarget = "osim";
}

Outcome runOsim(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  // Meshes are looked up (a missing one is a warning) but not loaded: the
  // mesh targets cover loading.
  OsimReadOptions options;
  options.logWarnings = false;
  return runReader(kTarget, {"model.osim"}, [&] {
    Model model(parseOsim(text, "/fuzz/model.osim", options));
    const SimTK::Vector& q = model.getDefaultState().getQ();
    for (int i = 0; i < q.size(); ++i)
      check(std::isfinite(q[i]), kTarget, "a default state with a non-finite q");
  });
}

}  // namespace kinesim::fuzz
