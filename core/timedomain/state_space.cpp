#include "timedomain/state_space.h"

#include "base/error.h"

#include <Eigen/Eigenvalues>
#include <Eigen/QR>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace davit {

using cd = std::complex<double>;

namespace {

std::string num(double v)
{
    char b[32];
    std::snprintf(b, sizeof b, "%.6g", v);
    return b;
}

/// Real basis of a pole set at s: real pole a -> 1/(s−a); pair (a, ā) -> 1/(s−a) + 1/(s−ā)
/// and i/(s−a) − i/(s−ā). Fills `n` complex values.
void basis(const std::vector<cd>& poles, cd s, cd* out)
{
    int c = 0;
    for (const cd& a : poles) {
        if (a.imag() == 0.0) {
            out[c++] = 1.0 / (s - a);
        } else {
            const cd u = 1.0 / (s - a), v = 1.0 / (s - std::conj(a));
            out[c++] = u + v;
            out[c++] = cd(0, 1) * (u - v);
        }
    }
}

int realOrder(const std::vector<cd>& poles)
{
    int n = 0;
    for (const cd& a : poles)
        n += a.imag() == 0.0 ? 1 : 2;
    return n;
}

/// Eigenvalues of a real matrix as a pole set: flipped into Re < 0, conjugates stored once.
std::vector<cd> polesFromEigen(const Eigen::MatrixXd& h)
{
    Eigen::EigenSolver<Eigen::MatrixXd> es(h, false);
    std::vector<cd> out;
    const double scale = std::max(1e-300, h.cwiseAbs().maxCoeff());
    for (Eigen::Index k = 0; k < es.eigenvalues().size(); ++k) {
        cd p = es.eigenvalues()(k);
        if (std::abs(p.imag()) <= 1e-10 * scale) {
            out.emplace_back(-std::abs(p.real()) - 1e-12 * scale, 0.0);
            continue;
        }
        if (p.imag() < 0.0)
            continue;
        double re = -std::abs(p.real());
        if (re > -1e-6 * std::abs(p)) // keep a minimum damping of the pole
            re = -1e-6 * std::abs(p);
        out.emplace_back(re, p.imag());
    }
    return out;
}

struct Data {
    std::vector<cd> s; ///< normalised i ω / ω_ref (with K(0) = 0: the first is 0)
    std::vector<cd> f; ///< normalised values, the first is 0
    std::vector<double> weight;
};

/// Residues (real coefficients of the basis) for fixed poles: least squares of Σ c φ = f.
Eigen::VectorXd residues(const Data& d, const std::vector<cd>& poles)
{
    const int n = realOrder(poles);
    const int m = static_cast<int>(d.s.size());
    Eigen::MatrixXd a(2 * m, n);
    Eigen::VectorXd b(2 * m);
    std::vector<cd> phi(static_cast<std::size_t>(n));
    for (int k = 0; k < m; ++k) {
        basis(poles, d.s[std::size_t(k)], phi.data());
        const double w = d.weight[std::size_t(k)];
        for (int c = 0; c < n; ++c) {
            a(2 * k, c) = w * phi[std::size_t(c)].real();
            a(2 * k + 1, c) = w * phi[std::size_t(c)].imag();
        }
        b(2 * k) = w * d.f[std::size_t(k)].real();
        b(2 * k + 1) = w * d.f[std::size_t(k)].imag();
    }
    return a.colPivHouseholderQr().solve(b);
}

/// One vector-fitting pole relocation.
std::vector<cd> relocate(const Data& d, const std::vector<cd>& poles)
{
    const int n = realOrder(poles);
    const int m = static_cast<int>(d.s.size());
    Eigen::MatrixXd a(2 * m, 2 * n);
    Eigen::VectorXd b(2 * m);
    std::vector<cd> phi(static_cast<std::size_t>(n));
    for (int k = 0; k < m; ++k) {
        basis(poles, d.s[std::size_t(k)], phi.data());
        const double w = d.weight[std::size_t(k)];
        const cd f = d.f[std::size_t(k)];
        for (int c = 0; c < n; ++c) {
            const cd p = phi[std::size_t(c)], q = -f * phi[std::size_t(c)];
            a(2 * k, c) = w * p.real();
            a(2 * k + 1, c) = w * p.imag();
            a(2 * k, n + c) = w * q.real();
            a(2 * k + 1, n + c) = w * q.imag();
        }
        b(2 * k) = w * f.real();
        b(2 * k + 1) = w * f.imag();
    }
    // Column scaling for the conditioning of the least squares.
    Eigen::VectorXd scale = a.colwise().norm().transpose();
    for (Eigen::Index c = 0; c < scale.size(); ++c)
        if (scale(c) > 0.0)
            a.col(c) /= scale(c);
    Eigen::VectorXd x = a.colPivHouseholderQr().solve(b);
    for (Eigen::Index c = 0; c < scale.size(); ++c)
        if (scale(c) > 0.0)
            x(c) /= scale(c);
    const Eigen::VectorXd ct = x.tail(n);
    // Zeros of σ: eig(A − b c̃ᵀ) with the real block form of the poles.
    Eigen::MatrixXd h = Eigen::MatrixXd::Zero(n, n);
    Eigen::VectorXd bb = Eigen::VectorXd::Zero(n);
    int c = 0;
    for (const cd& p : poles) {
        if (p.imag() == 0.0) {
            h(c, c) = p.real();
            bb(c) = 1.0;
            ++c;
        } else {
            h(c, c) = p.real();
            h(c, c + 1) = p.imag();
            h(c + 1, c) = -p.imag();
            h(c + 1, c + 1) = p.real();
            bb(c) = 2.0;
            c += 2;
        }
    }
    h -= bb * ct.transpose();
    return polesFromEigen(h);
}

RationalKernel assemble(const std::vector<cd>& poles, const Eigen::VectorXd& c, double wRef,
                        double fRef)
{
    RationalKernel k;
    int i = 0;
    for (const cd& p : poles) {
        k.poles.push_back(p * wRef);
        if (p.imag() == 0.0) {
            k.residues.emplace_back(c(i) * fRef * wRef, 0.0);
            ++i;
        } else {
            k.residues.push_back(cd(c(i), c(i + 1)) * fRef * wRef);
            i += 2;
        }
    }
    return k;
}

double fitError(const RationalKernel& k, const std::vector<double>& w, const std::vector<cd>& v)
{
    double e2 = 0.0, peak = 0.0;
    for (std::size_t i = 0; i < w.size(); ++i) {
        e2 += std::norm(k.evaluate(w[i]) - v[i]);
        peak = std::max(peak, std::abs(v[i]));
    }
    return peak > 0.0 ? std::sqrt(e2 / double(w.size())) / peak : 0.0;
}

} // namespace

