// OpenSim's Thelen2003Muscle as a pure component: no Simbody state, no
// allocation after construction. The force element that owns it keeps the
// two states (activation a and fiber length l_M) and, in every derivative
// evaluation, calls
//
//   muscle.calcDynamics(a, l_M, pathLength, pathSpeed, dyn);   // one pass
//   adot = muscle.calcActivationDerivative(excitation, a);
//   ldot = dyn.fiberVelocity;           // the fiber_length derivative
//   tension along the path = dyn.tendonForce;
//
// (both derivatives are 0 when the muscle does not apply force, as OpenSim
// does). Initial fiber lengths come from calcEquilibriumFiberLength (OpenSim's
// computeInitialFiberEquilibrium). Formulas: docs in
// ../shared/docs/opensim-reference.md section 2; the curves live in
// thelen2003_curves.h.
#pragma once

#include <string>

#include "core/model/model_description.h"
#include "core/muscles/thelen2003_curves.h"

namespace kinesim {

class Thelen2003Muscle {
 public:
  // Checks the properties as OpenSim does when it finalizes the muscle and
  // throws kinesim::Error naming the muscle and the property otherwise.
  // Only the muscle's own numbers are kept; `muscle` may go away.
  explicit Thelen2003Muscle(const MuscleDescription& muscle);

  // Everything OpenSim reports about a muscle at a state (its MuscleLengthInfo,
  // FiberVelocityInfo and MuscleDynamicsInfo). SI units; "norm" values are
  // normalized as in thelen2003_curves.h.
  struct Dynamics {
    double activation = 0;  // clamped to [minimum_activation, 1]; what the force uses

    // Lengths. fiberLength is the state clamped to the minimum fiber length.
    double fiberLength = 0;
    double normFiberLength = 0;
    double fiberLengthAlongTendon = 0;
    double pennationAngle = 0;
    double cosPennationAngle = 1;
    double sinPennationAngle = 0;
    double tendonLength = 0;
    double normTendonLength = 0;
    double tendonStrain = 0;

    // Curve values: f_AL, f_PE, f_SE (= normTendonForce) and f_V.
    double activeForceLengthMultiplier = 0;
    double passiveForceMultiplier = 0;
    double tendonForceMultiplier = 0;
    double forceVelocityMultiplier = 0;

    // Velocities. fiberVelocity is d(fiber_length state)/dt.
    double fiberVelocity = 0;
    double normFiberVelocity = 0;
    double fiberVelocityAlongTendon = 0;
    double pennationAngularVelocity = 0;
    double tendonVelocity = 0;
    double normTendonVelocity = 0;

    // Forces (N). tendonForce is the tension applied along the path.
    double tendonForce = 0;
    double normTendonForce = 0;
    double fiberForce = 0;
    double fiberForceAlongTendon = 0;
    double normFiberForce = 0;
    double activeFiberForce = 0;
    double passiveFiberForce = 0;
    double activeFiberForceAlongTendon = 0;
    double passiveFiberForceAlongTendon = 0;

    // Stiffnesses (N/m): d(fiber force)/d(fiber length), the same along the
    // tendon, d(tendon force)/d(tendon length), and the two in series. As in
    // OpenSim they can be NaN in degenerate states (an unpennated fiber of
    // zero length that lengthens; both stiffnesses 0 for the series value);
    // the dynamics never use them.
    double fiberStiffness = 0;
    double fiberStiffnessAlongTendon = 0;
    double tendonStiffness = 0;
    double muscleStiffness = 0;

    // Powers (W), OpenSim's signs: fiberActivePower = -active force * fiber
    // velocity, fiberPassivePower = -passive force * fiber velocity,
    // tendonPower = -tendon force * tendon velocity, musclePower = -tendon
    // force * muscle-tendon speed.
    double fiberActivePower = 0;
    double fiberPassivePower = 0;
    double tendonPower = 0;
    double musclePower = 0;

    // The fiber-length state is at or below the minimum fiber length and
    // would shorten further: its velocity is held at 0 (f_V = 1), the tendon
    // takes all of the path's speed, and the fiber reports no active or total
    // force and no stiffness (the tendon force still acts).
    bool fiberClamped = false;
  };

  // OpenSim's muscle potential energies (J).
  struct PotentialEnergy {
    double fiber = 0;
    double tendon = 0;
    double muscle = 0;  // fiber + tendon
  };

  // What calcEquilibriumFiberLength found.
  struct Equilibrium {
    double fiberLength = 0;
    double tendonForce = 0;   // f_SE F_o at the solution (N)
    double passiveForce = 0;  // f_PE F_o at the solution (N)
    double error = 0;         // the force error (N) the loop stopped on
    double tolerance = 0;     // max(1e-8 F_o, 10 SignificantReal) (N)
    int iterations = 0;
    // The force-velocity multiplier and the estimated fiber velocity (m/s)
    // that the last force error was computed with.
    double forceVelocityMultiplier = 1;
    double fiberVelocity = 0;
    // Did not converge but reached the minimum fiber length: fiberLength is
    // the minimum. OpenSim accepts this with a warning (see
    // formatMinimumFiberLengthWarning).
    bool atMinimumFiberLength = false;
  };

