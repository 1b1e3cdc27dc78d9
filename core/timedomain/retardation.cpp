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

/// The tail B_n [(1 + c) x^p − c x^{p+2}], x = ω_n/ω.
double tailValue(double bn, double x, double p, double c)
{
    return bn * ((1.0 + c) * std::pow(x, p) - c * std::pow(x, p + 2.0));
}

double median(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

/// Tail exponents p_ij chosen so that Ogilvie's A_ij at the last frequency equals the table's:
/// ω_n (A∞ − A(ω_n)) = ∫₀^{T_res} K(t) sin(ω_n t) dt, linear in the node values of B, so with
/// G_q = Σ_k ws_k(ω_n) W(q, k) the condition is one equation in p (monotonic), solved by
/// bisection in [1.05, 40]. Pairs with a negligible B(ω_n) keep the log-slope exponent.
void fitTailToKramersKronig(const RadiationTable& t, const std::vector<double>& nodes,
                            const Eigen::MatrixXd& w, RetardationFunctions& r)
{
    const std::size_t n = t.omegas.size(), nNodes = nodes.size();
    const int m = t.nModes();
    const Eigen::Index nT = w.cols();
    const double wn = t.omegas.back();
    std::vector<double> times(static_cast<std::size_t>(nT)), ws(static_cast<std::size_t>(nT), 0.0);
    for (Eigen::Index k = 0; k < nT; ++k)
        times[std::size_t(k)] = double(k) * r.timeStep;
    addFilonWeights(times, wn, false, ws);
    const Eigen::VectorXd g = w * Eigen::Map<const Eigen::VectorXd>(ws.data(), nT);
    Eigen::VectorXd peak = Eigen::VectorXd::Zero(m);
    for (const Eigen::MatrixXd& b : t.damping)
        peak = peak.cwiseMax(b.diagonal().cwiseAbs());
    for (int i = 0; i < m; ++i)
        for (int j = 0; j < m; ++j) {
            const double bn = t.damping.back()(i, j);
            if (!(std::abs(bn) > 1e-6 * std::sqrt(peak(i) * peak(j))))
                continue;
            double sData = 0.0;
            for (std::size_t q = 1; q <= n; ++q)
                sData += g(Eigen::Index(q)) * t.damping[q - 1](i, j);
            const double target = wn * (t.addedMassInfinity(i, j) - t.addedMass.back()(i, j));
            auto f = [&](double p) {
                double tail = 0.0;
                for (std::size_t q = n + 1; q < nNodes; ++q)
                    tail += g(Eigen::Index(q)) * std::pow(wn / nodes[q], p);
                return (2.0 / kPi) * (sData + bn * tail) - target;
            };
            double lo = 1.05, hi = 40.0, flo = f(lo), fhi = f(hi);
            if (flo * fhi > 0.0) {
                // No single power: the two-term tail (1 + c)(ω_n/ν)^p − c(ω_n/ν)^{p+2} with the
                // log-slope p, c linear in the condition (a tail that may change sign).
                const double p = r.tailExponent(i, j);
                double t1 = 0.0, t2 = 0.0;
                for (std::size_t q = n + 1; q < nNodes; ++q) {
                    const double x = wn / nodes[q];
                    t1 += g(Eigen::Index(q)) * std::pow(x, p);
                    t2 += g(Eigen::Index(q)) * (std::pow(x, p) - std::pow(x, p + 2.0));
                }
                const double c = (target * kPi / 2.0 - sData - bn * t1) / (bn * t2);
                if (std::isfinite(c))
                    r.tailCorrection(i, j) = c;
                if (i == j)
                    r.warnings.push_back(
                        "mode " + std::to_string(i + 1) +
                        ": no damping tail B ~ ω^-p (1.05 <= p <= 40) meets the Kramers-Kronig "
                        "relation with A(∞) at ω_n = " +
                        num(wn) +
                        " rad/s; a two-term tail was used: extend the frequency grid or check "
                        "A(∞)");
                continue;
            }
            for (int it = 0; it < 60; ++it) {
                const double mid = 0.5 * (lo + hi), fm = f(mid);
                if (fm * flo > 0.0)
                    lo = mid, flo = fm;
                else
                    hi = mid;
            }
            r.tailExponent(i, j) = 0.5 * (lo + hi);
        }
}

/// Keeps K up to the last time any diagonal exceeds tol × its peak (see the header).
void truncate(std::vector<Eigen::MatrixXd>& kernel, double tol, double tMax,
              RetardationFunctions& r)
{
    const int nT = static_cast<int>(kernel.size());
    const int m = static_cast<int>(kernel.front().rows());
    int last = 0;
    for (int i = 0; i < m; ++i) {
        double peak = 0.0;
        for (const auto& kk : kernel)
            peak = std::max(peak, std::abs(kk(i, i)));
        if (peak <= 0.0)
            continue;
        for (int k = nT - 1; k >= 0; --k)
            if (std::abs(kernel[std::size_t(k)](i, i)) > tol * peak) {
                last = std::max(last, k);
                break;
            }
    }
    const int nKeep = std::min(nT, last + 2);
    if (nKeep == nT)
        r.warnings.push_back("retardation functions have not decayed to " + num(tol) +
                             " of their peak within " + num(tMax) +
                             " s (2π/Δω = " + num(r.resolutionTime) +
                             " s): refine the frequency grid for a longer memory");
    kernel.resize(std::size_t(nKeep));
    r.kernel = std::move(kernel);
    r.truncationTime = (nKeep - 1) * r.timeStep;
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

RetardationFunctions computeRetardation(const RadiationTable& table, const RetardationOptions& o)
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

    // Tail exponents from the log slope of B_ii (the fallback, and the model without A∞).
    Eigen::VectorXd p(m);
    std::vector<bool> slopeWarn(std::size_t(m), false);
    for (int i = 0; i < m; ++i) {
        bool clamped = false, positive = true;
        p(i) = tailExponent(table, i, o, clamped, positive);
        slopeWarn[std::size_t(i)] = clamped || !positive;
    }
    r.tailExponent.resize(m, m);
    for (int i = 0; i < m; ++i)
        for (int j = 0; j < m; ++j)
            r.tailExponent(i, j) = 0.5 * (p(i) + p(j));
    r.tailCorrection = Eigen::MatrixXd::Zero(m, m);

    // Nodes: 0, the grid, the tail up to ω_c = 10 ω_n.
    std::vector<double> nodes{0.0};
    nodes.insert(nodes.end(), table.omegas.begin(), table.omegas.end());
    const double wc = 10.0 * wn;
    const double hLast = table.omegas[n - 1] - table.omegas[n - 2];
    const int nTail = static_cast<int>(std::ceil((wc - wn) / std::max(hLast, (wc - wn) / 400.0)));
    for (int k = 1; k <= nTail; ++k)
        nodes.push_back(wn + (wc - wn) * k / nTail);
    const std::size_t nNodes = nodes.size();

    std::vector<double> spacing;
    for (std::size_t k = 1; k < n; ++k)
        spacing.push_back(table.omegas[k] - table.omegas[k - 1]);
    r.resolutionTime = 2.0 * kPi / median(spacing);
    r.timeStep = o.timeStep > 0.0 ? o.timeStep : kPi / (10.0 * wn);
    const double tMax = o.maxTime > 0.0 ? std::min(o.maxTime, r.resolutionTime) : r.resolutionTime;
    const int nT = static_cast<int>(std::floor(tMax / r.timeStep)) + 1;
    DAVIT_REQUIRE(nT >= 3, "retardation time step too large for the memory length",
                  num(r.timeStep) + " s", "< " + num(tMax / 2) + " s");

    // W(q, k): cosine weights of node q at time t_k, so that K(t_k) = (2/π) Σ_q W B(ν_q).
    Eigen::MatrixXd w = Eigen::MatrixXd::Zero(Eigen::Index(nNodes), nT);
    {
        std::vector<double> col(nNodes);
        for (int k = 0; k < nT; ++k) {
            std::fill(col.begin(), col.end(), 0.0);
            addFilonWeights(nodes, k * r.timeStep, true, col);
            for (std::size_t q = 0; q < nNodes; ++q)
                w(Eigen::Index(q), k) = col[q];
        }
    }
    if (table.addedMassInfinity.size() > 0)
        fitTailToKramersKronig(table, nodes, w, r);
    else
        for (int i = 0; i < m; ++i)
            if (slopeWarn[std::size_t(i)])
                r.warnings.push_back("mode " + std::to_string(i + 1) +
                                     ": damping tail exponent limited to " + num(p(i)) +
                                     " (no A(∞) to fit it to): the grid may end before B has "
                                     "decayed (ω_n = " +
                                     num(wn) + " rad/s)");

    // Node values and K.
    std::vector<Eigen::MatrixXd> kernel(std::size_t(nT), Eigen::MatrixXd::Zero(m, m));
    for (std::size_t q = 0; q < nNodes; ++q) {
        Eigen::MatrixXd b = q == 0 ? Eigen::MatrixXd::Zero(m, m) : Eigen::MatrixXd();
        if (q >= 1 && q <= n)
            b = table.damping[q - 1];
        else if (q > n) {
            b.resize(m, m);
            for (int i = 0; i < m; ++i)
                for (int j = 0; j < m; ++j)
                    b(i, j) = tailValue(table.damping.back()(i, j), wn / nodes[q],
                                        r.tailExponent(i, j), r.tailCorrection(i, j));
        }
        for (int k = 0; k < nT; ++k)
            kernel[std::size_t(k)] += (2.0 / kPi) * w(Eigen::Index(q), k) * b;
    }

    truncate(kernel, o.decayTolerance, tMax, r);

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
        return tailValue(k.table.damping.back()(i, j), w.back() / omega, k.tailExponent(i, j),
                         k.tailCorrection(i, j));
    if (omega <= w.front())
        return k.table.damping.front()(i, j) * omega / w.front();
    const auto it = std::upper_bound(w.begin(), w.end(), omega);
    const std::size_t b = std::size_t(it - w.begin()), a = b - 1;
    const double f = (omega - w[a]) / (w[b] - w[a]);
    return (1.0 - f) * k.table.damping[a](i, j) + f * k.table.damping[b](i, j);
}

} // namespace davit