int RationalKernel::order() const
{
    return realOrder(poles);
}

cd RationalKernel::evaluate(double omega) const
{
    const cd s(0.0, omega);
    cd sum = 0.0;
    for (std::size_t k = 0; k < poles.size(); ++k) {
        sum += residues[k] / (s - poles[k]);
        if (poles[k].imag() != 0.0)
            sum += std::conj(residues[k]) / (s - std::conj(poles[k]));
    }
    return sum;
}

double RationalKernel::impulse(double t) const
{
    double sum = 0.0;
    for (std::size_t k = 0; k < poles.size(); ++k) {
        const cd e = residues[k] * std::exp(poles[k] * t);
        sum += poles[k].imag() != 0.0 ? 2.0 * e.real() : e.real();
    }
    return sum;
}

RationalKernel fitRationalKernel(const std::vector<double>& omegas, const std::vector<cd>& values,
                                 const VectorFitOptions& o)
{
    DAVIT_REQUIRE(omegas.size() >= 3 && omegas.size() == values.size(),
                  "rational fit needs >= 3 frequencies with one value each",
                  std::to_string(omegas.size()) + " frequencies, " + std::to_string(values.size()) +
                      " values");
    DAVIT_REQUIRE(o.minOrder >= 2 && o.maxOrder >= o.minOrder && o.iterations >= 1,
                  "rational fit orders invalid",
                  std::to_string(o.minOrder) + " .. " + std::to_string(o.maxOrder),
                  "2 <= min <= max");
    for (std::size_t k = 0; k < omegas.size(); ++k)
        DAVIT_REQUIRE(omegas[k] > 0.0 && (k == 0 || omegas[k] > omegas[k - 1]) &&
                          std::isfinite(values[k].real()) && std::isfinite(values[k].imag()),
                      "rational fit data must be finite at ascending ω > 0",
                      "ω[" + std::to_string(k) + "] = " + num(omegas[k]));
    const double wRef = omegas.back();
    double fRef = 0.0;
    for (const cd& v : values)
        fRef = std::max(fRef, std::abs(v));
    RationalKernel best;
    if (fRef == 0.0)
        return best; // identically zero: no states
    Data d;
    if (o.zeroAtOrigin) {
        d.s.emplace_back(0.0, 0.0);
        d.f.emplace_back(0.0, 0.0);
        d.weight.push_back(std::sqrt(double(omegas.size()))); // K(0) = 0 weighs like the data
    }
    for (std::size_t k = 0; k < omegas.size(); ++k) {
        d.s.emplace_back(0.0, omegas[k] / wRef);
        d.f.push_back(values[k] / fRef);
        d.weight.push_back(1.0);
    }
    best.fitError = std::numeric_limits<double>::infinity();
    const double w0 = omegas.front() / wRef;
    for (int order = o.minOrder + (o.minOrder % 2); order <= o.maxOrder; order += 2) {
        std::vector<cd> poles;
        const int nPairs = order / 2;
        for (int k = 0; k < nPairs; ++k) {
            const double beta = nPairs == 1 ? 0.5 * (w0 + 1.0) : w0 + (1.0 - w0) * k / (nPairs - 1);
            poles.emplace_back(-beta / 100.0, beta);
        }
        for (int it = 0; it < o.iterations; ++it)
            poles = relocate(d, poles);
        const Eigen::VectorXd c = residues(d, poles);
        if (!c.allFinite())
            continue;
        RationalKernel k = assemble(poles, c, wRef, fRef);
        k.fitError = fitError(k, omegas, values);
        if (k.fitError < best.fitError)
            best = std::move(k);
        if (best.fitError <= o.tolerance)
            break;
    }
    if (!std::isfinite(best.fitError))
        throw NumericalError("rational fit of the retardation function failed at every order",
                             std::to_string(o.minOrder) + " .. " + std::to_string(o.maxOrder));
    return best;
}