  const std::string& getName() const { return name_; }
  double getMaxIsometricForce() const { return maxIsometricForce_; }
  double getOptimalFiberLength() const { return optimalFiberLength_; }
  double getTendonSlackLength() const { return tendonSlackLength_; }
  double getPennationAngleAtOptimal() const { return pennationAngleAtOptimal_; }
  double getMaxContractionVelocity() const { return maxContractionVelocity_; }
  const ThelenParameters& getParameters() const { return parameters_; }
  const ThelenTendonCurve& getTendonCurve() const { return tendonCurve_; }
  const ThelenForceVelocityCurve& getForceVelocityCurve() const { return forceVelocityCurve_; }
  double getMinimumActivation() const { return parameters_.minimumActivation; }
  double getMaximumPennationAngle() const { return parameters_.maximumPennationAngle; }
  // Constant-thickness pennation: h = l_o sin(phi_o), the minimum fiber
  // length h / sin(phi_max) (0.01 l_o if phi_max is 0; 0 for unpennated
  // muscles, since h = 0), and that length along the tendon.
  double getParallelogramHeight() const { return parallelogramHeight_; }
  double getMinimumFiberLength() const { return minimumFiberLength_; }
  double getMinimumFiberLengthAlongTendon() const { return minimumFiberLengthAlongTendon_; }

  // --- Activation ---------------------------------------------------------
  double clampActivation(double activation) const;
  // First-order dynamics with OpenSim's activation-dependent time constants.
  // The excitation is used as given (not clamped); the activation is clamped
  // to [minimum_activation, 1], so with zero excitation the state keeps
  // falling below the minimum while the force uses the minimum.
  double calcActivationDerivative(double excitation, double activation) const;

  // --- Pennation (constant thickness) -------------------------------------
  double clampFiberLength(double fiberLength) const;
  // Of a fiber length: 0 for unpennated muscles, else asin(h / l), capped at
  // the maximum pennation angle (reached at or below the minimum length).
  double calcPennationAngle(double fiberLength) const;
  // The fiber length that spans mtLength - tendonLength along the tendon, or
  // the minimum fiber length if that span is below the minimum.
  double calcFiberLength(double mtLength, double tendonLength) const;

  // --- The muscle at a state ----------------------------------------------
  // The equilibrium model: the fiber length state fixes the tendon length and
  // so the tendon force; the fiber velocity is whatever makes
  // (a f_AL f_V + f_PE) cos(phi) = f_SE. Allocation-free, no exceptions.
  void calcDynamics(double activation, double fiberLength, double mtLength, double mtSpeed,
                    Dynamics& out) const;

  // As OpenSim reports them. OpenSim passes the clamped fiber length in
  // metres to a function expecting a normalized length, so its fiber energy
  // is the passive curve's energy at l_M / 1 m (0 for fibers shorter than
  // 1 m); kept for identical output. calcThelenPassiveFiberEnergy gives the
  // true energy.
  void calcPotentialEnergy(double fiberLength, double mtLength, PotentialEnergy& out) const;

  // --- Initial equilibrium -------------------------------------------------
  // OpenSim's computeInitialFiberEquilibrium: the fiber length at which fiber
  // and tendon forces balance for this activation and path length, sharing
  // the path speed between fiber and tendon by their stiffnesses. The
  // activation is clamped to [minimum_activation, 1] first (OpenSim reads it
  // through Muscle::getActivation, which reports the clamped value). Newton
  // with step halving, at most maxIterations (OpenSim: 20) steps, tolerance
  // max(1e-8 F_o, 10 SignificantReal) N. If it does not converge at the
  // minimum fiber length, returns that length with atMinimumFiberLength set
  // (pass `info` to see it; OpenSim logs formatMinimumFiberLengthWarning);
  // otherwise throws kinesim::Error naming the muscle and the failure.
  // Allocation-free unless it throws.
  double calcEquilibriumFiberLength(double activation, double mtLength, double mtSpeed,
                                    Equilibrium* info = nullptr, int maxIterations = 20) const;

  // OpenSim's warning text for an equilibrium at the minimum fiber length.
  std::string formatMinimumFiberLengthWarning(double fiberLength) const;

 private:
  std::string name_;
  double maxIsometricForce_;
  double optimalFiberLength_;
  double tendonSlackLength_;
  double pennationAngleAtOptimal_;
  double maxContractionVelocity_;
  ThelenParameters parameters_;
  ThelenTendonCurve tendonCurve_;
  ThelenForceVelocityCurve forceVelocityCurve_;
  double parallelogramHeight_;
  double maximumSinPennation_;
  double minimumFiberLength_;
  double minimumFiberLengthAlongTendon_;
};

}  // namespace kinesim
