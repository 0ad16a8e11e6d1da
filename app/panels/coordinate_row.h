// One coordinate in the Coordinates panel: its name, a lock toggle, a slider
// over its range and a value box in display units. The row holds no value of
// its own: it asks the document to move and shows what the document has, so
// a locked coordinate's slider springs back and dependent ones follow their
// couplers.
#pragma once

#include <QObject>

class QCheckBox;
class QDoubleSpinBox;
class QGridLayout;
class QLabel;
class QSlider;
class QWidget;

namespace kinesim {

class ModelDocument;

class CoordinateRow : public QObject {
  Q_OBJECT
 public:
  static constexpr int kSliderSteps = 10000;

  // Adds the row's widgets to `grid` at `row`; they are children of `parent`.
  CoordinateRow(ModelDocument& document, int coordinate, QGridLayout& grid, int row,
                QWidget* parent);

  void refresh();  // shows the document's value, lock and editability

  int getCoordinate() const { return coordinate_; }
  QLabel* getNameLabel() const { return name_; }
  QCheckBox* getLockBox() const { return lock_; }
  QSlider* getSlider() const { return slider_; }
  QDoubleSpinBox* getValueBox() const { return value_; }

  // The slider maps its positions linearly onto the coordinate's range.
  int toSliderPosition(double value) const;
  double fromSliderPosition(int position) const;

 private:
  void requestValue(double value);

  ModelDocument& document_;
  int coordinate_;
  double rangeMin_ = 0;
  double rangeMax_ = 0;
  QLabel* name_ = nullptr;
  QCheckBox* lock_ = nullptr;
  QSlider* slider_ = nullptr;
  QDoubleSpinBox* value_ = nullptr;
};

}  // namespace kinesim
