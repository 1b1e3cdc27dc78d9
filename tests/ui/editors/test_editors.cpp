// Widget tests of the study editors on the offscreen platform: the vessel properties editor
// (mass and r44 edits undo and round-trip through save and reopen; a negative mass shows the
// core's error text and changes nothing; appendage and point tables; loading condition with
// trim/heel typed in degrees and stored in radians; hull particulars and roll damping; the
// radii of gyration <-> inertia tensor switch; roll-period tuning) and the import dialog's
// generators (a generated box is kept by the study across save/reopen).
//
// Reference values: the demo RHIB (resources/vessels/rhib.json): mass 7242 kg, r44 0.9357 m,
// the radius `davit-cli vessel tune --by gyradius` found for its 2.4 s natural roll period
// (commit f467598); every other expected value is an identity (what was typed or generated,
// degrees -> radians by π/180, the tensor m·r² of the radii and back) or the core's own error
// text for a refused value.

#include "import_hull_dialog.h"
#include "main_window.h"
#include "study_document.h"
#include "vessel_editor.h"

#include "base/error.h"
#include "base/paths.h"
#include "base/units.h"
#include "hydro/bem/solver.h"
#include "mesh/generators.h"
#include "motion/vessel.h"
#include "motion/vessel_hydro.h"
#include "motion/vessel_model.h"
#include "study/study.h"

#include <QApplication>
#include <QComboBox>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTimer>
#include <QTreeWidget>
#include <QtTest>

#include <filesystem>
#include <functional>

using namespace davit::ui;
namespace fs = std::filesystem;

namespace {

QByteArray fileBytes(const fs::path& p)
{
    QFile f(QString::fromStdString(p.string()));
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

double fieldValue(VesselEditor* e, const char* name)
{
    auto* le = e->findChild<QLineEdit*>(QLatin1String(name));
    return le ? le->text().toDouble() : std::nan("");
}

fs::path canonicalPath(const fs::path& p)
{
    return fs::weakly_canonical(p);
}

/// A WAMIT .gdf of a closed unit cube (6 quads, outward normals).
QByteArray cubeGdf()
{
    return "cube\n1.0 9.80665\n0 0\n6\n"
           "0 0 -0.5\n0 1 -0.5\n1 1 -0.5\n1 0 -0.5\n"
           "0 0 0.5\n1 0 0.5\n1 1 0.5\n0 1 0.5\n"
           "0 0 -0.5\n1 0 -0.5\n1 0 0.5\n0 0 0.5\n"
           "0 1 -0.5\n0 1 0.5\n1 1 0.5\n1 1 -0.5\n"
           "0 0 -0.5\n0 0 0.5\n0 1 0.5\n0 1 -0.5\n"
           "1 0 -0.5\n1 1 -0.5\n1 1 0.5\n1 0 0.5\n";
}

} // namespace

class TestEditors : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void vesselEditUndoSaveReopen();
    void negativeMassRefused();
    void appendagesAndPoints();
    void loadingConditionInDegrees();
    void particularsAndRollDamping();
    void radiiInertiaTensorSwitch();
    void generatedBoxRoundTrips();
    void generatorGradingOption();
    void fileHullRoundTripsWithTransform();
    void tuneRollByGyradius();
    void tuneCancels();
    void reachableFromTreeAndMenu();
};

void TestEditors::initTestCase()
{
    QCoreApplication::setOrganizationName(QStringLiteral("DavitTest"));
    QCoreApplication::setApplicationName(QStringLiteral("test_editors"));
}

void TestEditors::vesselEditUndoSaveReopen()
{
    MainWindow w;
    w.openStudy(QString::fromStdString(davit::demoStudyPath().string()));
    StudyDocument* doc = w.document();
    const fs::path bundled = doc->study().boat;
    const QByteArray bundledBytes = fileBytes(bundled);
    const davit::Vessel original = doc->vessel(VesselRole::Boat);
    QCOMPARE(original.mass, 7242.0);
    QCOMPARE(original.radiiOfGyration->x(), 0.9357);

    w.showVesselEditor(1);
    VesselEditor* e = w.vesselEditor();
    QCOMPARE(e->role(), VesselRole::Boat);
    QCOMPARE(fieldValue(e, "vesselMass"), 7242.0);

    // Two edits, typed as a user would: two undo steps.
    const int steps0 = doc->undoStack()->count();
    QVERIFY2(e->setFieldText(QStringLiteral("vesselMass"), QStringLiteral("7500")),
             qPrintable(e->errorText()));
    QVERIFY2(e->setFieldText(QStringLiteral("vesselR44"), QStringLiteral("1.05")),
             qPrintable(e->errorText()));
    QCOMPARE(doc->undoStack()->count(), steps0 + 2);
    QCOMPARE(doc->vessel(VesselRole::Boat).mass, 7500.0);
    QCOMPARE(doc->vessel(VesselRole::Boat).radiiOfGyration->x(), 1.05);
    QVERIFY(doc->isVesselEdited(VesselRole::Boat));
    QVERIFY(!doc->isVesselEdited(VesselRole::Ship));
    QVERIFY(doc->isModified());
    QCOMPARE(fileBytes(bundled), bundledBytes); // nothing written before saving

    // Undo restores exactly, and the editor follows.
    doc->undoStack()->undo();
    QCOMPARE(doc->vessel(VesselRole::Boat).radiiOfGyration->x(), 0.9357);
    QCOMPARE(fieldValue(e, "vesselR44"), 0.9357);
    QCOMPARE(doc->vessel(VesselRole::Boat).mass, 7500.0);
    doc->undoStack()->undo();
    QCOMPARE(davit::vesselToJson(doc->vessel(VesselRole::Boat)), davit::vesselToJson(original));
    QCOMPARE(fieldValue(e, "vesselMass"), 7242.0);
    QVERIFY(!doc->isVesselEdited(VesselRole::Boat));
    doc->undoStack()->redo();
    doc->undoStack()->redo();
    QCOMPARE(doc->vessel(VesselRole::Boat).mass, 7500.0);
    QCOMPARE(doc->vessel(VesselRole::Boat).radiiOfGyration->x(), 1.05);

    // Save: the bundled vessel is copied next to the study (resources untouched).
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("edited.davit"));
    doc->save(path);
    QVERIFY(!doc->isModified());
    const fs::path copy = fs::path(dir.path().toStdString()) / "edited-rhib.json";
    QVERIFY(fs::exists(copy));
    QCOMPARE(canonicalPath(doc->study().boat), canonicalPath(copy));
    QCOMPARE(fileBytes(bundled), bundledBytes);
    QCOMPARE(canonicalPath(doc->study().ship), canonicalPath(original.baseDir / "frigate.json"));

    // Reopen: the study refers to the copy, which holds the edits and the same hull.
    StudyDocument reopened;
    reopened.open(path);
    QCOMPARE(canonicalPath(reopened.study().boat), canonicalPath(copy));
    davit::Vessel back = reopened.vessel(VesselRole::Boat);
    QCOMPARE(back.mass, 7500.0);
    QCOMPARE(back.radiiOfGyration->x(), 1.05);
    QCOMPARE(canonicalPath(back.hullPath()), canonicalPath(original.hullPath()));
    davit::Vessel expected = original;
    expected.mass = 7500.0;
    expected.radiiOfGyration->x() = 1.05;
    expected.hullFile = back.hullFile;
    QCOMPARE(davit::vesselToJson(back), davit::vesselToJson(expected));
    QVERIFY(!reopened.isVesselEdited(VesselRole::Boat));

    // The copy is the study's own now: a further edit is saved in place.
    QVERIFY(e->setFieldText(QStringLiteral("vesselMass"), QStringLiteral("8000")));
    doc->save();
    QCOMPARE(davit::readVessel(copy).mass, 8000.0);
    // Undo after saving: the definition in memory differs from the file again.
    doc->undoStack()->undo();
    QCOMPARE(doc->vessel(VesselRole::Boat).mass, 7500.0);
    QVERIFY(doc->isVesselEdited(VesselRole::Boat));
    QVERIFY(doc->isModified());
    // The session's view of unsaved edits: the edited definition in memory (no file), the
    // unedited ship from its file.
    const davit::VesselOverrides eff = doc->vesselOverrides();
    QVERIFY(eff.boat.has_value());
    QVERIFY(!eff.ship.has_value());
    QCOMPARE(eff.boat->mass, 7500.0);
    QCOMPARE(canonicalPath(eff.boat->hullPath()), canonicalPath(original.hullPath()));
    QVERIFY(w.waitIdle(60000));
}

