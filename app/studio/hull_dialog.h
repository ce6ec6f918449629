#pragma once
// Hull set-up: import a mesh file (every format the core imports) with scale, axis mapping
// and draft, or generate one of the standard hulls; the preview draws the hull floating at
// the draft, coloured with the hydrostatic pressure, and gives its extents and hydrostatics.

#include <QDialog>
#include <QString>

QT_BEGIN_NAMESPACE
class QComboBox;
class QLabel;
class QLineEdit;
class QRadioButton;
QT_END_NAMESPACE

namespace seaway::studio {

class SceneView;

class HullDialog : public QDialog {
  Q_OBJECT

 public:
  // caseFolder: where relative file names are resolved and written from.
  explicit HullDialog(const QString& caseFolder, QWidget* parent = nullptr);

  // The case file's ship.hull entry as YAML ({file: ..., scale: ..., axes: ...} or
  // {generate: ..., panels: ...}) and the draft (empty: the hull's own waterline).
  QString hullYaml() const;
  QString draft() const;
  // Computes the preview; false with the reason shown when the hull cannot be loaded.
  bool preview();
  QString previewText() const;
  SceneView* previewView() const { return m_view; }

  // Inputs (also for tests).
  void setFile(const QString& path, const QString& scale, const QString& axes);
  void setGenerator(const QString& spec);
  void setDraft(const QString& draft);

 private:
  void browse();

  QString m_folder;
  QRadioButton* m_importButton = nullptr;
  QRadioButton* m_generateButton = nullptr;
  QLineEdit* m_file = nullptr;
  QLineEdit* m_scale = nullptr;
  QComboBox* m_axes = nullptr;
  QComboBox* m_generator = nullptr;
  QLineEdit* m_panels = nullptr;
  QLineEdit* m_draft = nullptr;
  QLabel* m_preview = nullptr;
  SceneView* m_view = nullptr;
};

}  // namespace seaway::studio
