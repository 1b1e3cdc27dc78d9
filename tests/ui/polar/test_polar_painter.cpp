// The polar heat map painter: cells land where conventions.md puts them, exports are valid
// files, CSV has every cell, cellCentre inverts cellAt, the selected cell is outlined. Runs on the
// offscreen platform (QGuiApplication, no widgets).

#include "polar_painter.h"
#include "polar_policy.h"

#include <QElapsedTimer>
#include <QFile>
#include <QImage>
#include <QPainter>
#include <QSvgRenderer>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>

using davit::PolarGrid;
using davit::ui::PolarPainter;
using davit::ui::PolarPaintOptions;

namespace {

constexpr double kKn = 0.514444; // m/s per knot (conventions.md)
constexpr double kPi = 3.14159265358979323846;

/// Speeds 0..12 kn by 2 (7), headings 0..345° by 15 (24), all zero.
PolarGrid makeGrid()
{
    PolarGrid g;
    g.parameter = "crane_tip_vertical_acceleration";
    g.label = "Crane tip vertical acceleration";
    g.unit = "m/s²";
    g.statistic = "RMS";
    g.configuration = "interaction";
    g.seaState = "upper SS3, Hs 1.25 m, Tp 7.5 s";
    for (int s = 0; s <= 12; s += 2)
        g.speeds.push_back(s * kKn);
    for (int h = 0; h < 360; h += 15)
        g.headings.push_back(h * kPi / 180.0);
    g.values = Eigen::MatrixXd::Zero(7, 24);
    return g;
}

PolarPaintOptions bare()
{
    PolarPaintOptions o;
    o.title = false;
    o.colourBar = false;
    o.headingLabels = false;
    return o;
}

/// Point at screen angle theta (degrees clockwise from the top) and radius r from c. This is
/// the definition of the screen angle, written independently of the painter.
QPoint at(QPointF c, double r, double thetaDeg)
{
    const double t = thetaDeg * kPi / 180.0;
    return QPoint(static_cast<int>(std::lround(c.x() + r * std::sin(t))),
                  static_cast<int>(std::lround(c.y() - r * std::cos(t))));
}

bool near(QColor a, QColor b, int tol)
{
    return std::abs(a.red() - b.red()) <= tol && std::abs(a.green() - b.green()) <= tol &&
           std::abs(a.blue() - b.blue()) <= tol;
}

} // namespace

class TestPolarPainter : public QObject {
    Q_OBJECT
private slots:
    void hotCell_data();
    void hotCell();
    void limitContour();
    void cellCentreRoundTrip();
    void selectedOutline();
    void exports();
    void exportErrors();
    void csv();
    void flagMarksSurviveExports();
    void comparedPlotsShareARange();
    void differencesAreDivergingAboutZero();
    void policyKeepsTheLimitOnTheBar();
    void timing();
};

void TestPolarPainter::hotCell_data()
{
    QTest::addColumn<int>("muDeg");
    QTest::addColumn<double>("thetaDeg"); // where conventions.md puts waves from that bearing
    QTest::newRow("head seas at the top") << 180 << 0.0;
    QTest::newRow("from starboard on the right") << 90 << 90.0;
    QTest::newRow("following at the bottom") << 0 << 180.0;
    QTest::newRow("from port on the left") << 270 << 270.0;
    QTest::newRow("bow quartering from starboard, top right") << 135 << 45.0;
}

