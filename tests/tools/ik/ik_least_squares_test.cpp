// BoundedLeastSquares on problems with known answers: linear, Rosenbrock,
// active bounds, an idle variable, and a nonzero-residual problem where the
// second-order term turns linear convergence into quadratic.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>

#include "tools/ik/ik_least_squares.h"

namespace kinesim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Residuals from a lambda; the Jacobian by central differences unless given.
class LambdaProblem : public LeastSquaresProblem {
 public:
  using Residuals = std::function<void(const double*, double*)>;
  LambdaProblem(int n, int m, Residuals f) : n_(n), m_(m), f_(std::move(f)) {}
  int getNumVariables() const override { return n_; }
  int getNumResiduals() const override { return m_; }
  void calcResiduals(const double* x, double* r, double* J) override {
    f_(x, r);
    if (!J) return;
    std::vector<double> xp(x, x + n_), rp(m_), rm(m_);
    for (int j = 0; j < n_; ++j) {
      const double h = 1e-7 * std::max(1.0, std::fabs(x[j]));
      xp[j] = x[j] + h;
      f_(xp.data(), rp.data());
      xp[j] = x[j] - h;
      f_(xp.data(), rm.data());
      xp[j] = x[j];
      for (int i = 0; i < m_; ++i) J[i * n_ + j] = (rp[i] - rm[i]) / (2 * h);
    }
  }

 private:
  int n_, m_;
  Residuals f_;
};

TEST(BoundedLeastSquares, SolvesALinearProblemExactly) {
  // r = A x - b with A 3x2: the normal equations' solution.
  LambdaProblem p(2, 3, [](const double* x, double* r) {
    r[0] = x[0] + 2 * x[1] - 3;
    r[1] = 2 * x[0] - x[1] - 1;
    r[2] = x[0] + x[1] - 2.5;
  });
  double x[2] = {10, -10};
  const double lo[2] = {-kInf, -kInf}, hi[2] = {kInf, kInf};
  BoundedLeastSquares solver;
  const LeastSquaresReport rep = solver.solve(p, x, lo, hi);
  EXPECT_TRUE(rep.converged);
  // AᵀA = [[6, 1], [1, 6]], Aᵀb = [7.5, 7.5].
  EXPECT_NEAR(x[0], (6 * 7.5 - 7.5) / 35, 1e-9);
  EXPECT_NEAR(x[1], (6 * 7.5 - 7.5) / 35, 1e-9);
  EXPECT_LE(rep.evaluations, 4);
}

TEST(BoundedLeastSquares, SolvesRosenbrock) {
  LambdaProblem p(2, 2, [](const double* x, double* r) {
    r[0] = 10 * (x[1] - x[0] * x[0]);
    r[1] = 1 - x[0];
  });
  double x[2] = {-1.2, 1};
  const double lo[2] = {-kInf, -kInf}, hi[2] = {kInf, kInf};
  BoundedLeastSquares solver;
  const LeastSquaresReport rep = solver.solve(p, x, lo, hi);
  EXPECT_TRUE(rep.converged);
  EXPECT_NEAR(x[0], 1, 1e-8);
  EXPECT_NEAR(x[1], 1, 1e-8);
  EXPECT_LT(rep.objective, 1e-16);
}

TEST(BoundedLeastSquares, StopsOnActiveBounds) {
  // Minimum at (2, -1), box x0 <= 1 and x1 >= 0; coupled so the free
  // variable's optimum moves when x0 is held.
  LambdaProblem p(2, 3, [](const double* x, double* r) {
    r[0] = x[0] - 2;
    r[1] = x[1] + 1;
    r[2] = 0.5 * (x[0] - x[1] - 3);
  });
  double x[2] = {0, 0.5};
  const double lo[2] = {-kInf, 0}, hi[2] = {1, kInf};
  BoundedLeastSquares solver;
  const LeastSquaresReport rep = solver.solve(p, x, lo, hi);
  EXPECT_TRUE(rep.converged);
  EXPECT_EQ(x[0], 1);
  EXPECT_EQ(x[1], 0);
  // A start outside the box is moved in first.
  double y[2] = {5, -5};
  solver.solve(p, y, lo, hi);
  EXPECT_EQ(y[0], 1);
  EXPECT_EQ(y[1], 0);
}

TEST(BoundedLeastSquares, LeavesAVariableNothingDependsOnAlone) {
  LambdaProblem p(2, 1, [](const double* x, double* r) { r[0] = x[0] - 3; });
  double x[2] = {0, 0.7};
  const double lo[2] = {-kInf, -kInf}, hi[2] = {kInf, kInf};
  BoundedLeastSquares solver;
  EXPECT_TRUE(solver.solve(p, x, lo, hi).converged);
  EXPECT_NEAR(x[0], 3, 1e-12);
  EXPECT_EQ(x[1], 0.7);
}

// r = (x − 1, 3 − x², 0.1 x³): the residuals stay large at the minimum, so
// JᵀJ misses much of the curvature.
class LargeResidualProblem : public LeastSquaresProblem {
 public:
  explicit LargeResidualProblem(bool secondOrder) : secondOrder_(secondOrder) {}
  int getNumVariables() const override { return 1; }
  int getNumResiduals() const override { return 3; }
  void calcResiduals(const double* x, double* r, double* J) override {
    x_ = x[0];
    r[0] = x_ - 1;
    r[1] = 3 - x_ * x_;
    r[2] = 0.1 * x_ * x_ * x_;
    for (int i = 0; i < 3; ++i) r_[i] = r[i];
    if (J) {
      J[0] = 1;
      J[1] = -2 * x_;
      J[2] = 0.3 * x_ * x_;
    }
  }
  bool addSecondOrderTerm(double* H) override {
    if (!secondOrder_) return false;
    H[0] += r_[1] * -2 + r_[2] * 0.6 * x_;
    return true;
  }

 private:
  bool secondOrder_;
  double x_ = 0, r_[3] = {0, 0, 0};
};

TEST(BoundedLeastSquares, SecondOrderTermGivesNewtonConvergence) {
  const double lo = -kInf, hi = kInf;
  LargeResidualProblem gaussNewton(false), newton(true);
  double a = 0.5, b = 0.5;
  BoundedLeastSquares solver;
  const LeastSquaresReport ra = solver.solve(gaussNewton, &a, &lo, &hi);
  const LeastSquaresReport rb = solver.solve(newton, &b, &lo, &hi);
  EXPECT_TRUE(ra.converged);
  EXPECT_TRUE(rb.converged);
  EXPECT_NEAR(a, b, 1e-9);
  // The same minimum, reached in fewer evaluations with Newton steps.
  EXPECT_LT(rb.evaluations, ra.evaluations);
  std::printf("evaluations: Gauss-Newton %d, Newton %d\n", ra.evaluations, rb.evaluations);
}

TEST(BoundedLeastSquares, NoVariablesIsAlreadySolved) {
  LambdaProblem p(0, 1, [](const double*, double* r) { r[0] = 2; });
  BoundedLeastSquares solver;
  const LeastSquaresReport rep = solver.solve(p, nullptr, nullptr, nullptr);
  EXPECT_TRUE(rep.converged);
  EXPECT_EQ(rep.objective, 2);
}

}  // namespace
}  // namespace kinesim
