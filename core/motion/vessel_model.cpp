#include "motion/vessel_model.h"

#include "base/error.h"
#include "base/units.h"
#include "motion/coefficients.h"
#include "motion/rigid_body.h"

#include <Eigen/Geometry>

#include <algorithm>

#include <cmath>
#include <cstdio>
#include <limits>

namespace davit {

Eigen::Matrix3d vesselToStudy(const Vessel& v, double yaw)
{
    return Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() * v.bodyToWater();
}

MassProperties vesselMassProperties(const Vessel& v, double yaw)
{
    const Eigen::Matrix3d r = vesselToStudy(v, yaw);
    MassProperties mp;
    mp.mass = v.mass;
    mp.cog = r * v.centreOfGravity;
    mp.inertiaAtCog = r * v.inertiaAboutCog() * r.transpose();
    return mp;
}

Matrix6d vesselMassMatrix(const Vessel& v, double yaw)
{
    return rigidBodyMassMatrix(vesselMassProperties(v, yaw));
}

Matrix6d vesselRestoring(const Vessel& v, const Matrix6d& buoyancy, double g, double yaw)
{
    // The gravity part is hydrostaticStiffness() of an empty hull (no buoyancy terms).
    const Matrix6d water =
        buoyancy + hydrostaticStiffness(Hydrostatics{}, vesselMassProperties(v, 0.0), 0.0, g) +
        v.externalStiffness;
    return rotateModes(water, Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix());
}

namespace {

/// Foils and keels in water axes (trim/heel applied), so that damping is about water axes.
Appendages waterAppendages(const Vessel& v)
{
    const Eigen::Matrix3d r = v.bodyToWater();
    Appendages a = v.appendages;
    if (a.skeg)
        a.skeg->position = r * a.skeg->position;
    for (Foil& f : a.rudders)
        f.position = r * f.position;
    for (Foil& f : a.fins)
        f.position = r * f.position;
    for (BilgeKeel& k : a.bilgeKeels)
        k.position = r * k.position;
    return a;
}

IkedaInput ikedaInput(const Vessel& v, const VesselModelOptions& o)
{
    IkedaInput in;
    in.particulars = v.particulars;
    in.og = -(v.bodyToWater() * v.centreOfGravity).z();
    in.bilgeKeels = waterAppendages(v).bilgeKeels;
    in.rho = o.rho;
    in.g = o.g;
    in.nu = o.nu;
    return in;
}

/// B44(ω) of one body of a database, piecewise linear as interpolateRadiation (0 at ω = 0
/// below the range, B(ω_n) ω_n / ω above), kept by value so that the damping function does not
/// refer to the database.
struct RollWaveDamping {
    std::vector<double> omega, b44;
    double at(double w) const
    {
        if (omega.empty())
            return 0.0;
        if (w <= omega.front())
            return b44.front() * w / omega.front();
        if (w >= omega.back())
            return b44.back() * omega.back() / w;
        const auto it = std::upper_bound(omega.begin(), omega.end(), w);
        const std::size_t i = static_cast<std::size_t>(it - omega.begin());
        const double t = (w - omega[i - 1]) / (omega[i] - omega[i - 1]);
        return (1.0 - t) * b44[i - 1] + t * b44[i];
    }
};

RollWaveDamping rollWaveDamping(const HydroDatabase& db, int body)
{
    std::vector<std::pair<double, double>> v;
    for (const HydroFrequencyResult& f : db.frequencies)
        if (f.ok)
            v.emplace_back(f.omega, f.damping(6 * body + 3, 6 * body + 3));
    std::sort(v.begin(), v.end());
    RollWaveDamping r;
    for (const auto& [w, b] : v) {
        r.omega.push_back(w);
        r.b44.push_back(b);
    }
    return r;
}

} // namespace

RollDampingComponents vesselRollDamping(const Vessel& v, const HydroDatabase& db, int body,
                                        double omegaRoll, double speed, double rollAmplitude,
                                        double criticalRollDamping, const VesselModelOptions& o)
{
    const double b44 = interpolateRadiation(db, omegaRoll).damping(6 * body + 3, 6 * body + 3);
    RollDampingComponents c;
    switch (v.rollDamping.model) {
    case RollDampingModel::Ikeda:
        c = ikedaRollDamping(ikedaInput(v, o), omegaRoll, rollAmplitude, std::abs(speed), b44);
        break;
    case RollDampingModel::PercentCritical:
        c.wave = b44;
        c.percentCritical = 0.01 * v.rollDamping.percentCritical * criticalRollDamping;
        break;
    case RollDampingModel::None: c.wave = b44; break;
    }
    const Matrix6d app = appendageDamping(waterAppendages(v), speed, o.rho);
    c.appendages = app(3, 3);
    return c;
}

VesselDynamics makeVesselDynamics(const Vessel& v, const Matrix6d& buoyancy,
                                  const HydroDatabase& db, int body, const VesselModelOptions& o)
{
    DAVIT_REQUIRE(body >= 0 && body < db.nBodies(), "body index out of range",
                  std::to_string(body));
    const double yaw = db.bodies[static_cast<std::size_t>(body)].yaw;
    VesselDynamics d;
    d.body.name = v.name;
    d.body.mass = vesselMassMatrix(v, yaw);
    d.body.stiffness =
        vesselRestoring(v, buoyancy, o.g, yaw) -
        rotateModes(v.externalStiffness,
                    Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix());
    const Eigen::Matrix3d rz = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    d.body.externalStiffness = rotateModes(v.externalStiffness, rz);
    d.body.externalDamping = rotateModes(v.externalDamping, rz);
    d.body.liftStiffness = rotateModes(appendageLiftStiffness(waterAppendages(v), o.rho), rz);
    d.body.length = v.particulars.lpp;

    d.periods = naturalPeriods(db, body, d.body.mass, d.body.stiffness + d.body.externalStiffness);
    for (const std::string& w : d.periods.warnings)
        d.warnings.push_back(v.name + ": " + w);
    const double wRoll = std::isfinite(d.periods.roll) ? 2.0 * kPi / d.periods.roll : 0.0;
    const double c44 = (d.body.stiffness + d.body.externalStiffness)(3, 3);
    const double critical = wRoll > 0.0 ? 2.0 * std::sqrt(c44 * d.periods.rollInertia) : 0.0;
    d.body.rollVelocityAmplitude = wRoll * v.rollDamping.referenceRollAmplitude;

    const Appendages app = waterAppendages(v);
    const IkedaInput ik = ikedaInput(v, o);
    const RollDampingSettings settings = v.rollDamping;
    const double rho = o.rho;
    if (wRoll > 0.0) {
        d.rollDamping = vesselRollDamping(v, db, body, wRoll, 0.0,
                                          v.rollDamping.referenceRollAmplitude, critical, o);
        if (settings.model == RollDampingModel::Ikeda)
            for (const std::string& w : ikedaWarnings(ik, wRoll))
                d.warnings.push_back(v.name + ": " + w);
    } else if (settings.model != RollDampingModel::None) {
        d.warnings.push_back(v.name + ": no natural roll frequency, roll damping model ignored");
    }
    d.body.rollFrequency = wRoll;
    // Potential roll damping B44(ω) of this body at the database frequencies, for the wave
    // speed factor of Ikeda's method at any ω (interpolated as coefficients.h documents).
    const RollWaveDamping wave = rollWaveDamping(db, body);
    const double wFloor = frequencyRange(db).first;
    d.body.viscousDamping = [=](double speed, double omegaE, double rollVelocity) {
        Matrix6d b = appendageDamping(app, speed, rho);
        if (wRoll > 0.0) {
            if (settings.model == RollDampingModel::PercentCritical)
                b(3, 3) += 0.01 * settings.percentCritical * critical;
            else if (settings.model == RollDampingModel::Ikeda && rollVelocity > 0.0) {
                // Ikeda's B(ω, φa, U) at the encounter frequency (floored at the lowest
                // computed frequency, like the speed terms of motion_system.h), for the roll
                // amplitude of the linearisation φa = v / ω_φ.
                const double w = std::max(std::abs(omegaE), wFloor);
                RollDampingComponents c =
                    ikedaRollDamping(ik, w, rollVelocity / wRoll, std::abs(speed), wave.at(w));
                c.appendages = 0.0; // already in b
                b(3, 3) += c.additional();
            }
        }
        return rotateModes(b, rz);
    };
    return d;
}

RollTuningResult tuneRollPeriod(Vessel& v, const Matrix6d& buoyancy, const HydroDatabase& db,
                                int body, double target, RollTuning what,
                                const VesselModelOptions& o)
{
    DAVIT_REQUIRE(target > 0.0, "target roll period must be > 0 s", std::to_string(target));
    const double yaw = db.bodies.at(static_cast<std::size_t>(body)).yaw;
    auto set = [&](double x) {
        if (what == RollTuning::CentreOfGravityHeight) {
            v.centreOfGravity.z() = x;
        } else if (v.inertiaTensor) {
            (*v.inertiaTensor)(0, 0) = v.mass * x * x;
        } else {
            Eigen::Vector3d r = v.radiiOfGyration.value_or(Eigen::Vector3d::Constant(x));
            r.x() = x;
            v.radiiOfGyration = r;
        }
    };
    auto period = [&](double x) {
        set(x);
        const Matrix6d m = vesselMassMatrix(v, yaw);
        const Matrix6d c = vesselRestoring(v, buoyancy, o.g, yaw);
        if (!(c(3, 3) > 0.0))
            return std::numeric_limits<double>::infinity();
        return naturalPeriods(db, body, m, c).roll;
    };
    const double d = v.particulars.draft > 0.0 ? v.particulars.draft : v.draft;
    double lo, hi;
    if (what == RollTuning::CentreOfGravityHeight) {
        // C44(zG) = C44_b + C44_ext − m g zG (at zero heel): GMt = 0 at zG = C44_b / (m g).
        const Matrix6d c0 = buoyancy + v.externalStiffness;
        const double zCrit = c0(3, 3) / (v.mass * o.g);
        lo = -d; // G below the keel is not a ship
        hi = zCrit - 1e-9 * std::max(1.0, std::abs(zCrit));
    } else {
        const double b = v.particulars.beam > 0.0 ? v.particulars.beam : 1.0;
        lo = 0.01 * b;
        hi = 2.0 * b;
    }
    const double x0 =
        what == RollTuning::CentreOfGravityHeight
            ? v.centreOfGravity.z()
            : (v.inertiaTensor ? std::sqrt((*v.inertiaTensor)(0, 0) / v.mass)
                               : v.radiiOfGyration.value_or(Eigen::Vector3d::Ones()).x());
    // The period need not be monotonic over the whole range (a low G adds m zG² of inertia),
    // so scan for sign changes of T − target and bisect the one nearest the current value.
    const int nScan = 400;
    double bestLo = 0.0, bestHi = 0.0, bestDist = std::numeric_limits<double>::infinity();
    double tMin = std::numeric_limits<double>::infinity(), tMax = 0.0;
    double xPrev = lo, fPrev = period(lo) - target;
    for (int i = 1; i <= nScan; ++i) {
        const double x = lo + (hi - lo) * i / nScan;
        const double t = period(x);
        tMin = std::min(tMin, t);
        tMax = std::max(tMax, t);
        const double f = t - target;
        if ((f >= 0.0) != (fPrev >= 0.0) && std::isfinite(f) == std::isfinite(fPrev)) {
            const double dist = std::abs(0.5 * (x + xPrev) - x0);
            if (dist < bestDist) {
                bestDist = dist;
                bestLo = xPrev;
                bestHi = x;
            }
        } else if ((f >= 0.0) != (fPrev >= 0.0)) {
            // crossing into infinity (GMt -> 0): still a bracket of a finite root
            const double dist = std::abs(0.5 * (x + xPrev) - x0);
            if (dist < bestDist) {
                bestDist = dist;
                bestLo = xPrev;
                bestHi = x;
            }
        }
        xPrev = x;
        fPrev = f;
    }
    if (!std::isfinite(bestDist)) {
        set(x0);
        char buf[200];
        std::snprintf(buf, sizeof buf, "%.3f s", target);
        char lim[200];
        std::snprintf(lim, sizeof lim, "reachable %.3f .. %.3f s", tMin,
                      std::isfinite(tMax) ? tMax : 1e9);
        throw InputError(std::string("target natural roll period of '") + v.name +
                             "' cannot be reached by changing the " +
                             (what == RollTuning::CentreOfGravityHeight
                                  ? "centre of gravity height"
                                  : "roll radius of gyration"),
                         buf, lim, "change the other parameter, the hull or the target");
    }
    lo = bestLo;
    hi = bestHi;
    const bool increasing = period(hi) > period(lo);
    RollTuningResult r;
    for (r.iterations = 1; r.iterations <= 200; ++r.iterations) {
        const double mid = 0.5 * (lo + hi);
        const double t = period(mid);
        if ((t < target) == increasing)
            lo = mid;
        else
            hi = mid;
        if (std::abs(t - target) < 1e-7 || hi - lo < 1e-12 * std::max(1.0, std::abs(mid)))
            break;
    }
    r.value = 0.5 * (lo + hi);
    r.period = period(r.value);
    const Matrix6d c = vesselRestoring(v, buoyancy, o.g, yaw);
    r.metacentricHeight = c(3, 3) / (o.g * v.mass);
    return r;
}

} // namespace davit
