#include "motion/coefficients.h"

#include "base/error.h"
#include "base/units.h"

#include <cmath>
#include <complex>
#include <sstream>

namespace davit {

namespace {

using cd = std::complex<double>;

/// The successful frequencies, ascending.
std::vector<const HydroFrequencyResult*> okFrequencies(const HydroDatabase& db)
{
    std::vector<const HydroFrequencyResult*> out;
    for (const HydroFrequencyResult& f : db.frequencies)
        if (f.ok)
            out.push_back(&f);
    if (out.empty())
        throw InputError("the hydrodynamic database has no successfully computed frequency",
                         std::to_string(db.frequencies.size()) + " frequencies, all failed", {},
                         "re-run the panel method and check its failure messages");
    return out;
}

/// Bracket of ω among ok frequencies: index i and weight t with value = (1-t) f[i] + t f[i+1].
/// For a single frequency i = 0, t = 0. Out of range: clamps (t = 0 or 1) and flags.
struct Bracket {
    std::size_t i = 0;
    double t = 0.0;
    bool below = false, above = false;
};

Bracket bracket(const std::vector<const HydroFrequencyResult*>& f, double omega)
{
    Bracket b;
    if (omega < f.front()->omega) {
        b.below = true;
        return b;
    }
    if (omega > f.back()->omega) {
        b.above = true;
        b.i = f.size() - 1;
        return b;
    }
    if (f.size() == 1)
        return b;
    std::size_t i = 0;
    while (i + 2 < f.size() && f[i + 1]->omega < omega)
        ++i;
    b.i = i;
    const double w0 = f[i]->omega, w1 = f[i + 1]->omega;
    b.t = (omega - w0) / (w1 - w0);
    return b;
}

template <class M, class Get>
M lerp(const std::vector<const HydroFrequencyResult*>& f, const Bracket& b, Get get)
{
    if (f.size() == 1 || b.below || b.above)
        return get(*f[b.i]);
    return (1.0 - b.t) * get(*f[b.i]) + b.t * get(*f[b.i + 1]);
}

/// e^{+ik(x cos μ + y sin μ)}: removes the incident wave's phase at point p.
cd phaseShift(double k, double heading, const Eigen::Vector3d& p)
{
    return std::exp(cd(0.0, k * (p.x() * std::cos(heading) + p.y() * std::sin(heading))));
}

} // namespace

double waveNumber(double omega, double g, double depth)
{
    const double k0 = omega * omega / g;
    if (!std::isfinite(depth) || k0 * depth > 20.0)
        return k0; // tanh(kh) = 1 to 1e-17
    DAVIT_REQUIRE(depth > 0.0, "water depth must be > 0 m", std::to_string(depth));
    // Newton on f(k) = g k tanh(kh) − ω², from the shallow-water guess when it is larger.
    double k = std::max(k0, omega / std::sqrt(g * depth));
    for (int it = 0; it < 100; ++it) {
        const double th = std::tanh(k * depth);
        const double f = g * k * th - omega * omega;
        const double df = g * th + g * k * depth * (1.0 - th * th);
        const double dk = f / df;
        k -= dk;
        if (std::abs(dk) < 1e-14 * k)
            break;
    }
    return k;
}

std::pair<double, double> frequencyRange(const HydroDatabase& db)
{
    auto f = okFrequencies(db);
    return {f.front()->omega, f.back()->omega};
}

RadiationCoefficients interpolateRadiation(const HydroDatabase& db, double omega)
{
    auto f = okFrequencies(db);
    const Bracket b = bracket(f, omega);
    RadiationCoefficients r;
    if (b.below) {
        const HydroFrequencyResult& lo = *f.front();
        const double t = lo.omega > 0.0 ? std::max(omega, 0.0) / lo.omega : 1.0;
        const Eigen::MatrixXd& a0 =
            db.addedMassZero.size() == lo.addedMass.size() ? db.addedMassZero : lo.addedMass;
        r.addedMass = (1.0 - t) * a0 + t * lo.addedMass;
        r.damping = t * t * lo.damping; // B = O(ω³) or faster in 3D deep water (header)
        r.extrapolated = true;
    } else if (b.above) {
        const HydroFrequencyResult& hi = *f.back();
        const bool hasInf = db.addedMassInfinity.size() == hi.addedMass.size();
        const double t = std::min(1.0, (omega - hi.omega) / hi.omega);
        r.addedMass = hasInf ? Eigen::MatrixXd((1.0 - t) * hi.addedMass + t * db.addedMassInfinity)
                             : hi.addedMass;
        r.damping = hi.damping * (hi.omega / omega);
        r.extrapolated = true;
    } else {
        r.addedMass = lerp<Eigen::MatrixXd>(f, b, [](const auto& x) { return x.addedMass; });
        r.damping = lerp<Eigen::MatrixXd>(f, b, [](const auto& x) { return x.damping; });
    }
    return r;
}

ExcitationCoefficients interpolateExcitation(const HydroDatabase& db, int heading, double omega)
{
    DAVIT_REQUIRE(heading >= 0 && heading < static_cast<int>(db.headings.size()),
                  "heading index out of range", std::to_string(heading),
                  "[0, " + std::to_string(db.headings.size()) + ")");
    auto f = okFrequencies(db);
    const Bracket b = bracket(f, omega);
    const double mu = db.headings[static_cast<std::size_t>(heading)];
    const int n = db.nModes();
    // Per body, remove the incident phase at its reference point at each end's own k, then
    // interpolate and restore the phase at the requested k.
    auto reduced = [&](const HydroFrequencyResult& x, bool fk) {
        const double k = waveNumber(x.omega, db.g, db.depth);
        Eigen::VectorXcd v = (fk ? x.froudeKrylov : x.diffraction).col(heading);
        for (int body = 0; body < db.nBodies(); ++body)
            v.segment(6 * body, 6) *= phaseShift(k, mu, db.bodies[body].referencePoint);
        return v;
    };
    ExcitationCoefficients e;
    e.froudeKrylov = lerp<Eigen::VectorXcd>(f, b, [&](const auto& x) { return reduced(x, true); });
    e.diffraction = lerp<Eigen::VectorXcd>(f, b, [&](const auto& x) { return reduced(x, false); });
    const double k = waveNumber(omega, db.g, db.depth);
    for (int body = 0; body < db.nBodies(); ++body) {
        const cd back = 1.0 / phaseShift(k, mu, db.bodies[body].referencePoint);
        e.froudeKrylov.segment(6 * body, 6) *= back;
        e.diffraction.segment(6 * body, 6) *= back;
    }
    (void)n;
    e.extrapolated = b.below || b.above;
    return e;
}

Eigen::MatrixXcd interpolateRadiatedElevation(const HydroDatabase& db, double omega)
{
    auto f = okFrequencies(db);
    const Bracket b = bracket(f, omega);
    if (b.below) {
        const double t = f.front()->omega > 0.0 ? std::max(omega, 0.0) / f.front()->omega : 1.0;
        return t * t * f.front()->radiatedElevation; // η = (ω²/g) ψ per unit motion
    }
    return lerp<Eigen::MatrixXcd>(f, b, [](const auto& x) { return x.radiatedElevation; });
}

Eigen::VectorXcd interpolateDiffractedElevation(const HydroDatabase& db, int heading, double omega)
{
    auto f = okFrequencies(db);
    const Bracket b = bracket(f, omega);
    const double mu = db.headings[static_cast<std::size_t>(heading)];
    const std::size_t np = db.fieldPoints.size();
    auto reduced = [&](const HydroFrequencyResult& x) {
        Eigen::VectorXcd v = Eigen::VectorXcd::Zero(static_cast<int>(np));
        if (x.diffractedElevation.rows() != static_cast<int>(np))
            return v;
        const double k = waveNumber(x.omega, db.g, db.depth);
        for (std::size_t p = 0; p < np; ++p)
            v(static_cast<int>(p)) = x.diffractedElevation(static_cast<int>(p), heading) *
                                     phaseShift(k, mu, db.fieldPoints[p]);
        return v;
    };
    Eigen::VectorXcd v = lerp<Eigen::VectorXcd>(f, b, reduced);
    const double k = waveNumber(omega, db.g, db.depth);
    for (std::size_t p = 0; p < np; ++p)
        v(static_cast<int>(p)) /= phaseShift(k, mu, db.fieldPoints[p]);
    return v;
}

ScatteringCoefficients interpolateScattering(const HydroDatabase& db, const IncidentWave& wave,
                                             double omegaE)
{
    DAVIT_REQUIRE(omegaE >= 0.0 && std::isfinite(omegaE),
                  "scattering is interpolated at |ω_e| >= 0 rad/s", std::to_string(omegaE));
    // Rows: the K = 0 set (when present) at ω_e = 0, then every successful frequency.
    struct Row {
        double omega;
        const ScatteringSet* set;
    };
    std::vector<Row> rows;
    if (db.scatteringZero.nWaves() > 0)
        rows.push_back({0.0, &db.scatteringZero});
    for (const HydroFrequencyResult& f : db.frequencies)
        if (f.ok)
            rows.push_back({f.omega, &f.scattering});
    ScatteringCoefficients out;
    if (rows.empty())
        return out;
    auto take = [&](const Row& r, Eigen::VectorXcd& p, Eigen::VectorXcd& fp) {
        const int c = r.set->find(wave);
        if (c < 0)
            return false;
        p = r.set->potential.col(c);
        fp = r.set->fieldPotential.rows() ? Eigen::VectorXcd(r.set->fieldPotential.col(c))
                                          : Eigen::VectorXcd();
        return true;
    };
    constexpr double tol = 1e-9; // rad/s: on a row (the plan of forward_speed.h uses the same)
    std::size_t i = 0;
    while (i + 1 < rows.size() && rows[i + 1].omega <= omegaE + tol)
        ++i;
    out.extrapolated = omegaE < rows.front().omega - tol || omegaE > rows.back().omega + tol;
    if (std::abs(rows[i].omega - omegaE) <= tol || out.extrapolated || i + 1 == rows.size()) {
        out.found = take(rows[i], out.potential, out.fieldPotential);
        return out;
    }
    Eigen::VectorXcd p1, f1;
    if (!take(rows[i], out.potential, out.fieldPotential) || !take(rows[i + 1], p1, f1))
        return out;
    const double t = (omegaE - rows[i].omega) / (rows[i + 1].omega - rows[i].omega);
    out.potential = (1.0 - t) * out.potential + t * p1;
    if (out.fieldPotential.size() == f1.size())
        out.fieldPotential = (1.0 - t) * out.fieldPotential + t * f1;
    out.found = true;
    return out;
}

int findHeading(const HydroDatabase& db, double heading)
{
    for (std::size_t i = 0; i < db.headings.size(); ++i) {
        double d = std::remainder(heading - db.headings[i], 2.0 * kPi);
        if (std::abs(d) < 1e-6)
            return static_cast<int>(i);
    }
    std::ostringstream list;
    for (std::size_t i = 0; i < db.headings.size(); ++i)
        list << (i ? ", " : "") << radToDeg(db.headings[i]);
    throw InputError(
        "heading " + std::to_string(radToDeg(heading)) + "° is not in the hydrodynamic database",
        {}, {},
        "use one of the computed headings (" + list.str() + " deg) or recompute with this heading");
}

} // namespace davit
