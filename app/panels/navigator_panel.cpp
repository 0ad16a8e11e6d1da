#include "app/panels/navigator_panel.h"

#include <QHeaderView>
#include <QSplitter>
#include <QTableWidget>
#include <QTreeWidget>
#include <QVBoxLayout>

#include "app/document/model_document.h"
#include "app/panels/navigator_properties.h"

namespace kinesim {

namespace {
// The kinds the 3D view can show or hide item by item.
bool hasVisibility(const QString& kind) {
  return kind == "body" || kind == "marker" || kind == "muscle";
}

template <class T>
QStringList getNames(const std::vector<T>& items, size_t first = 0) {
  QStringList names;
  for (size_t i = first; i < items.size(); ++i) names << QString::fromStdString(items[i].name);
  return names;
}
}  // namespace

NavigatorPanel::NavigatorPanel(ModelDocument& document, QWidget* parent)
    : QWidget(parent), document_(document) {
  setObjectName("navigatorPanel");
  tree_ = new QTreeWidget;
  tree_->setObjectName("navigatorTree");
  tree_->setHeaderHidden(true);
  tree_->setUniformRowHeights(true);
  properties_ = new QTableWidget(0, 2);
  properties_->setObjectName("navigatorProperties");
  properties_->setHorizontalHeaderLabels({tr("Property"), tr("Value")});
  properties_->horizontalHeader()->setStretchLastSection(true);
  properties_->verticalHeader()->hide();
  properties_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  properties_->setSelectionBehavior(QAbstractItemView::SelectRows);

  auto* splitter = new QSplitter(Qt::Vertical, this);
  splitter->addWidget(tree_);
  splitter->addWidget(properties_);
  splitter->setStretchFactor(0, 3);
  splitter->setStretchFactor(1, 2);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(splitter);

  connect(tree_, &QTreeWidget::itemChanged, this, &NavigatorPanel::onItemChanged);
  connect(tree_, &QTreeWidget::currentItemChanged, this, &NavigatorPanel::showProperties);
  connect(&document_, &ModelDocument::modelChanged, this, &NavigatorPanel::rebuild);
  connect(&document_, &ModelDocument::visibilityChanged, this,
          &NavigatorPanel::onVisibilityChanged);
  connect(&document_, &ModelDocument::stateChanged, this, &NavigatorPanel::refreshValues);
  rebuild();
}

void NavigatorPanel::rebuild() {
  updatingChecks_ = true;
  tree_->clear();
  properties_->setRowCount(0);
  if (document_.hasModel()) {
    const ModelDescription& d = document_.getModel().getDescription();
    auto* model = new QTreeWidgetItem(tree_, {QString::fromStdString(d.name)});
    model->setData(0, KindRole, "model");
    model->setData(0, IndexRole, 0);
    model->setToolTip(0, document_.getModelPath());
    model->setFlags(model->flags() & ~Qt::ItemIsUserCheckable);
    // Ground stands apart, as in OpenSim: it is a frame, not one of the
    // model's bodies, but it may carry geometry.
    auto* ground = new QTreeWidgetItem(model, {QString::fromStdString(d.bodies[0].name)});
    ground->setData(0, KindRole, "body");
    ground->setData(0, IndexRole, 0);
    ground->setFlags(ground->flags() | Qt::ItemIsUserCheckable);
    ground->setCheckState(0, document_.isItemVisible("body", 0) ? Qt::Checked : Qt::Unchecked);
    addGroup(model, tr("Bodies"), "body", getNames(d.bodies, 1));
    addGroup(model, tr("Joints"), "joint", getNames(d.joints));
    addGroup(model, tr("Coordinates"), "coordinate", getNames(d.coordinates));
    addGroup(model, tr("Markers"), "marker", getNames(d.markers));
    addGroup(model, tr("Muscles"), "muscle", getNames(d.muscles));
    addGroup(model, tr("Constraints"), "constraint", getNames(d.couplers));
    model->setExpanded(true);
    tree_->setCurrentItem(model);
  }
  updatingChecks_ = false;
}

void NavigatorPanel::addGroup(QTreeWidgetItem* parent, const QString& title, const QString& kind,
                              const QStringList& names) {
  auto* group = new QTreeWidgetItem(parent, {QString("%1 (%2)").arg(title).arg(names.size())});
  group->setData(0, KindRole, kind);
  group->setData(0, GroupRole, true);
  group->setFlags(group->flags() & ~Qt::ItemIsUserCheckable);
  const bool checkable = hasVisibility(kind);
  // Ground is body 0 and listed on its own, so the Bodies group starts at 1.
  const int first = kind == "body" ? 1 : 0;
  for (int i = 0; i < names.size(); ++i) {
    auto* item = new QTreeWidgetItem(group, {names[i]});
    item->setData(0, KindRole, kind);
    item->setData(0, IndexRole, first + i);
    // Items are checkable by default in Qt; only what the view can hide is.
    item->setFlags(item->flags() & ~Qt::ItemIsUserCheckable);
    if (checkable) {
      item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
      item->setCheckState(0,
                          document_.isItemVisible(kind, first + i) ? Qt::Checked : Qt::Unchecked);
    }
  }
  if (checkable && !names.isEmpty()) {
    // Checking the group shows or hides all of its items.
    group->setFlags(group->flags() | Qt::ItemIsUserCheckable | Qt::ItemIsAutoTristate);
  }
}

QTreeWidgetItem* NavigatorPanel::findGroup(const QString& kind) const {
  QTreeWidgetItem* model = tree_->topLevelItem(0);
  if (!model) return nullptr;
  for (int i = 0; i < model->childCount(); ++i) {
    QTreeWidgetItem* c = model->child(i);
    if (c->data(0, GroupRole).toBool() && c->data(0, KindRole).toString() == kind) return c;
  }
  return nullptr;
}

int NavigatorPanel::getNumItems(const QString& kind) const {
  const QTreeWidgetItem* group = findGroup(kind);
  return group ? group->childCount() : 0;
}

QTreeWidgetItem* NavigatorPanel::findItem(const QString& kind, const QString& name) const {
  QTreeWidgetItem* model = tree_->topLevelItem(0);
  if (!model) return nullptr;
  if (kind == "model") return model;
  for (int i = 0; i < model->childCount(); ++i) {
    QTreeWidgetItem* c = model->child(i);
    if (!c->data(0, GroupRole).toBool() && c->data(0, KindRole) == kind && c->text(0) == name)
      return c;  // ground
  }
  QTreeWidgetItem* group = findGroup(kind);
  for (int i = 0; group && i < group->childCount(); ++i)
    if (group->child(i)->text(0) == name) return group->child(i);
  return nullptr;
}

QTreeWidgetItem* NavigatorPanel::findItemByIndex(const QString& kind, int index) const {
  QTreeWidgetItem* model = tree_->topLevelItem(0);
  if (!model) return nullptr;
  // Items of a kind sit in its group, except ground, which sits under the
  // model itself.
  for (int i = 0; i < model->childCount(); ++i) {
    QTreeWidgetItem* c = model->child(i);
    QTreeWidgetItem* group = c->data(0, GroupRole).toBool() ? c : nullptr;
    if (!group && c->data(0, KindRole) == kind && c->data(0, IndexRole).toInt() == index) return c;
    if (!group || group->data(0, KindRole) != kind) continue;
    for (int k = 0; k < group->childCount(); ++k)
      if (group->child(k)->data(0, IndexRole).toInt() == index) return group->child(k);
  }
  return nullptr;
}

bool NavigatorPanel::selectItem(const QString& kind, const QString& name) {
  QTreeWidgetItem* item = findItem(kind, name);
  if (!item) return false;
  tree_->setCurrentItem(item);
  tree_->scrollToItem(item);
  return true;
}

void NavigatorPanel::onItemChanged(QTreeWidgetItem* item, int column) {
  if (updatingChecks_ || column != 0 || item->data(0, GroupRole).toBool()) return;
  const QString kind = item->data(0, KindRole).toString();
  if (!hasVisibility(kind)) return;
  document_.setItemVisible(kind, item->data(0, IndexRole).toInt(),
                           item->checkState(0) == Qt::Checked);
}

void NavigatorPanel::onVisibilityChanged(const QString& kind, int index, bool visible) {
  QTreeWidgetItem* item = findItemByIndex(kind, index);
  if (!item) return;
  const Qt::CheckState state = visible ? Qt::Checked : Qt::Unchecked;
  if (item->checkState(0) == state) return;
  // Following the document, not the user: onItemChanged must not echo it,
  // but the group's tristate still updates.
  updatingChecks_ = true;
  item->setCheckState(0, state);
  updatingChecks_ = false;
}

void NavigatorPanel::showProperties() {
  QTreeWidgetItem* item = tree_->currentItem();
  const bool isItem = item && !item->data(0, GroupRole).toBool();
  const QString kind = isItem ? item->data(0, KindRole).toString() : QString();
  const int index = isItem ? item->data(0, IndexRole).toInt() : -1;
  const PropertyList props = isItem ? describeItem(document_, kind, index) : PropertyList{};
  properties_->setRowCount(static_cast<int>(props.size()));
  for (int r = 0; r < static_cast<int>(props.size()); ++r) {
    properties_->setItem(r, 0, new QTableWidgetItem(props[r].first));
    auto* value = new QTableWidgetItem(props[r].second);
    value->setToolTip(props[r].second);
    properties_->setItem(r, 1, value);
  }
  if (isItem) emit itemSelected(kind, index);
}

void NavigatorPanel::refreshValues() {
  // Only coordinates and muscles show values that change with the pose.
  const QTreeWidgetItem* item = tree_->currentItem();
  if (!isVisible() || !item) return;
  const QString kind = item->data(0, KindRole).toString();
  if (kind != "coordinate" && kind != "muscle") return;
  const PropertyList props = describeItem(document_, kind, item->data(0, IndexRole).toInt());
  if (static_cast<int>(props.size()) != properties_->rowCount()) return showProperties();
  for (int r = 0; r < static_cast<int>(props.size()); ++r)
    if (properties_->item(r, 1)->text() != props[r].second)
      properties_->item(r, 1)->setText(props[r].second);
}

}  // namespace kinesim
