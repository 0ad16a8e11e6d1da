// Where the camera goes for a view preset and for fit-to-model, in OpenSim's
// axes: y up, x the model's forward, z its right.
#pragma once

#include <osg/BoundingBox>
#include <osg/Vec3d>

#include "app/viewer/model_view.h"

namespace kinesim::viewer {

struct CameraPose {
  osg::Vec3d eye;
  osg::Vec3d center;
  osg::Vec3d up;
  osg::Vec3d getDirection() const;  // unit, from eye to center
};

// Front: looking at the model's face (from +x); Side: at its right side
// (from +z, forward to the screen's right); Top: from above, forward up.
void getPresetAxes(CameraPreset preset, osg::Vec3d& direction, osg::Vec3d& up);

// The pose looking along `direction` that just fits `box` (with a margin)
// into a perspective view of vertical field `fovyDegrees` and width/height
// `aspect`; the orbit centre is the box centre.
CameraPose fitBoxInView(const osg::BoundingBox& box, const osg::Vec3d& direction,
                        const osg::Vec3d& up, double fovyDegrees, double aspect,
                        double margin = 1.08);

}  // namespace kinesim::viewer
