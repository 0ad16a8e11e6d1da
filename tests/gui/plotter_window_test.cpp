// The plotter window offscreen: curves hold exactly the tables' numbers and
// core's muscle sweep, the cursor reads points, zoom and pan move the axes,
// and the exports are written (CSV read back equal).
#include "app/plotter/plotter_window.h"

#include <QChart>
#include <QComboBox>
#include <QImage>
#include <QLineSeries>
#include <QListWidget>
#include <QMouseEvent>
#include <QPushButton>
#include <QTest>
#include <QValueAxis>
#include <filesystem>

#include "app/document/model_document.h"
#include "app/plotter/plot_chart_view.h"
#include "core/io/storage.h"
#include "gui/gui_test_support.h"

namespace kinesim {
namespace {

class PlotterWindowTest : public test::GuiTest {};

// Every point of every series is the table's (x, y), bit for bit.
void expectSeriesHoldsTable(const QLineSeries* series, const Table& t, const std::string& x,
                            const std::string& y) {
  const std::vector<double> xs = x == "time" ? t.getTimes() : t.getColumn(x);
  const std::vector<double> ys = t.getColumn(y);
  const QList<QPointF> points = series->points();
  ASSERT_EQ(points.size(), static_cast<int>(ys.size()));
  for (int i = 0; i < points.size(); ++i) {
    EXPECT_EQ(points[i].x(), xs[i]) << y << " row " << i;
    EXPECT_EQ(points[i].y(), ys[i]) << y << " row " << i;
  }
}

TEST_F(PlotterWindowTest, ColumnCurvesHoldTheTablesNumbers) {
  PlotterWindow w;
  QString error;
  ASSERT_TRUE(w.loadTableFile(test::getLeg39MotionPath(), &error)) << error.toStdString();
  const QString name = w.getTableNames().at(0);
  const Table file = readStorage(test::getLeg39MotionPath().toStdString());
  EXPECT_EQ(w.plotColumns(name, "time", {"knee_angle_r", "hip_angle_r"}, &error), 2);
  EXPECT_EQ(w.plotColumns(name, "hip_angle_r", {"knee_angle_r"}, &error), 1);
  ASSERT_EQ(w.getNumCurves(), 3);
  expectSeriesHoldsTable(w.getSeries(0), file, "time", "knee_angle_r");
  expectSeriesHoldsTable(w.getSeries(1), file, "time", "hip_angle_r");
  expectSeriesHoldsTable(w.getSeries(2), file, "hip_angle_r", "knee_angle_r");
  EXPECT_EQ(w.getSeries(0)->name(), "knee_angle_r");
  // The peak knee flexion the tutorial asks for, read from the plot's data:
  // OpenSim's -58.27583382 deg at t = 0.08333333 (reference README).
  const QList<QPointF> knee = w.getSeries(0)->points();
  const auto peak = std::min_element(
      knee.begin(), knee.end(), [](const QPointF& a, const QPointF& b) { return a.y() < b.y(); });
  std::printf("peak knee flexion from the plot: %.8f deg at t = %.8f s\n", peak->y(), peak->x());
  EXPECT_EQ(peak->y(), -58.27583382);
  EXPECT_EQ(peak->x(), 0.08333333);

  // A column the table lacks: nothing added, the message names it.
  EXPECT_EQ(w.plotColumns(name, "time", {"no_such_column"}, &error), 0);
  EXPECT_TRUE(error.contains("no_such_column")) << error.toStdString();
  EXPECT_EQ(w.plotColumns("no table", "time", {"knee_angle_r"}, &error), 0);
  EXPECT_EQ(w.getNumCurves(), 3);
  w.clearCurves();
  EXPECT_EQ(w.getNumCurves(), 0);
  EXPECT_TRUE(w.getChart()->series().isEmpty());
}

// The same through the widgets: choose the table, X and Y, press Add.
TEST_F(PlotterWindowTest, ColumnCurvesFromTheControls) {
  PlotterWindow w;
  w.show();
  Table t(std::vector<std::string>{"a", "b"});
  t.setName("small");
  t.appendRow(0.0, std::vector<double>{1.5, -2.25});
  t.appendRow(0.1, std::vector<double>{2.5, 1e-9});
  t.appendRow(0.2, std::vector<double>{3.5, 7.0});
  w.addTable("small", t);
  auto* xCombo = w.findChild<QComboBox*>("xCombo");
  auto* yList = w.findChild<QListWidget*>("yList");
  ASSERT_TRUE(xCombo && yList);
  xCombo->setCurrentText("a");
  ASSERT_EQ(yList->count(), 2);
  yList->item(1)->setSelected(true);
  QTest::mouseClick(w.findChild<QPushButton*>("addCurvesButton"), Qt::LeftButton);
  ASSERT_EQ(w.getNumCurves(), 1);
  expectSeriesHoldsTable(w.getSeries(0), t, "a", "b");
}

// Muscle curves are core's calcMuscleSweep from the document's pose, exactly;
// core's own test checks the sweep against OpenSim's MuscleAnalysis.
TEST_F(PlotterWindowTest, MuscleCurvesAreTheCoreSweep) {
  ModelDocument doc;
  QString error;
  ASSERT_TRUE(doc.openModel(test::getLeg39ModelPath(), &error)) << error.toStdString();
  PlotterWindow w;
  w.setDocument(&doc);
  const ModelDescription& md = doc.getModel().getDescription();
  MuscleSweepSettings s;
  s.coordinate = md.findCoordinate("knee_angle_r");
  s.muscles = {md.findMuscle("rect_fem_r"), md.findMuscle("vas_int_r")};
  s.quantities = {MuscleQuantity::MomentArm, MuscleQuantity::TendonForce};
  s.activation = 0.5;
  s.numPoints = 40;
  ASSERT_EQ(w.plotMuscleSweep(s, &error), 4) << error.toStdString();
  const Table expected = calcMuscleSweep(doc.getModel(), doc.getState(), s);
  ASSERT_EQ(expected.getNumColumns(), 4);
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(w.getSeries(k)->name().toStdString(), expected.getLabels()[k]);
    expectSeriesHoldsTable(w.getSeries(k), expected, "time", expected.getLabels()[k]);
  }
  EXPECT_EQ(w.getCurves()[0].xLabel, "knee_angle_r (deg)");
  // The sweep runs over the knee's range, in degrees.
  EXPECT_NEAR(w.getSeries(0)->points().front().x(), -120.0, 1e-6);
  EXPECT_NEAR(w.getSeries(0)->points().back().x(), 10.0, 1e-6);
  EXPECT_TRUE(w.getTableNames().contains("knee_angle_r sweep"));

