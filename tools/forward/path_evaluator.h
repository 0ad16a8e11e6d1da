// A muscle's or path actuator's path in the free-coordinate formulation:
// length, lengthening speed and the generalized forces of a tension along
// it, with the same rules as core/muscles/geometry_path.cpp (conditional
// points active within their range +-1e-5, moving points at their functions
// of the clamped coordinate, derivatives at the unclamped one; forces only
// on segments that cross bodies, and a moving point's push on its
// coordinates), on TreeDynamics' kinematics instead of a Simbody state.
// Paths that wrap are not handled here (the tool uses the full formulation
// for them).
#pragma once

#include <vector>

#include <Simbody.h>

#include "core/model/model_description.h"
#include "tools/forward/tree_dynamics.h"

namespace kinesim {

class PathEvaluator {
 public:
  PathEvaluator(const ModelDescription& model, const GeometryPathDescription& path);

  // Finds the active points at q, their positions and velocities (the tree
  // must hold the kinematics of q and qdot), and returns the path's length
  // and lengthening speed.
  void calcLengthAndSpeed(const TreeDynamics& tree, const double* q, const double* qdot,
                          double& length, double& speed);
  // Adds the generalized forces (in θ) of `tension` along the path as last
  // computed. C is the coupling matrix (coordinates x θ, row-major).
  void addForces(const TreeDynamics& tree, const double* C, double tension, double* rhs) const;

 private:
  struct Point {
    PathPointType type = PathPointType::Fixed;
    int body = 0;
    fast::Transform X_BF;
    fast::Vec3 location;        // in the frame
    fast::Vec3 locationInBody;  // fixed and conditional points
    int coordinate = -1;        // Conditional
    double rangeMin = 0, rangeMax = 0;
    FunctionPtr functions[3];  // Moving
    int coordinates[3] = {-1, -1, -1};
    double clampMin[3] = {0, 0, 0}, clampMax[3] = {0, 0, 0};
  };
  struct Active {
    int point = -1;
    fast::Vec3 x, v;  // ground
    fast::Vec3 dr;    // moving points: d(location in frame)_k / dq of axis k's coordinate
  };

  std::vector<Point> points_;
  std::vector<Active> active_;
};

}  // namespace kinesim
