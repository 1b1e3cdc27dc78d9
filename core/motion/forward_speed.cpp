#include "motion/forward_speed.h"

#include "base/error.h"
#include "base/units.h"
#include "motion/coefficients.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>

namespace davit {

namespace {
/// Block-diagonal P of forward_speed.h for n modes (n multiple of 6).
Eigen::MatrixXd mixing(int n)
{
    Eigen::MatrixXd p = Eigen::MatrixXd::Zero(n, n);
    for (int b = 0; b < n / 6; ++b) {
        p(6 * b + 2, 6 * b + 4) = 1.0;  // heave potential feeds pitch
        p(6 * b + 1, 6 * b + 5) = -1.0; // minus sway potential feeds yaw
    }
    return p;
}
} // namespace

double encounterFrequency(double omega, double k, double speed, double heading)
{
    return omega - k * speed * std::cos(heading);
}

double froudeNumber(double speed, double length, double g)
{
    DAVIT_REQUIRE(length > 0.0, "Froude number needs a length > 0 m", std::to_string(length));
    return std::abs(speed) / std::sqrt(g * length);
}

void speedCorrectRadiation(const Eigen::MatrixXd& a0, const Eigen::MatrixXd& b0, double omegaE,
                           double speed, Eigen::MatrixXd& a, Eigen::MatrixXd& b)
{
    DAVIT_REQUIRE(omegaE > 0.0, "speed correction needs an encounter frequency > 0 rad/s",
                  std::to_string(omegaE));
    const int n = static_cast<int>(a0.rows());
    const Eigen::MatrixXd p = mixing(n);
    using cd = std::complex<double>;
    const cd c = speed / cd(0.0, omegaE);
    const Eigen::MatrixXcd z0 =
        (-omegaE * omegaE) * a0.cast<cd>() + cd(0.0, omegaE) * b0.cast<cd>();
    const Eigen::MatrixXcd id = Eigen::MatrixXcd::Identity(n, n);
    const Eigen::MatrixXcd z = (id - c * p.transpose().cast<cd>()) * z0 * (id + c * p.cast<cd>());
    a = -z.real() / (omegaE * omegaE);
    b = z.imag() / omegaE;
}

double oppositeDirection(double direction)
{
    return direction < kPi ? direction + kPi : direction - kPi;
}

Eigen::MatrixXcd radiationImpedance(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                                    double omegaE, double speed)
{
    DAVIT_REQUIRE(omegaE >= 0.0 && std::isfinite(omegaE),
                  "the radiation impedance needs |ω_e| >= 0 rad/s", std::to_string(omegaE));
    using cd = std::complex<double>;
    const int n = static_cast<int>(a.rows());
    const cd iw(0.0, omegaE);
    Eigen::MatrixXcd z = iw * iw * a.cast<cd>() + iw * b.cast<cd>();
    if (speed == 0.0)
        return z;
    const Eigen::MatrixXcd p = mixing(n).cast<cd>();
    // c Z⁰ = U (B + iω_e A) and c² Z⁰ = U² (A − i B/ω_e): no division by ω_e but B/ω_e, which
    // vanishes with ω_e (coefficients.h interpolates B like ω_e² below the first frequency).
    const Eigen::MatrixXcd cz = speed * (b.cast<cd>() + iw * a.cast<cd>());
    const Eigen::MatrixXcd bOverW =
        omegaE > 0.0 ? Eigen::MatrixXcd(b.cast<cd>() / omegaE) : Eigen::MatrixXcd::Zero(n, n);
    const Eigen::MatrixXcd c2z = speed * speed * (a.cast<cd>() - cd(0.0, 1.0) * bOverW);
    z += cz * p - p.transpose() * cz - p.transpose() * c2z * p;
    return z;
}

Eigen::VectorXcd scatteringForce(const Eigen::VectorXcd& potential, double omegaE, double speed,
                                 double rho)
{
    using cd = std::complex<double>;
    Eigen::VectorXcd f = cd(0.0, omegaE * rho) * potential;
    for (int b = 0; b < static_cast<int>(f.size()) / 6; ++b) {
        f(6 * b + 4) -= rho * speed * potential(6 * b + 2);
        f(6 * b + 5) += rho * speed * potential(6 * b + 1);
    }
    return f;
}

Eigen::VectorXcd waveFrequencyDiffraction(const Eigen::VectorXcd& diffraction0, double omega,
                                          double omegaE, double speed, double rho)
{
    DAVIT_REQUIRE(omega > 0.0, "wave frequency must be > 0 rad/s", std::to_string(omega));
    using cd = std::complex<double>;
    return scatteringForce(diffraction0 / cd(0.0, omega * rho), omegaE, speed, rho);
}

std::vector<IncidentWave> ScatteringPlan::at(double omega) const
{
    for (std::size_t i = 0; i < grid.size(); ++i)
        if (std::abs(grid[i] - omega) <= 1e-9)
            return waves[i];
    return {};
}

std::size_t ScatteringPlan::nWaves() const
{
    std::size_t n = zero.size();
    for (const auto& w : waves)
        n += w.size();
    return n;
}

ScatteringPlan planScattering(const std::vector<double>& grid, const std::vector<double>& headings,
                              const std::vector<double>& waveOmegas, double maxSpeed, double g,
                              double coverage, double depth)
{
    DAVIT_REQUIRE(std::isfinite(coverage) && coverage >= 0.0,
                  "the scattering plan needs a coverage >= 0 rad/s", std::to_string(coverage));
    DAVIT_REQUIRE(std::is_sorted(grid.begin(), grid.end()) && !grid.empty() && grid.front() > 0.0,
                  "the scattering plan needs an ascending grid of positive frequencies");
    DAVIT_REQUIRE(std::isfinite(maxSpeed) && maxSpeed >= 0.0,
                  "the scattering plan needs a maximum speed >= 0 m/s", std::to_string(maxSpeed));
    ScatteringPlan plan;
    plan.grid = grid;
    plan.waves.resize(grid.size());
    // Extended grid E = {0} ∪ grid: index 0 is the K = 0 row.
    auto rowOf = [&](std::size_t e) -> std::vector<IncidentWave>& {
        return e == 0 ? plan.zero : plan.waves[e - 1];
    };
    const std::size_t nE = grid.size() + 1;
    auto valueOf = [&](std::size_t e) { return e == 0 ? 0.0 : grid[e - 1]; };
    // Every row whose neighbourhood [E_i, E_{i+1}] meets the |ω_e| range [lo, hi].
    auto request = [&](double lo, double hi, const IncidentWave& w) {
        std::size_t first = 0;
        while (first + 1 < nE && valueOf(first + 1) <= lo)
            ++first;
        std::size_t last = first;
        while (last + 1 < nE && valueOf(last) < hi)
            ++last;
        for (std::size_t e = first; e <= last; ++e) {
            auto& row = rowOf(e);
            if (std::find(row.begin(), row.end(), w) == row.end())
                row.push_back(w);
        }
    };
    for (double mu : headings)
        for (double w0 : waveOmegas) {
            const double k0 = waveNumber(w0, g, depth);
            const double e0 = w0, e1 = w0 - k0 * maxSpeed * std::cos(mu);
            const double lo = std::min(e0, e1), hi = std::max(e0, e1);
            if (hi >= 0.0)
                request(std::max(lo - coverage, 0.0), hi + coverage, IncidentWave{mu, w0});
            if (lo < 0.0)
                request(std::max(-hi - coverage, 0.0), -lo + coverage,
                        IncidentWave{oppositeDirection(mu), w0});
        }
    return plan;
}

void useScatteringPlan(HydroOptions& options, std::shared_ptr<const ScatteringPlan> plan)
{
    DAVIT_REQUIRE(plan != nullptr, "no scattering plan given");
    options.scatteringWavesZero = plan->zero;
    options.scatteringWaves = [plan](double w) { return plan->at(w); };
}

Eigen::VectorXcd speedCorrectDiffraction(const Eigen::VectorXcd& diffraction0, double omegaE,
                                         double speed)
{
    DAVIT_REQUIRE(omegaE != 0.0, "speed correction needs a non-zero encounter frequency");
    using cd = std::complex<double>;
    const cd c = speed / cd(0.0, omegaE);
    Eigen::VectorXcd f = diffraction0;
    for (int b = 0; b < static_cast<int>(f.size()) / 6; ++b) {
        f(6 * b + 4) -= c * diffraction0(6 * b + 2);
        f(6 * b + 5) += c * diffraction0(6 * b + 1);
    }
    return f;
}

std::vector<std::string> speedWarnings(const std::vector<std::string>& names,
                                       const std::vector<double>& lengths, double speed, double g)
{
    std::vector<std::string> out;
    for (std::size_t i = 0; i < names.size() && i < lengths.size(); ++i) {
        if (!(lengths[i] > 0.0))
            continue;
        const double fn = froudeNumber(speed, lengths[i], g);
        if (fn > kMaxValidFroudeNumber) {
            char buf[256];
            std::snprintf(buf, sizeof buf,
                          "%s at %.1f kn has Froude number %.2f > %.1f: the quasi-static "
                          "forward-speed correction is outside its validity (planing regime)",
                          names[i].c_str(), msToKnots(speed), fn, kMaxValidFroudeNumber);
            out.emplace_back(buf);
        }
    }
    return out;
}

} // namespace davit