void TestEditors::negativeMassRefused()
{
    MainWindow w;
    w.openStudy(QString::fromStdString(davit::demoStudyPath().string()));
    StudyDocument* doc = w.document();
    w.showVesselEditor(1);
    VesselEditor* e = w.vesselEditor();
    const std::string before = davit::vesselToJson(doc->vessel(VesselRole::Boat));
    const int steps = doc->undoStack()->count();

    // The core's own text for this mistake.
    QString coreText;
    try {
        davit::Vessel v = doc->vessel(VesselRole::Boat);
        v.mass = -5.0;
        StudyDocument::checkedVessel(v, doc->study().boat.filename().string());
    } catch (const davit::InputError& ex) {
        coreText = QString::fromUtf8(ex.what());
    }
    QVERIFY(coreText.contains(QStringLiteral("mass")));

    QVERIFY(!e->setFieldText(QStringLiteral("vesselMass"), QStringLiteral("-5")));
    QCOMPARE(e->errorText(), coreText);
    QVERIFY(e->findChild<QLabel*>(QStringLiteral("vesselError"))->isVisibleTo(e));
    QCOMPARE(davit::vesselToJson(doc->vessel(VesselRole::Boat)), before);
    QCOMPARE(doc->undoStack()->count(), steps);
    QVERIFY(!doc->isVesselEdited(VesselRole::Boat));
    QVERIFY(!doc->isModified());
    QCOMPARE(fieldValue(e, "vesselMass"), 7242.0); // the field shows the vessel's value again

    // Not a number: refused with its own message; a good value clears the error.
    QVERIFY(!e->setFieldText(QStringLiteral("vesselZG"), QStringLiteral("abc")));
    QVERIFY(e->errorText().contains(QStringLiteral("not a number")));
    QVERIFY(e->setFieldText(QStringLiteral("vesselZG"), QStringLiteral("0.2")));
    QVERIFY(e->errorText().isEmpty());
    QCOMPARE(doc->vessel(VesselRole::Boat).centreOfGravity.z(), 0.2);
    QVERIFY(w.waitIdle(60000));
}

