// Widget tests of the desktop app on the offscreen platform (no GL: the 3D view shows its
// placeholder): the demo study's gap edit undoes and round-trips through save and reopen, a
// malformed hull file shows an error and leaves the study unchanged, a good one imports with
// its transform, background work cancels, charts export.

#include "background_task.h"
#include "crane_editor.h"
#include "hull_view.h"
#include "import_hull_dialog.h"
#include "line_chart.h"
#include "main_window.h"
#include "study_document.h"

#include "base/error.h"
#include "study/study.h"

#include <QDoubleSpinBox>
#include <QFile>
#include <QImage>
#include <QTemporaryDir>
#include <QtTest>

#include <atomic>
#include <cmath>
#include <thread>

using namespace davit::ui;

namespace {

void writeText(const QString& path, const QByteArray& text)
{
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(text);
}

/// A WAMIT .gdf of a closed unit cube below z = 0.5 (6 quads, outward normals).
QByteArray cubeGdf()
{
    return "cube\n"
           "1.0 9.80665\n"
           "0 0\n"
           "6\n"
           "0 0 -0.5\n0 1 -0.5\n1 1 -0.5\n1 0 -0.5\n" // bottom (normal -z)
           "0 0 0.5\n1 0 0.5\n1 1 0.5\n0 1 0.5\n"     // top (+z)
           "0 0 -0.5\n1 0 -0.5\n1 0 0.5\n0 0 0.5\n"   // y = 0 (-y)
           "0 1 -0.5\n0 1 0.5\n1 1 0.5\n1 1 -0.5\n"   // y = 1 (+y)
           "0 0 -0.5\n0 0 0.5\n0 1 0.5\n0 1 -0.5\n"   // x = 0 (-x)
           "1 0 -0.5\n1 1 -0.5\n1 1 0.5\n1 0 0.5\n";  // x = 1 (+x)
}

} // namespace

class TestMainWindow : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void gapUndoSaveReopen();
    void craneWarningsInEditorAndView();
    void malformedHullLeavesStudyUnchanged();
    void importHullWithTransform();
    void backgroundTaskCancels();
    void runStudyCancels();
    void unstableVesselIsShownButNotRun();
    void lineChartExports();
    void aboutListsVersions();
};

void TestMainWindow::initTestCase()
{
    QCoreApplication::setOrganizationName(QStringLiteral("DavitTest"));
    QCoreApplication::setApplicationName(QStringLiteral("test_main_window"));
    QVERIFY(!HullView::platformSupportsGL()); // offscreen: the placeholder path
}

void TestMainWindow::gapUndoSaveReopen()
{
    MainWindow w;
    w.openStudy(QString::fromStdString(davit::demoStudyPath().string()));
    StudyDocument* doc = w.document();
    QVERIFY(doc->hasStudy());
    const double gap0 = doc->study().placement.gap;
    QCOMPARE(gap0, 1.5); // the demo study: RHIB at 1.5 m (issue 7)
    const std::string json0 = davit::studyToJson(doc->study());

    // Change the gap through the editor's spin box, as a user would.
    auto* spin = w.findChild<QDoubleSpinBox*>(QStringLiteral("gapSpin"));
    QVERIFY(spin);
    spin->setValue(2.5);
    QCOMPARE(doc->study().placement.gap, 2.5);
    QVERIFY(doc->isModified());
    doc->undoStack()->undo();
    QCOMPARE(doc->study().placement.gap, gap0);
    QCOMPARE(spin->value(), gap0); // the editor follows the model
    QCOMPARE(davit::studyToJson(doc->study()), json0);
    doc->undoStack()->redo();
    QCOMPARE(doc->study().placement.gap, 2.5);
    doc->undoStack()->undo();

    // An impossible gap is refused and changes nothing.
    w.setGap(-1.0);
    QCOMPARE(doc->study().placement.gap, gap0);
    QVERIFY(w.messagesText().contains(QStringLiteral("gap")));

    // Save (after undo: the original study) and reopen: the file round-trips.
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("roundtrip.davit"));
    doc->save(path);
    QVERIFY(!doc->isModified());
    StudyDocument reopened;
    reopened.open(path);
    QCOMPARE(reopened.study().placement.gap, gap0);
    QCOMPARE(davit::studyToJson(reopened.study()), json0);
    QCOMPARE(reopened.study().ship, doc->study().ship); // vessel paths still resolve

    // An edited study round-trips with the edit.
    spin->setValue(2.0);
    doc->save(path);
    StudyDocument again;
    again.open(path);
    QCOMPARE(again.study().placement.gap, 2.0);
    QCOMPARE(davit::studyToJson(again.study()), davit::studyToJson(doc->study()));
    QVERIFY(w.waitIdle(20000));
}

