#include "polar_view.h"

#include "base/units.h"
#include "ops/cell_flags.h"
#include "polar_policy.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QMouseEvent>
#include <QPainter>
#include <QToolTip>
#include <QVBoxLayout>

#include <cmath>

namespace davit::ui {

namespace {
QString hint()
{
    return PolarCompareWidget::tr(
        "Hover a cell to read its value; click it for its RAO and spectrum.");
}
} // namespace

PolarView::PolarView(QWidget* parent) : QWidget(parent)
{
    setMouseTracking(true);
    setMinimumSize(220, 200);
    setAttribute(Qt::WA_OpaquePaintEvent);
}

void PolarView::setGrid(const PolarGrid& grid, const PolarPaintOptions& options)
{
    m_grid = grid;
    m_options = options;
    m_hover = {};
    update();
}

PolarCell PolarView::cellAt(const QPoint& pos) const
{
    return PolarPainter::cellAt(pos, rect(), m_grid, m_options);
}

QString PolarView::describeCell(const PolarCell& c) const
{
    if (!c.valid() || c.speed >= m_grid.values.rows() || c.heading >= m_grid.values.cols())
        return {};
    const double v = m_grid.values(c.speed, c.heading);
    QString text =
        QStringLiteral("%1 kn, μ %2°: %3 %4 (%5)")
            .arg(m_grid.speeds[static_cast<std::size_t>(c.speed)] / kKnot, 0, 'g', 3)
            .arg(m_grid.headings[static_cast<std::size_t>(c.heading)] * 180.0 / kPi, 0, 'f', 0)
            .arg(std::isfinite(v) ? QString::number(v, 'g', 3) : QStringLiteral("no data"))
            .arg(QString::fromStdString(m_grid.unit), QString::fromStdString(m_grid.statistic));
    // The cell's flags with their reasons (ops/cell_flags.h), as the CSV and summary.json.
    const std::string& note = m_grid.noteAt(c.speed, c.heading);
    if (m_grid.flagsAt(c.speed, c.heading))
        text += QStringLiteral(" — flagged: ") +
                (note.empty()
                     ? QString::fromStdString(cellFlagNames(m_grid.flagsAt(c.speed, c.heading)))
                     : QString::fromStdString(note));
    return text;
}

QPoint PolarView::cellCentre(const PolarCell& cell) const
{
    return PolarPainter::cellCentre(cell, rect(), m_grid, m_options).toPoint();
}

void PolarView::setSelectedCell(const PolarCell& cell)
{
    m_selected = cell;
    update();
}

void PolarView::paintEvent(QPaintEvent*)
{
    QPainter p(this);
    PolarPaintOptions o = m_options;
    o.highlightSpeed = m_hover.speed;
    o.highlightHeading = m_hover.heading;
    o.selectedSpeed = m_selected.speed;
    o.selectedHeading = m_selected.heading;
    PolarPainter::paint(p, rect(), m_grid, o);
}

void PolarView::mouseMoveEvent(QMouseEvent* e)
{
    const PolarCell c = cellAt(e->position().toPoint());
    if (c.speed != m_hover.speed || c.heading != m_hover.heading) {
        m_hover = c;
        update();
        emit cellHovered(c.speed, c.heading);
    }
    if (c.valid())
        QToolTip::showText(e->globalPosition().toPoint(), describeCell(c), this);
    else
        QToolTip::hideText();
}

void PolarView::mousePressEvent(QMouseEvent* e)
{
    const PolarCell c = cellAt(e->position().toPoint());
    if (c.valid())
        emit cellClicked(c.speed, c.heading);
}

void PolarView::leaveEvent(QEvent*)
{
    if (m_hover.valid()) {
        m_hover = {};
        update();
        emit cellHovered(-1, -1);
    }
}

PolarCompareWidget::PolarCompareWidget(QWidget* parent) : QWidget(parent)
{
    auto* v = new QVBoxLayout(this);
    m_info = new QLabel(this);
    m_info->setObjectName(QStringLiteral("polarInfo"));
    m_info->setWordWrap(true);
    m_info->hide();
    v->addWidget(m_info);
    auto* h = new QHBoxLayout;
    for (auto*& view : m_views) {
        view = new PolarView(this);
        h->addWidget(view, 1);
        connect(view, &PolarView::cellHovered, this, &PolarCompareWidget::onHover);
        connect(view, &PolarView::cellClicked, this, &PolarCompareWidget::cellClicked);
    }
    v->addLayout(h, 1);
    m_readout = new QLabel(this);
    m_readout->setObjectName(QStringLiteral("polarReadout"));
    m_readout->setText(hint());
    v->addWidget(m_readout);
    m_selectedReadout = new QLabel(this);
    m_selectedReadout->setObjectName(QStringLiteral("polarSelected"));
    m_selectedReadout->setTextInteractionFlags(Qt::TextSelectableByMouse);
    v->addWidget(m_selectedReadout);
    connect(this, &PolarCompareWidget::cellClicked, this, [this](int speed, int heading) {
        m_selected = {speed, heading};
        for (auto* view : m_views)
            view->setSelectedCell(m_selected);
        updateSelectedText();
    });
}

void PolarCompareWidget::setGrids(const PolarGrid& alone, const PolarGrid& interaction,
                                  const PolarGrid& difference, const QStringList& extraTitles)
{
    const PolarGrid& old = m_views[1]->grid();
    if (old.speeds != interaction.speeds || old.headings != interaction.headings) {
        m_selected = {};
        m_readout->setText(hint());
    }
    // The colour policy of every export (polar_policy.h): alone and interaction share one
    // range, the difference is diverging about 0.
    PolarPaintOptions opts[3] = {colourPolicy(alone, {&interaction}),
                                 colourPolicy(interaction, {&alone}), colourPolicy(difference)};
    const PolarGrid* grids[3] = {&alone, &interaction, &difference};
    for (int i = 0; i < 3; ++i) {
        if (i < extraTitles.size())
            opts[i].extraTitle = extraTitles[i];
        m_views[i]->setGrid(*grids[i], opts[i]);
        m_views[i]->setSelectedCell(m_selected);
    }
    updateSelectedText();
}

void PolarCompareWidget::clear(const QString& message)
{
    m_selected = {};
    for (auto* view : m_views) {
        view->setGrid(PolarGrid{});
        view->setSelectedCell({});
    }
    m_readout->setText(message);
    m_selectedReadout->clear();
    setInfoText({});
}

QString PolarCompareWidget::describeAll(int speed, int heading) const
{
    QStringList parts;
    const char* names[3] = {"alone", "interaction", "difference"};
    for (int i = 0; i < 3; ++i) {
        const QString t = m_views[i]->describeCell({speed, heading});
        if (!t.isEmpty())
            parts << QStringLiteral("%1: %2").arg(QLatin1String(names[i]), t);
    }
    return parts.join(QStringLiteral("   |   "));
}

void PolarCompareWidget::onHover(int speed, int heading)
{
    if (speed < 0 || heading < 0)
        return;
    m_readout->setText(describeAll(speed, heading));
}

void PolarCompareWidget::selectCell(int speed, int heading)
{
    emit cellClicked(speed, heading);
}

void PolarCompareWidget::updateSelectedText()
{
    m_selectedReadout->setText(
        m_selected.valid()
            ? tr("Selected: %1").arg(describeAll(m_selected.speed, m_selected.heading))
            : QString());
}

QString PolarCompareWidget::selectedText() const
{
    return m_selectedReadout->text();
}

void PolarCompareWidget::setInfoText(const QString& text)
{
    m_info->setText(text);
    m_info->setVisible(!text.isEmpty());
}

QString PolarCompareWidget::infoText() const
{
    return m_info->text();
}

QString PolarCompareWidget::hoverText() const
{
    return m_readout->text();
}

} // namespace davit::ui
