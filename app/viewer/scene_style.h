// The look of the 3D view in one place: colours, sizes and the node masks
// that decide what is drawn and what a click can pick. Tests read the same
// constants to classify pixels, so they change together.
#pragma once

#include <osg/Vec4>

namespace kinesim::viewer {

// A solid clear colour (not a gradient) so that "background" is one exact
// value in a captured frame.
inline const osg::Vec4 kBackgroundColor(0.16f, 0.18f, 0.22f, 1.0f);
inline const osg::Vec4 kFloorColor(0.36f, 0.39f, 0.44f, 1.0f);
inline const osg::Vec4 kFloorAxisColor(0.50f, 0.53f, 0.58f, 1.0f);
// OpenSim draws model markers pink; experimental markers get a colour far
// from both the markers and the blue-to-red muscles.
inline const osg::Vec4 kModelMarkerColor(1.0f, 0.6f, 0.8f, 1.0f);
inline const osg::Vec4 kExperimentalMarkerColor(0.1f, 0.85f, 0.9f, 1.0f);
inline const osg::Vec4 kSelectionEmission(0.45f, 0.35f, 0.0f, 1.0f);

inline constexpr double kMarkerRadius = 0.01;              // m, OpenSim's default
inline constexpr double kExperimentalMarkerRadius = 0.01;  // m
inline constexpr double kMuscleRadius = 0.004;             // m
inline constexpr double kBodyFrameAxisLength = 0.1;        // m
inline constexpr double kFloorHalfSize = 2.0;              // m
inline constexpr double kFloorSpacing = 0.1;               // m
inline constexpr double kFieldOfViewY = 30.0;              // degrees

// Node masks: the camera draws everything with kDrawMask; clicks only see
// nodes with kPickMask (the floor and frame axes are never picked). A hidden
// node has mask 0.
inline constexpr unsigned kDrawMask = 0x1;
inline constexpr unsigned kPickMask = 0x2;
inline constexpr unsigned kPickableMask = kDrawMask | kPickMask;

}  // namespace kinesim::viewer
