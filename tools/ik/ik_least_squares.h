// A bounded nonlinear least-squares solver: minimizes ½‖r(x)‖² subject to
// lower ≤ x ≤ upper by Levenberg–Marquardt steps on an active set.
//
// Why this and not a quasi-Newton method (OpenSim's Assembler uses L-BFGS-B):
// with analytic Jacobians (and, where the problem provides it, the exact
// second-order term) each step gains digits, and a frame converges to
// rounding level in a handful of iterations, where L-BFGS-B stops at its
// gradient tolerance. The second-order term matters for IK: the residuals
// are centimetres while some pose directions (a flat valley where pelvis
// translation, hip and knee trade off) have tiny curvature, so plain
// Gauss–Newton converges only linearly there.
//
// Each iteration: variables on a bound whose gradient points outwards are
// held (the active set); the others take the damped step
// (H + λ·D) d = -Jᵀr with D = diag(JᵀJ). H is JᵀJ (Gauss–Newton) while the
// objective still falls fast, then JᵀJ + Σ r_i ∇²r_i (Newton) where the
// problem provides it and it is positive definite. A variable the step
// would push out of the box is put on its bound and the others solved
// again. The trial point is accepted if it lowers the objective (λ shrinks
// by Nielsen's rule), else λ grows. It stops when the step or the predicted
// decrease is negligible, or λ is so large that no step can lower the
// objective any more (the rounding floor).
//
// The workspace is allocated once for the largest problem seen, so repeated
// solves (one per frame) allocate nothing.
#pragma once

#include <vector>

namespace kinesim {

class LeastSquaresProblem {
 public:
  virtual ~LeastSquaresProblem() = default;
  virtual int getNumVariables() const = 0;
  virtual int getNumResiduals() const = 0;
  // r has getNumResiduals() entries. With J non-null, also the Jacobian,
  // row-major: J[i * n + j] = ∂r_i/∂x_j.
  virtual void calcResiduals(const double* x, double* r, double* J) = 0;
  // Optional: adds Σ r_i ∇²r_i, the part of the Hessian of ½‖r‖² that JᵀJ
  // leaves out, to H (n x n, row-major) at the point of the latest
  // calcResiduals call with a Jacobian. Returns false if not provided (the
  // solver then takes Gauss–Newton steps).
  virtual bool addSecondOrderTerm(double* H) {
    (void)H;
    return false;
  }
};

struct LeastSquaresOptions {
  int maxIterations = 200;
  // Converged when every accepted step moves each variable by less than this
  // (radians or metres for IK: far below what any output shows).
  double stepTolerance = 1e-11;
  // ... or the model predicts a decrease below this fraction of ½‖r‖².
  // (1e-15: a few roundings of ½‖r‖² itself.)
  double relativeDecreaseTolerance = 1e-15;
  double initialDamping = 1e-8;  // λ, relative to diag(JᵀJ)
};

struct LeastSquaresReport {
  double objective = 0;  // ½‖r‖² at the solution
  int iterations = 0;    // steps tried
  int evaluations = 0;   // residual + Jacobian evaluations
  bool converged = false;
};

class BoundedLeastSquares {
 public:
  explicit BoundedLeastSquares(LeastSquaresOptions options = {}) : options_(options) {}
  const LeastSquaresOptions& getOptions() const { return options_; }
  void setOptions(const LeastSquaresOptions& options) { options_ = options; }

  // Improves x in place (it is first moved into the box). lower/upper may
  // hold ±infinity.
  LeastSquaresReport solve(LeastSquaresProblem& problem, double* x, const double* lower,
                           const double* upper);

 private:
  void reserve(int n, int m);
  // Solves (H + λ·D) d = -g over the free variables (free_ >= 0); a variable
  // the step would push out of the box is put on its bound (onFace) and the
  // rest solved again. False if the damped matrix is not positive definite.
  bool calcStep(int n, const double* H, double lambda, const double* x, const double* lower,
                const double* upper, bool& onFace);

  LeastSquaresOptions options_;
  std::vector<double> r_, J_, rTrial_, JTrial_;
  std::vector<double> xTrial_, g_, HGaussNewton_, HNewton_, D_, A_, d_, rhs_, held_;
  std::vector<int> free_, nonzero_;
};

}  // namespace kinesim
