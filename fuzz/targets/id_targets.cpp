// The inverse dynamics tool's inputs: its setup XML, and ExternalLoads XML
// with the data file it names.
#include <cmath>

#include "core/io/storage.h"
#include "core/model/model.h"
#include "fuzz/fuzz_support.h"
#include "tools/external_loads.h"
#include "tools/id/id_settings.h"

namespace kinesim::fuzz {

namespace {

// A single-pendulum model with a body "arm" (tests/data/id), built once.
const Model& getPendulum() {
  static const std::unique_ptr<Model> model =
      loadModel(std::string(KINESIM_SOURCE_DIR) + "/tests/data/id/pendulum.osim");
  return *model;
}

// An input may carry its own data file after a line "%%DATA%%"; without one
// the pendulum's load data is used.
constexpr const char* kDataSeparator = "\n%%DATA%%\n";

}  // namespace

// parseInverseDynamicsSettings; accepted settings must be written as text
// that reads back as equal settings.
Outcome runIDSetup(const uint8_t* data, size_t size) {
  constexpr const char* kTarget = "id_setup";
  const std::string text(reinterpret_cast<const char*>(data), size);
  InverseDynamicsSettings s;
  const Outcome read = runReader(
      kTarget, {"setup.xml"}, [&] { s = parseInverseDynamicsSettings(text, "/fuzz/setup.xml"); });
  if (read == Outcome::Rejected) return read;
  const std::string written = formatInverseDynamicsSettings(s);
  InverseDynamicsSettings back;
  try {
    back = parseInverseDynamicsSettings(written, "/fuzz/setup.xml");
  } catch (const std::exception& e) {
    reportFinding(
        kTarget, std::string("the written setup does not read back: ") + e.what() + "\n" + written);
  }
  check(back == s, kTarget, "the written setup reads back as different settings:\n" + written);
  return read;
}

// parseExternalLoads, then the loads bound to the pendulum and their data
// (functions fitted to the columns), then evaluated across the data's times.
Outcome runExternalLoads(const uint8_t* data, size_t size) {
  constexpr const char* kTarget = "external_loads";
  const std::string input(reinterpret_cast<const char*>(data), size);
  const size_t split = input.find(kDataSeparator);
  const std::string xmlText = input.substr(0, split);
  const Model& model = getPendulum();
  static const Table pendulumData =
      readStorage(std::string(KINESIM_SOURCE_DIR) + "/tests/data/id/pendulum_grf.mot");
  ExternalLoadsDescription d;
  const Outcome described = runReader(kTarget, {"loads.xml", "/fuzz/"},
                                      [&] { d = parseExternalLoads(xmlText, "/fuzz/loads.xml"); });
  if (described == Outcome::Rejected) return described;
  // An error in the data file names the data file (and its line), not the
  // loads file that points at it.
  Table table = pendulumData;
  if (split != std::string::npos) {
    const Outcome read = runReader(kTarget, {d.getDataFilePath()}, [&] {
      table = parseStorage(input.substr(split + std::string(kDataSeparator).size()),
                           d.getDataFilePath());
    });
    if (read == Outcome::Rejected) return read;
  }
  return runReader(kTarget, {"loads.xml", "/fuzz/", d.getDataFilePath()}, [&] {
    const ExternalLoads loads(model, d, table);
    if (table.getNumRows() == 0) return;
    const double t0 = table.getTime(0), t1 = table.getTime(table.getNumRows() - 1);
    for (int k = 0; k < loads.getNumForces(); ++k)
      for (double t : {t0, 0.5 * (t0 + t1), t1, t1 + 0.1}) {
        loads.getForceAtTime(k, t);
        loads.getPointAtTime(k, t);
        loads.getTorqueAtTime(k, t);
      }
  });
}

}  // namespace kinesim::fuzz