void TestPolarPainter::hotCell()
{
    QFETCH(int, muDeg);
    QFETCH(double, thetaDeg);
    PolarGrid g = makeGrid();
    const int hotSpeed = 5; // 10 kn, cell 9..11 kn
    const int hotHeading = muDeg / 15;
    g.values(hotSpeed, hotHeading) = 1.0;

    const QRectF rect(0, 0, 600, 600);
    QImage img(600, 600, QImage::Format_ARGB32);
    img.fill(Qt::white);
    {
        QPainter p(&img);
        PolarPainter::paint(p, rect, g, bare());
    }
    const auto L = PolarPainter::layout(rect, g, bare());
    QVERIFY(L.radius > 200);
    QCOMPARE(L.outerSpeedKn, 13.0);         // last cell spans 11..13 kn
    const double r = 9.6 / 13.0 * L.radius; // inside the 9..11 kn ring, off the 10 kn grid ring
    const QColor hot = davit::ui::PolarPainter::colour(1.0, davit::ui::ColourMap::Sequential);
    const QColor cold = davit::ui::PolarPainter::colour(0.0, davit::ui::ColourMap::Sequential);
    // 4° off the cell centre (the cell is 15° wide) keeps off the 30° spokes drawn over cells.
    const QPoint pHot = at(L.centre, r, thetaDeg + 4.0);
    QVERIFY2(near(img.pixelColor(pHot), hot, 6),
             qPrintable(QStringLiteral("pixel at theta %1 is %2, expected hot %3")
                            .arg(thetaDeg)
                            .arg(img.pixelColor(pHot).name(), hot.name())));
    // The other compass points stay cold.
    for (double other : {0.0, 90.0, 180.0, 270.0}) {
        if (std::abs(other - thetaDeg) < 1)
            continue;
        const QPoint q = at(L.centre, r, other + 4.0);
        QVERIFY2(near(img.pixelColor(q), cold, 6),
                 qPrintable(QStringLiteral("pixel at theta %1 is %2, expected cold")
                                .arg(other)
                                .arg(img.pixelColor(q).name())));
    }
    // Hit test maps the same point back to the hot cell.
    const auto cell = PolarPainter::cellAt(pHot, rect, g, bare());
    QCOMPARE(cell.speed, hotSpeed);
    QCOMPARE(cell.heading, hotHeading);
    QCOMPARE(PolarPainter::screenAngleDeg(muDeg * kPi / 180.0), thetaDeg);
}

void TestPolarPainter::cellCentreRoundTrip()
{
    // cellCentre is the inverse of cellAt for every cell (the GUI's tests hover and click
    // there), with and without the title, colour bar and labels; the centre of the 180° cell
    // is straight above the disk centre (head seas at the top, conventions.md).
    const PolarGrid g = makeGrid();
    const QRectF rect(0, 0, 640, 520);
    for (const PolarPaintOptions& o : {PolarPaintOptions{}, bare()}) {
        for (int s = 0; s < 7; ++s)
            for (int h = 0; h < 24; ++h) {
                const QPointF p = PolarPainter::cellCentre({s, h}, rect, g, o);
                const auto c = PolarPainter::cellAt(p, rect, g, o);
                QCOMPARE(c.speed, s);
                QCOMPARE(c.heading, h);
            }
        const auto L = PolarPainter::layout(rect, g, o);
        const QPointF head = PolarPainter::cellCentre({3, 12}, rect, g, o); // 6 kn, μ 180°
        QVERIFY(std::abs(head.x() - L.centre.x()) < 1e-9);
        QVERIFY(std::abs((L.centre.y() - head.y()) - 6.0 / 13.0 * L.radius) < 1e-9);
    }
    // An invalid cell maps to the disk centre.
    const auto L = PolarPainter::layout(rect, g, bare());
    QCOMPARE(PolarPainter::cellCentre({-1, -1}, rect, g, bare()), L.centre);
}

