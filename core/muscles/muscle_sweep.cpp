#include "core/muscles/muscle_sweep.h"

#include <cmath>

#include "core/error.h"
#include "core/kinematics/kinematics.h"
#include "core/muscles/geometry_path.h"

namespace kinesim {

const std::vector<MuscleQuantity>& getAllMuscleQuantities() {
  static const std::vector<MuscleQuantity> all = {
      MuscleQuantity::MomentArm,         MuscleQuantity::MuscleTendonLength,
      MuscleQuantity::FiberLength,       MuscleQuantity::NormalizedFiberLength,
      MuscleQuantity::TendonLength,      MuscleQuantity::ActiveFiberForce,
      MuscleQuantity::PassiveFiberForce, MuscleQuantity::TotalFiberForce,
      MuscleQuantity::TendonForce};
  return all;
}

const char* getMuscleQuantityName(MuscleQuantity q) {
  switch (q) {
    case MuscleQuantity::MomentArm:
      return "MomentArm";
    case MuscleQuantity::MuscleTendonLength:
      return "MuscleTendonLength";
    case MuscleQuantity::FiberLength:
      return "FiberLength";
    case MuscleQuantity::NormalizedFiberLength:
      return "NormalizedFiberLength";
    case MuscleQuantity::TendonLength:
      return "TendonLength";
    case MuscleQuantity::ActiveFiberForce:
      return "ActiveFiberForce";
    case MuscleQuantity::PassiveFiberForce:
      return "PassiveFiberForce";
    case MuscleQuantity::TotalFiberForce:
      return "TotalFiberForce";
    case MuscleQuantity::TendonForce:
      return "TendonForce";
  }
  return "?";
}

const char* getMuscleQuantityTitle(MuscleQuantity q) {
  switch (q) {
    case MuscleQuantity::MomentArm:
      return "Moment arm (m)";
    case MuscleQuantity::MuscleTendonLength:
      return "Muscle-tendon length (m)";
    case MuscleQuantity::FiberLength:
      return "Fiber length (m)";
    case MuscleQuantity::NormalizedFiberLength:
      return "Normalized fiber length";
    case MuscleQuantity::TendonLength:
      return "Tendon length (m)";
    case MuscleQuantity::ActiveFiberForce:
      return "Active fiber force (N)";
    case MuscleQuantity::PassiveFiberForce:
      return "Passive fiber force (N)";
    case MuscleQuantity::TotalFiberForce:
      return "Total fiber force (N)";
    case MuscleQuantity::TendonForce:
      return "Tendon force (N)";
  }
  return "?";
}

bool isKinematicMuscleQuantity(MuscleQuantity q) {
  return q == MuscleQuantity::MomentArm || q == MuscleQuantity::MuscleTendonLength;
}

double MuscleQuantities::get(MuscleQuantity q) const {
  switch (q) {
    case MuscleQuantity::MomentArm:
      return momentArm;
    case MuscleQuantity::MuscleTendonLength:
      return muscleTendonLength;
    case MuscleQuantity::FiberLength:
      return fiberLength;
    case MuscleQuantity::NormalizedFiberLength:
      return normalizedFiberLength;
    case MuscleQuantity::TendonLength:
      return tendonLength;
    case MuscleQuantity::ActiveFiberForce:
      return activeFiberForce;
    case MuscleQuantity::PassiveFiberForce:
      return passiveFiberForce;
    case MuscleQuantity::TotalFiberForce:
      return totalFiberForce;
    case MuscleQuantity::TendonForce:
      return tendonForce;
  }
  return SimTK::NaN;
}

MuscleQuantities calcMuscleQuantities(const Model& model, const SimTK::State& s, int muscle,
                                      int momentArmCoordinate, double activation) {
  const MuscleDescription& md = model.getDescription().muscles[muscle];
  MuscleQuantities out;
  out.muscleTendonLength = calcPathLength(model, s, md.path);
  if (momentArmCoordinate >= 0)
    out.momentArm = calcMomentArm(model, s, md.path, momentArmCoordinate);
  if (!model.isMuscleSimulated(muscle)) {
    out.fiberLength = out.normalizedFiberLength = out.tendonLength = SimTK::NaN;
    out.activeFiberForce = out.passiveFiberForce = out.totalFiberForce = SimTK::NaN;
    out.tendonForce = SimTK::NaN;
    return out;
  }
  const Thelen2003Muscle& m = model.getThelenMuscle(muscle);
  const double L = out.muscleTendonLength;
  const double fiber = m.calcEquilibriumFiberLength(activation, L, 0.0);
  Thelen2003Muscle::Dynamics dyn;
  m.calcDynamics(m.clampActivation(activation), fiber, L, 0.0, dyn);
  out.hasMuscleState = true;
  out.fiberLength = dyn.fiberLength;
  out.normalizedFiberLength = dyn.normFiberLength;
  out.tendonLength = dyn.tendonLength;
  out.activeFiberForce = dyn.activeFiberForce;
  out.passiveFiberForce = dyn.passiveFiberForce;
  out.totalFiberForce = dyn.activeFiberForce + dyn.passiveFiberForce;
  out.tendonForce = dyn.tendonForce;
  return out;
}

Table calcMuscleSweep(const Model& model, const SimTK::State& basePose,
                      const MuscleSweepSettings& settings) {
  const ModelDescription& md = model.getDescription();
  const int c = settings.coordinate;
  if (c < 0 || c >= model.getNumCoordinates())
    throw Error("Muscle sweep: coordinate index " + std::to_string(c) + " is not in model '" +
                model.getName() + "' (it has " + std::to_string(model.getNumCoordinates()) +
                " coordinates).");
  const CoordinateDescription& cd = md.coordinates[c];
  if (md.isDependent(c))
    throw Error("Muscle sweep: coordinate '" + cd.name +
                "' follows a coupler; sweep the coordinate it depends on instead.");
  if (settings.numPoints < 2)
    throw Error("Muscle sweep: at least 2 points are needed (got " +
                std::to_string(settings.numPoints) + ").");
  if (settings.quantities.empty()) throw Error("Muscle sweep: choose at least one quantity.");
  if (settings.muscles.empty()) throw Error("Muscle sweep: choose at least one muscle.");
  const int armCoordinate = settings.momentArmCoordinate >= 0 ? settings.momentArmCoordinate : c;
  if (armCoordinate >= model.getNumCoordinates())
    throw Error("Muscle sweep: moment-arm coordinate index " + std::to_string(armCoordinate) +
                " is not in the model.");
  bool needsForces = false;
  for (MuscleQuantity q : settings.quantities) needsForces |= !isKinematicMuscleQuantity(q);
  std::vector<std::string> labels;
  for (int mu : settings.muscles) {
    if (mu < 0 || mu >= model.getNumMuscles())
      throw Error("Muscle sweep: muscle index " + std::to_string(mu) + " is not in the model.");
    if (needsForces && !model.isMuscleSimulated(mu))
      throw Error("Muscle sweep: muscle '" + md.muscles[mu].name +
                  "' is not simulated (not a force-applying Thelen2003Muscle), so it has no "
                  "fiber or force quantities; plot only its length or moment arm.");
    for (MuscleQuantity q : settings.quantities)
      labels.push_back(md.muscles[mu].name + "." + getMuscleQuantityName(q));
  }

  const double start = std::isnan(settings.start) ? cd.rangeMin : settings.start;
  const double end = std::isnan(settings.end) ? cd.rangeMax : settings.end;
  if (!std::isfinite(start) || !std::isfinite(end))
    throw Error("Muscle sweep: the range of '" + cd.name + "' is not finite.");
  const bool degrees = settings.inDegrees && cd.motionType == MotionType::Rotational;
  const double scale = degrees ? 180.0 / SimTK::Pi : 1.0;

  Table table(labels);
  table.setName(cd.name + " sweep");
  table.setInDegrees(degrees);
  table.reserveRows(settings.numPoints);
  SimTK::State s = basePose;
  std::vector<double> row(labels.size());
  for (int i = 0; i < settings.numPoints; ++i) {
    const double value =
        i == settings.numPoints - 1 ? end : start + (end - start) * i / (settings.numPoints - 1);
    setCoordinateValueRaw(model, s, c, value);
    enforceCouplers(model, s);
    model.getSystem().realize(s, SimTK::Stage::Position);
    size_t k = 0;
    for (int mu : settings.muscles) {
      const MuscleQuantities mq =
          calcMuscleQuantities(model, s, mu, armCoordinate, settings.activation);
      for (MuscleQuantity q : settings.quantities) row[k++] = mq.get(q);
    }
    table.appendRow(value * scale, row);
  }
  return table;
}

}  // namespace kinesim