void TestEditors::appendagesAndPoints()
{
    MainWindow w;
    w.openStudy(QString::fromStdString(davit::demoStudyPath().string()));
    StudyDocument* doc = w.document();
    w.showVesselEditor(1);
    VesselEditor* e = w.vesselEditor();
    auto* table = e->findChild<QTableWidget*>(QStringLiteral("vesselAppendages"));
    auto* kind = e->findChild<QComboBox*>(QStringLiteral("vesselAppendageKind"));
    auto* add = e->findChild<QPushButton*>(QStringLiteral("vesselAddAppendage"));
    QVERIFY(table && kind && add);
    // The RHIB's two outboards: their lower units (rudders) and their propellers
    // (resources/vessels/rhib.json).
    const int rows0 = table->rowCount();
    QCOMPARE(rows0, 4);
    QCOMPARE(doc->vessel(VesselRole::Boat).appendages.rudders.size(), std::size_t(2));

    kind->setCurrentIndex(0); // bilge keel pair
    add->click();
    QVERIFY2(e->errorText().isEmpty(), qPrintable(e->errorText()));
    QCOMPARE(table->rowCount(), rows0 + 1);
    QCOMPARE(doc->vessel(VesselRole::Boat).appendages.bilgeKeels.size(), std::size_t(1));
    // Row 0 is the keel (keels are listed first): length column 1, z column 5.
    table->item(0, 1)->setText(QStringLiteral("3.5"));
    table->item(0, 5)->setText(QStringLiteral("-0.55"));
    const davit::BilgeKeel k = doc->vessel(VesselRole::Boat).appendages.bilgeKeels.at(0);
    QCOMPARE(k.length, 3.5);
    QCOMPARE(k.position.z(), -0.55);
    // A negative breadth is refused by the vessel reader's check.
    table->item(0, 2)->setText(QStringLiteral("-1"));
    QVERIFY(e->errorText().contains(QStringLiteral("breadth")));
    QVERIFY(doc->vessel(VesselRole::Boat).appendages.bilgeKeels.at(0).breadth > 0.0);
    // A second skeg is refused; one is fine.
    kind->setCurrentIndex(1);
    add->click();
    QVERIFY(doc->vessel(VesselRole::Boat).appendages.skeg.has_value());
    add->click();
    QVERIFY(e->errorText().contains(QStringLiteral("skeg")));

    // Points: rename and move; undo restores.
    auto* points = e->findChild<QTableWidget*>(QStringLiteral("vesselPoints"));
    QVERIFY(points);
    int row = -1;
    for (int r = 0; r < points->rowCount(); ++r)
        if (points->item(r, 0)->text() == QStringLiteral("console"))
            row = r;
    QVERIFY(row >= 0);
    points->item(row, 0)->setText(QStringLiteral("helm"));
    QVERIFY(doc->vessel(VesselRole::Boat).points.count("helm"));
    QVERIFY(!doc->vessel(VesselRole::Boat).points.count("console"));
    for (int r = 0; r < points->rowCount(); ++r)
        if (points->item(r, 0)->text() == QStringLiteral("helm"))
            row = r;
    points->item(row, 1)->setText(QStringLiteral("0.75"));
    QCOMPARE(doc->vessel(VesselRole::Boat).points.at("helm").x(), 0.75);
    doc->undoStack()->undo(); // move
    doc->undoStack()->undo(); // rename
    QVERIFY(doc->vessel(VesselRole::Boat).points.count("console"));
    QCOMPARE(doc->vessel(VesselRole::Boat).points.at("console").x(), 0.5);
    // An image of the editor window kept in the build tree for inspection.
    QVERIFY(w.findChild<QWidget*>(QStringLiteral("vesselWindow"))
                ->grab()
                .save(QStringLiteral(DAVIT_BINARY_DIR "/tests/ui/editors/vessel_editor.png")));
    QVERIFY(w.waitIdle(60000));
}

namespace {

/// The core's own error text for `change` applied to the document's vessel (empty: accepted).
QString coreErrorText(StudyDocument* doc, VesselRole role,
                      const std::function<void(davit::Vessel&)>& change)
{
    davit::Vessel v = doc->vessel(role);
    change(v);
    try {
        StudyDocument::checkedVessel(v, doc->vesselPath(role).filename().string());
    } catch (const davit::Error& e) {
        return QString::fromUtf8(e.what());
    }
    return {};
}

/// The top-level keys of a JSON file.
QStringList jsonKeys(const fs::path& p)
{
    return QJsonDocument::fromJson(fileBytes(p)).object().keys();
}

/// Checks that typing `text` into `field` is refused with exactly the core's text (when given)
/// and changes neither the vessel nor the undo stack.
void expectRefused(VesselEditor* e, StudyDocument* doc, const char* field, const QString& text,
                   const QString& coreText, const QString& mustContain)
{
    const std::string before = davit::vesselToJson(doc->vessel(VesselRole::Boat));
    const int steps = doc->undoStack()->count();
    QVERIFY2(!e->setFieldText(QLatin1String(field), text), field);
    if (!coreText.isEmpty())
        QCOMPARE(e->errorText(), coreText);
    QVERIFY2(e->errorText().contains(mustContain), qPrintable(e->errorText()));
    QCOMPARE(davit::vesselToJson(doc->vessel(VesselRole::Boat)), before);
    QCOMPARE(doc->undoStack()->count(), steps);
}

} // namespace

void TestEditors::loadingConditionInDegrees()
{
    MainWindow w;
    w.openStudy(QString::fromStdString(davit::demoStudyPath().string()));
    StudyDocument* doc = w.document();
    w.showVesselEditor(1);
    VesselEditor* e = w.vesselEditor();
    const davit::Vessel original = doc->vessel(VesselRole::Boat);
    QCOMPARE(original.draft, 0.6641268486); // resources/vessels/rhib.json
    QCOMPARE(fieldValue(e, "vesselTrimDeg"), 0.0);
    QCOMPARE(fieldValue(e, "vesselHeelDeg"), 0.0);

    // Degrees in, radians stored: 1.5° = π/120 = 0.026179938779914945 rad, −2.5° = −π/72 =
    // −0.04363323129985824 rad (π from the definition; tolerance 1e-12, the JSON round trip
    // through trim_deg costs a few ulps).
    const double trimRad = 0.026179938779914945, heelRad = -0.04363323129985824;
    const int steps0 = doc->undoStack()->count();
    QVERIFY2(e->setFieldText(QStringLiteral("vesselTrimDeg"), QStringLiteral("1")),
             qPrintable(e->errorText()));
    QVERIFY2(e->setFieldText(QStringLiteral("vesselTrimDeg"), QStringLiteral("1.5")),
             qPrintable(e->errorText()));
    QCOMPARE(doc->undoStack()->count(), steps0 + 1); // repeated edits of one field merge
    QVERIFY(e->setFieldText(QStringLiteral("vesselHeelDeg"), QStringLiteral("-2.5")));
    QVERIFY(e->setFieldText(QStringLiteral("vesselDraft"), QStringLiteral("0.7")));
    QCOMPARE(doc->undoStack()->count(), steps0 + 3);
    QVERIFY(std::abs(doc->vessel(VesselRole::Boat).trim - trimRad) <= 1e-12);
    QVERIFY(std::abs(doc->vessel(VesselRole::Boat).heel - heelRad) <= 1e-12);
    QCOMPARE(doc->vessel(VesselRole::Boat).draft, 0.7);
    QCOMPARE(fieldValue(e, "vesselTrimDeg"), 1.5); // shown in degrees again

    // Refused by the core (vessel.cpp validate(): draft > 0, |trim| <= 10°, |heel| <= 20°).
    expectRefused(e, doc, "vesselDraft", QStringLiteral("-0.5"),
                  coreErrorText(doc, VesselRole::Boat, [](davit::Vessel& v) { v.draft = -0.5; }),
                  QStringLiteral("draft"));
    expectRefused(e, doc, "vesselTrimDeg", QStringLiteral("12"),
                  coreErrorText(doc, VesselRole::Boat,
                                [](davit::Vessel& v) { v.trim = davit::degToRad(12.0); }),
                  QStringLiteral("trim_deg"));
    expectRefused(e, doc, "vesselHeelDeg", QStringLiteral("25"),
                  coreErrorText(doc, VesselRole::Boat,
                                [](davit::Vessel& v) { v.heel = davit::degToRad(25.0); }),
                  QStringLiteral("heel_deg"));
    QCOMPARE(fieldValue(e, "vesselHeelDeg"), -2.5); // the field shows the vessel's value again

    // Undo all three, redo all three.
    for (int i = 0; i < 3; ++i)
        doc->undoStack()->undo();
    QCOMPARE(davit::vesselToJson(doc->vessel(VesselRole::Boat)), davit::vesselToJson(original));
    QCOMPARE(fieldValue(e, "vesselDraft"), 0.6641268486);
    QCOMPARE(fieldValue(e, "vesselTrimDeg"), 0.0);
    for (int i = 0; i < 3; ++i)
        doc->undoStack()->redo();
    QVERIFY(std::abs(doc->vessel(VesselRole::Boat).trim - trimRad) <= 1e-12);

    // Save and reopen: the written vessel file holds the loading condition.
    QTemporaryDir dir;
    doc->save(dir.filePath(QStringLiteral("loading.davit")));
    const fs::path copy = doc->study().boat;
    const davit::Vessel back = davit::readVessel(copy);
    QVERIFY(std::abs(back.trim - trimRad) <= 1e-12);
    QVERIFY(std::abs(back.heel - heelRad) <= 1e-12);
    QCOMPARE(back.draft, 0.7);
    StudyDocument reopened;
    reopened.open(dir.filePath(QStringLiteral("loading.davit")));
    QVERIFY(std::abs(reopened.vessel(VesselRole::Boat).trim - trimRad) <= 1e-12);
    QVERIFY(w.waitIdle(60000));
}

