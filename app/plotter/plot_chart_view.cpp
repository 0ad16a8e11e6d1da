#include "app/plotter/plot_chart_view.h"

#include <QChart>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QWheelEvent>
#include <QXYSeries>
#include <limits>

namespace kinesim {

PlotChartView::PlotChartView(QChart* chart, QWidget* parent) : QChartView(chart, parent) {
  setRubberBand(QChartView::RectangleRubberBand);
  setRenderHint(QPainter::Antialiasing);
  setMouseTracking(true);
  setFocusPolicy(Qt::StrongFocus);
}

bool PlotChartView::readAt(const QPoint& pixel, Reading* out) const {
  QChart* c = chart();
  const QPointF scenePos = mapToScene(pixel);
  double best = std::numeric_limits<double>::infinity();
  bool found = false;
  for (QAbstractSeries* s : c->series()) {
    auto* xy = qobject_cast<QXYSeries*>(s);
    if (!xy || !xy->isVisible()) continue;
    const QList<QPointF> points = xy->points();
    for (int i = 0; i < points.size(); ++i) {
      const QPointF p = c->mapToPosition(points[i], xy);
      const double d = (p.x() - scenePos.x()) * (p.x() - scenePos.x()) +
                       (p.y() - scenePos.y()) * (p.y() - scenePos.y());
      if (d < best) {
        best = d;
        found = true;
        if (out) {
          out->series = xy->name();
          out->index = i;
          out->value = points[i];
        }
      }
    }
  }
  return found;
}

void PlotChartView::zoomBy(double factor) {
  if (factor > 0) chart()->zoom(factor);
}

void PlotChartView::panByPixels(double dx, double dy) { chart()->scroll(dx, dy); }

void PlotChartView::resetZoom() { chart()->zoomReset(); }

void PlotChartView::mousePressEvent(QMouseEvent* event) {
  if (event->button() == Qt::RightButton || event->button() == Qt::MiddleButton) {
    panning_ = true;
    lastPan_ = event->pos();
    event->accept();
    return;
  }
  QChartView::mousePressEvent(event);
}

void PlotChartView::mouseMoveEvent(QMouseEvent* event) {
  if (panning_) {
    const QPoint d = event->pos() - lastPan_;
    lastPan_ = event->pos();
    // Dragging the plot right shows what is to the left.
    chart()->scroll(-d.x(), d.y());
    event->accept();
    return;
  }
  Reading r;
  if (readAt(event->pos(), &r)) {
    cursorText_ = QStringLiteral("%1: x = %2, y = %3")
                      .arg(r.series)
                      .arg(r.value.x(), 0, 'g', 8)
                      .arg(r.value.y(), 0, 'g', 8);
    emit cursorMoved(r.series, r.value.x(), r.value.y());
  }
  QChartView::mouseMoveEvent(event);
}

void PlotChartView::mouseReleaseEvent(QMouseEvent* event) {
  if (panning_ && (event->button() == Qt::RightButton || event->button() == Qt::MiddleButton)) {
    panning_ = false;
    event->accept();
    return;
  }
  QChartView::mouseReleaseEvent(event);
}

void PlotChartView::mouseDoubleClickEvent(QMouseEvent* event) {
  resetZoom();
  event->accept();
}

void PlotChartView::wheelEvent(QWheelEvent* event) {
  const int steps = event->angleDelta().y() / 120;
  if (steps != 0) zoomBy(steps > 0 ? 1.25 : 0.8);
  event->accept();
}

void PlotChartView::keyPressEvent(QKeyEvent* event) {
  switch (event->key()) {
    case Qt::Key_Left:
      panByPixels(-20, 0);
      break;
    case Qt::Key_Right:
      panByPixels(20, 0);
      break;
    case Qt::Key_Up:
      panByPixels(0, 20);
      break;
    case Qt::Key_Down:
      panByPixels(0, -20);
      break;
    case Qt::Key_Plus:
      zoomBy(1.25);
      break;
    case Qt::Key_Minus:
      zoomBy(0.8);
      break;
    case Qt::Key_Home:
      resetZoom();
      break;
    default:
      QChartView::keyPressEvent(event);
      return;
  }
  event->accept();
}

}  // namespace kinesim
