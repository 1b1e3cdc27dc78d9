#include "motion/motion_system.h"

#include "base/error.h"
#include "base/units.h"
#include "motion/coefficients.h"
#include "motion/forward_speed.h"
#include "motion/rigid_body.h"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace davit {

using cd = std::complex<double>;

void MotionSystem::validate() const
{
    DAVIT_REQUIRE(hydro != nullptr, "the motion system has no hydrodynamic database");
    DAVIT_REQUIRE(static_cast<int>(bodies.size()) == hydro->nBodies(),
                  "the motion system needs one body per database body",
                  std::to_string(bodies.size()) + " bodies",
                  std::to_string(hydro->nBodies()) + " in the database");
    const int n = nModes();
    DAVIT_REQUIRE(couplingStiffness.size() == 0 ||
                      (couplingStiffness.rows() == n && couplingStiffness.cols() == n),
                  "coupling stiffness must be 6N x 6N", std::to_string(couplingStiffness.rows()),
                  std::to_string(n));
    DAVIT_REQUIRE(couplingDamping.size() == 0 ||
                      (couplingDamping.rows() == n && couplingDamping.cols() == n),
                  "coupling damping must be 6N x 6N", std::to_string(couplingDamping.rows()),
                  std::to_string(n));
}

namespace {

/// The wave whose scattering serves the cell (forward_speed.h: ω_e < 0 uses the conjugate
/// problem of the opposite wave).
IncidentWave scatteringWave(double mu, double omega, double omegaE)
{
    return omegaE >= 0.0 ? IncidentWave{mu, omega} : IncidentWave{oppositeDirection(mu), omega};
}

/// True when the database holds encounter-frequency scattering sets (it was built with a
/// scattering plan).
bool holdsScattering(const HydroDatabase& db)
{
    if (db.scatteringZero.nWaves() > 0)
        return true;
    return std::any_of(db.frequencies.begin(), db.frequencies.end(),
                       [](const HydroFrequencyResult& f) { return f.scattering.nWaves() > 0; });
}

/// The error for a wave outside the database's scattering plan: names the cell and the wave
/// frequencies the database holds for that direction.
[[noreturn]] void throwOutsidePlan(const HydroDatabase& db, double mu, const IncidentWave& wave,
                                   double speed, double omegaE)
{
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    auto scan = [&](const ScatteringSet& set) {
        for (const IncidentWave& w : set.waves)
            if (std::abs(std::remainder(w.direction - wave.direction, 2.0 * kPi)) < 1e-6) {
                lo = std::min(lo, w.omega);
                hi = std::max(hi, w.omega);
            }
    };
    scan(db.scatteringZero);
    for (const HydroFrequencyResult& f : db.frequencies)
        scan(f.scattering);
    char value[240], held[240];
    std::snprintf(value, sizeof value,
                  "wave frequency ω = %.6g rad/s, μ = %.6g° at %.4g kn (ω_e = %.4g rad/s: "
                  "scattering of the wave μ = %.6g°)",
                  wave.omega, radToDeg(mu), msToKnots(speed), omegaE, radToDeg(wave.direction));
    if (hi >= lo)
        std::snprintf(held, sizeof held,
                      "the database's scattering plan: waves of μ = %.6g° with ω in %.4g-%.4g "
                      "rad/s at the rows bracketing their encounter frequencies",
                      radToDeg(wave.direction), lo, hi);
    else
        std::snprintf(held, sizeof held,
                      "the database's scattering plan holds no wave of μ = %.6g°",
                      radToDeg(wave.direction));
    throw InputError("the wave is outside the hydrodynamic database's encounter-frequency "
                     "scattering plan (the zero-speed diffraction at ω would serve silently)",
                     value, held,
                     "solve at a wave frequency, heading and speed of the study (or command) "
                     "the database was built for, or rebuild it with this one in its ranges "
                     "(davit-cli db build, run)");
}

} // namespace