void TestEditors::particularsAndRollDamping()
{
    MainWindow w;
    w.openStudy(QString::fromStdString(davit::demoStudyPath().string()));
    StudyDocument* doc = w.document();
    w.showVesselEditor(1);
    VesselEditor* e = w.vesselEditor();
    const davit::Vessel original = doc->vessel(VesselRole::Boat);
    // resources/vessels/rhib.json: particulars and percent_critical 10, amplitude 5°.
    QCOMPARE(fieldValue(e, "vesselLpp"), 9.35);
    QCOMPARE(fieldValue(e, "vesselCb"), 0.433);
    QCOMPARE(fieldValue(e, "vesselPercentCritical"), 10.0);
    QCOMPARE(fieldValue(e, "vesselRollAmplitudeDeg"), 5.0);
    auto* model = e->findChild<QComboBox*>(QStringLiteral("vesselRollDampingModel"));
    QVERIFY(model);
    QCOMPARE(model->currentIndex(), 1); // percent of critical
    const int steps0 = doc->undoStack()->count();

    // Hull particulars, each one undo step.
    const std::pair<const char*, double> parts[] = {
        {"vesselLpp", 9.5}, {"vesselBeam", 2.7}, {"vesselHullDraft", 0.65},
        {"vesselCb", 0.45}, {"vesselCm", 0.6},   {"vesselBilgeRadius", 0.1}};
    for (const auto& [name, value] : parts)
        QVERIFY2(e->setFieldText(QLatin1String(name), QString::number(value)),
                 qPrintable(e->errorText()));
    QCOMPARE(doc->undoStack()->count(), steps0 + 6);
    // Refused by the core: cb in (0, 1], cm in (0, 1], bilge radius in [0, beam/2].
    expectRefused(
        e, doc, "vesselCb", QStringLiteral("1.2"),
        coreErrorText(doc, VesselRole::Boat, [](davit::Vessel& v) { v.particulars.cb = 1.2; }),
        QStringLiteral("particulars.cb"));
    expectRefused(
        e, doc, "vesselCm", QStringLiteral("0"),
        coreErrorText(doc, VesselRole::Boat, [](davit::Vessel& v) { v.particulars.cm = 0.0; }),
        QStringLiteral("particulars.cm"));
    expectRefused(e, doc, "vesselBilgeRadius", QStringLiteral("1.4"),
                  coreErrorText(doc, VesselRole::Boat,
                                [](davit::Vessel& v) { v.particulars.bilgeRadius = 1.4; }),
                  QStringLiteral("bilge_radius"));
    expectRefused(e, doc, "vesselLpp", QStringLiteral("-9"), {}, QStringLiteral("lpp"));

    // Roll damping: Ikeda, then the amplitude (degrees in, rad stored), then percent of
    // critical again with a new percentage.
    model->setCurrentIndex(2);
    QVERIFY2(e->errorText().isEmpty(), qPrintable(e->errorText()));
    QCOMPARE(doc->vessel(VesselRole::Boat).rollDamping.model, davit::RollDampingModel::Ikeda);
    QVERIFY(!e->findChild<QLineEdit*>(QStringLiteral("vesselPercentCritical"))->isEnabled());
    // The percentage does not apply to Ikeda: refused, nothing changes.
    expectRefused(e, doc, "vesselPercentCritical", QStringLiteral("7"), {},
                  QStringLiteral("percent of critical"));
    QVERIFY(e->setFieldText(QStringLiteral("vesselRollAmplitudeDeg"), QStringLiteral("7.5")));
    // 7.5° = π/24 = 0.1308996938995747 rad.
    const double ampRad = 0.1308996938995747;
    QVERIFY(std::abs(doc->vessel(VesselRole::Boat).rollDamping.referenceRollAmplitude - ampRad) <=
            1e-12);
    expectRefused(e, doc, "vesselRollAmplitudeDeg", QStringLiteral("50"),
                  coreErrorText(doc, VesselRole::Boat,
                                [](davit::Vessel& v) {
                                    v.rollDamping.referenceRollAmplitude = davit::degToRad(50.0);
                                }),
                  QStringLiteral("reference_roll_amplitude_deg"));
    model->setCurrentIndex(1);
    QVERIFY(e->findChild<QLineEdit*>(QStringLiteral("vesselPercentCritical"))->isEnabled());
    // Back to percent of critical: the file's 10 % survived the detour through Ikeda.
    QCOMPARE(doc->vessel(VesselRole::Boat).rollDamping.percentCritical, 10.0);
    QCOMPARE(fieldValue(e, "vesselPercentCritical"), 10.0);
    QVERIFY(e->setFieldText(QStringLiteral("vesselPercentCritical"), QStringLiteral("12")));
    expectRefused(e, doc, "vesselPercentCritical", QStringLiteral("100"),
                  coreErrorText(doc, VesselRole::Boat,
                                [](davit::Vessel& v) { v.rollDamping.percentCritical = 100.0; }),
                  QStringLiteral("percent_critical"));
    QCOMPARE(doc->undoStack()->count(), steps0 + 10);
    const std::string edited = davit::vesselToJson(doc->vessel(VesselRole::Boat));

    // Undo everything, redo everything.
    for (int i = 0; i < 10; ++i)
        doc->undoStack()->undo();
    QCOMPARE(davit::vesselToJson(doc->vessel(VesselRole::Boat)), davit::vesselToJson(original));
    QCOMPARE(fieldValue(e, "vesselLpp"), 9.35);
    QCOMPARE(model->currentIndex(), 1);
    QCOMPARE(fieldValue(e, "vesselPercentCritical"), 10.0);
    for (int i = 0; i < 10; ++i)
        doc->undoStack()->redo();
    QCOMPARE(davit::vesselToJson(doc->vessel(VesselRole::Boat)), edited);

    // Save and reopen: the written file holds them.
    QTemporaryDir dir;
    doc->save(dir.filePath(QStringLiteral("damping.davit")));
    const davit::Vessel back = davit::readVessel(doc->study().boat);
    for (const auto& [name, value] : parts) {
        const davit::HullParticulars& p = back.particulars;
        const double got = QLatin1String(name) == QLatin1String("vesselLpp")         ? p.lpp
                           : QLatin1String(name) == QLatin1String("vesselBeam")      ? p.beam
                           : QLatin1String(name) == QLatin1String("vesselHullDraft") ? p.draft
                           : QLatin1String(name) == QLatin1String("vesselCb")        ? p.cb
                           : QLatin1String(name) == QLatin1String("vesselCm")        ? p.cm
                                                                              : p.bilgeRadius;
        QCOMPARE(got, value);
    }
    QCOMPARE(back.draft, original.draft); // the loading draft is a different key
    QCOMPARE(back.rollDamping.model, davit::RollDampingModel::PercentCritical);
    QCOMPARE(back.rollDamping.percentCritical, 12.0);
    QVERIFY(std::abs(back.rollDamping.referenceRollAmplitude - ampRad) <= 1e-12);
    StudyDocument reopened;
    reopened.open(dir.filePath(QStringLiteral("damping.davit")));
    QCOMPARE(davit::vesselToJson(reopened.vessel(VesselRole::Boat)),
             davit::vesselToJson(davit::readVessel(doc->study().boat)));
    QVERIFY(w.waitIdle(60000));
}

