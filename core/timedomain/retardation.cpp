#include "timedomain/retardation.h"

#include "base/error.h"
#include "base/units.h"
#include "timedomain/filon.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace davit {

namespace {

std::string num(double v)
{
    char b[32];
    std::snprintf(b, sizeof b, "%.6g", v);
    return b;
}

/// Tail exponent p_i of B_ii ~ ω^{-p} from the last points (log-log least squares).
double tailExponent(const RadiationTable& t, int i, const RetardationOptions& o, bool& clamped,
                    bool& positive)
{
    const int n = static_cast<int>(t.omegas.size());
    const int m = std::min(o.tailPoints, n);
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    positive = true;
    for (int k = n - m; k < n; ++k) {
        const double b = t.damping[std::size_t(k)](i, i);
        if (!(b > 0.0)) {
            positive = false;
            break;
        }
        const double x = std::log(t.omegas[std::size_t(k)]), y = std::log(b);
        sx += x, sy += y, sxx += x * x, sxy += x * y;
    }
    clamped = false;
    if (!positive)
        return o.tailExponentMin;
    const double p = -(m * sxy - sx * sy) / (m * sxx - sx * sx);
    if (p < o.tailExponentMin || p > o.tailExponentMax || !std::isfinite(p)) {
        clamped = true;
        return std::clamp(std::isfinite(p) ? p : o.tailExponentMin, o.tailExponentMin,
                          o.tailExponentMax);
    }
    return p;
}

double median(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

} // namespace

void RadiationTable::validate() const
{
    const std::size_t n = omegas.size();
    DAVIT_REQUIRE(n >= 3, "radiation table needs at least 3 frequencies", std::to_string(n), ">= 3",
                  "compute the hydrodynamic database on more frequencies");
    DAVIT_REQUIRE(addedMass.size() == n && damping.size() == n,
                  "radiation table has mismatched sizes",
                  std::to_string(addedMass.size()) + " A, " + std::to_string(damping.size()) +
                      " B for " + std::to_string(n) + " frequencies");
    const Eigen::Index m = damping.front().rows();
    DAVIT_REQUIRE(m > 0 && m % 6 == 0, "radiation table: modes must be 6 per body",
                  std::to_string(m));
    for (std::size_t k = 0; k < n; ++k) {
        DAVIT_REQUIRE(omegas[k] > 0.0 && std::isfinite(omegas[k]) &&
                          (k == 0 || omegas[k] > omegas[k - 1]),
                      "radiation table frequencies must be positive and ascending",
                      "ω[" + std::to_string(k) + "] = " + num(omegas[k]) + " rad/s");
        DAVIT_REQUIRE(addedMass[k].rows() == m && addedMass[k].cols() == m &&
                          damping[k].rows() == m && damping[k].cols() == m,
                      "radiation table matrix of the wrong size",
                      "at ω = " + num(omegas[k]) + " rad/s", std::to_string(m) + " modes");
        DAVIT_REQUIRE(addedMass[k].allFinite() && damping[k].allFinite(),
                      "radiation table has NaN or Inf", "at ω = " + num(omegas[k]) + " rad/s", {},
                      "remove or recompute the failed frequency");
    }
    DAVIT_REQUIRE(addedMassInfinity.size() == 0 ||
                      (addedMassInfinity.rows() == m && addedMassInfinity.cols() == m &&
                       addedMassInfinity.allFinite()),
                  "radiation table: A(∞) of the wrong size or not finite");
}

RadiationTable radiationTable(const HydroDatabase& db)
{
    RadiationTable t;
    for (const HydroFrequencyResult& f : db.frequencies) {
        if (!f.ok)
            continue;
        t.omegas.push_back(f.omega);
        t.addedMass.push_back(f.addedMass);
        t.damping.push_back(f.damping);
    }
    t.addedMassInfinity = db.addedMassInfinity;
    return t;
}

Eigen::MatrixXd RetardationFunctions::at(double t) const
{
    const int n = nSamples();
    if (t < 0.0 || n == 0 || t > truncationTime)
        return Eigen::MatrixXd::Zero(nModes(), nModes());
    const double u = t / timeStep;
    const int k = std::min(static_cast<int>(u), n - 2);
    const double f = u - k;
    return (1.0 - f) * kernel[std::size_t(k)] + f * kernel[std::size_t(k + 1)];
}

RetardationFunctions computeRetardation(const RadiationTable& table,
                                        const RetardationOptions& o)
{
    table.validate();
    DAVIT_REQUIRE(o.decayTolerance > 0.0 && o.decayTolerance < 1.0,
                  "retardation decay tolerance out of range", num(o.decayTolerance), "(0, 1)");
    DAVIT_REQUIRE(o.tailPoints >= 2, "retardation tail needs at least 2 points",
                  std::to_string(o.tailPoints));
    DAVIT_REQUIRE(o.tailExponentMin > 1.0 && o.tailExponentMax >= o.tailExponentMin,
                  "retardation tail exponent range invalid",
                  num(o.tailExponentMin) + " .. " + num(o.tailExponentMax), "1 < min <= max");
    DAVIT_REQUIRE(o.timeStep >= 0.0 && o.maxTime >= 0.0, "retardation time step or length < 0");
    RetardationFunctions r;
    r.table = table;
    const int m = table.nModes();
    const std::size_t n = table.omegas.size();
    const double wn = table.omegas.back();

    // Tail exponents.
    Eigen::VectorXd p(m);
    for (int i = 0; i < m; ++i) {
        bool clamped = false, positive = true;
        p(i) = tailExponent(table, i, o, clamped, positive);
        if (clamped || !positive)
            r.warnings.push_back("mode " + std::to_string(i + 1) + ": damping tail exponent " +
                                 (positive ? "clamped to " + num(p(i))
                                           : "set to " + num(p(i)) + " (B ≤ 0 at the last "
                                                                     "frequencies)") +
                                 ": the grid may end before B has decayed (ω_n = " + num(wn) +
                                 " rad/s)");
    }
    r.tailExponent.resize(m, m);
    for (int i = 0; i < m; ++i)
        for (int j = 0; j < m; ++j)
            r.tailExponent(i, j) = 0.5 * (p(i) + p(j));

    // Nodes: 0, the grid, the tail.
    std::vector<double> nodes{0.0};
    nodes.insert(nodes.end(), table.omegas.begin(), table.omegas.end());
    const double wc = std::min(10.0 * wn, wn * std::pow(1e3, 1.0 / p.minCoeff()));
    const double hLast = table.omegas[n - 1] - table.omegas[n - 2];
    const double h = std::max(hLast, (wc - wn) / 400.0);
    const int nTail = static_cast<int>(std::ceil((wc - wn) / h));
    for (int k = 1; k <= nTail; ++k)
        nodes.push_back(wn + (wc - wn) * k / nTail);
    std::vector<Eigen::MatrixXd> values;
    values.reserve(nodes.size());
    values.push_back(Eigen::MatrixXd::Zero(m, m));
    values.insert(values.end(), table.damping.begin(), table.damping.end());
    for (int k = 1; k <= nTail; ++k) {
        const double w = nodes[n + std::size_t(k)];
        Eigen::MatrixXd b(m, m);
        for (int i = 0; i < m; ++i)
            for (int j = 0; j < m; ++j)
                b(i, j) = table.damping.back()(i, j) * std::pow(wn / w, r.tailExponent(i, j));
        values.push_back(std::move(b));
    }

    std::vector<double> spacing;
    for (std::size_t k = 1; k < n; ++k)
        spacing.push_back(table.omegas[k] - table.omegas[k - 1]);
    r.resolutionTime = 2.0 * kPi / median(spacing);
    r.timeStep = o.timeStep > 0.0 ? o.timeStep : kPi / (10.0 * wn);
    const double tMax = o.maxTime > 0.0 ? std::min(o.maxTime, r.resolutionTime) : r.resolutionTime;
    const int nT = static_cast<int>(std::floor(tMax / r.timeStep)) + 1;
    DAVIT_REQUIRE(nT >= 3, "retardation time step too large for the memory length",
                  num(r.timeStep) + " s", "< " + num(tMax / 2) + " s");

    std::vector<Eigen::MatrixXd> kernel(std::size_t(nT), Eigen::MatrixXd::Zero(m, m));
    std::vector<double> w(nodes.size());
    for (int k = 0; k < nT; ++k) {
        std::fill(w.begin(), w.end(), 0.0);
        addFilonWeights(nodes, k * r.timeStep, true, w);
        Eigen::MatrixXd& kk = kernel[std::size_t(k)];
        for (std::size_t q = 0; q < nodes.size(); ++q)
            kk += w[q] * values[q];
        kk *= 2.0 / kPi;
    }

    // Truncation: last time any diagonal exceeds tol × its maximum.
    int last = 0;
    for (int i = 0; i < m; ++i) {
        double peak = 0.0;
        for (const auto& kk : kernel)
            peak = std::max(peak, std::abs(kk(i, i)));
        if (peak <= 0.0)
            continue;
        for (int k = nT - 1; k >= 0; --k)
            if (std::abs(kernel[std::size_t(k)](i, i)) > o.decayTolerance * peak) {
                last = std::max(last, k);
                break;
            }
    }
    const int nKeep = std::min(nT, last + 2);
    if (nKeep == nT)
        r.warnings.push_back("retardation functions have not decayed to " +
                             num(o.decayTolerance) + " of their peak within " + num(tMax) +
                             " s (2π/Δω = " + num(r.resolutionTime) +
                             " s): refine the frequency grid for a longer memory");
    kernel.resize(std::size_t(nKeep));
    r.kernel = std::move(kernel);
    r.truncationTime = (nKeep - 1) * r.timeStep;

    if (table.addedMassInfinity.size() > 0) {
        r.addedMassInfinity = table.addedMassInfinity;
        r.addedMassInfinityFromTable = true;
    } else {
        r.addedMassInfinity = Eigen::MatrixXd::Zero(m, m);
        Eigen::MatrixXd sum = Eigen::MatrixXd::Zero(m, m);
        for (std::size_t k = 0; k < n; ++k)
            sum += table.addedMass[k] - ogilvieAddedMass(r, table.omegas[k]);
        r.addedMassInfinity = sum / static_cast<double>(n);
        r.addedMassInfinityFromTable = false;
    }
    return r;
}

namespace {

Eigen::MatrixXd transform(const RetardationFunctions& k, double omega, bool cosine)
{
    const int n = k.nSamples();
    std::vector<double> t(static_cast<std::size_t>(n)), w(static_cast<std::size_t>(n), 0.0);
    for (int i = 0; i < n; ++i)
        t[std::size_t(i)] = i * k.timeStep;
    addFilonWeights(t, omega, cosine, w);
    Eigen::MatrixXd out = Eigen::MatrixXd::Zero(k.nModes(), k.nModes());
    for (int i = 0; i < n; ++i)
        out += w[std::size_t(i)] * k.kernel[std::size_t(i)];
    return out;
}

} // namespace

Eigen::MatrixXd ogilvieAddedMass(const RetardationFunctions& k, double omega)
{
    DAVIT_REQUIRE(omega > 0.0, "Ogilvie added mass needs ω > 0", num(omega));
    return k.addedMassInfinity - transform(k, omega, false) / omega;
}

Eigen::MatrixXd ogilvieDamping(const RetardationFunctions& k, double omega)
{
    return transform(k, omega, true);
}

double tableDamping(const RetardationFunctions& k, int i, int j, double omega)
{
    const auto& w = k.table.omegas;
    if (omega <= 0.0)
        return 0.0;
    if (omega >= w.back())
        return k.table.damping.back()(i, j) * std::pow(w.back() / omega, k.tailExponent(i, j));
    if (omega <= w.front())
        return k.table.damping.front()(i, j) * omega / w.front();
    const auto it = std::upper_bound(w.begin(), w.end(), omega);
    const std::size_t b = std::size_t(it - w.begin()), a = b - 1;
    const double f = (omega - w[a]) / (w[b] - w[a]);
    return (1.0 - f) * k.table.damping[a](i, j) + f * k.table.damping[b](i, j);
}

} // namespace davit
