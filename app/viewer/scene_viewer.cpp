#include "app/viewer/scene_viewer.h"

#include <algorithm>

#include <osgUtil/IntersectionVisitor>
#include <osgUtil/LineSegmentIntersector>

#include "app/viewer/scene_style.h"

namespace kinesim::viewer {

SceneViewer::SceneViewer(int width, int height)
    : viewer_(new osgViewer::Viewer),
      manipulator_(new osgGA::TrackballManipulator),
      width_(std::max(width, 1)),
      height_(std::max(height, 1)) {
  window_ = viewer_->setUpViewerAsEmbeddedInWindow(0, 0, width_, height_);
  // One thread: the caller's, with its context current. Draws only when
  // asked (renderFrame), never in a loop of its own.
  viewer_->setThreadingModel(osgViewer::Viewer::SingleThreaded);
  viewer_->setKeyEventSetsDone(0);  // Escape must not "quit" an embedded view
  viewer_->setQuitEventSetsDone(false);
  osg::Camera* camera = viewer_->getCamera();
  camera->setClearColor(kBackgroundColor);
  camera->setCullMask(kDrawMask);
  // A released drag must not keep spinning: that would need a frame loop.
  manipulator_->setAllowThrow(false);
  manipulator_->setAutoComputeHomePosition(false);
  viewer_->setCameraManipulator(manipulator_, false);
  resize(width_, height_);
}

SceneViewer::~SceneViewer() {
  // Delete the GL objects now, while the caller's context is current; the
  // context id may be reused by the next viewer.
  if (osg::Node* scene = viewer_->getSceneData()) scene->releaseGLObjects(window_->getState());
  viewer_->setSceneData(nullptr);
  // The viewer's own destructor closes the window, flushing what remains.
}

void SceneViewer::setSceneData(osg::Node* root) { viewer_->setSceneData(root); }

void SceneViewer::resize(int width, int height) {
  width_ = std::max(width, 1);
  height_ = std::max(height, 1);
  window_->resized(0, 0, width_, height_);
  window_->getEventQueue()->windowResize(0, 0, width_, height_);
  osg::Camera* camera = viewer_->getCamera();
  camera->setViewport(0, 0, width_, height_);
  // Near and far are recomputed from the scene's bounds every frame.
  camera->setProjectionMatrixAsPerspective(kFieldOfViewY, getAspectRatio(), 0.01, 100.0);
}

double SceneViewer::getAspectRatio() const { return static_cast<double>(width_) / height_; }

void SceneViewer::renderFrame(unsigned fbo) {
  window_->setDefaultFboId(fbo);
  viewer_->frame();
}

osgGA::EventQueue* SceneViewer::getEventQueue() const { return window_->getEventQueue(); }

CameraPose SceneViewer::getCameraPose() const {
  CameraPose pose;
  manipulator_->getTransformation(pose.eye, pose.center, pose.up);
  return pose;
}

void SceneViewer::setCameraPose(const CameraPose& pose) {
  manipulator_->setTransformation(pose.eye, pose.center, pose.up);
  manipulator_->setHomePosition(pose.eye, pose.center, pose.up);
  syncCameraFromManipulator();
}

void SceneViewer::syncCameraFromManipulator() const {
  viewer_->getCamera()->setViewMatrix(manipulator_->getInverseMatrix());
}

osg::Vec3d SceneViewer::projectToWindow(const osg::Vec3d& pointInGround) const {
  syncCameraFromManipulator();
  const osg::Camera* camera = viewer_->getCamera();
  const osg::Matrixd toWindow = camera->getViewMatrix() * camera->getProjectionMatrix() *
                                camera->getViewport()->computeWindowMatrix();
  const osg::Vec3d w = pointInGround * toWindow;
  return osg::Vec3d(w.x(), height_ - w.y(), w.z());
}

std::optional<SceneTag> SceneViewer::pick(double x, double y) const {
  syncCameraFromManipulator();
  // OSG's window coordinates have y up from the bottom edge.
  osg::ref_ptr<osgUtil::LineSegmentIntersector> intersector =
      new osgUtil::LineSegmentIntersector(osgUtil::Intersector::WINDOW, x, height_ - y);
  osgUtil::IntersectionVisitor visitor(intersector.get());
  visitor.setTraversalMask(kPickMask);
  viewer_->getCamera()->accept(visitor);
  // Intersections are sorted near to far: the first tagged one is what the
  // user sees under the cursor.
  for (const osgUtil::LineSegmentIntersector::Intersection& hit : intersector->getIntersections())
    if (std::optional<SceneTag> tag = findSceneTag(hit.nodePath)) return tag;
  return std::nullopt;
}

}  // namespace kinesim::viewer
