// The studio's document: the case tree model, undo/redo, validation through the core parser,
// unit hints, the property editor, atomic saving (also across a crash) and the round-trip of
// every sample case through the case file that `seaway run` accepts.

#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QFile>
#include <QLineEdit>
#include <QProcess>
#include <QTemporaryDir>
#include <QTranslator>
#include <QtTest>
#include <cstdlib>
#include <cstring>

#include "case_document.h"
#include "hull_dialog.h"
#include "property_editor.h"
#include "seaway/case/case.h"
#include "seaway/geometry/hull_spec.h"
#include "seaway/geometry/mesh_io.h"
#include "unit_hints.h"

using seaway::studio::CaseDocument;
using seaway::studio::NodePath;

namespace {

QString samplePath(const QString& name) {
  return QStringLiteral(SEAWAY_SOURCE_DIR "/resources/cases/") + name;
}

QString readAll(const QString& path) {
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly))
    return {};
  return QString::fromUtf8(f.readAll());
}

// The crash half of the atomic-save test: edits a case and dies after writing the new text
// and before the rename.
int crashWhileSaving(const char* path) {
  CaseDocument doc;
  if (!doc.load(QString::fromLocal8Bit(path)))
    return 3;
  doc.setValue({QStringLiteral("ship"), QStringLiteral("kg")}, QStringLiteral("99 m"));
  doc.save(QString::fromLocal8Bit(path), nullptr, [] { std::abort(); });
  return 4;  // not reached
}

}  // namespace

class DocumentTest : public QObject {
  Q_OBJECT

 private slots:
  void treeShowsEveryKey() {
    CaseDocument doc;
    QString error;
    QVERIFY2(doc.load(samplePath(QStringLiteral("s175_parametric_roll.yaml")), &error),
             qPrintable(error));
    // Top-level keys in file order.
    QStringList keys;
    for (int r = 0; r < doc.rowCount(); ++r)
      keys << doc.index(r, 0).data().toString();
    QCOMPARE(keys, (QStringList{"name", "ship", "waves", "hydrodynamics", "damping", "simulation",
                                "output"}));
    QCOMPARE(doc.value({"ship", "kg"}), QStringLiteral("10.01 m"));
    QCOMPARE(doc.value({"ship", "gyradius", "1"}), QStringLiteral("42 m"));
    // Value and quantity columns of ship.kg, and a flow sequence shown compactly.
    const QModelIndex kg = doc.indexOf({"ship", "kg"});
    QVERIFY(kg.isValid());
    QCOMPARE(doc.pathOf(kg), (NodePath{"ship", "kg"}));
    QCOMPARE(kg.siblingAtColumn(CaseDocument::kValueColumn).data().toString(),
             QStringLiteral("10.01 m"));
    QCOMPARE(kg.siblingAtColumn(CaseDocument::kUnitColumn).data().toString(),
             QStringLiteral("length"));
    QVERIFY(doc.flags(kg.siblingAtColumn(CaseDocument::kValueColumn)) & Qt::ItemIsEditable);
    QVERIFY(!(doc.flags(doc.indexOf({"ship"}, CaseDocument::kValueColumn)) & Qt::ItemIsEditable));
    QCOMPARE(doc.indexOf({"ship", "gyradius"}, CaseDocument::kValueColumn).data().toString(),
             QStringLiteral("[8.33 m, 42 m, 42 m]"));
    QCOMPARE(doc.indexOf({"waves", "frequency"}, CaseDocument::kUnitColumn).data().toString(),
             QStringLiteral("angular rate"));
    QVERIFY(doc.validate().isEmpty());
    QVERIFY(!doc.isModified());
  }

