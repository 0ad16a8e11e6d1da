// The Coordinates panel: one row (lock, slider, value) per coordinate of the
// current model, in the model's order. Rebuilt when the model changes and
// refreshed from the document whenever its pose changes; while hidden it
// skips the refreshes and catches up when shown.
#pragma once

#include <QString>
#include <QWidget>
#include <vector>

class QScrollArea;

namespace kinesim {

class CoordinateRow;
class ModelDocument;

class CoordinatesPanel : public QWidget {
  Q_OBJECT
 public:
  explicit CoordinatesPanel(ModelDocument& document, QWidget* parent = nullptr);

  int getNumRows() const { return static_cast<int>(rows_.size()); }
  CoordinateRow* getRow(int coordinate) const { return rows_[coordinate]; }
  CoordinateRow* findRow(const QString& coordinateName) const;  // null if absent

 protected:
  void showEvent(QShowEvent* event) override;

 private:
  void rebuild();
  void refresh();

  ModelDocument& document_;
  QScrollArea* scroll_ = nullptr;
  std::vector<CoordinateRow*> rows_;  // owned by the scroll area's widget
  bool stale_ = false;
};

}  // namespace kinesim
