#include "app/viewer/placeholder_view.h"

#include <QLabel>
#include <QVBoxLayout>

namespace kinesim {

PlaceholderView::PlaceholderView(const QString& reason, QWidget* parent) : ModelView(parent) {
  auto* label = new QLabel(tr("3D view not available: %1").arg(reason), this);
  label->setObjectName("placeholderLabel");
  label->setAlignment(Qt::AlignCenter);
  label->setWordWrap(true);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(label);
  setMinimumSize(64, 64);
}

}  // namespace kinesim
