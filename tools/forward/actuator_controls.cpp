#include "tools/forward/actuator_controls.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/io/xml.h"
#include "core/log.h"

namespace kinesim {

namespace {

void checkFinite(const LoadedControlSet& s, const Control& c) {
  auto fail = [&](const std::string& what) {
    throw Error(s.path + ": control '" + c.name + "' " + what +
                "; excitations must be finite numbers.");
  };
  if (c.type == ControlType::Constant) {
    if (!std::isfinite(c.value)) fail("has the value " + xml::formatNumber(c.value));
    return;
  }
  if (c.xNodes.empty()) fail("has no nodes, so its value is undefined (NaN)");
  for (const ControlLinearNode& n : c.xNodes) {
    if (!std::isfinite(n.t))
      fail("has a node at t = " + xml::formatNumber(n.t) + " (node times must be finite)");
    if (!std::isfinite(n.value))
      fail("has the value " + xml::formatNumber(n.value) + " at t = " + xml::formatNumber(n.t));
  }
}

}  // namespace

ActuatorControls::ActuatorControls(const Model& model, std::vector<LoadedControlSet> sets)
    : sets_(std::move(sets)) {
  const ModelDescription& m = model.getDescription();
  for (int a = 0; a < model.getNumActuators(); ++a) {
    const ActuatorInfo& info = model.getActuator(a);
    Actuator act;
    act.name = info.name;
    if (info.kind == ActuatorKind::CoordinateActuator) {
      act.low = m.coordinateActuators[info.descriptionIndex].minControl;
      act.high = m.coordinateActuators[info.descriptionIndex].maxControl;
    } else if (info.kind == ActuatorKind::PathActuator) {
      act.low = m.pathActuators[info.descriptionIndex].minControl;
      act.high = m.pathActuators[info.descriptionIndex].maxControl;
    }
    actuators_.push_back(act);
  }
  for (size_t si = 0; si < sets_.size(); ++si) {
    const LoadedControlSet& s = sets_[si];
    // Every control must name an actuator (OpenSim's ControlSetController
    // refuses the set otherwise).
    for (const Control& c : s.set.controls) {
      if (model.findActuator(c.getActuatorName()) >= 0) continue;
      std::string known;
      for (const Actuator& a : actuators_) known += (known.empty() ? "" : ", ") + a.name;
      const bool described = m.findMuscle(c.getActuatorName()) >= 0;
      throw Error(s.path + ": control '" + c.name + "' names " +
                  (described ? "a muscle Kinesim does not simulate ('" + c.getActuatorName() + "')"
                             : "no actuator of the model") +
                  ". The model's actuators: " + (known.empty() ? "none" : known) + ".");
    }
    // OpenSim's lookup per actuator: the exact name, else <name>.excitation.
    for (Actuator& a : actuators_) {
      int index = s.set.findControl(a.name);
      if (index < 0) index = s.set.findControl(a.name + ".excitation");
      if (index < 0) continue;
      checkFinite(s, s.set.controls[index]);
      a.sources.push_back({static_cast<int>(si), index});
    }
  }
}

double ActuatorControls::calcControl(int actuator, double t) const {
  double sum = 0;
  for (const Source& s : actuators_[actuator].sources) sum += getControl(s).calcValue(t);
  return sum;
}

void ActuatorControls::calcControls(double t, double* controls) const {
  for (size_t a = 0; a < actuators_.size(); ++a) controls[a] = calcControl(static_cast<int>(a), t);
}

int ActuatorControls::warnOutOfRange(double t0, double t1) const {
  int warnings = 0;
  for (const Actuator& a : actuators_) {
    for (const Source& s : a.sources) {
      const Control& c = getControl(s);
      // A control is piecewise linear (or constant) between nodes, so its
      // extremes over [t0, t1] are at the ends or at nodes inside.
      std::vector<double> times = {t0, t1};
      for (const ControlLinearNode& n : c.xNodes)
        if (n.t > t0 && n.t < t1) times.push_back(n.t);
      double low = INFINITY, high = -INFINITY, tLow = t0, tHigh = t0;
      for (double t : times) {
        const double v = c.calcValue(t);
        if (v < low) low = v, tLow = t;
        if (v > high) high = v, tHigh = t;
      }
      if (low >= a.low && high <= a.high) continue;
      ++warnings;
      const bool below = low < a.low;
      log::warn(sets_[s.set].path + ": control '" + c.name + "' reaches " +
                xml::formatNumber(below ? low : high) +
                " at t = " + xml::formatNumber(below ? tLow : tHigh) + " s, outside [" +
                xml::formatNumber(a.low) + ", " + xml::formatNumber(a.high) +
                "]; it is used as it is (OpenSim does not clamp controls in forward dynamics).");
    }
  }
  return warnings;
}

}  // namespace kinesim
