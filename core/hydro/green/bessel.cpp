#include "hydro/green/bessel.h"

#include "hydro/green/quadrature.h"

#include <array>
#include <cmath>
#include <limits>
#include <numbers>

namespace davit {

namespace {
constexpr double kPiD = std::numbers::pi;
constexpr double kEuler = std::numbers::egamma;

// Ascending series (DLMF 10.2.2, 10.8.1) for 0 <= x <= 2: J0, J1 and the regular parts of Y0, Y1.
struct SmallSeries {
    double j0, j1, y0r, y1r;
};
SmallSeries smallSeries(double x)
{
    const double q = -0.25 * x * x; // (−x²/4)
    double j0 = 0.0, j1 = 0.0, s0 = 0.0, s1 = 0.0;
    double t0 = 1.0; // (−x²/4)^k / (k!)²
    double t1 = 1.0; // (−x²/4)^k / (k!(k+1)!)
    double hk = 0.0; // harmonic number H_k
    for (int k = 0; k < 40; ++k) {
        j0 += t0;
        j1 += t1;
        // Y0: (2/π)[(ln(x/2) + γ) J0 − Σ_{k>=1} H_k (−x²/4)^k/(k!)²]   (DLMF 10.8.2)
        s0 += hk * t0;
        // Y1: −(x/2π) Σ (ψ(k+1) + ψ(k+2)) (−x²/4)^k/(k!(k+1)!), ψ(k+1) = −γ + H_k
        s1 += (2.0 * (hk - kEuler) + 1.0 / (k + 1.0)) * t1;
        if (std::abs(t0) < 1e-18 && k > 2)
            break;
        t0 *= q / ((k + 1.0) * (k + 1.0));
        t1 *= q / ((k + 1.0) * (k + 2.0));
        hk += 1.0 / (k + 1.0);
    }
    SmallSeries r;
    r.j0 = j0;
    r.j1 = 0.5 * x * j1;
    r.y0r = (2.0 / kPiD) * (kEuler * j0 - s0);
    r.y1r = -(x / (2.0 * kPiD)) * s1;
    return r;
}

// Struve H0, H1 by their power series (DLMF 11.2.1), fine to ~3e-14 absolute for x <= 6.
double struveSeries(int n, double x)
{
    const double z = 0.5 * x, z2 = z * z;
    double term = n == 0 ? z / (0.25 * kPiD) : z2 / (0.25 * kPiD * 1.5);
    double s = 0.0;
    for (int k = 0; k < 80; ++k) {
        s += term;
        if (std::abs(term) < 1e-18 * std::abs(s))
            break;
        term *= n == 0 ? -z2 / ((k + 1.5) * (k + 1.5)) : -z2 / ((k + 1.5) * (k + 2.5));
    }
    return s;
}

// K_n(x) = H_n(x) − Y_n(x) by quadrature of DLMF 11.5.2 in u (x > 0).
double struveKQuadrature(int n, double x)
{
    const double uMax = std::asinh(45.0 / x) + 1.0;
    if (n == 0)
        return (2.0 / kPiD) *
               green::integrateAdaptive([x](double u) { return std::exp(-x * std::sinh(u)); }, 0.0,
                                        uMax, 1e-14);
    return (2.0 * x / kPiD) * green::integrateAdaptive(
                                  [x](double u) {
                                      const double c = std::cosh(u);
                                      return std::exp(-x * std::sinh(u)) * c * c;
                                  },
                                  0.0, uMax, 1e-14);
}

// Asymptotic (Hankel) expansions for x >= 30, DLMF 10.17.3: J_ν, Y_ν = sqrt(2/(πx)) (P cos χ ∓
// Q sin χ), χ = x − (ν/2 + 1/4)π, with P_ν = Σ_j (−1)^j c_2j /x^2j, Q_ν = Σ_j (−1)^j c_2j+1
// /x^2j+1, c_k = a_k(ν) = Π_{m<k} (4ν² − (2m+1)²) / (8(m+1)). The coefficients are computed at
// compile time and the sums taken by Horner in 1/x²: at x >= 30 the terms fall below 1e-17 by
// k = 17 (|c_17|/30^17 = 3.9e-18 and 4.1e-18 for ν = 0, 1), so k <= 16 is kept.
constexpr int kHankelN = 9; // P: c_0, c_2, ..., c_16; Q: c_1, c_3, ..., c_15
struct HankelCoefficients {
    double p[2][kHankelN]{}, q[2][kHankelN]{};
};
constexpr HankelCoefficients kHankel = [] {
    HankelCoefficients h;
    for (int nu = 0; nu < 2; ++nu) {
        double c = 1.0;
        for (int k = 0; k < 2 * kHankelN - 1; ++k) {
            const double sg = (k / 2) % 2 == 0 ? 1.0 : -1.0;
            if (k % 2 == 0)
                h.p[nu][k / 2] = sg * c;
            else
                h.q[nu][k / 2] = sg * c;
            c *= (4.0 * nu * nu - (2.0 * k + 1.0) * (2.0 * k + 1.0)) / (8.0 * (k + 1.0));
        }
    }
    return h;
}();

/// P_ν and Q_ν above, ν = 0 or 1, x >= 30.
inline void hankelPQ(int nu, double x, double& p, double& q)
{
    const double t = 1.0 / x, u = t * t;
    const double* cp = kHankel.p[nu];
    const double* cq = kHankel.q[nu];
    p = cp[kHankelN - 1];
    for (int j = kHankelN - 2; j >= 0; --j)
        p = p * u + cp[j];
    q = cq[kHankelN - 2];
    for (int j = kHankelN - 3; j >= 0; --j)
        q = q * u + cq[j];
    q *= t;
}

void hankelAsymptotic(int nu, double x, double& j, double& y)
{
    double p, q;
    hankelPQ(nu, x, p, q);
    const double chi = x - (0.5 * nu + 0.25) * kPiD;
    const double c = std::cos(chi), s = std::sin(chi);
    const double amp = std::sqrt(2.0 / (kPiD * x));
    j = amp * (p * c - q * s);
    y = amp * (p * s + q * c);
}

// K_0 ~ (2/π) Σ (−1)^m ((2m−1)!!)² / x^{2m+1};  K_1 ~ (2/π) Σ d_m / x^{2m}, d_{m+1} = (1−2m)(2m+1)
// d_m.
double struveKAsymptotic(int n, double x)
{
    const double ix2 = 1.0 / (x * x);
    double term = n == 0 ? 1.0 / x : 1.0, s = 0.0;
    for (int m = 0; m < 30; ++m) {
        s += term;
        const double next = n == 0 ? -term * (2.0 * m + 1.0) * (2.0 * m + 1.0) * ix2
                                   : term * (1.0 - 2.0 * m) * (2.0 * m + 1.0) * ix2;
        if (std::abs(next) < 1e-17 * std::abs(s) || std::abs(next) > std::abs(term))
            break;
        term = next;
    }
    return (2.0 / kPiD) * s;
}

constexpr double kTableEnd = 30.0;
constexpr int kIntervals = 30; // unit intervals [i, i+1)
constexpr int kDeg = 16;       // coefficients per interval

enum Fn { J0, J1, Y0, Y1, H0, H1, NFn };

struct BesselTables {
    // c[fn][interval][k]; on [0, 2) Y0, Y1 hold y0Regular, y1Regular.
    std::array<std::array<std::array<double, kDeg>, kIntervals>, NFn> c{};
    BesselTables()
    {
        for (int i = 0; i < kIntervals; ++i) {
            std::array<std::vector<double>, NFn> vals;
            for (auto& v : vals)
                v.resize(kDeg);
            for (int k = 0; k < kDeg; ++k) {
                const double x = i + 0.5 + 0.5 * green::chebyshevNode(k, kDeg);
                vals[J0][k] = reference::besselJ0(x);
                vals[J1][k] = reference::besselJ1(x);
                vals[Y0][k] = i < 2 ? reference::y0Regular(x) : reference::besselY0(x);
                vals[Y1][k] = i < 2 ? reference::y1Regular(x) : reference::besselY1(x);
                vals[H0][k] = reference::struveH0(x);
                vals[H1][k] = reference::struveH1(x);
            }
            for (int f = 0; f < NFn; ++f) {
                const auto cc = green::chebyshevCoefficients(vals[f]);
                for (int k = 0; k < kDeg; ++k)
                    c[f][i][k] = cc[k];
            }
        }
    }
};

const BesselTables& tables()
{
    static const BesselTables t;
    return t;
}

inline double tableEval(Fn f, double x)
{
    const int i = static_cast<int>(x);
    const double t = 2.0 * (x - i) - 1.0;
    return green::clenshaw(tables().c[f][i].data(), kDeg, t);
}
} // namespace

// ---------------------------------------------------------------------------------- reference
namespace reference {
double besselJ0(double x)
{
    x = std::abs(x);
    return x <= 2.0 ? smallSeries(x).j0 : std::cyl_bessel_j(0.0, x);
}
double besselJ1(double x)
{
    const double s = x < 0 ? -1.0 : 1.0;
    x = std::abs(x);
    return s * (x <= 2.0 ? smallSeries(x).j1 : std::cyl_bessel_j(1.0, x));
}
double y0Regular(double x)
{
    if (x <= 2.0)
        return smallSeries(x).y0r;
    return std::cyl_neumann(0.0, x) - (2.0 / kPiD) * std::log(0.5 * x) * std::cyl_bessel_j(0.0, x);
}
double y1Regular(double x)
{
    if (x <= 2.0)
        return smallSeries(x).y1r;
    return std::cyl_neumann(1.0, x) - (2.0 / kPiD) * std::log(0.5 * x) * std::cyl_bessel_j(1.0, x) +
           2.0 / (kPiD * x);
}
double besselY0(double x)
{
    if (x <= 0.0)
        return -std::numeric_limits<double>::infinity();
    if (x <= 2.0) {
        const SmallSeries s = smallSeries(x);
        return (2.0 / kPiD) * std::log(0.5 * x) * s.j0 + s.y0r;
    }
    return std::cyl_neumann(0.0, x);
}
double besselY1(double x)
{
    if (x <= 0.0)
        return -std::numeric_limits<double>::infinity();
    if (x <= 2.0) {
        const SmallSeries s = smallSeries(x);
        return (2.0 / kPiD) * std::log(0.5 * x) * s.j1 - 2.0 / (kPiD * x) + s.y1r;
    }
    return std::cyl_neumann(1.0, x);
}
double struveH0(double x)
{
    if (x < 0)
        return -struveH0(-x); // odd
    if (x <= 6.0)
        return struveSeries(0, x);
    return besselY0(x) + struveKQuadrature(0, x);
}
double struveH1(double x)
{
    x = std::abs(x); // even
    if (x <= 6.0)
        return struveSeries(1, x);
    return besselY1(x) + struveKQuadrature(1, x);
}
} // namespace reference

// --------------------------------------------------------------------------------------- fast
double besselJ0(double x)
{
    x = std::abs(x);
    if (x < kTableEnd)
        return tableEval(J0, x);
    double j, y;
    hankelAsymptotic(0, x, j, y);
    return j;
}
double besselJ1(double x)
{
    const double s = x < 0 ? -1.0 : 1.0;
    x = std::abs(x);
    if (x < kTableEnd)
        return s * tableEval(J1, x);
    double j, y;
    hankelAsymptotic(1, x, j, y);
    return s * j;
}
double besselY0(double x)
{
    if (!(x > 0.0))
        return x == 0.0 ? -std::numeric_limits<double>::infinity()
                        : std::numeric_limits<double>::quiet_NaN();
    if (x < 2.0)
        return (2.0 / kPiD) * std::log(0.5 * x) * tableEval(J0, x) + tableEval(Y0, x);
    if (x < kTableEnd)
        return tableEval(Y0, x);
    double j, y;
    hankelAsymptotic(0, x, j, y);
    return y;
}
double besselY1(double x)
{
    if (!(x > 0.0))
        return x == 0.0 ? -std::numeric_limits<double>::infinity()
                        : std::numeric_limits<double>::quiet_NaN();
    if (x < 2.0)
        return (2.0 / kPiD) * std::log(0.5 * x) * tableEval(J1, x) - 2.0 / (kPiD * x) +
               tableEval(Y1, x);
    if (x < kTableEnd)
        return tableEval(Y1, x);
    double j, y;
    hankelAsymptotic(1, x, j, y);
    return y;
}
void besselJY01(double x, double& j0, double& j1, double& y0, double& y1)
{
    if (x < kTableEnd) {
        const int i = static_cast<int>(x);
        const double t = 2.0 * (x - i) - 1.0;
        const BesselTables& tb = tables();
        j0 = green::clenshaw(tb.c[J0][i].data(), kDeg, t);
        j1 = green::clenshaw(tb.c[J1][i].data(), kDeg, t);
        y0 = green::clenshaw(tb.c[Y0][i].data(), kDeg, t);
        y1 = green::clenshaw(tb.c[Y1][i].data(), kDeg, t);
        if (x < 2.0) {
            const double l = (2.0 / kPiD) * std::log(0.5 * x);
            y0 += l * j0;
            y1 += l * j1 - 2.0 / (kPiD * x);
        }
        return;
    }
    // Hankel expansions of order 0 and 1 with one sine and cosine (χ1 = χ0 − π/2).
    double p0, q0, p1, q1;
    hankelPQ(0, x, p0, q0);
    hankelPQ(1, x, p1, q1);
    const double chi = x - 0.25 * kPiD;
    const double c = std::cos(chi), sn = std::sin(chi);
    const double amp = std::sqrt(2.0 / (kPiD * x));
    j0 = amp * (p0 * c - q0 * sn);
    y0 = amp * (p0 * sn + q0 * c);
    // cos χ1 = sin χ0, sin χ1 = −cos χ0
    j1 = amp * (p1 * sn + q1 * c);
    y1 = amp * (-p1 * c + q1 * sn);
}

double struveH0(double x)
{
    if (x < 0)
        return -struveH0(-x);
    if (x < kTableEnd)
        return tableEval(H0, x);
    double j, y;
    hankelAsymptotic(0, x, j, y);
    return y + struveKAsymptotic(0, x);
}
double struveH1(double x)
{
    x = std::abs(x);
    if (x < kTableEnd)
        return tableEval(H1, x);
    double j, y;
    hankelAsymptotic(1, x, j, y);
    return y + struveKAsymptotic(1, x);
}

} // namespace davit
