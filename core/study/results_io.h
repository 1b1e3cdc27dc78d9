#pragma once
// Files of a study run (davit-cli run, GUI export): polar grids as CSV and the run summary.
//   DIR/polar/<parameter>_<configuration>.csv   columns speed_kn,heading_deg,value,flags
//   DIR/polar/operability_<configuration>.csv   speed_kn,heading_deg,utilisation,operable,
//                                               governing,flags
//   DIR/summary.json                            parameters, units, statistic, sea state,
//                                               maxima and where they occur, provenance
// The flags column holds the names of the cell's flags (ops/cell_flags.h) joined by ';',
// empty when the cell has none.
// Every file is written to a temporary name and renamed (base/atomic_file.h): no half-written
// file remains. The writers create the file's folder when it is missing.

#include "base/atomic_file.h" // writeFileAtomically, for the callers of these writers
#include "ops/limits.h"
#include "ops/polar_grid.h"

#include <filesystem>
#include <string>
#include <vector>

namespace davit {

/// Writes the grid as CSV with a '#' header stating parameter, unit, statistic, configuration,
/// sea state and conventions (heading = relative sea direction μ, 180° = head seas).
void writePolarCsv(const PolarGrid& grid, const std::filesystem::path& path);

/// Reads a CSV written by writePolarCsv (header values restored where present; files without
/// the flags column, of Davit before issue 17, are read too, with no flags).
PolarGrid readPolarCsv(const std::filesystem::path& path);

/// Writes the combined operability of one configuration as CSV: a '#' header (configuration
/// and its title, statistic, sea state, the limits in force, conventions), then per cell
/// utilisation (largest value/limit), operable (1/0), governing (parameter name, "" when no
/// limit is enabled) and flags (the governing parameter's).
void writeOperabilityCsv(const OperabilityMap& map, const PolarGrid& utilisation,
                         const OperatorLimits& limits, const std::filesystem::path& path);

/// File stem of a grid: "<parameter>_<configuration>".
std::string polarFileStem(const PolarGrid& grid);

} // namespace davit
