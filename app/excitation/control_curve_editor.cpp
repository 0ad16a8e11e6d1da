#include "app/excitation/control_curve_editor.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <cmath>

namespace kinesim {

namespace {
constexpr double kMarginLeft = 48, kMarginRight = 12, kMarginTop = 12, kMarginBottom = 28;
}

ControlCurveEditor::ControlCurveEditor(QWidget* parent) : QWidget(parent) {
  setMinimumSize(320, 200);
  setFocusPolicy(Qt::StrongFocus);
  setMouseTracking(false);
}

void ControlCurveEditor::setControls(const ControlSet* set, std::vector<int> shown, int current) {
  set_ = set;
  shown_ = std::move(shown);
  if (current != current_) selectedNode_ = -1;
  current_ = current;
  const Control* c = currentControl();
  if (!c || selectedNode_ >= static_cast<int>(c->xNodes.size())) selectedNode_ = -1;
  updateValueRange();
  update();
}

void ControlCurveEditor::setSelectedNode(int node) {
  selectedNode_ = node;
  update();
}

void ControlCurveEditor::setTimeRange(double t0, double t1) {
  if (!(t1 > t0)) t1 = t0 + 1;
  t0_ = t0;
  t1_ = t1;
  update();
}

void ControlCurveEditor::setValueRange(double v0, double v1) {
  if (!(v1 > v0)) v1 = v0 + 1;
  v0_ = v0;
  v1_ = v1;
  fixedValueRange_ = true;
  update();
}

const Control* ControlCurveEditor::currentControl() const {
  if (!set_ || current_ < 0 || current_ >= static_cast<int>(set_->controls.size())) return nullptr;
  return &set_->controls[current_];
}

void ControlCurveEditor::updateValueRange() {
  if (fixedValueRange_ || !set_) return;
  // Excitations live in [0, 1]: show at least that, and every node and
  // bound, with a margin. Only widens, so a dragged node never makes the
  // axes jump under the mouse.
  double lo = std::min(0.0, v0_ + 0.1), hi = std::max(1.0, v1_ - 0.1);
  for (int i : shown_) {
    if (i < 0 || i >= static_cast<int>(set_->controls.size())) continue;
    const Control& c = set_->controls[i];
    for (const ControlLinearNode& n : c.xNodes) {
      lo = std::min(lo, n.value);
      hi = std::max(hi, n.value);
    }
    lo = std::min(lo, c.defaultMin);
    hi = std::max(hi, c.defaultMax);
  }
  v0_ = lo - 0.1;
  v1_ = hi + 0.1;
}

QRectF ControlCurveEditor::plotRect() const {
  return QRectF(kMarginLeft, kMarginTop, std::max(1.0, width() - kMarginLeft - kMarginRight),
                std::max(1.0, height() - kMarginTop - kMarginBottom));
}

QPointF ControlCurveEditor::toPixel(double t, double value) const {
  const QRectF r = plotRect();
  return QPointF(r.left() + (t - t0_) / (t1_ - t0_) * r.width(),
                 r.bottom() - (value - v0_) / (v1_ - v0_) * r.height());
}

QPointF ControlCurveEditor::toValue(const QPointF& p) const {
  const QRectF r = plotRect();
  return QPointF(t0_ + (p.x() - r.left()) / r.width() * (t1_ - t0_),
                 v0_ + (r.bottom() - p.y()) / r.height() * (v1_ - v0_));
}

int ControlCurveEditor::findNodeAt(const QPointF& pixel, double radius) const {
  const Control* c = currentControl();
  if (!c) return -1;
  int best = -1;
  double bestD = radius * radius;
  for (int i = 0; i < static_cast<int>(c->xNodes.size()); ++i) {
    const QPointF p = toPixel(c->xNodes[i].t, c->xNodes[i].value);
    const double d =
        (p.x() - pixel.x()) * (p.x() - pixel.x()) + (p.y() - pixel.y()) * (p.y() - pixel.y());
    if (d <= bestD) {
      bestD = d;
      best = i;
    }
  }
  return best;
}

void ControlCurveEditor::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing);
  p.fillRect(rect(), palette().base());
  const QRectF r = plotRect();
  p.setPen(palette().mid().color());
  p.drawRect(r);
  // Axis labels at the ends and at 0 and 1.
  p.setPen(palette().text().color());
  auto label = [&](double v) {
    const QPointF a = toPixel(t0_, v);
    if (a.y() < r.top() || a.y() > r.bottom()) return;
    p.drawText(QRectF(0, a.y() - 8, kMarginLeft - 4, 16), Qt::AlignRight | Qt::AlignVCenter,
               QString::number(v, 'g', 3));
  };
  label(0);
  label(1);
  p.drawText(QRectF(r.left(), r.bottom() + 4, 80, 18), Qt::AlignLeft, QString::number(t0_, 'g', 4));
  p.drawText(QRectF(r.right() - 80, r.bottom() + 4, 80, 18), Qt::AlignRight,
             QString::number(t1_, 'g', 4));
  p.drawText(QRectF(r.left(), r.bottom() + 4, r.width(), 18), Qt::AlignHCenter, tr("time (s)"));
  if (!set_) return;
  p.setClipRect(r);
  auto drawCurve = [&](const Control& c, const QColor& color, bool current) {
    if (c.type != ControlType::Linear || c.xNodes.empty()) return;
    QPainterPath path;
    const auto& n = c.xNodes;
    // Before the first and after the last node: held, or extrapolated (as
    // Control::calcValue gives it).
    path.moveTo(toPixel(t0_, c.calcValue(std::min(t0_, n.front().t))));
    if (c.useSteps) {
      for (size_t i = 0; i < n.size(); ++i) {
        path.lineTo(toPixel(n[i].t, c.calcValue(n[i].t - 1e-12 * (t1_ - t0_))));
        path.lineTo(toPixel(n[i].t, n[i].value));
      }
    } else {
      for (const ControlLinearNode& node : n) path.lineTo(toPixel(node.t, node.value));
    }
    path.lineTo(toPixel(t1_, c.calcValue(std::max(t1_, n.back().t))));
    p.setPen(QPen(color, current ? 2 : 1));
    p.setBrush(Qt::NoBrush);
    p.drawPath(path);
    if (!current) return;
    for (int i = 0; i < static_cast<int>(n.size()); ++i) {
      p.setBrush(i == selectedNode_ ? QColor(Qt::red) : color);
      p.drawEllipse(toPixel(n[i].t, n[i].value), 4, 4);
    }
  };
  for (int i : shown_)
    if (i != current_ && i >= 0 && i < static_cast<int>(set_->controls.size()))
      drawCurve(set_->controls[i], QColor(150, 150, 200), false);
  if (const Control* c = currentControl()) {
    QPen dashed(QColor(200, 80, 80), 1, Qt::DashLine);
    p.setPen(dashed);
    for (double b : {c->defaultMin, c->defaultMax}) {
      const QPointF a = toPixel(t0_, b), z = toPixel(t1_, b);
      p.drawLine(a, z);
    }
    drawCurve(*c, QColor(30, 80, 200), true);
  }
}

