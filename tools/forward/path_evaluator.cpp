#include "tools/forward/path_evaluator.h"

#include <algorithm>

namespace kinesim {

PathEvaluator::PathEvaluator(const ModelDescription& m, const GeometryPathDescription& path) {
  for (const PathPointDescription& d : path.points) {
    Point p;
    p.type = d.type;
    p.body = d.frame.body;
    p.X_BF = fast::Transform(d.frame.X_BF);
    p.location = fast::Vec3(d.location);
    p.locationInBody = p.X_BF * p.location;
    p.coordinate = d.coordinate;
    p.rangeMin = d.rangeMin;
    p.rangeMax = d.rangeMax;
    for (int k = 0; k < 3; ++k) {
      p.functions[k] = d.locationFunctions[k];
      p.coordinates[k] = d.locationCoordinates[k];
      if (p.coordinates[k] >= 0) {
        p.clampMin[k] = m.coordinates[p.coordinates[k]].rangeMin;
        p.clampMax[k] = m.coordinates[p.coordinates[k]].rangeMax;
      }
    }
    points_.push_back(p);
  }
  active_.reserve(points_.size());
}

void PathEvaluator::calcLengthAndSpeed(const TreeDynamics& tree, const double* q,
                                       const double* qdot, double& length, double& speed) {
  active_.clear();
  for (size_t i = 0; i < points_.size(); ++i) {
    const Point& p = points_[i];
    if (p.type == PathPointType::Conditional) {
      if (p.coordinate < 0) continue;
      const double c = q[p.coordinate];
      if (!(c >= p.rangeMin - 1e-5 && c <= p.rangeMax + 1e-5)) continue;
    }
    fast::Vec3 inBody = p.locationInBody;
    fast::Vec3 rdotF, dr;
    if (p.type == PathPointType::Moving) {
      fast::Vec3 inFrame;
      for (int k = 0; k < 3; ++k) {
        const int c = p.coordinates[k];
        const double x = c >= 0 ? std::clamp(q[c], p.clampMin[k], p.clampMax[k]) : 0.0;
        inFrame[k] = p.functions[k] ? p.functions[k]->calcValue(x) : 0.0;
        if (c >= 0 && p.functions[k]) {
          dr[k] = p.functions[k]->calcDerivative1(q[c]);
          rdotF[k] = dr[k] * qdot[c];
        }
      }
      inBody = p.X_BF * inFrame;
    }
    Active a;
    a.point = static_cast<int>(i);
    a.dr = dr;
    a.x = tree.findStationLocation(p.body, inBody);
    a.v = tree.calcStationVelocity(p.body, a.x);
    if (p.type == PathPointType::Moving) a.v += tree.getRotation(p.body) * (p.X_BF.R * rdotF);
    active_.push_back(a);
  }
  length = speed = 0;
  for (size_t i = 1; i < active_.size(); ++i) {
    const fast::Vec3 d = active_[i].x - active_[i - 1].x;
    const fast::Vec3 dv = active_[i].v - active_[i - 1].v;
    const double dist = d.norm();
    length += dist;
    speed += dist < SimTK::Eps ? dv.norm() : fast::dot(dv, d) / dist;
  }
}

void PathEvaluator::addForces(const TreeDynamics& tree, const double* C, double tension,
                              double* rhs) const {
  const int ni = tree.getNumIndependent();
  // A moving point pulled by F also pushes on its coordinates:
  // (R_GF dr_F/dq_c) . F on q_c, then through C onto θ.
  auto addMovingPointForce = [&](const Active& a, const fast::Vec3& F) {
    const Point& p = points_[a.point];
    if (p.type != PathPointType::Moving) return;
    const fast::Mat33 R_GF = tree.getRotation(p.body) * p.X_BF.R;
    for (int k = 0; k < 3; ++k) {
      const int c = p.coordinates[k];
      if (c < 0 || !p.functions[k]) continue;
      fast::Vec3 dr;
      dr[k] = a.dr[k];
      const double force = fast::dot(R_GF * dr, F);
      for (int i = 0; i < ni; ++i) rhs[i] += force * C[c * ni + i];
    }
  };
  for (size_t i = 0; i + 1 < active_.size(); ++i) {
    const Active& a = active_[i];
    const Active& b = active_[i + 1];
    const fast::Vec3 d = b.x - a.x;
    const double dist = d.norm();
    if (dist < SimTK::Eps) continue;
    const int bodyA = points_[a.point].body, bodyB = points_[b.point].body;
    if (bodyA == bodyB) continue;
    const fast::Vec3 F = (tension / dist) * d;
    tree.addPointForce(bodyA, a.x, F, rhs);
    tree.addPointForce(bodyB, b.x, -F, rhs);
    addMovingPointForce(a, F);
    addMovingPointForce(b, -F);
  }
}

}  // namespace kinesim
