#include "tools/forward/coordinate_elimination.h"

#include <algorithm>

#include "core/error.h"

namespace kinesim {

namespace {

constexpr int kMaxArguments = 16;

bool isPrescribed(const CoordinateDescription& c) { return c.prescribed && c.prescribedFunction; }

// Enforced couplers in an order where each one's arguments are known before
// it is evaluated; empty `why` on success.
std::vector<int> orderCouplers(const ModelDescription& m, std::string& why) {
  const int n = static_cast<int>(m.coordinates.size());
  std::vector<int> driver(n, -1);  // coupler that sets each coordinate
  for (size_t k = 0; k < m.couplers.size(); ++k) {
    const CouplerDescription& cp = m.couplers[k];
    if (!cp.enforced) continue;
    const int d = cp.dependentCoordinate;
    if (d < 0 || !cp.function) {
      why = "the coupler '" + cp.name + "' has no dependent coordinate or function";
      return {};
    }
    if (driver[d] >= 0) {
      why = "the coordinate '" + m.coordinates[d].name + "' is driven by two couplers ('" +
            m.couplers[driver[d]].name + "' and '" + cp.name + "')";
      return {};
    }
    if (m.coordinates[d].locked || isPrescribed(m.coordinates[d])) {
      why = "the coordinate '" + m.coordinates[d].name + "' is coupled by '" + cp.name +
            "' and also locked or prescribed";
      return {};
    }
    if (static_cast<int>(cp.independentCoordinates.size()) > kMaxArguments) {
      why = "the coupler '" + cp.name + "' has more than 16 independent coordinates";
      return {};
    }
    driver[d] = static_cast<int>(k);
  }
  std::vector<int> order;
  std::vector<char> known(n, 0);
  for (int c = 0; c < n; ++c) known[c] = driver[c] < 0;
  std::vector<char> done(m.couplers.size(), 0);
  for (bool progress = true; progress;) {
    progress = false;
    for (size_t k = 0; k < m.couplers.size(); ++k) {
      const CouplerDescription& cp = m.couplers[k];
      if (!cp.enforced || done[k]) continue;
      bool ready = true;
      for (int a : cp.independentCoordinates) ready = ready && known[a];
      if (!ready) continue;
      order.push_back(static_cast<int>(k));
      done[k] = 1;
      known[cp.dependentCoordinate] = 1;
      progress = true;
    }
  }
  for (size_t k = 0; k < m.couplers.size(); ++k)
    if (m.couplers[k].enforced && !done[k]) {
      why = "the couplers form a cycle (at '" + m.couplers[k].name + "')";
      return {};
    }
  return order;
}

}  // namespace

std::string CoordinateElimination::findUnsupportedReason(const ModelDescription& m) {
  for (const CoordinateDescription& c : m.coordinates)
    if (isPrescribed(c)) return "the coordinate '" + c.name + "' is prescribed";
  for (int c = 0; c < static_cast<int>(m.coordinates.size()); ++c) {
    if (!m.coordinates[c].freeToSatisfyConstraints) continue;
    bool coupled = false;
    for (const CouplerDescription& cp : m.couplers)
      coupled = coupled || (cp.enforced && cp.dependentCoordinate == c);
    if (!coupled)
      return "the coordinate '" + m.coordinates[c].name +
             "' is free to satisfy constraints without a coupler";
  }
  std::string why;
  orderCouplers(m, why);
  return why;
}

CoordinateElimination::CoordinateElimination(const ModelDescription& m) {
  const std::string why = findUnsupportedReason(m);
  if (!why.empty())
    throw Error(m.sourcePath + ": the constraints cannot be eliminated: " + why + ".");
  numCoordinates_ = static_cast<int>(m.coordinates.size());
  independentIndex_.assign(numCoordinates_, -1);
  lockedValue_.assign(numCoordinates_, 0.0);
  for (int c = 0; c < numCoordinates_; ++c) {
    lockedValue_[c] = m.coordinates[c].defaultValue;
    if (m.coordinates[c].locked) {
      locked_.push_back(c);
    } else if (!m.isDependent(c)) {
      independentIndex_[c] = static_cast<int>(independent_.size());
      independent_.push_back(c);
    }
  }
  std::string unused;
  for (int k : orderCouplers(m, unused)) {
    const CouplerDescription& cp = m.couplers[k];
    couplers_.push_back(
        {cp.dependentCoordinate, cp.independentCoordinates, cp.function, cp.scaleFactor});
  }
}

void CoordinateElimination::setLockedValues(const std::vector<double>& q) {
  for (int c : locked_) lockedValue_[c] = q[c];
}

void CoordinateElimination::calcCoordinates(const double* theta, double* q) const {
  for (int c : locked_) q[c] = lockedValue_[c];
  for (size_t i = 0; i < independent_.size(); ++i) q[independent_[i]] = theta[i];
  double x[kMaxArguments];
  for (const Coupler& k : couplers_) {
    for (size_t a = 0; a < k.arguments.size(); ++a) x[a] = q[k.arguments[a]];
    q[k.dependent] = k.scale * k.function->calcValue(x);
  }
}

void CoordinateElimination::calcCoordinates(const double* theta, const double* thetaDot, double* q,
                                            double* qdot, double* qddotBias, double* C) const {
  const int ni = getNumIndependent();
  std::fill(C, C + numCoordinates_ * ni, 0.0);
  for (int c : locked_) {
    q[c] = lockedValue_[c];
    qdot[c] = 0;
    qddotBias[c] = 0;
  }
  for (int i = 0; i < ni; ++i) {
    const int c = independent_[i];
    q[c] = theta[i];
    qdot[c] = thetaDot[i];
    qddotBias[c] = 0;
    C[c * ni + i] = 1;
  }
  double x[kMaxArguments];
  double d1[kMaxArguments];
  for (const Coupler& k : couplers_) {
    const int na = static_cast<int>(k.arguments.size());
    for (int a = 0; a < na; ++a) x[a] = q[k.arguments[a]];
    const int d = k.dependent;
    q[d] = k.scale * k.function->calcValue(x);
    double rate = 0, bias = 0;
    double* Cd = C + d * ni;
    for (int a = 0; a < na; ++a) {
      const int arg = k.arguments[a];
      d1[a] = k.function->calcPartialDerivative(&a, 1, x);
      rate += d1[a] * qdot[arg];
      bias += d1[a] * qddotBias[arg];
      const double* Ca = C + arg * ni;
      for (int i = 0; i < ni; ++i) Cd[i] += k.scale * d1[a] * Ca[i];
    }
    for (int a = 0; a < na; ++a)
      for (int b = 0; b < na; ++b) {
        const int ab[2] = {a, b};
        bias += k.function->calcPartialDerivative(ab, 2, x) * qdot[k.arguments[a]] *
                qdot[k.arguments[b]];
      }
    qdot[d] = k.scale * rate;
    qddotBias[d] = k.scale * bias;
  }
}

}  // namespace kinesim
