#include <QGuiApplication>
#include <QOffscreenSurface>
#include <QOpenGLContext>

#include "app/viewer/model_view.h"
#include "app/viewer/osg_model_view.h"
#include "app/viewer/placeholder_view.h"

namespace kinesim {

bool canCreateOpenGLView(QString* reason) {
  auto fail = [&](const QString& why) {
    if (reason) *reason = why;
    return false;
  };
  if (!qEnvironmentVariableIsEmpty("KINESIM_NO_OPENGL"))
    return fail(QObject::tr("OpenGL is turned off (KINESIM_NO_OPENGL is set)."));
  // The offscreen and minimal platforms cannot give a QOpenGLWidget a
  // context, and showing one there crashes inside Qt.
  const QString platform = QGuiApplication::platformName();
  if (platform == "offscreen" || platform == "minimal")
    return fail(QObject::tr("the '%1' platform has no OpenGL.").arg(platform));
  QOpenGLContext context;
  if (!context.create()) return fail(QObject::tr("no OpenGL context could be created."));
  // OSG here is a fixed-function build: a core profile would draw nothing.
  if (context.format().profile() == QSurfaceFormat::CoreProfile)
    return fail(QObject::tr("only a core-profile OpenGL context is available."));
  QOffscreenSurface surface;
  surface.setFormat(context.format());
  surface.create();
  if (!surface.isValid() || !context.makeCurrent(&surface))
    return fail(QObject::tr("the OpenGL context cannot be made current."));
  context.doneCurrent();
  return true;
}

ModelView* createModelView(ModelDocument& document, QWidget* parent) {
  QString reason;
  if (!canCreateOpenGLView(&reason)) return new PlaceholderView(reason, parent);
  return new OsgModelView(document, parent);
}

}  // namespace kinesim
