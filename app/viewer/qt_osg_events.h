// Qt input as OpenSceneGraph event-queue input: mouse buttons, modifier
// keys and key symbols.
#pragma once

#include <Qt>

class QKeyEvent;

namespace kinesim::viewer {

// OSG numbers buttons 1 (left), 2 (middle), 3 (right); 0 for others.
unsigned toOsgButton(Qt::MouseButton button);
// osgGA::GUIEventAdapter::ModKeyMask bits.
unsigned toOsgModifiers(Qt::KeyboardModifiers modifiers);
// osgGA::GUIEventAdapter::KeySymbol, or the character for printable keys;
// 0 for keys OSG has no use for.
int toOsgKey(const QKeyEvent& event);

}  // namespace kinesim::viewer
