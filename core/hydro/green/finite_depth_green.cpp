#include "hydro/green/finite_depth_green.h"

#include "base/error.h"
#include "hydro/green/bessel.h"
#include "hydro/green/dispersion.h"
#include "hydro/green/finite_depth_tables.h"
#include "hydro/green/panel_rules.h"
#include "hydro/green/quadrature.h"
#include "hydro/green/wave_term.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

namespace davit {

namespace {
using cd = std::complex<double>;
constexpr double kPiD = std::numbers::pi;
constexpr double kNear = 1.0; ///< near region R <= kNear h (tables C1, C2)
constexpr double kFar = 12.0; ///< E tabulated on kNear h < R <= kFar h, neglected beyond
constexpr int kOrder = 12;    ///< Gauss points per piece of the μ rules

struct MuRule {
    std::vector<double> mu, w;
    void add(double a, double b)
    {
        if (!(b > a))
            return;
        const green::GaussRule& r = green::gaussLegendre(kOrder);
        const double m = 0.5 * (a + b), d = 0.5 * (b - a);
        for (int i = 0; i < kOrder; ++i) {
            mu.push_back(m + d * r.x[static_cast<std::size_t>(i)]);
            w.push_back(d * r.w[static_cast<std::size_t>(i)]);
        }
    }
    /// Pieces from `from` toward `to` (either direction), the first of width `first`, doubling up
    /// to `cap`; a last sliver shorter than a quarter piece is merged.
    void graded(double from, double to, double first, double cap)
    {
        const double dir = to > from ? 1.0 : -1.0;
        double p = from, width = std::min(first, cap);
        while (dir * (to - p) > 0.0) {
            double e = p + dir * width;
            if (dir * (to - e) < 0.25 * width)
                e = to;
            add(std::min(p, e), std::max(p, e));
            p = e;
            width = std::min(2.0 * width, cap);
        }
    }
    /// PV rule on [lo, hi] for a simple pole at a: one Gauss piece symmetric about a (the
    /// odd part of the integrand about a, which carries the pole, cancels in it), graded
    /// pieces outside.
    void principalValue(double a, double lo, double hi, double cap)
    {
        const double d = std::min({a - lo, hi - a, cap});
        add(a - d, a + d);
        graded(a + d, hi, d, cap);
        graded(a - d, lo, d, cap);
    }
};

/// The integrands of the near tables (finite_depth_green.h): with q = (μ+K)/(μ−K),
/// E = e^{−2μh}, and the denominator 2e^{−μh}(μ sinh μh − K cosh μh) written about its zero k0,
///   fd1 = (μ+K)(e^{μv} + e^{−μ(v+4h)}) / den,   deep1 = q e^{μv},   v = z+ζ ∈ [−2h, 0],
///   fd2 = (μ+K)(e^{μ(w−2h)} + e^{−μ(w+2h)}) / den,                 w = |z−ζ| ∈ [0, h],
///   C1 = PV ∫ (fd1 − deep1) J0(μR) dμ,  C2 = PV ∫ fd2 J0(μR) dμ;
/// beyond μ = L (past both poles) fd1 − deep1 = q[e^{−μ(v+4h)} + q e^{μ(v−2h)}]/(1 − qE)
/// without cancellation. K = 0: q = 1, den = μ(1 − E), and each table carries
/// −∫ e^{−μh}/(μh) dμ on its fd nodes (C2 also −(2/h) ln 2) so that the sum is W0.
struct NearIntegrands {
    double K, h, k0, E0;
    double den(double mu) const
    {
        const double t = mu - k0, e = std::expm1(-2.0 * h * t);
        return t - E0 * ((k0 + K) * e + t * (1.0 + e));
    }
};

class NearSum : public green::SeparableSum {
public:
    enum Kind { kFd, kDeep, kTail };
    NearSum(const NearIntegrands& f, bool first, const MuRule& fd, const MuRule& deep,
            const MuRule& tail)
        : m_f(f), m_first(first)
    {
        auto put = [&](const MuRule& r, Kind k) {
            for (std::size_t i = 0; i < r.mu.size(); ++i) {
                m_mu.push_back(r.mu[i]);
                m_w.push_back(r.w[i]);
                m_kind.push_back(k);
            }
        };
        put(fd, kFd);
        if (first)
            put(deep, kDeep);
        put(tail, kTail);
        if (f.K == 0.0) {
            double reg = 0.0;
            for (std::size_t i = 0; i < m_mu.size(); ++i)
                if (m_kind[i] != kDeep)
                    reg -= m_w[i] * std::exp(-m_mu[i] * f.h) / (m_mu[i] * f.h);
            m_constant = reg - (first ? 0.0 : 2.0 / f.h * std::numbers::ln2);
        }
    }
    int size() const override { return static_cast<int>(m_mu.size()) + 1; }
    void rowR(double R, double* a, double* da) const override
    {
        for (std::size_t i = 0; i < m_mu.size(); ++i) {
            const double x = m_mu[i] * R;
            a[i] = besselJ0(x);
            da[i] = -m_mu[i] * besselJ1(x);
        }
        a[m_mu.size()] = 1.0; // the constant term
        da[m_mu.size()] = 0.0;
    }
    void colS(double s, double* b, double* db) const override
    {
        const double K = m_f.K, h = m_f.h;
        for (std::size_t i = 0; i < m_mu.size(); ++i) {
            const double mu = m_mu[i];
            // first: s = v = z+ζ; second: s = w = |z−ζ|.
            const double e1 = m_first ? std::exp(mu * s) : std::exp(mu * (s - 2.0 * h));
            const double e2 =
                m_first ? std::exp(-mu * (s + 4.0 * h)) : std::exp(-mu * (s + 2.0 * h));
            double f = 0.0, fs = 0.0;
            if (m_kind[i] == kFd || (m_kind[i] == kTail && !m_first)) {
                const double c = (mu + K) / m_f.den(mu);
                f = c * (e1 + e2);
                fs = c * mu * (e1 - e2);
            } else if (m_kind[i] == kDeep) {
                const double q = K == 0.0 ? 1.0 : (mu + K) / (mu - K);
                f = -q * e1;
                fs = -q * mu * e1;
            } else { // tail of C1: fd1 − deep1 in closed form
                const double q = K == 0.0 ? 1.0 : (mu + K) / (mu - K);
                const double E = std::exp(-2.0 * mu * h), e3 = std::exp(mu * (s - 2.0 * h));
                const double c = q / (1.0 - q * E);
                f = c * (e2 + q * e3);
                fs = c * mu * (q * e3 - e2);
            }
            b[i] = m_w[i] * f;
            db[i] = m_w[i] * fs;
        }
        b[m_mu.size()] = m_constant;
        db[m_mu.size()] = 0.0;
    }

private:
    NearIntegrands m_f;
    bool m_first;
    std::vector<double> m_mu, m_w;
    std::vector<Kind> m_kind;
    double m_constant = 0.0;
};

/// E(R, s) = 2 Σ_n C_n cos(k_n s) K0(k_n R) (finite_depth_green.h), R >= kNear h.
class FarSum : public green::SeparableSum {
public:
    FarSum(double K, double h)
    {
        // e^{−k_n R} < 1e-18 at R = kNear h for k_n >= (n − ½)π/h: n > 41/(π kNear) + ½.
        const int n = static_cast<int>(std::ceil(41.0 / (kPiD * kNear) + 0.5));
        m_k = evanescentWaveNumbers(n, K, h);
        for (const double k : m_k)
            m_c.push_back(2.0 * (k * k + K * K) / (h * (k * k + K * K) - K));
    }
    int size() const override { return static_cast<int>(m_k.size()); }
    void rowR(double R, double* a, double* da) const override
    {
        for (std::size_t i = 0; i < m_k.size(); ++i) {
            a[i] = std::cyl_bessel_k(0.0, m_k[i] * R);
            da[i] = -m_k[i] * std::cyl_bessel_k(1.0, m_k[i] * R);
        }
    }
    void colS(double s, double* b, double* db) const override
    {
        for (std::size_t i = 0; i < m_k.size(); ++i) {
            b[i] = m_c[i] * std::cos(m_k[i] * s);
            db[i] = -m_c[i] * m_k[i] * std::sin(m_k[i] * s);
        }
    }

private:
    std::vector<double> m_k, m_c;
};
} // namespace

struct FiniteDepthGreen::Tables {
    green::FdTable c1, c2, e;
    double A0 = 0.0; ///< k0² / (h(k0² − K²) + K)
    double E0 = 1.0; ///< e^{−2 k0 h}
};

FiniteDepthGreen::FiniteDepthGreen(double K, double h) : m_K(K), m_h(h)
{
    DAVIT_REQUIRE(std::isfinite(h) && h > 0.0, "finite-depth Green function: depth invalid",
                  std::to_string(h) + " m", "finite, > 0", "give the water depth in metres");
    DAVIT_REQUIRE(std::isfinite(K) && K >= 0.0, "finite-depth Green function: K = ω²/g invalid",
                  std::to_string(K) + " 1/m", "finite, >= 0", "pass K = ω²/g");
    DAVIT_REQUIRE(K * h <= kMaxKh, "finite-depth Green function: Kh beyond the table range",
                  "Kh = " + std::to_string(K * h), "<= " + std::to_string(kMaxKh),
                  "the water is deep at this frequency: use the deep-water Green function");
    auto t = std::make_unique<Tables>();
    m_k0 = K > 0.0 ? propagatingWaveNumber(K, h) : 0.0;
    t->E0 = std::exp(-2.0 * m_k0 * h);
    if (K > 0.0) {
        const double sech2 = 4.0 * t->E0 / ((1.0 + t->E0) * (1.0 + t->E0));
        t->A0 = m_k0 * m_k0 / (h * m_k0 * m_k0 * sech2 + K);
    }
    // μ rules: fd part PV about k0 on [0, L], deep part PV about K on [0, L], L = k0 + δ past
    // both poles; the tail from L graded up to pieces of 1/h, then doubling to L + 64/h
    // (the integrands decay at least like e^{−μh}).
    const double cap = 1.0 / h;
    MuRule fd, deep, tail;
    double L = cap;
    if (K > 0.0) {
        const double d = std::min(m_k0, cap);
        L = m_k0 + d;
        fd.principalValue(m_k0, 0.0, L, cap);
        deep.principalValue(K, 0.0, L, cap);
        tail.graded(L, L + 2.0 * cap, d, cap);
    } else {
        fd.add(0.0, L);
        deep.add(0.0, L);
        tail.add(L, L + 2.0 * cap);
    }
    tail.graded(L + 2.0 * cap, L + 64.0 * cap, 2.0 * cap, 32.0 * cap);
    const NearIntegrands f{K, h, m_k0, t->E0};
    const double tol0 = 1e-9 / h, tol1 = 1e-9 / (h * h);
    green::fitTable(t->c1, NearSum(f, true, fd, deep, tail), 0.0, kNear * h, -2.0 * h, 0.0,
                    0.25 * h, 4, tol0, tol1);
    green::fitTable(t->c2, NearSum(f, false, fd, deep, tail), 0.0, kNear * h, 0.0, h, 0.25 * h, 2,
                    tol0, tol1);
    green::fitTable(t->e, FarSum(K, h), kNear * h, kFar * h, 0.0, 2.0 * h, 0.5 * h, 4, tol0, tol1);
    m_tables = std::move(t);
}

FiniteDepthGreen::~FiniteDepthGreen() = default;
FiniteDepthGreen::FiniteDepthGreen(FiniteDepthGreen&&) noexcept = default;
FiniteDepthGreen& FiniteDepthGreen::operator=(FiniteDepthGreen&&) noexcept = default;

int FiniteDepthGreen::nPatches() const
{
    return static_cast<int>(m_tables->c1.patches.size() + m_tables->c2.patches.size() +
                            m_tables->e.patches.size());
}

FiniteDepthGreenValue FiniteDepthGreen::evaluate(const Eigen::Vector3d& x,
                                                 const Eigen::Vector3d& xi) const
{
    const double h = m_h, K = m_K;
    const double allow = 1e-9 * (1.0 + h);
    DAVIT_REQUIRE(x.z() <= allow && xi.z() <= allow && x.z() >= -h - allow &&
                      xi.z() >= -h - allow && x.allFinite() && xi.allFinite(),
                  "finite-depth Green function: point outside the water",
                  "z = " + std::to_string(x.z() > 0.0 || x.z() < -h ? x.z() : xi.z()) + " m",
                  "-" + std::to_string(h) + " <= z <= 0",
                  "cut the mesh at the waterline and keep it above the sea floor");
    const double z = std::clamp(x.z(), -h, 0.0), zeta = std::clamp(xi.z(), -h, 0.0);
    const double dx = x.x() - xi.x(), dy = x.y() - xi.y();
    const double R = std::sqrt(dx * dx + dy * dy);
    const double v = z + zeta, w = std::abs(z - zeta), sg = z >= zeta ? 1.0 : -1.0;
    DAVIT_REQUIRE(R > 0.0 || v < 0.0, "finite-depth Green function at its singular point",
                  "x = ξ on z = 0", "distinct points", "integrate over the panel instead");
    const Tables& t = *m_tables;
    double re = 0.0, reR = 0.0, reZ = 0.0, reZeta = 0.0;
    double im = 0.0, imR = 0.0, imZ = 0.0, imZeta = 0.0;
    // ĉ(s) = cosh k0(s+h)/cosh k0h, ŝ(s) = sinh k0(s+h)/cosh k0h.
    double cz = 0.0, sz = 0.0, czeta = 0.0, szeta = 0.0;
    if (K > 0.0) {
        const double ez = std::exp(m_k0 * z), ezeta = std::exp(m_k0 * zeta);
        const double n = 1.0 / (1.0 + t.E0);
        cz = (ez + t.E0 / ez) * n;
        sz = (ez - t.E0 / ez) * n;
        czeta = (ezeta + t.E0 / ezeta) * n;
        szeta = (ezeta - t.E0 / ezeta) * n;
    }
    const double a = -2.0 * kPiD * t.A0, ak = a * m_k0;
    if (R <= kNear * h) {
        double c1[3], c2[3];
        t.c1.eval(R, v, c1);
        t.c2.eval(R, w, c2);
        re = c1[0] + c2[0];
        reR = c1[1] + c2[1];
        reZ = c1[2] + sg * c2[2];
        reZeta = c1[2] - sg * c2[2];
        if (K > 0.0) {
            const WaveTerm d = deepWaveTerm(K * R, K * v);
            re += 2.0 * K * d.F;
            reR += 2.0 * K * K * d.Fh;
            reZ += 2.0 * K * K * d.Fv;
            reZeta += 2.0 * K * K * d.Fv;
            const double j0 = besselJ0(m_k0 * R), j1 = besselJ1(m_k0 * R);
            im = a * cz * czeta * j0;
            imR = -ak * cz * czeta * j1;
            imZ = ak * sz * czeta * j0;
            imZeta = ak * cz * szeta * j0;
        }
    } else {
        if (K > 0.0) {
            double j0, j1, y0, y1;
            besselJY01(m_k0 * R, j0, j1, y0, y1);
            const double cc = cz * czeta;
            re = a * cc * y0;
            im = a * cc * j0;
            reR = -ak * cc * y1;
            imR = -ak * cc * j1;
            reZ = ak * sz * czeta * y0;
            imZ = ak * sz * czeta * j0;
            reZeta = ak * cz * szeta * y0;
            imZeta = ak * cz * szeta * j0;
        } else {
            re = -2.0 / h * std::log(R / h);
            reR = -2.0 / (h * R);
        }
        if (R <= kFar * h) {
            double e1[3], e2[3];
            t.e.eval(R, v + 2.0 * h, e1);
            t.e.eval(R, w, e2);
            re += e1[0] + e2[0];
            reR += e1[1] + e2[1];
            reZ += e1[2] + sg * e2[2];
            reZeta += e1[2] - sg * e2[2];
        }
        // − 1/r − 1/r₁ − 1/r₂
        const double d0 = z - zeta, d2 = v + 2.0 * h;
        const double q0 = 1.0 / std::sqrt(R * R + d0 * d0), q1 = 1.0 / std::sqrt(R * R + v * v),
                     q2 = 1.0 / std::sqrt(R * R + d2 * d2);
        const double i0 = q0 * q0 * q0, i1 = q1 * q1 * q1, i2 = q2 * q2 * q2;
        re -= q0 + q1 + q2;
        reR += R * (i0 + i1 + i2);
        reZ += d0 * i0 + v * i1 + d2 * i2;
        reZeta += -d0 * i0 + v * i1 + d2 * i2;
    }
    FiniteDepthGreenValue out;
    out.value = cd(re, im);
    const cd dR(reR, imR);
    if (R > 0.0) {
        const double iR = 1.0 / R;
        out.gradField.x() = dR * (dx * iR);
        out.gradField.y() = dR * (dy * iR);
    } else {
        out.gradField.x() = 0.0;
        out.gradField.y() = 0.0;
    }
    out.gradField.z() = cd(reZ, imZ);
    out.dSourceZ = cd(reZeta, imZeta);
    return out;
}

} // namespace davit