  // Through the widgets: choose two muscles, one quantity, press Plot.
  w.clearCurves();
  w.show();
  auto* muscles = w.findChild<QListWidget*>("muscleList");
  auto* quantities = w.findChild<QListWidget*>("quantityList");
  auto* coordinate = w.findChild<QComboBox*>("coordinateCombo");
  ASSERT_EQ(muscles->count(), 9);
  muscles->item(md.findMuscle("bifemsh_r"))->setSelected(true);
  muscles->item(md.findMuscle("med_gas_r"))->setSelected(true);
  quantities->item(static_cast<int>(MuscleQuantity::MuscleTendonLength))->setSelected(true);
  coordinate->setCurrentText("knee_angle_r");
  QTest::mouseClick(w.findChild<QPushButton*>("plotMusclesButton"), Qt::LeftButton);
  ASSERT_EQ(w.getNumCurves(), 2);
  EXPECT_EQ(w.getSeries(0)->name(), "bifemsh_r.MuscleTendonLength");
  EXPECT_EQ(w.getSeries(0)->points().size(), 100);  // the Points box's default

  // A coupled coordinate cannot be swept: no curve, the message says why.
  s.coordinate = md.findCoordinate("tib_tx_r");
  EXPECT_EQ(w.plotMuscleSweep(s, &error), 0);
  EXPECT_TRUE(error.contains("tib_tx_r")) << error.toStdString();
  w.setDocument(nullptr);
  EXPECT_EQ(w.plotMuscleSweep(s, &error), 0);
}

Table makeRamp() {
  Table t(std::vector<std::string>{"up", "down"});
  t.setName("ramp");
  for (int i = 0; i <= 20; ++i)
    t.appendRow(i * 0.05, std::vector<double>{0.1 * i, 2.0 - 0.1 * i + 1.0 / 3.0});
  return t;
}

// The motion the viewer plays is a table of the plotter: loaded before or
// after the plotter is attached, and replaced by the next one.
TEST_F(PlotterWindowTest, TheViewersMotionIsATableToPlot) {
  ModelDocument doc;
  QString error;
  ASSERT_TRUE(
      doc.openModel(QString::fromStdString(test::getSourcePath("models/leg39/leg39.osim")), &error))
      << error.toStdString();
  const std::string ik =
      test::getSharedPath("reference/leg39_ik/opensim_results/leg39_swing_ik.sto");
  ASSERT_TRUE(doc.loadMotion(QString::fromStdString(ik), &error)) << error.toStdString();
  PlotterWindow w;
  w.setDocument(&doc);
  const Table* t = w.findTable("leg39_swing_ik.sto");
  ASSERT_NE(t, nullptr) << w.getTableNames().join(", ").toStdString();
  ASSERT_EQ(w.plotColumns("leg39_swing_ik.sto", "time", {"knee_angle_r"}), 1);
  expectSeriesHoldsTable(w.getSeries(0), readStorage(ik), "time", "knee_angle_r");
  // Another motion under the same name (a re-solve) redraws the curve.
  Table changed = readStorage(ik);
  changed.updValue(0, changed.findColumnIndex("knee_angle_r")) = -12.5;
  ASSERT_TRUE(doc.setMotion(changed, QString::fromStdString(ik), &error)) << error.toStdString();
  EXPECT_EQ(w.getSeries(0)->at(0).y(), -12.5);
  w.setDocument(nullptr);
}

// Replacing a table (a live IK re-solve, a re-simulation) redraws the
// curves plotted from it with the new numbers; curves of other tables and
// the legend stay as they were.
TEST_F(PlotterWindowTest, ReplacingATableRedrawsItsCurves) {
  PlotterWindow w;
  w.addTable("ramp", makeRamp());
  w.addTable("other", makeRamp());
  ASSERT_EQ(w.plotColumns("ramp", "time", {"up", "down"}), 2);
  ASSERT_EQ(w.plotColumns("other", "up", {"down"}), 1);
  Table changed({"up", "down"});
  for (int i = 0; i <= 30; ++i) changed.appendRow(i * 0.02, {-0.3 * i, 5.0 + i});
  int redraws = 0;
  QObject::connect(&w, &PlotterWindow::curvesChanged, [&] { ++redraws; });
  w.addTable("ramp", changed);
  EXPECT_EQ(redraws, 1);
  ASSERT_EQ(w.getCurves().size(), 3u);
  expectSeriesHoldsTable(w.getSeries(0), changed, "time", "up");
  expectSeriesHoldsTable(w.getSeries(1), changed, "time", "down");
  expectSeriesHoldsTable(w.getSeries(2), makeRamp(), "up", "down");
  EXPECT_EQ(w.getCurves()[0].y, changed.getColumn("up"));
  EXPECT_EQ(w.getSeries(0)->name(), "up");
  EXPECT_EQ(w.getSeries(2)->name(), "down");
  // The axes follow the new numbers.
  auto* axisY = qobject_cast<QValueAxis*>(w.getChart()->axes(Qt::Vertical)[0]);
  EXPECT_LE(axisY->min(), -9.0);
  EXPECT_GE(axisY->max(), 35.0);
  // A table without a plotted column leaves that curve alone.
  Table partial({"up"});
  partial.appendRow(0, {7.0});
  w.addTable("ramp", partial);
  EXPECT_EQ(w.getCurves()[0].y, std::vector<double>{7.0});
  EXPECT_EQ(w.getCurves()[1].y, changed.getColumn("down"));
}

// Qt Charts' theme repeats its colours from the sixth series; ours do not
// before the 41st, and the exported PNG shows every colour in its legend.
TEST_F(PlotterWindowTest, CurvesKeepDistinctPensAndThePngShowsTheLegend) {
  for (int i = 0; i < 40; ++i)
    for (int j = 0; j < i; ++j) {
      const QPen a = getCurvePen(i), b = getCurvePen(j);
      EXPECT_FALSE(a.color() == b.color() && a.style() == b.style()) << i << " " << j;
    }
  PlotterWindow w;
  w.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&w));
  // Long names, as the tutorial's forward figure has: a legend row at the
  // bottom would not fit and Qt Charts would draw none of it.
  std::vector<std::string> labels;
  for (int i = 0; i < 12; ++i)
    labels.push_back("knee_c" + std::to_string(i) + "_psoas_r_early_bifemsh_r_late_tib_ant_r_0.3");
  Table t(labels);
  for (int r = 0; r <= 10; ++r) {
    std::vector<double> row;
    for (int i = 0; i < 12; ++i) row.push_back(i + 0.05 * r);
    t.appendRow(0.1 * r, row);
  }
  w.addTable("many", t);
  QStringList ys;
  for (const std::string& l : labels) ys << QString::fromStdString(l);
  ASSERT_EQ(w.plotColumns("many", "time", ys), 12);
  for (int i = 0; i < 12; ++i) EXPECT_EQ(w.getSeries(i)->pen(), getCurvePen(i)) << i;
  // Exported at once, without returning to the event loop (as a script or
  // the tutorial test does): the legend must be laid out all the same.
  const std::string dir = test::makeOutputDir("gui/plotter_legend");
  const QString png = QString::fromStdString(dir + "/legend.png");
  QString error;
  ASSERT_TRUE(w.exportPng(png, &error)) << error.toStdString();
  const QImage image(png);
  ASSERT_FALSE(image.isNull());
  // The curves are clipped to the plot area, so a pixel of exactly a curve's
  // colour outside it is the legend's marker: each of the ten colours has some.
  const double scale = image.height() / w.getChartView()->sceneRect().height();
  const QRectF plotArea = w.getChart()->plotArea();
  const QRect plotPixels(static_cast<int>(plotArea.left() * scale) - 2,
                         static_cast<int>(plotArea.top() * scale) - 2,
                         static_cast<int>(plotArea.width() * scale) + 4,
                         static_cast<int>(plotArea.height() * scale) + 4);
  for (int i = 0; i < 10; ++i) {
    const QRgb colour = getCurvePen(i).color().rgb();
    int found = 0;
    for (int y = 0; y < image.height(); ++y)
      for (int x = 0; x < image.width(); ++x)
        found += !plotPixels.contains(x, y) && (image.pixel(x, y) | 0xff000000) == colour;
    EXPECT_GT(found, 4) << "colour " << i << " not in the legend of " << png.toStdString();
  }
}

