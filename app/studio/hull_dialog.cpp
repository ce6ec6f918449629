#include "hull_dialog.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QRadioButton>
#include <QVBoxLayout>
#include <exception>

#include "scene_view.h"
#include "seaway/geometry/hull_spec.h"
#include "seaway/geometry/hydrostatics.h"
#include "seaway/geometry/mesh_io.h"
#include "seaway/scene/builders.h"
#include "seaway/units.h"

namespace seaway::studio {

HullDialog::HullDialog(const QString& caseFolder, QWidget* parent)
    : QDialog(parent), m_folder(caseFolder) {
  setWindowTitle(tr("Hull"));
  auto* layout = new QVBoxLayout(this);
  auto* form = new QFormLayout();
  m_importButton = new QRadioButton(tr("Import a mesh file"), this);
  m_generateButton = new QRadioButton(tr("Generate a standard hull"), this);
  m_generateButton->setChecked(true);
  form->addRow(m_importButton);
  auto* fileRow = new QWidget(this);
  auto* fileLayout = new QHBoxLayout(fileRow);
  fileLayout->setContentsMargins(0, 0, 0, 0);
  m_file = new QLineEdit(fileRow);
  auto* browseButton = new QPushButton(tr("Browse..."), fileRow);
  fileLayout->addWidget(m_file, 1);
  fileLayout->addWidget(browseButton);
  form->addRow(tr("File"), fileRow);
  m_scale = new QLineEdit(QStringLiteral("1"), this);
  m_scale->setToolTip(tr("file units to metres (0.001 for millimetres)"));
  form->addRow(tr("Scale"), m_scale);
  m_axes = new QComboBox(this);
  m_axes->setEditable(true);
  m_axes->addItems({QStringLiteral("x,y,z"), QStringLiteral("-x,-y,z"), QStringLiteral("x,-z,y"),
                    QStringLiteral("-x,z,y"), QStringLiteral("y,-x,z")});
  m_axes->setToolTip(tr("the file axes that become body x (forward), y (port), z (up)"));
  form->addRow(tr("Axes"), m_axes);
  form->addRow(m_generateButton);
  m_generator = new QComboBox(this);
  m_generator->setEditable(true);
  m_generator->addItems({QStringLiteral("s175"), QStringLiteral("s175:15.4"),
                         QStringLiteral("wigley:100,10,6.25"), QStringLiteral("box:100,20,5,12"),
                         QStringLiteral("hcylinder:5,60,5"), QStringLiteral("cylinder:10,10"),
                         QStringLiteral("sphere:10")});
  form->addRow(tr("Generator"), m_generator);
  m_panels = new QLineEdit(QStringLiteral("2000"), this);
  form->addRow(tr("Panels"), m_panels);
  m_draft = new QLineEdit(this);
  m_draft->setPlaceholderText(tr("the hull's own waterline"));
  form->addRow(tr("Draft"), m_draft);
  layout->addLayout(form);
  auto* previewButton = new QPushButton(tr("Preview"), this);
  layout->addWidget(previewButton);
  m_preview = new QLabel(this);
  m_preview->setWordWrap(true);
  m_preview->setTextInteractionFlags(Qt::TextSelectableByMouse);
  m_preview->setMinimumHeight(60);
  layout->addWidget(m_preview);
  m_view = new SceneView(this);
  m_view->setMinimumSize(420, 240);
  layout->addWidget(m_view, 1);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  layout->addWidget(buttons);
  connect(browseButton, &QPushButton::clicked, this, &HullDialog::browse);
  connect(previewButton, &QPushButton::clicked, this, [this] { preview(); });
  connect(buttons, &QDialogButtonBox::accepted, this, [this] {
    if (preview())
      accept();
  });
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
}

void HullDialog::browse() {
  const QString path = QFileDialog::getOpenFileName(
      this, tr("Import hull"), m_folder,
      tr("Meshes (*.stl *.obj *.ply *.gltf *.glb *.off *.3ds *.dae *.fbx);;All files (*)"));
  if (!path.isEmpty()) {
    m_file->setText(QDir(m_folder).relativeFilePath(path));
    m_importButton->setChecked(true);
  }
}

void HullDialog::setFile(const QString& path, const QString& scale, const QString& axes) {
  m_importButton->setChecked(true);
  m_file->setText(path);
  m_scale->setText(scale);
  m_axes->setCurrentText(axes);
}

void HullDialog::setGenerator(const QString& spec) {
  m_generateButton->setChecked(true);
  m_generator->setCurrentText(spec);
}

void HullDialog::setDraft(const QString& draft) {
  m_draft->setText(draft);
}

QString HullDialog::hullYaml() const {
  if (m_importButton->isChecked()) {
    return QStringLiteral("{file: \"%1\", scale: %2, axes: \"%3\"}")
        .arg(m_file->text().trimmed(), m_scale->text().trimmed(), m_axes->currentText());
  }
  return QStringLiteral("{generate: \"%1\", panels: %2}")
      .arg(m_generator->currentText().trimmed(), m_panels->text().trimmed());
}

QString HullDialog::draft() const {
  return m_draft->text().trimmed();
}

QString HullDialog::previewText() const {
  return m_preview->text();
}

bool HullDialog::preview() {
  try {
    geometry::Mesh mesh;
    if (m_importButton->isChecked()) {
      geometry::ImportOptions options;
      options.scale = parseQuantity(m_scale->text().toStdString(), Quantity::kDimensionless);
      options.axes = geometry::parseAxes(m_axes->currentText().toStdString());
      const QString file = QDir(m_folder).absoluteFilePath(m_file->text().trimmed());
      mesh = geometry::importMesh(file.toStdString(), options);
    } else {
      const QString spec = m_generator->currentText().trimmed() + '@' + m_panels->text().trimmed();
      mesh = geometry::loadHull(spec.toStdString());
    }
    geometry::FloatingPosition position;
    const QString draftText = draft();
    position.draft = draftText.isEmpty()
                         ? geometry::designDraft(mesh)
                         : parseQuantity(draftText.toStdString(), Quantity::kLength);
    const geometry::Hydrostatics h = geometry::hydrostatics(mesh, position);
    // The hull floating at the draft (waterline at z = 0) in a calm sea, as seaway render
    // --hull draws it.
    geometry::Mesh floating = mesh;
    floating.transform(Mat3::Identity(), Vec3(0.0, 0.0, -(h.zBaseline + position.draft)));
    scene::Scene s;
    s.meshes.push_back(scene::hullWithHydrostaticPressure(floating));
    s.lines.push_back(scene::waterline(s.meshes.front()));
    s.meshes.push_back(scene::waveSurfacePatch([](double, double) { return 0.0; },
                                               scene::surroundingRect(floating.bounds()), 8, 8));
    m_view->setScene(s, true);
    const geometry::BoundingBox box = mesh.bounds();
    m_preview->setText(tr("%1 panels; length %2 m, beam %3 m, depth %4 m\n"
                          "draft %5 m: volume %6 m3, displacement %7 t, KB %8 m, LCB %9 m, "
                          "waterplane %10 m2")
                           .arg(mesh.faceCount())
                           .arg(box.extent().x(), 0, 'f', 2)
                           .arg(box.extent().y(), 0, 'f', 2)
                           .arg(box.extent().z(), 0, 'f', 2)
                           .arg(position.draft, 0, 'f', 2)
                           .arg(h.volume, 0, 'f', 1)
                           .arg(h.displacement / 1000.0, 0, 'f', 1)
                           .arg(h.kb, 0, 'f', 2)
                           .arg(h.lcb, 0, 'f', 2)
                           .arg(h.waterplaneArea, 0, 'f', 1));
    return true;
  } catch (const std::exception& e) {
    m_preview->setText(tr("Cannot use this hull: %1").arg(QString::fromStdString(e.what())));
    return false;
  }
}

}  // namespace seaway::studio
