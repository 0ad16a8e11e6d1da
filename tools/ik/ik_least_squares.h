// A bounded nonlinear least-squares solver: minimizes ½‖r(x)‖² subject to
// lower ≤ x ≤ upper by Levenberg–Marquardt steps on an active set.
//
// Why this and not a quasi-Newton method (OpenSim's Assembler uses L-BFGS-B):
// marker IK is a small-residual least-squares problem, so the Gauss–Newton
// model JᵀJ is nearly the true Hessian and each step gains several digits;
// with analytic Jacobians a frame converges to rounding level in a handful of
// iterations, where L-BFGS-B stops at its gradient tolerance.
//
// Each iteration: variables on a bound whose gradient points outwards are
// held (the active set); the others take the damped step
// (JᵀJ + λ·diag(JᵀJ)) d = -Jᵀr; the trial point is projected onto the box
// and accepted if it lowers the objective (λ shrinks), else λ grows. It
// stops when the step or the predicted decrease is negligible, or λ is so
// large that no step can lower the objective any more (the rounding floor).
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
};

struct LeastSquaresOptions {
  int maxIterations = 200;
  // Converged when every accepted step moves each variable by less than this
  // (radians or metres for IK: far below what any output shows).
  double stepTolerance = 1e-11;
  // ... or the model predicts a decrease below this fraction of ½‖r‖².
  double relativeDecreaseTolerance = 1e-18;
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
  // Solves (H + λ·diag(H)) d = -g over the free variables; false if the
  // damped matrix is not positive definite.
  bool calcStep(int n, double lambda);

  LeastSquaresOptions options_;
  std::vector<double> r_, J_, rTrial_, JTrial_;
  std::vector<double> xTrial_, g_, H_, A_, d_, rhs_;
  std::vector<int> free_;
};

}  // namespace kinesim