void TestPolarPainter::selectedOutline()
{
    // The selected cell is outlined in black over the (uniform) colour of the cells: the
    // outline pixels appear on its boundary and nowhere else (5 px away from it).
    const PolarGrid g = makeGrid();
    const QRectF rect(0, 0, 600, 600);
    PolarPaintOptions o = bare();
    auto paint = [&](const PolarPaintOptions& opt) {
        QImage img(600, 600, QImage::Format_ARGB32);
        img.fill(Qt::white);
        QPainter p(&img);
        PolarPainter::paint(p, rect, g, opt);
        return img;
    };
    const QImage plain = paint(o);
    o.selectedSpeed = 5;   // 9..11 kn
    o.selectedHeading = 6; // μ 90°: from starboard, screen angle 90° (right), cell 82.5..97.5°
    const QImage sel = paint(o);
    // Every changed pixel lies on or within 4 px of the selected cell; some are black.
    int changed = 0, black = 0;
    for (int y = 0; y < 600; ++y)
        for (int x = 0; x < 600; ++x) {
            if (sel.pixel(x, y) == plain.pixel(x, y))
                continue;
            ++changed;
            if (sel.pixelColor(x, y).lightness() < 40)
                ++black;
            bool near = false;
            for (int dx = -4; dx <= 4 && !near; dx += 2)
                for (int dy = -4; dy <= 4 && !near; dy += 2) {
                    const auto c = PolarPainter::cellAt(QPointF(x + dx, y + dy), rect, g, o);
                    near = c.speed == 5 && c.heading == 6;
                }
            QVERIFY2(near, qPrintable(QStringLiteral("pixel %1,%2 changed").arg(x).arg(y)));
        }
    QVERIFY2(changed > 100 && black > 20,
             qPrintable(QStringLiteral("%1 changed, %2 black").arg(changed).arg(black)));
}

void TestPolarPainter::limitContour()
{
    // value = speed index; limit 2.5 separates speeds <= 4 kn from >= 6 kn: the contour is the
    // circle at the cell boundary 5 kn, and no contour at 3 kn (both sides below the limit).
    PolarGrid g = makeGrid();
    for (int i = 0; i < 7; ++i)
        g.values.row(i).setConstant(i);
    g.limit = 2.5;
    const QRectF rect(0, 0, 600, 600);
    QImage img(600, 600, QImage::Format_ARGB32);
    img.fill(Qt::white);
    {
        QPainter p(&img);
        PolarPainter::paint(p, rect, g, bare());
    }
    const auto L = PolarPainter::layout(rect, g, bare());
    for (double theta : {10.0, 100.0, 200.0, 290.0}) {
        // Darkest pixel across the boundary radius ± 1 px (anti-aliased 3 px line).
        int darkest = 255;
        for (double dr : {-1.0, 0.0, 1.0})
            darkest = std::min(
                darkest,
                img.pixelColor(at(L.centre, 5.0 / 13.0 * L.radius + dr, theta)).lightness());
        QVERIFY2(darkest < 40, qPrintable(QString::number(darkest)));
        const QColor d = img.pixelColor(at(L.centre, 3.0 / 13.0 * L.radius, theta));
        QVERIFY2(d.lightness() > 40, qPrintable(d.name()));
    }
}

void TestPolarPainter::exports()
{
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    PolarGrid g = makeGrid();
    g.values(3, 12) = 2.0;
    g.limit = 1.0;
    QString err;
    const QString png = dir.filePath("p.png"), svg = dir.filePath("p.SVG"),
                  pdf = dir.filePath("p.pdf");
    QVERIFY2(davit::ui::exportPolar(g, png, &err), qPrintable(err));
    QVERIFY2(davit::ui::exportPolar(g, svg, &err), qPrintable(err));
    QVERIFY2(davit::ui::exportPolar(g, pdf, &err), qPrintable(err));

    QImage img(png);
    QCOMPARE(img.size(), QSize(1000, 820));
    img.save(QStringLiteral(DAVIT_BINARY_DIR "/tests/ui/polar/example.png")); // for inspection
    QSvgRenderer r(svg);
    QVERIFY(r.isValid());
    QCOMPARE(r.viewBoxF(), QRectF(0, 0, 1000, 820));
    QFile f(pdf);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QByteArray bytes = f.readAll();
    QVERIFY(bytes.startsWith("%PDF-"));
    QVERIFY(bytes.trimmed().endsWith("%%EOF"));
    QVERIFY(bytes.size() > 2000);
}

