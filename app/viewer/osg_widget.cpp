#include "app/viewer/osg_widget.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QWheelEvent>

#include "app/viewer/qt_osg_events.h"

namespace kinesim::viewer {

namespace {
// A press and release closer than this (widget pixels) is a click, not a
// drag of the camera.
constexpr double kClickTolerance = 4.0;
}  // namespace

OsgWidget::OsgWidget(QWidget* parent) : QOpenGLWidget(parent) {
  // Qt's default surface format gives a compatibility context, which OSG's
  // fixed-function build needs (a core profile draws only the clear colour).
  setFocusPolicy(Qt::ClickFocus);
  setMinimumSize(64, 64);
}

OsgWidget::~OsgWidget() { destroyViewer(); }

void OsgWidget::initializeGL() {
  viewer_ = std::make_unique<SceneViewer>(static_cast<int>(width() * getPixelScale()),
                                          static_cast<int>(height() * getPixelScale()));
  // Qt destroys the context when the widget changes window; OSG's objects
  // must go with it, while it is still current.
  connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, &OsgWidget::destroyViewer,
          Qt::DirectConnection);
  emit viewerCreated();
}

void OsgWidget::destroyViewer() {
  if (!viewer_) return;
  makeCurrent();
  emit viewerAboutToBeDestroyed();
  viewer_.reset();
  doneCurrent();
}

void OsgWidget::resizeGL(int, int) {
  if (!viewer_) return;
  viewer_->resize(static_cast<int>(width() * getPixelScale()),
                  static_cast<int>(height() * getPixelScale()));
  emit framebufferResized();
}

void OsgWidget::paintGL() {
  if (!viewer_) return;
  emit aboutToRenderFrame();
  viewer_->renderFrame(defaultFramebufferObject());
}

QPointF OsgWidget::toFramebuffer(const QPointF& widgetPosition) const {
  return widgetPosition * getPixelScale();
}

void OsgWidget::setModifiers(Qt::KeyboardModifiers modifiers) {
  if (viewer_)
    viewer_->getEventQueue()->getCurrentEventState()->setModKeyMask(toOsgModifiers(modifiers));
}

void OsgWidget::mousePressEvent(QMouseEvent* event) {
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

void OsgWidget::mouseMoveEvent(QMouseEvent* event) {
  // Without mouse tracking Qt only reports moves while a button is held, so
  // hovering never costs a frame.
  if ((event->position() - pressPosition_).manhattanLength() > kClickTolerance) dragged_ = true;
  if (!viewer_) return;
  setModifiers(event->modifiers());
  const QPointF p = toFramebuffer(event->position());
  viewer_->getEventQueue()->mouseMotion(static_cast<float>(p.x()), static_cast<float>(p.y()));
  update();
}

void OsgWidget::mouseReleaseEvent(QMouseEvent* event) {
  if (!viewer_) return;
  setModifiers(event->modifiers());
  const QPointF p = toFramebuffer(event->position());
  viewer_->getEventQueue()->mouseButtonRelease(static_cast<float>(p.x()), static_cast<float>(p.y()),
                                               toOsgButton(event->button()));
  if (event->button() == Qt::LeftButton && !dragged_) emit clicked(p);
  update();
}

void OsgWidget::mouseDoubleClickEvent(QMouseEvent* event) {
  // A double click is two clicks here; OSG's double-click handling is not
  // used, and the second press must still pair with its release.
  mousePressEvent(event);
}

void OsgWidget::wheelEvent(QWheelEvent* event) {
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

void OsgWidget::keyPressEvent(QKeyEvent* event) {
  const int key = toOsgKey(*event);
  if (!viewer_ || key == 0) {
    QOpenGLWidget::keyPressEvent(event);
    return;
  }
  setModifiers(event->modifiers());
  viewer_->getEventQueue()->keyPress(key);
  emit userInteracted();
  update();
}

void OsgWidget::keyReleaseEvent(QKeyEvent* event) {
  const int key = toOsgKey(*event);
  if (!viewer_ || key == 0 || event->isAutoRepeat()) {
    QOpenGLWidget::keyReleaseEvent(event);
    return;
  }
  setModifiers(event->modifiers());
  viewer_->getEventQueue()->keyRelease(key);
  update();
}

}  // namespace kinesim::viewer