  void editsThroughTheModel() {
    CaseDocument doc;
    QVERIFY(doc.load(samplePath(QStringLiteral("s175_parametric_roll.yaml"))));
    QSignalSpy changed(&doc, &QAbstractItemModel::dataChanged);
    const QModelIndex speed = doc.indexOf({"ship", "speed"}, CaseDocument::kValueColumn);
    QVERIFY(doc.setData(speed, QStringLiteral("12 kn")));
    QCOMPARE(doc.value({"ship", "speed"}), QStringLiteral("12 kn"));
    QCOMPARE(changed.count(), 1);
    QVERIFY(doc.isModified());
    QVERIFY(doc.text().contains(QStringLiteral("speed: 12 kn")));
    // A value of another quantity is refused.
    QVERIFY(!doc.setData(speed, QStringLiteral("12 m")));
    QCOMPARE(doc.value({"ship", "speed"}), QStringLiteral("12 kn"));
    // Mappings are not edited as values.
    QVERIFY(!doc.setData(doc.indexOf({"ship"}, CaseDocument::kValueColumn), QStringLiteral("x")));
  }

  void undoAndRedo() {
    CaseDocument doc;
    QVERIFY(doc.load(samplePath(QStringLiteral("s175_parametric_roll.yaml"))));
    const QString original = doc.text();
    QUndoStack* undo = doc.undoStack();
    // A scalar edit.
    QVERIFY(doc.setValue({"ship", "kg"}, QStringLiteral("10.5 m")));
    QCOMPARE(undo->count(), 1);
    QVERIFY(doc.isModified());
    undo->undo();
    QCOMPARE(doc.value({"ship", "kg"}), QStringLiteral("10.01 m"));
    QVERIFY(!doc.isModified());
    QCOMPARE(doc.text(), original);
    undo->redo();
    QCOMPARE(doc.value({"ship", "kg"}), QStringLiteral("10.5 m"));
    // A new key in an existing mapping (structural) and a list entry that makes its list.
    QVERIFY(doc.setValue({"ship", "draft"}, QStringLiteral("8 m")));
    QCOMPARE(doc.value({"ship", "draft"}), QStringLiteral("8 m"));
    QVERIFY(doc.indexOf({"ship", "draft"}).isValid());
    QVERIFY(doc.addEntry({"devices"}, QString(),
                         QStringLiteral("{type: moving-mass, name: m1, mass_fraction: 1 %}"),
                         QStringLiteral("add")));
    QCOMPARE(doc.value({"devices", "0", "name"}), QStringLiteral("m1"));
    QCOMPARE(doc.rowCount(doc.indexOf({"devices"})), 1);
    QVERIFY(doc.removeEntry({"ship", "kg"}));
    QVERIFY(!doc.hasNode({"ship", "kg"}));
    QCOMPARE(undo->count(), 4);
    // Back through all of it, then forward again.
    undo->undo();
    QCOMPARE(doc.value({"ship", "kg"}), QStringLiteral("10.5 m"));
    undo->undo();
    QVERIFY(!doc.hasNode({"devices"}) || doc.node({"devices"}).size() == 0);
    undo->undo();
    QVERIFY(!doc.hasNode({"ship", "draft"}));
    undo->undo();
    QCOMPARE(doc.text(), original);
    QVERIFY(!doc.isModified());
    while (undo->canRedo())
      undo->redo();
    QVERIFY(!doc.hasNode({"ship", "kg"}));
    QCOMPARE(doc.value({"devices", "0", "name"}), QStringLiteral("m1"));
    QCOMPARE(doc.value({"ship", "draft"}), QStringLiteral("8 m"));
    // Removing a list entry.
    QVERIFY(doc.addEntry({"devices"}, QString(), QStringLiteral("{type: moving-mass, name: m2}"),
                         QStringLiteral("add")));
    QVERIFY(doc.removeEntry({"devices", "0"}));
    QCOMPARE(doc.node({"devices"}).size(), std::size_t{1});
    QCOMPARE(doc.value({"devices", "0", "name"}), QStringLiteral("m2"));
  }