TEST_F(PlotterWindowTest, CursorReadsTheNearestPoint) {
  PlotterWindow w;
  w.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&w));
  w.addTable("ramp", makeRamp());
  ASSERT_EQ(w.plotColumns("ramp", "time", {"up", "down"}), 2);
  QCoreApplication::processEvents();
  PlotChartView* view = w.getChartView();
  double readX = 0, readY = 0;
  QString readSeries;
  QObject::connect(&w, &PlotterWindow::cursorMoved, [&](const QString& s, double x, double y) {
    readSeries = s;
    readX = x;
    readY = y;
  });
  // Point 7 of "down", on screen, nudged 2 pixels: the cursor reads it.
  const QPointF target = w.getSeries(1)->points().at(7);
  const QPointF scene = w.getChart()->mapToPosition(target, w.getSeries(1));
  const QPoint pixel = view->mapFromScene(scene) + QPoint(2, 1);
  QMouseEvent move(QEvent::MouseMove, pixel, view->viewport()->mapToGlobal(pixel), Qt::NoButton,
                   Qt::NoButton, Qt::NoModifier);
  QCoreApplication::sendEvent(view->viewport(), &move);
  EXPECT_EQ(readSeries, "down");
  EXPECT_EQ(readX, target.x());
  EXPECT_EQ(readY, target.y());
  EXPECT_TRUE(w.getCursorText().startsWith("down: x = 0.35")) << w.getCursorText().toStdString();
}

