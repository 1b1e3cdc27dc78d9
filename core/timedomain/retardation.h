#pragma once
// Retardation (memory) functions of the radiation force for Cummins' equation (Cummins 1962,
// "The impulse response function and ship motions", Schiffstechnik 9; Ogilvie 1964, "Recent
// progress toward the understanding and prediction of ship motions", 5th Symp. Naval Hydrodyn.):
//
//   F_rad(t) = −A∞ ẍ(t) − ∫₀^t K(t − τ) ẋ(τ) dτ,   K_ij(t) = (2/π) ∫₀^∞ B_ij(ω) cos(ωt) dω,
//   Ogilvie:  A(ω) = A∞ − (1/ω) ∫₀^∞ K(t) sin(ωt) dt,    B(ω) = ∫₀^∞ K(t) cos(ωt) dt,
//   i.e. K(iω) := ∫₀^∞ K(t) e^{−iωt} dt = B(ω) + iω (A(ω) − A∞)   (e^{iωt}, hydro_result.h).
// Modes 6N x 6N as in the database (6 per body about its reference point, study axes); SI.
//
// B(ω) between the computed frequencies (a RadiationTable: the database's successful
// frequencies, or at speed the encounter-frequency grid of the forward-speed model) is the
// piecewise-linear interpolant, with B(0) = 0 (radiation damping vanishes at ω -> 0). The cosine
// transform of that interpolant is computed EXACTLY (filon.h), so K has no aliasing error.
// Tail beyond the last frequency ω_n, up to ω_c = 10 ω_n (beyond: dropped), piecewise linear
// on steps of the last grid spacing (at most 400 pieces): B_ij(ω) = B_ij(ω_n) (ω_n/ω)^p_ij.
//   With A∞ known (the panel method's ω -> ∞ solution), p_ij is chosen so that Ogilvie's A_ij
//   at ω_n equals the table's A_ij(ω_n): the ω -> ∞ limit says how much damping lies beyond the
//   grid (Kramers-Kronig: A(ω) − A∞ = (2/π) PV ∫ B(ν)/(ν² − ω²) dν). When no p in [1.05, 40]
//   does (B_ij changes sign beyond the grid, typical of couplings), the two-term tail
//   B_ij(ω_n)[(1 + c)(ω_n/ω)^p − c (ω_n/ω)^{p+2}] with the log-slope p and c from the same
//   condition is used (a warning for diagonal terms). The check at the other frequencies stays
//   a genuine test of the data.
//   Without A∞, and for pairs with negligible B(ω_n): p_ij = ½(p_i + p_j), p_i = −d ln B_ii /
//   d ln ω least-squares over the last `tailPoints` frequencies, limited to
//   [tailExponentMin, tailExponentMax] (a warning when limited or when B_ii <= 0 there).
//
// Truncation ("the memory of the database must be long enough"): K is sampled at t_k = k Δt
// up to the resolution time T_res = 2π/Δω (Δω = median spacing of the grid: beyond T_res the
// transform of the interpolant is dominated by its kinks, not by the data). The truncation time
// T_K is the earliest t after which every diagonal |K_ii(s)| stays below
// `decayTolerance` (default 1e-4) × max_s |K_ii(s)| up to T_res; K(t > T_K) = 0. (1e-2 is
// too crude: the low-frequency A(ω) depends on the first moment ∫ t K(t) dt of the tail; it
// cost 7 % of the hemisphere's A33(0.05 rad/s), 1e-3 still 1.8 %, 1e-4 0.3 %.) T_K matters only
// for K(t) itself and the Ogilvie check: the simulation's memory is the state-space fit of
// K(iω), which has no truncation. When K_ii has not decayed by
// T_res, T_K = T_res and a warning asks for a finer frequency grid.
//
// A∞: the table's addedMassInfinity (the panel method's ω -> ∞ solution) when present; else the
// Ogilvie relation averaged over the grid, A∞ = mean_ω [A(ω) + (1/ω) ∫₀^{T_K} K sin ωt dt].
//
// Errors: InputError for fewer than 3 frequencies, non-ascending or non-positive ω, matrices of
// the wrong size, NaN/Inf in A or B, or bad options.

#include "hydro/hydro_result.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace davit {

/// A(ω), B(ω) on a grid of frequencies (rad/s, ascending, > 0) and A∞ (empty = unknown).
struct RadiationTable {
    std::vector<double> omegas;
    std::vector<Eigen::MatrixXd> addedMass; ///< nModes x nModes per frequency
    std::vector<Eigen::MatrixXd> damping;
    Eigen::MatrixXd addedMassInfinity; ///< empty when not known
    int nModes() const { return omegas.empty() ? 0 : static_cast<int>(damping.front().rows()); }
    /// Throws InputError when the table is malformed (see the header comment).
    void validate() const;
};

/// The successful frequencies of a database with their A, B and the database's A(∞).
RadiationTable radiationTable(const HydroDatabase& db);

struct RetardationOptions {
    double timeStep = 0.0;        ///< s; 0 = π/(10 ω_n) (20 samples per shortest period)
    double decayTolerance = 1e-4; ///< truncation level relative to max |K_ii|
    double maxTime = 0.0;         ///< s; 0 = T_res; otherwise min(maxTime, T_res)
    int tailPoints = 3;
    double tailExponentMin = 1.5;
    double tailExponentMax = 30.0;
};

struct RetardationFunctions {
    double timeStep = 0.0;               ///< s
    std::vector<Eigen::MatrixXd> kernel; ///< K(k Δt), k = 0 .. n−1, up to T_K
    Eigen::MatrixXd addedMassInfinity;
    bool addedMassInfinityFromTable = false; ///< false: estimated by Ogilvie
    double truncationTime = 0.0;             ///< T_K, s
    double resolutionTime = 0.0;             ///< T_res = 2π/Δω, s
    Eigen::MatrixXd tailExponent;            ///< p_ij
    Eigen::MatrixXd tailCorrection;          ///< c_ij of the two-term tail (0: one power)
    RadiationTable table;                    ///< the input, kept for checks and fits
    std::vector<std::string> warnings;

    int nModes() const { return static_cast<int>(addedMassInfinity.rows()); }
    int nSamples() const { return static_cast<int>(kernel.size()); }
    /// K(t) by linear interpolation of the samples, 0 beyond T_K.
    Eigen::MatrixXd at(double t) const;
};

RetardationFunctions computeRetardation(const RadiationTable& table,
                                        const RetardationOptions& options = {});

/// Ogilvie's A(ω) = A∞ − (1/ω) ∫₀^{T_K} K(t) sin(ωt) dt and B(ω) = ∫₀^{T_K} K(t) cos(ωt) dt,
/// with K piecewise linear between its samples (exact Filon weights), ω > 0.
Eigen::MatrixXd ogilvieAddedMass(const RetardationFunctions& k, double omega);
Eigen::MatrixXd ogilvieDamping(const RetardationFunctions& k, double omega);

/// Damping B_ij(ω) of the table's model: the linear interpolant, 0 at ω = 0, and the tail.
double tableDamping(const RetardationFunctions& k, int i, int j, double omega);

} // namespace davit
