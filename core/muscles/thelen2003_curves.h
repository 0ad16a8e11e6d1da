// The normalized curves of OpenSim's Thelen2003Muscle, as free functions so
// the muscle, its tests and the GUI's curve plotter share one definition:
// active and passive force-length, tendon force-strain, the inverted
// force-velocity relation (force -> velocity, with its linear extensions) and
// its Newton inversion (velocity -> force-velocity multiplier).
//
// All functions are pure and allocation-free. Lengths are normalized by the
// optimal fiber length, velocities by max_contraction_velocity * optimal fiber
// length, forces by max_isometric_force. Where OpenSim's arithmetic order
// matters for the last bits it is kept (see the .cpp).
#pragma once

namespace kinesim {

// Tendon toe region: its exponential shape k_toe and the normalized force
// F_toe at which the toe region ends.
constexpr double kThelenTendonToeShape = 3.0;
constexpr double kThelenTendonToeForce = 0.33;

// Active force-length, a Gaussian: exp(-(l - 1)^2 / kShapeActive). Always > 0.
double calcThelenActiveForceLength(double normFiberLength, double kShapeActive);
double calcThelenActiveForceLengthDerivative(double normFiberLength, double kShapeActive);

// Passive force-length: (exp(kShapePassive (l - 1) / fmaxMuscleStrain) - 1) /
// (exp(kShapePassive) - 1) above l = 1, else 0. Equals 1 at 1 + fmaxMuscleStrain.
double calcThelenPassiveForceLength(double normFiberLength, double fmaxMuscleStrain,
                                    double kShapePassive);
double calcThelenPassiveForceLengthDerivative(double normFiberLength, double fmaxMuscleStrain,
                                              double kShapePassive);

// The tendon curve's constants, which depend only on FmaxTendonStrain. The
// exact expressions (Thelen's paper rounds them): toeStrain = 99 e0 E / (166 E
// - 67) with E = exp(3), linearStiffness = 0.67 / (e0 - toeStrain).
struct ThelenTendonCurve {
  double fmaxTendonStrain = 0.04;
  double toeStrain = 0;
  double linearStiffness = 0;
};
ThelenTendonCurve makeThelenTendonCurve(double fmaxTendonStrain);

// Normalized tendon force f_SE at tendon strain (l_T / l_T_slack - 1): zero
// when slack, exponential toe, then linear; value and slope continuous at the
// toe strain, and 1 at fmaxTendonStrain. The derivative is d f_SE / d strain
// (which is also d f_SE / d normalized tendon length).
double calcThelenTendonForce(double tendonStrain, const ThelenTendonCurve& curve);
double calcThelenTendonForceDerivative(double tendonStrain, const ThelenTendonCurve& curve);

// Energy stored in the passive fiber element from l = 1 to normFiberLength,
// in units of max_isometric_force * optimal fiber length (0 below 1), and in
// the tendon from slack to tendonStrain, in units of max_isometric_force *
// tendon slack length. They integrate the curves above.
double calcThelenPassiveFiberEnergy(double normFiberLength, double fmaxMuscleStrain,
                                    double kShapePassive);
double calcThelenTendonEnergy(double tendonStrain, const ThelenTendonCurve& curve);

// Parameters of the force-velocity relation.
struct ThelenForceVelocityCurve {
  double af = 0.25;                     // Af, the shape factor
  double flen = 1.4;                    // Flen, the maximum lengthening force
  double linearExtrapThreshold = 0.95;  // fraction of a f_AL Flen where the
                                        // lengthening branch turns linear
};

// Thelen 2003 eqs. 6-7 solved for the normalized fiber velocity, given the
// clamped activation a, f_AL and the active force product a f_AL f_V. Below
// 0 and above threshold * a f_AL Flen the curve continues as its tangent at
// those points, so it is defined, continuous and strictly increasing for
// every force. Zero at a f_AL; -(0.25 + 0.75 a) at zero force.
double calcThelenNormFiberVelocity(double activation, double activeForceLength, double activeForce,
                                   const ThelenForceVelocityCurve& curve);
// d(normalized fiber velocity) / d(activeForce), same arguments.
double calcThelenNormFiberVelocityDerivative(double activation, double activeForceLength,
                                             double activeForce,
                                             const ThelenForceVelocityCurve& curve);

// The force-velocity multiplier that produces a normalized fiber velocity:
// Newton's method on the active force product, starting at a f_AL (f_V = 1),
// until |velocity residual| < tolerance or maxIterations steps. The result is
// max(0, product / (a f_AL)), so velocities faster than the zero-force
// shortening speed give 0.
struct ThelenForceVelocityInverse {
  double multiplier = 0;  // f_V; NaN when not converged
  bool converged = false;
  int iterations = 0;
  double residual = 0;  // last |velocity residual| checked
};
ThelenForceVelocityInverse calcThelenForceVelocityMultiplier(double activation,
                                                             double activeForceLength,
                                                             double normFiberVelocity,
                                                             double tolerance, int maxIterations,
                                                             const ThelenForceVelocityCurve& curve);

}  // namespace kinesim
