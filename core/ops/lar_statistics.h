#pragma once
// Stage 2 of the launch-and-recovery statistics: for a sea condition (spectrum over absolute ω
// + directional spreading) the RMS of every parameter, configuration, speed and mean heading
// from the KEPT stage-1 transfer functions (lar_transfer.h):
//     m0(U, μ̄) = Σ_j w_j Σ_i q_i S(ω_i) |H(U, μ̄ + θ_j, ω_i)|²,   RMS = √m0,
// (seaway/moments.h; the |ωe|ⁿ factors of velocities and accelerations are already inside H, so
// m0 of H is the m2 or m4 of the displacement, conventions.md) and m2 with |ωe|² for the
// zero-crossing period. Short-crested seas need a heading grid that contains every μ̄ + θ_j
// (e.g. a uniform full-circle grid with the spreading step equal to the heading step);
// otherwise InputError. No hydrodynamics or motions are recomputed here: a new sea state or a
// new statistic costs milliseconds (bench_ops).
//
// PolarGrid output (ops/polar_grid.h) is in the edge units of lar_parameters.h (roll in deg),
// statistic "RMS" or "significant" (= 2 RMS), configuration "alone", "interaction",
// "free_floating" or "difference" (interaction − alone, same statistic and unit), with the
// cell flags of LarStatistics::doubts (ops/cell_flags.h) when they were computed.

#include "ops/cell_flags.h"
#include "ops/lar_parameters.h"
#include "ops/lar_transfer.h"
#include "ops/polar_grid.h"
#include "seaway/moments.h"
#include "seaway/spectrum.h"
#include "seaway/spreading.h"
#include "seaway/statistics.h"

#include <Eigen/Core>

#include <array>
#include <string>
#include <string_view>
#include <vector>

namespace davit {

class OperatorLimits;

/// A sea condition: spectrum, spreading and a name for titles ("upper SS3").
struct SeaCondition {
    std::string name;
    WaveSpectrum spectrum = WaveSpectrum::bretschneider(1.25, 7.5);
    DirectionalSpreading spreading = DirectionalSpreading::longCrested();

    /// e.g. "upper SS3, JONSWAP Hs 1.25 m, Tp 7.5 s, γ 3.3, long-crested"
    std::string describe() const;
};

/// A sea condition from study-file values: spectrum "jonswap" or "bretschneider" (γ used for
/// JONSWAP only), spreadingS = 0 long-crested, > 0 cos^{2s} spreading (CosPower form,
/// seaway/spreading.h) discretised on the step of `headings`, which must then be uniformly
/// spaced (<= 45°) and, for every mean heading to work, cover the full circle. Throws InputError.
SeaCondition makeSeaCondition(std::string name, std::string_view spectrum, double hs, double tp,
                              double gamma, double spreadingS, const std::vector<double>& headings);
/// The step of an ascending, uniformly spaced heading list (rad), 0 when not uniform or < 2.
double uniformHeadingStep(const std::vector<double>& headings);

/// Stage-2 result: RMS (SI, roll in rad) and zero-crossing period per parameter, configuration,
/// speed (rows) and mean heading (columns).
struct LarStatistics {
    std::vector<double> speeds, headings;
    std::string seaState; ///< SeaCondition::describe()
    /// ∫ S dω seen by the ω grid over Hs²/16: < 1 when the grid misses wave energy.
    double waveEnergyCoverage = 0.0;
    std::array<std::array<Eigen::MatrixXd, kLarParameterCount>, kConfigurationCount> rms;
    std::array<std::array<Eigen::MatrixXd, kLarParameterCount>, kConfigurationCount> tz; ///< s
    /// Flags with reasons per cell (ops/cell_flags.h computeCellDoubts); empty grids when not
    /// computed.
    std::array<std::array<CellDoubtGrid, kLarParameterCount>, kConfigurationCount> doubts;

    const Eigen::MatrixXd& rmsOf(Configuration c, LarParameter p) const
    {
        return rms[index(c)][index(p)];
    }
};

/// Stage 2. Throws InputError when a spreading direction is not on the heading grid; logs a
/// warning when the ω grid sees less than 95 % of the wave variance (waveEnergyCoverage).
LarStatistics computeLarStatistics(const LarTransferFunctions& tf, const SeaCondition& sea,
                                   QuadratureRule rule = QuadratureRule::Trapezoid);

/// One polar grid (edge units, `statistic`); limit from `limits` when given (0 if disabled).
PolarGrid larPolarGrid(const LarStatistics& stats, LarParameter p, Configuration c,
                       Statistic statistic, const OperatorLimits* limits = nullptr);
/// interaction − alone; same parameter, unit, statistic, sea state and grid. Limit 0 (none);
/// flags the union of both, notes of both. Throws InputError when the two grids do not match.
PolarGrid differenceGrid(const PolarGrid& interaction, const PolarGrid& alone);
/// All 9 parameters x (alone, interaction, free, difference), parameter-major.
std::vector<PolarGrid> allLarPolarGrids(const LarStatistics& stats, Statistic statistic,
                                        const OperatorLimits* limits = nullptr);

/// Probability that the parameter's amplitude exceeds `levelEdge` (edge unit, e.g. deg for
/// roll) at least once in `duration` s, per cell, from its RMS and Tz by Rice's formula
/// (seaway/statistics.h). PolarGrid statistic "P(exceed)", unit "probability", limit 0.
PolarGrid larExceedanceGrid(const LarStatistics& stats, LarParameter p, Configuration c,
                            double levelEdge, double duration);

/// The response spectrum behind one cell: S_R(ω_i) = Σ_j w_j |H(μ̄ + θ_j, ω_i)|² S(ω_i), SI²·s
/// (roll rad²·s), over the transfer-function ω grid (for the GUI's line charts).
std::vector<double> larResponseSpectrum(const LarTransferFunctions& tf, const SeaCondition& sea,
                                        Configuration c, LarParameter p, int iSpeed, int iHeading);

/// For each heading index and spreading offset, the heading index of μ̄ + θ_j (within 1e-6
/// rad, angles modulo 2π). Throws InputError naming the missing direction.
std::vector<std::vector<int>> spreadingHeadingMap(const std::vector<double>& headings,
                                                  const DirectionalSpreading& spreading);

} // namespace davit
