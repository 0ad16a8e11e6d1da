#include "app/viewer/osg_window.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QWheelEvent>

#include "app/viewer/qt_osg_events.h"

namespace kinesim::viewer {

namespace {
// A press and release closer than this (window pixels) is a click, not a
// drag of the camera.
constexpr double kClickTolerance = 4.0;
}  // namespace

// Qt's default surface format gives a compatibility context, which OSG's
// fixed-function build needs (a core profile draws only the clear colour).
// NoPartialUpdate: OSG redraws everything into the window's back buffer.
OsgWindow::OsgWindow() : QOpenGLWindow(QOpenGLWindow::NoPartialUpdate) {}

OsgWindow::~OsgWindow() { destroyViewer(); }

void OsgWindow::initializeGL() {
  viewer_ = std::make_unique<SceneViewer>(static_cast<int>(width() * getPixelScale()),
                                          static_cast<int>(height() * getPixelScale()));
  // Should Qt destroy the context before the window, OSG's objects must go
  // with it while it is still current.
  connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, &OsgWindow::destroyViewer,
          Qt::DirectConnection);
  emit viewerCreated();
}

void OsgWindow::destroyViewer() {
  if (!viewer_) return;
  makeCurrent();
  emit viewerAboutToBeDestroyed();
  viewer_.reset();
  doneCurrent();
}

void OsgWindow::resizeGL(int, int) {
  if (!viewer_) return;
  viewer_->resize(static_cast<int>(width() * getPixelScale()),
                  static_cast<int>(height() * getPixelScale()));
  emit framebufferResized();
}

void OsgWindow::paintGL() {
  if (!viewer_) return;
  emit aboutToRenderFrame();
  viewer_->renderFrame(defaultFramebufferObject());
}

QImage OsgWindow::renderToImage() {
  if (!viewer_ || !isValid()) return QImage();
  makeCurrent();
  paintGL();
  // Reads the buffer just drawn (nothing has swapped it).
  return grabFramebuffer();
}

QPointF OsgWindow::toFramebuffer(const QPointF& windowPosition) const {
  return windowPosition * getPixelScale();
}

void OsgWindow::setModifiers(Qt::KeyboardModifiers modifiers) {
  if (viewer_)
    viewer_->getEventQueue()->getCurrentEventState()->setModKeyMask(toOsgModifiers(modifiers));
}

void OsgWindow::mousePressEvent(QMouseEvent* event) {
  pressPosition_ = event->position();
  dragged_ = false;
  if (!viewer_) return;
  setModifiers(event->modifiers());
  const QPointF p = toFramebuffer(event->position());
  viewer_->getEventQueue()->mouseButtonPress(static_cast<float>(p.x()), static_cast<float>(p.y()),
                                             toOsgButton(event->button()));
  emit userInteracted();
  update();
}

void OsgWindow::mouseMoveEvent(QMouseEvent* event) {
  // Qt reports moves only while a button is held (no mouse tracking), so
  // hovering never costs a frame.
  if ((event->position() - pressPosition_).manhattanLength() > kClickTolerance) dragged_ = true;
  if (!viewer_ || event->buttons() == Qt::NoButton) return;
  setModifiers(event->modifiers());
  const QPointF p = toFramebuffer(event->position());
  viewer_->getEventQueue()->mouseMotion(static_cast<float>(p.x()), static_cast<float>(p.y()));
  update();
}

void OsgWindow::mouseReleaseEvent(QMouseEvent* event) {
  if (!viewer_) return;
  setModifiers(event->modifiers());
  const QPointF p = toFramebuffer(event->position());
  viewer_->getEventQueue()->mouseButtonRelease(static_cast<float>(p.x()), static_cast<float>(p.y()),
                                               toOsgButton(event->button()));
  if (event->button() == Qt::LeftButton && !dragged_) emit clicked(p);
  update();
}

void OsgWindow::mouseDoubleClickEvent(QMouseEvent* event) {
  // A double click is two clicks here; OSG's double-click handling is not
  // used, and the second press must still pair with its release.
  mousePressEvent(event);
}

void OsgWindow::wheelEvent(QWheelEvent* event) {
  if (!viewer_) return;
  const int delta = event->angleDelta().y();
  if (delta == 0) return;
  setModifiers(event->modifiers());
  viewer_->getEventQueue()->mouseScroll(delta > 0 ? osgGA::GUIEventAdapter::SCROLL_UP
                                                  : osgGA::GUIEventAdapter::SCROLL_DOWN);
  emit userInteracted();
  update();
  event->accept();
}

void OsgWindow::keyPressEvent(QKeyEvent* event) {
  const int key = toOsgKey(*event);
  if (!viewer_ || key == 0) {
    QOpenGLWindow::keyPressEvent(event);
    return;
  }
  setModifiers(event->modifiers());
  viewer_->getEventQueue()->keyPress(key);
  emit userInteracted();
  update();
}

void OsgWindow::keyReleaseEvent(QKeyEvent* event) {
  const int key = toOsgKey(*event);
  if (!viewer_ || key == 0 || event->isAutoRepeat()) {
    QOpenGLWindow::keyReleaseEvent(event);
    return;
  }
  setModifiers(event->modifiers());
  viewer_->getEventQueue()->keyRelease(key);
  update();
}

}  // namespace kinesim::viewer
