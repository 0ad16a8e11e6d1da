// OpenSim's IK objective for one frame (section 3.4 of the OpenSim
// reference) as a least-squares residual vector r with J = ½‖r‖²:
//
//   markers      √(w_i / Σw) · (p_i(q) − m_i)   over observed markers (NaN ones
//                                               drop out of the sum and of Σw)
//   coordinates  √w_j · (q_j − q_ref,j(t))
//   constraints  √w_c · c(q)                    couplers (scale·f(q_ind) − q_dep),
//                                               locks without a task (q − q_lock),
//                                               prescribed (q − f(t))
//
// so J = Σ w_i‖p_i − m_i‖²/(2Σw) + Σ w_j ½(q_j − q_ref)² + w_c ½‖c‖², exactly
// the Assembler's goal. The variables x are the coordinates that move:
// - finite constraint weight: every coordinate except locked ones that have
//   a coordinate task (held at their value, as OpenSim's lockQ); a coupler's
//   dependent coordinate is represented by its deviation δ from the coupler
//   (q_dep = scale·f(q_ind) + δ), which leaves J unchanged but makes the
//   penalty term exactly quadratic in δ;
// - Infinity: the independent coordinates only. Locked and prescribed
//   coordinates are held, and each coupler's dependent coordinate is computed
//   from its independents (in dependency order), so the couplers hold to
//   rounding and the constraint rows vanish. Jacobians follow by the chain
//   rule through the couplers.
// Clamped coordinates that are variables get their range as bounds.
//
// The second-order term: for the markers, Σ e_i·∂²p_i/∂q_c∂q_d with
// e_i = (w_i/Σw)(p_i − m_i) needs only, per joint J, the sums over the markers
// outboard of J of e_i and of p_i e_iᵀ (FastKinematics gives the second
// derivatives in closed form), so it costs O(coordinates²), not O(markers ×
// coordinates²).
#pragma once

#include <vector>

#include <SimTKcommon.h>

#include "core/kinematics/fast_kinematics.h"
#include "core/model/model.h"
#include "tools/ik/ik_least_squares.h"
#include "tools/ik/ik_problem.h"

namespace kinesim {

class InverseKinematicsObjective : public LeastSquaresProblem {
 public:
  // Throws kinesim::Error when Infinity is asked for constraints it cannot
  // hold by elimination (a dependent coordinate that is also locked,
  // prescribed or the dependent of two couplers, or couplers in a cycle).
  InverseKinematicsObjective(const Model& model, const InverseKinematicsProblem& problem);

  int getNumVariables() const override { return static_cast<int>(variableCoordinates_.size()); }
  int getNumResiduals() const override { return numResiduals_; }
  void calcResiduals(const double* x, double* r, double* J) override;
  // The exact Σ r_i ∇²r_i (markers through FastKinematics' second
  // derivatives aggregated per subtree, coupler curvature, and with Infinity
  // the curvature of the eliminated coordinates), so the solver takes Newton
  // steps.
  bool addSecondOrderTerm(double* H) override;

  // The frame to fit: observed positions (metres, NaN if missing) of each
  // marker in use, in problem order; the time for coordinate references; the
  // time for prescribed coordinates (OpenSim's Assembler keeps its last
  // non-negative time, see the solver).
  void setFrame(double time, double prescribedTime, const SimTK::Vec3* observed);

  // Coordinates (model order) from variables, and variables from coordinates.
  void expandVariables(const double* x, double* q) const;
  void extractVariables(const double* q, double* x) const;
  const std::vector<double>& getLowerBounds() const { return lower_; }
  const std::vector<double>& getUpperBounds() const { return upper_; }
  // The model coordinate each variable moves (for a deviation variable, its
  // dependent coordinate).
  const std::vector<int>& getVariableCoordinates() const { return variableCoordinates_; }

  // J at a full pose q for the current frame, as OpenSim defines it. With
  // Infinity the constraint term is not part of J (see calcConstraintErrors).
  double calcObjectiveAtCoordinates(const double* q);
  // The constraint errors c(q) (couplers, then locks without a task, then
  // prescribed), whatever the weight.
  std::vector<double> calcConstraintErrors(const double* q) const;
  // Unweighted squared distance of each marker in use at pose q (0 for a
  // marker not observed this frame), and the model marker locations.
  void calcMarkerErrors(const double* q, double* squaredErrors, SimTK::Vec3* locations);

  // Markers with a finite observation this frame.
  int getNumObservedMarkers() const { return numObserved_; }
  const FastKinematics& getKinematics() const { return kinematics_; }

 private:
  enum class Role { Variable, Fixed, Dependent };
  struct Coupler {
    int dependent = -1;
    std::vector<int> independents;
    double scale = 1;
    FunctionPtr function;
    bool eliminated = false;  // the dependent is computed from it
    int offsetVariable = -1;  // finite weight: the variable δ = q_dep − coupler value
  };

  void buildVariables(const Model& model);
  // q from x, and (Infinity) the dependents' rows of ∂q/∂x.
  void calcCoordinates(const double* x, bool withDerivatives);
  // Adds a · ∂q_c/∂x to a Jacobian row.
  void addCoordinateDerivative(int coordinate, double a, double* row) const;
  int addConstraintRows(const double* q, double* r, double* J) const;

  const InverseKinematicsProblem problem_;
  FastKinematics kinematics_;
  bool eliminate_ = false;  // Infinity: couplers by elimination
  std::vector<Role> roles_;
  std::vector<int> variableIndex_;  // per coordinate, -1 if not a variable
  std::vector<int> variableCoordinates_;
  std::vector<double> lower_, upper_;
  std::vector<double> fixedValues_;               // per coordinate (Fixed: the held value)
  std::vector<double> lockValues_;                // per coordinate (the lock's value)
  std::vector<FunctionPtr> prescribedFunctions_;  // per coordinate, null if none
  std::vector<Coupler> couplers_;                 // enforced, file order
  std::vector<int> eliminationOrder_;             // eliminated couplers, dependency order
  std::vector<int> lockRows_;                     // coordinates with a lock row
  std::vector<int> prescribedRows_;               // coordinates with a prescribed row
  int numResiduals_ = 0;
  double constraintScale_ = 0;  // √w_c, 0 without constraint rows

  // Per frame.
  std::vector<fast::Vec3> observed_;
  std::vector<bool> isObserved_;
  std::vector<fast::Vec3> stations_;  // each marker in its body
  std::vector<double> markerScale_;   // √(w_i/Σw), 0 if not observed
  std::vector<double> references_;    // per coordinate goal
  double prescribedTime_ = 0;
  int numObserved_ = 0;

  // Workspace.
  std::vector<double> q_;
  std::vector<double> dqdx_;  // ∂q/∂x: nc x nv, row-major
  // Per coordinate, the variables its row of ∂q/∂x can be nonzero in.
  std::vector<std::vector<int>> derivativeVariables_;
  std::vector<double> residuals_;           // the latest calcResiduals' r
  std::vector<fast::Vec3> markerForce_;     // e_i per marker (0 if unobserved)
  std::vector<fast::Vec3> markerPoint_;     // p_i
  std::vector<fast::Vec3> subtreeForce_;    // per joint: Σ e_i outboard
  std::vector<fast::Mat33> subtreeMoment_;  // per joint: Σ p_i e_iᵀ outboard
  std::vector<double> hessianQ_;            // nc x nc
  std::vector<double> gradientQ_;           // nc: ∂(½‖r‖²)/∂q, Infinity only
  std::vector<double> curvatureQ_;          // Infinity: per coordinate nv x nv, ∂²q/∂x²
};

}  // namespace kinesim
