#include "tools/ik/ik_objective.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/log.h"

namespace kinesim {

namespace {

constexpr int kMaxCouplerArguments = 8;

}  // namespace

InverseKinematicsObjective::InverseKinematicsObjective(const Model& model,
                                                       const InverseKinematicsProblem& problem)
    : problem_(problem), kinematics_(model.getDescription()) {
  eliminate_ = std::isinf(problem_.constraintWeight);
  buildVariables(model);
  const int nm = static_cast<int>(problem_.markers.size());
  observed_.assign(nm, fast::Vec3());
  isObserved_.assign(nm, false);
  for (const IKMarkerGoal& g : problem_.markers) stations_.push_back(fast::Vec3(g.stationInBody));
  markerScale_.assign(nm, 0.0);
  references_.assign(problem_.coordinateGoals.size(), 0.0);
  markerForce_.assign(nm, fast::Vec3());
  markerPoint_.assign(nm, fast::Vec3());
  subtreeForce_.assign(kinematics_.getNumJoints(), fast::Vec3());
  subtreeMoment_.assign(kinematics_.getNumJoints(), fast::Mat33::zero());
  const size_t nc = roles_.size(), nv = getNumVariables();
  hessianQ_.assign(nc * nc, 0.0);
  gradientQ_.assign(nc, 0.0);
  if (!eliminationOrder_.empty()) curvatureQ_.assign(nc * nv * nv, 0.0);
}

void InverseKinematicsObjective::buildVariables(const Model& model) {
  const ModelDescription& m = model.getDescription();
  const int nc = static_cast<int>(m.coordinates.size());
  const SimTK::State& s0 = model.getDefaultState();
  roles_.assign(nc, Role::Variable);
  fixedValues_.assign(nc, 0.0);
  lockValues_.assign(nc, 0.0);
  prescribedFunctions_.assign(nc, nullptr);
  q_.assign(nc, 0.0);
  for (int c = 0; c < nc; ++c) {
    const CoordinateDescription& cd = m.coordinates[c];
    // The lock holds the value the coordinate had when it was locked: its
    // default (Model builds the lock constraints that way).
    lockValues_[c] = cd.defaultValue;
    if (cd.prescribed && cd.prescribedFunction) prescribedFunctions_[c] = cd.prescribedFunction;
    if (problem_.lockedWithTask[c]) {
      roles_[c] = Role::Fixed;
      fixedValues_[c] = s0.getQ()[model.getCoordinateQIndex(c)];
    } else if (eliminate_ && cd.locked) {
      roles_[c] = Role::Fixed;
      fixedValues_[c] = lockValues_[c];
    } else if (eliminate_ && prescribedFunctions_[c]) {
      roles_[c] = Role::Fixed;  // value set per frame
    }
  }

  // Couplers whose dependent coordinate is computed from its independents:
  // all of them with Infinity (the constraint holds exactly); with a finite
  // weight those whose dependent is otherwise free, as "coupler value +
  // deviation δ" with δ a variable, so the penalty w·½δ² is exactly
  // quadratic and the stiff direction needs no curvature (a plain
  // parametrization makes Gauss–Newton crawl along the curved coupler as w
  // grows). A clamped, locked or prescribed dependent keeps the plain form.
  const bool penalty = !eliminate_ && problem_.constraintWeight > 0;
  for (const CouplerDescription& cp : m.couplers) {
    if (!cp.enforced) continue;
    Coupler k;
    k.dependent = cp.dependentCoordinate;
    k.independents = cp.independentCoordinates;
    k.scale = cp.scaleFactor;
    k.function = cp.function;
    if (static_cast<int>(k.independents.size()) > kMaxCouplerArguments)
      throw Error(m.sourcePath + ": the coupler '" + cp.name + "' has more than " +
                  std::to_string(kMaxCouplerArguments) + " independent coordinates.");
    const CoordinateDescription& dep = m.coordinates[k.dependent];
    if (eliminate_) {
      if (roles_[k.dependent] != Role::Variable)
        throw Error(m.sourcePath + ": with constraint_weight Infinity, the coupler '" + cp.name +
                    "' would have to move '" + dep.name +
                    "', which is locked, prescribed or coupled twice; Kinesim holds couplers "
                    "exactly only when their dependent coordinate is otherwise free. Use a "
                    "finite constraint_weight (e.g. 20) for this model.");
      if (dep.clamped)
        log::warn(m.sourcePath + ": '" + dep.name +
                  "' is clamped and follows a coupler; with constraint_weight Infinity its "
                  "range is not enforced.");
      k.eliminated = true;
    } else if (penalty && roles_[k.dependent] == Role::Variable && !dep.clamped && !dep.locked &&
               !prescribedFunctions_[k.dependent]) {
      k.eliminated = true;
    }
    if (k.eliminated) roles_[k.dependent] = Role::Dependent;
    couplers_.push_back(std::move(k));
  }
  // Dependency order, so a coupler whose independent is itself dependent
  // comes after the coupler that sets it.
  {
    std::vector<bool> known(nc), placed(couplers_.size(), false);
    for (int c = 0; c < nc; ++c) known[c] = roles_[c] != Role::Dependent;
    for (bool progress = true; progress;) {
      progress = false;
      for (size_t i = 0; i < couplers_.size(); ++i) {
        const Coupler& k = couplers_[i];
        if (!k.eliminated || placed[i]) continue;
        if (!std::all_of(k.independents.begin(), k.independents.end(),
                         [&](int c) { return known[c]; }))
          continue;
        known[k.dependent] = true;
        placed[i] = true;
        eliminationOrder_.push_back(static_cast<int>(i));
        progress = true;
      }
    }
    for (size_t i = 0; i < couplers_.size(); ++i) {
      Coupler& k = couplers_[i];
      if (!k.eliminated || placed[i]) continue;
      if (eliminate_)
        throw Error(m.sourcePath +
                    ": the couplers depend on each other in a cycle; with constraint_weight "
                    "Infinity Kinesim cannot hold them. Use a finite constraint_weight.");
      k.eliminated = false;  // a cycle: keep the plain form
      roles_[k.dependent] = Role::Variable;
    }
  }

  variableIndex_.assign(nc, -1);
  for (int c = 0; c < nc; ++c) {
    if (roles_[c] != Role::Variable) continue;
    variableIndex_[c] = static_cast<int>(variableCoordinates_.size());
    variableCoordinates_.push_back(c);
    const CoordinateDescription& cd = m.coordinates[c];
    lower_.push_back(cd.clamped ? cd.rangeMin : -SimTK::Infinity);
    upper_.push_back(cd.clamped ? cd.rangeMax : SimTK::Infinity);
  }
  for (int i : eliminationOrder_) {
    if (eliminate_) continue;
    couplers_[i].offsetVariable = static_cast<int>(variableCoordinates_.size());
    variableCoordinates_.push_back(couplers_[i].dependent);
    lower_.push_back(-SimTK::Infinity);
    upper_.push_back(SimTK::Infinity);
  }
  const int nv = getNumVariables();
  dqdx_.assign(static_cast<size_t>(nc) * nv, 0.0);
  derivativeVariables_.assign(nc, {});
  for (int c = 0; c < nc; ++c) {
    if (variableIndex_[c] < 0) continue;
    dqdx_[static_cast<size_t>(c) * nv + variableIndex_[c]] = 1;
    derivativeVariables_[c].push_back(variableIndex_[c]);
  }
  // The variables each computed dependent can move: its independents' and
  // its deviation.
  for (int i : eliminationOrder_) {
    const Coupler& k = couplers_[i];
    std::vector<int>& vars = derivativeVariables_[k.dependent];
    for (int c : k.independents)
      for (int v : derivativeVariables_[c])
        if (std::find(vars.begin(), vars.end(), v) == vars.end()) vars.push_back(v);
    if (k.offsetVariable >= 0) vars.push_back(k.offsetVariable);
    std::sort(vars.begin(), vars.end());
  }

  numResiduals_ = 3 * static_cast<int>(problem_.markers.size()) +
                  static_cast<int>(problem_.coordinateGoals.size());
  if (penalty) {
    constraintScale_ = std::sqrt(problem_.constraintWeight);
    for (int c = 0; c < nc; ++c) {
      if (roles_[c] != Role::Variable) continue;
      if (m.coordinates[c].locked) lockRows_.push_back(c);
      if (prescribedFunctions_[c]) prescribedRows_.push_back(c);
    }
    numResiduals_ += static_cast<int>(couplers_.size() + lockRows_.size() + prescribedRows_.size());
  }
}

void InverseKinematicsObjective::setFrame(double time, double prescribedTime,
                                          const SimTK::Vec3* observed) {
  const int nm = static_cast<int>(problem_.markers.size());
  double total = 0;
  numObserved_ = 0;
  for (int k = 0; k < nm; ++k) {
    isObserved_[k] = observed[k].isFinite();
    observed_[k] = isObserved_[k] ? fast::Vec3(observed[k]) : fast::Vec3();
    if (!isObserved_[k]) continue;
    ++numObserved_;
    total += problem_.markers[k].weight;
  }
  for (int k = 0; k < nm; ++k) {
    const double w = problem_.markers[k].weight;
    markerScale_[k] = isObserved_[k] && w > 0 && total > 0 ? std::sqrt(w / total) : 0.0;
  }
  for (size_t j = 0; j < references_.size(); ++j)
    references_[j] = problem_.coordinateGoals[j].reference->calcValue(time);
  prescribedTime_ = prescribedTime;
  for (size_t c = 0; c < roles_.size(); ++c)
    if (roles_[c] == Role::Fixed && prescribedFunctions_[c] && !problem_.lockedWithTask[c])
      fixedValues_[c] = prescribedFunctions_[c]->calcValue(prescribedTime);
}

void InverseKinematicsObjective::expandVariables(const double* x, double* q) const {
  const int nc = static_cast<int>(roles_.size());
  for (int c = 0; c < nc; ++c)
    q[c] = variableIndex_[c] >= 0 ? x[variableIndex_[c]] : fixedValues_[c];
  double args[kMaxCouplerArguments];
  for (int i : eliminationOrder_) {
    const Coupler& k = couplers_[i];
    for (size_t a = 0; a < k.independents.size(); ++a) args[a] = q[k.independents[a]];
    q[k.dependent] =
        k.scale * k.function->calcValue(args) + (k.offsetVariable >= 0 ? x[k.offsetVariable] : 0.0);
  }
}

void InverseKinematicsObjective::extractVariables(const double* q, double* x) const {
  for (int c = 0; c < static_cast<int>(variableIndex_.size()); ++c)
    if (variableIndex_[c] >= 0) x[variableIndex_[c]] = q[c];
  // Deviations from the couplers, at the pose as given.
  double args[kMaxCouplerArguments];
  for (int i : eliminationOrder_) {
    const Coupler& k = couplers_[i];
    if (k.offsetVariable < 0) continue;
    for (size_t a = 0; a < k.independents.size(); ++a) args[a] = q[k.independents[a]];
    x[k.offsetVariable] = q[k.dependent] - k.scale * k.function->calcValue(args);
  }
}

void InverseKinematicsObjective::calcCoordinates(const double* x, bool withDerivatives) {
  expandVariables(x, q_.data());
  if (eliminationOrder_.empty() || !withDerivatives) return;
  const int nv = getNumVariables();
  double args[kMaxCouplerArguments];
  for (int c : eliminationOrder_) {
    const Coupler& k = couplers_[c];
    const int na = static_cast<int>(k.independents.size());
    for (int i = 0; i < na; ++i) args[i] = q_[k.independents[i]];
    double* row = &dqdx_[static_cast<size_t>(k.dependent) * nv];
    for (int v : derivativeVariables_[k.dependent]) row[v] = 0;
    for (int i = 0; i < na; ++i) {
      const double d = k.scale * k.function->calcPartialDerivative(&i, 1, args);
      const double* src = &dqdx_[static_cast<size_t>(k.independents[i]) * nv];
      for (int v : derivativeVariables_[k.independents[i]]) row[v] += d * src[v];
    }
    if (k.offsetVariable >= 0) row[k.offsetVariable] += 1;
  }
}

void InverseKinematicsObjective::addCoordinateDerivative(int c, double a, double* row) const {
  const int v = variableIndex_[c];
  if (v >= 0) {
    row[v] += a;
  } else if (roles_[c] == Role::Dependent) {
    const double* d = &dqdx_[static_cast<size_t>(c) * getNumVariables()];
    for (int j : derivativeVariables_[c]) row[j] += a * d[j];
  }
}

int InverseKinematicsObjective::addConstraintRows(const double* q, double* r, double* J) const {
  if (constraintScale_ == 0) return 0;
  const int nv = getNumVariables();
  const double s = constraintScale_;
  int i = 0;
  double args[kMaxCouplerArguments];
  for (const Coupler& k : couplers_) {
    const int na = static_cast<int>(k.independents.size());
    for (int a = 0; a < na; ++a) args[a] = q[k.independents[a]];
    r[i] = s * (k.scale * k.function->calcValue(args) - q[k.dependent]);
    if (J) {
      double* row = J + static_cast<size_t>(i) * nv;
      for (int a = 0; a < na; ++a)
        addCoordinateDerivative(k.independents[a],
                                s * k.scale * k.function->calcPartialDerivative(&a, 1, args), row);
      addCoordinateDerivative(k.dependent, -s, row);
    }
    ++i;
  }
  for (int c : lockRows_) {
    r[i] = s * (q[c] - lockValues_[c]);
    if (J) addCoordinateDerivative(c, s, J + static_cast<size_t>(i) * nv);
    ++i;
  }
  for (int c : prescribedRows_) {
    r[i] = s * (q[c] - prescribedFunctions_[c]->calcValue(prescribedTime_));
    if (J) addCoordinateDerivative(c, s, J + static_cast<size_t>(i) * nv);
    ++i;
  }
  return i;
}

void InverseKinematicsObjective::calcResiduals(const double* x, double* r, double* J) {
  calcCoordinates(x, J != nullptr);
  const double* q = q_.data();
  // With a Jacobian, also the second-derivative data addSecondOrderTerm
  // needs at this point (cheap next to the pose itself).
  kinematics_.calcPose(q, J ? 2 : 0);
  const int nv = getNumVariables();
  if (J) std::fill(J, J + static_cast<size_t>(numResiduals_) * nv, 0.0);
  int i = 0;
  const int nm = static_cast<int>(problem_.markers.size());
  for (int k = 0; k < nm; ++k, i += 3) {
    const double s = markerScale_[k];
    if (s == 0) {
      r[i] = r[i + 1] = r[i + 2] = 0;
      markerForce_[k] = fast::Vec3();
      continue;
    }
    const IKMarkerGoal& g = problem_.markers[k];
    const fast::Vec3 p = kinematics_.findStationLocation(g.body, stations_[k]);
    const fast::Vec3 e = p - observed_[k];
    markerPoint_[k] = p;
    markerForce_[k] = (s * s) * e;
    r[i] = s * e.x;
    r[i + 1] = s * e.y;
    r[i + 2] = s * e.z;
    if (!J) continue;
    double* rows = J + static_cast<size_t>(i) * nv;
    for (int c : kinematics_.getCoordinatesMovingBody(g.body)) {
      const fast::Vec3 d = s * kinematics_.calcStationDerivative(c, p);
      const int v = variableIndex_[c];
      if (v >= 0) {  // the common case, without the general path's loop
        rows[v] += d.x;
        rows[nv + v] += d.y;
        rows[2 * nv + v] += d.z;
      } else {
        addCoordinateDerivative(c, d.x, rows);
        addCoordinateDerivative(c, d.y, rows + nv);
        addCoordinateDerivative(c, d.z, rows + 2 * nv);
      }
    }
  }
  for (size_t j = 0; j < problem_.coordinateGoals.size(); ++j, ++i) {
    const IKCoordinateGoal& g = problem_.coordinateGoals[j];
    const double s = std::sqrt(g.weight);
    r[i] = s * (q[g.coordinate] - references_[j]);
    if (J) addCoordinateDerivative(g.coordinate, s, J + static_cast<size_t>(i) * nv);
  }
  addConstraintRows(q, r + i, J ? J + static_cast<size_t>(i) * nv : nullptr);
}

bool InverseKinematicsObjective::addSecondOrderTerm(double* H) {
  const FastKinematics& k = kinematics_;
  const int nc = static_cast<int>(roles_.size());
  const int nv = getNumVariables();
  const int nj = k.getNumJoints();

  // Per joint, the markers' e and p eᵀ summed over everything outboard.
  std::fill(subtreeForce_.begin(), subtreeForce_.end(), fast::Vec3());
  std::fill(subtreeMoment_.begin(), subtreeMoment_.end(), fast::Mat33::zero());
  for (size_t m = 0; m < problem_.markers.size(); ++m) {
    if (markerScale_[m] == 0) continue;
    const int j = k.getBodyJoint(problem_.markers[m].body);
    if (j < 0) continue;  // on ground: nothing moves it
    const fast::Vec3& e = markerForce_[m];
    const fast::Vec3& p = markerPoint_[m];
    subtreeForce_[j] += e;
    double* M = subtreeMoment_[j].m;
    const double pa[3] = {p.x, p.y, p.z}, eb[3] = {e.x, e.y, e.z};
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) M[3 * a + b] += pa[a] * eb[b];
  }
  for (int j = nj - 1; j >= 0; --j) {
    const int parent = k.getJointParent(j);
    if (parent < 0) continue;
    subtreeForce_[parent] += subtreeForce_[j];
    subtreeMoment_[parent] += subtreeMoment_[j];
  }

