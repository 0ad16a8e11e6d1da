#include "tools/forward/pose_states.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/kinematics/motion_pose.h"
#include "tools/forward/state_layout.h"

namespace kinesim {

namespace {

// One row of value and speed columns from q and u per coordinate.
Table makeValueSpeedTable(const Model& model, double time, const std::vector<double>& q,
                          const std::vector<double>& u) {
  const StateLayout layout(model);
  std::vector<std::string> labels;
  std::vector<double> row;
  for (const StateVariable& v : layout.getVariables()) {
    if (v.kind == StateKind::Value) {
      labels.push_back(v.path);
      row.push_back(q[v.index]);
    } else if (v.kind == StateKind::Speed) {
      labels.push_back(v.path);
      row.push_back(u[v.index]);
    }
  }
  Table t(labels);
  t.setName("initial_states");
  t.setInDegrees(false);
  t.appendRow(time, row);
  return t;
}

std::vector<double> getCoordinateValues(const Model& model, const SimTK::State& s) {
  std::vector<double> q(model.getNumCoordinates());
  for (int c = 0; c < model.getNumCoordinates(); ++c) q[c] = s.getQ()[model.getCoordinateQIndex(c)];
  return q;
}

}  // namespace

Table makeStatesTableFromPose(const Model& model, const SimTK::State& pose, double time) {
  const int n = model.getNumCoordinates();
  std::vector<double> u(n);
  for (int c = 0; c < n; ++c) u[c] = pose.getU()[model.getCoordinateUIndex(c)];
  return makeValueSpeedTable(model, time, getCoordinateValues(model, pose), u);
}

Table makeStatesTableFromMotion(const Model& model, const Table& motion,
                                const std::string& motionName, double time) {
  const MotionColumns columns = findMotionColumns(model, motion);
  if (motion.getNumRows() == 0 || columns.getNumMatched() == 0)
    throw Error(motionName + ": the motion " +
                (motion.getNumRows() == 0 ? std::string("has no rows")
                                          : std::string("drives none of the model's coordinates")) +
                "; forward dynamics cannot start from it. Load a motion of this model.");
  const int rows = motion.getNumRows();
  const double first = motion.getTime(0);
  const double last = motion.getTime(rows - 1);
  const double t = std::clamp(time, first, last);
  auto poseAt = [&](double at) {
    SimTK::State s = model.getDefaultState();
    setPoseFromMotion(model, motion, columns, at, s);
    return getCoordinateValues(model, s);
  };
  const std::vector<double> q = poseAt(t);
  std::vector<double> u(q.size(), 0.0);
  if (rows > 1 && last > first) {
    // One mean row spacing either side, kept inside the motion: a central
    // difference inside, a one-sided one at the ends.
    const double h = (last - first) / (rows - 1);
    const double lo = std::max(first, t - h);
    const double hi = std::min(last, t + h);
    const std::vector<double> qLo = poseAt(lo);
    const std::vector<double> qHi = poseAt(hi);
    for (size_t c = 0; c < q.size(); ++c) u[c] = (qHi[c] - qLo[c]) / (hi - lo);
  }
  return makeValueSpeedTable(model, t, q, u);
}

}  // namespace kinesim