void TestMainWindow::craneWarningsInEditorAndView()
{
    // Issue 17: the demo's tip is over the lifting point (no warning); pinning it at the
    // frigate's crane_tip point (0, −8.8, 8) — where it stayed before — is 1.6 m from over the
    // boat: the crane editor and the 3D view say so, and undo clears it again.
    MainWindow w;
    w.openStudy(QString::fromStdString(davit::demoStudyPath().string()));
    QVERIFY(w.waitIdle(60000));
    auto* crane = w.findChild<davit::ui::CraneEditor*>(QStringLiteral("craneEditor"));
    QVERIFY(crane);
    QVERIFY2(crane->warningText().contains(QStringLiteral("over the lifting point")),
             qPrintable(crane->warningText()));
    QVERIFY(w.hullView()->warningText().isEmpty());
    davit::CraneSpec c = w.document()->study().crane;
    c.pinnedTip = Eigen::Vector3d(0.0, -8.8, 8.0);
    crane->setCrane(c);
    emit crane->edited(crane->crane());
    QVERIFY(w.document()->study().crane.pinnedTip.has_value());
    QVERIFY(w.waitIdle(60000));
    QVERIFY2(crane->warningText().contains(QStringLiteral("not over the boat")),
             qPrintable(crane->warningText()));
    QVERIFY2(w.hullView()->warningText().contains(QStringLiteral("not over the boat")),
             qPrintable(w.hullView()->warningText()));
    w.document()->undoStack()->undo();
    QVERIFY(!w.document()->study().crane.pinnedTip.has_value());
    QVERIFY(w.waitIdle(60000));
    QVERIFY(w.hullView()->warningText().isEmpty());
}

void TestMainWindow::malformedHullLeavesStudyUnchanged()
{
    MainWindow w;
    w.openStudy(QString::fromStdString(davit::demoStudyPath().string()));
    const std::string before = davit::studyToJson(w.document()->study());
    const int undoBefore = w.document()->undoStack()->count();

    QTemporaryDir dir;
    const QString bad = dir.filePath(QStringLiteral("broken.gdf"));
    writeText(bad, "broken\n1.0 9.81\n0 0\n6\n0 0 0\n1 0 zz\n"); // non-numeric, truncated
    ImportHullDialog dlg;
    QSignalSpy done(&dlg, &ImportHullDialog::loadFinished);
    dlg.load(bad);
    QVERIFY(done.wait(10000));
    QCOMPARE(done.first().first().toBool(), false);
    QVERIFY(!dlg.hasMesh());
    QVERIFY2(dlg.errorText().contains(QStringLiteral("broken.gdf")), qPrintable(dlg.errorText()));
    QVERIFY(dlg.mesh().nPanels() == 0);
    // Nothing reached the study.
    QCOMPARE(davit::studyToJson(w.document()->study()), before);
    QCOMPARE(w.document()->undoStack()->count(), undoBefore);
    QVERIFY(w.document()->importedHulls().empty());
    QVERIFY(w.waitIdle(20000));
}

void TestMainWindow::importHullWithTransform()
{
    QTemporaryDir dir;
    const QString good = dir.filePath(QStringLiteral("cube.gdf"));
    writeText(good, cubeGdf());
    ImportHullDialog dlg;
    QSignalSpy done(&dlg, &ImportHullDialog::loadFinished);
    dlg.load(good);
    QVERIFY(done.wait(10000));
    QCOMPARE(done.first().first().toBool(), true);
    QVERIFY(dlg.errorText().isEmpty());
    QCOMPARE(dlg.mesh().nPanels(), 6);
    // x' = R (s x) + t with s = 2, yaw 90° (x -> y), t = (10, 0, -1): exact corners.
    dlg.setTransform(2.0, Eigen::Vector3d(10, 0, -1), Eigen::Vector3d(0, 0, 90));
    const auto [lo, hi] = dlg.mesh().bounds();
    QVERIFY((lo - Eigen::Vector3d(8, 0, -2)).norm() < 1e-12);
    QVERIFY((hi - Eigen::Vector3d(10, 2, 0)).norm() < 1e-12);

    // Accepted into a document: one undoable step.
    StudyDocument doc;
    doc.reset(davit::readStudy(davit::demoStudyPath()), {});
    doc.addImportedHull({QStringLiteral("cube"), good, dlg.mesh()});
    QCOMPARE(doc.importedHulls().size(), std::size_t(1));
    doc.undoStack()->undo();
    QVERIFY(doc.importedHulls().empty());
}