  // Σ e·∂²p/∂q_c∂q_d in coordinate space (see FastKinematics for the
  // closed forms), using Σ e·(a × (b × x)) = aᵀ(Σ x eᵀ)b − (a·b)·Σ e·x.
  std::fill(hessianQ_.begin(), hessianQ_.end(), 0.0);
  auto add = [&](int c, int d, double h) {
    hessianQ_[c * nc + d] += h;
    if (c != d) hessianQ_[d * nc + c] += h;
  };
  for (int j2 = 0; j2 < nj; ++j2) {
    const fast::Vec3& E = subtreeForce_[j2];
    const fast::Mat33& M = subtreeMoment_[j2];
    if (fast::isZero(E) && std::all_of(M.m, M.m + 9, [](double v) { return v == 0; }))
      continue;  // no observed marker outboard
    const double trM = M(0, 0) + M(1, 1) + M(2, 2);
    const fast::Vec3 xCrossE(M(1, 2) - M(2, 1), M(2, 0) - M(0, 2), M(0, 1) - M(1, 0));
    const fast::Vec3& o = k.getJointOrigin(j2);
    // The same sums about the joint's origin.
    fast::Mat33 Mo = M;
    const double oa[3] = {o.x, o.y, o.z}, Eb[3] = {E.x, E.y, E.z};
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) Mo(a, b) -= oa[a] * Eb[b];
    const double trMo = trM - fast::dot(o, E);
    const fast::Vec3 rCrossE = xCrossE - fast::cross(o, E);
    const std::vector<int>& coords = k.getJointCoordinates(j2);
    for (size_t sd = 0; sd < coords.size(); ++sd) {
      const int d = coords[sd];
      const fast::Vec3& wd = k.getAngularDerivative(d);
      const fast::Vec3 Mowd = Mo * wd;
      for (size_t sc = 0; sc <= sd; ++sc) {
        const int c = coords[sc];
        const fast::Vec3& wc = k.getAngularDerivative(c);
        add(c, d,
            fast::dot(k.getJointAngularSecondDerivative(c, d), rCrossE) + fast::dot(wc, Mowd) -
                fast::dot(wc, wd) * trMo + fast::dot(k.getJointLinearSecondDerivative(c, d), E));
      }
      const fast::Vec3 u = fast::cross(k.getLinearDerivative(d), E) + M * wd;
      for (int j1 = k.getJointParent(j2); j1 >= 0; j1 = k.getJointParent(j1)) {
        for (int c : k.getJointCoordinates(j1)) {
          const fast::Vec3& wc = k.getAngularDerivative(c);
          add(c, d, fast::dot(wc, u) - fast::dot(wc, wd) * trM);
        }
      }
    }
  }

  // Couplers held by a penalty: r = √w_c·(scale·f − q_dep).
  double args[kMaxCouplerArguments];
  if (constraintScale_ > 0) {
    const double cs = constraintScale_;
    for (const Coupler& cp : couplers_) {
      const int na = static_cast<int>(cp.independents.size());
      for (int a = 0; a < na; ++a) args[a] = q_[cp.independents[a]];
      const double r = cs * (cp.scale * cp.function->calcValue(args) - q_[cp.dependent]);
      for (int a = 0; a < na; ++a)
        for (int b = 0; b < na; ++b) {
          const int ab[2] = {a, b};
          hessianQ_[cp.independents[a] * nc + cp.independents[b]] +=
              r * cs * cp.scale * cp.function->calcPartialDerivative(ab, 2, args);
        }
    }
  }

  if (eliminationOrder_.empty()) {
    for (int a = 0; a < nv; ++a)
      for (int b = 0; b < nv; ++b)
        H[a * nv + b] += hessianQ_[variableCoordinates_[a] * nc + variableCoordinates_[b]];
    return true;
  }

  // Computed dependents: Qᵀ H_q Q + Σ_c (∂½‖r‖²/∂q_c) ∂²q_c/∂x², Q = ∂q/∂x.
  for (int c = 0; c < nc; ++c) {
    const std::vector<int>& vc = derivativeVariables_[c];
    if (vc.empty()) continue;
    const double* Qc = &dqdx_[static_cast<size_t>(c) * nv];
    for (int d = 0; d < nc; ++d) {
      const double h = hessianQ_[c * nc + d];
      if (h == 0) continue;
      const double* Qd = &dqdx_[static_cast<size_t>(d) * nv];
      for (int a : vc) {
        const double ha = h * Qc[a];
        for (int b : derivativeVariables_[d]) H[a * nv + b] += ha * Qd[b];
      }
    }
  }
  // The gradient in q of the dependents, and their curvature in x.
  std::fill(gradientQ_.begin(), gradientQ_.end(), 0.0);
  for (int c = 0; c < nc; ++c) {
    if (roles_[c] != Role::Dependent) continue;
    const int j = k.getCoordinateJoint(c);
    const fast::Mat33& M = subtreeMoment_[j];
    const fast::Vec3 xCrossE(M(1, 2) - M(2, 1), M(2, 0) - M(0, 2), M(0, 1) - M(1, 0));
    gradientQ_[c] = fast::dot(k.getLinearDerivative(c), subtreeForce_[j]) +
                    fast::dot(k.getAngularDerivative(c), xCrossE);
  }
  for (size_t g = 0; g < problem_.coordinateGoals.size(); ++g) {
    const int c = problem_.coordinateGoals[g].coordinate;
    if (roles_[c] == Role::Dependent)
      gradientQ_[c] += problem_.coordinateGoals[g].weight * (q_[c] - references_[g]);
  }
  // ... and the penalty rows r = √w_c·(scale·f − q_dep) that involve them.
  if (constraintScale_ > 0) {
    const double cs = constraintScale_;
    for (const Coupler& cp : couplers_) {
      const int na = static_cast<int>(cp.independents.size());
      for (int a = 0; a < na; ++a) args[a] = q_[cp.independents[a]];
      const double r = cs * (cp.scale * cp.function->calcValue(args) - q_[cp.dependent]);
      if (roles_[cp.dependent] == Role::Dependent) gradientQ_[cp.dependent] -= r * cs;
      for (int a = 0; a < na; ++a)
        if (roles_[cp.independents[a]] == Role::Dependent)
          gradientQ_[cp.independents[a]] +=
              r * cs * cp.scale * cp.function->calcPartialDerivative(&a, 1, args);
    }
  }
  const size_t block = static_cast<size_t>(nv) * nv;
  for (int i : eliminationOrder_) {
    const Coupler& cp = couplers_[i];
    const int na = static_cast<int>(cp.independents.size());
    for (int a = 0; a < na; ++a) args[a] = q_[cp.independents[a]];
    double* curv = &curvatureQ_[cp.dependent * block];
    const std::vector<int>& vd = derivativeVariables_[cp.dependent];
    for (int u : vd)
      for (int v : vd) curv[u * nv + v] = 0;
    for (int a = 0; a < na; ++a) {
      const int ca = cp.independents[a];
      const double fa = cp.scale * cp.function->calcPartialDerivative(&a, 1, args);
      const std::vector<int>& va = derivativeVariables_[ca];
      if (roles_[ca] == Role::Dependent)
        for (int u : va)
          for (int v : va) curv[u * nv + v] += fa * curvatureQ_[ca * block + u * nv + v];
      const double* Qa = &dqdx_[static_cast<size_t>(ca) * nv];
      for (int b = 0; b < na; ++b) {
        const int ab[2] = {a, b};
        const double fab = cp.scale * cp.function->calcPartialDerivative(ab, 2, args);
        if (fab == 0) continue;
        const int cb = cp.independents[b];
        const double* Qb = &dqdx_[static_cast<size_t>(cb) * nv];
        for (int u : va)
          for (int v : derivativeVariables_[cb]) curv[u * nv + v] += fab * Qa[u] * Qb[v];
      }
    }
    const double gc = gradientQ_[cp.dependent];
    for (int u : vd)
      for (int v : vd) H[u * nv + v] += gc * curv[u * nv + v];
  }
  return true;
}

