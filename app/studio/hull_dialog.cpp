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
#include "seaway/error.h"
#include "seaway/geometry/diagnosis.h"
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
  m_origin = new QLineEdit(this);
  m_origin->setPlaceholderText(tr("[x, y, z]: the file's origin"));
  m_origin->setToolTip(
      tr("the point (in scaled file coordinates, metres) that becomes the body "
         "origin: midship on the centre plane at the design waterline"));
  form->addRow(tr("Origin"), m_origin);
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
  m_displacement = new QLineEdit(this);
  m_displacement->setPlaceholderText(tr("or a displacement, e.g. 24000 t"));
  m_displacement->setToolTip(
      tr("when given, the preview finds the upright draft that displaces this mass in sea "
         "water and puts it in the draft field"));
  form->addRow(tr("Displacement"), m_displacement);
  m_kg = new QLineEdit(this);
  m_kg->setPlaceholderText(tr("estimated at the preview"));
  m_kg->setToolTip(
      tr("height of the centre of gravity above the base line; the estimate gives "
         "GMt = 4 % of the beam: set the real loading"));
  form->addRow(tr("KG"), m_kg);
  m_gyradius = new QLineEdit(this);
  m_gyradius->setPlaceholderText(tr("estimated at the preview"));
  m_gyradius->setToolTip(
      tr("radii of gyration about x, y, z; estimated as 0.40 B, 0.25 L, "
         "0.25 L"));
  form->addRow(tr("Radii of gyration"), m_gyradius);
  m_stability = new QLabel(this);
  form->addRow(tr("Stability"), m_stability);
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
  connect(m_kg, &QLineEdit::textChanged, this, &HullDialog::updateStability);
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

void HullDialog::setFile(const QString& path, const QString& scale, const QString& axes,
                         const QString& origin) {
  m_importButton->setChecked(true);
  m_file->setText(path);
  m_scale->setText(scale);
  m_axes->setCurrentText(axes);
  m_origin->setText(origin);
}

void HullDialog::setGenerator(const QString& spec) {
  m_generateButton->setChecked(true);
  m_generator->setCurrentText(spec);
}

void HullDialog::setDraft(const QString& draft) {
  m_draft->setText(draft);
}

void HullDialog::setDisplacement(const QString& displacement) {
  m_displacement->setText(displacement);
}

void HullDialog::setKg(const QString& kg) {
  m_kg->setText(kg);
}

QString HullDialog::kg() const {
  return m_kg->text().trimmed();
}

QString HullDialog::gyradius() const {
  return m_gyradius->text().trimmed();
}

QString HullDialog::mass() const {
  return m_previewed ? QStringLiteral("%1 t").arg(m_mass, 0, 'f', 1) : QString();
}

void HullDialog::updateStability() {
  // GMt = KB + BMt - KG, live as KG is typed.
  if (!m_previewed)
    return;
  try {
    const double kg = parseQuantity(m_kg->text().toStdString(), Quantity::kLength);
    const double gm = m_kmt - kg;
    m_stability->setText(tr("GMt %1 m (KMt %2 m, BMt %3 m), Cb %4, displacement %5 t%6")
                             .arg(gm, 0, 'f', 2)
                             .arg(m_kmt, 0, 'f', 2)
                             .arg(m_bmt, 0, 'f', 2)
                             .arg(m_cb, 0, 'f', 3)
                             .arg(m_mass, 0, 'f', 0)
                             .arg(gm > 0.0 ? QString() : tr(": unstable, lower KG")));
  } catch (const std::exception& e) {
    m_stability->setText(tr("KG: %1").arg(QString::fromStdString(e.what())));
  }
}

