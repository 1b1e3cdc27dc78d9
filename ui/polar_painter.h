#pragma once
// The polar heat map of one launch-and-recovery statistic over ship speed x relative sea
// direction (a davit::PolarGrid), painted with QPainter so that one routine serves the screen,
// QImage (PNG), QSvgGenerator (SVG) and QPdfWriter (PDF).
//
// Geometry (conventions.md, "Polar plots"): drawn bow-up. The cell of relative sea direction μ
// (direction in which the waves travel, 0 = following, 90° = from starboard, 180° = head seas,
// 270° = from port) sits at the screen angle θ = 180° − μ measured CLOCKWISE from the top, i.e.
// it shows waves coming FROM that bearing: top = head seas, right = from starboard, bottom =
// following, left = from port. Labels give μ in degrees. Radius = ship speed in knots, 0 at the
// centre; each cell spans half-way to its neighbours in speed and heading.
//
// Colours: a perceptually uniform sequential map (viridis) over [min, max] of the finite values
// unless the options give a range; a diverging blue-white-red map symmetric about 0 for
// differences. Which range and map a plot gets is the colour policy of polar_policy.h (one for
// the GUI and every export). Non-finite values are drawn hatched grey ("no data"). A limit > 0
// draws the boundary between cells above and at-or-below the limit as a thick contour and a
// line on the colour bar (at the bar's end, "above/below the scale", when outside the range),
// and the legend says what it is. Title: parameter, statistic, unit, sea state and
// configuration (its title, ops/lar_parameters.h configurationTitle).
// Flags: a cell with cell flags (PolarGrid::flags, ops/cell_flags.h) carries a mark in its
// middle, a black disc in a white ring that shows on every colour, drawn as vector paths so it
// survives PNG, SVG and PDF; the legend under the colour bar counts the flagged cells.
//
// Thread-safety: paint() uses only QPainter and fonts, so it runs without widgets (a
// QGuiApplication, e.g. on the offscreen platform, is enough).

#include "ops/polar_grid.h"

#include <QColor>
#include <QPointF>
#include <QRectF>
#include <QSize>
#include <QString>

#include <limits>

class QPainter;

namespace davit::ui {

enum class ColourMap {
    Sequential, ///< viridis, low = dark purple, high = yellow
    Diverging,  ///< blue (negative) - white (0) - red (positive), range symmetric about 0
};

struct PolarPaintOptions {
    /// Colour range in the grid's unit; NaN = the computed range of the finite values.
    double valueMin = std::numeric_limits<double>::quiet_NaN();
    double valueMax = std::numeric_limits<double>::quiet_NaN();
    ColourMap colourMap = ColourMap::Sequential;
    bool title = true;         ///< two title lines above the plot
    bool colourBar = true;     ///< colour bar with unit at the right
    bool headingLabels = true; ///< μ labels around the rim and speed ring labels
    bool limitContour = true;  ///< draw grid.limit (if > 0) as a contour
    bool flagMarks = true;     ///< mark the cells that have cell flags
    QString extraTitle;        ///< appended to the second title line
    QColor background = Qt::white;
    int highlightSpeed = -1;   ///< index of a cell to outline (hover), or -1
    int highlightHeading = -1; ///< index of a cell to outline (hover), or -1
    int selectedSpeed = -1;    ///< index of the selected cell (click), outlined black/white
    int selectedHeading = -1;  ///< index of the selected cell (click), or -1
};

/// Where the parts of the plot go inside the target rectangle (device units of the painter).
struct PolarLayout {
    QRectF title;
    QRectF colourBar;  ///< the coloured bar itself (ticks and labels to its right)
    QPointF centre;    ///< centre of the polar disk (speed 0)
    double radius = 0; ///< radius of the outer rim = outerSpeedKn
    double outerSpeedKn = 0;
    double fontPx = 12;
};

/// Indices of one cell of a PolarGrid, or -1/-1 for none.
struct PolarCell {
    int speed = -1;
    int heading = -1;
    bool valid() const { return speed >= 0 && heading >= 0; }
};

class PolarPainter {
public:
    /// Paints the whole plot (title, cells, rings, labels, limit contour, colour bar) into rect.
    /// An empty grid paints a frame with the text "no data". Never throws.
    static void paint(QPainter& painter, const QRectF& rect, const PolarGrid& grid,
                      const PolarPaintOptions& options = {});

    static PolarLayout layout(const QRectF& rect, const PolarGrid& grid,
                              const PolarPaintOptions& options = {});

    /// The cell under a point of the painted plot (same rect and options as paint()).
    static PolarCell cellAt(const QPointF& point, const QRectF& rect, const PolarGrid& grid,
                            const PolarPaintOptions& options = {});

    /// The point in the middle of a cell (half-way between its speed and heading bounds), in
    /// the coordinates of rect; the centre of the disk for an invalid cell.
    static QPointF cellCentre(const PolarCell& cell, const QRectF& rect, const PolarGrid& grid,
                              const PolarPaintOptions& options = {});

    /// Colour for the normalised value t in [0, 1] (clamped). For Diverging, t = 0.5 is zero.
    static QColor colour(double t, ColourMap map);

    /// Colour of a value with the range the painter would use for this grid and options.
    static QColor colourOf(double value, const PolarGrid& grid, const PolarPaintOptions& options);

    /// The colour range [min, max] the painter uses for this grid and options.
    static std::pair<double, double> valueRange(const PolarGrid& grid,
                                                const PolarPaintOptions& options);

    /// Radius (device units) of the flag mark of a cell whose centre is at cellCentre(); 0 for
    /// an invalid cell.
    static double flagMarkRadius(const PolarCell& cell, const QRectF& rect, const PolarGrid& grid,
                                 const PolarPaintOptions& options = {});

    /// Screen angle of relative sea direction μ (rad), in degrees clockwise from the top:
    /// θ = 180° − μ, wrapped to [0, 360).
    static double screenAngleDeg(double muRad);
};

/// Writes the plot to path, format from the extension: .png, .svg or .pdf (case-insensitive).
/// Written to a temporary file and renamed, so a failure leaves no partial file. Needs a
/// QGuiApplication (the offscreen platform is fine). On failure returns false and, if error
/// is given, sets a one-line reason.
bool exportPolar(const PolarGrid& grid, const QString& path, QString* error = nullptr,
                 const PolarPaintOptions& options = {}, QSize size = QSize(1000, 820));

/// Writes the grid as CSV: a '#' header (parameter, unit, statistic, configuration, sea state,
/// heading convention), then `speed_kn,heading_deg,value` for every speed x heading cell.
bool exportPolarCsv(const PolarGrid& grid, const QString& path, QString* error = nullptr);

} // namespace davit::ui