TEST_F(PlotterWindowTest, ZoomAndPanMoveTheAxes) {
  PlotterWindow w;
  w.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&w));
  w.addTable("ramp", makeRamp());
  w.plotColumns("ramp", "time", {"up"});
  QCoreApplication::processEvents();
  auto* axisX = qobject_cast<QValueAxis*>(w.getChart()->axes(Qt::Horizontal).at(0));
  ASSERT_TRUE(axisX);
  EXPECT_NEAR(axisX->min(), 0.0, 1e-12);
  EXPECT_NEAR(axisX->max(), 1.0, 1e-12);
  w.getChartView()->zoomBy(2.0);
  EXPECT_NEAR(axisX->max() - axisX->min(), 0.5, 1e-9);
  const double before = axisX->min();
  w.getChartView()->panByPixels(50, 0);
  EXPECT_GT(axisX->min(), before);
  // The wheel zooms out again.
  PlotChartView* view = w.getChartView();
  const QPointF c = view->viewport()->rect().center();
  QWheelEvent wheel(c, view->viewport()->mapToGlobal(c), QPoint(), QPoint(0, -120), Qt::NoButton,
                    Qt::NoModifier, Qt::NoScrollPhase, false);
  QCoreApplication::sendEvent(view->viewport(), &wheel);
  EXPECT_NEAR(axisX->max() - axisX->min(), 0.5 / 0.8, 1e-9);
  view->resetZoom();
  EXPECT_NEAR(axisX->min(), 0.0, 1e-12);
  EXPECT_NEAR(axisX->max(), 1.0, 1e-12);
}

