#pragma once
// Flags on the cells of the polar grids: which results deserve doubt, and why (issue 17).
// Every (configuration, parameter, speed, mean heading) cell gets a set of CellFlag bits with
// the numbers behind each, from the kept transfer functions, the sea and the per-frequency
// motion flags the study pipeline records (MotionFlag: motion/motion_system.h MotionSolution
// flags plus the gap band). Shares are fractions of the cell's m0 over the ω grid (the same
// trapezoid quadrature and directional spreading as lar_statistics.h):
//   share_F = Σ_j w_j Σ_i q_i S(ω_i) |H_ij|² [motion cell (i, j) has F] / m0.
//
// The flags and their thresholds:
//   omega_e_above_grid       ω_e above the highest solved frequency (coefficients held at the
//                            top row: extrapolated) for more than kShareThreshold (5 %) of m0;
//   omega_e_below_grid       |ω_e| between 0 and the first solved frequency (interpolated to
//                            the ω -> 0 limits) for more than 5 % of m0;
//   wave_frequency_diffraction  the encounter-frequency scattering was missing and the
//                            zero-speed diffraction at ω served instead, > 5 % of m0;
//   restraint_governed       sway or yaw of a vessel the parameter depends on held more by its own
//                            external restraints (external_stiffness: autopilot, helm — springs
//                            that stand for control, not hydrodynamics) than by its inertia
//                            ω_e² (M + A), > 5 % of m0 (the ω_e -> 0 regime of issue 16; the
//                            boat's alongside lines are the modelled physics of lying alongside
//                            and do not count);
//   gap_resonance            more than kGapDominance (50 %) of m0 at frequencies where the
//                            pair's gap surface amplitude exceeds kGapAmplification = 2 per unit
//                            wave: the largest a fully reflecting wall gives (standing wave);
//                            more is the potential-flow gap resonance (interaction only);
//   froude_above_range       a vessel the parameter depends on runs at Fn = U/√(gL) above
//                            kMaxValidFroudeNumber (motion/forward_speed.h, 0.4); with
//                            interaction every parameter depends on both vessels here (the
//                            coupled solution carries each hull's speed terms into the other's
//                            motions: the frigate's roll at 9 kn follows the RHIB's pitch);
//   large_roll               the significant roll amplitude 2σ of a vessel the parameter
//                            depends on exceeds that vessel's linear-roll limit (rollLimit*:
//                            the heel at which its GZ curve departs 10 % from GM·φ, study
//                            pipeline; Rawson & Tupper §4 for the wall-sided form);
//   truncated_spectrum       the response spectrum's part beyond the top of the ω grid is more
//                            than kShareThreshold (5 %) of the whole. Estimate, from a coarse
//                            extension of the grid: the pipeline also solves the motions at the
//                            probe frequencies ω_N (1 + k/4), k = 1..8 (tailProbeFrequencies; a
//                            resonance just above the grid shows there), the direction-summed
//                            S |H|² is integrated by the trapezoid rule over ω_N and the probes,
//                            and beyond the last probe (3 ω_N) to 6 ω_N |H|² is extrapolated with
//                            its power-law trend there (least squares of log |H|² on log ω over
//                            the last three frequencies; exponent clamped to [−12, 4], 4 being
//                            the growth of a velocity with |ω_e| ∝ ω² in head seas) times S(ω)
//                            (Simpson's rule in ln ω, 400 intervals; beyond 6 ω_N an ω⁻⁵
//                            spectrum tail holds < 0.1 % of its energy above ω_N). Without probes
//                            the trend of the grid's last three frequencies is used from ω_N;
//   statically_unstable      the configuration's equations of motion are statically unstable at
//                            the cell's speed (motion/static_stability.h: a real negative
//                            eigenvalue of (M + A(0))⁻¹ C(U), C(U) with the radiation's Munk
//                            moments and the lift stiffness; e.g. the ship's Munk yaw moment
//                            beyond its autopilot spring) and the instability reaches a vessel
//                            the parameter depends on (CellFlagInputs::instability): the
//                            frequency-domain response is the steady state of a vessel that
//                            would diverge from it; the time domain refuses such a cell.
// Which vessels a parameter depends on: crane tip (1, 2) and ship roll the ship; boat
// acceleration and roll the boat; the relative motions (4-7) both.

#include "ops/lar_parameters.h"

#include <array>
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

