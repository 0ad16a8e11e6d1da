// The simple shapes of the view: analytic display geometry (brick, sphere,
// cylinder, ellipsoid as OpenSim defines them), marker spheres, body-frame
// axes and the floor grid, plus the surface materials they are drawn with.
#pragma once

#include <osg/Geode>
#include <osg/Geometry>
#include <osg/StateSet>
#include <osg/Vec4>
#include <osg/ref_ptr>

#include "core/model/model_description.h"

namespace kinesim::viewer {

// A lit, slightly glossy surface; translucent (sorted, no depth writes) when
// alpha < 1.
osg::ref_ptr<osg::StateSet> makeSurfaceStateSet(const osg::Vec4& color);

// A sphere of the given radius at the origin, drawn in one call. The
// default tessellation is smooth enough for a marker at the zoom a fit gives.
osg::ref_ptr<osg::Geometry> makeSphereGeometry(double radius, int rings = 8, int segments = 12);

// The analytic shapes in their own frame: Brick (half-lengths), Sphere,
// Cylinder (radius, half-height, along y as in OpenSim), Ellipsoid (radii).
// Null for a mesh.
osg::ref_ptr<osg::Geode> makeAnalyticShape(const GeometryDescription& g);

// Red, green and blue lines along x, y and z, unlit.
osg::ref_ptr<osg::Geode> makeAxesGeode(double length);

// A square grid in ground's x-z plane at height y (OpenSim's y is up), with
// the lines through the origin a little brighter. Unlit.
osg::ref_ptr<osg::Geode> makeFloorGrid(double y, double halfSize, double spacing);

}  // namespace kinesim::viewer
