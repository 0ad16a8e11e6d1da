// The controls of a model's actuators during a forward run (section 5.2 of
// the OpenSim reference): each enabled ControlSetController's ControlSet is
// matched to the actuators (a control named exactly as the actuator first,
// else "<actuator>.excitation"), and an actuator's control is the sum of its
// controls' values; actuators without one get 0. Nothing is clamped: a
// muscle's excitation is the control as it is, as in OpenSim.
#pragma once

#include <string>
#include <vector>

#include "core/model/model.h"
#include "tools/forward/control_set.h"

namespace kinesim {

// One controller's ControlSet and the file it came from (for messages).
struct LoadedControlSet {
  std::string path;
  ControlSet set;
};

class ActuatorControls {
 public:
  // Throws kinesim::Error naming the file and the control when a control
  // names no actuator of the model, has no nodes, or holds a NaN or infinite
  // value.
  ActuatorControls(const Model& model, std::vector<LoadedControlSet> sets);

  int getNumActuators() const { return static_cast<int>(actuators_.size()); }
  // The actuator's control at time t.
  double calcControl(int actuator, double t) const;
  // All of them, in the model's actuator order (getNumActuators() values).
  void calcControls(double t, double* controls) const;

  // Logs one warning per control whose value over [t0, t1] leaves the
  // actuator's range ([0, 1] for muscle excitations, [min_control,
  // max_control] for other actuators). Returns the number of warnings.
  int warnOutOfRange(double t0, double t1) const;

 private:
  struct Source {
    int set = -1;
    int control = -1;
  };
  struct Actuator {
    std::string name;
    double low = 0;
    double high = 1;
    std::vector<Source> sources;  // at most one per controller
  };
  const Control& getControl(const Source& s) const { return sets_[s.set].set.controls[s.control]; }

  std::vector<LoadedControlSet> sets_;
  std::vector<Actuator> actuators_;
};

}  // namespace kinesim
