// The forward dynamics tool's inputs: its setup XML, and ControlSet files
// (XML, or a .sto whose columns become controls).
#include <cmath>

#include "core/io/storage.h"
#include "fuzz/fuzz_support.h"
#include "tools/forward/control_set.h"
#include "tools/forward/forward_settings.h"

namespace kinesim::fuzz {

// parseForwardSettings; accepted settings must be written as text that
// reads back as equal settings.
Outcome runFDSetup(const uint8_t* data, size_t size) {
  constexpr const char* kTarget = "fd_setup";
  const std::string text(reinterpret_cast<const char*>(data), size);
  ForwardSettings s;
  const Outcome read =
      runReader(kTarget, {"setup.xml"}, [&] { s = parseForwardSettings(text, "/fuzz/setup.xml"); });
  if (read == Outcome::Rejected) return read;
  const std::string written = formatForwardSettings(s);
  ForwardSettings back;
  try {
    back = parseForwardSettings(written, "/fuzz/setup.xml");
  } catch (const std::exception& e) {
    reportFinding(
        kTarget, std::string("the written setup does not read back: ") + e.what() + "\n" + written);
  }
  check(back == s, kTarget, "the written setup reads back as different settings:\n" + written);
  return read;
}

// A ControlSet in XML, or (when the input has an endheader line) a .sto
// turned into controls as ControlSetController does. The set must be written
// as XML that reads back equal, and its controls evaluated anywhere in time
// without trouble.
Outcome runControlSet(const uint8_t* data, size_t size) {
  constexpr const char* kTarget = "control_set";
  const std::string text(reinterpret_cast<const char*>(data), size);
  const bool storage = text.find("endheader") != std::string::npos;
  ControlSet set;
  const Outcome read = runReader(kTarget, {"controls.xml", "controls.sto"}, [&] {
    set = storage ? makeControlSetFromTable(parseStorage(text, "/fuzz/controls.sto"))
                  : parseControlSet(text, "/fuzz/controls.xml");
  });
  if (read == Outcome::Rejected) return read;
  for (const Control& c : set.controls)
    for (double t : {-1.0, 0.0, 0.5, 1e9}) c.calcValue(t);
  std::string written;
  if (runReader(kTarget, {"control"}, [&] { written = formatControlSet(set); }) ==
      Outcome::Rejected)
    return read;
  ControlSet back;
  try {
    back = parseControlSet(written, "/fuzz/roundtrip.xml");
  } catch (const std::exception& e) {
    reportFinding(kTarget, std::string("the written ControlSet does not read back: ") + e.what());
  }
  check(back == set, kTarget, "the written ControlSet reads back different");
  return read;
}

}  // namespace kinesim::fuzz
