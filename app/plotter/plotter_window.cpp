#include "app/plotter/plotter_window.h"

#include <QBuffer>
#include <QChart>
#include <QComboBox>
#include <QCoreApplication>
#include <QDoubleSpinBox>
#include <QFileInfo>
#include <QFormLayout>
#include <QGraphicsLayout>
#include <QGraphicsScene>
#include <QHBoxLayout>
#include <QImage>
#include <QLabel>
#include <QLegend>
#include <QLineSeries>
#include <QListWidget>
#include <QPainter>
#include <QPen>
#include <QPushButton>
#include <QSpinBox>
#include <QSplitter>
#include <QStatusBar>
#include <QSvgGenerator>
#include <QTabWidget>
#include <QToolBar>
#include <QVBoxLayout>
#include <QValueAxis>
#include <cmath>
#include <limits>

#include "app/common/file_chooser.h"
#include "app/document/model_document.h"
#include "app/plotter/plot_chart_view.h"
#include "core/error.h"
#include "core/io/file_util.h"
#include "core/io/storage.h"

namespace kinesim {

PlotterWindow::PlotterWindow(QWidget* parent) : QMainWindow(parent) {
  setWindowTitle(tr("Plotter"));
  buildUi();
  resize(1000, 640);
}

PlotterWindow::~PlotterWindow() = default;

void PlotterWindow::buildUi() {
  chart_ = new QChart();
  chart_->legend()->setVisible(true);
  // On the right, one entry per line: a row at the bottom hides the whole
  // legend once the names do not fit across the plot (six long names do).
  chart_->legend()->setAlignment(Qt::AlignRight);
  // Line markers drawn with each curve's pen, so dashed curves look dashed there.
  chart_->legend()->setMarkerShape(QLegend::MarkerShapeFromSeries);
  axisX_ = new QValueAxis(chart_);
  axisY_ = new QValueAxis(chart_);
  chart_->addAxis(axisX_, Qt::AlignBottom);
  chart_->addAxis(axisY_, Qt::AlignLeft);
  view_ = new PlotChartView(chart_);  // the view owns the chart
  view_->setObjectName("plotChart");
  connect(view_, &PlotChartView::cursorMoved, this,
          [this](const QString& series, double x, double y) {
            cursorLabel_->setText(view_->getCursorText());
            emit cursorMoved(series, x, y);
          });

  // Table tab.
  auto* tableTab = new QWidget();
  auto* tl = new QVBoxLayout(tableTab);
  tableCombo_ = new QComboBox();
  tableCombo_->setObjectName("tableCombo");
  xCombo_ = new QComboBox();
  xCombo_->setObjectName("xCombo");
  yList_ = new QListWidget();
  yList_->setObjectName("yList");
  yList_->setSelectionMode(QAbstractItemView::ExtendedSelection);
  auto* loadButton = new QPushButton(tr("Load File..."));
  auto* addButton = new QPushButton(tr("Add Curves"));
  addButton->setObjectName("addCurvesButton");
  auto* tableForm = new QFormLayout();
  tableForm->addRow(tr("Table:"), tableCombo_);
  tableForm->addRow(tr("X:"), xCombo_);
  tl->addWidget(loadButton);
  tl->addLayout(tableForm);
  tl->addWidget(new QLabel(tr("Y quantities:")));
  tl->addWidget(yList_, 1);
  tl->addWidget(addButton);
  connect(tableCombo_, &QComboBox::currentIndexChanged, this,
          [this](int) { refreshColumnControls(); });
  connect(addButton, &QPushButton::clicked, this, &PlotterWindow::onAddColumnCurves);
  connect(loadButton, &QPushButton::clicked, this, &PlotterWindow::onLoadFile);

  // Muscle tab.
  auto* muscleTab = new QWidget();
  auto* ml = new QVBoxLayout(muscleTab);
  muscleList_ = new QListWidget();
  muscleList_->setObjectName("muscleList");
  muscleList_->setSelectionMode(QAbstractItemView::ExtendedSelection);
  quantityList_ = new QListWidget();
  quantityList_->setObjectName("quantityList");
  quantityList_->setSelectionMode(QAbstractItemView::ExtendedSelection);
  for (MuscleQuantity q : getAllMuscleQuantities()) {
    auto* item = new QListWidgetItem(getMuscleQuantityTitle(q), quantityList_);
    item->setData(Qt::UserRole, static_cast<int>(q));
  }
  coordinateCombo_ = new QComboBox();
  coordinateCombo_->setObjectName("coordinateCombo");
  activationSpin_ = new QDoubleSpinBox();
  activationSpin_->setObjectName("activationSpin");
  activationSpin_->setRange(0, 1);
  activationSpin_->setSingleStep(0.05);
  activationSpin_->setDecimals(3);
  activationSpin_->setValue(1);
  pointsSpin_ = new QSpinBox();
  pointsSpin_->setRange(2, 2000);
  pointsSpin_->setValue(100);
  auto* muscleForm = new QFormLayout();
  muscleForm->addRow(tr("Against:"), coordinateCombo_);
  muscleForm->addRow(tr("Activation:"), activationSpin_);
  muscleForm->addRow(tr("Points:"), pointsSpin_);
  auto* plotMusclesButton = new QPushButton(tr("Plot Muscles"));
  plotMusclesButton->setObjectName("plotMusclesButton");
  ml->addWidget(new QLabel(tr("Muscles:")));
  ml->addWidget(muscleList_, 2);
  ml->addWidget(new QLabel(tr("Quantities:")));
  ml->addWidget(quantityList_, 2);
  ml->addLayout(muscleForm);
  ml->addWidget(plotMusclesButton);
  connect(plotMusclesButton, &QPushButton::clicked, this, &PlotterWindow::onPlotMuscles);

  auto* tabs = new QTabWidget();
  tabs->addTab(tableTab, tr("Columns"));
  tabs->addTab(muscleTab, tr("Muscles"));

  auto* splitter = new QSplitter();
  splitter->addWidget(tabs);
  splitter->addWidget(view_);
  splitter->setStretchFactor(1, 3);
  setCentralWidget(splitter);

  QToolBar* bar = addToolBar(tr("Plot"));
  bar->addAction(tr("Clear"), this, &PlotterWindow::clearCurves);
  bar->addAction(tr("Reset Zoom"), view_, &PlotChartView::resetZoom);
  bar->addSeparator();
  bar->addAction(tr("Export PNG..."), this, [this] { onExport("png"); });
  bar->addAction(tr("Export SVG..."), this, [this] { onExport("svg"); });
  bar->addAction(tr("Export CSV..."), this, [this] { onExport("csv"); });

  cursorLabel_ = new QLabel();
  cursorLabel_->setObjectName("cursorLabel");
  statusBar()->addPermanentWidget(cursorLabel_);
  refreshModelControls();
}

// --- Tables -----------------------------------------------------------------

void PlotterWindow::addTable(const QString& name, const Table& table) {
  tables_[name] = table;
  refreshTableControls();
  tableCombo_->setCurrentText(name);
  redrawCurvesOf(name);
  emit tablesChanged();
}

void PlotterWindow::redrawCurvesOf(const QString& tableName) {
  const Table& table = tables_.at(tableName);
  bool changed = false;
  for (size_t i = 0; i < curves_.size(); ++i) {
    const CurveSource& source = sources_[i];
    if (source.table != tableName) continue;
    // A column the new table lacks leaves its curve as it was.
    if (source.xColumn != kTimeColumn && table.findColumnIndex(source.xColumn) < 0) continue;
    if (table.findColumnIndex(source.yColumn) < 0) continue;
    PlotCurve fresh = makeTableCurves(table, source.xColumn, {source.yColumn})[0];
    fresh.name = curves_[i].name;
    fresh.xLabel = curves_[i].xLabel;
    curves_[i] = std::move(fresh);
    setSeriesPoints(static_cast<int>(i));
    changed = true;
  }
  if (!changed) return;
  if (!chart_->isZoomed()) rescaleAxes();
  emit curvesChanged();
}

bool PlotterWindow::loadTableFile(const QString& path, QString* error) {
  try {
    Table t = readStorage(path.toStdString());
    addTable(QFileInfo(path).fileName(), t);
    return true;
  } catch (const std::exception& e) {
    if (error) *error = QString::fromStdString(e.what());
    return false;
  }
}

QStringList PlotterWindow::getTableNames() const {
  QStringList names;
  for (const auto& entry : tables_) names << entry.first;
  return names;
}

const Table* PlotterWindow::findTable(const QString& name) const {
  const auto it = tables_.find(name);
  return it == tables_.end() ? nullptr : &it->second;
}

void PlotterWindow::refreshTableControls() {
  const QString current = tableCombo_->currentText();
  QSignalBlocker block(tableCombo_);
  tableCombo_->clear();
  for (const auto& entry : tables_) tableCombo_->addItem(entry.first);
  tableCombo_->setCurrentText(current);
  refreshColumnControls();
}

void PlotterWindow::refreshColumnControls() {
  xCombo_->clear();
  yList_->clear();
  const Table* t = findTable(tableCombo_->currentText());
  if (!t) return;
  xCombo_->addItem(kTimeColumn);
  for (const std::string& label : t->getLabels()) {
    xCombo_->addItem(QString::fromStdString(label));
    yList_->addItem(QString::fromStdString(label));
  }
}

int PlotterWindow::plotColumns(const QString& tableName, const QString& xColumn,
                               const QStringList& yColumns, QString* error) {
  const Table* t = findTable(tableName);
  if (!t) {
    if (error) *error = tr("No table named '%1' is loaded in the plotter.").arg(tableName);
    return 0;
  }
  std::vector<std::string> ys;
  for (const QString& y : yColumns) ys.push_back(y.toStdString());
  try {
    const std::vector<PlotCurve> curves = makeTableCurves(*t, xColumn.toStdString(), ys);
    for (size_t i = 0; i < curves.size(); ++i) {
      addCurve(curves[i]);
      sources_.back() = {tableName, xColumn.toStdString(), ys[i]};
    }
    return static_cast<int>(curves.size());
  } catch (const std::exception& e) {
    if (error) *error = QString::fromStdString(e.what());
    return 0;
  }
}

// --- Muscles ----------------------------------------------------------------

void PlotterWindow::setDocument(ModelDocument* document) {
  if (document_) disconnect(document_, nullptr, this, nullptr);
  document_ = document;
  if (document_) {
    connect(document_, &ModelDocument::modelChanged, this, &PlotterWindow::refreshModelControls);
    connect(document_, &ModelDocument::motionChanged, this, &PlotterWindow::addDocumentMotion);
  }
  refreshModelControls();
  addDocumentMotion();
}

// The motion the viewer plays (a file loaded with File > Load Motion, a
// tool's result) is one of the tables to plot, under the viewer's name for it.
void PlotterWindow::addDocumentMotion() {
  if (!document_ || !document_->hasMotion()) return;
  addTable(getDocumentMotionTableName(), *document_->getMotion());
}

// The file name, as the main window names the tools' tables: a tool's
// result motion is then one table, not two.
QString PlotterWindow::getDocumentMotionTableName() const {
  if (!document_ || !document_->hasMotion()) return QString();
  const QString name = QFileInfo(document_->getMotionName()).fileName();
  return name.isEmpty() ? tr("Loaded motion") : name;
}

void PlotterWindow::refreshModelControls() {
  muscleList_->clear();
  coordinateCombo_->clear();
  if (!document_ || !document_->hasModel()) return;
  const ModelDescription& md = document_->getModel().getDescription();
  for (const MuscleDescription& m : md.muscles)
    muscleList_->addItem(QString::fromStdString(m.name));
  for (int c = 0; c < static_cast<int>(md.coordinates.size()); ++c) {
    if (md.isDependent(c)) continue;
    coordinateCombo_->addItem(QString::fromStdString(md.coordinates[c].name), c);
  }
}

int PlotterWindow::plotMuscleSweep(const MuscleSweepSettings& settings, QString* error) {
  if (!document_ || !document_->hasModel()) {
    if (error) *error = tr("Open a model to plot its muscles.");
    return 0;
  }
  return plotMuscleSweep(document_->getModel(), document_->getState(), settings, error);
}

int PlotterWindow::plotMuscleSweep(const Model& model, const SimTK::State& basePose,
                                   const MuscleSweepSettings& settings, QString* error) {
  Table sweep;
  try {
    sweep = calcMuscleSweep(model, basePose, settings);
  } catch (const std::exception& e) {
    if (error) *error = QString::fromStdString(e.what());
    return 0;
  }
  const std::string& coordinate = model.getDescription().coordinates[settings.coordinate].name;
  const QString name = QString::fromStdString(sweep.getName());
  addTable(name, sweep);
  const std::vector<PlotCurve> curves = makeTableCurves(sweep, kTimeColumn, sweep.getLabels());
  for (PlotCurve c : curves) {
    c.xLabel = coordinate + (sweep.isInDegrees() ? " (deg)" : "");
    addCurve(c);
  }
  return static_cast<int>(curves.size());
}

void PlotterWindow::onAddColumnCurves() {
  QStringList ys;
  for (QListWidgetItem* item : yList_->selectedItems()) ys << item->text();
  if (ys.isEmpty()) {
    showError(tr("Select one or more Y quantities."));
    return;
  }
  QString error;
  if (plotColumns(tableCombo_->currentText(), xCombo_->currentText(), ys, &error) == 0)
    showError(error);
}

void PlotterWindow::onPlotMuscles() {
  MuscleSweepSettings s;
  s.coordinate =
      coordinateCombo_->currentData().isValid() ? coordinateCombo_->currentData().toInt() : -1;
  if (document_ && document_->hasModel()) {
    const ModelDescription& md = document_->getModel().getDescription();
    for (QListWidgetItem* item : muscleList_->selectedItems())
      s.muscles.push_back(md.findMuscle(item->text().toStdString()));
  }
  for (QListWidgetItem* item : quantityList_->selectedItems())
    s.quantities.push_back(static_cast<MuscleQuantity>(item->data(Qt::UserRole).toInt()));
  s.activation = activationSpin_->value();
  s.numPoints = pointsSpin_->value();
  QString error;
  if (plotMuscleSweep(s, &error) == 0) showError(error);
}

void PlotterWindow::onLoadFile() {
  const QString path = chooseOpenFile(this, tr("Load Data File"), QString(),
                                      tr("Motion and storage files (*.mot *.sto)"));
  if (path.isEmpty()) return;
  QString error;
  if (!loadTableFile(path, &error)) showError(error);
}

// --- Curves -----------------------------------------------------------------

QPen getCurvePen(int index) {
  // Qt Charts' theme repeats its colours after five series, which makes the
  // legend ambiguous for, e.g., all nine muscles. Ten distinct colours, then
  // the same colours dashed, dotted and dash-dotted: 40 curves before a pen
  // repeats.
  static const QRgb kColours[] = {0x1f77b4, 0xff7f0e, 0x2ca02c, 0xd62728, 0x9467bd,
                                  0x8c564b, 0xe377c2, 0x7f7f7f, 0xbcbd22, 0x17becf};
  static const Qt::PenStyle kStyles[] = {Qt::SolidLine, Qt::DashLine, Qt::DotLine, Qt::DashDotLine};
  const int colours = static_cast<int>(std::size(kColours));
  const int styles = static_cast<int>(std::size(kStyles));
  QPen pen(QColor(kColours[index % colours]));
  pen.setWidthF(2.0);
  pen.setStyle(kStyles[(index / colours) % styles]);
  return pen;
}

void PlotterWindow::addCurve(const PlotCurve& curve) {
  auto* series = new QLineSeries();
  series->setName(QString::fromStdString(curve.name));
  series->setPen(getCurvePen(static_cast<int>(series_.size())));
  curves_.push_back(curve);
  series_.push_back(series);
  sources_.emplace_back();
  setSeriesPoints(static_cast<int>(series_.size()) - 1);
  chart_->addSeries(series);
  series->attachAxis(axisX_);
  series->attachAxis(axisY_);
  rescaleAxes();
  emit curvesChanged();
}

void PlotterWindow::setSeriesPoints(int i) {
  const PlotCurve& curve = curves_[i];
  QList<QPointF> points;
  points.reserve(static_cast<int>(curve.x.size()));
  for (size_t k = 0; k < curve.x.size() && k < curve.y.size(); ++k)
    points.append(QPointF(curve.x[k], curve.y[k]));
  series_[i]->replace(points);
}

void PlotterWindow::clearCurves() {
  chart_->removeAllSeries();  // deletes them
  curves_.clear();
  series_.clear();
  sources_.clear();
  rescaleAxes();
  emit curvesChanged();
}

void PlotterWindow::rescaleAxes() {
  double lo[2] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  double hi[2] = {-lo[0], -lo[0]};
  for (const PlotCurve& c : curves_) {
    for (size_t i = 0; i < c.x.size() && i < c.y.size(); ++i) {
      const double v[2] = {c.x[i], c.y[i]};
      for (int k = 0; k < 2; ++k) {
        if (!std::isfinite(v[k])) continue;
        lo[k] = std::min(lo[k], v[k]);
        hi[k] = std::max(hi[k], v[k]);
      }
    }
  }
  QValueAxis* axes[2] = {axisX_, axisY_};
  for (int k = 0; k < 2; ++k) {
    if (!(lo[k] <= hi[k])) {
      lo[k] = 0;
      hi[k] = 1;
    } else if (lo[k] == hi[k]) {
      lo[k] -= 1;
      hi[k] += 1;
    } else if (k == 1) {
      const double pad = 0.05 * (hi[k] - lo[k]);
      lo[k] -= pad;
      hi[k] += pad;
    }
    axes[k]->setRange(lo[k], hi[k]);
  }
  axisX_->setTitleText(curves_.empty() ? QString() : QString::fromStdString(curves_[0].xLabel));
  axisY_->setTitleText(curves_.size() == 1 ? QString::fromStdString(curves_[0].name) : QString());
}

QString PlotterWindow::getCursorText() const { return view_->getCursorText(); }

// --- Export -----------------------------------------------------------------

namespace {
bool writeBytes(const QString& path, const QByteArray& bytes, QString* error) {
  try {
    writeFileAtomically(path.toStdString(), bytes.toStdString());
    return true;
  } catch (const std::exception& e) {
    if (error) *error = QString::fromStdString(e.what());
    return false;
  }
}
}  // namespace

void PlotterWindow::layOutForExport() {
  // Qt Charts builds legend markers and lays the chart out from posted
  // events: an export right after adding curves, before the event loop
  // turns, would draw the legend empty.
  QCoreApplication::sendPostedEvents();
  if (chart_->layout()) chart_->layout()->activate();
}

QImage PlotterWindow::renderImage() {
  layOutForExport();
  const QSize size = view_->size().expandedTo(QSize(640, 480));
  QImage image(size, QImage::Format_ARGB32);
  image.fill(Qt::white);
  QPainter painter(&image);
  painter.setRenderHint(QPainter::Antialiasing);
  view_->scene()->render(&painter, QRectF(QPointF(0, 0), size), view_->sceneRect());
  return image;
}

bool PlotterWindow::exportPng(const QString& path, QString* error) {
  QByteArray bytes;
  QBuffer buffer(&bytes);
  buffer.open(QIODevice::WriteOnly);
  if (!renderImage().save(&buffer, "PNG")) {
    if (error) *error = tr("Could not encode the plot as PNG for %1.").arg(path);
    return false;
  }
  return writeBytes(path, bytes, error);
}

bool PlotterWindow::exportSvg(const QString& path, QString* error) {
  layOutForExport();
  const QSize size = view_->size().expandedTo(QSize(640, 480));
  QByteArray bytes;
  QBuffer buffer(&bytes);
  buffer.open(QIODevice::WriteOnly);
  {
    QSvgGenerator generator;
    generator.setOutputDevice(&buffer);
    generator.setSize(size);
    generator.setViewBox(QRect(QPoint(0, 0), size));
    generator.setTitle(windowTitle());
    QPainter painter(&generator);
    view_->scene()->render(&painter, QRectF(QPointF(0, 0), size), view_->sceneRect());
  }
  if (bytes.isEmpty()) {
    if (error) *error = tr("Could not render the plot as SVG for %1.").arg(path);
    return false;
  }
  return writeBytes(path, bytes, error);
}

bool PlotterWindow::exportCsv(const QString& path, QString* error) {
  try {
    writePlotCsv(path.toStdString(), curves_);
    return true;
  } catch (const std::exception& e) {
    if (error) *error = QString::fromStdString(e.what());
    return false;
  }
}

void PlotterWindow::onExport(const QString& kind) {
  const QString path =
      chooseSaveFile(this, tr("Export Plot"), "plot." + kind, kind.toUpper() + " (*." + kind + ")");
  if (path.isEmpty()) return;
  QString error;
  const bool ok = kind == "png"   ? exportPng(path, &error)
                  : kind == "svg" ? exportSvg(path, &error)
                                  : exportCsv(path, &error);
  if (ok)
    statusBar()->showMessage(tr("Wrote %1").arg(path), 5000);
  else
    showError(error);
}

void PlotterWindow::showError(const QString& message) { statusBar()->showMessage(message, 10000); }

}  // namespace kinesim
