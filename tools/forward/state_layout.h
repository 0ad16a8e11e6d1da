// OpenSim's state variables of a model, in OpenSim's order (section 7.6 of
// the OpenSim reference): for each coordinate (CoordinateSet order) its value
// then its speed, then for each muscle (ForceSet order) its activation then
// its fiber length, named by their OpenSim 4 paths
// (/jointset/knee_r/knee_angle_r/value, /forceset/psoas_r/activation). This
// is the column layout of <name>_states.sto and the order of every state
// vector the forward tool passes around.
#pragma once

#include <string>
#include <vector>

#include <Simbody.h>

#include "core/model/model.h"

namespace kinesim {

enum class StateKind { Value, Speed, Activation, FiberLength };

struct StateVariable {
  StateKind kind = StateKind::Value;
  int index = -1;             // coordinate (Value, Speed) or muscle (Activation, FiberLength)
  std::string path;           // OpenSim 4: /jointset/<joint>/<coordinate>/value
  std::string legacyName;     // pre-4.0: <coordinate>, <coordinate>_u, <muscle>.activation
  bool isRotational = false;  // converted to degrees in *_states_degrees.mot
};

class StateLayout {
 public:
  // Every coordinate and every muscle of the model. Muscles must be simulated
  // (check with the forward tool's model check first).
  explicit StateLayout(const Model& model);

  int getNumStateVariables() const { return static_cast<int>(variables_.size()); }
  const std::vector<StateVariable>& getVariables() const { return variables_; }
  const StateVariable& getVariable(int i) const { return variables_[i]; }
  std::vector<std::string> getPaths() const;
  // -1 if no state variable has this path.
  int findPath(const std::string& path) const;

  // The values of a Simbody state of the model, in this order.
  void getValues(const SimTK::State& s, double* values) const;
  std::vector<double> getValues(const SimTK::State& s) const;
  // Sets one state variable in a Simbody state of the model.
  void setValue(SimTK::State& s, int variable, double value) const;

 private:
  const Model& model_;
  std::vector<StateVariable> variables_;
};

}  // namespace kinesim
