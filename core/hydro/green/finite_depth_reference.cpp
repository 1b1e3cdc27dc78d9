// The slow, independent evaluations of the finite-depth wave part W (finite_depth_green.h):
// adaptive quadrature of the defining integral, and John's eigenfunction series. Neither uses
// the tables or the C1/C2/E split of the fast path.
#include "base/error.h"
#include "hydro/green/bessel.h"
#include "hydro/green/dispersion.h"
#include "hydro/green/finite_depth_green.h"
#include "hydro/green/quadrature.h"
#include "hydro/green/wave_term.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

namespace davit {

namespace {
using cd = std::complex<double>;
constexpr double kPiD = std::numbers::pi;

struct Points {
    double dx, dy, R, z, zeta;
};

Points checkedPoints(const Eigen::Vector3d& x, const Eigen::Vector3d& xi, double K, double h,
                     const char* who)
{
    DAVIT_REQUIRE(std::isfinite(h) && h > 0.0, std::string(who) + ": water depth invalid",
                  std::to_string(h) + " m", "finite, > 0", "give the water depth in metres");
    DAVIT_REQUIRE(std::isfinite(K) && K >= 0.0, std::string(who) + ": K = ω²/g invalid",
                  std::to_string(K) + " 1/m", "finite, >= 0", "pass K = ω²/g");
    DAVIT_REQUIRE(K * h <= 40.0, std::string(who) + ": Kh beyond the reference range",
                  std::to_string(K * h), "<= 40", "compare with deepWaveTermReference");
    for (const Eigen::Vector3d* p : {&x, &xi})
        DAVIT_REQUIRE(p->allFinite() && p->z() <= 0.0 && p->z() >= -h,
                      std::string(who) + ": point outside the water",
                      "z = " + std::to_string(p->z()) + " m",
                      "-" + std::to_string(h) + " <= z <= 0", "pass points in the fluid");
    Points p;
    p.dx = x.x() - xi.x();
    p.dy = x.y() - xi.y();
    p.R = std::hypot(p.dx, p.dy);
    p.z = x.z();
    p.zeta = xi.z();
    return p;
}

// W&L 13.18 with numerator and denominator multiplied by 2e^{−μh} (a literal rewrite that
// cannot overflow): 2 e^{−μh} cosh μ(z+h) = e^{μz} + e^{−μ(z+2h)}, and
// 2 e^{−μh}(μ sinh μh − K cosh μh) = μ(1 − e^{−2μh}) − K(1 + e^{−2μh}).
// kind: 0 value, 1 ∂/∂R, 2 ∂/∂z, 3 ∂/∂ζ.
struct Integrand {
    double R, z, zeta, h, K;
    double num(double mu, int kind) const
    {
        const double a = std::exp(mu * z), b = std::exp(-mu * (z + 2.0 * h));
        const double c = std::exp(mu * zeta), d = std::exp(-mu * (zeta + 2.0 * h));
        const double fz = kind == 2 ? mu * (a - b) : a + b;
        const double fzeta = kind == 3 ? mu * (c - d) : c + d;
        return fz * fzeta;
    }
    double k0 = 0.0, E0 = 0.0; ///< the propagating root and e^{−2 k0 h}
    /// μ(1 − e^{−2μh}) − K(1 + e^{−2μh}) minus its value 0 at μ = k0, so that it is accurate
    /// relative to t = μ − k0 near the pole (the direct form has an absolute round-off of
    /// ~1e-16 k0 there, and the adaptive rule chases that noise into the pole):
    ///   t − e^{−2k0h} [(k0 + K) expm1(−2ht) + t e^{−2ht}].
    double den(double mu) const
    {
        const double t = mu - k0, e = std::expm1(-2.0 * h * t);
        return t - E0 * ((k0 + K) * e + t * (1.0 + e));
    }
    double dden(double mu) const
    {
        const double E = std::exp(-2.0 * mu * h);
        return (1.0 - E) + 2.0 * h * (mu + K) * E;
    }
    double bessel(double mu, int kind) const
    {
        return kind == 1 ? -mu * besselJ1(mu * R) : besselJ0(mu * R);
    }
    /// the finite-depth integrand (K > 0: (μ+K) num / den; K = 0: num / (1 − e^{−2μh}))
    double finite(double mu, int kind) const
    {
        if (K == 0.0)
            return num(mu, kind) / -std::expm1(-2.0 * mu * h) * bessel(mu, kind);
        return (mu + K) * num(mu, kind) / den(mu) * bessel(mu, kind);
    }
    /// the deep-water integrand (μ+K)/(μ−K) e^{μ(z+ζ)}, whose PV integral is 1/r₁ + 2K F
    double deep(double mu, int kind) const
    {
        const double e = std::exp(mu * (z + zeta)) * (kind >= 2 ? mu : 1.0);
        return (K == 0.0 ? 1.0 : (mu + K) / (mu - K)) * e * bessel(mu, kind);
    }
    double residueFinite(double k0, int kind) const
    {
        return (k0 + K) * num(k0, kind) / dden(k0) * bessel(k0, kind);
    }
    double residueDeep(int kind) const
    {
        return 2.0 * K * std::exp(K * (z + zeta)) * (kind >= 2 ? K : 1.0) * bessel(K, kind);
    }
};

// Re of one component: PV ∫₀^∞ (finite − deep) dμ, both poles subtracted on [0, L]:
//   PV ∫₀^L ρ/(μ − a) dμ = ρ ln((L − a)/a),
// breakpoints at the poles (no node on them), then the tail [L, M] where the difference has
// decayed below 1e-19 of its scale (rate >= h).
double principalValue(const Integrand& f, double k0, int kind, double scale)
{
    const double h = f.h, K = f.K;
    const double tol = 1e-12, abs = 1e-15 * scale;
    if (K == 0.0) {
        // Zero frequency: the integrand ~ 2/(μh) at μ → 0; the regularising −(2/(μh)) e^{−μh}
        // for the value (the constant −(2/h)(ln 2 − γ) is added by the caller).
        auto g = [&](double mu) {
            const double reg = kind == 0 ? 2.0 / (mu * h) * std::exp(-mu * h) : 0.0;
            return f.finite(mu, kind) - f.deep(mu, kind) - reg;
        };
        double s = 0.0, a = 0.0;
        for (double b : {0.01 / h, 0.1 / h, 1.0 / h, 5.0 / h, 15.0 / h, 50.0 / h}) {
            s += green::integrateAdaptive(g, a, b, tol, abs);
            a = b;
        }
        return s;
    }
    const double rk0 = f.residueFinite(k0, kind), rK = f.residueDeep(kind);
    // The bracket below carries a round-off of ~1e-16 |ρ| near the poles: no piece is asked
    // for more than 1e-15 of the larger residue.
    const double absP = std::max(abs, 1e-15 * std::max(std::abs(rk0), std::abs(rK)));
    const double L = 2.0 * k0 + 1.0 / h;
    auto g = [&](double mu) {
        return f.finite(mu, kind) - rk0 / (mu - k0) - (f.deep(mu, kind) - rK / (mu - K));
    };
    double s = rk0 * std::log((L - k0) / k0) - rK * std::log((L - K) / K);
    // In pieces of ~1/h so that the oscillation of J0(μR) is resolved from the start.
    auto pieces = [&](auto&& fn, double a, double b) {
        const int n = std::max(1, static_cast<int>(std::ceil((b - a) * h)));
        double sum = 0.0;
        for (int i = 0; i < n; ++i)
            sum += green::integrateAdaptive(fn, a + (b - a) * i / n, a + (b - a) * (i + 1) / n, tol,
                                            absP);
        return sum;
    };
    s += pieces(g, 0.0, K);
    // Between the poles (k0 − K ≈ 2K e^{−2Kh}): skipped when narrower than 1e-9 k0, where its
    // bounded integrand contributes < 1e-9 k0 |g| and Gauss nodes would round onto the poles.
    if (k0 - K > 1e-9 * k0)
        s += green::integrateAdaptive(g, K, k0, tol, absP);
    s += pieces(g, k0, L);
    auto tail = [&](double mu) { return f.finite(mu, kind) - f.deep(mu, kind); };
    for (int i = 0; i < 45; ++i)
        s += green::integrateAdaptive(tail, L + i / h, L + (i + 1) / h, tol, abs);
    return s;
}
} // namespace

FiniteDepthGreenValue finiteDepthGreenReference(const Eigen::Vector3d& x, const Eigen::Vector3d& xi,
                                                double K, double h)
{
    const Points p = checkedPoints(x, xi, K, h, "finite-depth Green reference");
    DAVIT_REQUIRE(p.R > 0.0 || p.z + p.zeta < 0.0,
                  "finite-depth Green reference at its singular point", "x = ξ on z = 0",
                  "distinct points", "integrate over the panel instead");
    Integrand f{p.R, p.z, p.zeta, h, K};
    const double k0 = K > 0.0 ? propagatingWaveNumber(K, h) : 0.0;
    f.k0 = k0;
    f.E0 = std::exp(-2.0 * k0 * h);
    const double s1 = 1.0 / h + K;
    double re[4], im[4];
    for (int kind = 0; kind < 4; ++kind) {
        re[kind] = principalValue(f, k0, kind, kind == 0 ? s1 : s1 * s1);
        im[kind] = K > 0.0 ? -kPiD * f.residueFinite(k0, kind) : 0.0;
    }
    if (K > 0.0) {
        const WaveTerm w = deepWaveTermReference(K * p.R, K * (p.z + p.zeta));
        re[0] += 2.0 * K * w.F;
        re[1] += 2.0 * K * K * w.Fh;
        re[2] += 2.0 * K * K * w.Fv;
        re[3] += 2.0 * K * K * w.Fv;
    } else {
        re[0] -= 2.0 / h * std::numbers::ln2; // ∫₀^∞ (J0(t) − e^{−t})/t dt = ln 2
    }
    FiniteDepthGreenValue out;
    out.value = cd(re[0], im[0]);
    const cd dR(re[1], im[1]);
    out.gradField.x() = p.R > 0.0 ? dR * (p.dx / p.R) : cd(0.0);
    out.gradField.y() = p.R > 0.0 ? dR * (p.dy / p.R) : cd(0.0);
    out.gradField.z() = cd(re[2], im[2]);
    out.dSourceZ = cd(re[3], im[3]);
    return out;
}

FiniteDepthGreenValue finiteDepthGreenSeries(const Eigen::Vector3d& x, const Eigen::Vector3d& xi,
                                             double K, double h, int nTerms)
{
    const Points p = checkedPoints(x, xi, K, h, "finite-depth Green series");
    DAVIT_REQUIRE(p.R > 0.0, "finite-depth Green series at R = 0", "R = 0", "> 0",
                  "use finiteDepthGreenReference");
    const double R = p.R, z = p.z, zeta = p.zeta;
    cd g(0.0), gR(0.0), gz(0.0), gzeta(0.0);
    if (K > 0.0) {
        const double k0 = propagatingWaveNumber(K, h);
        // A0 ĉ(z) ĉ(ζ) = (k0² − K²) cosh k0(z+h) cosh k0(ζ+h) / (h(k0² − K²) + K), in the scaled
        // form e^{k0(z+ζ)} (1 + e^{−2k0(z+h)})(1 + e^{−2k0(ζ+h)}) k0² / (1 + e^{−2k0h})² / (...)
        const double E = std::exp(-2.0 * k0 * h);
        const double sech2 = 4.0 * E / ((1.0 + E) * (1.0 + E));
        const double A0 = k0 * k0 / (h * k0 * k0 * sech2 + K);
        auto chat = [&](double s) {
            return std::exp(k0 * s) * (1.0 + std::exp(-2.0 * k0 * (s + h))) / (1.0 + E);
        };
        auto shat = [&](double s) {
            return std::exp(k0 * s) * (1.0 - std::exp(-2.0 * k0 * (s + h))) / (1.0 + E);
        };
        const double j0 = reference::besselJ0(k0 * R), j1 = reference::besselJ1(k0 * R);
        const double y0 = reference::besselY0(k0 * R), y1 = reference::besselY1(k0 * R);
        const double a = -2.0 * kPiD * A0;
        g = a * chat(z) * chat(zeta) * cd(y0, j0);
        gR = -a * k0 * chat(z) * chat(zeta) * cd(y1, j1);
        gz = a * k0 * shat(z) * chat(zeta) * cd(y0, j0);
        gzeta = a * k0 * chat(z) * shat(zeta) * cd(y0, j0);
    } else {
        g = -2.0 / h * std::log(R / h);
        gR = -2.0 / (h * R);
    }
    const std::vector<double> kn = evanescentWaveNumbers(nTerms, K, h);
    for (const double k : kn) {
        const double Cn = (k * k + K * K) / (h * (k * k + K * K) - K);
        const double k0R = std::cyl_bessel_k(0.0, k * R), k1R = std::cyl_bessel_k(1.0, k * R);
        const double cz = std::cos(k * (z + h)), czeta = std::cos(k * (zeta + h));
        const double sz = std::sin(k * (z + h)), szeta = std::sin(k * (zeta + h));
        g += 4.0 * Cn * cz * czeta * k0R;
        gR += -4.0 * Cn * k * cz * czeta * k1R;
        gz += -4.0 * Cn * k * sz * czeta * k0R;
        gzeta += -4.0 * Cn * k * cz * szeta * k0R;
    }
    // W = G − 1/r − 1/r₁ − 1/r₂
    const double d0 = z - zeta, d1 = z + zeta, d2 = z + zeta + 2.0 * h;
    const double r0 = std::hypot(R, d0), r1 = std::hypot(R, d1), r2 = std::hypot(R, d2);
    const double i0 = 1.0 / (r0 * r0 * r0), i1 = 1.0 / (r1 * r1 * r1), i2 = 1.0 / (r2 * r2 * r2);
    g -= 1.0 / r0 + 1.0 / r1 + 1.0 / r2;
    gR += R * (i0 + i1 + i2);
    gz += d0 * i0 + d1 * i1 + d2 * i2;
    gzeta += -d0 * i0 + d1 * i1 + d2 * i2;
    FiniteDepthGreenValue out;
    out.value = g;
    out.gradField.x() = gR * (p.dx / R);
    out.gradField.y() = gR * (p.dy / R);
    out.gradField.z() = gz;
    out.dSourceZ = gzeta;
    return out;
}

} // namespace davit
