// Muscle quantities against a coordinate swept through a range, as OpenSim's
// plotter draws them: the model is posed at each value of one coordinate
// (every other coordinate held at a base pose, dependent coordinates
// following their couplers) and, for each chosen muscle, the path's length
// and moment arm are computed; the fiber and force quantities come from the
// muscle in static equilibrium with its tendon at a chosen activation (the
// fiber length where fiber and tendon forces balance with the path at rest,
// Thelen2003Muscle::calcEquilibriumFiberLength with zero path speed).
#pragma once

#include <string>
#include <vector>

#include <Simbody.h>

#include "core/io/table.h"
#include "core/model/model.h"

namespace kinesim {

enum class MuscleQuantity {
  MomentArm,              // m (about momentArmCoordinate), OpenSim's moment arm
  MuscleTendonLength,     // m, the path length
  FiberLength,            // m
  NormalizedFiberLength,  // fiber length / optimal fiber length
  TendonLength,           // m
  ActiveFiberForce,       // N, a f_AL f_V F_o (f_V = 1 at rest)
  PassiveFiberForce,      // N, f_PE F_o
  TotalFiberForce,        // N, active + passive
  TendonForce,            // N, the tension along the path
};
// All of them, in the order above.
const std::vector<MuscleQuantity>& getAllMuscleQuantities();
// "MomentArm", "MuscleTendonLength", "FiberLength", "NormalizedFiberLength",
// "TendonLength", "ActiveFiberForce", "PassiveFiberForce", "TotalFiberForce",
// "TendonForce" (the names used in table labels).
const char* getMuscleQuantityName(MuscleQuantity q);
// Human-readable, with the unit: "Moment arm (m)", ...
const char* getMuscleQuantityTitle(MuscleQuantity q);
// Only the lengths and moment arm are kinematic; the others need a simulated
// (force-applying Thelen2003) muscle.
bool isKinematicMuscleQuantity(MuscleQuantity q);

// Every quantity of one muscle at one pose. The state must be realized to
// Position. Kinematic values are always filled; the others only when the
// muscle is simulated (`hasMuscleState`), else they are NaN.
struct MuscleQuantities {
  double momentArm = 0;
  double muscleTendonLength = 0;
  double fiberLength = 0;
  double normalizedFiberLength = 0;
  double tendonLength = 0;
  double activeFiberForce = 0;
  double passiveFiberForce = 0;
  double totalFiberForce = 0;
  double tendonForce = 0;
  bool hasMuscleState = false;
  double get(MuscleQuantity q) const;
};
// Throws kinesim::Error (naming the muscle) if the equilibrium cannot be
// found. momentArmCoordinate < 0 leaves momentArm at 0.
MuscleQuantities calcMuscleQuantities(const Model& model, const SimTK::State& s, int muscle,
                                      int momentArmCoordinate, double activation);

struct MuscleSweepSettings {
  int coordinate = -1;  // model coordinate index, the one swept
  // The range, in the coordinate's internal units (rad or m). NaN: the
  // coordinate's range_min / range_max.
  double start = SimTK::NaN;
  double end = SimTK::NaN;
  int numPoints = 100;                     // >= 2, evenly spaced, both ends included
  std::vector<int> muscles;                // model muscle indices
  std::vector<MuscleQuantity> quantities;  // at least one
  // The coordinate moment arms are about; -1: the swept one.
  int momentArmCoordinate = -1;
  // Clamped by the muscle model to [minimum_activation, 1].
  double activation = 1.0;
  // The swept values of a rotational coordinate as degrees in the table's
  // first (time) column; quantities are in SI whatever this says.
  bool inDegrees = true;
};

// One row per swept value: the first ("time") column holds the coordinate's
// value (degrees if settings.inDegrees and the coordinate is rotational;
// metadata inDegrees says which), then one column per muscle and quantity,
// labelled "<muscle>.<QuantityName>", muscles outer, quantities inner. The
// table's name is "<coordinate> sweep". `basePose` supplies every other
// coordinate and is not changed. Throws kinesim::Error for a bad coordinate
// or muscle index, fewer than 2 points, an empty quantity list, a coordinate
// that a coupler drives (sweep its independent coordinate instead), a
// force quantity of a muscle that is not simulated, or a failed equilibrium.
Table calcMuscleSweep(const Model& model, const SimTK::State& basePose,
                      const MuscleSweepSettings& settings);

}  // namespace kinesim
