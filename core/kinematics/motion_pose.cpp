#include "core/kinematics/motion_pose.h"

#include <algorithm>

#include "core/kinematics/kinematics.h"

namespace kinesim {

int MotionColumns::getNumMatched() const {
  int n = 0;
  for (int c : coordinate) n += c >= 0 ? 1 : 0;
  return n;
}

namespace {
bool endsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}
}  // namespace

MotionColumns findMotionColumns(const Model& model, const Table& motion) {
  const ModelDescription& m = model.getDescription();
  MotionColumns out;
  out.inDegrees = motion.isInDegrees();
  out.coordinate.assign(m.coordinates.size(), -1);
  const std::vector<std::string>& labels = motion.getLabels();
  for (size_t c = 0; c < m.coordinates.size(); ++c) {
    const std::string& name = m.coordinates[c].name;
    const std::string path = m.getCoordinatePath(static_cast<int>(c));
    for (size_t col = 0; col < labels.size() && out.coordinate[c] < 0; ++col) {
      const std::string& l = labels[col];
      if (l == name || l == path + "/value" || endsWith(l, "/" + name + "/value") ||
          endsWith(l, "/" + name))
        out.coordinate[c] = static_cast<int>(col);
    }
  }
  return out;
}

void setPoseFromMotion(const Model& model, const Table& motion, const MotionColumns& columns,
                       double time, SimTK::State& s) {
  const ModelDescription& m = model.getDescription();
  const int n = motion.getNumRows();
  if (n > 0) {
    const std::vector<double>& times = motion.getTimes();
    int hi = static_cast<int>(std::upper_bound(times.begin(), times.end(), time) - times.begin());
    int lo = std::max(0, hi - 1);
    hi = std::min(hi, n - 1);
    const double span = times[hi] - times[lo];
    const double w = span > 0 ? std::clamp((time - times[lo]) / span, 0.0, 1.0) : 0.0;
    for (size_t c = 0; c < m.coordinates.size(); ++c) {
      const int col = columns.coordinate[c];
      if (col < 0) continue;
      double v = (1 - w) * motion.getValue(lo, col) + w * motion.getValue(hi, col);
      if (columns.inDegrees && m.coordinates[c].motionType == MotionType::Rotational)
        v *= SimTK::Pi / 180;
      setCoordinateValueRaw(model, s, static_cast<int>(c), v);
    }
  }
  // Dependent coordinates the motion does not hold follow their couplers;
  // the ones it holds keep the motion's values (IK holds them softly).
  bool missingDependent = false;
  for (size_t c = 0; c < m.coordinates.size(); ++c)
    missingDependent |= columns.coordinate[c] < 0 && m.isDependent(static_cast<int>(c));
  if (missingDependent) {
    std::vector<double> keep = getCoordinateValues(model, s);
    enforceCouplers(model, s);
    for (size_t c = 0; c < m.coordinates.size(); ++c)
      if (columns.coordinate[c] >= 0) setCoordinateValueRaw(model, s, static_cast<int>(c), keep[c]);
  }
  model.getSystem().realize(s, SimTK::Stage::Position);
}

}  // namespace kinesim
