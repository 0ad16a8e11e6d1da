#include "core/muscles/thelen2003_muscle.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/io/xml.h"

namespace kinesim {

namespace {

void require(bool ok, const MuscleDescription& m, const std::string& what) {
  if (!ok) throw Error("Thelen2003Muscle '" + m.name + "': " + what);
}

std::string valueText(double value) { return " (it is " + xml::formatNumber(value) + ")"; }

// OpenSim's checks when it finalizes the muscle and its activation and
// pennation subcomponents, plus the positive lengths and speed the formulas
// divide by.
void checkProperties(const MuscleDescription& m) {
  const ThelenParameters& t = m.thelen;
  require(m.model == MuscleModel::Thelen2003, m,
          std::string("is a ") + getMuscleModelName(m.model) + ", not a Thelen2003Muscle.");
  require(!m.ignoreTendonCompliance && !m.ignoreActivationDynamics, m,
          "ignore_tendon_compliance and ignore_activation_dynamics are not supported (as in "
          "OpenSim); set them to false.");
  require(m.optimalFiberLength > 0, m,
          "optimal_fiber_length must be greater than zero" + valueText(m.optimalFiberLength));
  require(m.tendonSlackLength > 0, m,
          "tendon_slack_length must be greater than zero" + valueText(m.tendonSlackLength));
  require(
      m.maxContractionVelocity > 0, m,
      "max_contraction_velocity must be greater than zero" + valueText(m.maxContractionVelocity));
  require(m.pennationAngleAtOptimal >= 0 &&
              m.pennationAngleAtOptimal <= SimTK::Pi / 2 - SimTK::SignificantReal,
          m,
          "pennation_angle_at_optimal must be in [0, pi/2)" + valueText(m.pennationAngleAtOptimal));
  require(t.maximumPennationAngle >= 0 && t.maximumPennationAngle <= SimTK::Pi / 2, m,
          "maximum_pennation_angle must be in [0, pi/2]" + valueText(t.maximumPennationAngle));
  require(t.fmaxTendonStrain > 0, m,
          "FmaxTendonStrain must be greater than zero" + valueText(t.fmaxTendonStrain));
  require(t.fmaxMuscleStrain > 0, m,
          "FmaxMuscleStrain must be greater than zero" + valueText(t.fmaxMuscleStrain));
  require(t.kShapeActive > 0, m,
          "KshapeActive must be greater than zero" + valueText(t.kShapeActive));
  require(t.kShapePassive > 0, m,
          "KshapePassive must be greater than zero" + valueText(t.kShapePassive));
  require(t.af > 0, m, "Af must be greater than zero" + valueText(t.af));
  require(t.flen > 1, m, "Flen must be greater than 1" + valueText(t.flen));
  require(t.fvLinearExtrapThreshold > 1 / t.flen, m,
          "fv_linear_extrap_threshold must be greater than 1/Flen" +
              valueText(t.fvLinearExtrapThreshold));
  require(
      t.activationTimeConstant >= SimTK::SignificantReal, m,
      "activation_time_constant must be greater than zero" + valueText(t.activationTimeConstant));
  require(t.deactivationTimeConstant >= SimTK::SignificantReal, m,
          "deactivation_time_constant must be greater than zero" +
              valueText(t.deactivationTimeConstant));
  require(t.minimumActivation >= 0.01 && t.minimumActivation <= 1 - SimTK::SignificantReal, m,
          "minimum_activation must be in [0.01, 1)" + valueText(t.minimumActivation));
  require(m.minControl >= t.minimumActivation, m,
          "min_control " + xml::formatNumber(m.minControl) + " is below minimum_activation " +
              xml::formatNumber(t.minimumActivation) + "; raise min_control.");
}

}  // namespace

Thelen2003Muscle::Thelen2003Muscle(const MuscleDescription& m) {
  checkProperties(m);
  name_ = m.name;
  maxIsometricForce_ = m.maxIsometricForce;
  optimalFiberLength_ = m.optimalFiberLength;
  tendonSlackLength_ = m.tendonSlackLength;
  pennationAngleAtOptimal_ = m.pennationAngleAtOptimal;
  maxContractionVelocity_ = m.maxContractionVelocity;
  parameters_ = m.thelen;
  tendonCurve_ = makeThelenTendonCurve(parameters_.fmaxTendonStrain);
  forceVelocityCurve_.af = parameters_.af;
  forceVelocityCurve_.flen = parameters_.flen;
  forceVelocityCurve_.linearExtrapThreshold = parameters_.fvLinearExtrapThreshold;

  parallelogramHeight_ = optimalFiberLength_ * std::sin(pennationAngleAtOptimal_);
  maximumSinPennation_ = std::sin(parameters_.maximumPennationAngle);
  // OpenSim documents 1% of l_o for straight fibers but only uses it when the
  // maximum pennation angle is 0; an unpennated muscle has h = 0 and so a
  // minimum length of 0.
  minimumFiberLength_ = parameters_.maximumPennationAngle > SimTK::SignificantReal
                            ? parallelogramHeight_ / maximumSinPennation_
                            : optimalFiberLength_ * 0.01;
  minimumFiberLengthAlongTendon_ =
      minimumFiberLength_ * std::cos(parameters_.maximumPennationAngle);
}

double Thelen2003Muscle::clampActivation(double activation) const {
  return SimTK::clamp(parameters_.minimumActivation, activation, 1.0);
}

double Thelen2003Muscle::calcActivationDerivative(double excitation, double activation) const {
  const double a = clampActivation(activation);
  // Faster activation and slower deactivation at high activation (Thelen
  // 2003 eq. 1-2 as OpenSim writes them).
  const double tau = excitation > a ? parameters_.activationTimeConstant * (0.5 + 1.5 * a)
                                    : parameters_.deactivationTimeConstant / (0.5 + 1.5 * a);
  return (excitation - a) / tau;
}

double Thelen2003Muscle::clampFiberLength(double fiberLength) const {
  return std::max(minimumFiberLength_, fiberLength);
}

double Thelen2003Muscle::calcPennationAngle(double fiberLength) const {
  if (!(pennationAngleAtOptimal_ > SimTK::Eps)) return 0;
  if (!(fiberLength > minimumFiberLength_)) return parameters_.maximumPennationAngle;
  const double sinPhi = parallelogramHeight_ / fiberLength;
  return sinPhi < maximumSinPennation_ ? std::asin(sinPhi) : parameters_.maximumPennationAngle;
}

double Thelen2003Muscle::calcFiberLength(double mtLength, double tendonLength) const {
  const double alongTendon = mtLength - tendonLength;
  if (!(alongTendon >= minimumFiberLengthAlongTendon_)) return minimumFiberLength_;
  return std::sqrt(parallelogramHeight_ * parallelogramHeight_ + alongTendon * alongTendon);
}

void Thelen2003Muscle::calcDynamics(double activation, double fiberLengthState, double mtLength,
                                    double mtSpeed, Dynamics& d) const {
  const double lo = optimalFiberLength_;
  const double fo = maxIsometricForce_;
  const ThelenParameters& t = parameters_;
  const double a = clampActivation(activation);
  d.activation = a;

  // Positions.
  const double lce = clampFiberLength(fiberLengthState);
  d.fiberLength = lce;
  d.normFiberLength = lce / lo;
  d.pennationAngle = calcPennationAngle(lce);
  const double cosPhi = std::cos(d.pennationAngle);
  const double sinPhi = std::sin(d.pennationAngle);
  d.cosPennationAngle = cosPhi;
  d.sinPennationAngle = sinPhi;
  d.fiberLengthAlongTendon = lce * cosPhi;
  d.tendonLength = mtLength - lce * cosPhi;
  d.normTendonLength = d.tendonLength / tendonSlackLength_;
  d.tendonStrain = d.normTendonLength - 1.0;
  const double fal = calcThelenActiveForceLength(d.normFiberLength, t.kShapeActive);
  const double fpe =
      calcThelenPassiveForceLength(d.normFiberLength, t.fmaxMuscleStrain, t.kShapePassive);
  const double fse = calcThelenTendonForce(d.tendonStrain, tendonCurve_);
  d.activeForceLengthMultiplier = fal;
  d.passiveForceMultiplier = fpe;
  d.tendonForceMultiplier = fse;

  // Velocities: the fiber moves at the speed that balances fiber and tendon.
  // cos(phi) > 0 because phi is capped at the maximum pennation angle.
  const double activeForce = fse / cosPhi - fpe;  // a f_AL f_V
  double fv = activeForce / (a * fal);
  double vN = calcThelenNormFiberVelocity(a, fal, activeForce, forceVelocityCurve_);
  double v = vN * maxContractionVelocity_ * lo;
  double phiDot =
      pennationAngleAtOptimal_ > SimTK::Eps ? -(v / lce) * std::tan(d.pennationAngle) : 0.0;
  double vAlongTendon = v * cosPhi - lce * sinPhi * phiDot;
  double vTendon = mtSpeed - v * cosPhi + lce * sinPhi * phiDot;
  // A fiber at its minimum length may not shorten further: hold it there
  // and let the tendon take the path's motion (OpenSim's isFiberStateClamped,
  // tested on the unclamped state).
  d.fiberClamped = fiberLengthState <= minimumFiberLength_ && vN <= 0;
  if (d.fiberClamped) {
    v = vN = vAlongTendon = phiDot = 0;
    vTendon = mtSpeed;
    fv = 1.0;
  }
  d.forceVelocityMultiplier = fv;
  d.fiberVelocity = v;
  d.normFiberVelocity = vN;
  d.fiberVelocityAlongTendon = vAlongTendon;
  d.pennationAngularVelocity = phiDot;
  d.tendonVelocity = vTendon;
  d.normTendonVelocity = vTendon / tendonSlackLength_;

  // Forces and stiffnesses; a clamped fiber reports none of its own.
  double activeFiberForce = 0, fiberForce = 0, fiberStiffness = 0, fiberStiffnessAT = 0;
  double tendonStiffness = 0, muscleStiffness = 0;
  if (!d.fiberClamped) {
    activeFiberForce = (a * fal * fv) * fo;
    fiberForce = (a * fal * fv + fpe) * fo;
    const double dfal = calcThelenActiveForceLengthDerivative(d.normFiberLength, t.kShapeActive);
    const double dfpe = calcThelenPassiveForceLengthDerivative(d.normFiberLength,
                                                               t.fmaxMuscleStrain, t.kShapePassive);
    fiberStiffness = ((a * fv) * dfal + dfpe) * fo * (1 / lo);
    // d(F_M cos phi)/d l_M with h = l_M sin phi constant; times cos phi gives
    // the stiffness along the tendon for this pennation model.
    const double h2 = parallelogramHeight_ * parallelogramHeight_;
    const double dCosPhi = h2 / (lce * lce * lce * std::sqrt(1 - h2 / (lce * lce)));
    fiberStiffnessAT = (fiberStiffness * cosPhi + fiberForce * dCosPhi) * cosPhi;
    tendonStiffness =
        calcThelenTendonForceDerivative(d.tendonStrain, tendonCurve_) * (fo / tendonSlackLength_);
    muscleStiffness = (fiberStiffnessAT * tendonStiffness) / (fiberStiffnessAT + tendonStiffness);
  }
  d.tendonForce = fse * fo;
  d.normTendonForce = fse;
  d.fiberForce = fiberForce;
  d.fiberForceAlongTendon = fiberForce * cosPhi;
  d.normFiberForce = fiberForce / fo;
  d.activeFiberForce = activeFiberForce;
  d.passiveFiberForce = fpe * fo;
  d.activeFiberForceAlongTendon = activeFiberForce * cosPhi;
  d.passiveFiberForceAlongTendon = fpe * fo * cosPhi;
  d.fiberStiffness = fiberStiffness;
  d.fiberStiffnessAlongTendon = fiberStiffnessAT;
  d.tendonStiffness = tendonStiffness;
  d.muscleStiffness = muscleStiffness;

  d.fiberActivePower = -activeFiberForce * v;
  d.fiberPassivePower = -(fpe * fo * v);
  d.tendonPower = -(fse * fo * vTendon);
  d.musclePower = -(d.tendonForce * mtSpeed);
}

void Thelen2003Muscle::calcPotentialEnergy(double fiberLength, double mtLength,
                                           PotentialEnergy& out) const {
  const double lce = clampFiberLength(fiberLength);
  const double strain =
      (mtLength - lce * std::cos(calcPennationAngle(lce))) / tendonSlackLength_ - 1.0;
  // Deliberately lce in metres, not lce / l_o: see the header.
  out.fiber =
      maxIsometricForce_ * optimalFiberLength_ *
      calcThelenPassiveFiberEnergy(lce, parameters_.fmaxMuscleStrain, parameters_.kShapePassive);
  out.tendon =
      maxIsometricForce_ * tendonSlackLength_ * calcThelenTendonEnergy(strain, tendonCurve_);
  out.muscle = out.fiber + out.tendon;
}

std::string Thelen2003Muscle::formatMinimumFiberLengthWarning(double fiberLength) const {
  return "Thelen2003Muscle initialization: '" + name_ + "' is at its minimum fiber length of " +
         xml::formatNumber(fiberLength) + ".";
}

}  // namespace kinesim
