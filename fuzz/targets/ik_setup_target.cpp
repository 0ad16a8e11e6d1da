// InverseKinematicsTool setup XML: parseInverseKinematicsSettings on the
// bytes. Accepted settings that pass validation must be written by
// formatInverseKinematicsSettings as text that reads back as equal settings.
#include "fuzz/fuzz_support.h"
#include "tools/ik/ik_settings.h"

namespace kinesim::fuzz {

namespace {

constexpr const char* kTarget = "ik_setup";

// An IKTaskSet file="..." attribute names another file, resolved under
// /fuzz (which does not exist) unless absolute; an error about it names that
// file, not the setup (reported in docs/hardening.md), so any path counts.
const std::vector<std::string> kNamedFiles = {"setup.xml", "/"};

}  // namespace

Outcome runIKSetup(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  InverseKinematicsSettings s;
  const Outcome read = runReader(
      kTarget, kNamedFiles, [&] { s = parseInverseKinematicsSettings(text, "/fuzz/setup.xml"); });
  if (read == Outcome::Rejected) return read;
  if (runReader(kTarget, {"setup.xml", "setting", "task"},
                [&] { validateInverseKinematicsSettings(s); }) == Outcome::Rejected)
    return read;
  const std::string written = formatInverseKinematicsSettings(s);
  InverseKinematicsSettings back;
  try {
    back = parseInverseKinematicsSettings(written, "/fuzz/roundtrip.xml");
  } catch (const std::exception& e) {
    reportFinding(
        kTarget, std::string("the written setup does not read back: ") + e.what() + "\n" + written);
  }
  check(back == s, kTarget, "the written setup reads back as different settings:\n" + written);
  return read;
}

}  // namespace kinesim::fuzz
