#pragma once
// State-space (rational) approximation of the radiation memory, so that the convolution of
// Cummins' equation costs O(states) per time step instead of O(memory length):
//
//   K_ij(s) ≈ Σ_k r_k / (s − p_k),   K_ij(t) ≈ Σ_k r_k e^{p_k t}   (Re p_k < 0),
//   μ_i(t) = ∫₀^t K_ij(t − τ) ẋ_j(τ) dτ = Σ_k Re* r_k z_k(t),   ż_k = p_k z_k + ẋ_j.
//
// Complex poles come in conjugate pairs and are stored once (Im p > 0), the pair contributing
// 2 Re(r z); real poles have real residues and contribute r z. Strictly proper (K(iω) ~
// K(0)/(iω) at high ω, no direct term) and fitted with the zero-frequency point K(0) = 0
// (VectorFitOptions::zeroAtOrigin; the forward-speed memory has a finite K(0) and is fitted
// without it).
//
// Identification in the frequency domain (Perez & Fossen 2008, "Time- vs. frequency-domain
// identification of parametric radiation force models for marine structures at zero speed",
// MIC 29(1)) from the data K(iω) = B(ω) + iω (A(ω) − A∞) on the table's grid, by vector fitting
// (Gustavsen & Semlyen 1999, "Rational approximation of frequency domain responses by vector
// fitting", IEEE Trans. Power Delivery 14(3)): starting poles −β/100 ± iβ spread over the grid,
// pole relocation by the zeros of σ(s) (eigenvalues of A − b c̃ᵀ), unstable poles flipped to
// the left half plane, then the residues by linear least squares. The order (2, 4, ..., max) is
// the lowest whose fit error, RMS_ω |K_fit − K| / max_ω |K|, is below the tolerance (else the
// order of the smallest error, with a warning).
//
// One fit per mode pair (i, j) whose max_ω |K_ij| exceeds `pairThreshold` × √(max|K_ii|
// max|K_jj|); the other pairs are zero (symmetry, decoupled bodies).

#include "timedomain/retardation.h"

#include <Eigen/Core>

#include <complex>
#include <string>
#include <vector>

namespace davit {

struct RationalKernel {
    std::vector<std::complex<double>> poles;           ///< rad/s, Re < 0; complex ones with Im > 0
    std::vector<std::complex<double>> residues;        ///< same unit as K(t) (N/m per s ...)
    double fitError = 0.0;                             ///< relative RMS error over the data
    int order() const;                                 ///< real states: real poles + 2 per pair
    std::complex<double> evaluate(double omega) const; ///< K(iω)
    double impulse(double t) const;                    ///< K(t), t >= 0
};

struct VectorFitOptions {
    int minOrder = 2;
    int maxOrder = 20;
    double tolerance = 0.01; ///< target relative RMS error
    int iterations = 30;     ///< pole relocations per order
    /// Fit with the point K(0) = 0 (zero speed: B(0) = 0 and ω (A − A∞) -> 0). False for the
    /// forward-speed memory, whose K(0) is finite (study/study_simulation.h).
    bool zeroAtOrigin = true;
};

/// Fits K(iω) = values at omegas (> 0, ascending, >= 3) as above. Throws InputError on bad
/// input, NumericalError when the least squares cannot be solved.
RationalKernel fitRationalKernel(const std::vector<double>& omegas,
                                 const std::vector<std::complex<double>>& values,
                                 const VectorFitOptions& options = {});

struct MemoryEntry {
    int row = 0, col = 0; ///< force mode i driven by velocity mode j
    RationalKernel kernel;
};

struct StateSpaceOptions {
    VectorFitOptions fit;
    double pairThreshold = 1e-3;
};

struct RadiationStateSpace {
    int nModes = 0;
    Eigen::MatrixXd addedMassInfinity;
    std::vector<MemoryEntry> entries;
    std::vector<std::string> warnings;
    int nComplexStates() const; ///< one per stored pole
    double maxPoleMagnitude() const;
    double maxFitError() const;
};

/// The fit of every relevant pair of the table with A∞ = `addedMassInfinity`.
RadiationStateSpace fitRadiationStateSpace(const RadiationTable& table,
                                           const Eigen::MatrixXd& addedMassInfinity,
                                           const StateSpaceOptions& options = {});

} // namespace davit