TEST_F(PlotterWindowTest, ExportsPngSvgAndCsv) {
  const std::string dir = test::makeOutputDir("gui/plotter_export");
  PlotterWindow w;
  w.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&w));
  w.addTable("ramp", makeRamp());
  w.plotColumns("ramp", "time", {"up", "down"});
  QCoreApplication::processEvents();
  QString error;
  const QString png = QString::fromStdString(dir + "/plot.png");
  const QString svg = QString::fromStdString(dir + "/plot.svg");
  const QString csv = QString::fromStdString(dir + "/plot.csv");
  ASSERT_TRUE(w.exportPng(png, &error)) << error.toStdString();
  ASSERT_TRUE(w.exportSvg(svg, &error)) << error.toStdString();
  ASSERT_TRUE(w.exportCsv(csv, &error)) << error.toStdString();
  // The PNG is a picture of at least 640 x 480 with more than one colour
  // (the curves and axes drawn on the background).
  QImage image(png);
  ASSERT_FALSE(image.isNull());
  EXPECT_GE(image.width(), 640);
  EXPECT_GE(image.height(), 480);
  const QRgb background = image.pixel(0, 0);
  int other = 0;
  for (int y = 0; y < image.height(); y += 4)
    for (int x = 0; x < image.width(); x += 4) other += image.pixel(x, y) != background;
  EXPECT_GT(other, 100);
  const std::string svgText = test::readFile(svg.toStdString());
  EXPECT_NE(svgText.find("<svg"), std::string::npos);
  EXPECT_GT(svgText.size(), 1000u);
  // The CSV reads back as the same curves, every double exact.
  const std::vector<PlotCurve> back = parsePlotCsv(test::readFile(csv.toStdString()), "plot.csv");
  EXPECT_EQ(back, w.getCurves());
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[1].y[3], 2.0 - 0.1 * 3 + 1.0 / 3.0);
  // Under a path that is a file, not a folder: false with a message.
  error.clear();
  EXPECT_FALSE(w.exportCsv(QString::fromStdString(dir + "/plot.png/plot.csv"), &error));
  EXPECT_FALSE(error.isEmpty());
}

}  // namespace
}  // namespace kinesim
