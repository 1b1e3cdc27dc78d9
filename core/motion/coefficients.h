#pragma once
// Zero-speed hydrodynamic coefficients of a HydroDatabase at any frequency, and wave numbers.
//
// Interpolation (documented contract, used by forward speed where ω_e is not a computed ω):
//   - piecewise linear in ω between neighbouring computed frequencies; frequencies that failed
//     (HydroFrequencyResult::ok == false) are skipped;
//   - below the lowest computed frequency ω₁: A is linear between A(0) (addedMassZero, when the
//     database has it; otherwise A(ω₁) is held) at ω = 0 and A(ω₁); B is quadratic,
//     B(ω₁) (ω/ω₁)²: radiation damping vanishes in the zero-frequency limit, in 3D deep water
//     like ω³ or faster (Haskind: B ∝ ω k |X|²), and the quadratic rule is the lowest order
//     that keeps B/ω -> 0, which the forward-speed terms U² B/ω_e need (forward_speed.h); the
//     radiated elevation per unit motion, (ω²/g) ψ, is quadratic the same way;
//   - above the highest ω_n: A is linear from A(ω_n) towards A(∞) (addedMassInfinity) over
//     [ω_n, 2 ω_n] and equal to A(∞) beyond (held at A(ω_n) without A(∞)); B is held at
//     B(ω_n) ω_n / ω (decaying);
//   - excitation and diffracted elevation are interpolated in ω after removing the phase of the
//     incident wave at the body's reference point (respectively the field point), so that the
//     fast phase rotation e^{-ik(x cos μ + y sin μ)} of an off-centre body is not interpolated
//     linearly; outside the computed range they are held (with the phase restored).
// Every result says whether ω was outside the computed range (`extrapolated`).

#include "hydro/hydro_result.h"

#include <Eigen/Core>

namespace davit {

/// Wavenumber k (rad/m) of ω at water depth `depth` (infinity: deep water k = ω²/g), from
/// ω² = g k tanh(k h) by Newton iteration to 1e-14 relative.
double waveNumber(double omega, double g, double depth);

struct RadiationCoefficients {
    Eigen::MatrixXd addedMass; ///< 6N x 6N
    Eigen::MatrixXd damping;   ///< 6N x 6N
    bool extrapolated = false;
};

/// A(ω), B(ω) at ω >= 0 (rad/s) as documented above. Throws InputError when the database has
/// no successful frequency.
RadiationCoefficients interpolateRadiation(const HydroDatabase& db, double omega);

struct ExcitationCoefficients {
    Eigen::VectorXcd froudeKrylov; ///< 6N, per unit wave amplitude
    Eigen::VectorXcd diffraction;  ///< 6N
    bool extrapolated = false;
};

/// Froude–Krylov and diffraction forces at wave frequency ω > 0 for heading index `heading`.
ExcitationCoefficients interpolateExcitation(const HydroDatabase& db, int heading, double omega);

/// Radiated elevation per unit motion (nPoints x 6N) at ω, linear in ω as for A and B (zero at
/// ω = 0 below the range, held above).
Eigen::MatrixXcd interpolateRadiatedElevation(const HydroDatabase& db, double omega);
/// Diffracted (scattered) elevation per unit wave amplitude at the field points (nPoints),
/// heading index `heading`, wave frequency ω.
Eigen::VectorXcd interpolateDiffractedElevation(const HydroDatabase& db, int heading, double omega);

/// Encounter-frequency scattering of `wave` (hydro_result.h ScatteringSet) at |ω_e| >= 0:
/// potential integrals ∫φ_D n dS (6N) and field potentials (nPoints), linear in |ω_e| between
/// the two rows that bracket it (the K = 0 row db.scatteringZero at ω_e = 0 included; a row
/// within 1e-9 rad/s is used alone; above the top row the top row is held and flagged).
/// found = false when a row needed does not hold the wave (the database was built for other
/// speeds, headings or wave frequencies, or has no scattering at all).
struct ScatteringCoefficients {
    Eigen::VectorXcd potential;
    Eigen::VectorXcd fieldPotential;
    bool found = false;
    bool extrapolated = false;
};
ScatteringCoefficients interpolateScattering(const HydroDatabase& db, const IncidentWave& wave,
                                             double omegaE);

/// Index of `heading` (rad) in db.headings (compared modulo 2π within 1e-6 rad). Throws
/// InputError listing the available headings in degrees when it is not there.
int findHeading(const HydroDatabase& db, double heading);

/// Lowest and highest successfully computed frequency (rad/s).
std::pair<double, double> frequencyRange(const HydroDatabase& db);

} // namespace davit
