#pragma once
// Widgets over the polar painter (polar_painter.h): one plot with hover read-out, and the
// side-by-side comparison alone | with interaction | difference (interaction − alone) with a
// common colour range for the first two.

#include "polar_painter.h"

#include <QStringList>
#include <QWidget>

class QLabel;

namespace davit::ui {

class PolarView : public QWidget {
    Q_OBJECT
public:
    explicit PolarView(QWidget* parent = nullptr);
    void setGrid(const PolarGrid& grid, const PolarPaintOptions& options = {});
    const PolarGrid& grid() const { return m_grid; }
    const PolarPaintOptions& options() const { return m_options; }
    /// The cell under a widget position (as hover uses it).
    PolarCell cellAt(const QPoint& pos) const;
    /// "6 kn, μ 135°: 0.312 m/s² (significant)"
    QString describeCell(const PolarCell& cell) const;
    /// Widget position of the middle of a cell (as painted now).
    QPoint cellCentre(const PolarCell& cell) const;
    /// The selected (clicked) cell, outlined; {-1, -1} for none.
    void setSelectedCell(const PolarCell& cell);
    PolarCell selectedCell() const { return m_selected; }
    PolarCell hoveredCell() const { return m_hover; }
    QSize sizeHint() const override { return {420, 380}; }

signals:
    void cellHovered(int speed, int heading);
    void cellClicked(int speed, int heading);

protected:
    void paintEvent(QPaintEvent*) override;
    void mouseMoveEvent(QMouseEvent* e) override;
    void mousePressEvent(QMouseEvent* e) override;
    void leaveEvent(QEvent*) override;

private:
    PolarGrid m_grid;
    PolarPaintOptions m_options;
    PolarCell m_hover;
    PolarCell m_selected;
};

class PolarCompareWidget : public QWidget {
    Q_OBJECT
public:
    explicit PolarCompareWidget(QWidget* parent = nullptr);
    /// Shows alone | interaction | difference; `difference` from core (ops::differenceGrid).
    /// extraTitles (up to 3, same order) are appended to each plot's second title line. A
    /// selected cell stays selected (and its read-out is refreshed) when the new grids have
    /// the same speeds and headings.
    void setGrids(const PolarGrid& alone, const PolarGrid& interaction, const PolarGrid& difference,
                  const QStringList& extraTitles = {});
    void clear(const QString& message);
    PolarView* view(int i) const { return m_views[i]; }
    /// Views in the order alone, interaction, difference: 0, 1, 2.
    QString hoverText() const;
    /// Selects a cell in all three plots and emits cellClicked (as a click does); {-1,-1} clears.
    void selectCell(int speed, int heading);
    PolarCell selectedCell() const { return m_selected; }
    /// Read-out of the selected cell in the three configurations ("" when none).
    QString selectedText() const;
    /// One line above the plots (e.g. where the hydrodynamics came from, operable fraction).
    void setInfoText(const QString& text);
    QString infoText() const;

signals:
    void cellClicked(int speed, int heading);

private:
    void onHover(int speed, int heading);
    QString describeAll(int speed, int heading) const;
    void updateSelectedText();
    PolarView* m_views[3] = {};
    QLabel* m_info = nullptr;
    QLabel* m_readout = nullptr;
    QLabel* m_selectedReadout = nullptr;
    PolarCell m_selected;
};

} // namespace davit::ui
