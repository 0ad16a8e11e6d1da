// The optional "simbody_assembler" IK method: Simbody's own SimTK::Assembler
// run on the model's Simbody system, set up the way OpenSim's IK sets it up
// (section 3.4 of the OpenSim reference), so that Kinesim can reproduce
// OpenSim's answers, early stops included, rather than the true minimum:
//
// - one Markers condition (weight 1) holding every marker in use with its
//   task weight; observations in problem order, NaN for a missing marker;
// - one QValue goal per coordinate goal, weighted by the task weight, except
//   for locked coordinates with a task, which are held (lockQ) and whose lock
//   constraint is switched off in the Assembler's copy of the state;
// - every clamped coordinate restricted to its range (restrictQ), locked
//   ones included;
// - the model's constraints (couplers, enabled locks, prescribed motion)
//   weighted by the constraint weight (Infinity: held as equality
//   constraints);
// - accuracy as in the setup;
// - assemble() once at the first frame's time from the model's initial
//   pose, then track(t) at every frame, the first included, each from the
//   previous solution.
//
// Simbody chooses the optimizer (L-BFGS-B with bounds, L-BFGS without,
// IPOPT when there are equality constraints). It is far slower than the
// default method and stops at the accuracy, not at the minimum; it exists
// to compare with OpenSim, not to be used for speed.
#pragma once

#include <vector>

#include <Simbody.h>

#include "core/model/model.h"
#include "tools/ik/ik_problem.h"

namespace kinesim {

class SimbodyAssemblerIK {
 public:
  // The model and the problem must outlive this object. startTime is the
  // first frame's time (the time of the Assembler's state at assemble()).
  SimbodyAssemblerIK(const Model& model, const InverseKinematicsProblem& problem, double accuracy,
                     double startTime);
  ~SimbodyAssemblerIK();
  SimbodyAssemblerIK(const SimbodyAssemblerIK&) = delete;
  SimbodyAssemblerIK& operator=(const SimbodyAssemblerIK&) = delete;

  // The goals of a frame: observed marker positions (metres, NaN if
  // missing) in problem order, and the time for the coordinate references.
  void setGoals(double time, const SimTK::Vec3* observed);
  // Assembler::assemble() (the first frame) and Assembler::track(t). Both
  // return the Assembler's goal value; both throw kinesim::Error when
  // Simbody fails (the message says why).
  double assemble();
  double track(double time);

  // The current pose, model coordinate order (rad or m).
  void getCoordinates(double* q) const;
  int getNumFreeQs() const;
  // Goal evaluations of the Assembler since it was set up.
  int getNumGoalEvaluations() const;

 private:
  const Model& model_;
  const InverseKinematicsProblem& problem_;
  SimTK::Assembler assembler_;
  SimTK::Markers* markers_ = nullptr;            // owned by assembler_
  std::vector<SimTK::QValue*> coordinateGoals_;  // owned by assembler_
  std::vector<int> coordinateGoalIndex_;         // into problem_.coordinateGoals
  SimTK::Array_<SimTK::Vec3> observations_;
};

}  // namespace kinesim
