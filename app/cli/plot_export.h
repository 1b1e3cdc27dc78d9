#pragma once
// Polar plots from the command line: the GUI's painter (ui/polar_painter, davit_plot: Qt Gui +
// Svg, no widgets) on Qt's offscreen platform, so `davit-cli run` draws exactly what the app
// shows. A build without Qt (DAVIT_BUILD_GUI=OFF) throws InputError here.
#include "ops/polar_grid.h"

#include <filesystem>
#include <vector>

namespace davit::cli {

/// Writes the plot with the colour policy of ui/polar_policy.h (the GUI's): `partners` are the
/// grids of the run that `grid` shares its colour range with (colourPartners). Format from the
/// extension (.png, .svg, .pdf). Throws FileError.
void exportPolarPlot(const PolarGrid& grid, const std::vector<PolarGrid>& run,
                     const std::filesystem::path& path);

} // namespace davit::cli
