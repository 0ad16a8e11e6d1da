// The plotter (Tools > Plot...): curves of table columns against time or
// another column, and muscle quantities against a coordinate swept through
// its range, in one Qt Charts plot with a legend, zoom and pan, a cursor that
// reads values, and export as PNG, SVG and CSV.
//
//   auto* plotter = new PlotterWindow(parentWidget);   // a top-level window
//   plotter->setDocument(&document);   // muscles, coordinates, pose from it
//   plotter->addTable("IK result", ikTable);           // any Table
//   plotter->plotColumns("IK result", "time", {"knee_angle_r"});
//   plotter->show();
//
// The curves hold the tables' own numbers (nothing is resampled); muscle
// curves come from core's calcMuscleSweep. Owns no numerics.
#pragma once

#include <QMainWindow>
#include <QPen>
#include <QString>
#include <QStringList>
#include <map>
#include <string>
#include <vector>

#include "app/plotter/plot_curve.h"
#include "core/io/table.h"
#include "core/muscles/muscle_sweep.h"

class QChart;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineSeries;
class QListWidget;
class QSpinBox;
class QValueAxis;

namespace kinesim {

// The pen of the index-th curve: ten distinct colours, then the same
// colours with other dash patterns (40 curves before one repeats).
QPen getCurvePen(int index);

class ModelDocument;
class PlotChartView;

class PlotterWindow : public QMainWindow {
  Q_OBJECT
 public:
  explicit PlotterWindow(QWidget* parent = nullptr);
  ~PlotterWindow() override;

  // --- Tables --------------------------------------------------------------
  // Makes a table available to plot under `name` (replacing one of that
  // name): a tool's result, a loaded motion, a file. Curves plotted from a
  // table of that name are redrawn with the new numbers (a live IK re-solve,
  // a re-simulation), keeping their place in the legend and the zoom.
  void addTable(const QString& name, const Table& table);
  // Reads a .sto/.mot file and adds it under its file name. On failure
  // `error` says why (file, line).
  bool loadTableFile(const QString& path, QString* error);
  QStringList getTableNames() const;
  const Table* findTable(const QString& name) const;
  // The name the viewer's motion has among the tables (its file name); empty
  // without a document motion.
  QString getDocumentMotionTableName() const;

  // Adds one curve per y column of a table against xColumn ("time" for the
  // table's time). Returns the number of curves added (0 and `error` set if
  // the table or a column is missing).
  int plotColumns(const QString& tableName, const QString& xColumn, const QStringList& yColumns,
                  QString* error = nullptr);

  // --- Muscle quantities ---------------------------------------------------
  // The model (muscles, coordinates) and the base pose the muscle sweeps use
  // come from this document, and the motion it plays is a table to plot
  // (named as the viewer names it, replaced when another loads); null detaches. The document must
  // outlive the plotter or be detached first.
  void setDocument(ModelDocument* document);
  // Sweeps with core's calcMuscleSweep from the document's current pose and
  // adds one curve per muscle and quantity ("<muscle>.<Quantity>", x the
  // coordinate in degrees for rotational ones). The sweep table is also
  // added as a table named "<coordinate> sweep". Returns the curves added
  // (0 and `error` set on failure: no model, a bad choice, ...).
  int plotMuscleSweep(const MuscleSweepSettings& settings, QString* error = nullptr);
  // The same on any model and pose (no document needed).
  int plotMuscleSweep(const Model& model, const SimTK::State& basePose,
                      const MuscleSweepSettings& settings, QString* error = nullptr);

  // --- Curves --------------------------------------------------------------
  // Adds a curve as it is.
  void addCurve(const PlotCurve& curve);
  void clearCurves();
  int getNumCurves() const { return static_cast<int>(curves_.size()); }
  const std::vector<PlotCurve>& getCurves() const { return curves_; }
  // The chart series drawing curve i (its points are the curve's numbers).
  QLineSeries* getSeries(int i) const { return series_[i]; }
  QChart* getChart() const { return chart_; }
  PlotChartView* getChartView() const { return view_; }
  // The cursor's last reading, as shown in the status line.
  QString getCursorText() const;

  // --- Export --------------------------------------------------------------
  // The plot as it is shown (zoom included), written atomically; at least
  // 640 x 480 pixels if the window is smaller. false and `error` on failure.
  bool exportPng(const QString& path, QString* error = nullptr);
  bool exportSvg(const QString& path, QString* error = nullptr);
  // Every curve's numbers (see formatPlotCsv).
  bool exportCsv(const QString& path, QString* error = nullptr);

 signals:
  void curvesChanged();
  void tablesChanged();
  // The cursor read a point.
  void cursorMoved(const QString& series, double x, double y);

 private:
  void buildUi();
  void refreshTableControls();
  void refreshColumnControls();
  void refreshModelControls();
  void addDocumentMotion();
  void rescaleAxes();
  void redrawCurvesOf(const QString& tableName);
  void setSeriesPoints(int i);
  void onAddColumnCurves();
  void onPlotMuscles();
  void onLoadFile();
  void onExport(const QString& kind);
  void showError(const QString& message);
  void layOutForExport();
  QImage renderImage();

  std::map<QString, Table> tables_;
  std::vector<PlotCurve> curves_;
  std::vector<QLineSeries*> series_;
  // Where curve i came from (table "" for curves added directly): what
  // addTable redraws when that table is replaced.
  struct CurveSource {
    QString table;
    std::string xColumn, yColumn;
  };
  std::vector<CurveSource> sources_;
  ModelDocument* document_ = nullptr;

  QChart* chart_ = nullptr;
  PlotChartView* view_ = nullptr;
  QValueAxis* axisX_ = nullptr;
  QValueAxis* axisY_ = nullptr;
  QLabel* cursorLabel_ = nullptr;
  // Table tab.
  QComboBox* tableCombo_ = nullptr;
  QComboBox* xCombo_ = nullptr;
  QListWidget* yList_ = nullptr;
  // Muscle tab.
  QListWidget* muscleList_ = nullptr;
  QListWidget* quantityList_ = nullptr;
  QComboBox* coordinateCombo_ = nullptr;
  QDoubleSpinBox* activationSpin_ = nullptr;
  QSpinBox* pointsSpin_ = nullptr;
};

}  // namespace kinesim