namespace davit {

WavePanelIntegrals FiniteDepthGreen::panel(const Eigen::Vector3d& x, const Eigen::Vector3d* corners,
                                           int n, const PanelGeometry& g,
                                           const WavePanelOptions& opt) const
{
    Eigen::Vector3d p[4];
    for (int k = 0; k < n; ++k) {
        p[k] = corners[k] - g.normal.dot(corners[k] - g.centroid) * g.normal;
        // The flat version of a warped waterline or floor panel may poke out of the water by
        // round-off (as in deepWavePanel); W is defined for −h <= z <= 0 only.
        p[k].z() = std::clamp(p[k].z(), -m_h, 0.0);
    }
    // The rules' wave number: W varies on the scale of the wave (1/k0) and on that of the
    // depth (its singularities other than the free-surface image's lie >= h away); with
    // max(k0, 1/h) a panel larger than h/4 never takes the one-point rule, nor one larger than
    // h the 2 x 2 rule (centroid error <= 1e-3 of W at radius h/4, measured).
    const double kOsc = std::max(m_K > 0.0 ? m_k0 : 0.0, 1.0 / m_h);
    return green::integrateWavePanel(x, p, n, g, kOsc, opt,
                                     [&](const Eigen::Vector3d& xi) { return evaluate(x, xi); });
}

WavePanelIntegrals FiniteDepthGreen::panel(const Eigen::Vector3d& x, const Eigen::Vector3d* corners,
                                           int n, const PanelGeometry& g) const
{
    return panel(x, corners, n, g, WavePanelOptions{});
}

} // namespace davit
