// kinesim-cmd info: what a model holds, and how many states it has.
#include <cstdio>
#include <string>

#include "core/model/model.h"
#include "core/model/osim_reader.h"
#include "tools/cmd/commands.h"

namespace kinesim::cmd {

namespace {

std::string describeCoordinateRole(const ModelDescription& m, int c) {
  const CoordinateDescription& cd = m.coordinates[c];
  if (cd.locked) return "locked";
  if (cd.prescribed && cd.prescribedFunction) return "prescribed";
  for (const CouplerDescription& k : m.couplers)
    if (k.enforced && k.dependentCoordinate == c) {
      std::string by;
      for (int i : k.independentCoordinates) by += (by.empty() ? "" : ", ") + m.coordinates[i].name;
      return "coupled to " + by + " (" + k.name + ")";
    }
  if (cd.freeToSatisfyConstraints) return "dependent";
  return "free";
}

}  // namespace

int runInfo(const std::string& modelPath) {
  const auto model = loadModel(modelPath);
  const ModelDescription& m = model->getDescription();
  std::printf("Model: %s (%s, OpenSimDocument %d)\n", m.name.c_str(), modelPath.c_str(),
              m.fileVersion);
  std::printf("\nBodies (%zu):\n", m.bodies.size() - 1);
  for (size_t b = 1; b < m.bodies.size(); ++b)
    std::printf("  %-16s mass %.6g kg, %zu mesh(es)\n", m.bodies[b].name.c_str(), m.bodies[b].mass,
                m.bodies[b].geometry.size());
  std::printf("\nJoints (%zu):\n", m.joints.size());
  for (const JointDescription& j : m.joints) {
    std::string coords;
    for (int c : j.coordinates) coords += " " + m.coordinates[c].name;
    std::printf("  %-16s %-14s %s -> %s  [%s ]\n", j.name.c_str(), getJointTypeName(j.type),
                m.bodies[j.getParentBody()].name.c_str(), m.bodies[j.getChildBody()].name.c_str(),
                coords.c_str());
  }
  int nFree = 0, nLocked = 0, nCoupled = 0;
  std::printf("\nCoordinates (%zu):\n", m.coordinates.size());
  for (size_t c = 0; c < m.coordinates.size(); ++c) {
    const std::string role = describeCoordinateRole(m, static_cast<int>(c));
    nFree += role == "free";
    nLocked += role == "locked";
    nCoupled += role.rfind("coupled", 0) == 0;
    const CoordinateDescription& cd = m.coordinates[c];
    std::printf("  %-18s %-13s %s\n", cd.name.c_str(), getMotionTypeName(cd.motionType),
                role.c_str());
  }
  std::printf("  free: %d, locked: %d, coupled: %d\n", nFree, nLocked, nCoupled);
  std::printf("\nConstraints (%zu):\n", m.couplers.size());
  for (const CouplerDescription& k : m.couplers)
    std::printf("  %-16s %s = f(%s)%s\n", k.name.c_str(),
                m.coordinates[k.dependentCoordinate].name.c_str(),
                m.coordinates[k.independentCoordinates[0]].name.c_str(),
                k.enforced ? "" : " (not enforced)");
  std::printf("\nMarkers (%zu):\n", m.markers.size());
  for (const MarkerDescription& mk : m.markers)
    std::printf("  %-16s on %s\n", mk.name.c_str(), m.bodies[mk.frame.body].name.c_str());
  std::printf("\nMuscles (%zu):\n", m.muscles.size());
  for (const MuscleDescription& mu : m.muscles)
    std::printf("  %-16s %s, max isometric force %.6g N, %zu path points\n", mu.name.c_str(),
                getMuscleModelName(mu.model), mu.maxIsometricForce, mu.path.points.size());
  if (!m.coordinateActuators.empty()) {
    std::printf("\nCoordinate actuators (%zu):\n", m.coordinateActuators.size());
    for (const CoordinateActuatorDescription& a : m.coordinateActuators)
      std::printf("  %-16s on %s\n", a.name.c_str(), m.coordinates[a.coordinate].name.c_str());
  }
  std::printf("\nMeshes: %d of %d found\n", m.getNumMeshesFound(), m.getNumMeshes());
  if (!m.unsupported.empty()) {
    std::printf("Not modelled (%zu):", m.unsupported.size());
    for (const UnsupportedComponent& u : m.unsupported)
      std::printf(" %s '%s';", u.typeName.c_str(), u.name.c_str());
    std::printf("\n");
  }
  std::printf("\nState variables (OpenSim's count: 2 per coordinate + 2 per muscle): %d\n",
              m.getNumOpenSimStateVariables());
  std::printf(
      "Independent states (2 per free coordinate + 2 per muscle): %d (%d free x 2 + %zu x 2)\n",
      m.getNumIndependentStates(), m.getNumFreeCoordinates(), m.muscles.size());
  return 0;
}

}  // namespace kinesim::cmd