int RadiationStateSpace::nComplexStates() const
{
    int n = 0;
    for (const MemoryEntry& e : entries)
        n += static_cast<int>(e.kernel.poles.size());
    return n;
}

double RadiationStateSpace::maxPoleMagnitude() const
{
    double m = 0.0;
    for (const MemoryEntry& e : entries)
        for (const cd& p : e.kernel.poles)
            m = std::max(m, std::abs(p));
    return m;
}

double RadiationStateSpace::maxFitError() const
{
    double m = 0.0;
    for (const MemoryEntry& e : entries)
        m = std::max(m, e.kernel.fitError);
    return m;
}

RadiationStateSpace fitRadiationStateSpace(const RadiationTable& table, const Eigen::MatrixXd& ainf,
                                           const StateSpaceOptions& o)
{
    table.validate();
    const int m = table.nModes();
    DAVIT_REQUIRE(ainf.rows() == m && ainf.cols() == m && ainf.allFinite(),
                  "state-space fit needs a finite A∞ of the table's size",
                  std::to_string(ainf.rows()) + " x " + std::to_string(ainf.cols()),
                  std::to_string(m) + " x " + std::to_string(m));
    RadiationStateSpace ss;
    ss.nModes = m;
    ss.addedMassInfinity = ainf;
    const std::size_t n = table.omegas.size();
    auto data = [&](int i, int j) {
        std::vector<cd> v(n);
        for (std::size_t k = 0; k < n; ++k)
            v[k] = cd(table.damping[k](i, j),
                      table.omegas[k] * (table.addedMass[k](i, j) - ainf(i, j)));
        return v;
    };
    std::vector<double> peak(std::size_t(m), 0.0);
    for (int i = 0; i < m; ++i)
        for (const cd& v : data(i, i))
            peak[std::size_t(i)] = std::max(peak[std::size_t(i)], std::abs(v));
    for (int i = 0; i < m; ++i)
        for (int j = 0; j < m; ++j) {
            const std::vector<cd> v = data(i, j);
            double p = 0.0;
            for (const cd& x : v)
                p = std::max(p, std::abs(x));
            if (!(p > o.pairThreshold * std::sqrt(peak[std::size_t(i)] * peak[std::size_t(j)])))
                continue;
            MemoryEntry e;
            e.row = i;
            e.col = j;
            e.kernel = fitRationalKernel(table.omegas, v, o.fit);
            if (e.kernel.fitError > o.fit.tolerance)
                ss.warnings.push_back("memory of modes (" + std::to_string(i + 1) + ", " +
                                      std::to_string(j + 1) + "): best rational fit error " +
                                      num(100.0 * e.kernel.fitError) + " % (order " +
                                      std::to_string(e.kernel.order()) + ") above the target " +
                                      num(100.0 * o.fit.tolerance) + " %");
            ss.entries.push_back(std::move(e));
        }
    return ss;
}

} // namespace davit
