#include "tools/forward/state_layout.h"

namespace kinesim {

StateLayout::StateLayout(const Model& model) : model_(model) {
  const ModelDescription& m = model.getDescription();
  for (int c = 0; c < model.getNumCoordinates(); ++c) {
    const std::string path = m.getCoordinatePath(c);
    const bool rotational = m.coordinates[c].motionType == MotionType::Rotational;
    variables_.push_back({StateKind::Value, c, path + "/value", m.coordinates[c].name, rotational});
    variables_.push_back(
        {StateKind::Speed, c, path + "/speed", m.coordinates[c].name + "_u", rotational});
  }
  for (int mu = 0; mu < model.getNumMuscles(); ++mu) {
    const std::string path = m.muscles[mu].getPath();
    variables_.push_back(
        {StateKind::Activation, mu, path + "/activation", m.muscles[mu].name + ".activation"});
    variables_.push_back(
        {StateKind::FiberLength, mu, path + "/fiber_length", m.muscles[mu].name + ".fiber_length"});
  }
}

std::vector<std::string> StateLayout::getPaths() const {
  std::vector<std::string> paths;
  for (const StateVariable& v : variables_) paths.push_back(v.path);
  return paths;
}

int StateLayout::findPath(const std::string& path) const {
  for (size_t i = 0; i < variables_.size(); ++i)
    if (variables_[i].path == path) return static_cast<int>(i);
  return -1;
}

void StateLayout::getValues(const SimTK::State& s, double* values) const {
  const SimTK::Vector& q = s.getQ();
  const SimTK::Vector& u = s.getU();
  for (size_t i = 0; i < variables_.size(); ++i) {
    const StateVariable& v = variables_[i];
    switch (v.kind) {
      case StateKind::Value:
        values[i] = q[model_.getCoordinateQIndex(v.index)];
        break;
      case StateKind::Speed:
        values[i] = u[model_.getCoordinateUIndex(v.index)];
        break;
      case StateKind::Activation:
        values[i] = model_.getActivation(s, v.index);
        break;
      case StateKind::FiberLength:
        values[i] = model_.getFiberLength(s, v.index);
        break;
    }
  }
}

std::vector<double> StateLayout::getValues(const SimTK::State& s) const {
  std::vector<double> values(variables_.size());
  getValues(s, values.data());
  return values;
}

void StateLayout::setValue(SimTK::State& s, int variable, double value) const {
  const StateVariable& v = variables_[variable];
  switch (v.kind) {
    case StateKind::Value:
      s.updQ()[model_.getCoordinateQIndex(v.index)] = value;
      break;
    case StateKind::Speed:
      s.updU()[model_.getCoordinateUIndex(v.index)] = value;
      break;
    case StateKind::Activation:
      model_.setActivation(s, v.index, value);
      break;
    case StateKind::FiberLength:
      model_.setFiberLength(s, v.index, value);
      break;
  }
}

}  // namespace kinesim
