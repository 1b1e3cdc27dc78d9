#pragma once
// Internal to core/mesh: the station grid of the ship-like generators (box, Wigley, S175,
// frigate, RHIB; mesh/generators.h) and its grading toward a gap (GapGrading).
//
// A hull is described by its sections (keel on the centreline first, up to the deck edge) at
// stations x. Each section is divided into rows: its wet part (z <= 0) and its dry part, split
// at the design waterline z = 0 (always a row) and at corner points (always rows). Ungraded, every
// station has the same rows (nWet wet + nDry dry) at equal arc length per piece and the stations
// are evenly spaced: the side is a structured grid of quads. Graded, the stations are spaced by
// the size function of GapGrading along x and the wet rows of the stations it reaches by the same
// function along the section; neighbouring stations with different row counts are joined by a
// strip of quads and triangles paired by arc length. The port half is built, closed by the deck
// and the end caps (paved), mirrored about y = 0 and tagged wet/dry at z = 0.
#include "mesh/generators.h"
#include "mesh/panel_mesh.h"

#include <array>
#include <functional>
#include <string>
#include <vector>

namespace davit::detail {

using Poly2 = std::vector<Eigen::Vector2d>; // (y, z)

/// A section from the keel (y = 0) to the deck edge, with corner points that stay rows.
struct Section {
    Poly2 pts;
    std::vector<int> corners;
};

double polyLength(const Poly2& p);
/// n segments of equal arc length along p; endpoints exact.
Poly2 resample(const Poly2& p, int n);
/// Concatenated resampling of consecutive pieces with the given segment counts (or, when the
/// counts do not match the pieces, counts in proportion to length adding up to total).
/// `usedCounts` (optional) receives the counts used.
Poly2 resamplePieces(const std::vector<Poly2>& pieces, std::vector<int> counts, int total,
                     std::vector<int>* usedCounts = nullptr);
/// Splits a section into pieces at its corners and at z = 0: wet pieces then dry pieces.
void splitSection(const Section& s, std::vector<Poly2>& wet, std::vector<Poly2>& dry);

struct ShipGrid {
    std::vector<double> x;   ///< stations, aft to forward
    std::vector<Poly2> rows; ///< per station: wetAt(i) + nDry + 1 points (y, z), keel first
    std::vector<int> wet;    ///< wet segments per station; empty = nWet at every station
    /// Per station, the rows where its pieces end (0 first, the waterline and corners between,
    /// the deck edge last); empty = the structured grid (same rows at every station).
    std::vector<std::vector<int>> breaks;
    int nWet = 0, nDry = 0, nDeck = 1;
    /// Panel size of the aft and forward end caps; 0 = the mean station spacing.
    std::array<double, 2> capSize{0.0, 0.0};
    int wetAt(std::size_t i) const { return wet.empty() ? nWet : wet[i]; }
};

/// Resamples a section into grid rows: wet part nWet segments, dry part nDry; `breaks`
/// (optional) receives the rows where the pieces end (ShipGrid::breaks).
Poly2 sectionRows(const Section& s, int nWet, int nDry, const std::vector<int>& wetRef,
                  const std::vector<int>& dryRef, std::vector<int>* breaks = nullptr);
/// Reference piece counts from a representative (midship) section.
void referenceCounts(const Section& s, int nWet, int nDry, std::vector<int>& wetRef,
                     std::vector<int>& dryRef);
/// Panel counts for a ship of length L, wet half-girth gw, dry girth gd, deck half-beam bd.
void shipCounts(int wetPanels, double L, double gw, double gd, double bd, int& nx, int& nw,
                int& ndry, int& ndeck);
/// The closed, mirrored, clipped hull of the grid (see the header comment).
PanelMesh hullFromGrid(const ShipGrid& g, const std::string& name);

/// Throws InputError for grading parameters out of range (naming the parameter).
void checkGrading(const GapGrading& g);
/// Stations from xAft to xFwd (both exact) spaced by the grading's size function along x with
/// the bulk spacing `bulk` far from the zone.
std::vector<double> gradedStations(double xAft, double xFwd, double bulk, const GapGrading& g);
/// True when the grading makes the wet rows of the station at x finer than `bulk`.
bool gradingReaches(const GapGrading& g, double x, double bulk);
/// Rows of section s at station x with the wet part divided by the grading's size function
/// (bulk size: wet girth / nWet; every piece at least one segment; no step larger than the
/// size wanted) and the dry part as sectionRows(). wetCount receives the wet segments.
Poly2 gradedSectionRows(const Section& s, double x, int nWet, int nDry,
                        const std::vector<int>& dryRef, const GapGrading& g, int& wetCount,
                        std::vector<int>& breaks);

/// A ship-like hull from its section function: counts from the midship section xMid and
/// wetPanels, then the grid (graded when grading.panelSize > 0) and hullFromGrid().
PanelMesh shipFromSections(const std::function<Section(double)>& station, double xAft, double xFwd,
                           double xMid, int wetPanels, const std::string& name,
                           const GapGrading& grading = {});

} // namespace davit::detail
