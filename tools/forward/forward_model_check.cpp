#include "tools/forward/forward_model_check.h"

#include <set>

#include "core/error.h"

namespace kinesim {

namespace {

// Whether a described ForceSet member would apply force (unknown types are
// assumed to).
bool appliesForce(const ModelDescription& m, const std::string& name) {
  for (const MuscleDescription& d : m.muscles)
    if (d.name == name) return d.appliesForce;
  for (const PathSpringDescription& d : m.pathSprings)
    if (d.name == name) return d.appliesForce;
  for (const CoordinateLimitForceDescription& d : m.coordinateLimitForces)
    if (d.name == name) return d.appliesForce;
  for (const CoordinateActuatorDescription& d : m.coordinateActuators)
    if (d.name == name) return d.appliesForce;
  for (const PathActuatorDescription& d : m.pathActuators)
    if (d.name == name) return d.appliesForce;
  return true;
}

}  // namespace

std::string findForwardDynamicsProblems(const Model& model) {
  const ModelDescription& m = model.getDescription();
  std::string problems;
  std::set<std::string> reported;
  auto add = [&](const std::string& name, const std::string& line) {
    if (!reported.insert(name).second) return;
    problems += (problems.empty() ? "" : "\n") + line;
  };
  for (int mu = 0; mu < model.getNumMuscles(); ++mu)
    if (!model.isMuscleSimulated(mu))
      add(m.muscles[mu].name, "  the muscle '" + m.muscles[mu].name + "' (" +
                                  getMuscleModelName(m.muscles[mu].model) +
                                  ") is not simulated by Kinesim yet");
  for (const ForceEntry& f : m.forceSet)
    if (!model.isForceSimulated(f.name) && appliesForce(m, f.name))
      add(f.name, "  the force '" + f.name + "' (" + f.typeName + ") is not simulated by Kinesim");
  for (const UnsupportedComponent& u : m.unsupported)
    if (u.affectsDynamics)
      add(u.name, "  " + formatLocation(m.sourcePath, u.xmlLine) + ": <" + u.typeName + "> '" +
                      u.name + "' is not modelled by Kinesim");
  return problems;
}

void checkModelForForwardDynamics(const Model& model) {
  const std::string problems = findForwardDynamicsProblems(model);
  if (problems.empty()) return;
  throw Error(model.getDescription().sourcePath +
              ": forward dynamics would leave out parts of this model that change its motion:\n" +
              problems +
              "\nRemove them from the model (or set appliesForce to false) to simulate the rest.");
}

}  // namespace kinesim
