#include "app/dialogs/form_widgets.h"

#include <QDoubleSpinBox>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <string>

#include "app/common/file_chooser.h"

namespace kinesim {

QLineEdit* addFileRow(QFormLayout* form, const QString& label, const char* name, QWidget* parent,
                      const QString& filter, BrowseKind kind) {
  auto* edit = new QLineEdit;
  edit->setObjectName(name);
  auto* browse = new QPushButton(QObject::tr("Browse..."));
  browse->setObjectName(QLatin1String(name) + "Browse");
  auto* row = new QHBoxLayout;
  row->addWidget(edit, 1);
  row->addWidget(browse);
  form->addRow(label, row);
  QObject::connect(browse, &QPushButton::clicked, parent, [=] {
    const QString start =
        edit->text().isEmpty() ? QString() : QFileInfo(edit->text()).absolutePath();
    QString path;
    switch (kind) {
      case BrowseKind::OpenFile:
        path = chooseOpenFile(parent, label, start, filter);
        break;
      case BrowseKind::SaveFile:
        path = chooseSaveFile(parent, label, start, filter);
        break;
      case BrowseKind::Folder:
        path = chooseFolder(parent, label, edit->text());
        break;
    }
    if (!path.isEmpty()) {
      edit->setText(path);
      emit edit->editingFinished();
    }
  });
  return edit;
}

QDoubleSpinBox* makeTimeBox(const char* name) {
  auto* box = new QDoubleSpinBox;
  box->setObjectName(name);
  box->setDecimals(9);
  box->setRange(-1e6, 1e6);
  box->setSingleStep(0.01);
  box->setSuffix(" s");
  return box;
}

void addTimeRangeRow(QFormLayout* form, const char* startName, const char* endName,
                     QDoubleSpinBox*& start, QDoubleSpinBox*& end) {
  start = makeTimeBox(startName);
  end = makeTimeBox(endName);
  auto* range = new QHBoxLayout;
  range->addWidget(start);
  range->addWidget(new QLabel(QObject::tr("to")));
  range->addWidget(end);
  form->addRow(QObject::tr("Time range:"), range);
}

QString makeAbsolutePath(const std::string& path) {
  if (path.empty()) return QString();
  return QFileInfo(QString::fromStdString(path)).absoluteFilePath();
}

}  // namespace kinesim