void TestPolarPainter::exportErrors()
{
    QTemporaryDir dir;
    const PolarGrid g = makeGrid();
    QString err;
    const QString bad = dir.filePath("p.bmpx");
    QVERIFY(!davit::ui::exportPolar(g, bad, &err));
    QVERIFY(err.contains("unknown format"));
    QVERIFY(!QFile::exists(bad));
    QVERIFY(!davit::ui::exportPolar(g, dir.filePath("no/such/dir/p.png"), &err));
    QVERIFY(err.contains("cannot write"));
}

void TestPolarPainter::csv()
{
    QTemporaryDir dir;
    PolarGrid g = makeGrid();
    g.values(6, 23) = 0.25;
    const QString path = dir.filePath("g.csv");
    QString err;
    QVERIFY2(davit::ui::exportPolarCsv(g, path, &err), qPrintable(err));
    QFile f(path);
    QVERIFY(f.open(QIODevice::ReadOnly | QIODevice::Text));
    QStringList data;
    bool header = false;
    while (!f.atEnd()) {
        const QString line = QString::fromUtf8(f.readLine()).trimmed();
        if (line.startsWith('#'))
            continue;
        if (line == "speed_kn,heading_deg,value,flags") {
            header = true;
            continue;
        }
        data << line;
    }
    QVERIFY(header);
    QCOMPARE(data.size(), 7 * 24); // every speed x heading cell
    QCOMPARE(data.first(), QStringLiteral("0,0,0,"));
    QCOMPARE(data.last(), QStringLiteral("12,345,0.25,"));
    // A flagged cell names its flags in the last column (ops/cell_flags.h names).
    g.flags.assign(7 * 24, 0);
    g.flags[1] = 0x80 | 0x01; // truncated_spectrum, omega_e_above_grid
    QVERIFY2(davit::ui::exportPolarCsv(g, path, &err), qPrintable(err));
    QFile f2(path);
    QVERIFY(f2.open(QIODevice::ReadOnly | QIODevice::Text));
    QVERIFY(QString::fromUtf8(f2.readAll())
                .contains(QStringLiteral("\n0,15,0,omega_e_above_grid;truncated_spectrum\n")));
}

namespace {
/// An image of an exported file: PNG as written, SVG rendered back at its own size.
QImage raster(const QString& path)
{
    if (path.endsWith(QLatin1String(".svg"))) {
        QSvgRenderer r(path);
        QImage img(r.viewBox().size(), QImage::Format_ARGB32); // 1 px per user unit
        img.fill(Qt::white);
        QPainter p(&img);
        r.render(&p);
        return img;
    }
    return QImage(path);
}
} // namespace

