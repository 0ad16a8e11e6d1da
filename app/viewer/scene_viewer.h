// An OpenSceneGraph viewer drawing into whatever OpenGL framebuffer is
// current (a QOpenGLWidget's, or an offscreen one for screenshots):
// single-threaded, an embedded graphics window, a trackball camera (left
// drag orbits, middle drag pans, right drag or the wheel zooms). It knows
// nothing of Qt or of models; the caller makes its GL context current
// around renderFrame() and the destructor.
#pragma once

#include <optional>

#include <osg/Node>
#include <osg/ref_ptr>
#include <osgGA/EventQueue>
#include <osgGA/TrackballManipulator>
#include <osgViewer/Viewer>

#include "app/viewer/camera_views.h"
#include "app/viewer/scene_tags.h"

namespace kinesim::viewer {

class SceneViewer {
 public:
  SceneViewer(int width, int height);
  // Releases the scene's GL objects: the context must be current.
  ~SceneViewer();
  SceneViewer(const SceneViewer&) = delete;
  SceneViewer& operator=(const SceneViewer&) = delete;

  void setSceneData(osg::Node* root);
  void resize(int width, int height);  // framebuffer pixels
  int getWidth() const { return width_; }
  int getHeight() const { return height_; }
  double getAspectRatio() const;

  // Draws one frame into framebuffer object `fbo` (0: the default one),
  // after handling the queued input events.
  void renderFrame(unsigned fbo);
  osgGA::EventQueue* getEventQueue() const;

  CameraPose getCameraPose() const;
  // Also becomes the pose the space key returns to.
  void setCameraPose(const CameraPose& pose);

  // A point in ground in framebuffer pixels: x right, y down from the top
  // left corner (QImage's convention), z the depth from 0 (near) to 1.
  osg::Vec3d projectToWindow(const osg::Vec3d& pointInGround) const;
  // The tagged item under a framebuffer pixel (same convention), if any.
  std::optional<SceneTag> pick(double x, double y) const;

 private:
  // The manipulator moves the camera during a frame; queries between
  // frames use its current pose.
  void syncCameraFromManipulator() const;

  osg::ref_ptr<osgViewer::Viewer> viewer_;
  osg::ref_ptr<osgViewer::GraphicsWindowEmbedded> window_;
  osg::ref_ptr<osgGA::TrackballManipulator> manipulator_;
  int width_;
  int height_;
};

}  // namespace kinesim::viewer