MotionEquations assembleMotions(const MotionSystem& sys, double speed, int heading, double omega)
{
    sys.validate();
    const HydroDatabase& db = *sys.hydro;
    DAVIT_REQUIRE(omega > 0.0 && std::isfinite(omega), "wave frequency must be > 0 rad/s",
                  std::to_string(omega));
    DAVIT_REQUIRE(std::isfinite(speed), "ship speed must be finite", std::to_string(speed));
    const int n = sys.nModes();
    const double mu = db.headings.at(static_cast<std::size_t>(heading));
    const double k = waveNumber(omega, db.g, db.depth);
    MotionEquations eq;
    eq.omegaE = encounterFrequency(omega, k, speed, mu);
    const double w = std::abs(eq.omegaE);
    const double u = sys.speedCorrections ? speed : 0.0; // speed in the pressure and m-terms

    const RadiationCoefficients rad = interpolateRadiation(db, w);
    const ExcitationCoefficients exc = interpolateExcitation(db, heading, omega);
    const bool zeroBelow = db.addedMassZero.size() == rad.addedMass.size();
    eq.belowGrid = w < frequencyRange(db).first;
    eq.extrapolated = exc.extrapolated || (rad.extrapolated && !(eq.belowGrid && zeroBelow));
    eq.addedMass = rad.addedMass;
    eq.damping = rad.damping;
    eq.radiationImpedance = radiationImpedance(rad.addedMass, rad.damping, w, u);

    // Diffraction: the encounter-frequency scattering of the true incident wave when the
    // database holds it; otherwise the zero-speed diffraction at ω₀ under the same operator.
    const ScatteringCoefficients sc =
        interpolateScattering(db, scatteringWave(mu, omega, eq.omegaE), w);
    Eigen::VectorXcd diffraction;
    if (sc.found) {
        const Eigen::VectorXcd p =
            eq.omegaE >= 0.0 ? sc.potential : Eigen::VectorXcd(-sc.potential.conjugate());
        diffraction = scatteringForce(p, eq.omegaE, u, db.rho);
        eq.encounterScattering = true;
        eq.extrapolated = eq.extrapolated || sc.extrapolated;
    } else if (speed == 0.0) {
        diffraction = exc.diffraction;
    } else {
        if (!sys.allowWaveFrequencyDiffraction && holdsScattering(db))
            throwOutsidePlan(db, mu, scatteringWave(mu, omega, eq.omegaE), speed, eq.omegaE);
        diffraction = waveFrequencyDiffraction(exc.diffraction, omega, eq.omegaE, u, db.rho);
    }
    eq.force = exc.froudeKrylov + diffraction;

    eq.mass = Eigen::MatrixXd::Zero(n, n);
    eq.stiffness = Eigen::MatrixXd::Zero(n, n);
    Eigen::MatrixXd extra = Eigen::MatrixXd::Zero(n, n); // viscous, external, coupling damping
    for (int b = 0; b < static_cast<int>(sys.bodies.size()); ++b) {
        const MotionBody& body = sys.bodies[static_cast<std::size_t>(b)];
        eq.mass.block<6, 6>(6 * b, 6 * b) = body.mass;
        eq.stiffness.block<6, 6>(6 * b, 6 * b) =
            body.stiffness + body.externalStiffness + speed * speed * body.liftStiffness;
        extra.block<6, 6>(6 * b, 6 * b) = body.externalDamping;
        if (body.viscousDamping)
            extra.block<6, 6>(6 * b, 6 * b) +=
                body.viscousDamping(speed, w, body.rollVelocityAmplitude);
    }
    if (sys.couplingStiffness.size())
        eq.stiffness += sys.couplingStiffness;
    if (sys.couplingDamping.size())
        extra += sys.couplingDamping;
    eq.damping += extra;
    eq.dynamic = (-w * w * eq.mass + eq.stiffness).cast<cd>() + eq.radiationImpedance +
                 cd(0.0, w) * extra.cast<cd>();
    if (w > 0.0) { // effective speed-corrected A and B for inspection
        eq.addedMass = -eq.radiationImpedance.real() / (w * w);
        eq.damping = eq.radiationImpedance.imag() / w + extra;
    }
    return eq;
}

