#pragma once
// A realisation of an irregular sea from a spectrum, seen from a ship moving at speed U
// (conventions.md: η = a cos(ω_e t − k(x cos μ + y sin μ) + ε) in the study frame that moves
// with the ship, ω_e = ω − k U cos μ, μ the direction the waves travel from the ship's +x axis
// counter-clockwise, deep water k = ω²/g or finite depth by the dispersion relation).
//
// Components: for each direction j of the spreading (long-crested: one; short-crested: the
// cos^2s offsets θ_j of seaway/spreading.h, weights w_j) and each of `nFrequencies` equal bins
// of [ω_min, ω_max]: amplitude a = sqrt(2 w_j ∫_bin S(ω) dω) (Simpson on 8 sub-intervals), so
// that Σ a²/2 = the wave variance in the band exactly; frequency either uniformly random in
// the bin (default: the record has no repeat period; with fixed frequencies it would repeat
// after 2π/Δω) or the bin centre (repeat period 2π/Δω, reported by repeatPeriod()); phase ε
// uniform in [0, 2π). Every direction draws its own frequencies and phases. Random numbers come
// from std::mt19937_64(seed) mapped to [0, 1) by its top 53 bits, so a seed gives the same sea
// on every platform.
// Band: ω_min, ω_max as given (e.g. the database's range, so that the time domain sees what the
// frequency domain integrates), or, when 0, the 0.1 % and 99.9 % points of the cumulative
// spectrum.
// Any linear response with transfer function H(ω, μ) (per unit wave amplitude, phase relative
// to the elevation at the study origin) is realised as Σ Re{H(ω_c, μ_c) a_c e^{i(ω_e,c t + ε_c)}};
// for ω_e < 0 (following seas) this is the same real signal as with |ω_e| and H̄.

#include "base/feedback.h"
#include "base/units.h"
#include "seaway/spectrum.h"
#include "seaway/spreading.h"

#include <Eigen/Core>

#include <complex>
#include <cstdint>
#include <functional>
#include <limits>
#include <vector>

namespace davit {

struct WaveComponent {
    double omega = 0.0;      ///< wave frequency ω, rad/s
    double omegaE = 0.0;     ///< encounter frequency, rad/s (signed)
    double heading = 0.0;    ///< μ, rad
    double wavenumber = 0.0; ///< k, rad/m
    double amplitude = 0.0;  ///< a, m
    double phase = 0.0;      ///< ε, rad
};

struct IrregularSeaOptions {
    double meanHeading = kPi; ///< μ̄, rad (default head seas)
    double speed = 0.0;       ///< U, m/s
    DirectionalSpreading spreading = DirectionalSpreading::longCrested();
    int nFrequencies = 200; ///< per direction
    double omegaMin = 0.0;  ///< rad/s; 0 = 0.1 % point of the spectrum
    double omegaMax = 0.0;  ///< rad/s; 0 = 99.9 % point
    bool randomFrequencies = true;
    std::uint64_t seed = 1;
    double g = 9.80665;
    double depth = std::numeric_limits<double>::infinity();
};

class IrregularSea {
public:
    /// Throws InputError for bad options (nFrequencies < 1, ω_min >= ω_max, ...).
    IrregularSea(const WaveSpectrum& spectrum, const IrregularSeaOptions& options);

    const std::vector<WaveComponent>& components() const { return m_components; }
    const IrregularSeaOptions& options() const { return m_options; }
    /// Σ a²/2, m² (the elevation variance of the realisation).
    double variance() const;
    /// +∞ for random frequencies, 2π/Δω for bin centres, s.
    double repeatPeriod() const;
    /// η at time t at the ship-frame point (x, y), m.
    double elevation(double t, double x = 0.0, double y = 0.0) const;

    /// Per-unit-amplitude transfer functions of the elevation at ship-frame points: one row
    /// per point, one column per component, e^{−ik(x cos μ + y sin μ)}.
    Eigen::MatrixXcd elevationTransfer(const std::vector<Eigen::Vector2d>& points) const;

    /// Realises rows × n samples Σ_c Re{H(r, c) a_c e^{i(ω_e,c t_k + ε_c)}}, t_k = t0 + k Δt
    /// (H: rows x components). Blocked matrix products; phasors by recurrence, re-anchored
    /// every 256 samples. Honours cancellation.
    Eigen::MatrixXd realise(const Eigen::MatrixXcd& transfer, double t0, double dt, int n,
                            Feedback& feedback) const;

private:
    IrregularSeaOptions m_options;
    std::vector<WaveComponent> m_components;
    double m_binWidth = 0.0;
};

/// Excitation per unit wave amplitude at wave frequency ω and heading μ (6N complex, N and N m
/// per m, phase relative to the elevation at the study origin, conventions.md). At zero speed
/// e.g. the database's Froude–Krylov + diffraction (motion/coefficients.h interpolateExcitation);
/// at speed the forward-speed model's force RAO at (U, ω, μ).
using ForceRao = std::function<Eigen::VectorXcd(double omega, double heading)>;

/// The transfer matrix (6N x components) of `rao` at every component.
Eigen::MatrixXcd forceTransfer(const IrregularSea& sea, const ForceRao& rao, int nModes);

} // namespace davit