double InverseKinematicsObjective::calcObjectiveAtCoordinates(const double* q) {
  kinematics_.calcPose(q, false);
  double sum = 0;
  const int nm = static_cast<int>(problem_.markers.size());
  for (int k = 0; k < nm; ++k) {
    if (markerScale_[k] == 0) continue;
    const IKMarkerGoal& g = problem_.markers[k];
    const fast::Vec3 e = kinematics_.findStationLocation(g.body, stations_[k]) - observed_[k];
    sum += markerScale_[k] * markerScale_[k] * fast::dot(e, e);
  }
  for (size_t j = 0; j < problem_.coordinateGoals.size(); ++j) {
    const IKCoordinateGoal& g = problem_.coordinateGoals[j];
    const double d = q[g.coordinate] - references_[j];
    sum += g.weight * d * d;
  }
  std::vector<double> r(couplers_.size() + lockRows_.size() + prescribedRows_.size());
  addConstraintRows(q, r.data(), nullptr);
  for (double v : r) sum += v * v;
  return 0.5 * sum;
}

std::vector<double> InverseKinematicsObjective::calcConstraintErrors(const double* q) const {
  std::vector<double> out;
  double args[kMaxCouplerArguments];
  for (const Coupler& k : couplers_) {
    for (size_t a = 0; a < k.independents.size(); ++a) args[a] = q[k.independents[a]];
    out.push_back(k.scale * k.function->calcValue(args) - q[k.dependent]);
  }
  for (size_t c = 0; c < roles_.size(); ++c) {
    const bool lockRow =
        std::find(lockRows_.begin(), lockRows_.end(), static_cast<int>(c)) != lockRows_.end();
    const bool heldLock = eliminate_ && roles_[c] == Role::Fixed && !prescribedFunctions_[c] &&
                          !problem_.lockedWithTask[c];
    if (lockRow || heldLock) out.push_back(q[c] - lockValues_[c]);
  }
  for (size_t c = 0; c < roles_.size(); ++c)
    if (prescribedFunctions_[c] && !problem_.lockedWithTask[c])
      out.push_back(q[c] - prescribedFunctions_[c]->calcValue(prescribedTime_));
  return out;
}

void InverseKinematicsObjective::calcMarkerErrors(const double* q, double* squaredErrors,
                                                  SimTK::Vec3* locations) {
  kinematics_.calcPose(q, false);
  const int nm = static_cast<int>(problem_.markers.size());
  for (int k = 0; k < nm; ++k) {
    const IKMarkerGoal& g = problem_.markers[k];
    const fast::Vec3 p = kinematics_.findStationLocation(g.body, stations_[k]);
    if (locations) locations[k] = p.toSimTK();
    if (squaredErrors) {
      const fast::Vec3 e = p - observed_[k];
      squaredErrors[k] = isObserved_[k] ? fast::dot(e, e) : 0.0;
    }
  }
}

}  // namespace kinesim