void TestEditors::radiiInertiaTensorSwitch()
{
    MainWindow w;
    w.openStudy(QString::fromStdString(davit::demoStudyPath().string()));
    StudyDocument* doc = w.document();
    w.showVesselEditor(1);
    VesselEditor* e = w.vesselEditor();
    const davit::Vessel original = doc->vessel(VesselRole::Boat);
    auto* kind = e->findChild<QComboBox*>(QStringLiteral("vesselInertiaKind"));
    QVERIFY(kind);
    QCOMPARE(kind->currentIndex(), 0);
    QVERIFY(!e->findChild<QLineEdit*>(QStringLiteral("vesselIxx"))->isVisibleTo(e));
    // With radii the tensor does not apply: refused.
    expectRefused(e, doc, "vesselIxx", QStringLiteral("7000"), {}, QStringLiteral("tensor"));

    // Radii -> tensor: one undo step; diagonal m·r² (identity; rhib.json m = 7242 kg,
    // r = 0.9357, 2.4, 2.4 m), products zero; tolerance 1e-9 relative.
    const int steps0 = doc->undoStack()->count();
    kind->setCurrentIndex(1);
    QVERIFY2(e->errorText().isEmpty(), qPrintable(e->errorText()));
    QCOMPARE(doc->undoStack()->count(), steps0 + 1);
    const double m = 7242.0;
    const Eigen::Vector3d r(0.9357, 2.4, 2.4);
    davit::Vessel t = doc->vessel(VesselRole::Boat);
    QVERIFY(t.inertiaTensor && !t.radiiOfGyration);
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            const double expected = i == j ? m * r[i] * r[i] : 0.0;
            QVERIFY2(std::abs((*t.inertiaTensor)(i, j) - expected) <= 1e-9 * m * r[i] * r[i],
                     qPrintable(QStringLiteral("I(%1,%2)").arg(i).arg(j)));
        }
    QVERIFY(e->findChild<QLineEdit*>(QStringLiteral("vesselIxx"))->isVisibleTo(e));
    QVERIFY(std::abs(fieldValue(e, "vesselIyy") - m * 2.4 * 2.4) <= 1e-9 * m * 2.4 * 2.4);
    QVERIFY(!e->findChild<QLineEdit*>(QStringLiteral("vesselR44"))->isEnabled());
    QVERIFY(std::abs(fieldValue(e, "vesselR44") - 0.9357) <= 1e-9 * 0.9357); // √(Ixx/m)
    QCoreApplication::processEvents(); // lay out the rows just shown before the picture
    QVERIFY(w.findChild<QWidget*>(QStringLiteral("vesselWindow"))
                ->grab()
                .save(QStringLiteral(DAVIT_BINARY_DIR "/tests/ui/editors/vessel_tensor.png")));

    // Edit elements: a product of inertia sets both symmetric entries.
    QVERIFY2(e->setFieldText(QStringLiteral("vesselIxy"), QStringLiteral("150")),
             qPrintable(e->errorText()));
    QVERIFY(e->setFieldText(QStringLiteral("vesselIzz"), QStringLiteral("42000")));
    t = doc->vessel(VesselRole::Boat);
    QCOMPARE((*t.inertiaTensor)(0, 1), 150.0);
    QCOMPARE((*t.inertiaTensor)(1, 0), 150.0);
    QCOMPARE((*t.inertiaTensor)(2, 2), 42000.0);
    QCOMPARE(doc->undoStack()->count(), steps0 + 3);
    // Not positive definite (Ixy² > Ixx Iyy = 6341 · 41714 ≈ 2.6e8): the core refuses it.
    expectRefused(e, doc, "vesselIxy", QStringLiteral("1e6"),
                  coreErrorText(doc, VesselRole::Boat,
                                [](davit::Vessel& v) {
                                    (*v.inertiaTensor)(0, 1) = (*v.inertiaTensor)(1, 0) = 1e6;
                                }),
                  QStringLiteral("positive definite"));
    // The radii do not apply to a tensor: refused.
    expectRefused(e, doc, "vesselR44", QStringLiteral("1.0"), {}, QStringLiteral("tensor"));

    // Undo / redo.
    doc->undoStack()->undo();
    doc->undoStack()->undo();
    QCOMPARE((*doc->vessel(VesselRole::Boat).inertiaTensor)(0, 1), 0.0);
    doc->undoStack()->undo();
    QCOMPARE(davit::vesselToJson(doc->vessel(VesselRole::Boat)), davit::vesselToJson(original));
    QCOMPARE(kind->currentIndex(), 0);
    QVERIFY(e->findChild<QLineEdit*>(QStringLiteral("vesselR44"))->isEnabled());
    for (int i = 0; i < 3; ++i)
        doc->undoStack()->redo();
    QCOMPARE(kind->currentIndex(), 1);

    // Save: exactly one of the two keys, the tensor; reopen.
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("tensor.davit"));
    doc->save(path);
    const fs::path copy = doc->study().boat;
    QStringList keys = jsonKeys(copy);
    QVERIFY(keys.contains(QStringLiteral("inertia_tensor")));
    QVERIFY(!keys.contains(QStringLiteral("radii_of_gyration")));
    davit::Vessel back = davit::readVessel(copy);
    QVERIFY(back.inertiaTensor && !back.radiiOfGyration);
    QCOMPARE((*back.inertiaTensor)(1, 0), 150.0);
    QCOMPARE((*back.inertiaTensor)(2, 2), 42000.0);
    QVERIFY(std::abs((*back.inertiaTensor)(0, 0) - m * r[0] * r[0]) <= 1e-9 * m * r[0] * r[0]);
    StudyDocument reopened;
    reopened.open(path);
    QVERIFY(reopened.vessel(VesselRole::Boat).inertiaTensor.has_value());

    // Tensor -> radii: r = √(I_ii/m) (identity), the products dropped; one undo step; saved
    // with the radii key only.
    const int steps1 = doc->undoStack()->count();
    kind->setCurrentIndex(0);
    QCOMPARE(doc->undoStack()->count(), steps1 + 1);
    const davit::Vessel rv = doc->vessel(VesselRole::Boat);
    QVERIFY(rv.radiiOfGyration && !rv.inertiaTensor);
    const Eigen::Vector3d rBack(r[0], r[1], std::sqrt(42000.0 / m));
    for (int i = 0; i < 3; ++i)
        QVERIFY(std::abs((*rv.radiiOfGyration)[i] - rBack[i]) <= 1e-9 * rBack[i]);
    QVERIFY(!e->findChild<QLineEdit*>(QStringLiteral("vesselIxx"))->isVisibleTo(e));
    doc->save();
    keys = jsonKeys(copy);
    QVERIFY(keys.contains(QStringLiteral("radii_of_gyration")));
    QVERIFY(!keys.contains(QStringLiteral("inertia_tensor")));
    back = davit::readVessel(copy);
    QVERIFY(back.radiiOfGyration && !back.inertiaTensor);
    QVERIFY(std::abs(back.radiiOfGyration->z() - rBack[2]) <= 1e-9 * rBack[2]);
    QVERIFY(w.waitIdle(60000));
}