void ControlCurveEditor::mousePressEvent(QMouseEvent* event) {
  const Control* c = currentControl();
  if (!c || c->type != ControlType::Linear) return;
  const QPointF pos = event->position();
  const int node = findNodeAt(pos);
  if (event->button() == Qt::RightButton) {
    if (node >= 0) {
      selectedNode_ = -1;
      emit nodeRemoveRequested(current_, node);
    }
    return;
  }
  if (event->button() != Qt::LeftButton) return;
  if (node >= 0) {
    selectedNode_ = node;
    dragging_ = true;
    emit nodeSelected(current_, node);
    update();
    return;
  }
  if (!plotRect().contains(pos)) return;
  const QPointF v = toValue(pos);
  // The new node's index: after every node at or before its time.
  int index = 0;
  while (index < static_cast<int>(c->xNodes.size()) && c->xNodes[index].t <= v.x()) ++index;
  emit nodeAddRequested(current_, v.x(), v.y());
  selectedNode_ = index;
  dragging_ = true;
  emit nodeSelected(current_, index);
  update();
}

void ControlCurveEditor::mouseMoveEvent(QMouseEvent* event) {
  const Control* c = currentControl();
  if (!dragging_ || !c || selectedNode_ < 0 || selectedNode_ >= static_cast<int>(c->xNodes.size()))
    return;
  const QPointF v = toValue(event->position());
  emit nodeMoveRequested(current_, selectedNode_, v.x(), v.y());
}

void ControlCurveEditor::mouseReleaseEvent(QMouseEvent* event) {
  if (event->button() == Qt::LeftButton && dragging_) {
    dragging_ = false;
    updateValueRange();
    update();
    emit dragFinished(current_);
  }
}

void ControlCurveEditor::keyPressEvent(QKeyEvent* event) {
  if ((event->key() == Qt::Key_Delete || event->key() == Qt::Key_Backspace) && selectedNode_ >= 0 &&
      currentControl()) {
    const int node = selectedNode_;
    selectedNode_ = -1;
    emit nodeRemoveRequested(current_, node);
    return;
  }
  QWidget::keyPressEvent(event);
}

}  // namespace kinesim
