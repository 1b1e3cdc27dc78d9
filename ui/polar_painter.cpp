#include "polar_painter.h"

#include "base/units.h"
#include "ops/lar_parameters.h"

#include <QFont>
#include <QFontMetricsF>
#include <QLinearGradient>
#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <array>
#include <cmath>

namespace davit::ui {

namespace {

QString qs(const std::string& s)
{
    return QString::fromStdString(s);
}
QString deg()
{
    return QString(QChar(0x00B0));
}

/// Cell bounds along one axis: cell k spans [lo[k], hi[k]].
struct AxisBounds {
    std::vector<double> lo, hi;
};

AxisBounds speedBoundsKn(const std::vector<double>& speedsMs)
{
    AxisBounds b;
    const std::size_t n = speedsMs.size();
    std::vector<double> s(n);
    for (std::size_t i = 0; i < n; ++i)
        s[i] = speedsMs[i] / kKnot;
    b.lo.resize(n);
    b.hi.resize(n);
    if (n == 1) {
        b.lo[0] = std::max(0.0, s[0] - 1.0);
        b.hi[0] = s[0] + 1.0;
        return b;
    }
    for (std::size_t i = 0; i < n; ++i) {
        const double below = i > 0 ? 0.5 * (s[i] - s[i - 1]) : 0.5 * (s[1] - s[0]);
        const double above = i + 1 < n ? 0.5 * (s[i + 1] - s[i]) : 0.5 * (s[n - 1] - s[n - 2]);
        b.lo[i] = std::max(0.0, s[i] - below);
        b.hi[i] = s[i] + above;
    }
    return b;
}

/// Heading cells in μ degrees; lo may be negative and hi above 360 (circular).
AxisBounds headingBoundsDeg(const std::vector<double>& headingsRad)
{
    AxisBounds b;
    const std::size_t n = headingsRad.size();
    std::vector<double> h(n);
    for (std::size_t j = 0; j < n; ++j)
        h[j] = headingsRad[j] * 180.0 / kPi;
    b.lo.resize(n);
    b.hi.resize(n);
    if (n == 1) {
        b.lo[0] = h[0] - 180.0;
        b.hi[0] = h[0] + 180.0;
        return b;
    }
    // The typical step (median of the inner spacings) caps each half-width, so that a grid that
    // covers only part of the circle does not get huge cells across the uncovered part.
    std::vector<double> gaps;
    for (std::size_t j = 0; j + 1 < n; ++j)
        gaps.push_back(h[j + 1] - h[j]);
    std::vector<double> sorted = gaps;
    std::sort(sorted.begin(), sorted.end());
    const double step = sorted[sorted.size() / 2];
    const double wrap = h[0] + 360.0 - h[n - 1];
    for (std::size_t j = 0; j < n; ++j) {
        const double before = j > 0 ? gaps[j - 1] : wrap;
        const double after = j + 1 < n ? gaps[j] : wrap;
        b.lo[j] = h[j] - 0.5 * std::min(before, step);
        b.hi[j] = h[j] + 0.5 * std::min(after, step);
    }
    return b;
}

bool gridUsable(const PolarGrid& g)
{
    return !g.speeds.empty() && !g.headings.empty() &&
           g.values.rows() == static_cast<Eigen::Index>(g.speeds.size()) &&
           g.values.cols() == static_cast<Eigen::Index>(g.headings.size());
}

/// Qt arc angle (degrees counter-clockwise from 3 o'clock) of relative sea direction μ (deg).
/// Screen angle clockwise from the top is θ = 180 − μ, and Qt's α = 90 − θ = μ − 90.
double qtAngle(double muDeg)
{
    return muDeg - 90.0;
}

QPointF polarPoint(const QPointF& c, double r, double muDeg)
{
    const double a = qtAngle(muDeg) * kPi / 180.0;
    return {c.x() + r * std::cos(a), c.y() - r * std::sin(a)};
}

QRectF circleRect(const QPointF& c, double r)
{
    return {c.x() - r, c.y() - r, 2 * r, 2 * r};
}

QPainterPath sectorPath(const QPointF& c, double r0, double r1, double mu0, double mu1)
{
    QPainterPath p;
    const double span = mu1 - mu0;
    if (span >= 359.999) {
        p.addEllipse(circleRect(c, r1));
        if (r0 > 1e-9)
            p.addEllipse(circleRect(c, r0));
        p.setFillRule(Qt::OddEvenFill);
        return p;
    }
    if (r0 <= 1e-9) {
        p.moveTo(c);
        p.arcTo(circleRect(c, r1), qtAngle(mu0), span);
    } else {
        p.arcMoveTo(circleRect(c, r1), qtAngle(mu0));
        p.arcTo(circleRect(c, r1), qtAngle(mu0), span);
        p.arcTo(circleRect(c, r0), qtAngle(mu1), -span);
    }
    p.closeSubpath();
    return p;
}

/// "Nice" tick values (1, 2, 2.5, 5 x 10^k) covering [a, b] with about n intervals.
std::vector<double> niceTicks(double a, double b, int n)
{
    std::vector<double> t;
    if (!(b > a) || !std::isfinite(a) || !std::isfinite(b))
        return {a};
    const double raw = (b - a) / std::max(1, n);
    const double mag = std::pow(10.0, std::floor(std::log10(raw)));
    double step = mag;
    for (double m : {1.0, 2.0, 2.5, 5.0, 10.0}) {
        step = m * mag;
        if (step >= raw)
            break;
    }
    const double first = std::ceil(a / step - 1e-9) * step;
    for (double v = first; v <= b + 1e-9 * step; v += step)
        t.push_back(std::abs(v) < 1e-12 * step ? 0.0 : v);
    return t;
}

QString number(double v)
{
    return QString::number(v, 'g', 3);
}

QString configurationText(const std::string& c)
{
    return qs(configurationTitle(c));
}

/// Radius of the flag mark of cell (i, j): a fifth of the smaller of its radial depth and its
/// arc length at mid radius, at least 1.5 device units and at most 0.45 font sizes.
double markRadius(const AxisBounds& sb, const AxisBounds& hb, std::size_t i, std::size_t j,
                  double scale, double f)
{
    const double depth = (sb.hi[i] - sb.lo[i]) * scale;
    const double mid = 0.5 * (sb.lo[i] + sb.hi[i]) * scale;
    const double arc = mid * (hb.hi[j] - hb.lo[j]) * kPi / 180.0;
    return std::clamp(0.2 * std::min(depth, arc), 1.5, 0.45 * f);
}

/// The marks of the flagged cells (polar_painter.h); returns how many were drawn.
int drawFlagMarks(QPainter& painter, const PolarGrid& grid, const PolarLayout& L,
                  const AxisBounds& sb, const AxisBounds& hb)
{
    const double scale = L.radius / L.outerSpeedKn;
    int n = 0;
    for (Eigen::Index i = 0; i < grid.values.rows(); ++i)
        for (Eigen::Index j = 0; j < grid.values.cols(); ++j) {
            if (!grid.flagsAt(i, j))
                continue;
            const auto si = static_cast<std::size_t>(i), hj = static_cast<std::size_t>(j);
            const double r = 0.5 * (sb.lo[si] + sb.hi[si]) * scale;
            const QPointF c = polarPoint(L.centre, r, 0.5 * (hb.lo[hj] + hb.hi[hj]));
            const double m = markRadius(sb, hb, si, hj, scale, L.fontPx);
            painter.setPen(QPen(Qt::white, 0.45 * m));
            painter.setBrush(Qt::black);
            painter.drawEllipse(c, m, m);
            ++n;
        }
    return n;
}

QColor lerp(const QColor& a, const QColor& b, double t)
{
    return QColor::fromRgbF(static_cast<float>(a.redF() + (b.redF() - a.redF()) * t),
                            static_cast<float>(a.greenF() + (b.greenF() - a.greenF()) * t),
                            static_cast<float>(a.blueF() + (b.blueF() - a.blueF()) * t));
}

} // namespace

QColor PolarPainter::colour(double t, ColourMap map)
{
    if (!std::isfinite(t))
        t = 0.0;
    t = std::clamp(t, 0.0, 1.0);
    if (map == ColourMap::Diverging) {
        // Blue - white - red (ColorBrewer RdBu end points).
        static const std::array<QColor, 5> stops = {QColor(33, 102, 172), QColor(146, 197, 222),
                                                    QColor(247, 247, 247), QColor(244, 165, 130),
                                                    QColor(178, 24, 43)};
        const double x = t * 4.0;
        const int k = std::min(3, static_cast<int>(x));
        return lerp(stops[static_cast<std::size_t>(k)], stops[static_cast<std::size_t>(k + 1)],
                    x - k);
    }
    // viridis sampled at nine equally spaced points (matplotlib's published colour map).
    static const std::array<QColor, 9> stops = {
        QColor(0x44, 0x01, 0x54), QColor(0x47, 0x2c, 0x7a), QColor(0x3b, 0x51, 0x8b),
        QColor(0x2c, 0x71, 0x8e), QColor(0x21, 0x90, 0x8d), QColor(0x27, 0xad, 0x81),
        QColor(0x5c, 0xc8, 0x63), QColor(0xaa, 0xdc, 0x32), QColor(0xfd, 0xe7, 0x25)};
    const double x = t * 8.0;
    const int k = std::min(7, static_cast<int>(x));
    return lerp(stops[static_cast<std::size_t>(k)], stops[static_cast<std::size_t>(k + 1)], x - k);
}

std::pair<double, double> PolarPainter::valueRange(const PolarGrid& grid,
                                                   const PolarPaintOptions& o)
{
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (Eigen::Index i = 0; i < grid.values.size(); ++i) {
        const double v = grid.values.data()[i];
        if (std::isfinite(v)) {
            lo = std::min(lo, v);
            hi = std::max(hi, v);
        }
    }
    if (!std::isfinite(lo)) {
        lo = 0.0;
        hi = 1.0;
    }
    if (o.colourMap == ColourMap::Diverging) {
        const double m = std::max(std::abs(lo), std::abs(hi));
        lo = -m;
        hi = m;
    } else if (grid.limit > 0 && o.limitContour) {
        // Keep the limit visible on the colour bar when it is just outside the data.
        hi = std::max(hi, std::min(grid.limit, 2 * hi > 0 ? 2 * hi : grid.limit));
    }
    if (std::isfinite(o.valueMin))
        lo = o.valueMin;
    if (std::isfinite(o.valueMax))
        hi = o.valueMax;
    if (!(hi > lo)) {
        const double pad = std::max(1e-12, std::abs(lo) * 0.05);
        lo -= pad;
        hi += pad;
    }
    return {lo, hi};
}

QColor PolarPainter::colourOf(double value, const PolarGrid& grid, const PolarPaintOptions& o)
{
    const auto [lo, hi] = valueRange(grid, o);
    return colour((value - lo) / (hi - lo), o.colourMap);
}

double PolarPainter::screenAngleDeg(double muRad)
{
    double t = 180.0 - muRad * 180.0 / kPi;
    t = std::fmod(t, 360.0);
    if (t < 0)
        t += 360.0;
    return t;
}

PolarLayout PolarPainter::layout(const QRectF& rect, const PolarGrid& grid,
                                 const PolarPaintOptions& o)
{
    PolarLayout L;
    const double f = std::clamp(std::min(rect.width(), rect.height()) / 45.0, 6.0, 200.0);
    L.fontPx = f;
    QRectF area = rect.adjusted(f * 0.5, f * 0.5, -f * 0.5, -f * 0.5);
    if (o.title) {
        L.title = QRectF(area.left(), area.top(), area.width(), f * 2.8);
        area.setTop(area.top() + f * 3.0);
    }
    if (o.colourBar) {
        const double barW = f * 1.2, labelsW = f * 5.5;
        L.colourBar = QRectF(area.right() - labelsW - barW, area.top() + f * 2.5, barW,
                             std::max(f, area.height() - f * 6.0));
        area.setRight(L.colourBar.left() - f * 1.5);
    }
    const double margin = o.headingLabels ? f * 2.6 : f * 0.3;
    L.centre = area.center();
    L.radius = std::max(1.0, 0.5 * std::min(area.width(), area.height()) - margin);
    L.outerSpeedKn = 1.0;
    if (!grid.speeds.empty())
        L.outerSpeedKn = std::max(1e-6, speedBoundsKn(grid.speeds).hi.back());
    return L;
}

PolarCell PolarPainter::cellAt(const QPointF& p, const QRectF& rect, const PolarGrid& grid,
                               const PolarPaintOptions& o)
{
    PolarCell cell;
    if (!gridUsable(grid))
        return cell;
    const PolarLayout L = layout(rect, grid, o);
    const double dx = p.x() - L.centre.x(), dy = L.centre.y() - p.y();
    const double r = std::hypot(dx, dy);
    const double speedKn = r / L.radius * L.outerSpeedKn;
    const AxisBounds sb = speedBoundsKn(grid.speeds);
    for (std::size_t i = 0; i < sb.lo.size(); ++i)
        if (speedKn >= sb.lo[i] && speedKn < sb.hi[i])
            cell.speed = static_cast<int>(i);
    // Qt angle α = atan2(dy, dx) (counter-clockwise from 3 o'clock) and μ = α + 90°.
    const double mu = std::atan2(dy, dx) * 180.0 / kPi + 90.0;
    const AxisBounds hb = headingBoundsDeg(grid.headings);
    for (std::size_t j = 0; j < hb.lo.size(); ++j) {
        for (double shift : {-360.0, 0.0, 360.0}) {
            const double m = mu + shift;
            if (m >= hb.lo[j] && m < hb.hi[j])
                cell.heading = static_cast<int>(j);
        }
    }
    if (!cell.valid())
        return {};
    return cell;
}

QPointF PolarPainter::cellCentre(const PolarCell& cell, const QRectF& rect, const PolarGrid& grid,
                                 const PolarPaintOptions& o)
{
    const PolarLayout L = layout(rect, grid, o);
    if (!gridUsable(grid) || !cell.valid() || cell.speed >= static_cast<int>(grid.speeds.size()) ||
        cell.heading >= static_cast<int>(grid.headings.size()))
        return L.centre;
    const AxisBounds sb = speedBoundsKn(grid.speeds);
    const AxisBounds hb = headingBoundsDeg(grid.headings);
    const auto i = static_cast<std::size_t>(cell.speed);
    const auto j = static_cast<std::size_t>(cell.heading);
    const double r = 0.5 * (sb.lo[i] + sb.hi[i]) * L.radius / L.outerSpeedKn;
    return polarPoint(L.centre, r, 0.5 * (hb.lo[j] + hb.hi[j]));
}

double PolarPainter::flagMarkRadius(const PolarCell& cell, const QRectF& rect,
                                    const PolarGrid& grid, const PolarPaintOptions& o)
{
    if (!gridUsable(grid) || !cell.valid() || cell.speed >= static_cast<int>(grid.speeds.size()) ||
        cell.heading >= static_cast<int>(grid.headings.size()))
        return 0.0;
    const PolarLayout L = layout(rect, grid, o);
    return markRadius(speedBoundsKn(grid.speeds), headingBoundsDeg(grid.headings),
                      static_cast<std::size_t>(cell.speed), static_cast<std::size_t>(cell.heading),
                      L.radius / L.outerSpeedKn, L.fontPx);
}

void PolarPainter::paint(QPainter& painter, const QRectF& rect, const PolarGrid& grid,
                         const PolarPaintOptions& o)
{
    painter.save();
    painter.setRenderHint(QPainter::Antialiasing, true);
    painter.setRenderHint(QPainter::TextAntialiasing, true);
    painter.fillRect(rect, o.background);
    const PolarLayout L = layout(rect, grid, o);
    const double f = L.fontPx;
    QFont font = painter.font();
    font.setPixelSize(std::max(1, static_cast<int>(std::lround(f))));
    painter.setFont(font);
    const QColor ink(30, 30, 30);

    if (o.title) {
        QFont tf = font;
        tf.setBold(true);
        painter.setFont(tf);
        painter.setPen(ink);
        QString line1 = grid.label.empty() ? qs(grid.parameter) : qs(grid.label);
        if (!grid.statistic.empty())
            line1 += QStringLiteral(" — ") + qs(grid.statistic);
        if (!grid.unit.empty())
            line1 += QStringLiteral(" [") + qs(grid.unit) + QStringLiteral("]");
        painter.drawText(QRectF(L.title.left(), L.title.top(), L.title.width(), f * 1.4),
                         Qt::AlignLeft | Qt::AlignVCenter, line1);
        painter.setFont(font);
        QStringList parts;
        if (!grid.seaState.empty())
            parts << qs(grid.seaState);
        if (!grid.configuration.empty())
            parts << configurationText(grid.configuration);
        if (!o.extraTitle.isEmpty())
            parts << o.extraTitle;
        painter.drawText(QRectF(L.title.left(), L.title.top() + f * 1.4, L.title.width(), f * 1.4),
                         Qt::AlignLeft | Qt::AlignVCenter, parts.join(QStringLiteral(" · ")));
    }

    if (!gridUsable(grid)) {
        painter.setPen(QPen(ink, f * 0.08));
        painter.setBrush(Qt::NoBrush);
        painter.drawEllipse(circleRect(L.centre, L.radius));
        painter.drawText(circleRect(L.centre, L.radius), Qt::AlignCenter,
                         QStringLiteral("no data"));
        painter.restore();
        return;
    }

    const AxisBounds sb = speedBoundsKn(grid.speeds);
    const AxisBounds hb = headingBoundsDeg(grid.headings);
    const auto [vlo, vhi] = valueRange(grid, o);
    const double scale = L.radius / L.outerSpeedKn; // device units per knot
    const Eigen::Index ns = grid.values.rows(), nh = grid.values.cols();

    // Cells. A thin pen of the fill colour closes the anti-aliasing seams between sectors.
    QBrush noData(QColor(150, 150, 150), Qt::BDiagPattern);
    for (Eigen::Index i = 0; i < ns; ++i) {
        for (Eigen::Index j = 0; j < nh; ++j) {
            const QPainterPath path =
                sectorPath(L.centre, sb.lo[static_cast<std::size_t>(i)] * scale,
                           sb.hi[static_cast<std::size_t>(i)] * scale,
                           hb.lo[static_cast<std::size_t>(j)], hb.hi[static_cast<std::size_t>(j)]);
            const double v = grid.values(i, j);
            if (std::isfinite(v)) {
                const QColor c = colour((v - vlo) / (vhi - vlo), o.colourMap);
                painter.setPen(QPen(c, std::max(0.5, f * 0.06)));
                painter.setBrush(c);
            } else {
                painter.setPen(Qt::NoPen);
                painter.fillPath(path, QColor(225, 225, 225));
                painter.setBrush(noData);
            }
            painter.drawPath(path);
        }
    }

    // Speed rings and heading spokes (light, over the cells), rim.
    const std::vector<double> ringKn = niceTicks(0.0, L.outerSpeedKn, 4);
    painter.setBrush(Qt::NoBrush);
    painter.setPen(QPen(QColor(255, 255, 255, 110), std::max(0.5, f * 0.06)));
    for (double s : ringKn)
        if (s > 0 && s < L.outerSpeedKn * 0.999)
            painter.drawEllipse(circleRect(L.centre, s * scale));
    for (int a = 0; a < 360; a += 30)
        painter.drawLine(L.centre, polarPoint(L.centre, L.radius, a));
    painter.setPen(QPen(ink, std::max(0.5, f * 0.08)));
    painter.drawEllipse(circleRect(L.centre, L.radius));

    // Limit contour: the cell edges that separate values above the limit from those not above.
    if (o.limitContour && grid.limit > 0) {
        QPainterPath contour;
        auto above = [&](Eigen::Index i, Eigen::Index j) { return grid.values(i, j) > grid.limit; };
        auto finite = [&](Eigen::Index i, Eigen::Index j) {
            return std::isfinite(grid.values(i, j));
        };
        for (Eigen::Index j = 0; j < nh; ++j) {
            const double m0 = hb.lo[static_cast<std::size_t>(j)],
                         m1 = hb.hi[static_cast<std::size_t>(j)];
            for (Eigen::Index i = 0; i + 1 < ns; ++i) {
                if (!finite(i, j) || !finite(i + 1, j) || above(i, j) == above(i + 1, j))
                    continue;
                const double r = sb.hi[static_cast<std::size_t>(i)] * scale;
                contour.arcMoveTo(circleRect(L.centre, r), qtAngle(m0));
                contour.arcTo(circleRect(L.centre, r), qtAngle(m0), m1 - m0);
            }
        }
        for (Eigen::Index j = 0; j < nh; ++j) {
            const Eigen::Index k = (j + 1) % nh;
            if (k == j)
                continue;
            // Neighbours only if their edges touch (mod 360).
            const double gap = std::fmod(hb.lo[static_cast<std::size_t>(k)] -
                                             hb.hi[static_cast<std::size_t>(j)] + 720.0,
                                         360.0);
            if (gap > 1e-6 && gap < 360.0 - 1e-6)
                continue;
            const double m = hb.hi[static_cast<std::size_t>(j)];
            for (Eigen::Index i = 0; i < ns; ++i) {
                if (!finite(i, j) || !finite(i, k) || above(i, j) == above(i, k))
                    continue;
                contour.moveTo(polarPoint(L.centre, sb.lo[static_cast<std::size_t>(i)] * scale, m));
                contour.lineTo(polarPoint(L.centre, sb.hi[static_cast<std::size_t>(i)] * scale, m));
            }
        }
        painter.setBrush(Qt::NoBrush);
        painter.setPen(QPen(Qt::white, f * 0.45, Qt::SolidLine, Qt::RoundCap));
        painter.drawPath(contour);
        painter.setPen(QPen(Qt::black, f * 0.22, Qt::SolidLine, Qt::RoundCap));
        painter.drawPath(contour);
    }

    const int flagged = o.flagMarks ? drawFlagMarks(painter, grid, L, sb, hb) : 0;

    // Hover outline.
    if (o.highlightSpeed >= 0 && o.highlightSpeed < ns && o.highlightHeading >= 0 &&
        o.highlightHeading < nh) {
        const auto i = static_cast<std::size_t>(o.highlightSpeed);
        const auto j = static_cast<std::size_t>(o.highlightHeading);
        painter.setBrush(Qt::NoBrush);
        painter.setPen(QPen(QColor(255, 80, 0), f * 0.15));
        painter.drawPath(
            sectorPath(L.centre, sb.lo[i] * scale, sb.hi[i] * scale, hb.lo[j], hb.hi[j]));
    }

    // Selected cell: black outline inside a white one, visible on every colour.
    if (o.selectedSpeed >= 0 && o.selectedSpeed < ns && o.selectedHeading >= 0 &&
        o.selectedHeading < nh) {
        const auto i = static_cast<std::size_t>(o.selectedSpeed);
        const auto j = static_cast<std::size_t>(o.selectedHeading);
        const QPainterPath sel =
            sectorPath(L.centre, sb.lo[i] * scale, sb.hi[i] * scale, hb.lo[j], hb.hi[j]);
        painter.setBrush(Qt::NoBrush);
        painter.setPen(QPen(Qt::white, f * 0.30));
        painter.drawPath(sel);
        painter.setPen(QPen(Qt::black, f * 0.12));
        painter.drawPath(sel);
    }

    if (o.headingLabels) {
        painter.setPen(ink);
        const double rl = L.radius + f * 1.3;
        for (int mu = 0; mu < 360; mu += 30) {
            const QPointF p = polarPoint(L.centre, rl, mu);
            painter.drawText(QRectF(p.x() - f * 2.5, p.y() - f * 0.7, f * 5, f * 1.4),
                             Qt::AlignCenter, QString::number(mu) + deg());
            painter.drawLine(polarPoint(L.centre, L.radius, mu),
                             polarPoint(L.centre, L.radius + f * 0.35, mu));
        }
        QFont small = font;
        small.setPixelSize(std::max(1, static_cast<int>(std::lround(f * 0.8))));
        painter.setFont(small);
        // Bearing names in the corners of the plot square: where the waves come from.
        const QRectF sq = circleRect(L.centre, L.radius + f * 2.4);
        painter.drawText(sq, Qt::AlignLeft | Qt::AlignTop, QStringLiteral("μ: waves travel"));
        painter.drawText(sq, Qt::AlignRight | Qt::AlignTop, QStringLiteral("head seas ↑"));
        painter.drawText(sq, Qt::AlignRight | Qt::AlignBottom, QStringLiteral("following ↓"));
        painter.drawText(sq, Qt::AlignLeft | Qt::AlignBottom, QStringLiteral("bow up"));
        // Speed ring labels along the 135° (top-right) spoke, with a halo for legibility.
        for (double s : ringKn) {
            if (s <= 0 || s > L.outerSpeedKn * 1.001)
                continue;
            const QPointF p = polarPoint(L.centre, s * scale, 135.0);
            const QString t = number(s) + QStringLiteral(" kn");
            QPainterPath tp;
            tp.addText(p + QPointF(f * 0.15, -f * 0.15), small, t);
            painter.setPen(QPen(QColor(255, 255, 255, 200), f * 0.2));
            painter.setBrush(Qt::NoBrush);
            painter.drawPath(tp);
            painter.setPen(Qt::NoPen);
            painter.setBrush(ink);
            painter.drawPath(tp);
        }
        painter.setFont(font);
    }

    if (o.colourBar) {
        const QRectF bar = L.colourBar;
        QLinearGradient g(bar.bottomLeft(), bar.topLeft());
        for (int k = 0; k <= 16; ++k)
            g.setColorAt(k / 16.0, colour(k / 16.0, o.colourMap));
        painter.setPen(QPen(ink, std::max(0.5, f * 0.06)));
        painter.setBrush(g);
        painter.drawRect(bar);
        auto yOf = [&](double v) { return bar.bottom() - (v - vlo) / (vhi - vlo) * bar.height(); };
        for (double t : niceTicks(vlo, vhi, 6)) {
            const double y = yOf(t);
            painter.drawLine(QPointF(bar.right(), y), QPointF(bar.right() + f * 0.35, y));
            painter.drawText(QRectF(bar.right() + f * 0.5, y - f * 0.7, f * 5, f * 1.4),
                             Qt::AlignLeft | Qt::AlignVCenter, number(t));
        }
        QString unitText = grid.unit.empty() ? QStringLiteral("value") : qs(grid.unit);
        if (!grid.statistic.empty())
            unitText = qs(grid.statistic) + QStringLiteral(" [") + unitText + QStringLiteral("]");
        painter.drawText(
            QRectF(bar.left() - f * 3, bar.top() - f * 2.2, bar.width() + f * 8, f * 1.4),
            Qt::AlignLeft | Qt::AlignVCenter, unitText);
        if (o.limitContour && grid.limit > 0) {
            // Outside the range the line sits at the bar's end and the legend says so.
            const double y = yOf(std::clamp(grid.limit, vlo, vhi));
            painter.setPen(QPen(Qt::black, f * 0.16));
            painter.drawLine(QPointF(bar.left() - f * 0.3, y), QPointF(bar.right(), y));
            painter.setPen(ink);
            const QString where = grid.limit > vhi   ? QStringLiteral(" (above the scale)")
                                  : grid.limit < vlo ? QStringLiteral(" (below the scale)")
                                                     : QString();
            painter.drawText(
                QRectF(bar.left() - f * 3, bar.bottom() + f * 0.6, bar.width() + f * 8, f * 1.4),
                Qt::AlignLeft | Qt::AlignVCenter,
                QStringLiteral("━ limit %1 %2%3").arg(number(grid.limit), qs(grid.unit), where));
        }
        if (flagged > 0) {
            const QRectF legend(bar.left() - f * 3, bar.bottom() + f * 2.0, bar.width() + f * 8,
                                f * 1.4);
            const double m = 0.35 * f;
            const QPointF dot(legend.left() + m + f * 0.1, legend.center().y());
            painter.setPen(QPen(Qt::white, 0.45 * m));
            painter.setBrush(Qt::black);
            painter.drawEllipse(dot, m, m);
            painter.setPen(ink);
            painter.drawText(legend.adjusted(2 * m + f * 0.4, 0, 0, 0),
                             Qt::AlignLeft | Qt::AlignVCenter,
                             QStringLiteral("flagged: %1 cells").arg(flagged));
        }
    }
    painter.restore();
}

} // namespace davit::ui
