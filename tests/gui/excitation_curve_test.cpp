// The node curve widget alone: its pixel mapping, and that the mouse only
// asks (signals) and never changes the ControlSet itself.
#include "app/excitation/control_curve_editor.h"

#include <QMouseEvent>
#include <QSignalSpy>
#include <QTest>

#include "gui/gui_test_support.h"

namespace kinesim {
namespace {

class ControlCurveEditorTest : public test::GuiTest {};

ControlSet makeSet() {
  ControlSet set;
  Control c;
  c.name = "a.excitation";
  c.xNodes = {{0.0, 0.0}, {0.5, 1.0}, {1.0, 0.25}};
  set.controls.push_back(c);
  return set;
}

TEST_F(ControlCurveEditorTest, MapsBetweenPixelsAndValues) {
  ControlCurveEditor w;
  w.resize(400, 300);
  w.setTimeRange(0, 2);
  w.setValueRange(-1, 1);
  const QPointF p = w.toPixel(0.5, 0.25);
  const QPointF back = w.toValue(p);
  EXPECT_NEAR(back.x(), 0.5, 1e-12);
  EXPECT_NEAR(back.y(), 0.25, 1e-12);
  // Later time is further right, larger value higher up.
  EXPECT_GT(w.toPixel(1.0, 0).x(), w.toPixel(0.5, 0).x());
  EXPECT_LT(w.toPixel(0, 0.5).y(), w.toPixel(0, 0).y());
}

TEST_F(ControlCurveEditorTest, MouseAsksAndDoesNotEdit) {
  ControlSet set = makeSet();
  const ControlSet original = set;
  ControlCurveEditor w;
  w.resize(400, 300);
  w.setTimeRange(0, 1);
  w.setControls(&set, {0}, 0);
  QSignalSpy add(&w, &ControlCurveEditor::nodeAddRequested);
  QSignalSpy move(&w, &ControlCurveEditor::nodeMoveRequested);
  QSignalSpy remove(&w, &ControlCurveEditor::nodeRemoveRequested);
  EXPECT_EQ(w.findNodeAt(w.toPixel(0.5, 1.0) + QPointF(3, -2)), 1);
  EXPECT_EQ(w.findNodeAt(w.toPixel(0.75, 0.5)), -1);

  const QPointF empty = w.toPixel(0.75, 0.5);
  QMouseEvent press(QEvent::MouseButtonPress, empty, w.mapToGlobal(empty), Qt::LeftButton,
                    Qt::LeftButton, Qt::NoModifier);
  QCoreApplication::sendEvent(&w, &press);
  ASSERT_EQ(add.count(), 1);
  EXPECT_NEAR(add.at(0).at(1).toDouble(), 0.75, 1e-9);
  EXPECT_NEAR(add.at(0).at(2).toDouble(), 0.5, 1e-9);
  EXPECT_EQ(w.getSelectedNode(), 2);  // where the new node goes
  const QPointF to = w.toPixel(0.8, 0.1);
  QMouseEvent drag(QEvent::MouseMove, to, w.mapToGlobal(to), Qt::NoButton, Qt::LeftButton,
                   Qt::NoModifier);
  QCoreApplication::sendEvent(&w, &drag);
  ASSERT_EQ(move.count(), 1);
  EXPECT_EQ(move.at(0).at(1).toInt(), 2);
  QMouseEvent release(QEvent::MouseButtonRelease, to, w.mapToGlobal(to), Qt::LeftButton,
                      Qt::NoButton, Qt::NoModifier);
  QCoreApplication::sendEvent(&w, &release);

  const QPointF node = w.toPixel(1.0, 0.25);
  QMouseEvent right(QEvent::MouseButtonPress, node, w.mapToGlobal(node), Qt::RightButton,
                    Qt::RightButton, Qt::NoModifier);
  QCoreApplication::sendEvent(&w, &right);
  ASSERT_EQ(remove.count(), 1);
  EXPECT_EQ(remove.at(0).at(1).toInt(), 2);
  EXPECT_EQ(set, original);

  // Paints (offscreen) without trouble, steps included.
  set.controls[0].useSteps = true;
  const QImage image = w.grab().toImage();
  EXPECT_FALSE(image.isNull());
}

}  // namespace
}  // namespace kinesim
