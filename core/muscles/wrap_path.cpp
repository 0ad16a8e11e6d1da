#include "core/muscles/wrap_path.h"

#include <algorithm>

namespace kinesim {

namespace {

// Removes the two tangent points of PathWrap k, if the path has them.
void removeWrapPoints(std::vector<ActivePathPoint>& points, int k) {
  for (size_t j = 0; j < points.size(); ++j) {
    if (points[j].pathWrap == k) {
      points.erase(points.begin() + j, points.begin() + std::min(points.size(), j + 2));
      return;
    }
  }
}

// Index in `points` of path point `pointIndex`, or -1.
int findPoint(const std::vector<ActivePathPoint>& points, int pointIndex) {
  for (size_t j = 0; j < points.size(); ++j)
    if (points[j].pointIndex == pointIndex) return static_cast<int>(j);
  return -1;
}

ActivePathPoint makeWrapPoint(int k, const PathWrapDescription& pw, const WrapObjectDescription& wo,
                              const SimTK::Transform& X_GB, const SimTK::Vec3& r,
                              double surfaceLength) {
  ActivePathPoint p;
  p.pathWrap = k;
  p.wrapObject = pw.wrapObject;
  p.body = wo.body;
  p.locationInBody = r;
  p.locationInGround = X_GB * r;
  p.surfaceLength = surfaceLength;
  return p;
}

// Wraps PathWrap k over its object (OpenSim's inner loop). Returns false
// where OpenSim gives up on the whole path (no active point in the range).
bool applyOneWrap(const Model& model, const SimTK::State& s, const GeometryPathDescription& path,
                  int k, PathWorkspace& ws) {
  const ModelDescription& md = model.getDescription();
  const PathWrapDescription& pw = path.wraps[k];
  const WrapObjectDescription& wo = md.wrapObjects[pw.wrapObject];
  PathWrapResult& result = ws.wraps[k];
  std::vector<ActivePathPoint>& points = ws.points;
  result.lastStatus = WrapStatus::NoWrap;
  removeWrapPoints(points, k);
  if (!wo.active) {
    result.wrapped = false;
    result.surfacePoints.clear();
    return true;
  }

  // The range, as indices into the path's points (OpenSim would fail on an
  // end past the last point; it is clamped here).
  const int numPoints = static_cast<int>(path.points.size());
  const int wrapStart = pw.rangeBegin < 1 ? 0 : pw.rangeBegin - 1;
  const int wrapEnd = std::min(numPoints - 1, pw.rangeEnd < 1 ? numPoints - 1 : pw.rangeEnd - 1);
  int first = wrapStart;
  while (first <= wrapEnd && !ws.active[first]) ++first;
  if (first > wrapEnd) return false;
  int last = wrapEnd;
  while (last >= wrapStart && !ws.active[last]) --last;
  if (last < wrapStart) return false;
  const int start = findPoint(points, first);
  const int end = findPoint(points, last);
  if (start < 0 || end < 0) return false;

  const SimTK::Transform& X_GB = model.getMobilizedBody(wo.body).getBodyTransform(s);
  WrapSettings settings;
  settings.method = parseWrapMethod(pw.method);
  settings.singleWrap = path.wraps.size() == 1;
  bool found = false;
  int insertAt = -1;
  double minChange = SimTK::Infinity;
  for (int i1 = start; i1 < end; ++i1) {
    const ActivePathPoint& a = points[i1];
    const ActivePathPoint& b = points[i1 + 1];
    if (a.wrapObject >= 0 && b.wrapObject >= 0 && a.wrapObject == b.wrapObject) continue;
    WrapLineResult& c = ws.candidate;
    const WrapStatus status =
        wrapSegment(wo, settings, X_GB.shiftBaseStationToFrame(a.locationInGround),
                    X_GB.shiftBaseStationToFrame(b.locationInGround), c);
    result.lastStatus = status;
    if (status == WrapStatus::MandatoryWrap) {
      // The segment passes through the object: it must wrap (the first such
      // segment, if several do).
      std::swap(ws.best, c);
      found = true;
      insertAt = i1 + 1;
      break;
    }
    if (status == WrapStatus::Wrapped) {
      // Keep the segment whose length grows least (NaN never wins).
      const double straight = (a.locationInGround - b.locationInGround).norm();
      double wrapped = (a.locationInGround - X_GB * c.r1).norm();
      wrapped += c.length;
      wrapped += (b.locationInGround - X_GB * c.r2).norm();
      const double change = wrapped - straight;
      if (change < minChange) {
        std::swap(ws.best, c);
        found = true;
        insertAt = i1 + 1;
        minChange = change;
      }
    }
  }

  // As OpenSim, a chosen wrap without surface points (a degenerate
  // ellipsoid wrap) counts as no wrap.
  found = found && !ws.best.surfacePoints.empty();
  result.wrapped = found;
  result.body = wo.body;
  result.surfacePoints.clear();
  if (!found) return true;
  result.surfacePoints.assign(ws.best.surfacePoints.begin(), ws.best.surfacePoints.end());
  points.insert(points.begin() + insertAt, makeWrapPoint(k, pw, wo, X_GB, ws.best.r1, 0.0));
  points.insert(points.begin() + insertAt + 1,
                makeWrapPoint(k, pw, wo, X_GB, ws.best.r2, ws.best.length));
  return true;
}

}  // namespace

void applyWrapObjects(const Model& model, const SimTK::State& s,
                      const GeometryPathDescription& path, PathWorkspace& ws) {
  const int n = static_cast<int>(path.wraps.size());
  if (n < 1) return;
  // Grow only: shrinking would free the surface point buffers.
  if (static_cast<int>(ws.wraps.size()) < n) ws.wraps.resize(n);
  for (int k = 0; k < n; ++k) {
    ws.wraps[k].wrapped = false;
    ws.wraps[k].surfacePoints.clear();
    ws.wraps[k].lastStatus = WrapStatus::NoWrap;
  }
  ws.order.resize(n);
  for (int i = 0; i < n; ++i) ws.order[i] = i;

  const int maxPasses = n < 2 ? 1 : 8;
  double lastLength = SimTK::Infinity;
  for (int pass = 0; pass < maxPasses; ++pass) {
    for (int i = 0; i < n; ++i)
      if (!applyOneWrap(model, s, path, ws.order[i], ws)) return;
    const double length = calcPathLength(ws.points);
    if (std::abs(length - lastLength) < 0.0005) break;
    lastLength = length;
    // The swap rule looks at the wraps in the order they were just applied.
    if (pass == 0 && n > 1 && ws.wraps[ws.order[0]].lastStatus == WrapStatus::NoWrap &&
        ws.wraps[ws.order[1]].lastStatus == WrapStatus::InsideRadius) {
      ws.order[0] = 1;
      ws.order[1] = 0;
      // OpenSim removes PathWrap 0's points (it would do so itself next).
      removeWrapPoints(ws.points, 0);
      ws.wraps[0].wrapped = false;
      ws.wraps[0].surfacePoints.clear();
    }
  }
}

}  // namespace kinesim