QString HullDialog::hullYaml() const {
  if (m_importButton->isChecked()) {
    const QString origin = m_origin->text().trimmed();
    return QStringLiteral("{file: \"%1\", scale: %2, axes: \"%3\"%4}")
        .arg(m_file->text().trimmed(), m_scale->text().trimmed(), m_axes->currentText(),
             origin.isEmpty() ? QString() : QStringLiteral(", origin: ") + origin);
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
      const QString origin = m_origin->text().trimmed();
      if (!origin.isEmpty()) {
        // "[x, y, z]" with optional units.
        QString inner = origin;
        inner.remove('[').remove(']');
        const QStringList parts = inner.split(',');
        if (parts.size() != 3)
          throw InputError("the origin is [x, y, z]", "", 0, "origin");
        for (int k = 0; k < 3; ++k)
          options.origin[k] = parseQuantity(parts[k].trimmed().toStdString(), Quantity::kLength);
      }
      const QString file = QDir(m_folder).absoluteFilePath(m_file->text().trimmed());
      mesh = geometry::importMesh(file.toStdString(), options);
    } else {
      const QString spec = m_generator->currentText().trimmed() + '@' + m_panels->text().trimmed();
      mesh = geometry::loadHull(spec.toStdString());
    }
    geometry::FloatingPosition position;
    const QString displacement = m_displacement->text().trimmed();
    if (!displacement.isEmpty()) {
      const double mass = parseQuantity(displacement.toStdString(), Quantity::kMass);
      const double t = geometry::draftForDisplacement(mesh, mass);
      m_draft->setText(QStringLiteral("%1 m").arg(t, 0, 'f', 3));
    }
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
    // The loading from standard ratios where the user has not given one: KG for GMt = 4 % of
    // the beam, radii of gyration 0.40 B, 0.25 L, 0.25 L; the mass is the displacement.
    m_kmt = h.kmt;
    m_bmt = h.bmt;
    m_beam = h.wettedBeam;
    m_length = h.wettedLength;
    m_cb = h.cb;
    m_mass = h.displacement / 1000.0;
    m_previewed = true;
    if (m_kg->text().trimmed().isEmpty())
      m_kg->setText(QStringLiteral("%1 m").arg(h.kmt - 0.04 * h.wettedBeam, 0, 'f', 2));
    if (m_gyradius->text().trimmed().isEmpty())
      m_gyradius->setText(QStringLiteral("[%1 m, %2 m, %2 m]")
                              .arg(0.40 * h.wettedBeam, 0, 'f', 2)
                              .arg(0.25 * h.wettedLength, 0, 'f', 2));
    updateStability();
    // What is wrong with the mesh, said before a run finds out.
    const geometry::MeshDiagnosis d = geometry::diagnose(mesh);
    QStringList warnings;
    if (d.boundaryEdges > 0)
      warnings << tr("the mesh is open: %1 open edges in %2 loops (hydrostatics use the flux "
                     "volume; a panel method needs the wetted part closed)")
                      .arg(d.boundaryEdges)
                      .arg(d.boundaryLoops);
    if (d.inconsistentEdges > 0)
      warnings << tr("%1 edges are oriented inconsistently (seaway mesh convert --repair)")
                      .arg(d.inconsistentEdges);
    if (d.nonManifoldEdges > 0)
      warnings << tr("%1 non-manifold edges").arg(d.nonManifoldEdges);
    if (h.closureError > 0.01 * h.waterplaneArea)
      warnings << tr("an opening of the mesh is under water (closure error %1 m2)")
                      .arg(h.closureError, 0, 'f', 2);
    m_warnings = warnings.join(QStringLiteral("; "));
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
                           .arg(h.waterplaneArea, 0, 'f', 1) +
                       (m_warnings.isEmpty()
                            ? QString()
                            : QStringLiteral("\n") + tr("Warning: %1").arg(m_warnings)));
    return true;
  } catch (const std::exception& e) {
    m_preview->setText(tr("Cannot use this hull: %1").arg(QString::fromStdString(e.what())));
    m_previewed = false;
    m_stability->clear();
    return false;
  }
}

}  // namespace seaway::studio
