#include "tools/ik/ik_least_squares.h"

#include <algorithm>
#include <cmath>

namespace kinesim {

namespace {

constexpr double kMinDamping = 1e-12;
// Past this the steps are so short that no decrease is possible: the
// objective sits on its rounding floor.
constexpr double kMaxDamping = 1e12;

double calcHalfSquaredNorm(const double* r, int m) {
  double s = 0;
  for (int i = 0; i < m; ++i) s += r[i] * r[i];
  return 0.5 * s;
}

// In-place Cholesky of the n x n symmetric positive-definite matrix A (lower
// triangle used), then solves A y = b into b. False if A is not positive
// definite.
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
  grow(r_, m);
  grow(rTrial_, m);
  grow(J_, static_cast<size_t>(m) * n);
  grow(JTrial_, static_cast<size_t>(m) * n);
  grow(xTrial_, n);
  grow(g_, n);
  grow(H_, static_cast<size_t>(n) * n);
  grow(A_, static_cast<size_t>(n) * n);
  grow(d_, n);
  grow(rhs_, n);
  if (free_.size() < static_cast<size_t>(n)) free_.resize(n);
}

bool BoundedLeastSquares::calcStep(int n, double lambda) {
  const int nf = static_cast<int>(std::count_if(free_.begin(), free_.begin() + n,
                                                [](int f) { return f >= 0; }));
  // Marquardt's scaling: damping proportional to each variable's own
  // curvature, floored so a variable nothing depends on stays put.
  double maxDiag = 0;
  for (int i = 0; i < n; ++i) maxDiag = std::max(maxDiag, H_[i * n + i]);
  const double floor = maxDiag > 0 ? 1e-12 * maxDiag : 1.0;
  int a = 0;
  for (int i = 0; i < n; ++i) {
    if (free_[i] < 0) continue;
    int b = 0;
    for (int j = 0; j < n; ++j) {
      if (free_[j] < 0) continue;
      A_[a * nf + b] = H_[i * n + j];
      ++b;
    }
    A_[a * nf + a] += lambda * std::max(H_[i * n + i], floor);
    rhs_[a] = -g_[i];
    ++a;
  }
  if (!solveCholesky(A_.data(), nf, rhs_.data())) return false;
  for (int i = 0; i < n; ++i) d_[i] = free_[i] >= 0 ? rhs_[free_[i]] : 0.0;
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

  while (report.iterations < options_.maxIterations) {
    // Gradient and Gauss-Newton matrix.
    std::fill(g_.begin(), g_.begin() + n, 0.0);
    std::fill(H_.begin(), H_.begin() + static_cast<size_t>(n) * n, 0.0);
    for (int k = 0; k < m; ++k) {
      const double* row = &J_[static_cast<size_t>(k) * n];
      const double rk = r_[k];
      for (int i = 0; i < n; ++i) {
        const double ji = row[i];
        if (ji == 0) continue;
        g_[i] += ji * rk;
        double* Hi = &H_[static_cast<size_t>(i) * n];
        for (int j = i; j < n; ++j) Hi[j] += ji * row[j];
      }
    }
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < i; ++j) H_[i * n + j] = H_[j * n + i];
    // Active set: held on a bound the gradient pushes against.
    int nf = 0;
    for (int i = 0; i < n; ++i) {
      const bool held = (x[i] <= lower[i] && g_[i] > 0) || (x[i] >= upper[i] && g_[i] < 0);
      free_[i] = held ? -1 : nf++;
    }
    if (nf == 0) {
      report.converged = true;
      break;
    }

    bool accepted = false;
    bool done = false;
    while (!accepted && !done) {
      ++report.iterations;
      if (!calcStep(n, lambda)) {
        lambda = std::max(lambda * 10, 1e-6);
        if (lambda > kMaxDamping) done = true;
        continue;
      }
      bool projected = false;
      double stepMax = 0;
      for (int i = 0; i < n; ++i) {
        const double t = x[i] + d_[i];
        xTrial_[i] = std::clamp(t, lower[i], upper[i]);
        projected = projected || xTrial_[i] != t;
        d_[i] = xTrial_[i] - x[i];
        stepMax = std::max(stepMax, std::fabs(d_[i]));
      }
      if (stepMax == 0) {
        report.converged = true;
        done = true;
        break;
      }
      // Decrease the Gauss-Newton model predicts for the step taken.
      double gd = 0, dHd = 0;
      for (int i = 0; i < n; ++i) {
        if (d_[i] == 0) continue;
        gd += g_[i] * d_[i];
        const double* Hi = &H_[static_cast<size_t>(i) * n];
        double s = 0;
        for (int j = 0; j < n; ++j) s += Hi[j] * d_[j];
        dHd += d_[i] * s;
      }
      const double predicted = -(gd + 0.5 * dHd);
      const bool negligible = !projected && predicted <= options_.relativeDecreaseTolerance * f;

      problem.calcResiduals(xTrial_.data(), rTrial_.data(), JTrial_.data());
      ++report.evaluations;
      const double fTrial = calcHalfSquaredNorm(rTrial_.data(), m);
      if (fTrial < f || (negligible && fTrial <= f)) {
        std::copy(xTrial_.begin(), xTrial_.begin() + n, x);
        std::swap(r_, rTrial_);
        std::swap(J_, JTrial_);
        f = fTrial;
        lambda = std::max(lambda / 10, kMinDamping);
        accepted = true;
        if (negligible || stepMax < options_.stepTolerance) {
          report.converged = true;
          done = true;
        }
      } else if (negligible) {
        // The objective cannot resolve the remaining decrease.
        report.converged = true;
        done = true;
      } else {
        lambda *= 10;
        if (lambda > kMaxDamping) {
          report.converged = true;
          done = true;
        }
      }
      if (report.iterations >= options_.maxIterations) done = true;
    }
    if (done) break;
  }
  report.objective = f;
  return report;
}

}  // namespace kinesim
