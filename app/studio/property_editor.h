#pragma once
// The property editor: the values of the selected node of the case tree, one line each, with
// the quantity's units beside it. A value is checked as it is typed (its unit, then the whole
// case through the core parser, whose message names the line and the key) and committed to
// the document as an undoable step when the edit is finished and the unit is right.
// The inputs and outputs of a law brought as an FMU are mapped by choosing: the editor lists
// the FMU's input (or output) variables from its model description, mapped or not, each with
// the signals (or commands) of the case to choose from.

#include <QString>
#include <QWidget>
#include <vector>

#include "case_document.h"

QT_BEGIN_NAMESPACE
class QComboBox;
class QFormLayout;
class QLabel;
class QLineEdit;
QT_END_NAMESPACE

namespace seaway::studio {

class PropertyEditor : public QWidget {
  Q_OBJECT

 public:
  explicit PropertyEditor(CaseDocument* document, QWidget* parent = nullptr);

  // Shows the values under path (a mapping or sequence: its scalar entries; a scalar: itself).
  void showPath(const NodePath& path);
  NodePath shownPath() const { return m_path; }
  // The editor line of a value (tests), or null; the choices beside it (an FMU's mapping), or
  // null.
  QLineEdit* editorFor(const NodePath& path) const;
  QComboBox* choicesFor(const NodePath& path) const;
  // The message under the values: empty when the typed value and the case are valid.
  QString message() const;

 private:
  struct Row {
    NodePath path;
    QLineEdit* edit = nullptr;
    QLabel* unit = nullptr;
    QComboBox* choices = nullptr;  // an editable combo whose line is `edit`
  };
  // For control/<i>/inputs or /outputs of an FMU law: the variables to list (the mapped ones
  // first) and the names to choose from; false otherwise.
  bool fmuMapping(QStringList* variables, QStringList* choices) const;
  void rebuild();
  void refreshValues();
  // Checks a typed text; empty when it may be committed (the unit is right).
  QString check(const Row& row, const QString& text, QString* caseMessage) const;
  void onEdited(std::size_t row);
  void onFinished(std::size_t row);

  CaseDocument* m_doc;
  NodePath m_path;
  QLabel* m_title = nullptr;
  QWidget* m_form = nullptr;
  QFormLayout* m_layout = nullptr;
  QLabel* m_message = nullptr;
  std::vector<Row> m_rows;
};

}  // namespace seaway::studio
