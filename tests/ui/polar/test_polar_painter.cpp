// The polar heat map painter: cells land where conventions.md puts them, exports are valid
// files, CSV has every cell, cellCentre inverts cellAt, the selected cell is outlined. Runs on the
// offscreen platform (QGuiApplication, no widgets).

#include "polar_painter.h"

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
        if (line == "speed_kn,heading_deg,value") {
            header = true;
            continue;
        }
        data << line;
    }
    QVERIFY(header);
    QCOMPARE(data.size(), 7 * 24); // every speed x heading cell
    QCOMPARE(data.first(), QStringLiteral("0,0,0"));
    QCOMPARE(data.last(), QStringLiteral("12,345,0.25"));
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
