// Small form pieces the tool dialogs share.
#pragma once

#include <QString>
#include <string>

class QDoubleSpinBox;
class QFormLayout;
class QLineEdit;
class QWidget;

namespace kinesim {

// A labelled row of a line edit and a Browse... button (an open or a save
// file dialog, or a folder dialog). The edit is returned; editingFinished is
// emitted after a file is chosen.
enum class BrowseKind { OpenFile, SaveFile, Folder };
QLineEdit* addFileRow(QFormLayout* form, const QString& label, const char* name, QWidget* parent,
                      const QString& filter, BrowseKind kind);

// A spin box for a time in seconds (9 decimals: setup times such as -0.03333333 stay exact).
QDoubleSpinBox* makeTimeBox(const char* name);

// A "Time range:" row of two time boxes ("<start> to <end>"), named
// startName and endName; the boxes are returned through start and end.
void addTimeRangeRow(QFormLayout* form, const char* startName, const char* endName,
                     QDoubleSpinBox*& start, QDoubleSpinBox*& end);

// A path as an absolute one (empty stays empty).
QString makeAbsolutePath(const std::string& path);

}  // namespace kinesim
