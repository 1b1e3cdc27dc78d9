#include "motion/roll_damping.h"

#include "base/error.h"
#include "base/units.h"
#include "motion/rigid_body.h"

#include <Eigen/Geometry>

#include <cmath>
#include <cstdio>

namespace davit {

namespace {

std::string fmt(const char* f, double a, double b = 0, double c = 0)
{
    char buf[256];
    std::snprintf(buf, sizeof buf, f, a, b, c);
    return buf;
}

/// Kawahara et al. (2011) eddy coefficient C_R.
double eddyCoefficient(double cb, double cm, double bd, double ogd)
{
    const double fe1 = (-0.0182 * cb + 0.0155) * std::pow(bd - 1.8, 3);
    const double fe2 = -79.414 * std::pow(cb, 4) + 215.695 * std::pow(cb, 3) - 215.883 * cb * cb +
                       93.894 * cb - 14.848;
    const double ae = fe1 + fe2;
    const double be1 = (3.98 * cb - 5.1525) * (-0.2 * bd + 1.6) * ogd *
                       ((0.9717 * cb * cb - 1.55 * cb + 0.723) * ogd + 0.04567 * cb + 0.9408);
    const double be2 =
        (0.25 * ogd + 0.95) * ogd - 219.2 * std::pow(cb, 3) + 443.7 * cb * cb - 283.3 * cb + 59.6;
    const double be3 = -15.0 * cb * bd + 46.5 * cb + 11.2 * bd - 28.6;
    return ae * std::exp(be1 + be2 * std::pow(cm, be3));
}

/// Kawahara et al. (2011) nondimensional bilge-keel damping B̂_BK / ω̂ (roll amplitude in
/// degrees, as in the paper's regression).
double bilgeKeelCoefficient(double cb, double cm, double bd, double ogd, double bbkb, double lbkl,
                            double phiDeg)
{
    const double fbk1 = (-0.3651 * cb + 0.3907) * std::pow(bd - 2.83, 2) - 2.21 * cb + 2.632;
    const double fbk2 = 0.00255 * phiDeg * phiDeg + 0.122 * phiDeg + 0.4794;
    const double fbk3 = (-0.8913 * bbkb * bbkb - 0.0733 * bbkb) * lbkl * lbkl +
                        (5.2857 * bbkb * bbkb - 0.01185 * bbkb + 0.00189) * lbkl;
    const double abk = fbk1 * fbk2 * fbk3;
    const double bbk1 =
        (5.0 * bbkb + 0.3 * bd - 0.2 * lbkl + 0.00125 * phiDeg * phiDeg - 0.0425 * phiDeg - 1.86) *
        ogd;
    const double bbk2 =
        -15.0 * bbkb + 1.2 * cb - 0.1 * bd - 0.0657 * ogd * ogd + 0.0586 * ogd + 1.6164;
    const double bbk3 = 2.5 * ogd + 15.75;
    return abk * std::exp(bbk1 + bbk2 * std::pow(cm, bbk3));
}

} // namespace

RollDampingComponents ikedaRollDamping(const IkedaInput& in, double omega, double phiA,
                                       double speed, double potentialRollDamping)
{
    DAVIT_REQUIRE(omega > 0.0, "roll damping needs a roll frequency > 0 rad/s",
                  std::to_string(omega));
    DAVIT_REQUIRE(phiA > 0.0, "roll damping needs a roll amplitude > 0 rad", std::to_string(phiA));
    DAVIT_REQUIRE(speed >= 0.0, "roll damping needs a speed >= 0 m/s", std::to_string(speed));
    const HullParticulars& p = in.particulars;
    DAVIT_REQUIRE(p.lpp > 0.0 && p.beam > 0.0 && p.draft > 0.0 && p.cb > 0.0 && p.cm > 0.0,
                  "Ikeda roll damping needs Lpp, beam, draft, Cb and Cm > 0", {}, {},
                  "fill in 'particulars' in the vessel file");
    const double L = p.lpp, B = p.beam, d = p.draft, cb = p.cb, cm = p.cm;
    const double rho = in.rho, g = in.g;
    const double bd = B / d, ogd = in.og / d;
    const double volume = L * B * d * cb;
    const double scale = rho * volume * B * B / std::sqrt(B / (2.0 * g)); // B = B̂ · scale
    const double omegaHat = omega * std::sqrt(B / (2.0 * g));

    RollDampingComponents c;
    // Friction (Kato, via Ikeda): amplitude enters through the laminar C_f.
    {
        const double rf = d * ((0.887 + 0.145 * cb) * (1.7 + cb * bd) - 2.0 * ogd) / kPi;
        const double sf = L * (1.7 * d + cb * B);
        const double period = 2.0 * kPi / omega;
        const double cf = 1.328 * std::pow(3.22 * rf * rf * phiA * phiA / (period * in.nu), -0.5);
        const double bf0 = 4.0 / (3.0 * kPi) * rho * sf * std::pow(rf, 3) * phiA * omega * cf;
        c.friction = bf0 * (1.0 + 4.1 * speed / (omega * L));
    }
    // Eddy.
    {
        const double cr = std::max(0.0, eddyCoefficient(cb, cm, bd, ogd));
        const double be0 = 4.0 * omegaHat * phiA / (3.0 * kPi * cb * bd * bd * bd) * cr;
        double factor = 1.0;
        if (speed > 0.0) {
            const double k = 0.04 * omega * L / speed;
            factor = k * k / (1.0 + k * k);
        }
        c.eddy = be0 * scale * factor;
    }
    // Hull lift (zero at zero speed).
    {
        const double kappa = cm <= 0.92 ? 0.0 : (cm <= 0.97 ? 0.1 : 0.3);
        const double kn = 2.0 * kPi * d / L + kappa * (4.1 * B / L - 0.045);
        const double l0 = 0.3 * d, lr = 0.5 * d, og = in.og;
        c.lift = 0.5 * rho * speed * L * d * kn * l0 * lr *
                 (1.0 - 1.4 * og / lr + 0.7 * og * og / (l0 * lr));
    }
    // Bilge keels (each entry is a pair).
    for (const BilgeKeel& k : in.bilgeKeels) {
        const double bhat =
            bilgeKeelCoefficient(cb, cm, bd, ogd, k.breadth / B, k.length / L, radToDeg(phiA)) *
            omegaHat;
        c.bilgeKeel += std::max(0.0, bhat) * scale;
    }
    // Wave (potential) and its speed factor.
    c.wave = potentialRollDamping;
    if (speed > 0.0) {
        const double xd = omega * omega * d / g;
        const double tau = speed * omega / g;
        const double a1 = 1.0 + std::pow(xd, -1.2) * std::exp(-2.0 * xd);
        const double a2 = 0.5 + std::exp(-2.0 * xd) / xd;
        c.waveSpeedFactor =
            0.5 * ((a2 + 1.0) + (a2 - 1.0) * std::tanh(20.0 * (tau - 0.3)) +
                   (2.0 * a1 - a2 - 1.0) * std::exp(-150.0 * std::pow(tau - 0.25, 2)));
    }
    return c;
}

std::vector<std::string> ikedaWarnings(const IkedaInput& in, double omega)
{
    std::vector<std::string> w;
    const HullParticulars& p = in.particulars;
    auto check = [&](const char* name, double v, double lo, double hi) {
        if (v < lo || v > hi)
            w.push_back(fmt((std::string("Ikeda/Kawahara roll damping: ") + name +
                             " = %.3g is outside the formula's range [%.3g, %.3g]")
                                .c_str(),
                            v, lo, hi));
    };
    check("Cb", p.cb, 0.5, 0.85);
    check("B/d", p.beam / p.draft, 2.5, 4.5);
    check("OG/d", in.og / p.draft, -1.5, 0.2);
    check("Cm", p.cm, 0.9, 0.99);
    check("omega_hat", omega * std::sqrt(p.beam / (2.0 * in.g)), 0.0, 1.0);
    for (const BilgeKeel& k : in.bilgeKeels) {
        check("b_BK/B", k.breadth / p.beam, 0.01, 0.06);
        check("l_BK/Lpp", k.length / p.lpp, 0.05, 0.4);
    }
    return w;
}

double helmboldLiftSlope(double aspectRatio)
{
    DAVIT_REQUIRE(aspectRatio > 0.0, "foil aspect ratio must be > 0", std::to_string(aspectRatio));
    return 2.0 * kPi * aspectRatio / (2.0 + std::sqrt(aspectRatio * aspectRatio + 4.0));
}

namespace {

/// Lifting normal of a foil (rudder/skeg: y; fin: z turned by its dihedral about x).
Eigen::Vector3d foilNormal(const Foil& foil, bool lateral)
{
    return lateral ? Eigen::Vector3d::UnitY()
                   : Eigen::Vector3d(0.0, -std::sin(foil.dihedral), std::cos(foil.dihedral));
}

/// ½ ρ A C_Lα of a foil (N per (m/s)² per radian), Helmbold's slope at Λ = 2 span²/area.
double foilLiftFactor(const Foil& foil, double rho)
{
    DAVIT_REQUIRE(foil.area > 0.0 && foil.span > 0.0, "foil area and span must be > 0",
                  std::to_string(foil.area) + " m², " + std::to_string(foil.span) + " m");
    const double ar = 2.0 * foil.span * foil.span / foil.area;
    return 0.5 * rho * foil.area * helmboldLiftSlope(ar);
}

} // namespace

Matrix6d foilDamping(const Foil& foil, bool lateral, double speed, double rho)
{
    const double factor = foilLiftFactor(foil, rho);
    const double u = std::abs(speed);
    if (u == 0.0)
        return Matrix6d::Zero();
    const Eigen::Matrix<double, 1, 6> nj =
        foilNormal(foil, lateral).transpose() * pointTransfer(foil.position);
    return u * factor * nj.transpose() * nj;
}

Matrix6d foilLiftStiffness(const Foil& foil, bool lateral, double rho)
{
    const double factor = foilLiftFactor(foil, rho);
    const Eigen::Vector3d n = foilNormal(foil, lateral);
    const Eigen::Matrix<double, 1, 6> nj = n.transpose() * pointTransfer(foil.position);
    Eigen::Matrix<double, 1, 6> angle = Eigen::Matrix<double, 1, 6>::Zero();
    angle.tail<3>() = Eigen::Vector3d::UnitX().cross(n).transpose();
    return -factor * nj.transpose() * angle;
}

Matrix6d appendageDamping(const Appendages& a, double speed, double rho)
{
    Matrix6d b = Matrix6d::Zero();
    if (a.skeg)
        b += foilDamping(*a.skeg, true, speed, rho);
    for (const Foil& f : a.rudders)
        b += foilDamping(f, true, speed, rho);
    for (const Foil& f : a.fins)
        b += foilDamping(f, false, speed, rho);
    return b;
}

Matrix6d appendageLiftStiffness(const Appendages& a, double rho)
{
    Matrix6d c = Matrix6d::Zero();
    if (a.skeg)
        c += foilLiftStiffness(*a.skeg, true, rho);
    for (const Foil& f : a.rudders)
        c += foilLiftStiffness(f, true, rho);
    for (const Foil& f : a.fins)
        c += foilLiftStiffness(f, false, rho);
    return c;
}

} // namespace davit
