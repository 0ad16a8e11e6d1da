#include "app/viewer/camera_views.h"

#include <algorithm>
#include <cmath>

namespace kinesim::viewer {

osg::Vec3d CameraPose::getDirection() const {
  osg::Vec3d d = center - eye;
  d.normalize();
  return d;
}

void getPresetAxes(CameraPreset preset, osg::Vec3d& direction, osg::Vec3d& up) {
  switch (preset) {
    case CameraPreset::Front:
      direction.set(-1, 0, 0);
      up.set(0, 1, 0);
      return;
    case CameraPreset::Side:
      direction.set(0, 0, -1);
      up.set(0, 1, 0);
      return;
    case CameraPreset::Top:
      direction.set(0, -1, 0);
      up.set(1, 0, 0);
      return;
  }
}

CameraPose fitBoxInView(const osg::BoundingBox& box, const osg::Vec3d& direction,
                        const osg::Vec3d& up, double fovyDegrees, double aspect, double margin) {
  osg::Vec3d d = direction;
  d.normalize();
  osg::Vec3d right = d ^ up;
  right.normalize();
  const osg::Vec3d trueUp = right ^ d;
  const double tanY = std::tan(osg::DegreesToRadians(fovyDegrees) / 2);
  const double tanX = tanY * aspect;
  const osg::Vec3d center = box.valid() ? osg::Vec3d(box.center()) : osg::Vec3d();
  // The eye sits at center - distance * d. A corner at depth z (along d,
  // from the centre) and offsets x, y is inside the view when
  // |x| <= (distance + z) tanX and |y| <= (distance + z) tanY.
  double distance = 1.0;
  if (box.valid()) {
    distance = 0;
    for (unsigned i = 0; i < 8; ++i) {
      const osg::Vec3d c = osg::Vec3d(box.corner(i)) - center;
      const double x = std::fabs(c * right) * margin, y = std::fabs(c * trueUp) * margin;
      const double z = c * d;
      distance = std::max({distance, x / tanX - z, y / tanY - z});
    }
    distance = std::max(distance, 0.05);
  }
  return CameraPose{center - d * distance, center, trueUp};
}

}  // namespace kinesim::viewer
