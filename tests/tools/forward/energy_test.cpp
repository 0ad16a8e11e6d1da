// With the muscles removed and gravity the only force, the locked leg39 swings
// like a triple pendulum (hip, knee with its coupled patella and tibia
// translations, ankle) and must conserve its mechanical energy to the
// integrator's tolerance. The energy is computed independently of the
// free-coordinate dynamics: by Simbody, on the full system, at each output
// row. (The toes' inertia is set to the physical one Simbody builds, so that
// both use the same body; see tree_dynamics.h.)
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/model/osim_reader.h"
#include "forward_test_util.h"
#include "tools/forward/forward_dynamics.h"
#include "tools/forward/state_layout.h"

namespace kinesim {
namespace {

struct Drift {
  double worst = 0;       // max |E(t) - E(t0)| (J)
  double kineticMax = 0;  // largest kinetic energy on the way (J)
  int rows = 0;
};

Drift measureDrift(ForwardIntegratorMethod method, double accuracy, ForwardFormulation f) {
  ForwardSettings s = readForwardSettings(
      test::getReferencePath("leg39_fd_locked_zero", "leg39_FD_locked_zero_Setup.xml"));
  s.integrator = method;
  s.integratorErrorTolerance = accuracy;
  s.formulation = f;
  s.controllers.clear();
  s.solveForEquilibriumForAuxiliaryStates = false;
  OsimReadOptions o;
  o.findMeshes = false;
  o.logWarnings = false;
  ModelDescription d = readOsim(s.resolvePath(s.modelFile), o);
  for (MuscleDescription& m : d.muscles) m.appliesForce = false;
  d.bodies[d.findBody("toes_r")].inertia = {0.00045231, 0.00045231, 0.00090462, 0, 0, 0};
  Model model(d);
  const ForwardResults r = run(s, model);
  const StateLayout layout(model);
  Drift drift;
  drift.rows = r.states.getNumRows();
  SimTK::State state = model.getDefaultState();
  double e0 = 0;
  for (int row = 0; row < r.states.getNumRows(); ++row) {
    for (int i = 0; i < layout.getNumStateVariables(); ++i)
      layout.setValue(state, i, r.states.getValue(row, i));
    state.setTime(r.states.getTime(row));
    model.getSystem().realize(state, SimTK::Stage::Dynamics);
    const double e = model.getSystem().calcEnergy(state);
    if (row == 0) e0 = e;
    drift.worst = std::max(drift.worst, std::fabs(e - e0));
    drift.kineticMax = std::max(drift.kineticMax, model.getMatter().calcKineticEnergy(state));
  }
  std::printf(
      "%s, accuracy %g, %s: %d rows, energy drift %.3g J (%.2g of the largest kinetic "
      "energy, %.4g J)\n",
      getForwardIntegratorName(method), accuracy, getForwardFormulationName(f), drift.rows,
      drift.worst, drift.worst / drift.kineticMax, drift.kineticMax);
  return drift;
}

TEST(EnergyConservation, GravityOnlySwingKeepsItsEnergy) {
  for (ForwardIntegratorMethod m :
       {ForwardIntegratorMethod::RungeKuttaMerson, ForwardIntegratorMethod::RungeKuttaFeldberg,
        ForwardIntegratorMethod::Cvode}) {
    const Drift loose = measureDrift(m, 1e-5, ForwardFormulation::Independent);
    // The accuracy bounds each step's relative error; over the run's tens to
    // hundreds of steps the energy may drift by up to about 100 times it.
    EXPECT_LT(loose.worst / loose.kineticMax, 100 * 1e-5) << getForwardIntegratorName(m);
    const Drift tight = measureDrift(m, 1e-8, ForwardFormulation::Independent);
    EXPECT_LT(tight.worst / tight.kineticMax, 100 * 1e-8) << getForwardIntegratorName(m);
    // And it converges: a 1000 times tighter accuracy, a far smaller drift.
    EXPECT_LT(tight.worst, loose.worst / 100) << getForwardIntegratorName(m);
  }
}

TEST(EnergyConservation, TheFullFormulationKeepsItToo) {
  const Drift d =
      measureDrift(ForwardIntegratorMethod::RungeKuttaMerson, 1e-5, ForwardFormulation::Full);
  EXPECT_LT(d.worst / d.kineticMax, 100 * 1e-5);
}

}  // namespace
}  // namespace kinesim
