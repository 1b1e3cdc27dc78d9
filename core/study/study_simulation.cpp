#include "study/study_simulation.h"

#include "base/atomic_file.h"
#include "base/error.h"
#include "base/units.h"
#include "base/version.h"
#include "mesh/stability.h"
#include "motion/coefficients.h"
#include "motion/forward_speed.h"
#include "motion/static_stability.h"
#include "motion/vessel_model.h"
#include "study/results_io.h"
#include "study/study_motions.h"

#include <Eigen/LU>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>

namespace davit {

namespace {

using cd = std::complex<double>;

std::string num(double v)
{
    char b[32];
    std::snprintf(b, sizeof b, "%.6g", v);
    return b;
}

std::string listOf(const std::vector<double>& values, double scale)
{
    std::string s;
    for (std::size_t k = 0; k < values.size() && k < 30; ++k)
        s += (k ? ", " : "") + num(std::round(values[k] * scale * 1e6) / 1e6);
    return s + (values.size() > 30 ? ", ..." : "");
}

int speedIndex(const Study& st, double speed)
{
    for (std::size_t k = 0; k < st.speeds.size(); ++k)
        if (std::abs(msToKnots(st.speeds[k]) - msToKnots(speed)) <= 1e-6)
            return static_cast<int>(k);
    return -1;
}

int headingIndex(const Study& st, double heading)
{
    for (std::size_t k = 0; k < st.headings.size(); ++k) {
        const double d = std::remainder(radToDeg(st.headings[k] - heading), 360.0);
        if (std::abs(d) <= 1e-6)
            return static_cast<int>(k);
    }
    return -1;
}

const char* kModeNames[6] = {"surge_m", "sway_m", "heave_m", "roll_rad", "pitch_rad", "yaw_rad"};
const char* kModeLabels[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};

/// Roll damping of one body split into linear and quadratic parts at ω_φ (see the header).
struct RollSplit {
    double linear = 0.0, quadratic = 0.0;
};
RollSplit splitRollDamping(const MotionBody& b, double speed, double omegaRoll)
{
    const double v0 =
        b.rollVelocityAmplitude > 0.0 ? b.rollVelocityAmplitude : omegaRoll * degToRad(5.0);
    const double b0 = b.viscousDamping(speed, omegaRoll, v0)(3, 3);
    const double b1 = b.viscousDamping(speed, omegaRoll, 0.5 * v0)(3, 3);
    const double b2 = b.viscousDamping(speed, omegaRoll, 1.5 * v0)(3, 3);
    const double c = 8.0 / (3.0 * kPi);
    RollSplit s;
    s.quadratic = std::max(0.0, (b2 - b1) / (c * v0));
    s.linear = b0 - c * s.quadratic * v0;
    if (s.linear < 0.0) { // all of it amplitude dependent at v0
        s.linear = 0.0;
        s.quadratic = b0 / (c * v0);
    }
    return s;
}

/// ω_φ of body b: MotionBody::rollFrequency, else from C44 and M44 + A∞44.
double rollFrequencyOf(const MotionBody& b, const HydroDatabase& db, int index)
{
    if (b.rollFrequency > 0.0)
        return b.rollFrequency;
    const int r = 6 * index + 3;
    const double inertia =
        b.mass(3, 3) + (db.addedMassInfinity.size() ? db.addedMassInfinity(r, r) : 0.0);
    return b.stiffness(3, 3) > 0.0 ? std::sqrt(b.stiffness(3, 3) / inertia) : 1.0;
}

/// The hull's GZ curve for nonlinear roll restoring (body axes, floating position).
std::shared_ptr<const GzCurve> gzCurveOf(const StudyVessel& v)
{
    const Eigen::Vector3d g = v.vessel.bodyToWater() * v.vessel.centreOfGravity;
    return std::make_shared<const GzCurve>(
        computeGzCurve(v.display(), g, symmetricHeelAngles(degToRad(70.0), degToRad(2.0))));
}

/// The radiation table of the forward-speed memory K_U and the constant speed terms B∞, C_U
/// (header).
struct SpeedRadiation {
    RadiationTable table;
    Eigen::MatrixXd damping, stiffness; ///< B∞(U), C_U
};
SpeedRadiation speedRadiation(const HydroDatabase& db, double u)
{
    SpeedRadiation s;
    RadiationTable base = radiationTable(db);
    const Eigen::MatrixXd& ainf = base.addedMassInfinity;
    DAVIT_REQUIRE(ainf.size() > 0, "the time domain needs the database's A(∞)", {}, {},
                  "solve the panel method with its ω -> ∞ limit (the study pipeline does)");
    const int n = base.nModes();
    const Eigen::MatrixXd zero = Eigen::MatrixXd::Zero(n, n);
    s.stiffness = radiationImpedance(interpolateRadiation(db, 0.0).addedMass, zero, 0.0, u).real();
    s.damping = radiationImpedance(ainf, zero, 1.0, u).imag();
    s.table.omegas = base.omegas;
    s.table.addedMassInfinity = ainf;
    for (std::size_t k = 0; k < base.omegas.size(); ++k) {
        const double w = base.omegas[k];
        const Eigen::MatrixXcd z = radiationImpedance(base.addedMass[k], base.damping[k], w, u);
        const Eigen::MatrixXcd kU = (z - s.stiffness.cast<cd>()) / cd(0.0, w) -
                                    cd(0.0, w) * ainf.cast<cd>() - s.damping.cast<cd>();
        s.table.damping.push_back(kU.real());
        s.table.addedMass.push_back(ainf + kU.imag() / w);
    }
    return s;
}

/// Refuses a statically unstable model: a negative eigenvalue of (M + A∞)⁻¹ C
/// (motion/static_stability.h, the check the frequency domain flags its cells with).
void checkStaticStability(const Eigen::MatrixXd& mass, const Eigen::MatrixXd& stiffness,
                          const std::vector<std::string>& modeLabels, double speed)
{
    const StaticDivergence s = staticDivergence(mass, stiffness);
    if (s.stable)
        return;
    throw InputError("at " + num(msToKnots(speed)) +
                         " kn the time-domain model is statically "
                         "unstable in " +
                         modeLabels[std::size_t(6 * s.body + s.mode)] +
                         " (the speed terms of the radiation, e.g. the Munk moment −U² A22(0) "
                         "in yaw, exceed the restoring)",
                     "stiffness eigenvalue " + num(s.eigenvalue) + " 1/s²", ">= 0",
                     "give the vessel an external_stiffness in that mode (autopilot, lines) "
                     "or simulate a lower speed");
}

/// Refuses a model with a mode without restoring (a null vector of C + C_U + couplings: a
/// free-floating boat without a helm in surge, sway or yaw). Started from rest, such a mode
/// keeps a drift that nothing restores, and the fitted memory, whose K(0) = 0 is a weighted
/// point of the fit and not exact, does not damp it (measured on the box boat of
/// tests/data/study/simulate: boat surge growing to 100 m in 8000 s).
void checkRestoringInEveryMode(const Eigen::MatrixXd& stiffness,
                               const std::vector<std::string>& modeLabels)
{
    Eigen::FullPivLU<Eigen::MatrixXd> lu(stiffness);
    lu.setThreshold(1e-9);
    if (lu.rank() == stiffness.rows())
        return;
    const Eigen::MatrixXd kernel = lu.kernel();
    std::string modes;
    for (Eigen::Index c = 0; c < kernel.cols(); ++c) {
        Eigen::Index m = 0;
        kernel.col(c).cwiseAbs().maxCoeff(&m);
        modes += (c ? ", " : "") + modeLabels[std::size_t(m)];
    }
    throw InputError("the time-domain model has no restoring in " + modes +
                         " (e.g. a free-floating boat without a helm): started from rest it "
                         "drifts, and the fitted memory does not hold it",
                     "restoring of rank " + std::to_string(lu.rank()) + " of " +
                         std::to_string(stiffness.rows()),
                     "a restoring in every mode",
                     "give the vessel an external_stiffness in those modes (helm, autopilot), "
                     "or simulate --configuration alone or interaction (the boat on its lines)");
}

/// The frequency domain's force (6N) and η(P) at the study's wave frequencies for one heading,
/// and their interpolation at any ω of the band: linear in ω after removing the phase of the
/// incident wave at each body's reference point (η: at the point below P), as coefficients.h
/// interpolates the database. The force is the configuration's (`sys`), η(P) the field point 0
/// of `surface`, the system of surfaceConfiguration() (study_motions.h: the ship-alone field
/// below P, as the frequency domain's parameter 2). At speed the encounter-frequency scattering
/// exists only for the study's wave frequencies (the scattering plan), so a force at another ω
/// would fall back to the zero-speed diffraction model; interpolating the frequency domain's own
/// values keeps the time domain on the same model.
class GridRao {
public:
    GridRao(const MotionSystem& sys, const MotionSystem& surface, const StudySetup& setup,
            double speed, int heading)
        : m_omegas(setup.study.omegas), m_heading(sys.hydro->headings[std::size_t(heading)]),
          m_g(setup.study.g), m_depth(setup.study.depth)
    {
        m_points = {Eigen::Vector2d::Zero(), setup.boatPosition.head<2>(),
                    setup.surfacePointBelowP.head<2>()};
        const bool field = !surface.hydro->fieldPoints.empty();
        for (double w : m_omegas) {
            Eigen::VectorXcd f = assembleMotions(sys, speed, heading, w).force;
            const cd eta =
                field ? freeSurfaceElevation(surface, solveMotions(surface, speed, heading, w), 0)
                            .total()
                      : cd(0.0);
            Eigen::VectorXcd v(f.size() + 1);
            v << f, eta;
            m_values.push_back(removePhase(v, w, -1.0));
        }
    }
    /// Force (6N) and η(P) (last entry) at ω inside the study's band.
    Eigen::VectorXcd at(double omega) const
    {
        const auto it = std::upper_bound(m_omegas.begin(), m_omegas.end(), omega);
        const std::size_t i = std::min<std::size_t>(
            std::max<std::ptrdiff_t>(it - m_omegas.begin(), 1) - 1, m_omegas.size() - 2);
        const double t =
            std::clamp((omega - m_omegas[i]) / (m_omegas[i + 1] - m_omegas[i]), 0.0, 1.0);
        return removePhase((1.0 - t) * m_values[i] + t * m_values[i + 1], omega, 1.0);
    }

private:
    /// Multiplies by the incident phase e^{∓ik(x cos μ + y sin μ)} of each block's point
    /// (sign −1 removes it, +1 restores it).
    Eigen::VectorXcd removePhase(Eigen::VectorXcd v, double omega, double sign) const
    {
        const double k = waveNumber(omega, m_g, m_depth);
        for (Eigen::Index r = 0; r < v.size(); ++r) {
            const Eigen::Vector2d& p =
                m_points[r == v.size() - 1 ? 2 : std::min<std::size_t>(std::size_t(r / 6), 1)];
            const double phase = -k * (p.x() * std::cos(m_heading) + p.y() * std::sin(m_heading));
            v(r) *= std::polar(1.0, sign * phase);
        }
        return v;
    }
    std::vector<double> m_omegas;
    double m_heading, m_g, m_depth;
    std::vector<Eigen::Vector2d> m_points;
    std::vector<Eigen::VectorXcd> m_values;
};

/// The time-domain input of a cell: bodies, couplings, radiation at speed, sea and excitation.
struct CellModel {
    MotionSystem system;  ///< linearised for the cell's sea (roll damping)
    MotionSystem surface; ///< the system carrying η(P) (surfaceConfiguration), linearised too
    TimeDomainInput input;
    std::map<int, GridRao> raos; ///< per heading index of the sea's directions
    std::vector<std::string> warnings;

