// The curve of a ControlLinear's nodes, edited with the mouse:
// - left-press on a node selects it and drags it (its time stays between
//   its neighbours' so the nodes stay in order);
// - left-press elsewhere adds a node there (and drags it);
// - right-click on a node, or Delete with a node selected, removes it;
// - the other selected controls are drawn faded behind the current one;
// - the min/max bounds (default_min/default_max) are drawn as dashed lines;
//   use_steps controls are drawn as steps.
// The widget does not change the ControlSet itself: it asks its owner (the
// ExcitationEditor) through the signals, and is told to repaint.
#pragma once

#include <QPointF>
#include <QWidget>
#include <vector>

#include "tools/forward/control_set.h"

namespace kinesim {

class ControlCurveEditor : public QWidget {
  Q_OBJECT
 public:
  explicit ControlCurveEditor(QWidget* parent = nullptr);

  // The set shown (not owned; null shows nothing), the controls drawn and
  // the one edited (an index into set->controls, or -1).
  void setControls(const ControlSet* set, std::vector<int> shown, int current);
  int getCurrentControl() const { return current_; }
  int getSelectedNode() const { return selectedNode_; }
  void setSelectedNode(int node);

  // The axes: time over [t0, t1] and value over [v0, v1] (the curve's and
  // bounds' extent plus a margin unless set with setValueRange).
  void setTimeRange(double t0, double t1);
  double getStartTime() const { return t0_; }
  double getEndTime() const { return t1_; }
  void setValueRange(double v0, double v1);

  // Widget pixel <-> (time, value).
  QPointF toPixel(double t, double value) const;
  QPointF toValue(const QPointF& pixel) const;
  // The current control's node within `radius` pixels of `pixel`, or -1.
  int findNodeAt(const QPointF& pixel, double radius = 6) const;

 signals:
  void nodeAddRequested(int control, double t, double value);
  void nodeMoveRequested(int control, int node, double t, double value);
  void nodeRemoveRequested(int control, int node);
  void nodeSelected(int control, int node);
  // The mouse let go of a node after adding or moving it.
  void dragFinished(int control);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;

 private:
  QRectF plotRect() const;
  void updateValueRange();
  const Control* currentControl() const;

  const ControlSet* set_ = nullptr;
  std::vector<int> shown_;
  int current_ = -1;
  int selectedNode_ = -1;
  bool dragging_ = false;
  double t0_ = 0, t1_ = 1;
  double v0_ = -0.1, v1_ = 1.1;
  bool fixedValueRange_ = false;
};

}  // namespace kinesim
