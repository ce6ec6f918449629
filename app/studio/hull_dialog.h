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
  // The loading the dialog proposes (estimated from standard ratios, edited by the user): KG
  // above the base line, the radii of gyration about x, y, z, and the mass (the displacement at
  // the draft). Empty before a preview.
  QString kg() const;
  QString gyradius() const;
  QString mass() const;
  // The new hull's waterline length (m) at the draft, 0 before a preview.
  double waterlineLength() const { return m_length; }
  // Warnings about the mesh (open, inconsistent), empty when none.
  QString meshWarnings() const { return m_warnings; }
  // Computes the preview; false with the reason shown when the hull cannot be loaded.
  bool preview();
  QString previewText() const;
  SceneView* previewView() const { return m_view; }

  // Inputs (also for tests).
  void setFile(const QString& path, const QString& scale, const QString& axes,
               const QString& origin = QString());
  void setGenerator(const QString& spec);
  void setDraft(const QString& draft);
  // A displacement (a mass, "9000 t") instead of a draft: the preview finds the upright draft
  // that displaces it (in sea water) and writes it in the draft field. Empty: the draft field
  // counts.
  void setDisplacement(const QString& displacement);
  void setKg(const QString& kg);

 private:
  void browse();
  void updateStability();

  QString m_folder;
  QRadioButton* m_importButton = nullptr;
  QRadioButton* m_generateButton = nullptr;
  QLineEdit* m_file = nullptr;
  QLineEdit* m_scale = nullptr;
  QComboBox* m_axes = nullptr;
  QLineEdit* m_origin = nullptr;
  QComboBox* m_generator = nullptr;
  QLineEdit* m_panels = nullptr;
  QLineEdit* m_draft = nullptr;
  QLineEdit* m_displacement = nullptr;
  QLineEdit* m_kg = nullptr;
  QLineEdit* m_gyradius = nullptr;
  QLabel* m_stability = nullptr;
  QLabel* m_preview = nullptr;
  // From the last preview: KB + BMt above the base line, beam, Cb, displacement (t).
  double m_kmt = 0.0, m_bmt = 0.0, m_beam = 0.0, m_cb = 0.0, m_mass = 0.0, m_length = 0.0;
  bool m_previewed = false;
  QString m_warnings;
  SceneView* m_view = nullptr;
};

}  // namespace seaway::studio