void TestPolarPainter::flagMarksSurviveExports()
{
    // Every cell 1.0 on a fixed range [0, 1] (yellow, the top of viridis); cell (3, 7) flagged.
    // (Cells off the 30° spokes and the speed rings, which are drawn lighter over the cells.)
    // In the PNG and in the SVG rendered back, the flagged cell's middle is the black mark, an
    // unflagged cell's middle its fill colour, and a ring 1.2 mark radii out is the fill again.
    QTemporaryDir dir;
    PolarGrid g = makeGrid();
    g.values.setConstant(1.0);
    g.flags.assign(7 * 24, 0);
    g.flags[3 * 24 + 7] = 0x80;
    PolarPaintOptions o;
    o.valueMin = 0.0;
    o.valueMax = 1.0;
    const QColor fill = PolarPainter::colour(1.0, davit::ui::ColourMap::Sequential);
    const QRectF rect(0, 0, 1000, 820);
    const QPointF flagged = PolarPainter::cellCentre({3, 7}, rect, g, o);
    const QPointF plain = PolarPainter::cellCentre({3, 9}, rect, g, o);
    const double m = PolarPainter::flagMarkRadius({3, 7}, rect, g, o);
    QVERIFY(m >= 3.0); // a visible mark at this size
    for (const char* name : {"flags.png", "flags.svg"}) {
        QString err;
        const QString path = dir.filePath(QLatin1String(name));
        QVERIFY2(davit::ui::exportPolar(g, path, &err, o), qPrintable(err));
        const QImage img = raster(path);
        QCOMPARE(img.size(), QSize(1000, 820));
        const QColor mark = img.pixelColor(flagged.toPoint());
        QVERIFY2(mark.red() < 40 && mark.green() < 40 && mark.blue() < 40,
                 qPrintable(QStringLiteral("%1: mark pixel %2").arg(name, mark.name())));
        QVERIFY2(near(img.pixelColor(plain.toPoint()), fill, 8),
                 qPrintable(QStringLiteral("%1: plain cell %2")
                                .arg(name, img.pixelColor(plain.toPoint()).name())));
        // Half-way between the black disc's edge and the cell's edge along the radius.
        const QPointF out =
            flagged + (flagged - PolarPainter::layout(rect, g, o).centre) /
                          QLineF(PolarPainter::layout(rect, g, o).centre, flagged).length() *
                          (1.6 * m);
        QVERIFY2(near(img.pixelColor(out.toPoint()), fill, 8),
                 qPrintable(QStringLiteral("%1: beside the mark %2")
                                .arg(name, img.pixelColor(out.toPoint()).name())));
    }
    // Without flags no mark: the same pixel is the fill.
    g.flags.clear();
    QImage img(1000, 820, QImage::Format_ARGB32);
    {
        QPainter p(&img);
        PolarPainter::paint(p, rect, g, o);
    }
    QVERIFY(near(img.pixelColor(flagged.toPoint()), fill, 8));
}

void TestPolarPainter::comparedPlotsShareARange()
{
    // Boat roll of the issue: alone 0..8°, interaction 0..26°. With the policy both span 0..26,
    // so the cell of 8° has the same colour in both exports, colour(8/26) (not colour(1)).
    QTemporaryDir dir;
    PolarGrid alone = makeGrid(), inter = makeGrid();
    alone.configuration = "alone";
    alone.parameter = inter.parameter = "boat_roll";
    alone.values(2, 5) = 8.0;
    inter.values(2, 5) = 8.0;
    inter.values(5, 10) = 26.0;
    const std::vector<PolarGrid> run = {alone, inter};
    const auto pa = davit::ui::colourPartners(run[0], run);
    const auto pi = davit::ui::colourPartners(run[1], run);
    QCOMPARE(int(pa.size()), 1);
    QCOMPARE(pa[0], &run[1]);
    const PolarPaintOptions oa = davit::ui::colourPolicy(run[0], pa);
    const PolarPaintOptions oi = davit::ui::colourPolicy(run[1], pi);
    QCOMPARE(oa.valueMin, 0.0);
    QCOMPARE(oa.valueMax, 26.0);
    QCOMPARE(oi.valueMax, 26.0);
    const QRectF rect(0, 0, 1000, 820);
    const QPoint cell = PolarPainter::cellCentre({2, 5}, rect, alone, oa).toPoint();
    const QColor want = PolarPainter::colour(8.0 / 26.0, davit::ui::ColourMap::Sequential);
    QString err;
    QVERIFY2(davit::ui::exportPolar(run[0], dir.filePath("a.png"), &err, oa), qPrintable(err));
    QVERIFY2(davit::ui::exportPolar(run[1], dir.filePath("i.png"), &err, oi), qPrintable(err));
    const QColor a = QImage(dir.filePath("a.png")).pixelColor(cell);
    const QColor i = QImage(dir.filePath("i.png")).pixelColor(cell);
    QVERIFY2(near(a, want, 6) && near(i, want, 6),
             qPrintable(QStringLiteral("alone %1, interaction %2, expected %3")
                            .arg(a.name(), i.name(), want.name())));
    // The free-floating grid takes the pair's range widened to its own values.
    PolarGrid free = makeGrid();
    free.parameter = "boat_roll";
    free.configuration = "free_floating";
    free.values(1, 1) = 40.0;
    const std::vector<PolarGrid> three = {alone, inter, free};
    QCOMPARE(int(davit::ui::colourPartners(three[2], three).size()), 2);
    QCOMPARE(davit::ui::colourPolicy(three[2], davit::ui::colourPartners(three[2], three)).valueMax,
             40.0);
    QCOMPARE(davit::ui::colourPolicy(three[0], davit::ui::colourPartners(three[0], three)).valueMax,
             26.0);
}

