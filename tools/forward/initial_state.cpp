#include "tools/forward/initial_state.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/io/xml.h"
#include "core/log.h"
#include "core/muscles/geometry_path.h"

namespace kinesim {

namespace {

int findLabel(const std::vector<std::string>& labels, const std::string& label) {
  const auto it = std::find(labels.begin(), labels.end(), label);
  return it == labels.end() ? -1 : static_cast<int>(it - labels.begin());
}

// Lists names compactly for one message line.
std::string listNames(const std::vector<std::string>& names, size_t limit = 12) {
  std::string out;
  for (size_t i = 0; i < names.size() && i < limit; ++i) out += (i ? ", " : "") + names[i];
  if (names.size() > limit) out += ", ... (" + std::to_string(names.size() - limit) + " more)";
  return out;
}

}  // namespace

int findStateColumn(const std::vector<std::string>& labels, const std::string& statePath) {
  int found = findLabel(labels, statePath);
  if (found >= 0) return found;
  // Ever shorter suffixes: drop everything up to the next '/'.
  std::string suffix = statePath;
  for (size_t slash = suffix.find('/'); found < 0 && slash != std::string::npos;
       slash = suffix.find('/')) {
    suffix = suffix.substr(slash + 1);
    found = findLabel(labels, suffix);
  }
  if (found >= 0) return found;
  // Pre-4.0 names.
  const size_t back = statePath.rfind('/');
  const std::string prefix = statePath.substr(0, back == std::string::npos ? 0 : back);
  const std::string last = back == std::string::npos ? statePath : statePath.substr(back + 1);
  found = findLabel(labels, last);
  if (found >= 0) return found;
  const std::string owner =
      prefix.substr(prefix.rfind('/') == std::string::npos ? 0 : prefix.rfind('/') + 1);
  if (last == "value") return findLabel(labels, owner);
  if (last == "speed") return findLabel(labels, owner + "_u");
  return findLabel(labels, owner + "." + last);
}

StateColumnMatch matchStateColumns(const StateLayout& layout,
                                   const std::vector<std::string>& labels) {
  StateColumnMatch match;
  std::vector<char> used(labels.size(), 0);
  for (const StateVariable& v : layout.getVariables()) {
    const int col = findStateColumn(labels, v.path);
    match.column.push_back(col);
    if (col >= 0) used[col] = 1;
  }
  for (size_t i = 0; i < labels.size(); ++i)
    if (!used[i]) match.extraColumns.push_back(labels[i]);
  return match;
}

void equilibrateFiberLengths(const Model& model, SimTK::State& s, const std::vector<int>& muscles) {
  const ModelDescription& m = model.getDescription();
  std::string firstError;
  for (int mu : muscles) {
    if (!model.isMuscleSimulated(mu) || !m.muscles[mu].appliesForce) continue;
    model.getSystem().realize(s, SimTK::Stage::Velocity);
    const GeometryPathDescription& path = m.muscles[mu].path;
    const double length = calcPathLength(model, s, path);
    const double speed = calcPathLengtheningSpeed(model, s, path);
    try {
      Thelen2003Muscle::Equilibrium info;
      const double lM = model.getThelenMuscle(mu).calcEquilibriumFiberLength(
          model.getActivation(s, mu), length, speed, &info);
      if (info.atMinimumFiberLength)
        log::warn(model.getThelenMuscle(mu).formatMinimumFiberLengthWarning(lM));
      model.setFiberLength(s, mu, lM);
    } catch (const Error& e) {
      if (firstError.empty()) firstError = e.what();
    }
  }
  if (!firstError.empty()) throw Error(firstError);
}

InitialState makeInitialState(const Model& model, const StateLayout& layout, const Table* states,
                              const std::string& statesPath, double initialTime, bool equilibrate) {
  const ModelDescription& m = model.getDescription();
  InitialState init;
  init.state = model.getDefaultState();
  init.time = initialTime;
  std::vector<int> musclesToEquilibrate;
  if (states) {
    if (states->isInDegrees())
      throw Error(statesPath +
                  ": the initial states are in degrees (inDegrees=yes); forward dynamics needs "
                  "a states file in radians, such as a forward or CMC *_states.sto.");
    if (states->getNumRows() == 0)
      throw Error(statesPath + ": the initial states file has no rows.");
    const StateColumnMatch match = matchStateColumns(layout, states->getLabels());
    // OpenSim's rule: the last row at or before the initial time, or the
    // first row; its time becomes the initial time. No interpolation.
    init.row = states->findLastRowAtOrBefore(initialTime);
    init.time = states->getTime(init.row);
    if (init.time != initialTime)
      log::info(statesPath + ": starting from the row at t = " + xml::formatNumber(init.time) +
                " s (initial_time " + xml::formatNumber(initialTime) +
                " s); the initial time becomes " + xml::formatNumber(init.time) + " s.");
    std::vector<std::string> missing;
    for (int i = 0; i < layout.getNumStateVariables(); ++i) {
      const StateVariable& v = layout.getVariable(i);
      const int col = match.column[i];
      if (col < 0) {
        const bool fiber = v.kind == StateKind::FiberLength;
        if (fiber) musclesToEquilibrate.push_back(v.index);
        missing.push_back(v.path + (fiber ? " (equilibrium)" : ""));
        continue;
      }
      const double value = states->getValue(init.row, col);
      if (!std::isfinite(value))
        throw Error(statesPath + ": column '" + states->getLabels()[col] + "' (state " + v.path +
                    ") is " + xml::formatNumber(value) + " at t = " + xml::formatNumber(init.time) +
                    " s; initial states must be finite.");
      if (v.kind == StateKind::Value && m.coordinates[v.index].locked) {
        const double lockValue = m.coordinates[v.index].defaultValue;
        if (value != lockValue)
          log::warn(statesPath + ": " + m.coordinates[v.index].name + " is locked at " +
                    xml::formatNumber(lockValue) + "; the file's " + xml::formatNumber(value) +
                    " is not used.");
        continue;
      }
      if (v.kind == StateKind::Speed && m.coordinates[v.index].locked) continue;
      layout.setValue(init.state, i, value);
    }
    if (!missing.empty())
      log::warn(statesPath + ": no column for " + std::to_string(missing.size()) + " of " +
                std::to_string(layout.getNumStateVariables()) +
                " state variables; coordinates and activations keep the model's defaults, "
                "fiber lengths get their equilibrium (OpenSim would use default_fiber_length): " +
                listNames(missing));
    if (!match.extraColumns.empty())
      log::warn(statesPath + ": " + std::to_string(match.extraColumns.size()) +
                " column(s) name no state variable of the model and are ignored: " +
                listNames(match.extraColumns));
  }
  init.state.setTime(init.time);
  if (equilibrate) {
    musclesToEquilibrate.clear();
    for (int mu = 0; mu < model.getNumMuscles(); ++mu) musclesToEquilibrate.push_back(mu);
  }
  if (!musclesToEquilibrate.empty())
    equilibrateFiberLengths(model, init.state, musclesToEquilibrate);
  return init;
}

}  // namespace kinesim