namespace davit {

struct LarTransferFunctions;
struct LarStatistics;
struct SeaCondition;
class WaveSpectrum;

/// Doubts about the motions of one (speed, heading, ω) cell, as recorded by the pipeline.
struct MotionFlag {
    static constexpr std::uint8_t Extrapolated = 1;             ///< ω_e above the grid
    static constexpr std::uint8_t BelowGrid = 2;                ///< 0 < |ω_e| < first ω
    static constexpr std::uint8_t WaveFrequencyDiffraction = 4; ///< no ω_e scattering
    /// The ship's (body 0) sway or yaw held by its external restraints more than by inertia.
    static constexpr std::uint8_t RestraintGoverned = 8;
    static constexpr std::uint8_t GapResonant = 16; ///< pair's gap surface > kGapAmplification
    /// The same for the boat (body 1).
    static constexpr std::uint8_t RestraintGovernedBoat = 32;
};

enum class CellFlag : std::uint16_t {
    OmegaEAboveGrid = 1 << 0,
    OmegaEBelowGrid = 1 << 1,
    WaveFrequencyDiffraction = 1 << 2,
    RestraintGoverned = 1 << 3,
    GapResonance = 1 << 4,
    FroudeAboveRange = 1 << 5,
    LargeRoll = 1 << 6,
    TruncatedSpectrum = 1 << 7,
    StaticallyUnstable = 1 << 8,
};
inline constexpr int kCellFlagCount = 9;

inline constexpr double kShareThreshold = 0.05;
inline constexpr double kGapDominance = 0.5;
inline constexpr double kGapAmplification = 2.0;

struct CellFlagInfo {
    CellFlag flag;
    const char* name;    ///< e.g. "truncated_spectrum" (CSV, summary.json)
    const char* meaning; ///< one line for legends
};
/// All flags in bit order.
const std::array<CellFlagInfo, kCellFlagCount>& cellFlagInfos();

/// A static instability of one configuration at one speed (motion/static_stability.h).
struct SpeedInstability {
    /// Whose motions it reaches: bit 0 the ship's, bit 1 the boat's (0: stable). In a coupled
    /// configuration an unstable vessel drags the one tied to it (study_motions.h).
    std::uint8_t reaches = 0;
    double eigenvalue = 0.0; ///< the negative eigenvalue, 1/s² (0 when stable)
};

/// Per-vessel inputs of the flags.
struct CellFlagInputs {
    std::vector<double> shipFroude, boatFroude;                     ///< per speed of the grid
    double shipRollLimit = std::numeric_limits<double>::infinity(); ///< rad, amplitude
    double boatRollLimit = std::numeric_limits<double>::infinity(); ///< rad, amplitude
    /// Per configuration (Configuration order) and speed of the grid; an empty vector: stable
    /// (not checked).
    std::array<std::vector<SpeedInstability>, kConfigurationCount> instability;
};

/// One polar cell: its flags and the numbers behind them.
struct CellDoubt {
    std::uint16_t flags = 0;
    double shareAboveGrid = 0.0, shareBelowGrid = 0.0, shareWaveFrequencyDiffraction = 0.0;
    double shareRestraint = 0.0, shareGapBand = 0.0;
    double truncatedShare = 0.0; ///< estimated m0 beyond the grid / total m0
    double froude = 0.0;         ///< largest Fn of the parameter's vessels
    /// rad: the 2σ roll amplitude of the parameter's vessel nearest (or beyond) its limit
    double rollAmplitude = 0.0;
    double rollLimit = std::numeric_limits<double>::infinity(); ///< rad, that vessel's limit
    double staticEigenvalue = 0.0; ///< 1/s², < 0 when statically unstable (else 0)
    bool has(CellFlag f) const { return (flags & static_cast<std::uint16_t>(f)) != 0; }
};

/// nSpeeds x nHeadings cells, row-major by speed: cells[s * nHeadings + h].
struct CellDoubtGrid {
    int nSpeeds = 0, nHeadings = 0;
    std::vector<CellDoubt> cells;
    const CellDoubt& at(int s, int h) const
    {
        return cells[static_cast<std::size_t>(s) * nHeadings + h];
    }
    CellDoubt& at(int s, int h) { return cells[static_cast<std::size_t>(s) * nHeadings + h]; }
    /// Number of cells with at least one flag.
    int flaggedCount() const;
};

/// Flags of every configuration and parameter (indexed [configuration][parameter]), from the
/// transfer functions (with their motionFlags), their statistics and the sea. Throws
/// InputError when the inputs do not match the grids.
std::array<std::array<CellDoubtGrid, kLarParameterCount>, kConfigurationCount>
computeCellDoubts(const LarTransferFunctions& tf, const LarStatistics& statistics,
                  const SeaCondition& sea, const CellFlagInputs& inputs,
                  const LarTransferFunctions* probes = nullptr);

/// The probe frequencies above a grid's top ω_N (rad/s): ω_N (1 + k/4), k = 1..8.
std::vector<double> tailProbeFrequencies(double omegaTop);

/// The part of m0 beyond the top of the ω grid for one cell (see the header): absH2 the
/// direction-summed |H|² on the grid, probeAbsH2 the same at probeOmegas (empty: the trend of
/// the grid); returns the estimated tail integral (same unit as m0).
double truncatedTail(const std::vector<double>& omegas, const std::vector<double>& absH2,
                     const WaveSpectrum& spectrum, const std::vector<double>& probeOmegas = {},
                     const std::vector<double>& probeAbsH2 = {});

/// Short names of the set flags joined by ';' ("" when none), e.g. for a CSV column.
std::string cellFlagNames(std::uint16_t flags);
/// The bits of a ';'-joined list of names (cellFlagNames' inverse); throws InputError naming
/// an unknown name and listing the valid ones.
std::uint16_t cellFlagsFromNames(std::string_view names);
/// One reason per set flag with its numbers, e.g. "ω_e above the solved grid for 12 % of m0".
std::vector<std::string> cellDoubtReasons(const CellDoubt& doubt);

} // namespace davit
