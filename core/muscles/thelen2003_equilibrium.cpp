// Thelen2003Muscle::calcEquilibriumFiberLength: OpenSim's initMuscleState,
// step for step (opensim-reference.md 2.6), so initial states match.
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.h"
#include "core/io/xml.h"
#include "core/muscles/thelen2003_muscle.h"

namespace kinesim {

namespace {

int signOf(double x) { return x > 0 ? 1 : (x < 0 ? -1 : 0); }

}  // namespace

double Thelen2003Muscle::calcEquilibriumFiberLength(double activation, double mtLength,
                                                    double mtSpeed, Equilibrium* info,
                                                    int maxIterations) const {
  const ThelenParameters& t = parameters_;
  const double a = clampActivation(activation);
  const double ml = mtLength;
  const double dml = mtSpeed;
  const double tsl = tendonSlackLength_;
  const double ofl = optimalFiberLength_;
  const double fiso = maxIsometricForce_;
  const double vmax = maxContractionVelocity_;
  const double h = parallelogramHeight_;
  const double tol = std::max(1e-8 * fiso, SimTK::SignificantReal * 10);

  // The loop's working quantities, named as in the reference.
  double tl = tsl * 1.01;  // first guess: the tendon 1% past slack
  double lce = calcFiberLength(ml, tl);
  double phi = 0, cosPhi = 1;
  double lceN = lce / ofl, tlN = tl / tsl;
  double fse = 0, fal = 0, fpe = 0, fv = 0;
  double dlce = 0;
  double fm = 0, ferr = SimTK::MostPositiveReal;
  double dFmAT_dlce = 0, dFmAT_dlceAT = 0, dFt_dtl = 0, dFt_dlce = 0;
  double fvAtError = 1, dlceAtError = 0;  // what the last ferr was computed with

  auto updatePositions = [&] {
    phi = calcPennationAngle(lce);
    cosPhi = std::cos(phi);
    tl = ml - lce * cosPhi;
    lceN = lce / ofl;
    tlN = tl / tsl;
  };
  auto updateMultipliers = [&] {
    fse = calcThelenTendonForce(tlN - 1, tendonCurve_);
    fal = calcThelenActiveForceLength(lceN, t.kShapeActive);
    fpe = calcThelenPassiveForceLength(lceN, t.fmaxMuscleStrain, t.kShapePassive);
  };
  auto updateForceError = [&] {
    fm = (a * fal * fv + fpe) * fiso;
    ferr = fm * cosPhi - fse * fiso;
    fvAtError = fv;
    dlceAtError = dlce;
  };
  // Partials with respect to the fiber length, using the last fiber force
  // (0 before the first force error, as in OpenSim).
  auto updatePartials = [&] {
    const double dfal = calcThelenActiveForceLengthDerivative(lceN, t.kShapeActive);
    const double dfpe =
        calcThelenPassiveForceLengthDerivative(lceN, t.fmaxMuscleStrain, t.kShapePassive);
    const double dFm_dlce = ((a * fv) * dfal + dfpe) * fiso * (1 / ofl);
    const double h2 = h * h;
    const double dCosPhi = h2 / (lce * lce * lce * std::sqrt(1 - h2 / (lce * lce)));
    dFmAT_dlce = dFm_dlce * cosPhi + fm * dCosPhi;
    dFmAT_dlceAT = dFmAT_dlce * cosPhi;
    const double dfse = calcThelenTendonForceDerivative(tlN - 1, tendonCurve_);
    dFt_dtl = dfse * (fiso / tsl);
    const double ratio = h / lce;
    const double dPhi = -h / (lce * lce * std::sqrt(1 - ratio * ratio));
    const double dtl_dlce = -std::cos(phi) + lce * std::sin(phi) * dPhi;
    dFt_dlce = dfse * dtl_dlce * (fiso / tsl);
  };
  // Shares the path speed between tendon and fiber as springs in series
  // (OpenSim's heuristic; the true split needs accelerations), then finds the
  // force-velocity multiplier of that fiber speed.
  auto updateVelocity = [&] {
    double dtl = dml;
    if (std::abs(dFmAT_dlceAT + dFt_dtl) > SimTK::SignificantReal && tl > tsl)
      dtl = (dFmAT_dlceAT / (dFmAT_dlceAT + dFt_dtl)) * dml;
    dlce = (dml - dtl) * cosPhi;
    const double dlceN = dlce / (vmax * ofl);
    const ThelenForceVelocityInverse inv =
        calcThelenForceVelocityMultiplier(a, fal, dlceN, tol, 100, forceVelocityCurve_);
    if (!inv.converged)
      throw Error("Thelen2003Muscle '" + name_ +
                  "': cannot find the equilibrium fiber length: the force-velocity inversion did "
                  "not converge (normalized fiber velocity " +
                  xml::formatNumber(dlceN) + ", fiber length " + xml::formatNumber(lce) +
                  " m, activation " + xml::formatNumber(a) + ", muscle-tendon length " +
                  xml::formatNumber(ml) + " m).");
    fv = inv.multiplier;
  };

  updatePositions();
  updateMultipliers();
  fv = 1.0;
  updatePartials();
  updateVelocity();
  updateForceError();
  updatePartials();

  double ferrPrev = ferr;
  double lcePrev = lce;
  int iter = 0;
  while (std::abs(ferr) > tol && iter < maxIterations) {
    const double dferr_dlce = dFmAT_dlce - dFt_dlce;
    // Newton step, halved until the error drops (fiber velocity held).
    double lambda = 1.0;
    while (std::abs(ferr) >= std::abs(ferrPrev)) {
      const double delta = -lambda * ferrPrev / dferr_dlce;
      if (std::abs(delta) > SimTK::SignificantReal) {
        lce = lcePrev + delta;
      } else {
        // Stalled: try a small step from the other side, then re-linearize.
        lce = lcePrev - signOf(delta) * SimTK::SqrtEps;
        lambda = 0;
      }
      if (lce < minimumFiberLength_) lce = minimumFiberLength_;
      updatePositions();
      updateMultipliers();
      updateForceError();
      if (lambda <= SimTK::SqrtEps) break;
      lambda *= 0.5;
    }
    ferrPrev = ferr;
    lcePrev = lce;
    updatePartials();
    updateVelocity();
    ++iter;
  }

  Equilibrium result;
  result.error = ferr;
  result.tolerance = tol;
  result.iterations = iter;
  result.forceVelocityMultiplier = fvAtError;
  result.fiberVelocity = dlceAtError;
  if (std::abs(ferr) < tol) {
    result.fiberLength = lce;
  } else if (lce <= minimumFiberLength_) {
    lce = minimumFiberLength_;
    updatePositions();
    updateMultipliers();
    result.fiberLength = lce;
    result.atMinimumFiberLength = true;
  } else {
    throw Error("Thelen2003Muscle '" + name_ +
                "': cannot find the equilibrium fiber length: the force error " +
                xml::formatNumber(std::abs(ferr)) + " N exceeds the tolerance " +
                xml::formatNumber(tol) + " N after " + std::to_string(iter) +
                " Newton iterations (activation " + xml::formatNumber(a) +
                ", muscle-tendon length " + xml::formatNumber(ml) + " m, speed " +
                xml::formatNumber(dml) + " m/s, last fiber length " + xml::formatNumber(lce) +
                " m). Check the activation and that the path is neither too short nor too long "
                "for the fiber and tendon.");
  }
  result.tendonForce = fse * fiso;
  result.passiveForce = fpe * fiso;
  if (info) *info = result;
  return result.fiberLength;
}

}  // namespace kinesim