MotionSolution solveMotions(const MotionSystem& sys, double speed, int heading, double omega)
{
    MotionEquations eq = assembleMotions(sys, speed, heading, omega);
    const double w = std::abs(eq.omegaE);
    const bool following = eq.omegaE < 0.0;
    const Eigen::VectorXcd rhs = following ? Eigen::VectorXcd(eq.force.conjugate()) : eq.force;
    Eigen::PartialPivLU<Eigen::MatrixXcd> lu(eq.dynamic);
    MotionSolution s;
    s.speed = speed;
    s.heading = sys.hydro->headings[static_cast<std::size_t>(heading)];
    s.omega = omega;
    s.omegaE = eq.omegaE;
    s.extrapolated = eq.extrapolated;
    s.belowGrid = eq.belowGrid;
    s.encounterScattering = eq.encounterScattering;
    // A free mode without restoring (surge, sway, yaw) at ω_e -> 0 makes the matrix singular:
    // check the conditioning rather than trusting the LU.
    const double rcond = lu.rcond();
    if (!(rcond > 1e-14)) {
        char buf[160];
        std::snprintf(buf, sizeof buf,
                      "ω = %.6g rad/s, ω_e = %.3g rad/s, reciprocal condition %.2g", omega,
                      eq.omegaE, rcond);
        throw NumericalError("the equations of motion are singular", buf, "> 1e-14",
                             "modes without restoring (surge, sway, yaw) need the restraints of "
                             "the vessel file (external_stiffness, alongside_stiffness) near "
                             "ω_e = 0 (following seas at the wave speed)");
    }
    s.xi = lu.solve(rhs);
    if (following)
        s.xi = s.xi.conjugate();
    if (!s.xi.allFinite())
        throw NumericalError("the motion solution is not finite",
                             "ω = " + std::to_string(omega) + " rad/s");
    // Restraint-governed, per body: its own external stiffness (autopilot, helm) in sway or yaw
    // exceeds the inertia ω_e² (M + A) of that mode. The coupling (lines) is left out.
    for (int b = 0; b < static_cast<int>(sys.bodies.size()) && b < 32; ++b)
        for (int j : {1, 5}) {
            const int i = 6 * b + j;
            const double restraint =
                sys.bodies[static_cast<std::size_t>(b)].externalStiffness(j, j);
            if (std::abs(restraint) > w * w * std::abs(eq.mass(i, i) + eq.addedMass(i, i)))
                s.restraintGoverned |= std::uint32_t{1} << b;
        }
    return s;
}

RaoTable computeRaos(const MotionSystem& sys, const std::vector<double>& speeds,
                     const std::vector<double>& headings, const std::vector<double>& omegas,
                     Feedback& feedback)
{
    sys.validate();
    RaoTable t;
    t.speeds = speeds;
    t.omegas = omegas;
    std::vector<int> hIndex;
    for (double h : headings) {
        hIndex.push_back(findHeading(*sys.hydro, h));
        t.headings.push_back(sys.hydro->headings[static_cast<std::size_t>(hIndex.back())]);
    }
    std::vector<std::string> names;
    std::vector<double> lengths;
    for (const MotionBody& b : sys.bodies) {
        names.push_back(b.name);
        lengths.push_back(b.length);
    }
    for (double u : speeds)
        for (const std::string& w : speedWarnings(names, lengths, u, sys.hydro->g))
            t.warnings.push_back(w);
    const std::size_t total = speeds.size() * headings.size();
    std::size_t done = 0;
    t.solutions.reserve(total * omegas.size());
    for (double u : speeds) {
        for (int h : hIndex) {
            feedback.checkCancelled();
            for (double w : omegas) {
                t.solutions.push_back(solveMotions(sys, u, h, w));
                t.nExtrapolated += t.solutions.back().extrapolated;
            }
            feedback.progress(static_cast<double>(++done) / static_cast<double>(total));
        }
    }
    if (t.nExtrapolated > 0)
        t.warnings.push_back(std::to_string(t.nExtrapolated) + " of " +
                             std::to_string(t.solutions.size()) +
                             " cases have ω or ω_e outside the computed frequency range "
                             "(coefficients extrapolated, see core/motion/coefficients.h)");
    return t;
}

Eigen::Vector3cd pointDisplacement(const Eigen::VectorXcd& xi, int body,
                                   const Eigen::Vector3d& point, const Eigen::Vector3d& origin)
{
    DAVIT_REQUIRE(body >= 0 && 6 * body + 6 <= xi.size(), "body index out of range",
                  std::to_string(body));
    const Eigen::Matrix<double, 3, 6> j = pointTransfer(point - origin);
    return j.cast<cd>() * xi.segment(6 * body, 6);
}