void TestEditors::generatedBoxRoundTrips()
{
    MainWindow w;
    w.openStudy(QString::fromStdString(davit::demoStudyPath().string()));
    StudyDocument* doc = w.document();
    const std::string studyBefore = davit::studyToJson(doc->study());
    const QMap<QString, double> params{{QStringLiteral("length"), 10.0},
                                       {QStringLiteral("beam"), 4.0},
                                       {QStringLiteral("draft"), 2.0},
                                       {QStringLiteral("freeboard"), 1.0},
                                       {QStringLiteral("panels"), 240.0}};
    const int expectedPanels = davit::makeBox(10.0, 4.0, 2.0, 1.0, 240).nPanels();
    QVERIFY(expectedPanels > 0);

    // Through File > Import Hull as a user: generator "box", an offset, OK.
    bool driven = false;
    QString failure;
    QTimer::singleShot(0, this, [&] {
        auto* dlg = qobject_cast<ImportHullDialog*>(QApplication::activeModalWidget());
        if (!dlg) {
            failure = QStringLiteral("no modal import dialog");
            return;
        }
        QSignalSpy done(dlg, &ImportHullDialog::loadFinished);
        dlg->generate(QStringLiteral("box"), params);
        if (!done.wait(20000) || !done.last().first().toBool()) {
            failure = QStringLiteral("generation failed: ") + dlg->errorText();
            dlg->reject();
            return;
        }
        dlg->setTransform(1.0, Eigen::Vector3d(0.0, -30.0, 0.0), Eigen::Vector3d(0, 0, 0));
        dlg->grab().save(QStringLiteral(DAVIT_BINARY_DIR "/tests/ui/editors/import_box.png"));
        driven = true;
        dlg->accept();
    });
    w.importHull();
    QVERIFY2(driven, qPrintable(failure));
    QCOMPARE(doc->importedHulls().size(), std::size_t(1));
    const ImportedHull h = doc->importedHulls().front();
    QCOMPARE(h.mesh.nPanels(), expectedPanels);
    QVERIFY(h.sourceFile.isEmpty()); // not written until saved
    QVERIFY(h.generator.startsWith(QStringLiteral("box: length 10 m")));
    const auto [lo, hi] = h.mesh.bounds();
    QVERIFY((lo - Eigen::Vector3d(-5, -32, -2)).norm() < 1e-12); // box centred, moved 30 m
    QVERIFY((hi - Eigen::Vector3d(5, -28, 1)).norm() < 1e-12);

    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("withbox.davit"));
    doc->save(path);
    const QString gdf = dir.filePath(QStringLiteral("withbox-box.gdf"));
    QVERIFY(QFile::exists(gdf));
    QVERIFY(QFile::exists(dir.filePath(QStringLiteral("withbox.davit"))));

    // Reopen: the same hull, transform and description; the core (CLI) reads the study as
    // before (the extra key is ignored by it).
    StudyDocument again;
    again.open(path);
    QCOMPARE(again.importedHulls().size(), std::size_t(1));
    const ImportedHull b = again.importedHulls().front();
    QCOMPARE(b.mesh.nPanels(), expectedPanels);
    QCOMPARE(b.name, QStringLiteral("box"));
    QCOMPARE(b.generator, h.generator);
    QCOMPARE(QFileInfo(b.sourceFile).canonicalFilePath(), QFileInfo(gdf).canonicalFilePath());
    const auto [lo2, hi2] = b.mesh.bounds();
    QVERIFY((lo2 - lo).norm() < 1e-12); // .gdf written with 17 significant digits
    QVERIFY((hi2 - hi).norm() < 1e-12);
    QCOMPARE(b.offset, Eigen::Vector3d(0.0, -30.0, 0.0));
    QCOMPARE(davit::studyToJson(davit::readStudy(path.toStdString())), studyBefore);

    // Saving again does not duplicate the hull file.
    again.save();
    StudyDocument third;
    third.open(path);
    QCOMPARE(third.importedHulls().size(), std::size_t(1));
    QCOMPARE(QDir(dir.path()).entryList({QStringLiteral("*.gdf")}).size(), 1);
    QVERIFY(w.waitIdle(60000));
}

