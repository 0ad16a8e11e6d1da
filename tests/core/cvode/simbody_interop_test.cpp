// Simbody and our CVODE in one process (docs/stack.md, trap 3): Simbody's
// libSimTKmath exports old SUNDIALS-style N_V* functions with SUNDIALS 6's
// names, so a leak of either set into the other would crash CVODE or CPodes.
// Each test runs everything in one process (ctest starts one per test).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/cvode/integrator.h"
#include "simbody_pendulum.h"

namespace kinesim::cvode {
namespace {

using test::Pendulum;
using test::SimbodyOde;

constexpr double kEnd = 3.0;  // s: about 1.5 periods
constexpr double kAccuracy = 1e-8;

struct RunSummary {
  double angle = 0;
  double energyDrift = 0;
  long steps = 0;
  long restarts = 0;
  double worstConstraintError = 0;
};

RunSummary runSimbody(const Pendulum& pendulum, SimTK::Integrator& integrator) {
  const SimTK::State initial = pendulum.makeInitialState();
  integrator.setAccuracy(kAccuracy);
  SimTK::TimeStepper stepper(pendulum.getSystem(), integrator);
  stepper.initialize(initial);
  stepper.stepTo(kEnd);
  SimTK::State final = integrator.getState();
  pendulum.getSystem().realize(final, SimTK::Stage::Position);
  EXPECT_EQ(final.getTime(), kEnd);
  RunSummary run;
  run.angle = pendulum.getAngle(final);
  run.energyDrift = std::abs(pendulum.getEnergy(final) - pendulum.getEnergy(initial));
  run.steps = integrator.getNumStepsTaken();
  run.worstConstraintError = pendulum.getConstraintError(final);
  return run;
}

RunSummary runRungeKuttaMerson(const Pendulum& pendulum) {
  SimTK::RungeKuttaMersonIntegrator integrator(pendulum.getSystem());
  return runSimbody(pendulum, integrator);
}

// CPodes is Simbody's own copy of SUNDIALS code: the one that aborts when it
// picks up SUNDIALS 6's N_V* functions.
RunSummary runCPodes(const Pendulum& pendulum) {
  SimTK::CPodesIntegrator integrator(pendulum.getSystem(), SimTK::CPodes::BDF,
                                     SimTK::CPodes::Newton);
  return runSimbody(pendulum, integrator);
}

RunSummary runCvode(const Pendulum& pendulum, double projectionAccuracy = kAccuracy) {
  const SimTK::State initial = pendulum.makeInitialState();
  struct Checked : SimbodyOde {
    Checked(const Pendulum& p, const SimTK::State& s, double accuracy)
        : SimbodyOde(p.getSystem(), s, accuracy), pendulum(p) {}
    StepAction handleStep(double t, double* y) override {
      const StepAction action = SimbodyOde::handleStep(t, y);
      worstConstraintError =
          std::max(worstConstraintError, pendulum.getConstraintError(getState()));
      return action;
    }
    const Pendulum& pendulum;
    double worstConstraintError = 0;
  } system(pendulum, initial, projectionAccuracy);

  Options options;
  options.relativeTolerance = kAccuracy;
  options.absoluteTolerance = kAccuracy;
  SimTK::Vector y = initial.getY();
  const Result result = integrate(system, 0, kEnd, &y[0], options);
  EXPECT_EQ(result.finalTime, kEnd);
  EXPECT_EQ(result.restarts, system.projections);
  RunSummary run;
  run.angle = pendulum.getAngle(system.getState());
  run.energyDrift = std::abs(pendulum.getEnergy(system.getState()) - pendulum.getEnergy(initial));
  run.steps = result.steps;
  run.restarts = result.restarts;
  run.worstConstraintError = system.worstConstraintError;
  return run;
}

void print(const char* what, const RunSummary& run) {
  std::printf(
      "%-28s angle %.9f rad, energy drift %.2e J, %ld steps, %ld restarts, "
      "constraint error %.1e\n",
      what, run.angle, run.energyDrift, run.steps, run.restarts, run.worstConstraintError);
}

void expectAgreement(const RunSummary& run, const RunSummary& reference, const char* what) {
  EXPECT_NEAR(run.angle, reference.angle, 1e-5) << what;
  EXPECT_LT(run.energyDrift, 1e-5) << what;
}

TEST(SimbodyInteropTest, SimbodyThenCvodeThenSimbodyInOneProcess) {
  const Pendulum pendulum(false);
  const RunSummary merson1 = runRungeKuttaMerson(pendulum);
  const RunSummary cpodes1 = runCPodes(pendulum);
  const RunSummary cvode1 = runCvode(pendulum);
  const RunSummary merson2 = runRungeKuttaMerson(pendulum);
  const RunSummary cpodes2 = runCPodes(pendulum);
  const RunSummary cvode2 = runCvode(pendulum);
  print("Simbody RK Merson", merson1);
  print("Simbody CPodes", cpodes1);
  print("CVODE", cvode1);
  print("Simbody RK Merson again", merson2);
  print("Simbody CPodes again", cpodes2);
  print("CVODE again", cvode2);

  expectAgreement(merson1, merson1, "RK Merson");
  expectAgreement(cpodes1, merson1, "CPodes");
  expectAgreement(cvode1, merson1, "CVODE");
  // A pin joint has no constraints: projection never changes the state.
  EXPECT_EQ(cvode1.restarts, 0);
  // Running CVODE in between must not have changed Simbody's results at all,
  // nor Simbody CVODE's.
  EXPECT_DOUBLE_EQ(merson2.angle, merson1.angle);
  EXPECT_EQ(merson2.steps, merson1.steps);
  EXPECT_DOUBLE_EQ(cpodes2.angle, cpodes1.angle);
  EXPECT_EQ(cpodes2.steps, cpodes1.steps);
  EXPECT_DOUBLE_EQ(cvode2.angle, cvode1.angle);
  EXPECT_EQ(cvode2.steps, cvode1.steps);
}

TEST(SimbodyInteropTest, ConstrainedPendulumIsProjectedInHandleStep) {
  const Pendulum pinned(false);
  const Pendulum rod(true);
  const RunSummary reference = runRungeKuttaMerson(pinned);
  // Projecting at the integration accuracy itself would restart CVODE on
  // nearly every step, each time back at order 1 (> 1e5 steps here); a 10x
  // looser projection restarts it a few dozen times.
  const RunSummary cvode = runCvode(rod, 10 * kAccuracy);
  const RunSummary merson = runRungeKuttaMerson(rod);
  const RunSummary cpodes = runCPodes(rod);
  print("pin, Simbody RK Merson", reference);
  print("rod, CVODE + projection", cvode);
  print("rod, Simbody RK Merson", merson);
  print("rod, Simbody CPodes", cpodes);

  // The same motion, whatever the model or integrator.
  expectAgreement(cvode, reference, "rod, CVODE");
  expectAgreement(merson, reference, "rod, RK Merson");
  expectAgreement(cpodes, reference, "rod, CPodes");
  EXPECT_LT(cvode.worstConstraintError, 2e-7);
  EXPECT_GT(cvode.restarts, 0);  // the rod drifts, and handleStep corrected it
}

}  // namespace
}  // namespace kinesim::cvode
