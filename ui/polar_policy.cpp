#include "polar_policy.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace davit::ui {

namespace {

/// [min, max] of the finite values of a grid; (+inf, -inf) when there are none.
std::pair<double, double> finiteRange(const PolarGrid& g)
{
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (Eigen::Index i = 0; i < g.values.size(); ++i) {
        const double v = g.values.data()[i];
        if (std::isfinite(v)) {
            lo = std::min(lo, v);
            hi = std::max(hi, v);
        }
    }
    return {lo, hi};
}

} // namespace

std::vector<const PolarGrid*> colourPartners(const PolarGrid& grid,
                                             const std::vector<PolarGrid>& all)
{
    std::vector<std::string> names;
    if (grid.configuration == "alone")
        names = {"interaction"};
    else if (grid.configuration == "interaction")
        names = {"alone"};
    else if (grid.configuration == "free_floating")
        names = {"alone", "interaction"};
    std::vector<const PolarGrid*> out;
    for (const PolarGrid& g : all)
        if (&g != &grid && g.parameter == grid.parameter &&
            std::find(names.begin(), names.end(), g.configuration) != names.end())
            out.push_back(&g);
    return out;
}

PolarPaintOptions colourPolicy(const PolarGrid& grid, const std::vector<const PolarGrid*>& partners)
{
    PolarPaintOptions o;
    auto [lo, hi] = finiteRange(grid);
    if (grid.configuration == "difference") {
        o.colourMap = ColourMap::Diverging;
        const double m = std::isfinite(lo) ? std::max(std::abs(lo), std::abs(hi)) : 1.0;
        o.valueMin = -(m > 0 ? m : 1.0);
        o.valueMax = m > 0 ? m : 1.0;
        return o;
    }
    for (const PolarGrid* p : partners) {
        const auto [a, b] = finiteRange(*p);
        lo = std::min(lo, a);
        hi = std::max(hi, b);
    }
    if (!std::isfinite(lo)) {
        lo = 0.0;
        hi = 1.0;
    }
    // The limit on the bar: taken into the range when within twice the largest value (the
    // painter marks a limit beyond the range at the bar's end).
    if (grid.limit > 0 && grid.limit > hi && grid.limit <= 2.0 * hi)
        hi = grid.limit;
    if (!(hi > lo)) {
        const double pad = std::max(1e-12, std::abs(lo) * 0.05);
        lo -= pad;
        hi += pad;
    }
    o.valueMin = lo;
    o.valueMax = hi;
    return o;
}

} // namespace davit::ui