void TestEditors::generatorGradingOption()
{
    // The dialog's grading option is the core's GapGrading (issue 16): the frigate's form
    // defaults to the demo mesh's grading (the same panels as makeFrigate()), "grade" 0 gives
    // the uniform mesh, and the box takes a band through its form.
    QVERIFY(hullGeneratorParameters(QStringLiteral("frigate")).contains(QStringLiteral("grade")));
    QCOMPARE(generateHull(QStringLiteral("frigate"), {}).nPanels(), davit::makeFrigate().nPanels());
    davit::DemoHullParameters uniform;
    uniform.grading = davit::GapGrading{};
    QCOMPARE(generateHull(QStringLiteral("frigate"), {{QStringLiteral("grade"), 0.0}}).nPanels(),
             davit::makeFrigate(1400, uniform).nPanels());
    QVERIFY(hullGeneratorDescription(QStringLiteral("frigate"), {})
                .contains(QStringLiteral("grade 0.6 m")));
    // (the default box's 600 wet panels are about 0.43 m: a 0.2 m band refines it)
    davit::GapGrading g;
    g.panelSize = 0.2;
    g.halfLength = 2.0;
    const QMap<QString, double> box{{QStringLiteral("grade"), 0.2},
                                    {QStringLiteral("grade_half_length"), 2.0}};
    QCOMPARE(generateHull(QStringLiteral("box"), box).nPanels(),
             davit::makeBox(10.0, 5.0, 2.0, 2.0, 600, g).nPanels());
    QVERIFY(davit::makeBox(10.0, 5.0, 2.0, 2.0, 600, g).nPanels() >
            davit::makeBox(10.0, 5.0, 2.0, 2.0, 600).nPanels());
    // Out of range in the form: the core's error, no hull.
    QVERIFY_THROWS_EXCEPTION(
        davit::InputError,
        generateHull(QStringLiteral("box"),
                     {{QStringLiteral("grade"), 0.5}, {QStringLiteral("grade_growth"), 3.0}}));
}

void TestEditors::fileHullRoundTripsWithTransform()
{
    QTemporaryDir dir;
    const QString cube = dir.filePath(QStringLiteral("cube.gdf"));
    {
        QFile f(cube);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(cubeGdf());
    }
    ImportHullDialog dlg;
    QSignalSpy done(&dlg, &ImportHullDialog::loadFinished);
    dlg.load(cube);
    QVERIFY(done.wait(10000));
    QVERIFY(done.first().first().toBool());
    QVERIFY(!dlg.isGenerated());
    dlg.setTransform(2.0, Eigen::Vector3d(10, 0, -1), Eigen::Vector3d(0, 0, 90));
    StudyDocument doc;
    doc.reset(davit::readStudy(davit::demoStudyPath()), {});
    doc.addImportedHull(dlg.importedHull());
    const QString path = dir.filePath(QStringLiteral("cube-study.davit"));
    doc.save(path);
    StudyDocument again;
    again.open(path);
    QCOMPARE(again.importedHulls().size(), std::size_t(1));
    const ImportedHull h = again.importedHulls().front();
    // The study refers to the original file (no copy) with the transform:
    // x' = R(yaw 90°) (2 x) + (10, 0, -1) of the unit cube -> corners exactly as below.
    QCOMPARE(QFileInfo(h.sourceFile).canonicalFilePath(), QFileInfo(cube).canonicalFilePath());
    QCOMPARE(h.scale, 2.0);
    const auto [lo, hi] = h.mesh.bounds();
    QVERIFY((lo - Eigen::Vector3d(8, 0, -2)).norm() < 1e-12);
    QVERIFY((hi - Eigen::Vector3d(10, 2, 0)).norm() < 1e-12);
    QCOMPARE(QDir(dir.path()).entryList({QStringLiteral("*.gdf")}).size(), 1);

    // A missing hull file: the study still opens; the entry is kept (not dropped on save).
    QVERIFY(QFile::remove(cube));
    StudyDocument missing;
    missing.open(path);
    QCOMPARE(missing.importedHulls().size(), std::size_t(1));
    QCOMPARE(missing.importedHulls().front().mesh.nPanels(), 0);
    missing.save();
    StudyDocument kept;
    kept.open(path);
    QCOMPARE(kept.importedHulls().size(), std::size_t(1));
}

