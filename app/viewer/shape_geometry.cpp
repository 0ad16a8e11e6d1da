#include "app/viewer/shape_geometry.h"

#include <cmath>

#include <osg/BlendFunc>
#include <osg/Depth>
#include <osg/LineWidth>
#include <osg/Material>
#include <osg/ShapeDrawable>

#include "app/viewer/scene_style.h"

namespace kinesim::viewer {

namespace {

osg::ref_ptr<osg::StateSet> makeUnlitLineStateSet(float width) {
  osg::ref_ptr<osg::StateSet> ss = new osg::StateSet;
  ss->setMode(GL_LIGHTING, osg::StateAttribute::OFF | osg::StateAttribute::PROTECTED);
  ss->setAttributeAndModes(new osg::LineWidth(width));
  return ss;
}

osg::ref_ptr<osg::ShapeDrawable> makeShapeDrawable(osg::Shape* shape, int detail) {
  osg::ref_ptr<osg::TessellationHints> hints = new osg::TessellationHints;
  hints->setDetailRatio(static_cast<float>(detail) / 10.0f);
  osg::ref_ptr<osg::ShapeDrawable> d = new osg::ShapeDrawable(shape, hints);
  d->setUseDisplayList(false);
  d->setUseVertexBufferObjects(true);
  return d;
}

void addLine(osg::Vec3Array& v, osg::Vec4Array& c, const osg::Vec3& a, const osg::Vec3& b,
             const osg::Vec4& color) {
  v.push_back(a);
  v.push_back(b);
  c.push_back(color);
  c.push_back(color);
}

osg::ref_ptr<osg::Geometry> makeLineGeometry(osg::Vec3Array* vertices, osg::Vec4Array* colors) {
  osg::ref_ptr<osg::Geometry> g = new osg::Geometry;
  g->setVertexArray(vertices);
  g->setColorArray(colors, osg::Array::BIND_PER_VERTEX);
  g->addPrimitiveSet(new osg::DrawArrays(GL_LINES, 0, static_cast<int>(vertices->size())));
  g->setUseDisplayList(false);
  g->setUseVertexBufferObjects(true);
  return g;
}

}  // namespace

osg::ref_ptr<osg::StateSet> makeSurfaceStateSet(const osg::Vec4& color) {
  osg::ref_ptr<osg::StateSet> ss = new osg::StateSet;
  osg::ref_ptr<osg::Material> m = new osg::Material;
  m->setColorMode(osg::Material::OFF);
  m->setDiffuse(osg::Material::FRONT_AND_BACK, color);
  m->setAmbient(osg::Material::FRONT_AND_BACK,
                osg::Vec4(color.r() * 0.35f, color.g() * 0.35f, color.b() * 0.35f, color.a()));
  m->setSpecular(osg::Material::FRONT_AND_BACK, osg::Vec4(0.12f, 0.12f, 0.12f, color.a()));
  m->setShininess(osg::Material::FRONT_AND_BACK, 24.0f);
  ss->setAttributeAndModes(m);
  if (color.a() < 1.0f) {
    ss->setAttributeAndModes(new osg::BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA));
    ss->setAttributeAndModes(new osg::Depth(osg::Depth::LESS, 0.0, 1.0, false));
    ss->setRenderingHint(osg::StateSet::TRANSPARENT_BIN);
  }
  return ss;
}

osg::ref_ptr<osg::Geometry> makeSphereGeometry(double radius, int rings, int segments) {
  // One indexed triangle list: a single draw call per sphere. (A
  // ShapeDrawable sphere is a strip per ring, and Mesa's llvmpipe pays
  // dearly per draw call: 53 markers of ShapeDrawable cost 70 ms a frame.)
  osg::ref_ptr<osg::Vec3Array> vertices = new osg::Vec3Array;
  osg::ref_ptr<osg::Vec3Array> normals = new osg::Vec3Array;
  for (int i = 0; i <= rings; ++i) {
    const double polar = osg::PI * i / rings;
    for (int j = 0; j <= segments; ++j) {
      const double azimuth = 2 * osg::PI * j / segments;
      const osg::Vec3 n(static_cast<float>(std::sin(polar) * std::cos(azimuth)),
                        static_cast<float>(std::cos(polar)),
                        static_cast<float>(std::sin(polar) * std::sin(azimuth)));
      normals->push_back(n);
      vertices->push_back(n * static_cast<float>(radius));
    }
  }
  osg::ref_ptr<osg::DrawElementsUShort> triangles = new osg::DrawElementsUShort(GL_TRIANGLES);
  const int row = segments + 1;
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      const unsigned short a = i * row + j, b = a + 1, c = a + row, d = c + 1;
      // Counter-clockwise seen from outside: going down a ring (a to c)
      // then around (a to b) turns inward, so the order is a, b, c.
      if (i > 0) {  // at the top pole a and b coincide
        triangles->push_back(a);
        triangles->push_back(b);
        triangles->push_back(c);
      }
      if (i + 1 < rings) {  // at the bottom pole c and d coincide
        triangles->push_back(b);
        triangles->push_back(d);
        triangles->push_back(c);
      }
    }
  osg::ref_ptr<osg::Geometry> g = new osg::Geometry;
  g->setVertexArray(vertices);
  g->setNormalArray(normals, osg::Array::BIND_PER_VERTEX);
  g->addPrimitiveSet(triangles);
  g->setUseDisplayList(false);
  g->setUseVertexBufferObjects(true);
  return g;
}

