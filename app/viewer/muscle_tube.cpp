#include "app/viewer/muscle_tube.h"

#include <algorithm>
#include <cmath>

namespace kinesim::viewer {

namespace {

// Any unit vector perpendicular to t.
osg::Vec3 makePerpendicular(const osg::Vec3& t) {
  const osg::Vec3 axis = std::fabs(t.x()) < 0.9f ? osg::X_AXIS : osg::Y_AXIS;
  osg::Vec3 n = t ^ axis;
  n.normalize();
  return n;
}

}  // namespace

osg::Vec4 getActivationColor(double activation) {
  const float a = static_cast<float>(std::clamp(activation, 0.0, 1.0));
  return osg::Vec4(a, 0.0f, 1.0f - a, 1.0f);
}

MuscleTube::MuscleTube(double radius, int sides)
    : radius_(radius),
      sides_(sides),
      geometry_(new osg::Geometry),
      vertices_(new osg::Vec3Array),
      normals_(new osg::Vec3Array),
      colors_(new osg::Vec4Array(1)),
      triangles_(new osg::DrawElementsUInt(GL_TRIANGLES)) {
  geometry_->setVertexArray(vertices_);
  geometry_->setNormalArray(normals_, osg::Array::BIND_PER_VERTEX);
  geometry_->setColorArray(colors_, osg::Array::BIND_OVERALL);
  geometry_->addPrimitiveSet(triangles_);
  // Rewritten every pose: no display list to recompile, buffers re-uploaded
  // when dirtied.
  geometry_->setUseDisplayList(false);
  geometry_->setUseVertexBufferObjects(true);
  geometry_->setDataVariance(osg::Object::DYNAMIC);
  setColor(getActivationColor(0));
}

void MuscleTube::setColor(const osg::Vec4& color) {
  if ((*colors_)[0] == color) return;
  (*colors_)[0] = color;
  colors_->dirty();
}

void MuscleTube::setPath(const std::vector<SimTK::Vec3>& points) {
  centers_.clear();
  for (const SimTK::Vec3& p : points) {
    const osg::Vec3 c(static_cast<float>(p[0]), static_cast<float>(p[1]), static_cast<float>(p[2]));
    if (centers_.empty() || (c - centers_.back()).length2() > 1e-12f) centers_.push_back(c);
  }
  vertices_->clear();
  normals_->clear();
  triangles_->clear();
  const int n = static_cast<int>(centers_.size());
  if (n >= 2) {
    // The ring's reference direction is carried from point to point
    // (projected onto each new ring plane) so the tube does not twist.
    osg::Vec3 reference;
    for (int i = 0; i < n; ++i) {
      osg::Vec3 t = centers_[std::min(i + 1, n - 1)] - centers_[std::max(i - 1, 0)];
      t.normalize();
      if (i == 0) reference = makePerpendicular(t);
      osg::Vec3 u = reference - t * (reference * t);
      if (u.length2() < 1e-8f) u = makePerpendicular(t);
      u.normalize();
      reference = u;
      const osg::Vec3 w = t ^ u;
      for (int k = 0; k < sides_; ++k) {
        const double angle = 2 * M_PI * k / sides_;
        const osg::Vec3 radial =
            u * static_cast<float>(std::cos(angle)) + w * static_cast<float>(std::sin(angle));
        vertices_->push_back(centers_[i] + radial * static_cast<float>(radius_));
        normals_->push_back(radial);
      }
    }
    for (int i = 0; i + 1 < n; ++i) {
      for (int k = 0; k < sides_; ++k) {
        const unsigned a = i * sides_ + k, b = i * sides_ + (k + 1) % sides_;
        const unsigned c = a + sides_, d = b + sides_;
        for (unsigned index : {a, b, d, a, d, c}) triangles_->push_back(index);
      }
    }
  }
  vertices_->dirty();
  normals_->dirty();
  triangles_->dirty();
  geometry_->dirtyBound();
}

}  // namespace kinesim::viewer