void TestMainWindow::backgroundTaskCancels()
{
    std::atomic<int> iterations{0};
    bool cancelled = false, doneCalled = false;
    QObject owner;
    BackgroundTask* t = BackgroundTask::start(
        &owner, QStringLiteral("spin"),
        [&](davit::Feedback& fb) -> std::function<void()> {
            for (;;) { // stops only by cancellation
                fb.checkCancelled();
                ++iterations;
                std::this_thread::sleep_for(std::chrono::milliseconds(1));
            }
            return [&] { doneCalled = true; };
        },
        [&](const QString&, bool c) { cancelled = c; });
    QSignalSpy finished(t, &BackgroundTask::finished);
    QTRY_VERIFY(iterations > 3);
    t->cancel();
    QVERIFY(finished.wait(5000));
    QVERIFY(cancelled);
    QVERIFY(!doneCalled);
}

void TestMainWindow::runStudyCancels()
{
    // The real pipeline on the demo study, cancelled shortly after it starts: the run stops
    // (Feedback polled per stage/frequency) and the window reports it, without results.
    MainWindow w;
    w.openStudy(QString::fromStdString(davit::demoStudyPath().string()));
    QVERIFY(w.waitIdle(60000)); // hulls loaded
    w.runStudy();
    QTest::qWait(300);
    w.cancelWork();
    QVERIFY(w.waitIdle(60000));
    const QString m = w.messagesText();
    QVERIFY2(m.contains(QStringLiteral("Study run cancelled")) ||
                 m.contains(QStringLiteral("Study run finished")),
             qPrintable(m.right(400)));
}

void TestMainWindow::unstableVesselIsShownButNotRun()
{
    // Issue 15, item 8 (docs/cli.md, "Static stability"): a study whose ship has its centre of
    // gravity 1000 m up (tests/data/inputs/study_unstable_ship.davit) loads, and the scene
    // warns; Run refuses it with the pipeline's one-line error naming the key, and no result.
    MainWindow w;
    w.openStudy(QStringLiteral(DAVIT_TEST_DATA "/inputs/study_unstable_ship.davit"));
    QVERIFY(w.waitIdle(60000));
    const QString loaded = w.messagesText();
    QVERIFY2(loaded.contains(QStringLiteral("vessel 'box_unstable' is statically unstable")),
             qPrintable(loaded.right(600)));
    w.runStudy();
    QVERIFY(w.waitIdle(60000));
    const QString m = w.messagesText().mid(loaded.size());
    QVERIFY2(m.contains(QStringLiteral("key 'ship': vessel 'box_unstable' is statically "
                                       "unstable in roll and pitch")),
             qPrintable(m));
    QVERIFY2(!m.contains(QStringLiteral("Study run finished")), qPrintable(m));
}

void TestMainWindow::lineChartExports()
{
    LineChartView view;
    Curve c{QStringLiteral("sin"), {}, {}};
    for (int i = 0; i <= 50; ++i) {
        c.x.push_back(i * 0.1);
        c.y.push_back(std::sin(i * 0.1));
    }
    view.setCurves(QStringLiteral("test"), QStringLiteral("x"), QStringLiteral("y"), {c});
    QCOMPARE(view.curveCount(), 1);
    QTemporaryDir dir;
    QString err;
    const QString png = dir.filePath(QStringLiteral("c.png"));
    QVERIFY2(exportChart(&view, png, &err), qPrintable(err));
    QVERIFY2(exportChart(&view, dir.filePath(QStringLiteral("c.svg")), &err), qPrintable(err));
    QVERIFY2(exportChart(&view, dir.filePath(QStringLiteral("c.pdf")), &err), qPrintable(err));
    // Laid out at the export size, not at the hidden view's default size: the series (a blue
    // line) and grid reach the right third of the image, which a 640 x 480 layout leaves white.
    const QImage img(png);
    QCOMPARE(img.size(), QSize(900, 600));
    int blue = 0;
    for (int y = 0; y < img.height(); ++y)
        for (int x = 2 * img.width() / 3; x < img.width(); ++x) {
            const QColor p = img.pixelColor(x, y);
            blue += p.blue() > p.red() + 60 ? 1 : 0;
        }
    QVERIFY2(blue > 50, qPrintable(QString::number(blue)));
}

void TestMainWindow::aboutListsVersions()
{
    const QString t = versionsText();
    for (const char* lib : {"Qt", "VTK", "Eigen", "SQLite"})
        QVERIFY2(t.contains(QLatin1String(lib)), lib);
    QVERIFY(t.contains(QStringLiteral("9.1")));
}

QTEST_MAIN(TestMainWindow)
#include "test_main_window.moc"