osg::ref_ptr<osg::Geode> makeAnalyticShape(const GeometryDescription& g) {
  const SimTK::Vec3& d = g.dimensions;
  const float x = static_cast<float>(d[0]), y = static_cast<float>(d[1]),
              z = static_cast<float>(d[2]);
  osg::ref_ptr<osg::ShapeDrawable> drawable;
  switch (g.shape) {
    case GeometryShape::Mesh:
      return nullptr;
    case GeometryShape::Brick:
      drawable = makeShapeDrawable(new osg::Box(osg::Vec3(), 2 * x, 2 * y, 2 * z), 10);
      break;
    case GeometryShape::Sphere: {
      osg::ref_ptr<osg::Geode> geode = new osg::Geode;
      geode->addDrawable(makeSphereGeometry(x, 16, 24));
      return geode;
    }
    case GeometryShape::Cylinder: {
      // osg::Cylinder's axis is z; OpenSim's is y.
      osg::ref_ptr<osg::Cylinder> c = new osg::Cylinder(osg::Vec3(), x, 2 * y);
      c->setRotation(osg::Quat(-osg::PI_2, osg::X_AXIS));
      drawable = makeShapeDrawable(c.get(), 10);
      break;
    }
    case GeometryShape::Ellipsoid: {
      // A unit sphere with the radii baked into its vertices; the normal of
      // an ellipsoid at r * u (u on the unit sphere) is u / r per axis,
      // normalized.
      osg::ref_ptr<osg::Geometry> sphere = makeSphereGeometry(1.0, 16, 24);
      osg::Vec3Array* v = dynamic_cast<osg::Vec3Array*>(sphere->getVertexArray());
      osg::Vec3Array* n = dynamic_cast<osg::Vec3Array*>(sphere->getNormalArray());
      for (size_t i = 0; i < v->size(); ++i) {
        osg::Vec3& p = (*v)[i];
        (*n)[i].set(p.x() / x, p.y() / y, p.z() / z);
        (*n)[i].normalize();
        p.set(p.x() * x, p.y() * y, p.z() * z);
      }
      osg::ref_ptr<osg::Geode> holder = new osg::Geode;
      holder->addDrawable(sphere);
      return holder;
    }
  }
  osg::ref_ptr<osg::Geode> geode = new osg::Geode;
  geode->addDrawable(drawable);
  return geode;
}

osg::ref_ptr<osg::Geode> makeAxesGeode(double length) {
  const float l = static_cast<float>(length);
  osg::ref_ptr<osg::Vec3Array> v = new osg::Vec3Array;
  osg::ref_ptr<osg::Vec4Array> c = new osg::Vec4Array;
  addLine(*v, *c, osg::Vec3(), osg::Vec3(l, 0, 0), osg::Vec4(1, 0.2f, 0.2f, 1));
  addLine(*v, *c, osg::Vec3(), osg::Vec3(0, l, 0), osg::Vec4(0.2f, 1, 0.2f, 1));
  addLine(*v, *c, osg::Vec3(), osg::Vec3(0, 0, l), osg::Vec4(0.3f, 0.4f, 1, 1));
  osg::ref_ptr<osg::Geode> geode = new osg::Geode;
  geode->addDrawable(makeLineGeometry(v.get(), c.get()));
  geode->setStateSet(makeUnlitLineStateSet(2.0f));
  return geode;
}

osg::ref_ptr<osg::Geode> makeFloorGrid(double y, double halfSize, double spacing) {
  osg::ref_ptr<osg::Vec3Array> v = new osg::Vec3Array;
  osg::ref_ptr<osg::Vec4Array> c = new osg::Vec4Array;
  const int n = static_cast<int>(std::lround(halfSize / spacing));
  const float h = static_cast<float>(n * spacing), fy = static_cast<float>(y);
  for (int i = -n; i <= n; ++i) {
    const float s = static_cast<float>(i * spacing);
    const osg::Vec4& color = i == 0 ? kFloorAxisColor : kFloorColor;
    addLine(*v, *c, osg::Vec3(s, fy, -h), osg::Vec3(s, fy, h), color);
    addLine(*v, *c, osg::Vec3(-h, fy, s), osg::Vec3(h, fy, s), color);
  }
  osg::ref_ptr<osg::Geode> geode = new osg::Geode;
  geode->addDrawable(makeLineGeometry(v.get(), c.get()));
  geode->setStateSet(makeUnlitLineStateSet(1.0f));
  return geode;
}

}  // namespace kinesim::viewer
