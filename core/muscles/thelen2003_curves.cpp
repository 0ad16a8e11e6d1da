#include "core/muscles/thelen2003_curves.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <SimTKcommon.h>

namespace kinesim {

double calcThelenActiveForceLength(double normFiberLength, double kShapeActive) {
  const double d = normFiberLength - 1;
  return std::exp(-(d * d) / kShapeActive);
}

double calcThelenActiveForceLengthDerivative(double normFiberLength, double kShapeActive) {
  const double d = normFiberLength - 1;
  const double inverseShape = 1 / kShapeActive;
  return -2 * d * inverseShape * std::exp(-(d * d) * inverseShape);
}

double calcThelenPassiveForceLength(double normFiberLength, double fmaxMuscleStrain,
                                    double kShapePassive) {
  if (!(normFiberLength > 1)) return 0;
  return (std::exp(kShapePassive * (normFiberLength - 1) / fmaxMuscleStrain) - 1) /
         (std::exp(kShapePassive) - 1);
}

double calcThelenPassiveForceLengthDerivative(double normFiberLength, double fmaxMuscleStrain,
                                              double kShapePassive) {
  if (!(normFiberLength > 1)) return 0;
  const double inverseStrain = 1 / fmaxMuscleStrain;
  return kShapePassive * inverseStrain *
         std::exp(kShapePassive * (normFiberLength - 1) * inverseStrain) /
         (std::exp(kShapePassive) - 1);
}

ThelenTendonCurve makeThelenTendonCurve(double fmaxTendonStrain) {
  // The toe ends where the exponential reaches F_toe with the slope of the
  // line that passes through (fmaxTendonStrain, 1); solving both conditions
  // gives these closed forms (OpenSim evaluates them in this order).
  const double e3 = std::exp(kThelenTendonToeShape);
  ThelenTendonCurve c;
  c.fmaxTendonStrain = fmaxTendonStrain;
  c.toeStrain = (99 * fmaxTendonStrain * e3) / (166 * e3 - 67);
  c.linearStiffness = 0.67 / (fmaxTendonStrain - c.toeStrain);
  return c;
}

double calcThelenTendonForce(double tendonStrain, const ThelenTendonCurve& curve) {
  if (tendonStrain > curve.toeStrain)
    return curve.linearStiffness * (tendonStrain - curve.toeStrain) + kThelenTendonToeForce;
  if (tendonStrain > 0)
    return (kThelenTendonToeForce / (std::exp(kThelenTendonToeShape) - 1)) *
           (std::exp(kThelenTendonToeShape * tendonStrain / curve.toeStrain) - 1);
  return 0;
}

double calcThelenTendonForceDerivative(double tendonStrain, const ThelenTendonCurve& curve) {
  if (tendonStrain > curve.toeStrain) return curve.linearStiffness;
  if (tendonStrain > 0)
    return (kThelenTendonToeForce / (std::exp(kThelenTendonToeShape) - 1)) *
           (kThelenTendonToeShape / curve.toeStrain) *
           std::exp(kThelenTendonToeShape * tendonStrain / curve.toeStrain);
  return 0;
}

double calcThelenPassiveFiberEnergy(double normFiberLength, double fmaxMuscleStrain,
                                    double kShapePassive) {
  if (!(normFiberLength > 1)) return 0;
  const double x = normFiberLength - 1;
  const double ratio = kShapePassive / fmaxMuscleStrain;
  return ((std::exp(ratio * x) - 1) / ratio - x) / (std::exp(kShapePassive) - 1);
}

double calcThelenTendonEnergy(double tendonStrain, const ThelenTendonCurve& curve) {
  if (!(tendonStrain > 0)) return 0;
  const double k = kThelenTendonToeShape;
  const double scale = kThelenTendonToeForce / (std::exp(k) - 1);
  auto toeEnergy = [&](double strain) {
    return scale * (curve.toeStrain / k * (std::exp(k * strain / curve.toeStrain) - 1) - strain);
  };
  if (tendonStrain <= curve.toeStrain) return toeEnergy(tendonStrain);
  const double beyond = tendonStrain - curve.toeStrain;
  return toeEnergy(curve.toeStrain) + 0.5 * curve.linearStiffness * beyond * beyond +
         kThelenTendonToeForce * beyond;
}

namespace {

// Eq. 6 (velocity) and its slope at the point it is evaluated: the force
// itself inside (0, threshold * a f_AL Flen), else the end of that interval
// the linear extension starts from.
struct VelocityPiece {
  double force0 = 0;  // where eq. 6 is evaluated
  double velocity0 = 0;
  double slope = 0;
  bool linear = false;  // outside the interval: velocity0 + slope (F - force0)
};

VelocityPiece calcVelocityPiece(double a, double fal, double force,
                                const ThelenForceVelocityCurve& c) {
  const double afl = a * fal;
  const double lengtheningAsymptote = afl * c.flen;
  VelocityPiece p;
  bool shortening;
  if (force > 0 && force < lengtheningAsymptote * c.linearExtrapThreshold) {
    p.force0 = force;
    shortening = force <= afl;
  } else {
    p.linear = true;
    shortening = force <= 0;
    p.force0 = shortening ? 0.0 : c.linearExtrapThreshold * lengtheningAsymptote;
  }
  // Eq. 7's denominator b(F) and db/dF, on the shortening or lengthening side.
  double b, db;
  if (shortening) {
    b = afl + p.force0 / c.af;
    db = 1 / c.af;
  } else {
    b = ((2 + 2 / c.af) * (afl * c.flen - p.force0)) / (c.flen - 1);
    db = ((2 + 2 / c.af) * (-1)) / (c.flen - 1);
  }
  const double gain = 0.25 + 0.75 * a;
  p.velocity0 = gain * (p.force0 - afl) / b;
  p.slope = gain / b - (gain * (p.force0 - afl) / (b * b)) * db;
  return p;
}

}  // namespace

double calcThelenNormFiberVelocity(double activation, double activeForceLength, double activeForce,
                                   const ThelenForceVelocityCurve& curve) {
  const VelocityPiece p = calcVelocityPiece(activation, activeForceLength, activeForce, curve);
  return p.linear ? p.velocity0 + p.slope * (activeForce - p.force0) : p.velocity0;
}

double calcThelenNormFiberVelocityDerivative(double activation, double activeForceLength,
                                             double activeForce,
                                             const ThelenForceVelocityCurve& curve) {
  return calcVelocityPiece(activation, activeForceLength, activeForce, curve).slope;
}

ThelenForceVelocityInverse calcThelenForceVelocityMultiplier(
    double activation, double activeForceLength, double normFiberVelocity, double tolerance,
    int maxIterations, const ThelenForceVelocityCurve& curve) {
  ThelenForceVelocityInverse result;
  double force = activation * activeForceLength;  // f_V = 1
  double error = 1;
  int iter = 0;
  // As OpenSim: the residual is checked before each step, and the step taken
  // after a small-enough residual is kept, so the result is one step better.
  while (std::abs(error) >= tolerance && iter < maxIterations) {
    const VelocityPiece p = calcVelocityPiece(activation, activeForceLength, force, curve);
    const double velocity = p.linear ? p.velocity0 + p.slope * (force - p.force0) : p.velocity0;
    error = velocity - normFiberVelocity;
    if (std::abs(p.slope) > SimTK::SignificantReal) force -= error / p.slope;
    ++iter;
  }
  result.iterations = iter;
  result.residual = std::abs(error);
  result.converged = std::abs(error) < tolerance;
  result.multiplier = result.converged ? std::max(0.0, force / (activation * activeForceLength))
                                       : std::numeric_limits<double>::quiet_NaN();
  return result;
}

}  // namespace kinesim
