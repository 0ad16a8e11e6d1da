#include "tools/id/force_selection.h"

#include <algorithm>
#include <cctype>
#include <set>

#include "core/error.h"
#include "core/log.h"

namespace kinesim {

namespace {

std::string upper(std::string s) {
  for (char& ch : s) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  return s;
}

// The file's own on/off switch of a ForceSet member (true for types that have
// none in the description).
bool isSwitchedOn(const ModelDescription& m, const std::string& name) {
  for (const MuscleDescription& x : m.muscles)
    if (x.name == name) return x.appliesForce;
  for (const CoordinateActuatorDescription& x : m.coordinateActuators)
    if (x.name == name) return x.appliesForce;
  for (const PathActuatorDescription& x : m.pathActuators)
    if (x.name == name) return x.appliesForce;
  for (const PathSpringDescription& x : m.pathSprings)
    if (x.name == name) return x.appliesForce;
  for (const CoordinateLimitForceDescription& x : m.coordinateLimitForces)
    if (x.name == name) return x.appliesForce;
  return true;
}

}  // namespace

ForceSelection selectForces(const Model& model, const std::vector<std::string>& forcesToExclude) {
  const ModelDescription& m = model.getDescription();
  std::set<std::string> excluded;
  for (const std::string& word : forcesToExclude) {
    const std::string key = upper(word);
    if (key == "ALL") {
      for (const ForceEntry& f : m.forceSet) excluded.insert(f.name);
      continue;
    }
    if (key == "MUSCLES" || key == "ACTUATORS") {
      for (const ForceEntry& f : m.forceSet)
        if (key == "MUSCLES" ? f.isMuscle : f.isActuator) excluded.insert(f.name);
      continue;
    }
    // OpenSim looks a word up as a group name when the ForceSet has groups,
    // and as a force name otherwise; Kinesim accepts either in both cases.
    bool found = false;
    for (const ForceGroup& g : m.forceGroups) {
      if (g.name != word) continue;
      excluded.insert(g.members.begin(), g.members.end());
      found = true;
    }
    for (const ForceEntry& f : m.forceSet) {
      if (f.name != word) continue;
      excluded.insert(f.name);
      found = true;
    }
    if (!found)
      log::warn("forces_to_exclude: model '" + m.name + "' has no force or force group named '" +
                word + "'; nothing excluded for it.");
  }
  ForceSelection out;
  for (const ForceEntry& f : m.forceSet) {
    if (excluded.count(f.name) || !isSwitchedOn(m, f.name)) continue;
    out.included.push_back(f.name);
    if (!model.isForceSimulated(f.name)) out.includedButNotSimulated.push_back(f.name);
  }
  return out;
}

void requireSimulatedForces(const Model& model, const ForceSelection& selection,
                            const std::string& context) {
  if (selection.includedButNotSimulated.empty()) return;
  const ModelDescription& m = model.getDescription();
  bool anyMuscle = false, anyOther = false;
  std::string names;
  for (const std::string& n : selection.includedButNotSimulated) {
    for (const ForceEntry& f : m.forceSet) {
      if (f.name != n) continue;
      (f.isMuscle ? anyMuscle : anyOther) = true;
      names += (names.empty() ? "" : ", ") + n + " (" + f.typeName + ")";
    }
  }
  const std::string how = anyOther ? "<forces_to_exclude>All</forces_to_exclude>"
                                   : "<forces_to_exclude>Muscles</forces_to_exclude>";
  throw Error(context + ": " + std::to_string(selection.includedButNotSimulated.size()) +
              " force(s) of model '" + m.name + "' would be included, but Kinesim does not " +
              "simulate them yet" +
              (anyMuscle ? " (these muscle forces are not simulated yet)" : "") + ": " + names +
              ". Their forces would be silently missing from the result; " + "exclude them with " +
              how + " (or list their names or groups).");
}

void applyForceSelection(const Model& model, const ForceSelection& selection, SimTK::State& s) {
  for (const ForceEntry& f : model.getDescription().forceSet) {
    if (!model.isForceSimulated(f.name)) continue;
    const bool in = std::find(selection.included.begin(), selection.included.end(), f.name) !=
                    selection.included.end();
    model.setForceEnabled(s, f.name, in);
  }
}

}  // namespace kinesim
