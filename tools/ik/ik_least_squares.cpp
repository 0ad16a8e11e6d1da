#include "tools/ik/ik_least_squares.h"

#include <algorithm>
#include <cmath>

namespace kinesim {

namespace {

constexpr double kMinDamping = 1e-12;
// Past this the steps are so short that no decrease is possible: the
// objective sits on its rounding floor.
constexpr double kMaxDamping = 1e12;
// Newton steps start once an accepted step lowers the objective by less than
// this fraction: the slow, nearly linear phase near a minimum, where
// Gauss–Newton crawls. Far from it Gauss–Newton is safer (its model is
// convex; an indefinite Hessian can lead to another, worse minimum).
constexpr double kNewtonSwitchDecrease = 0.5;
// After a rejected step λ is multiplied by kFailureGrowth (doubling on each
// further failure) and is at least kFailureDamping: the undamped step of a
// problem with a flat valley is only shortened by λ of the order of the
// valley's relative curvature, so tiny λ would waste evaluations.
constexpr double kFailureGrowth = 10;
constexpr double kFailureDamping = 1e-6;

double calcHalfSquaredNorm(const double* r, int m) {
  double s = 0;
  for (int i = 0; i < m; ++i) s += r[i] * r[i];
  return 0.5 * s;
}

// In-place Cholesky of the n x n symmetric matrix A (lower triangle used),
// then solves A y = b into b. False if A is not positive definite.
bool solveCholesky(double* A, int n, double* b) {
  for (int j = 0; j < n; ++j) {
    double d = A[j * n + j];
    for (int k = 0; k < j; ++k) d -= A[j * n + k] * A[j * n + k];
    if (!(d > 0)) return false;
    d = std::sqrt(d);
    A[j * n + j] = d;
    for (int i = j + 1; i < n; ++i) {
      double s = A[i * n + j];
      for (int k = 0; k < j; ++k) s -= A[i * n + k] * A[j * n + k];
      A[i * n + j] = s / d;
    }
  }
  for (int i = 0; i < n; ++i) {
    double s = b[i];
    for (int k = 0; k < i; ++k) s -= A[i * n + k] * b[k];
    b[i] = s / A[i * n + i];
  }
  for (int i = n - 1; i >= 0; --i) {
    double s = b[i];
    for (int k = i + 1; k < n; ++k) s -= A[k * n + i] * b[k];
    b[i] = s / A[i * n + i];
  }
  return true;
}

}  // namespace

void BoundedLeastSquares::reserve(int n, int m) {
  auto grow = [](std::vector<double>& v, size_t size) {
    if (v.size() < size) v.resize(size);
  };
  const size_t nn = static_cast<size_t>(n) * n;
  grow(r_, m);
  grow(rTrial_, m);
  grow(J_, static_cast<size_t>(m) * n);
  grow(JTrial_, static_cast<size_t>(m) * n);
  grow(xTrial_, n);
  grow(g_, n);
  grow(HGaussNewton_, nn);
  grow(HNewton_, nn);
  grow(D_, n);
  grow(A_, nn);
  grow(d_, n);
  grow(rhs_, n);
  grow(held_, n);
  if (free_.size() < static_cast<size_t>(n)) free_.resize(n);
  if (nonzero_.size() < static_cast<size_t>(n)) nonzero_.resize(n);
}

bool BoundedLeastSquares::calcStep(int n, const double* H, double lambda, const double* x,
                                   const double* lower, const double* upper, bool& onFace) {
  onFace = false;
  // held_[i]: the fixed displacement of a variable not solved for (0 for
  // one resting on a bound, bound − x for one the step pushed onto a bound).
  for (int pass = 0; pass <= n; ++pass) {
    int nf = 0;
    for (int i = 0; i < n; ++i)
      if (free_[i] >= 0) free_[i] = nf++;
    for (int i = 0, a = 0; i < n; ++i) {
      if (free_[i] < 0) continue;
      double rhs = -g_[i];
      for (int j = 0, b = 0; j < n; ++j) {
        if (free_[j] < 0) {
          rhs -= H[i * n + j] * held_[j];
          continue;
        }
        A_[a * nf + b] = H[i * n + j];
        ++b;
      }
      A_[a * nf + a] += lambda * D_[i];
      rhs_[a] = rhs;
      ++a;
    }
    if (!solveCholesky(A_.data(), nf, rhs_.data())) return false;
    bool clamped = false;
    for (int i = 0; i < n; ++i) {
      if (free_[i] < 0) {
        d_[i] = held_[i];
        continue;
      }
      d_[i] = rhs_[free_[i]];
      // A step that would leave the box: put the variable on the bound and
      // solve again for the others (the model's minimum on that face).
      if (x[i] + d_[i] < lower[i]) {
        held_[i] = lower[i] - x[i];
      } else if (x[i] + d_[i] > upper[i]) {
        held_[i] = upper[i] - x[i];
      } else {
        continue;
      }
      free_[i] = -1;
      clamped = true;
    }
    if (!clamped) return true;
    onFace = true;
  }
  return true;
}

LeastSquaresReport BoundedLeastSquares::solve(LeastSquaresProblem& problem, double* x,
                                              const double* lower, const double* upper) {
  const int n = problem.getNumVariables();
  const int m = problem.getNumResiduals();
  reserve(n, m);
  LeastSquaresReport report;
  for (int i = 0; i < n; ++i) x[i] = std::clamp(x[i], lower[i], upper[i]);
  problem.calcResiduals(x, r_.data(), J_.data());
  report.evaluations = 1;
  double f = calcHalfSquaredNorm(r_.data(), m);
  report.objective = f;
  if (n == 0) {
    report.converged = true;
    return report;
  }
  double lambda = options_.initialDamping;
  double growth = kFailureGrowth;  // for consecutive failures
  bool newton = false;

  bool done = false;
  while (!done && report.iterations < options_.maxIterations) {
    // Gradient and Gauss-Newton matrix.
    std::fill(g_.begin(), g_.begin() + n, 0.0);
    double* HGN = HGaussNewton_.data();
    std::fill(HGN, HGN + static_cast<size_t>(n) * n, 0.0);
    // IK Jacobian rows are sparse (a marker depends only on the joints
    // between its body and ground): accumulate over each row's nonzeros.
    int* nonzero = nonzero_.data();
    for (int k = 0; k < m; ++k) {
      const double* row = &J_[static_cast<size_t>(k) * n];
      int nnz = 0;
      for (int i = 0; i < n; ++i)
        if (row[i] != 0) nonzero[nnz++] = i;
      const double rk = r_[k];
      for (int a = 0; a < nnz; ++a) {
        const int i = nonzero[a];
        const double ji = row[i];
        g_[i] += ji * rk;
        double* Hi = HGN + static_cast<size_t>(i) * n;
        for (int b = a; b < nnz; ++b) Hi[nonzero[b]] += ji * row[nonzero[b]];
      }
    }
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < i; ++j) HGN[i * n + j] = HGN[j * n + i];
    // Marquardt's scaling: damping proportional to each variable's own
    // Gauss–Newton curvature, floored so a variable nothing depends on stays
    // put.
    double maxDiag = 0;
    for (int i = 0; i < n; ++i) maxDiag = std::max(maxDiag, HGN[i * n + i]);
    const double floor = maxDiag > 0 ? 1e-12 * maxDiag : 1.0;
    for (int i = 0; i < n; ++i) D_[i] = std::max(HGN[i * n + i], floor);
    bool useNewton = false;
    if (newton) {
      std::copy(HGN, HGN + static_cast<size_t>(n) * n, HNewton_.begin());
      useNewton = problem.addSecondOrderTerm(HNewton_.data());
    }

    bool accepted = false;
    while (!accepted && !done) {
      ++report.iterations;
      // Active set: variables on a bound the gradient pushes against.
      for (int i = 0; i < n; ++i) {
        const bool held = (x[i] <= lower[i] && g_[i] > 0) || (x[i] >= upper[i] && g_[i] < 0);
        free_[i] = held ? -1 : 0;
        held_[i] = 0;
      }
      if (std::none_of(free_.begin(), free_.begin() + n, [](int v) { return v >= 0; })) {
        report.converged = true;
        done = true;
        break;
      }
      const double* H = useNewton ? HNewton_.data() : HGN;
      bool onFace = false;
      if (!calcStep(n, H, lambda, x, lower, upper, onFace)) {
        if (useNewton) {
          useNewton = false;  // the Hessian is not positive here: Gauss–Newton
        } else {
          lambda = std::max(lambda * 10, 1e-6);
          if (lambda > kMaxDamping) done = true;
        }
        if (report.iterations >= options_.maxIterations) done = true;
        continue;
      }
      double stepMax = 0;
      for (int i = 0; i < n; ++i) {
        xTrial_[i] = std::clamp(x[i] + d_[i], lower[i], upper[i]);
        d_[i] = xTrial_[i] - x[i];
        stepMax = std::max(stepMax, std::fabs(d_[i]));
      }
      if (stepMax == 0) {
        report.converged = true;
        done = true;
        break;
      }
      // Decrease the model predicts for the step taken.
      double gd = 0, dHd = 0;
      for (int i = 0; i < n; ++i) {
        if (d_[i] == 0) continue;
        gd += g_[i] * d_[i];
        const double* Hi = H + static_cast<size_t>(i) * n;
        double s = 0;
        for (int j = 0; j < n; ++j) s += Hi[j] * d_[j];
        dHd += d_[i] * s;
      }
      const double predicted = -(gd + 0.5 * dHd);
      if (predicted <= options_.relativeDecreaseTolerance * f && predicted >= 0 && useNewton) {
        // The Newton step would change the objective below its rounding:
        // x is a minimum to working precision; no need to evaluate there.
        report.converged = true;
        done = true;
        break;
      }
      const bool negligible = predicted <= options_.relativeDecreaseTolerance * f;

      problem.calcResiduals(xTrial_.data(), rTrial_.data(), JTrial_.data());
      ++report.evaluations;
      const double fTrial = calcHalfSquaredNorm(rTrial_.data(), m);
      if (fTrial < f || (negligible && fTrial <= f)) {
        const double rho = predicted > 0 ? (f - fTrial) / predicted : 1.0;
        if (!newton && f - fTrial < kNewtonSwitchDecrease * f) newton = true;
        std::copy(xTrial_.begin(), xTrial_.begin() + n, x);
        std::swap(r_, rTrial_);
        std::swap(J_, JTrial_);
        f = fTrial;
        // Nielsen's update: shrink λ the more the model was right.
        const double t = 2 * rho - 1;
        lambda = std::max(lambda * std::max(1.0 / 3, 1 - t * t * t), kMinDamping);
        growth = kFailureGrowth;
        accepted = true;
        if (negligible || (stepMax < options_.stepTolerance && !onFace)) {
          report.converged = true;
          done = true;
        }
      } else if (negligible) {
        // The objective cannot resolve the remaining decrease.
        report.converged = true;
        done = true;
      } else {
        // A shorter step: λ grows, by more on each consecutive failure.
        lambda = std::max(lambda * growth, kFailureDamping);
        growth *= 2;
        if (lambda > kMaxDamping) {
          report.converged = true;
          done = true;
        }
      }
      if (report.iterations >= options_.maxIterations) done = true;
    }
  }
  report.objective = f;
  return report;
}

}  // namespace kinesim