    const GridRao& rao(const StudySetup& setup, double speed, int heading)
    {
        auto it = raos.find(heading);
        if (it == raos.end())
            it = raos.emplace(heading, GridRao(system, surface, setup, speed, heading)).first;
        return it->second;
    }
};

/// Fills `cm` (whose system the excitation refers to: it must stay where it is).
void buildCellModel(CellModel& cm, const StudyResults& r, const ConfigurationSystems& systems,
                    const SimulationRequest& q, int ih, const SeaCondition& sea)
{
    const Study& st = r.setup.study;
    cm.system = systemOf(systems, q.configuration);
    cm.surface = systemOf(systems, surfaceConfiguration(q.configuration));
    MotionSystem& sys = cm.system;
    const HydroDatabase& db = *sys.hydro;
    const double u = sys.speedCorrections ? q.speed : 0.0;
    linearizeForSea(sys, q.speed, ih, st, sea); // as runStudy (study_motions.h)
    linearizeForSea(cm.surface, q.speed, ih, st, sea);

    TimeDomainInput& in = cm.input;
    const StudyVessel* vessels[2] = {&r.setup.ship, &r.setup.boat};
    const double yaws[2] = {0.0, r.setup.boatYaw};
    for (int b = 0; b < static_cast<int>(sys.bodies.size()); ++b) {
        const MotionBody& mb = sys.bodies[std::size_t(b)];
        TimeDomainBody tb;
        tb.name = mb.name;
        tb.mass = mb.mass;
        tb.stiffness = mb.stiffness + mb.externalStiffness + q.speed * q.speed * mb.liftStiffness;
        tb.externalDamping = mb.externalDamping;
        const double wRoll = rollFrequencyOf(mb, db, b);
        if (mb.viscousDamping) {
            Matrix6d visc = mb.viscousDamping(q.speed, wRoll, mb.rollVelocityAmplitude);
            if (!q.linear) {
                const RollSplit s = splitRollDamping(mb, q.speed, wRoll);
                visc(3, 3) = s.linear;
                tb.quadraticRollDamping = s.quadratic;
            }
            tb.externalDamping += visc;
        }
        const bool upright = std::abs(std::sin(yaws[b])) < 1e-9;
        if (!q.linear && upright) {
            tb.gz = gzCurveOf(*vessels[b]);
            tb.displacement = st.rho * tb.gz->volume;
            for (const auto& w : tb.gz->warnings)
                cm.warnings.push_back(mb.name + ": GZ curve: " + w);
        } else if (!q.linear) {
            cm.warnings.push_back(mb.name + ": yawed in the study frame: linear roll restoring "
                                            "(the GZ curve is about the vessel's own x axis)");
        }
        in.bodies.push_back(tb);
    }
    const int n = in.nModes();
    const SpeedRadiation rad = speedRadiation(db, u);
    in.radiation = rad.table;
    in.stateSpace.fit.zeroAtOrigin = u == 0.0;
    in.couplingStiffness = rad.stiffness;
    in.couplingDamping = rad.damping;
    if (sys.couplingStiffness.size())
        in.couplingStiffness += sys.couplingStiffness;
    if (sys.couplingDamping.size())
        in.couplingDamping += sys.couplingDamping;
    Eigen::MatrixXd mass = Eigen::MatrixXd::Zero(n, n), stiff = in.couplingStiffness;
    for (int b = 0; b < static_cast<int>(in.bodies.size()); ++b) {
        mass.block<6, 6>(6 * b, 6 * b) = in.bodies[std::size_t(b)].mass;
        stiff.block<6, 6>(6 * b, 6 * b) += in.bodies[std::size_t(b)].stiffness;
    }
    std::vector<std::string> labels;
    for (const MotionBody& mb : sys.bodies)
        for (const char* m : kModeLabels)
            labels.push_back(mb.name + " " + m);
    checkStaticStability(mass + rad.table.addedMassInfinity, stiff, labels, q.speed);
    checkRestoringInEveryMode(stiff, labels);

    in.spectrum = sea.spectrum;
    in.sea.meanHeading = q.heading;
    in.sea.speed = q.speed;
    in.sea.spreading = sea.spreading;
    in.sea.nFrequencies = q.nFrequencies;
    in.sea.omegaMin = st.omegas.front();
    in.sea.omegaMax = st.omegas.back();
    in.sea.seed = q.seed;
    in.sea.g = st.g;
    in.sea.depth = st.depth;
    in.g = st.g;
    in.excitation = [&cm, &r, &q](double omega, double mu) {
        const Eigen::VectorXcd v =
            cm.rao(r.setup, q.speed, findHeading(*cm.system.hydro, mu)).at(omega);
        return Eigen::VectorXcd(v.head(v.size() - 1));
    };
    in.elevationPoints = {Eigen::Vector2d::Zero()};
    in.duration = q.duration;
    in.timeStep = q.timeStep;
}

/// η(P) and dη(P)/dt (2 x nT) from the frequency-domain wave field of the configuration.
Eigen::MatrixXd surfaceBelowP(CellModel& cm, const StudySetup& setup, const SimulationRequest& q,
                              int nT, Feedback& feedback)
{
    const IrregularSea sea(*cm.input.spectrum, cm.input.sea); // the same components (seed)
    const auto& comps = sea.components();
    Eigen::MatrixXcd h(2, Eigen::Index(comps.size()));
    for (std::size_t c = 0; c < comps.size(); ++c) {
        const int ih = findHeading(*cm.system.hydro, comps[c].heading);
        const Eigen::VectorXcd v = cm.rao(setup, q.speed, ih).at(comps[c].omega);
        const cd eta = v(v.size() - 1);
        h(0, Eigen::Index(c)) = eta;
        h(1, Eigen::Index(c)) = cd(0.0, comps[c].omegaE) * eta;
    }
    return sea.realise(h, 0.0, q.timeStep, nT, feedback);
}

/// The nine parameters (nT x 9, SI) from the motions and the surface below P.
Eigen::MatrixXd larSeries(const TimeDomainResult& r, const LarGeometry& geo,
                          const Eigen::MatrixXd& surface)
{
    const Eigen::Index nT = r.position.rows();
    const Eigen::Vector3d armP = geo.craneTipArm(), armQ = geo.liftingPointArm();
    auto point = [](const Eigen::MatrixXd& x, Eigen::Index k, int body, const Eigen::Vector3d& a) {
        const Eigen::Vector3d t = x.block<1, 3>(k, 6 * body).transpose();
        const Eigen::Vector3d rot = x.block<1, 3>(k, 6 * body + 3).transpose();
        return Eigen::Vector3d(t + rot.cross(a));
    };
    Eigen::MatrixXd p(nT, kLarParameterCount);
    const double cb = std::cos(geo.boatYaw), sb = std::sin(geo.boatYaw);
    for (Eigen::Index k = 0; k < nT; ++k) {
        const Eigen::Vector3d sP = point(r.position, k, 0, armP),
                              sQ = point(r.position, k, 1, armQ);
        const Eigen::Vector3d vP = point(r.velocity, k, 0, armP),
                              vQ = point(r.velocity, k, 1, armQ);
        const Eigen::Vector3d aP = point(r.acceleration, k, 0, armP),
                              aQ = point(r.acceleration, k, 1, armQ);
        p(k, 0) = aP.z();
        p(k, 1) = vP.z() - surface(1, k);
        p(k, 2) = aQ.z();
        p(k, 3) = vP.z() - vQ.z();
        p(k, 4) = vP.y() - vQ.y();
        p(k, 5) = sP.z() - sQ.z();
        p(k, 6) = sP.y() - sQ.y();
        p(k, 7) = r.position(k, 9) * cb + r.position(k, 10) * sb;
        p(k, 8) = r.position(k, 3);
    }
    return p;
}

/// StudySimulation::transferDeviation (linear model: the roll damping as linearised).
std::vector<double> transferDeviation(const CellModel& cm, const RadiationStateSpace& memory,
                                      const SimulationRequest& q, int ih,
                                      const std::vector<double>& omegas)
{
    const TimeDomainInput& in = cm.input;
    const int n = in.nModes();
    Eigen::MatrixXd mass = memory.addedMassInfinity, damp = in.couplingDamping,
                    stiff = in.couplingStiffness;
    for (int b = 0; b < static_cast<int>(in.bodies.size()); ++b) {
        const TimeDomainBody& tb = in.bodies[std::size_t(b)];
        mass.block<6, 6>(6 * b, 6 * b) += tb.mass;
        stiff.block<6, 6>(6 * b, 6 * b) += tb.stiffness;
        damp.block<6, 6>(6 * b, 6 * b) += tb.externalDamping;
        damp(6 * b + 3, 6 * b + 3) += tb.linearRollDamping;
    }
    std::vector<Eigen::VectorXcd> fd, td;
    for (double omega : omegas) {
        const MotionEquations eq = assembleMotions(cm.system, q.speed, ih, omega);
        const double w = std::abs(eq.omegaE);
        Eigen::MatrixXcd k = Eigen::MatrixXcd::Zero(n, n);
        for (const MemoryEntry& e : memory.entries)
            k(e.row, e.col) = e.kernel.evaluate(w);
        const Eigen::MatrixXcd d =
            (-w * w * mass + stiff).cast<cd>() + cd(0.0, w) * (k + damp.cast<cd>());
        const bool following = eq.omegaE < 0.0;
        Eigen::VectorXcd x =
            d.partialPivLu().solve(following ? Eigen::VectorXcd(eq.force.conjugate()) : eq.force);
        td.push_back(following ? Eigen::VectorXcd(x.conjugate()) : x);
        fd.push_back(solveMotions(cm.system, q.speed, ih, omega).xi);
    }
    std::vector<double> dev(std::size_t(n), 0.0);
    for (int m = 0; m < n; ++m) {
        double peak = 0.0, worst = 0.0;
        for (std::size_t k = 0; k < fd.size(); ++k) {
            peak = std::max(peak, std::abs(fd[k](m)));
            worst = std::max(worst, std::abs(td[k](m) - fd[k](m)));
        }
        dev[std::size_t(m)] = peak > 0.0 ? worst / peak : 0.0;
    }
    return dev;
}

} // namespace

void checkSimulationRequest(const Study& st, const SimulationRequest& q)
{
    if (speedIndex(st, q.speed) < 0)
        throw InputError("--speed-kn " + num(msToKnots(q.speed)) + " is not a speed of the study",
                         num(msToKnots(q.speed)) + " kn", listOf(st.speeds, 1.0 / kKnot) + " kn",
                         "give one of the study's speeds_kn or add it to the study");
    if (headingIndex(st, q.heading) < 0)
        throw InputError("--heading-deg " + num(radToDeg(q.heading)) +
                             " is not a heading of the study",
                         num(radToDeg(q.heading)) + "°", listOf(st.headings, 180.0 / kPi) + "°",
                         "give one of the study's headings_deg or add it to the study");
    if (st.omegas.size() < 2)
        throw InputError("the study's omega_rad_s has one wave frequency: a time-domain sea "
                         "needs a band",
                         std::to_string(st.omegas.size()) + " frequency", ">= 2",
                         "give omega_rad_s as a range, e.g. {from: 0.2, to: 2.0, step: 0.05}");
    if (!(q.duration > 0.0 && q.duration <= 1e6))
        throw InputError("--duration must be positive and at most 1e6 s", num(q.duration) + " s",
                         "0 < T <= 1e6 s", "give the simulated time in seconds, e.g. 1800");
    if (!(q.timeStep > 0.0 && q.timeStep <= q.duration / 20.0))
        throw InputError("--dt must be positive and at most a twentieth of the duration",
                         num(q.timeStep) + " s", "0 < dt <= " + num(q.duration / 20.0) + " s",
                         "give a time step of e.g. 0.05 s");
    if (q.duration / q.timeStep > 2e6)
        throw InputError("--duration / --dt gives too many time steps",
                         num(q.duration / q.timeStep), "<= 2e6",
                         "use a larger --dt or a shorter --duration");
    if (q.nFrequencies < 1 || q.nFrequencies > 10000)
        throw InputError("the number of wave components is out of range",
                         std::to_string(q.nFrequencies), "1 .. 10000", "give e.g. 400");
}

StudySimulation simulateStudyCell(const StudyResults& r, const SimulationRequest& q,
                                  Feedback& feedback)
{
    const auto t0 = std::chrono::steady_clock::now();
    const Study& st = r.setup.study;
    checkSimulationRequest(st, q);
    StudySimulation s;
    s.request = q;
    s.speedIndex = speedIndex(st, q.speed);
    s.headingIndex = headingIndex(st, q.heading);
    SimulationRequest cell = q; // the study's own values (bit-exact heading for findHeading)
    cell.speed = st.speeds[std::size_t(s.speedIndex)];
    cell.heading = st.headings[std::size_t(s.headingIndex)];

    feedback.stage("time domain: building the model of the cell");
    std::vector<std::string> modelWarnings;
    const ConfigurationSystems systems =
        makeConfigurationSystems(r.setup, r.pair, r.shipAlone, r.boatAlone, modelWarnings);
    const SeaCondition sea = studySeaCondition(st);
    CellModel cm;
    buildCellModel(cm, r, systems, cell, s.headingIndex, sea);
    s.warnings = cm.warnings;
    {
        SubFeedback sub(feedback, 0.0, 0.85);
        s.result = simulate(cm.input, sub);
    }
    s.warnings.insert(s.warnings.end(), s.result.warnings.begin(), s.result.warnings.end());
    const double dt = q.timeStep;
    const int first = static_cast<int>(std::ceil(s.result.statisticsStart / dt - 1e-9));
    if (q.linear)
        s.transferDeviation =
            transferDeviation(cm, s.result.memory, cell, s.headingIndex, st.omegas);
    const int nT = static_cast<int>(s.result.time.size());
    feedback.stage("time domain: surface below the crane tip");
    Eigen::MatrixXd surface;
    {
        SubFeedback sub(feedback, 0.85, 0.97);
        surface = surfaceBelowP(cm, r.setup, cell, nT, sub);
    }
    s.surfaceBelowCraneTip = surface.row(0).transpose();
    for (const char* who : {"ship_", "boat_"})
        for (const char* m : kModeNames)
            s.modeNames.push_back(std::string(who) + m);

    LarGeometry geo;
    geo.boatReference = r.setup.boatPosition;
    geo.boatYaw = r.setup.boatYaw;
    geo.craneTip = r.setup.craneTip;
    geo.liftingPoint = r.setup.liftingPoint;
    s.parameters = larSeries(s.result, geo, surface);

    const int count = nT - first;
    for (const LarParameterInfo& info : larParameters()) {
        const int p = index(info.id);
        double level = std::numeric_limits<double>::infinity();
        const auto it = st.limits.find(info.name);
        if (it != st.limits.end())
            level = it->second / info.edgeScale;
        const Eigen::VectorXd col = s.parameters.col(p).tail(count);
        s.timeDomain[std::size_t(p)] = seriesStatistics(col.data(), count, dt, level);
        s.frequencyDomainRms[std::size_t(p)] =
            r.statistics.rmsOf(q.configuration, info.id)(s.speedIndex, s.headingIndex);
    }
    s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    feedback.progress(1.0);
    return s;
}

namespace {

/// ASCII column name: parameter name and edge unit ("m_s2", "m_s", "m", "deg").
std::string seriesColumn(const LarParameterInfo& info)
{
    const std::string u = info.unit;
    const std::string ascii = u == "m/s²" ? "m_s2" : u == "m/s" ? "m_s" : u;
    return std::string(info.name) + "_" + ascii;
}

void writeTimeSeries(const StudySimulation& s, const std::filesystem::path& path)
{
    const TimeDomainResult& r = s.result;
    AtomicFile f(path);
    f.write("# Davit time-domain simulation (davit-cli simulate): modes about each vessel's "
            "reference point, study axes (x forward, y port, z up), rotations in rad; "
            "launch-and-recovery parameters in SI, rolls in deg; wave_elevation_m = incident "
            "wave at the study origin; surface_below_crane_tip_m = eta(P) (incident + "
            "diffracted + radiated, linear)\n");
    f.write("time_s");
    for (const std::string& m : s.modeNames)
        f.write("," + m);
    for (const LarParameterInfo& info : larParameters())
        f.write(std::string(",") + seriesColumn(info));
    f.write(",wave_elevation_m,surface_below_crane_tip_m\n");
    for (std::size_t k = 0; k < r.time.size(); ++k) {
        const Eigen::Index i = Eigen::Index(k);
        f.print("%.4f", r.time[k]);
        for (Eigen::Index m = 0; m < r.position.cols(); ++m)
            f.print(",%.9g", r.position(i, m));
        for (const LarParameterInfo& info : larParameters())
            f.print(",%.9g", s.parameters(i, index(info.id)) * info.edgeScale);
        f.print(",%.9g,%.9g\n", r.elevation(i, 0), s.surfaceBelowCraneTip(i));
    }
    f.commit();
}

nlohmann::json statisticsJson(const StudySimulation& s, const Study& st)
{
    using nlohmann::json;
    const SimulationRequest& q = s.request;
    json j, run;
    run["davit_version"] = std::string(kVersion);
    run["study"] = st.file.string();
    run["speed_kn"] = std::round(msToKnots(q.speed) * 1e6) / 1e6;
    run["heading_deg"] = std::round(radToDeg(q.heading) * 1e6) / 1e6;
    run["configuration"] = toString(q.configuration);
    run["model"] = q.linear ? "linear" : "nonlinear roll";
    run["seed"] = q.seed;
    run["duration_s"] = q.duration;
    run["time_step_s"] = q.timeStep;
    run["statistics_from_s"] = s.result.statisticsStart;
    run["sea_state"] = studySeaCondition(st).describe();
    run["wave_components"] = q.nFrequencies;
    run["memory"] = {{"pairs", s.result.memory.entries.size()},
                     {"complex_states", s.result.memory.nComplexStates()},
                     {"max_fit_error", s.result.memory.maxFitError()}};
    run["conventions"] =
        "values in the edge units of each parameter (roll in deg); rms about zero, "
        "significant = 2 rms; time_domain over t >= statistics_from_s; "
        "limit_exceedances = up-crossings of |x| through the study's limit";
    for (const LarParameterInfo& info : larParameters()) {
        const int p = index(info.id);
        const SeriesStatistics& t = s.timeDomain[std::size_t(p)];
        const double e = info.edgeScale, fd = s.frequencyDomainRms[std::size_t(p)];
        json td = {{"rms", t.rms * e}, {"significant", t.significant * e}, {"max", t.maxAbs * e}};
        if (std::isfinite(t.limit)) {
            td["limit"] = t.limit * e;
            td["limit_exceedances"] = t.exceedances;
        } else {
            td["limit"] = nullptr;
            td["limit_exceedances"] = nullptr;
        }
        j[info.name] = {{"unit", info.unit},
                        {"time_domain", td},
                        {"frequency_domain", {{"rms", fd * e}, {"significant", 2 * fd * e}}}};
    }
    run["warnings"] = s.warnings;
    run["seconds"] = s.seconds;
    j["simulation"] = run;
    return j;
}

} // namespace

void writeSimulationFiles(const StudySimulation& s, const Study& st,
                          const std::filesystem::path& dir)
{
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec)
        throw FileError(dir.string(), 0, "cannot create the folder: " + ec.message());
    const std::string text = statisticsJson(s, st).dump(2) + "\n";
    writeTimeSeries(s, dir / "timeseries.csv");
    try {
        writeFileAtomically(dir / "statistics.json", text);
    } catch (...) {
        std::filesystem::remove(dir / "timeseries.csv", ec);
        throw;
    }
}

} // namespace davit
