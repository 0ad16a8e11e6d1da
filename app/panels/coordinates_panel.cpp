#include "app/panels/coordinates_panel.h"

#include <QGridLayout>
#include <QLabel>
#include <QScrollArea>
#include <QVBoxLayout>

#include "app/document/model_document.h"
#include "app/panels/coordinate_row.h"

namespace kinesim {

CoordinatesPanel::CoordinatesPanel(ModelDocument& document, QWidget* parent)
    : QWidget(parent), document_(document) {
  setObjectName("coordinatesPanel");
  scroll_ = new QScrollArea(this);
  scroll_->setWidgetResizable(true);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(scroll_);
  connect(&document_, &ModelDocument::modelChanged, this, &CoordinatesPanel::rebuild);
  connect(&document_, &ModelDocument::stateChanged, this, &CoordinatesPanel::refresh);
  rebuild();
}

CoordinateRow* CoordinatesPanel::findRow(const QString& name) const {
  for (CoordinateRow* r : rows_)
    if (r->objectName() == "coordinateRow_" + name) return r;
  return nullptr;
}

void CoordinatesPanel::rebuild() {
  rows_.clear();
  auto* content = new QWidget;
  auto* grid = new QGridLayout(content);
  grid->setColumnStretch(2, 1);
  if (!document_.hasModel()) {
    grid->addWidget(new QLabel(tr("No model open."), content), 0, 0);
  } else {
    const int n = document_.getModel().getNumCoordinates();
    for (int c = 0; c < n; ++c) rows_.push_back(new CoordinateRow(document_, c, *grid, c, content));
    grid->setRowStretch(n, 1);
  }
  scroll_->setWidget(content);  // deletes the previous rows
  stale_ = false;
}

void CoordinatesPanel::refresh() {
  // Playback changes the pose 60 times a second; a hidden panel need not
  // follow it.
  if (!isVisible()) {
    stale_ = true;
    return;
  }
  for (CoordinateRow* r : rows_) r->refresh();
  stale_ = false;
}

void CoordinatesPanel::showEvent(QShowEvent* event) {
  QWidget::showEvent(event);
  if (stale_) refresh();
}

}  // namespace kinesim