void TestPolarPainter::differencesAreDivergingAboutZero()
{
    // interaction − alone of −2, 0 and +1: white at 0 (ColorBrewer RdBu centre 247,247,247),
    // the blue end at −2 (the range is ±2), half-way to red at +1, in the exported PNG.
    QTemporaryDir dir;
    PolarGrid d = makeGrid();
    d.configuration = "difference";
    d.values(2, 5) = -2.0;
    d.values(4, 9) = 1.0;
    const PolarPaintOptions o = davit::ui::colourPolicy(d);
    QCOMPARE(o.colourMap, davit::ui::ColourMap::Diverging);
    QCOMPARE(o.valueMin, -2.0);
    QCOMPARE(o.valueMax, 2.0);
    QString err;
    const QString path = dir.filePath("d.png");
    QVERIFY2(davit::ui::exportPolar(d, path, &err, o), qPrintable(err));
    const QImage img(path);
    const QRectF rect(0, 0, 1000, 820);
    const auto at = [&](int s, int h) {
        return img.pixelColor(PolarPainter::cellCentre({s, h}, rect, d, o).toPoint());
    };
    QVERIFY2(near(at(3, 17), QColor(247, 247, 247), 6), qPrintable(at(3, 17).name()));
    QVERIFY2(near(at(2, 5), QColor(33, 102, 172), 6), qPrintable(at(2, 5).name()));
    QVERIFY2(near(at(4, 9), PolarPainter::colour(0.75, davit::ui::ColourMap::Diverging), 6),
             qPrintable(at(4, 9).name()));
    QVERIFY(at(4, 9).red() > at(4, 9).blue()); // positive: red side
}

void TestPolarPainter::policyKeepsTheLimitOnTheBar()
{
    // A limit within twice the largest value is taken into the range; a farther one is not
    // (the bar marks it at its end, "above the scale").
    PolarGrid g = makeGrid();
    g.values(1, 1) = 1.0;
    g.limit = 1.5;
    QCOMPARE(davit::ui::colourPolicy(g).valueMax, 1.5);
    g.limit = 5.0;
    QCOMPARE(davit::ui::colourPolicy(g).valueMax, 1.0);
    g.limit = 0.5;
    QCOMPARE(davit::ui::colourPolicy(g).valueMax, 1.0);
}

void TestPolarPainter::timing()
{
    // 13 speeds x 37 headings (0..360 by 10 less the duplicate: 36) into a 1000 x 820 image.
    PolarGrid g;
    g.unit = "m/s";
    g.statistic = "RMS";
    for (int s = 0; s <= 12; ++s)
        g.speeds.push_back(s * kKn);
    for (int h = 0; h < 360; h += 10)
        g.headings.push_back(h * kPi / 180.0);
    g.values = Eigen::MatrixXd::Random(13, 36).cwiseAbs();
    g.limit = 0.5;
    QImage img(1000, 820, QImage::Format_ARGB32_Premultiplied);
    QElapsedTimer t;
    t.start();
    const int n = 10;
    for (int k = 0; k < n; ++k) {
        QPainter p(&img);
        PolarPainter::paint(p, QRectF(0, 0, 1000, 820), g);
    }
    qInfo("polar paint 13 x 36 cells, 1000 x 820 px: %.1f ms per paint", double(t.elapsed()) / n);
}

QTEST_MAIN(TestPolarPainter)
#include "test_polar_painter.moc"
