// The plotter's chart: a QChartView that zooms (drag a rectangle with the
// left button, or the mouse wheel; Home or a double click resets), pans
// (drag with the right or middle button, or the arrow keys), and reads the
// curve point nearest the mouse (the cursor).
#pragma once

#include <QChartView>
#include <QPointF>
#include <QString>

namespace kinesim {

class PlotChartView : public QChartView {
  Q_OBJECT
 public:
  // The view owns `chart` (given here: QChartView's own default chart would
  // be released, not deleted, by a later setChart, and leak).
  explicit PlotChartView(QChart* chart, QWidget* parent = nullptr);

  // The data point nearest `pixel` (in this widget's coordinates) over every
  // visible curve, measured on screen. false if there is none.
  struct Reading {
    QString series;
    int index = -1;
    QPointF value;  // the curve's own numbers
  };
  bool readAt(const QPoint& pixel, Reading* out) const;
  // The last reading as text ("knee_angle_r: x = 0.0833, y = -58.28"), or "".
  QString getCursorText() const { return cursorText_; }

  void zoomBy(double factor);  // > 1 zooms in, about the plot centre
  void panByPixels(double dx, double dy);
  void resetZoom();

 signals:
  // The mouse is over the plot: the nearest point.
  void cursorMoved(const QString& series, double x, double y);

 protected:
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;

 private:
  bool panning_ = false;
  QPoint lastPan_;
  QString cursorText_;
};

}  // namespace kinesim
