#include "app/viewer/qt_osg_events.h"

#include <QKeyEvent>
#include <osgGA/GUIEventAdapter>

namespace kinesim::viewer {

using Key = osgGA::GUIEventAdapter::KeySymbol;
using Mod = osgGA::GUIEventAdapter::ModKeyMask;

unsigned toOsgButton(Qt::MouseButton button) {
  switch (button) {
    case Qt::LeftButton:
      return 1;
    case Qt::MiddleButton:
      return 2;
    case Qt::RightButton:
      return 3;
    default:
      return 0;
  }
}

unsigned toOsgModifiers(Qt::KeyboardModifiers modifiers) {
  unsigned mask = 0;
  if (modifiers & Qt::ShiftModifier) mask |= Mod::MODKEY_SHIFT;
  if (modifiers & Qt::ControlModifier) mask |= Mod::MODKEY_CTRL;
  if (modifiers & Qt::AltModifier) mask |= Mod::MODKEY_ALT;
  if (modifiers & Qt::MetaModifier) mask |= Mod::MODKEY_META;
  return mask;
}

int toOsgKey(const QKeyEvent& event) {
  switch (event.key()) {
    case Qt::Key_Left:
      return Key::KEY_Left;
    case Qt::Key_Right:
      return Key::KEY_Right;
    case Qt::Key_Up:
      return Key::KEY_Up;
    case Qt::Key_Down:
      return Key::KEY_Down;
    case Qt::Key_Home:
      return Key::KEY_Home;
    case Qt::Key_Shift:
      return Key::KEY_Shift_L;
    case Qt::Key_Control:
      return Key::KEY_Control_L;
    case Qt::Key_Alt:
      return Key::KEY_Alt_L;
    default:
      break;
  }
  const QString text = event.text();
  if (text.size() == 1 && text[0].unicode() >= 0x20 && text[0].unicode() < 0x7f)
    return text[0].unicode();
  return 0;
}

}  // namespace kinesim::viewer
