// A muscle drawn as a thin lit tube through its current path points,
// coloured by activation. The geometry object stays; each update rewrites
// its arrays in place, which is far cheaper than rebuilding nodes per frame.
#pragma once

#include <vector>

#include <osg/Geometry>
#include <osg/ref_ptr>

#include <SimTKcommon.h>

namespace kinesim::viewer {

// OpenSim's convention: blue at activation 0, red at 1 (clamped).
osg::Vec4 getActivationColor(double activation);

class MuscleTube {
 public:
  MuscleTube(double radius, int sides);
  osg::Geometry* getGeometry() const { return geometry_.get(); }
  // Reroutes the tube through `points` (ground); coincident points are
  // skipped. Fewer than two distinct points draw nothing.
  void setPath(const std::vector<SimTK::Vec3>& points);
  void setColor(const osg::Vec4& color);

 private:
  double radius_;
  int sides_;
  osg::ref_ptr<osg::Geometry> geometry_;
  osg::ref_ptr<osg::Vec3Array> vertices_;
  osg::ref_ptr<osg::Vec3Array> normals_;
  osg::ref_ptr<osg::Vec4Array> colors_;
  osg::ref_ptr<osg::DrawElementsUInt> triangles_;
  std::vector<osg::Vec3> centers_;  // reused between updates
};

}  // namespace kinesim::viewer
