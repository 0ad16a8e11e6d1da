#include "app/panels/coordinate_row.h"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QLabel>
#include <QSignalBlocker>
#include <QSlider>
#include <algorithm>
#include <cmath>

#include "app/document/model_document.h"
#include "app/panels/coordinate_units.h"

namespace kinesim {

namespace {
// Without clamping the box accepts values beyond the range (as OpenSim's
// does); this only keeps the box a sensible width.
constexpr double kUnclampedDisplayLimit = 1e4;

QString describeCoupling(const ModelDescription& d, int c) {
  for (const CouplerDescription& k : d.couplers) {
    if (!k.enforced || k.dependentCoordinate != c) continue;
    QStringList independents;
    for (int i : k.independentCoordinates)
      independents << QString::fromStdString(d.coordinates[i].name);
    return QObject::tr("Follows the coupler %1 of %2.")
        .arg(QString::fromStdString(k.name), independents.join(", "));
  }
  return QObject::tr("Free to satisfy constraints: set by the model, not the user.");
}
}  // namespace

CoordinateRow::CoordinateRow(ModelDocument& document, int coordinate, QGridLayout& grid, int row,
                             QWidget* parent)
    : QObject(parent), document_(document), coordinate_(coordinate) {
  const ModelDescription& d = document.getModel().getDescription();
  const CoordinateDescription& cd = d.coordinates[coordinate];
  const QString name = QString::fromStdString(cd.name);
  rangeMin_ = std::min(cd.rangeMin, cd.rangeMax);
  rangeMax_ = std::max(cd.rangeMin, cd.rangeMax);
  setObjectName("coordinateRow_" + name);

  name_ = new QLabel(name, parent);
  lock_ = new QCheckBox(tr("Lock"), parent);
  lock_->setObjectName("lock_" + name);
  slider_ = new QSlider(Qt::Horizontal, parent);
  slider_->setObjectName("slider_" + name);
  slider_->setRange(0, kSliderSteps);
  slider_->setPageStep(kSliderSteps / 20);
  slider_->setSingleStep(std::max(1, kSliderSteps / 200));
  slider_->setMinimumWidth(120);
  value_ = new QDoubleSpinBox(parent);
  value_->setObjectName("value_" + name);
  value_->setDecimals(getDisplayDecimals(cd.motionType));
  value_->setSuffix(getDisplayUnitName(cd.motionType).isEmpty()
                        ? QString()
                        : " " + getDisplayUnitName(cd.motionType));
  value_->setSingleStep(cd.motionType == MotionType::Rotational ? 1.0 : 0.001);
  value_->setKeyboardTracking(false);  // move on Enter, not on every keystroke
  if (cd.clamped)
    value_->setRange(toDisplayUnits(cd.motionType, rangeMin_),
                     toDisplayUnits(cd.motionType, rangeMax_));
  else
    value_->setRange(-kUnclampedDisplayLimit, kUnclampedDisplayLimit);

  QString tip = tr("Range %1 to %2%3%4")
                    .arg(toDisplayUnits(cd.motionType, rangeMin_), 0, 'g', 6)
                    .arg(toDisplayUnits(cd.motionType, rangeMax_), 0, 'g', 6)
                    .arg(getDisplayUnitName(cd.motionType))
                    .arg(cd.clamped ? tr(", clamped") : tr(", not clamped"));
  if (d.isDependent(coordinate)) {
    tip += "\n" + describeCoupling(d, coordinate);
    QFont italic = name_->font();
    italic.setItalic(true);
    name_->setFont(italic);
    lock_->setEnabled(false);
  } else if (cd.prescribed && cd.prescribedFunction) {
    tip += "\n" + tr("Prescribed by a function of time.");
    lock_->setEnabled(false);
  }
  for (QWidget* w : std::initializer_list<QWidget*>{name_, slider_, value_}) w->setToolTip(tip);

  grid.addWidget(name_, row, 0);
  grid.addWidget(lock_, row, 1);
  grid.addWidget(slider_, row, 2);
  grid.addWidget(value_, row, 3);

  connect(slider_, &QSlider::valueChanged, this,
          [this](int position) { requestValue(fromSliderPosition(position)); });
  connect(value_, qOverload<double>(&QDoubleSpinBox::valueChanged), this, [this](double shown) {
    const MotionType type =
        document_.getModel().getDescription().coordinates[coordinate_].motionType;
    requestValue(fromDisplayUnits(type, shown));
  });
  connect(lock_, &QCheckBox::toggled, this,
          [this](bool locked) { document_.setCoordinateLocked(coordinate_, locked); });
  refresh();
}

int CoordinateRow::toSliderPosition(double value) const {
  if (!(rangeMax_ > rangeMin_)) return 0;
  const double f = std::clamp((value - rangeMin_) / (rangeMax_ - rangeMin_), 0.0, 1.0);
  return static_cast<int>(std::lround(f * kSliderSteps));
}

double CoordinateRow::fromSliderPosition(int position) const {
  return rangeMin_ + (rangeMax_ - rangeMin_) * position / kSliderSteps;
}

void CoordinateRow::requestValue(double value) {
  // A refused move (locked, dependent) puts the controls back on the
  // document's value; an accepted one comes back through stateChanged.
  if (!document_.setCoordinateValue(coordinate_, value)) refresh();
}

void CoordinateRow::refresh() {
  const MotionType type = document_.getModel().getDescription().coordinates[coordinate_].motionType;
  const double value = document_.getCoordinateValue(coordinate_);
  const bool editable = document_.isCoordinateEditable(coordinate_);
  const QSignalBlocker blockSlider(slider_);
  const QSignalBlocker blockValue(value_);
  const QSignalBlocker blockLock(lock_);
  slider_->setValue(toSliderPosition(value));
  slider_->setEnabled(editable && rangeMax_ > rangeMin_);
  value_->setValue(toDisplayUnits(type, value));
  value_->setReadOnly(!editable);
  value_->setButtonSymbols(editable ? QAbstractSpinBox::UpDownArrows : QAbstractSpinBox::NoButtons);
  lock_->setChecked(document_.isCoordinateLocked(coordinate_));
}

}  // namespace kinesim
