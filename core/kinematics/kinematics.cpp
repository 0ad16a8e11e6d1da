#include "core/kinematics/kinematics.h"

#include <algorithm>

namespace kinesim {

double getCoordinateValue(const Model& model, const SimTK::State& s, int c) {
  return s.getQ()[model.getCoordinateQIndex(c)];
}

double getCoordinateSpeed(const Model& model, const SimTK::State& s, int c) {
  return s.getU()[model.getCoordinateUIndex(c)];
}

void setCoordinateValueRaw(const Model& model, SimTK::State& s, int c, double value) {
  s.updQ()[model.getCoordinateQIndex(c)] = value;
}

void setCoordinateSpeedRaw(const Model& model, SimTK::State& s, int c, double speed) {
  s.updU()[model.getCoordinateUIndex(c)] = speed;
}

void setCoordinateValuesRaw(const Model& model, SimTK::State& s, const std::vector<double>& v) {
  SimTK::Vector& q = s.updQ();
  for (int c = 0; c < model.getNumCoordinates(); ++c) q[model.getCoordinateQIndex(c)] = v[c];
}

std::vector<double> getCoordinateValues(const Model& model, const SimTK::State& s) {
  std::vector<double> v(model.getNumCoordinates());
  for (int c = 0; c < model.getNumCoordinates(); ++c) v[c] = getCoordinateValue(model, s, c);
  return v;
}

void enforceCouplers(const Model& model, SimTK::State& s) {
  const ModelDescription& m = model.getDescription();
  const size_t n = m.couplers.size();
  std::vector<bool> done(n, false);
  for (size_t pass = 0; pass < n; ++pass) {
    bool any = false;
    for (size_t k = 0; k < n; ++k) {
      const CouplerDescription& cp = m.couplers[k];
      if (done[k] || !cp.enforced) continue;
      bool ready = true;
      for (int ind : cp.independentCoordinates)
        for (size_t o = 0; o < n; ++o)
          if (o != k && !done[o] && m.couplers[o].enforced &&
              m.couplers[o].dependentCoordinate == ind)
            ready = false;
      if (!ready) continue;
      double x[8] = {0};
      double xd[8] = {0};
      const int ni = static_cast<int>(std::min<size_t>(cp.independentCoordinates.size(), 8));
      for (int i = 0; i < ni; ++i) {
        x[i] = getCoordinateValue(model, s, cp.independentCoordinates[i]);
        xd[i] = getCoordinateSpeed(model, s, cp.independentCoordinates[i]);
      }
      const int dep = cp.dependentCoordinate;
      setCoordinateValueRaw(model, s, dep, cp.scaleFactor * cp.function->calcValue(x));
      double ud = 0;
      for (int i = 0; i < ni; ++i)
        ud += cp.scaleFactor * cp.function->calcPartialDerivative(&i, 1, x) * xd[i];
      setCoordinateSpeedRaw(model, s, dep, ud);
      done[k] = true;
      any = true;
    }
    if (!any) break;
  }
}

bool setCoordinateValue(const Model& model, SimTK::State& s, int c, double value) {
  const ModelDescription& m = model.getDescription();
  const CoordinateDescription& cd = m.coordinates[c];
  if (cd.locked || m.isDependent(c)) return false;
  if (cd.clamped) value = std::clamp(value, cd.rangeMin, cd.rangeMax);
  setCoordinateValueRaw(model, s, c, value);
  enforceCouplers(model, s);
  return true;
}

bool setCoordinateSpeed(const Model& model, SimTK::State& s, int c, double speed) {
  const ModelDescription& m = model.getDescription();
  if (m.coordinates[c].locked || m.isDependent(c)) return false;
  setCoordinateSpeedRaw(model, s, c, speed);
  enforceCouplers(model, s);
  return true;
}

const SimTK::Transform& getBodyTransformInGround(const Model& model, const SimTK::State& s,
                                                 int body) {
  model.getSystem().realize(s, SimTK::Stage::Position);
  return model.getMobilizedBody(body).getBodyTransform(s);
}

SimTK::Vec3 calcLocationInGround(const Model& model, const SimTK::State& s, const FrameRef& frame,
                                 const SimTK::Vec3& location) {
  return getBodyTransformInGround(model, s, frame.body) * (frame.X_BF * location);
}

SimTK::Vec3 calcMarkerLocationInGround(const Model& model, const SimTK::State& s, int marker) {
  const MarkerDescription& mk = model.getDescription().markers[marker];
  return calcLocationInGround(model, s, mk.frame, mk.location);
}

SimTK::Vec3 calcMarkerVelocityInGround(const Model& model, const SimTK::State& s, int marker) {
  model.getSystem().realize(s, SimTK::Stage::Velocity);
  const MarkerDescription& mk = model.getDescription().markers[marker];
  return model.getMobilizedBody(mk.frame.body)
      .findStationVelocityInGround(s, mk.getLocationInBody());
}

}  // namespace kinesim
