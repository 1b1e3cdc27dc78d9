#pragma once
// The colour policy of Davit's polar plots, one for the GUI and every export (davit-cli run,
// the GUI's "Export plot"), so that plots that are compared can be compared by colour
// (issue 17; docs/user-guide.md "Colours of the polar plots"):
//   - a difference grid (configuration "difference") uses the diverging blue-white-red map
//     centred on 0 (white = no difference), over ±max |value| of its finite cells;
//   - the value grids of one parameter that are compared share one colour range: "alone" and
//     "interaction" the union of both their finite values (and the same for the operability
//     utilisation of the two); "free_floating" that range widened to its own values (its
//     boat can drift where the lines hold the others: a range of its own when it must);
//   - the limit stays on the bar: the range is widened to take it when it lies within twice
//     the largest value, otherwise the bar marks it at its end as "above the scale".
// Pure functions over PolarGrid values: no widgets, usable headless.

#include "polar_painter.h"

#include <vector>

namespace davit::ui {

/// The grids of `all` whose values share `grid`'s colour range (same parameter; rule above):
/// alone <-> interaction; free_floating -> alone and interaction; none for a difference or a
/// configuration of another name. `grid` itself is never among them.
std::vector<const PolarGrid*> colourPartners(const PolarGrid& grid,
                                             const std::vector<PolarGrid>& all);

/// Paint options of the policy for `grid` compared with `partners` (colourPartners, or the
/// grids shown beside it): colour map and an explicit [valueMin, valueMax].
PolarPaintOptions colourPolicy(const PolarGrid& grid,
                               const std::vector<const PolarGrid*>& partners = {});

} // namespace davit::ui
