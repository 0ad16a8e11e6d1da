// Settings of one CVODE integration.
#pragma once

#include <vector>

namespace kinesim::cvode {

enum class Method {
  Bdf,    // backward differentiation formulas, orders 1-5: for stiff states
  Adams,  // Adams-Moulton, orders 1-12: cheaper for smooth non-stiff ones
};

// Both methods solve their implicit equations by Newton iteration with a
// dense linear solver.
struct Options {
  Method method = Method::Bdf;
  double relativeTolerance = 1e-6;
  double absoluteTolerance = 1e-8;
  // Per-state absolute tolerances; when not empty it has one value per state
  // and replaces absoluteTolerance.
  std::vector<double> absoluteTolerances;
  double initialStep = 0;  // 0: CVODE estimates it (at the start and each restart)
  double minStep = 0;      // 0: no lower bound
  double maxStep = 0;      // 0: no upper bound
  long maxSteps = 100000;  // accepted steps integrate() may take; <= 0: no limit
  int maxOrder = 0;        // 0: the method's highest (5 for BDF, 12 for Adams)
};

}  // namespace kinesim::cvode
