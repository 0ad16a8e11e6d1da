// The model's coordinates as explicit functions of its free ones, for
// integrating only those (ForwardFormulation::Independent): a locked
// coordinate keeps its value, and a coupled one is its coupler's function of
// its independent coordinates (which may be coupled themselves: couplers are
// evaluated in dependency order). This is exact where the constraints are:
// every configuration it produces satisfies them to rounding, and the speeds
// and accelerations follow by the chain rule:
//
//   q = q(θ),   q̇ = C(θ) θ̇,   q̈ = C(θ) θ̈ + b(θ, θ̇),
//
// with C = ∂q/∂θ and b = (∂C/∂θ · θ̇) θ̇ (from the couplers' second
// derivatives).
#pragma once

#include <string>
#include <vector>

#include "core/model/model_description.h"

namespace kinesim {

class CoordinateElimination {
 public:
  // Why the model's constraints cannot be eliminated this way ("" if they
  // can): prescribed coordinates, coordinates free to satisfy constraints
  // without a coupler, a coordinate driven by two couplers or both locked and
  // coupled, cyclic couplers.
  static std::string findUnsupportedReason(const ModelDescription& model);

  // Throws kinesim::Error with findUnsupportedReason's text.
  explicit CoordinateElimination(const ModelDescription& model);

  int getNumCoordinates() const { return numCoordinates_; }
  int getNumIndependent() const { return static_cast<int>(independent_.size()); }
  // The free coordinates, in model order: θ_i is coordinate independent[i].
  const std::vector<int>& getIndependentCoordinates() const { return independent_; }
  // Index into θ of a coordinate, -1 if it is not free.
  int findIndependent(int coordinate) const { return independentIndex_[coordinate]; }

  // The values locked coordinates keep (model order; entries of other
  // coordinates are ignored). Default: each coordinate's default value.
  void setLockedValues(const std::vector<double>& q);

  // Full coordinates from θ: q (getNumCoordinates()), and if qdot is not
  // null, q̇ from θ̇, the bias b (qddotBias) and C (row-major,
  // getNumCoordinates() x getNumIndependent()). Allocation-free.
  void calcCoordinates(const double* theta, double* q) const;
  void calcCoordinates(const double* theta, const double* thetaDot, double* q, double* qdot,
                       double* qddotBias, double* C) const;

 private:
  struct Coupler {
    int dependent = -1;
    std::vector<int> arguments;  // model coordinate indices
    FunctionPtr function;
    double scale = 1;
  };

  int numCoordinates_ = 0;
  std::vector<int> independent_;
  std::vector<int> independentIndex_;
  std::vector<int> locked_;
  std::vector<double> lockedValue_;  // per coordinate
  std::vector<Coupler> couplers_;    // evaluation order
};

}  // namespace kinesim
