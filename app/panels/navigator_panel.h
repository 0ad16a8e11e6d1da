// The Navigator: the current model as a tree (bodies, joints, coordinates,
// markers, muscles, constraints), a show/hide check box on what the view
// draws (bodies, markers, muscles, and their groups), and a read-only
// properties table for the selected item.
#pragma once

#include <QString>
#include <QWidget>

class QTableWidget;
class QTreeWidget;
class QTreeWidgetItem;

namespace kinesim {

class ModelDocument;

class NavigatorPanel : public QWidget {
  Q_OBJECT
 public:
  // Data roles of tree items (column 0).
  enum Role {
    KindRole = Qt::UserRole,  // "model", "body", "joint", ... (see describeItem)
    IndexRole,                // index in the model description
    GroupRole,                // true on group items ("Bodies", "Markers", ...)
  };

  explicit NavigatorPanel(ModelDocument& document, QWidget* parent = nullptr);

  QTreeWidget* getTree() const { return tree_; }
  QTableWidget* getProperties() const { return properties_; }
  // The group item listing items of `kind` ("body" gives "Bodies"), or null.
  QTreeWidgetItem* findGroup(const QString& kind) const;
  int getNumItems(const QString& kind) const;  // children of that group
  QTreeWidgetItem* findItem(const QString& kind, const QString& name) const;
  QTreeWidgetItem* findItemByIndex(const QString& kind, int index) const;
  // Selects and reveals an item (e.g. one picked in the 3D view).
  bool selectItem(const QString& kind, const QString& name);

 signals:
  void itemSelected(const QString& kind, int index);

 private:
  void rebuild();
  void addGroup(QTreeWidgetItem* parent, const QString& title, const QString& kind,
                const QStringList& names);
  void onItemChanged(QTreeWidgetItem* item, int column);
  void onVisibilityChanged(const QString& kind, int index, bool visible);
  void showProperties();
  void refreshValues();

  ModelDocument& document_;
  QTreeWidget* tree_ = nullptr;
  QTableWidget* properties_ = nullptr;
  bool updatingChecks_ = false;  // true while the tree follows the document
};

}  // namespace kinesim