  void validationNamesLineAndKey() {
    CaseDocument doc;
    QVERIFY(doc.load(samplePath(QStringLiteral("s175_parametric_roll.yaml"))));
    // A candidate value is checked without changing the document.
    const QString message = doc.validateWith({"waves", "heading"}, QStringLiteral("north"));
    QVERIFY2(message.contains(QStringLiteral("heading")), qPrintable(message));
    QVERIFY2(message.contains(QStringLiteral(":12")) || message.contains(QStringLiteral("line")),
             qPrintable(message));
    QCOMPARE(doc.value({"waves", "heading"}), QStringLiteral("180 deg"));
    QVERIFY(doc.validateWith({"waves", "heading"}, QStringLiteral("90 deg")).isEmpty());
    // An unknown key is refused by the core parser.
    QVERIFY(doc.setValue({"ship", "colour"}, QStringLiteral("red")));
    QVERIFY2(doc.validate().contains(QStringLiteral("colour")), qPrintable(doc.validate()));
  }

  // A case file with an error opened in a new document: the properties panel's message names
  // that file and its line (it named "untitled.yaml": the views validated the case before the
  // document had taken the file's path).
  void anOpenedCaseWithAnErrorIsNamedByItsFile() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString path = dir.filePath(QStringLiteral("broken_case.yaml"));
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("name: broken\nship:\n  hull: {generate: \"box:60,12,4,8\"}\n  kg: 3 kn\n");
    f.close();
    CaseDocument doc;
    doc.newCase();
    seaway::studio::PropertyEditor editor(&doc);
    QVERIFY(doc.load(path));
    const QString message = editor.message();
    QVERIFY2(message.contains(QStringLiteral("broken_case.yaml")), qPrintable(message));
    QVERIFY2(!message.contains(QStringLiteral("untitled")), qPrintable(message));
    QVERIFY2(message.contains(QStringLiteral("kg")), qPrintable(message));
  }

  void unitHints() {
    using seaway::Quantity;
    using seaway::studio::checkQuantity;
    using seaway::studio::quantityAt;
    const auto at = [](const QString& dotted, const QString& text, const QString& type = {}) {
      return quantityAt(dotted.split('.'), text, type);
    };
    // A value's unit says its quantity anywhere; else its key where it sits.
    QCOMPARE(at("anything", "10 kn"), Quantity::kSpeed);
    QCOMPARE(at("anything", "5 deg"), Quantity::kAngle);
    QCOMPARE(at("ship.draft", "9"), Quantity::kLength);
    QVERIFY(!at("name", "s175").has_value());
    QVERIFY(checkQuantity(QStringLiteral("12 kn"), Quantity::kSpeed).isEmpty());
    QVERIFY(checkQuantity(QStringLiteral("12"), Quantity::kSpeed).isEmpty());
    QVERIFY(!checkQuantity(QStringLiteral("12 m"), Quantity::kSpeed).isEmpty());
    QVERIFY(!checkQuantity(QStringLiteral("fast"), Quantity::kSpeed).isEmpty());
    // By where the key is: a device's keys as its registered type declares them
    // (case/components.h), a roll amplitude an angle and a wave's a length.
    QCOMPARE(at("devices.0.centre_distance", "16", "u-tube-tank"), Quantity::kLength);
    QCOMPARE(at("devices.1.position.2", "0.5", "u-tube-tank"), Quantity::kLength);
    QCOMPARE(at("devices.0.initial_angle", "0.1", "u-tube-tank"), Quantity::kAngle);
    QCOMPARE(at("devices.0.max_force", "5e3", "moving-mass"), Quantity::kForce);
    QVERIFY(!at("devices.0.mode", "passive", "moving-mass").has_value());
    QVERIFY(!at("devices.0.stroke", "2", "no-such-type").has_value());
    QCOMPARE(at("devices.0.stroke", "2 m", "no-such-type"), Quantity::kLength);  // its unit
    // A law's keys as its registered type declares them (case/controller_types.h): kd is a
    // time for the autopilot and a bare gain for a PID; a gain inside a map has none.
    QCOMPARE(at("control.0.kd", "5", "autopilot"), Quantity::kTime);
    QCOMPARE(at("control.1.kd", "0.5", "pid"), Quantity::kDimensionless);
    QCOMPARE(at("control.0.integral_limit", "0.1", "autopilot"), Quantity::kAngle);
    QCOMPARE(at("control.2.sample", "0.1", "feedback"), Quantity::kTime);
    QVERIFY(!at("control.2.gains.roll_rate", "-4", "feedback").has_value());
    // An appendage's keys and its lift and servo maps' as the registry declares them
    // (case/appendage_types.h): a servo's rate an angular rate, a lift table's rows none.
    QCOMPARE(at("appendages.0.span", "3"), Quantity::kLength);
    QCOMPARE(at("appendages.0.position.2", "-5"), Quantity::kLength);
    QCOMPARE(at("appendages.0.servo.rate", "0.2"), Quantity::kAngularRate);
    QCOMPARE(at("appendages.0.lift.stall_angle", "0.4"), Quantity::kAngle);
    QCOMPARE(at("appendages.0.lift.reference_speed", "5"), Quantity::kSpeed);
    QVERIFY(!at("appendages.0.lift.table.0.1", "0.5").has_value());
    QVERIFY(!at("appendages.0.lift.spanwise", "8").has_value());
    // A sensor's keys (case/controller_types.h): its period a time, its point a length; the
    // noise's quantity is its signal's, known when the model is built.
    QCOMPARE(at("sensors.0.noise_period", "0.2"), Quantity::kTime);
    QCOMPARE(at("sensors.0.at.1", "1.5"), Quantity::kLength);
    QVERIFY(!at("sensors.0.noise", "0.1").has_value());
    QCOMPARE(at("sensors.0.noise", "0.1 deg/s"), Quantity::kAngularRate);  // its unit
    QCOMPARE(at("damping.roll.ikeda.amplitude", "0.2"), Quantity::kAngle);
    QCOMPARE(at("waves.amplitude", "1.5"), Quantity::kLength);
    QCOMPARE(at("ship.gyradius.1", "6"), Quantity::kLength);
    // The other sections' keys as their tables declare them (case/case_keys.h).
    QCOMPARE(at("ship.initial.p", "0.1"), Quantity::kAngularRate);
    QCOMPARE(at("waves.frequency", "0.8"), Quantity::kAngularRate);
    QCOMPARE(at("propulsion.thrust.value", "2e5"), Quantity::kForce);
    QCOMPARE(at("green_water.freeing_ports.0.area", "0.5"), Quantity::kArea);
    QCOMPARE(at("loads.mass_items.2.x.1", "12"), Quantity::kLength);
    QCOMPARE(at("control.autopilot.kd", "10"), Quantity::kTime);
    QCOMPARE(at("control.0.network.rate_scale", "0.1", "learning"), Quantity::kAngularRate);
    QVERIFY(!at("loads.weight_curve.points.0.1", "100").has_value());
    // The document finds the entry's type itself.
    CaseDocument doc;
    QVERIFY(doc.load(samplePath(QStringLiteral("s175_beam_seas_tank_passive.yaml"))));
    QCOMPARE(doc.quantityAt({"devices", "0", "natural_period"}, QStringLiteral("20")),
             Quantity::kTime);
    QCOMPARE(doc.data(doc.indexOf({"devices", "0", "damping_ratio"}).siblingAtColumn(2)).toString(),
             seaway::studio::quantityLabel(Quantity::kDimensionless));
    QVERIFY(doc.load(samplePath(QStringLiteral("stabilisers_s175_rrs_and_fins.yaml"))));
    QCOMPARE(doc.quantityAt({"control", "0", "kd"}, QStringLiteral("5")), Quantity::kTime);
  }

  void propertyEditorChecksAsYouType() {
    CaseDocument doc;
    QVERIFY(doc.load(samplePath(QStringLiteral("s175_parametric_roll.yaml"))));
    seaway::studio::PropertyEditor editor(&doc);
    editor.showPath({"ship"});
    QLineEdit* kg = editor.editorFor({"ship", "kg"});
    QVERIFY(kg != nullptr);
    QCOMPARE(kg->text(), QStringLiteral("10.01 m"));
    QVERIFY(editor.editorFor({"ship", "hull"}) == nullptr);  // a mapping, not a value
    // A wrong unit: marked as typed, not committed.
    kg->selectAll();
    QTest::keyClicks(kg, QStringLiteral("10 kn"));
    QVERIFY2(!editor.message().isEmpty(), "a speed typed for a length is flagged");
    QVERIFY(kg->styleSheet().contains(QStringLiteral("background")));
    emit kg->editingFinished();
    QCOMPARE(doc.value({"ship", "kg"}), QStringLiteral("10.01 m"));
    QVERIFY(!doc.isModified());
    // A right one: the message clears; finishing the edit commits an undoable step.
    kg->selectAll();
    QTest::keyClicks(kg, QStringLiteral("10.2 m"));
    QVERIFY2(editor.message().isEmpty(), qPrintable(editor.message()));
    emit kg->editingFinished();
    QCOMPARE(doc.value({"ship", "kg"}), QStringLiteral("10.2 m"));
    doc.undoStack()->undo();
    QCOMPARE(kg->text(), QStringLiteral("10.01 m"));
    // A value the unit parser accepts but the case does not (a negative wave height): the core
    // parser's message is shown while typing.
    editor.showPath({"waves"});
    QLineEdit* height = editor.editorFor({"waves", "height"});
    QVERIFY(height != nullptr);
    height->selectAll();
    QTest::keyClicks(height, QStringLiteral("-8 m"));
    QVERIFY2(editor.message().contains(QStringLiteral("height")), qPrintable(editor.message()));
  }

  // An FMU law's inputs and outputs are mapped by choosing: the editor lists the FMU's
  // variables (from the test suite's PD FMU, tests/fmu/), mapped or not, with the case's
  // signals or commands to choose from; a choice is an undoable edit.
  void propertyEditorMapsAnFmuByChoosing() {
    CaseDocument doc;
    QVERIFY(doc.load(samplePath(QStringLiteral("stabilisers_s175_fmu_fins.yaml"))));
    const QString fmu = QStringLiteral(SEAWAY_TEST_FMU_DIR "/seaway_pd_roll.fmu");
    QVERIFY(doc.setValue({"control", "1", "file"}, fmu));
    QVERIFY(doc.removeEntry({"control", "1", "inputs", "roll_rate"}));
    seaway::studio::PropertyEditor editor(&doc);
    editor.showPath({"control", "1", "inputs"});
    QVERIFY(editor.editorFor({"control", "1", "inputs", "roll"}) != nullptr);
    QComboBox* unmapped = editor.choicesFor({"control", "1", "inputs", "roll_rate"});
    QVERIFY2(unmapped != nullptr, "the FMU's unmapped input is listed");
    QVERIFY(unmapped->currentText().isEmpty());
    QVERIFY(unmapped->findText(QStringLiteral("yaw_rate")) >= 0);
    QVERIFY(unmapped->findText(QStringLiteral("fin.angle")) < 0);  // a command, not a signal
    const int pick = unmapped->findText(QStringLiteral("roll_rate"));
    QVERIFY(pick >= 0);
    unmapped->setCurrentIndex(pick);
    emit unmapped->activated(pick);
    QCOMPARE(doc.value({"control", "1", "inputs", "roll_rate"}), QStringLiteral("roll_rate"));
    QVERIFY2(doc.validate().isEmpty(), qPrintable(doc.validate()));
    doc.undoStack()->undo();
    QVERIFY(!doc.hasNode({"control", "1", "inputs", "roll_rate"}));
    // Outputs: the FMU's outputs with the case's commands.
    editor.showPath({"control", "1", "outputs"});
    QComboBox* steps = editor.choicesFor({"control", "1", "outputs", "steps"});
    QVERIFY(steps != nullptr);
    QVERIFY(steps->findText(QStringLiteral("fin.angle")) >= 0);
    QVERIFY(steps->findText(QStringLiteral("rudder.angle")) >= 0);
    QVERIFY(steps->findText(QStringLiteral("roll")) < 0);
    QCOMPARE(editor.choicesFor({"control", "1", "outputs", "delta"})->currentText(),
             QStringLiteral("fin.angle"));
    // Elsewhere the editor is plain lines.
    editor.showPath({"ship"});
    QVERIFY(editor.choicesFor({"ship", "kg"}) == nullptr);
  }

  void everySampleRoundTrips() {
    // Each sample file: read, saved, read again gives the same tree; case files stay valid and
    // parse to the same case.
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QStringList files =
        QDir(QStringLiteral(SEAWAY_SOURCE_DIR "/resources/cases")).entryList({"*.yaml"});
    QVERIFY(files.size() >= 5);
    for (const QString& name : files) {
      const QString source = samplePath(name);
      CaseDocument doc;
      QString error;
      QVERIFY2(doc.load(source, &error), qPrintable(error));
      // Saved next to the samples' hull folder layout, so relative paths still resolve.
      const QString copy = dir.filePath(name);
      QVERIFY2(doc.save(copy, &error), qPrintable(error));
      const YAML::Node before = YAML::LoadFile(source.toStdString());
      const YAML::Node after = YAML::LoadFile(copy.toStdString());
      QVERIFY2(seaway::studio::sameTree(before, after), qPrintable(name));
      // The leading comments are kept.
      const QString original = readAll(source);
      if (original.startsWith('#'))
        QVERIFY(readAll(copy).startsWith(original.section('\n', 0, 0)));
      // Sweeps and optimisations (a `case:` of their own) round-trip as YAML; they are no case.
      if (original.startsWith(QStringLiteral("case:")) ||
          original.contains(QStringLiteral("\ncase:")))
        continue;
      const seaway::Case a = seaway::loadCase(source.toStdString());
      const seaway::Case b = seaway::loadCase(copy.toStdString());
      QCOMPARE(b.name, a.name);
      QCOMPARE(b.simulation.duration, a.simulation.duration);
      QCOMPARE(b.ship.speed, a.ship.speed);
      QCOMPARE(b.ship.kg.value_or(-1.0), a.ship.kg.value_or(-1.0));
      QCOMPARE(b.appendages.surfaces.size(), a.appendages.surfaces.size());
    }
  }

  void savedCaseRunsOnTheCommandLine() {
    // Edited in the document, saved, run by `seaway run`.
    QTemporaryDir dir;
    CaseDocument doc;
    QVERIFY(doc.load(samplePath(QStringLiteral("stabilisers_s175_fins.yaml"))));
    QVERIFY(doc.setValue({"ship", "speed"}, QStringLiteral("15 kn")));
    QVERIFY(doc.setValue({"control", "roll_stabiliser", "mode"}, QStringLiteral("active_fins")));
    QVERIFY(doc.setValue({"simulation", "duration"}, QStringLiteral("3 s")));
    const QString path = dir.filePath(QStringLiteral("edited.yaml"));
    QVERIFY(doc.save(path));
    QVERIFY(!doc.isModified());
    QCOMPARE(doc.path(), QFileInfo(path).absoluteFilePath());
    QProcess run;
    run.start(QStringLiteral(SEAWAY_CLI), {QStringLiteral("run"), path, QStringLiteral("--out"),
                                           dir.filePath("out"), QStringLiteral("--quiet")});
    QVERIFY(run.waitForFinished(120000));
    QVERIFY2(run.exitCode() == 0, run.readAllStandardError().constData());
    const QString summary = readAll(dir.filePath(QStringLiteral("out/summary.json")));
    QVERIFY(summary.contains(QStringLiteral("max_abs_roll_deg")));
    const QString csv = readAll(dir.filePath(QStringLiteral("out/timeseries.csv")));
    QVERIFY(csv.startsWith(QStringLiteral("time_s")));
  }

  void saveIsAtomicAcrossACrash() {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("case.yaml"));
    QVERIFY(QFile::copy(samplePath(QStringLiteral("s175_parametric_roll.yaml")), path));
    const QString before = readAll(path);
    // A process that dies after writing the new text and before the rename.
    QProcess child;
    child.start(QCoreApplication::applicationFilePath(), {QStringLiteral("--crash-save"), path});
    QVERIFY(child.waitForFinished(60000));
    QVERIFY2(child.exitStatus() == QProcess::CrashExit,
             qPrintable(QStringLiteral("exit code %1").arg(child.exitCode())));
    QCOMPARE(readAll(path), before);
    // A normal save replaces the file whole and leaves no temporary file behind.
    CaseDocument doc;
    QVERIFY(doc.load(path));
    QVERIFY(doc.setValue({"ship", "kg"}, QStringLiteral("9.9 m")));
    const QStringList filesBefore = QDir(dir.path()).entryList(QDir::Files);
    QVERIFY(doc.save(path));
    CaseDocument reread;
    QVERIFY(reread.load(path));
    QCOMPARE(reread.value({"ship", "kg"}), QStringLiteral("9.9 m"));
    QVERIFY(QDir(dir.path()).entryList(QDir::Files).size() == filesBefore.size());
  }

  void newCaseIsValid() {
    CaseDocument doc;
    doc.newCase();
    QVERIFY2(doc.validate().isEmpty(), qPrintable(doc.validate()));
    QVERIFY(doc.path().isEmpty());
    QVERIFY(!doc.isModified());
  }

  void hullDialogPreviewsHydrostatics() {
    QTemporaryDir dir;
    seaway::studio::HullDialog dialog(dir.path());
    dialog.setGenerator(QStringLiteral("wigley:100,10,6.25"));
    QVERIFY2(dialog.preview(), qPrintable(dialog.previewText()));
    QVERIFY(dialog.previewText().contains(QStringLiteral("displacement")));
    QCOMPARE(dialog.hullYaml(), QStringLiteral("{generate: \"wigley:100,10,6.25\", panels: 2000}"));
    // An imported file with scale and axes: a 100 x 20 x 5 m box in millimetres.
    const QString stl = dir.filePath(QStringLiteral("box.stl"));
    seaway::geometry::Mesh box = seaway::geometry::loadHull("box:100,20,5");
    box.transform(seaway::Mat3::Identity() * 1000.0, seaway::Vec3::Zero());
    seaway::geometry::writeMesh(box, stl.toStdString());
    dialog.setFile(QStringLiteral("box.stl"), QStringLiteral("0.001"), QStringLiteral("x,y,z"));
    dialog.setDraft(QStringLiteral("4 m"));
    QVERIFY2(dialog.preview(), qPrintable(dialog.previewText()));
    QVERIFY2(dialog.previewText().contains(QStringLiteral("volume 8000.0 m3")),
             qPrintable(dialog.previewText()));
    QCOMPARE(dialog.hullYaml(),
             QStringLiteral("{file: \"box.stl\", scale: 0.001, axes: \"x,y,z\"}"));
    QCOMPARE(dialog.draft(), QStringLiteral("4 m"));
    // A displacement instead of the draft: the box's waterplane is 2000 m2, so 6150 t of sea
    // water (1025 kg/m3) float it at 3 m.
    dialog.setDisplacement(QStringLiteral("6150 t"));
    QVERIFY2(dialog.preview(), qPrintable(dialog.previewText()));
    QCOMPARE(dialog.draft(), QStringLiteral("3.000 m"));
    QCOMPARE(dialog.mass(), QStringLiteral("6150.0 t"));
    QVERIFY2(dialog.previewText().contains(QStringLiteral("volume 6000.0 m3")),
             qPrintable(dialog.previewText()));
    // More than the hull can float: refused with the core's reason.
    dialog.setDisplacement(QStringLiteral("1e6 t"));
    QVERIFY(!dialog.preview());
    QVERIFY2(dialog.previewText().contains(QStringLiteral("cannot float")),
             qPrintable(dialog.previewText()));
    dialog.setDisplacement(QString());
    dialog.setDraft(QStringLiteral("4 m"));
    // A wrong axis mapping is refused with the core's reason.
    dialog.setFile(QStringLiteral("box.stl"), QStringLiteral("0.001"), QStringLiteral("x,y"));
    QVERIFY(!dialog.preview());
    QVERIFY(dialog.previewText().contains(QStringLiteral("axes")));
  }

  void germanTranslationLoads() {
    QTranslator translator;
    QVERIFY(translator.load(QStringLiteral(":/i18n/seaway_de.qm")));
    QCOMPARE(translator.translate("seaway::studio::CaseDocument", "Value"), QStringLiteral("Wert"));
    QCOMPARE(translator.translate("seaway::studio::MainWindow", "&File"), QStringLiteral("&Datei"));
  }

  // Unit errors in the interface language: in English the studio's words are the core's (the
  // command line's) exactly; in German they are German, with the file, line and key of a case
  // error kept.
  void unitErrorsSpeakTheInterfaceLanguage() {
    using seaway::Quantity;
    using seaway::studio::checkQuantity;
    const std::vector<std::pair<QString, Quantity>> bad = {
        {QStringLiteral("3 kn"), Quantity::kLength},
        {QString(), Quantity::kLength},
        {QStringLiteral("ten m"), Quantity::kLength},
        {QStringLiteral("inf m"), Quantity::kLength},
        {QStringLiteral("1e308 t"), Quantity::kMass},
        {QStringLiteral("3 furlongs"), Quantity::kTime},
        {QStringLiteral("2 deg/s"), Quantity::kAngle}};
    for (const auto& [text, q] : bad) {
      QString core;
      try {
        seaway::parseQuantity(text.toStdString(), q);
      } catch (const seaway::InputError& e) {
        core = QString::fromStdString(e.what());
      }
      QVERIFY2(!core.isEmpty(), qPrintable(text));
      QCOMPARE(checkQuantity(text, q), core);
    }
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("unit_case.yaml"));
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("name: u\nship:\n  hull: {generate: \"box:60,12,4,8\"}\n  kg: 3 kn\n");
    f.close();
    CaseDocument doc;
    QVERIFY(doc.load(path));
    const QString english = doc.validate();
    QVERIFY2(english.endsWith(QStringLiteral("unit_case.yaml:4: 'ship.kg': unit 'kn' is a speed, "
                                             "expected a length")),
             qPrintable(english));
    QTranslator german;
    QVERIFY(german.load(QStringLiteral(":/i18n/seaway_de.qm")));
    QCoreApplication::installTranslator(&german);
    const QString typed = checkQuantity(QStringLiteral("3 kn"), Quantity::kLength);
    const QString verdict = doc.validate();
    const QString unknown = checkQuantity(QStringLiteral("3 furlongs"), Quantity::kTime);
    QCoreApplication::removeTranslator(&german);
    QCOMPARE(typed, QStringLiteral("die Einheit 'kn' gehört zur Größe Geschwindigkeit, erwartet: "
                                   "Länge"));
    QVERIFY2(verdict.endsWith(QStringLiteral("unit_case.yaml:4: 'ship.kg': die Einheit 'kn' gehört "
                                             "zur Größe Geschwindigkeit, erwartet: Länge")),
             qPrintable(verdict));
    QVERIFY2(unknown.startsWith(QStringLiteral("unbekannte Einheit")), qPrintable(unknown));
  }
};

int main(int argc, char** argv) {
  if (argc == 3 && std::strcmp(argv[1], "--crash-save") == 0) {
    QCoreApplication app(argc, argv);
    return crashWhileSaving(argv[2]);
  }
  QApplication app(argc, argv);
  DocumentTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "document_test.moc"
