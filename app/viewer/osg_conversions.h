// Simbody's column-vector transforms as OpenSceneGraph's row-vector
// matrices (OSG multiplies v * M, so the rotation goes in transposed).
#pragma once

#include <osg/Matrixd>
#include <osg/Vec3d>

#include <SimTKcommon.h>

namespace kinesim::viewer {

inline osg::Vec3d toOsg(const SimTK::Vec3& v) { return osg::Vec3d(v[0], v[1], v[2]); }

inline osg::Matrixd toOsg(const SimTK::Transform& X) {
  const SimTK::Mat33& R = X.R().asMat33();
  const SimTK::Vec3& p = X.p();
  return osg::Matrixd(R(0, 0), R(1, 0), R(2, 0), 0,  //
                      R(0, 1), R(1, 1), R(2, 1), 0,  //
                      R(0, 2), R(1, 2), R(2, 2), 0,  //
                      p[0], p[1], p[2], 1);
}

}  // namespace kinesim::viewer