ElevationParts freeSurfaceElevation(const MotionSystem& sys, const MotionSolution& s,
                                    int fieldPoint)
{
    const HydroDatabase& db = *sys.hydro;
    DAVIT_REQUIRE(fieldPoint >= 0 && fieldPoint < static_cast<int>(db.fieldPoints.size()),
                  "field point index out of range", std::to_string(fieldPoint),
                  "[0, " + std::to_string(db.fieldPoints.size()) + ")");
    const int h = findHeading(db, s.heading);
    const Eigen::Vector3d& p = db.fieldPoints[static_cast<std::size_t>(fieldPoint)];
    const double k = waveNumber(s.omega, db.g, db.depth);
    const double w = std::abs(s.omegaE);
    const double u = sys.speedCorrections ? s.speed : 0.0;
    ElevationParts e;
    e.incident =
        std::exp(cd(0.0, -k * (p.x() * std::cos(s.heading) + p.y() * std::sin(s.heading))));
    // Scattered wave at ω_e: η = −(iω_e/g) φ_D on z = 0 (the free-surface condition of ω_e).
    const ScatteringCoefficients sc = interpolateScattering(
        db, scatteringWave(db.headings[static_cast<std::size_t>(h)], s.omega, s.omegaE), w);
    if (sc.found && sc.fieldPotential.size() > fieldPoint) {
        const cd phi = s.omegaE >= 0.0 ? sc.fieldPotential(fieldPoint)
                                       : -std::conj(sc.fieldPotential(fieldPoint));
        e.diffracted = cd(0.0, -s.omegaE / db.g) * phi;
    } else {
        e.diffracted = interpolateDiffractedElevation(db, h, s.omega)(fieldPoint);
    }
    // Radiated wave of the motion at |ω_e|, with the m-term potentials (pitch radiates the heave
    // potential times c = U/(iω_e), yaw minus the sway one: forward_speed.h); for ω_e < 0 that
    // of conj(ξ) at |ω_e|, conjugated back.
    const Eigen::MatrixXcd r = interpolateRadiatedElevation(db, w);
    if (r.rows() > fieldPoint) {
        const Eigen::VectorXcd xi = s.omegaE < 0.0 ? Eigen::VectorXcd(s.xi.conjugate()) : s.xi;
        Eigen::VectorXcd q = xi;
        if (u != 0.0 && w > 0.0) {
            const cd c = u / cd(0.0, w);
            for (int b = 0; b < static_cast<int>(xi.size()) / 6; ++b) {
                q(6 * b + 2) += c * xi(6 * b + 4);
                q(6 * b + 1) -= c * xi(6 * b + 5);
            }
        }
        const cd eta = (r.row(fieldPoint) * q)(0);
        e.radiated = s.omegaE < 0.0 ? std::conj(eta) : eta;
    }
    return e;
}

RollLinearisation linearizeRollDamping(MotionSystem& sys, int body, double speed, int heading,
                                       const std::vector<double>& omegas,
                                       const std::function<double(double)>& spectrum,
                                       double tolerance, int maxIterations)
{
    sys.validate();
    DAVIT_REQUIRE(body >= 0 && body < static_cast<int>(sys.bodies.size()),
                  "body index out of range", std::to_string(body));
    DAVIT_REQUIRE(omegas.size() >= 2, "statistical linearisation needs >= 2 frequencies",
                  std::to_string(omegas.size()));
    MotionBody& mb = sys.bodies[static_cast<std::size_t>(body)];
    const int roll = 6 * body + 3;
    const double factor = std::sqrt(9.0 * kPi / 8.0);
    RollLinearisation r;
    double sigma = -1.0;
    double peakOmegaE = 0.0; // |ω_e| of the largest roll response (when ω_φ is not known)
    for (r.iterations = 1; r.iterations <= maxIterations; ++r.iterations) {
        double m0 = 0.0, m2 = 0.0;
        double prevV = 0.0, prevA = 0.0, peak = -1.0;
        for (std::size_t i = 0; i < omegas.size(); ++i) {
            const MotionSolution s = solveMotions(sys, speed, heading, omegas[i]);
            const double sw = spectrum(omegas[i]);
            const double a = std::norm(s.xi(roll)) * sw;
            const double v = a * s.omegaE * s.omegaE;
            if (std::norm(s.xi(roll)) > peak) {
                peak = std::norm(s.xi(roll));
                peakOmegaE = std::abs(s.omegaE);
            }
            if (i > 0) {
                const double dw = omegas[i] - omegas[i - 1];
                m0 += 0.5 * (a + prevA) * dw;
                m2 += 0.5 * (v + prevV) * dw;
            }
            prevA = a;
            prevV = v;
        }
        const double newSigma = std::sqrt(m2);
        r.rollRms = std::sqrt(m0);
        const double change =
            sigma < 0.0 ? 1.0 : std::abs(newSigma - sigma) / std::max(newSigma, 1e-300);
        // Under-relaxation (geometric mean) stabilises the fixed point for strongly nonlinear
        // damping; the converged point is the same.
        sigma = sigma < 0.0 ? newSigma : std::sqrt(std::max(newSigma, 1e-300) * sigma);
        r.rollVelocityRms = newSigma;
        mb.rollVelocityAmplitude = factor * sigma;
        if (change < tolerance && r.iterations > 1) {
            r.converged = true;
            break;
        }
    }
    if (r.iterations > maxIterations)
        r.iterations = maxIterations;
    r.rollVelocityAmplitude = mb.rollVelocityAmplitude;
    if (mb.viscousDamping)
        r.equivalentRollDamping =
            mb.viscousDamping(speed, mb.rollFrequency > 0.0 ? mb.rollFrequency : peakOmegaE,
                              mb.rollVelocityAmplitude)(3, 3);
    return r;
}

} // namespace davit
