// Helpers shared by the inverse dynamics tests: the pendulum fixture and
// small motions written on the fly.
#pragma once

#include <cmath>
#include <functional>
#include <memory>
#include <string>

#include "core/io/storage.h"
#include "core/io/table.h"
#include "core/model/model.h"
#include "core/model/osim_reader.h"
#include "support/test_paths.h"
#include "tools/id/id_settings.h"

namespace kinesim::test {

// tests/data/id/<name>.
inline std::string getIdDataPath(const std::string& name) {
  return getSourcePath("tests/data/id/" + name);
}

inline std::unique_ptr<Model> loadPendulum() {
  OsimReadOptions o;
  o.findMeshes = false;
  o.logWarnings = false;
  return loadModel(getIdDataPath("pendulum.osim"), o);
}

// The pendulum's numbers (pendulum.osim).
constexpr double kPendulumMass = 2;
constexpr double kPendulumComDistance = 0.5;
constexpr double kPendulumInertiaAboutPin = 0.03 + 2 * 0.5 * 0.5;
constexpr double kGravity = 9.80665;

// A one-column motion "swing" sampled at n times from t0 with step dt.
inline Table makeSwingMotion(const std::function<double(double)>& q, double t0, double dt, int n,
                             bool inDegrees, const std::string& label = "swing") {
  Table t({label});
  t.setName("swing motion");
  t.setInDegrees(inDegrees);
  for (int i = 0; i < n; ++i) {
    const double time = t0 + i * dt;
    const double v = inDegrees ? q(time) * 180 / M_PI : q(time);
    t.appendRow(time, std::vector<double>{v});
  }
  return t;
}

// Settings for the pendulum with outputs in `dir`.
inline InverseDynamicsSettings makePendulumSettings(const std::string& dir) {
  InverseDynamicsSettings s;
  s.name = "pendulum_id";
  s.modelFile = getIdDataPath("pendulum.osim");
  s.coordinatesFile = dir + "/swing.mot";
  s.resultsDirectory = dir;
  s.outputGenForceFile = "pendulum_id.sto";
  s.forcesToExclude = {"Actuators"};
  return s;
}

}  // namespace kinesim::test