void TestEditors::tuneRollByGyradius()
{
    // The editor's Tune must be the core path of `davit-cli vessel tune --by gyradius`
    // (app/cli/cmd_vessel.cpp): checked as an identity against the same core calls made here.
    // The RHIB's r44 = 0.9357 m in rhib.json was tuned that way to its 2.4 s target; the
    // result depends slightly on the starting r44 because the panel-method frequencies
    // bracket the natural periods computed from it (naturalPeriodOmegas) and A44 is
    // interpolated between them: `davit-cli vessel tune` from r44 = 1.2 m gives 0.935751 m,
    // from 0.9357 m gives 0.935665 m (measured, 8.6e-5 apart), hence 2e-4 below.
    MainWindow w;
    w.openStudy(QString::fromStdString(davit::demoStudyPath().string()));
    StudyDocument* doc = w.document();
    w.showVesselEditor(1);
    VesselEditor* e = w.vesselEditor();
    QVERIFY(e->setFieldText(QStringLiteral("vesselR44"), QStringLiteral("1.2"))); // detune
    const davit::Vessel detuned = doc->vessel(VesselRole::Boat);
    auto* by = e->findChild<QComboBox*>(QStringLiteral("vesselTuneBy"));
    by->setCurrentIndex(1);
    QCOMPARE(e->findChild<QLineEdit*>(QStringLiteral("vesselTargetRoll"))->text(),
             QStringLiteral("2.4"));
    QSignalSpy finished(e, &VesselEditor::tuneFinished);
    e->tune();
    QVERIFY(e->isTuning());
    QVERIFY(finished.wait(150000));
    QVERIFY2(finished.first().first().toBool(), qPrintable(e->errorText()));
    const double r44 = doc->vessel(VesselRole::Boat).radiiOfGyration->x();
    QVERIFY(e->tuneResultText().contains(QStringLiteral("2.4000 s")));

    // The same computation through the core directly.
    davit::Vessel v = detuned;
    const davit::PreparedVessel prepared = davit::prepareVessel(v, 1025.0, 9.80665);
    davit::HydroOptions o;
    o.omegas = davit::naturalPeriodOmegas(v, prepared, 9.80665);
    o.headings = {0.0};
    davit::Feedback quiet;
    const davit::HydroDatabase db = davit::solveHydro(
        {davit::HydroBody{v.name, prepared.bem, Eigen::Vector3d::Zero(), 0.0}}, o, quiet);
    const davit::RollTuningResult r = davit::tuneRollPeriod(
        v, prepared.buoyancy, db, 0, 2.4, davit::RollTuning::RollRadiusOfGyration);
    QVERIFY2(std::abs(r44 - r.value) <= 1e-12 * r.value,
             qPrintable(QStringLiteral("%1 vs %2").arg(r44, 0, 'g', 17).arg(r.value, 0, 'g', 17)));
    QVERIFY(std::abs(r.period - 2.4) <= 1e-6); // the tuner's own tolerance
    QVERIFY2(std::abs(r44 - 0.9357) <= 2e-4, qPrintable(QString::number(r44, 'g', 10)));

    // One undo step restores the detuned value.
    doc->undoStack()->undo();
    QCOMPARE(doc->vessel(VesselRole::Boat).radiiOfGyration->x(), 1.2);
    QVERIFY(w.waitIdle(60000));
}

void TestEditors::tuneCancels()
{
    MainWindow w;
    w.openStudy(QString::fromStdString(davit::demoStudyPath().string()));
    StudyDocument* doc = w.document();
    w.showVesselEditor(1);
    VesselEditor* e = w.vesselEditor();
    const std::string before = davit::vesselToJson(doc->vessel(VesselRole::Boat));
    const int steps = doc->undoStack()->count();
    QSignalSpy finished(e, &VesselEditor::tuneFinished);
    e->tune();
    QVERIFY(e->isTuning());
    e->cancelTune();
    QVERIFY(finished.wait(60000));
    QCOMPARE(finished.first().first().toBool(), false);
    QVERIFY(!e->isTuning());
    QVERIFY(e->tuneResultText().contains(QStringLiteral("cancelled")));
    QCOMPARE(davit::vesselToJson(doc->vessel(VesselRole::Boat)), before);
    QCOMPARE(doc->undoStack()->count(), steps);
    QVERIFY(w.waitIdle(60000));
}

void TestEditors::reachableFromTreeAndMenu()
{
    MainWindow w;
    w.openStudy(QString::fromStdString(davit::demoStudyPath().string()));
    auto* tree = w.findChild<QTreeWidget*>(QStringLiteral("studyTree"));
    QVERIFY(tree);
    const QList<QTreeWidgetItem*> ships =
        tree->findItems(QStringLiteral("Ship:"), Qt::MatchStartsWith | Qt::MatchRecursive);
    QCOMPARE(ships.size(), 1);
    emit tree->itemDoubleClicked(ships.first(), 0);
    QCOMPARE(w.vesselEditor()->role(), VesselRole::Ship);
    QVERIFY(w.findChild<QWidget*>(QStringLiteral("vesselWindow"))->isVisible());
    QCOMPARE(w.vesselEditor()->findChild<QLineEdit*>(QStringLiteral("vesselMass"))->text(),
             QStringLiteral("3713000")); // the demo frigate (resources/vessels/frigate.json)

    // Edit > Boat properties…
    QAction* boat = nullptr;
    for (QAction* a : w.findChildren<QAction*>())
        if (a->text() == QStringLiteral("&Boat properties…"))
            boat = a;
    QVERIFY(boat);
    boat->trigger();
    QCOMPARE(w.vesselEditor()->role(), VesselRole::Boat);
    QCOMPARE(w.vesselEditor()->findChild<QLineEdit*>(QStringLiteral("vesselMass"))->text(),
             QStringLiteral("7242"));

    // An edited vessel is marked in the tree.
    QVERIFY(w.vesselEditor()->setFieldText(QStringLiteral("vesselMass"), QStringLiteral("7300")));
    QCOMPARE(tree->findItems(QStringLiteral("Boat: rhib.json (edited)"), Qt::MatchRecursive).size(),
             1);
    QVERIFY(w.waitIdle(60000));
}

QTEST_MAIN(TestEditors)
#include "test_editors.moc"
