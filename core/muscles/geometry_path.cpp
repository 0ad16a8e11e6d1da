#include "core/muscles/geometry_path.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

#include "core/kinematics/kinematics.h"
#include "core/muscles/wrap_path.h"

namespace kinesim {

namespace {

// A moving point's location in its frame: each axis's function of its
// coordinate clamped to the coordinate's range (0 when no coordinate).
SimTK::Vec3 calcMovingLocation(const Model& model, const SimTK::State& s,
                               const PathPointDescription& p) {
  const ModelDescription& m = model.getDescription();
  SimTK::Vec3 r;
  for (int k = 0; k < 3; ++k) {
    double x = 0;
    const int c = p.locationCoordinates[k];
    if (c >= 0) {
      const CoordinateDescription& cd = m.coordinates[c];
      x = std::clamp(getCoordinateValue(model, s, c), cd.rangeMin, cd.rangeMax);
    }
    r[k] = p.locationFunctions[k]->calcValue(x);
  }
  return r;
}

// d(location in frame)/dq_k for axis k, at the unclamped q (OpenSim's rule).
double calcMovingDerivative(const Model& model, const SimTK::State& s,
                            const PathPointDescription& p, int k) {
  const int c = p.locationCoordinates[k];
  if (c < 0) return 0;
  return p.locationFunctions[k]->calcDerivative1(getCoordinateValue(model, s, c));
}

bool isActive(const Model& model, const SimTK::State& s, const PathPointDescription& p) {
  if (p.type != PathPointType::Conditional) return true;
  if (p.coordinate < 0) return false;
  const double q = getCoordinateValue(model, s, p.coordinate);
  return q >= p.rangeMin - 1e-5 && q <= p.rangeMax + 1e-5;
}

// One per thread for the calls that take no workspace.
PathWorkspace& getThreadWorkspace() {
  thread_local PathWorkspace ws;
  return ws;
}

}  // namespace

void calcActivePathPoints(const Model& model, const SimTK::State& s,
                          const GeometryPathDescription& path, PathWorkspace& ws) {
  ws.points.clear();
  ws.active.assign(path.points.size(), 0);
  for (size_t i = 0; i < path.points.size(); ++i) {
    const PathPointDescription& p = path.points[i];
    if (!isActive(model, s, p)) continue;
    ws.active[i] = 1;
    ActivePathPoint a;
    a.pointIndex = static_cast<int>(i);
    a.body = p.frame.body;
    const SimTK::Vec3 inFrame =
        p.type == PathPointType::Moving ? calcMovingLocation(model, s, p) : p.location;
    a.locationInBody = p.frame.X_BF * inFrame;
    a.locationInGround = model.getMobilizedBody(a.body).getBodyTransform(s) * a.locationInBody;
    ws.points.push_back(a);
  }
  if (!path.wraps.empty()) applyWrapObjects(model, s, path, ws);
}

void calcActivePathPoints(const Model& model, const SimTK::State& s,
                          const GeometryPathDescription& path, std::vector<ActivePathPoint>& out) {
  PathWorkspace& ws = getThreadWorkspace();
  calcActivePathPoints(model, s, path, ws);
  out.assign(ws.points.begin(), ws.points.end());
}

double calcPathLength(const std::vector<ActivePathPoint>& pts) {
  double length = 0;
  for (size_t i = 1; i < pts.size(); ++i) {
    const ActivePathPoint& a = pts[i - 1];
    const ActivePathPoint& b = pts[i];
    // Two tangent points of one wrap object: the path runs over its surface
    // (OpenSim compares wrap objects, not PathWraps).
    if (a.wrapObject >= 0 && b.wrapObject >= 0 && a.wrapObject == b.wrapObject)
      length += b.surfaceLength;
    else
      length += (b.locationInGround - a.locationInGround).norm();
  }
  return length;
}

double calcPathLength(const Model& model, const SimTK::State& s,
                      const GeometryPathDescription& path) {
  return calcPathLength(model, s, path, getThreadWorkspace());
}

double calcPathLength(const Model& model, const SimTK::State& s,
                      const GeometryPathDescription& path, PathWorkspace& ws) {
  calcActivePathPoints(model, s, path, ws);
  return calcPathLength(ws.points);
}

double calcPathLengtheningSpeed(const Model& model, const SimTK::State& s,
                                const GeometryPathDescription& path) {
  return calcPathLengtheningSpeed(model, s, path, getThreadWorkspace());
}

double calcPathLengtheningSpeed(const Model& model, const SimTK::State& s,
                                const GeometryPathDescription& path, PathWorkspace& ws) {
  calcActivePathPoints(model, s, path, ws);
  return calcComputedPathLengtheningSpeed(model, s, path, ws);
}

double calcComputedPathLengtheningSpeed(const Model& model, const SimTK::State& s,
                                        const GeometryPathDescription& path, PathWorkspace& ws) {
  const std::vector<ActivePathPoint>& pts = ws.points;
  std::vector<SimTK::Vec3>& vel = ws.velocities;
  vel.resize(pts.size());
  for (size_t i = 0; i < pts.size(); ++i) {
    // Tangent points move with their wrap object's body (OpenSim's rule: the
    // surface length's own rate is not added).
    const SimTK::MobilizedBody& mb = model.getMobilizedBody(pts[i].body);
    vel[i] = mb.findStationVelocityInGround(s, pts[i].locationInBody);
    if (pts[i].isWrapPoint()) continue;
    const PathPointDescription& p = path.points[pts[i].pointIndex];
    if (p.type == PathPointType::Moving) {
      // The point also slides on its body: add R_GF * d(r_F)/dt.
      SimTK::Vec3 rdotF;
      for (int k = 0; k < 3; ++k) {
        const int c = p.locationCoordinates[k];
        rdotF[k] =
            c < 0 ? 0 : calcMovingDerivative(model, s, p, k) * getCoordinateSpeed(model, s, c);
      }
      const SimTK::Rotation R_GF = mb.getBodyRotation(s) * p.frame.X_BF.R();
      vel[i] += R_GF * rdotF;
    }
  }
  double speed = 0;
  for (size_t i = 1; i < pts.size(); ++i) {
    const SimTK::Vec3 d = pts[i].locationInGround - pts[i - 1].locationInGround;
    const SimTK::Vec3 dv = vel[i] - vel[i - 1];
    const double dist = d.norm();
    speed += dist < SimTK::Eps ? dv.norm() : SimTK::dot(dv, d) / dist;
  }
  return speed;
}

void addInPathForces(const Model& model, const SimTK::State& s, const GeometryPathDescription& path,
                     double tension, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                     SimTK::Vector& mobilityForces) {
  addInPathForces(model, s, path, tension, bodyForces, mobilityForces, getThreadWorkspace());
}

void addInPathForces(const Model& model, const SimTK::State& s, const GeometryPathDescription& path,
                     double tension, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                     SimTK::Vector& mobilityForces, PathWorkspace& ws) {
  calcActivePathPoints(model, s, path, ws);
  addInComputedPathForces(model, s, path, tension, bodyForces, mobilityForces, ws);
}

void addInComputedPathForces(const Model& model, const SimTK::State& s,
                             const GeometryPathDescription& path, double tension,
                             SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                             SimTK::Vector& mobilityForces, const PathWorkspace& ws) {
  const std::vector<ActivePathPoint>& pts = ws.points;
  const SimTK::SimbodyMatterSubsystem& matter = model.getMatter();
  // A moving point pulled by force F (in ground) also pushes on its
  // coordinates: generalized force (R_GF * dr_F/dq_k) . F on q_k.
  auto addMovingPointForce = [&](const ActivePathPoint& a, const SimTK::Vec3& F) {
    if (a.isWrapPoint()) return;
    const PathPointDescription& p = path.points[a.pointIndex];
    if (p.type != PathPointType::Moving) return;
    const SimTK::Rotation R_GF =
        model.getMobilizedBody(a.body).getBodyRotation(s) * p.frame.X_BF.R();
    for (int k = 0; k < 3; ++k) {
      const int c = p.locationCoordinates[k];
      if (c < 0) continue;
      SimTK::Vec3 dr(0);
      dr[k] = calcMovingDerivative(model, s, p, k);
      mobilityForces[model.getCoordinateUIndex(c)] += SimTK::dot(R_GF * dr, F);
    }
  };
  for (size_t i = 0; i + 1 < pts.size(); ++i) {
    const ActivePathPoint& a = pts[i];
    const ActivePathPoint& b = pts[i + 1];
    const SimTK::Vec3 d = b.locationInGround - a.locationInGround;
    const double dist = d.norm();
    if (dist < SimTK::Eps) continue;
    const SimTK::Vec3 F = (tension / dist) * d;
    // As OpenSim: only segments that cross bodies apply forces (so a wrap's
    // surface part, on one body, applies none), and a moving point at either
    // end of such a segment also pushes its coordinates.
    if (a.body == b.body) continue;
    matter.addInStationForce(s, model.getMobilizedBodyIndex(a.body), a.locationInBody, F,
                             bodyForces);
    matter.addInStationForce(s, model.getMobilizedBodyIndex(b.body), b.locationInBody, -F,
                             bodyForces);
    addMovingPointForce(a, F);
    addMovingPointForce(b, -F);
  }
}

SimTK::Vector calcCouplingVector(const Model& model, const SimTK::State& s, int coordinate) {
  const ModelDescription& m = model.getDescription();
  const int nu = s.getNU();
  // Rows of the velocity constraint matrix G (G u = 0) of every enforced
  // constraint; the coordinate of interest is unlocked first, as OpenSim does.
  std::vector<Eigen::VectorXd> rows;
  for (int c = 0; c < model.getNumCoordinates(); ++c) {
    const CoordinateDescription& cd = m.coordinates[c];
    if (c == coordinate) continue;
    if (cd.locked || (cd.prescribed && cd.prescribedFunction)) {
      Eigen::VectorXd r = Eigen::VectorXd::Zero(nu);
      r[model.getCoordinateUIndex(c)] = 1;
      rows.push_back(r);
    }
  }
  for (const CouplerDescription& cp : m.couplers) {
    if (!cp.enforced) continue;
    double x[8] = {0};
    const int ni = static_cast<int>(std::min<size_t>(cp.independentCoordinates.size(), 8));
    for (int i = 0; i < ni; ++i) x[i] = getCoordinateValue(model, s, cp.independentCoordinates[i]);
    Eigen::VectorXd r = Eigen::VectorXd::Zero(nu);
    r[model.getCoordinateUIndex(cp.dependentCoordinate)] = 1;
    for (int i = 0; i < ni; ++i)
      r[model.getCoordinateUIndex(cp.independentCoordinates[i])] -=
          cp.scaleFactor * cp.function->calcPartialDerivative(&i, 1, x);
    rows.push_back(r);
  }
  // Project the unit speed of the coordinate onto G's null space (what
  // Simbody's projectU does with unit weights), then normalize it so the
  // coordinate's own entry is 1.
  Eigen::VectorXd u = Eigen::VectorXd::Zero(nu);
  u[model.getCoordinateUIndex(coordinate)] = 1;
  if (!rows.empty()) {
    Eigen::MatrixXd G(rows.size(), nu);
    for (size_t i = 0; i < rows.size(); ++i) G.row(i) = rows[i].transpose();
    const Eigen::VectorXd lambda =
        (G * G.transpose()).completeOrthogonalDecomposition().solve(G * u);
    u -= G.transpose() * lambda;
  }
  const double own = u[model.getCoordinateUIndex(coordinate)];
  SimTK::Vector out(nu, 0.0);
  if (std::fabs(own) > SimTK::SignificantReal)
    for (int i = 0; i < nu; ++i) out[i] = u[i] / own;
  return out;
}

double calcMomentArm(const Model& model, const SimTK::State& s, const GeometryPathDescription& path,
                     int coordinate) {
  return calcMomentArm(model, s, path, coordinate, getThreadWorkspace());
}

double calcMomentArm(const Model& model, const SimTK::State& s, const GeometryPathDescription& path,
                     int coordinate, PathWorkspace& ws) {
  const SimTK::SimbodyMatterSubsystem& matter = model.getMatter();
  SimTK::Vector_<SimTK::SpatialVec> bodyForces(matter.getNumBodies(), SimTK::SpatialVec(0));
  SimTK::Vector mobilityForces(s.getNU(), 0.0);
  addInPathForces(model, s, path, 1.0, bodyForces, mobilityForces, ws);
  SimTK::Vector f;
  matter.multiplyBySystemJacobianTranspose(s, bodyForces, f);
  f += mobilityForces;
  const SimTK::Vector C = calcCouplingVector(model, s, coordinate);
  return ~C * f;
}

void calcPathPolylineInGround(const Model& model, const SimTK::State& s, const PathWorkspace& ws,
                              std::vector<SimTK::Vec3>& out) {
  out.clear();
  const std::vector<ActivePathPoint>& pts = ws.points;
  for (size_t i = 0; i < pts.size(); ++i) {
    const ActivePathPoint& p = pts[i];
    const bool first = i + 1 < pts.size() && p.isWrapPoint() && pts[i + 1].pathWrap == p.pathWrap;
    if (first) continue;  // the surface points start at it
    if (p.isWrapPoint() && static_cast<size_t>(p.pathWrap) < ws.wraps.size()) {
      const PathWrapResult& w = ws.wraps[p.pathWrap];
      const SimTK::Transform& X_GB = model.getMobilizedBody(w.body).getBodyTransform(s);
      for (const SimTK::Vec3& q : w.surfacePoints) out.push_back(X_GB * q);
    }
    if (out.empty() || out.back() != p.locationInGround) out.push_back(p.locationInGround);
  }
}

}  // namespace kinesim
