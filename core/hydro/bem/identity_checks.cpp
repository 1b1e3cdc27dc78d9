#include "hydro/bem/identity_checks.h"

#include "hydro/green/dispersion.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace davit::bem {

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

/// Trapezoidal weights (rad) of the headings for ∫₀^{2π} dβ, empty when they do not cover the
/// circle as the header requires. The headings are taken as given (order of db.headings).
std::vector<double> circleWeights(const std::vector<double>& headings, bool mirrorY)
{
    const std::size_t n = headings.size();
    std::vector<double> w;
    if (n < 5)
        return w;
    std::vector<std::pair<double, std::size_t>> a;
    for (std::size_t i = 0; i < n; ++i) {
        double b = std::fmod(headings[i], kTwoPi);
        if (b < 0.0)
            b += kTwoPi;
        a.emplace_back(b, i);
    }
    std::sort(a.begin(), a.end());
    const double tol = 1e-6;
    // Full circle: n >= 8 equal steps 2π/n.
    if (n >= 8) {
        const double step = kTwoPi / double(n);
        bool uniform = true;
        for (std::size_t i = 0; i < n && uniform; ++i)
            uniform = std::abs(a[i].first - (a[0].first + step * double(i))) < tol;
        if (uniform) {
            w.assign(n, step);
            return w;
        }
    }
    // Half circle [0, π] with both ends, y = 0 symmetry: ∫₀^{2π} = 2 ∫₀^π.
    if (mirrorY && std::abs(a.front().first) < tol &&
        std::abs(a.back().first - std::numbers::pi) < tol) {
        const double step = std::numbers::pi / double(n - 1);
        for (std::size_t i = 0; i < n; ++i)
            if (std::abs(a[i].first - step * double(i)) >= tol)
                return {};
        w.assign(n, 0.0);
        for (std::size_t i = 0; i < n; ++i)
            w[a[i].second] = (i == 0 || i + 1 == n ? 0.5 : 1.0) * 2.0 * step;
        return w;
    }
    return {};
}

} // namespace

std::string modeName(const HydroDatabase& db, int mode)
{
    static const char* kNames[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
    const int body = mode / 6;
    const std::string name = body < db.nBodies() ? db.bodies[static_cast<std::size_t>(body)].name
                                                 : std::to_string(body + 1);
    return std::string(kNames[mode % 6]) + " of body '" + name + "'";
}

std::vector<bool> significantModes(const Eigen::VectorXd& scale)
{
    double kindMax[2] = {0.0, 0.0};
    for (Eigen::Index j = 0; j < scale.size(); ++j)
        if (std::isfinite(scale(j)))
            kindMax[(j % 6) / 3] = std::max(kindMax[(j % 6) / 3], scale(j));
    std::vector<bool> out(static_cast<std::size_t>(scale.size()), false);
    for (Eigen::Index j = 0; j < scale.size(); ++j)
        out[static_cast<std::size_t>(j)] =
            std::isfinite(scale(j)) && scale(j) > 0.0 && scale(j) >= 1e-4 * kindMax[(j % 6) / 3];
    return out;
}

EnergyCheck energyCheck(const HydroDatabase& db, bool mirrorY, double radius)
{
    EnergyCheck out;
    if (db.gapDamping > 0.0)
        return out;
    const std::vector<double> w = circleWeights(db.headings, mirrorY);
    if (w.empty())
        return out;
    // Directions on the full circle the rule is equivalent to: 2π / step (an interior weight
    // is the step, doubled on the half circle).
    double step = 0.0;
    for (double x : w)
        step = std::max(step, x);
    const bool half = std::abs(step * double(w.size()) - kTwoPi) > 1e-6;
    const double nCircle = kTwoPi / (half ? 0.5 * step : step);
    const int nM = db.nModes();
    Eigen::VectorXd bMax = Eigen::VectorXd::Zero(nM);
    for (const HydroFrequencyResult& f : db.frequencies)
        if (f.ok)
            for (int j = 0; j < nM; ++j)
                bMax(j) = std::max(bMax(j), std::abs(f.damping(j, j)));
    const std::vector<bool> use = significantModes(bMax);
    for (const HydroFrequencyResult& f : db.frequencies) {
        if (!f.ok)
            continue;
        const double k = propagatingWaveNumber(f.omega * f.omega / db.g, db.depth);
        if (nCircle < 2.0 * k * radius + 8.0)
            continue; // the headings do not resolve |X(β)|² at this frequency
        out.computed = true;
        const double cg = groupVelocity(f.omega, db.depth, db.g);
        const Eigen::MatrixXcd x = f.excitation();
        for (int j = 0; j < nM; ++j) {
            if (!use[static_cast<std::size_t>(j)])
                continue;
            double integral = 0.0;
            for (int hd = 0; hd < x.cols(); ++hd)
                integral += w[static_cast<std::size_t>(hd)] * std::norm(x(j, hd));
            const double e = k / (8.0 * std::numbers::pi * db.rho * db.g * cg) * integral;
            const double err = std::abs(f.damping(j, j) - e) / bMax(j);
            if (err > out.maxRelError) {
                out.maxRelError = err;
                out.mode = j;
                out.omega = f.omega;
            }
        }
    }
    return out;
}

} // namespace davit::bem
