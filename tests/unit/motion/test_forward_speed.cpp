// Forward speed with the encounter-frequency scattering of core/motion/forward_speed.h
// (issue 16), on the project's own panel method:
//  - long-wave limits at 0, 10, 20 kn: heave -> 1, pitch -> wave slope (box, S175, a pair);
//  - U -> 0 reproduces the zero-speed solution (the diffraction at ω_e = ω₀ is the zero-speed
//    one) to 1e-10;
//  - the K = 0 scattering against an independent double-body solve (the hull and its mirror
//    image in z = 0 in an unbounded fluid, Green function 1/r only);
//  - the conjugate identity of the K = 0 problem that makes following seas continuous through
//    ω_e = 0;
//  - the gap resonance of a side-by-side pair follows ω_e, not ω₀;
//  - the radiation impedance against STF's table and its finite ω_e -> 0 limit.
#include "base/error.h"
#include "base/feedback.h"
#include "base/units.h"
#include "hydro/bem/kernels.h"
#include "hydro/bem/solver.h"
#include "mesh/generators.h"
#include "mesh/hydrostatics.h"
#include "mesh/lid.h"
#include "motion/coefficients.h"
#include "motion/forward_speed.h"
#include "motion/motion_system.h"
#include "store/serialize.h"

#include <Eigen/Dense>
#include <QtTest>

#include <complex>
#include <random>

using namespace davit;
using cd = std::complex<double>;

namespace {

constexpr double kRho = 1025.0;
constexpr double kG = 9.80665;

struct Floating {
    PanelMesh bem;
    Hydrostatics h;
};

Floating floating(const PanelMesh& hull)
{
    Floating f;
    f.bem = prepareBodyForBem(hull).mesh;
    f.h = computeHydrostatics(f.bem);
    return f;
}

/// A free-floating body (m = ρ∇, G at height zG, gyradii r), with weak horizontal springs
/// (natural periods of surge, sway, yaw far above the frequencies used) so that ω_e -> 0 stays
/// regular, as the restraints of a real study do.
MotionBody body(const Floating& f, double zG, double rxx, double ryy, double rzz)
{
    MotionBody b;
    const MassProperties mp = massFromDisplacement(f.h, kRho, zG, rxx, ryy, rzz);
    b.mass = rigidBodyMassMatrix(mp);
    b.stiffness = hydrostaticStiffness(f.h, mp, kRho, kG);
    const double m = b.mass(0, 0);
    const double wSpring = 0.01; // rad/s: period 628 s
    b.externalStiffness(0, 0) = b.externalStiffness(1, 1) = m * wSpring * wSpring;
    b.externalStiffness(5, 5) = b.mass(5, 5) * wSpring * wSpring;
    return b;
}

HydroDatabase solveWithPlan(const std::vector<HydroBody>& bodies, const std::vector<double>& grid,
                            const std::vector<double>& headings,
                            const std::vector<double>& waveOmegas, double maxSpeed,
                            double depth = std::numeric_limits<double>::infinity())
{
    HydroOptions o;
    o.omegas = grid;
    o.headings = headings;
    o.rho = kRho;
    o.g = kG;
    o.depth = depth;
    o.computeLimits = true;
    useScatteringPlan(o, std::make_shared<const ScatteringPlan>(
                             planScattering(grid, headings, waveOmegas, maxSpeed, kG, 0.0, depth)));
    NullFeedback fb;
    HydroDatabase db = solveHydro(bodies, o, fb);
    for (const HydroFrequencyResult& r : db.frequencies)
        if (!r.ok)
            qFatal("panel method failed at ω = %g: %s", r.omega, r.failure.c_str());
    return db;
}

std::vector<double> range(double a, double b, double step)
{
    std::vector<double> v;
    for (int i = 0; a + i * step <= b + 1e-9; ++i)
        v.push_back(std::round((a + i * step) * 1e9) / 1e9);
    return v;
}

/// Long waves: |ξ3| and |ξ5| / (k |cos μ|) of body `b` against 1.
void checkLongWaves(const char* name, const MotionSystem& sys, int b, double omega,
                    const std::vector<int>& headings, double tol)
{
    const double k = waveNumber(omega, kG, sys.hydro->depth); // ω²/g in deep water
    for (double kn : {0.0, 10.0, 20.0})
        for (int h : headings) {
            const MotionSolution s = solveMotions(sys, knotsToMs(kn), h, omega);
            QVERIFY(s.encounterScattering);
            QVERIFY(!s.extrapolated);
            const double mu = sys.hydro->headings[static_cast<std::size_t>(h)];
            const double heave = std::abs(s.xi(6 * b + 2));
            const double pitch = std::abs(s.xi(6 * b + 4)) / (k * std::abs(std::cos(mu)));
            qInfo("%s %2.0f kn μ = %3.0f°, ω = %.2f (ω_e %.4f): |ξ3| = %.4f, |ξ5|/(k cos μ) = "
                  "%.4f",
                  name, kn, radToDeg(mu), omega, s.omegaE, heave, pitch);
            QVERIFY2(std::abs(heave - 1.0) < tol, name);
            QVERIFY2(std::abs(pitch - 1.0) < tol, name);
        }
}

/// Side-by-side boxes: 20 x 4 x 2.5 m, 1 m apart (centres 5 m apart in y), head-sea grid.
struct BoxPair {
    Floating box = floating(makeBox(20.0, 4.0, 2.5, 1.0, 300));
    std::vector<HydroBody> bodies() const
    {
        return {HydroBody{"a", box.bem, Eigen::Vector3d::Zero(), 0.0},
                HydroBody{"b", box.bem, Eigen::Vector3d(0.0, -5.0, 0.0), 0.0}};
    }
};

} // namespace

class TestForwardSpeed : public QObject {
    Q_OBJECT
private slots:
    void impedanceIsStfTableAndFiniteAtZero()
    {
        // Identity: radiationImpedance = −ω²A(U) + iωB(U) of speedCorrectRadiation (STF table,
        // tested against STF's formulas in test_motion), to round-off, for a random symmetric
        // 12 x 12 A⁰, B⁰.
        std::mt19937 rng(11);
        std::uniform_real_distribution<double> u(-1.0, 1.0);
        const int n = 12;
        Eigen::MatrixXd a0(n, n), b0(n, n);
        for (int i = 0; i < n; ++i)
            for (int j = 0; j <= i; ++j) {
                a0(i, j) = a0(j, i) = 1e6 * u(rng);
                b0(i, j) = b0(j, i) = 1e5 * u(rng);
            }
        const double we = 0.45, speed = 6.0;
        Eigen::MatrixXd a, b;
        speedCorrectRadiation(a0, b0, we, speed, a, b);
        const Eigen::MatrixXcd zStf = (-we * we * a).cast<cd>() + cd(0.0, we) * b.cast<cd>();
        const Eigen::MatrixXcd z = radiationImpedance(a0, b0, we, speed);
        QVERIFY((z - zStf).norm() < 1e-12 * zStf.norm());
        // ω_e -> 0 with B ∝ ω² (coefficients.h): Z -> −U² Pᵀ A P (Munk moments: pitch −U² A33,
        // yaw −U² A22, their coupling U² A23), continuous.
        const Eigen::MatrixXcd z0 = radiationImpedance(a0, Eigen::MatrixXd::Zero(n, n), 0.0, speed);
        Eigen::MatrixXd p = Eigen::MatrixXd::Zero(n, n);
        for (int o : {0, 6}) {
            p(o + 2, o + 4) = 1.0;
            p(o + 1, o + 5) = -1.0;
        }
        const Eigen::MatrixXd limit = -speed * speed * p.transpose() * a0 * p;
        QVERIFY((z0 - limit.cast<cd>()).norm() < 1e-12 * limit.norm());
        const double w1 = 1e-4;
        const Eigen::MatrixXcd zSmall =
            radiationImpedance(a0, b0 * (w1 / 0.5) * (w1 / 0.5), w1, speed);
        QVERIFY((zSmall - z0).norm() < 1e-3 * limit.norm());
    }

    void longWaveLimitsBoxAndS175()
    {
        // Long waves (ω = 0.1 rad/s: λ = 6.2 km, 60 box lengths, 35 S175 lengths): the hull
        // follows the wave; the relative normal velocity vanishes to first order (the pitch
        // m-term U ξ₅ n₃ supplies the difference between ω₀ and ω_e of the vertical velocity),
        // the radiation and scattering potentials cancel under the common pressure operator
        // −ρ(iω_e − U∂/∂x) (forward_speed.h), so heave -> 1 and pitch -> k|cos μ| at EVERY
        // speed. What remains at ω₀ > 0 is physical within the model: the incident vertical
        // velocity decays like e^{kz} over the draft T while the hull heaves with the surface,
        // a relative heave velocity ω₀ kT A whose speed term −ρU∫φ n₃ is a pitch moment
        // U ω₀ kT A33 A, i.e. a relative pitch error U ω₀ T A33 / C55 that vanishes with ω₀
        // (box below: 1.3 % at 20 kn, ω = 0.1; S175: 0.3 %). Tolerance 2 % (issue 16), for hulls
        // within the method's range (Fn <= 0.4 at 20 kn: L >= 68 m; a 40 m box at 20 kn, Fn 0.52,
        // deviates 5.8 %, see docs/validation.md). Headings: head (180°), bow quartering (135°),
        // following (0°), stern quartering (45°); speeds 0, 10, 20 kn (ω_e 0.0895 ... 0.1105).
        const std::vector<double> grid = {0.05, 0.1, 0.15};
        const std::vector<double> headings = {kPi, degToRad(135.0), 0.0, degToRad(45.0)};
        {
            const Floating f = floating(makeBox(100.0, 20.0, 6.0, 3.0, 500));
            const HydroDatabase db = solveWithPlan({HydroBody{"box", f.bem, {}, 0.0}}, grid,
                                                   headings, {0.05, 0.1}, knotsToMs(20.0));
            MotionSystem sys;
            sys.hydro = &db;
            sys.bodies = {body(f, 0.0, 6.0, 25.0, 25.0)};
            checkLongWaves("box", sys, 0, 0.1, {0, 1, 2, 3}, 0.02);
            // The remainder is O(ω₀): halving ω₀ halves it (head seas, 20 kn; 0.6 of it allowed).
            const double u = knotsToMs(20.0);
            auto dev = [&](double w) {
                const double k = w * w / kG;
                return std::abs(std::abs(solveMotions(sys, u, 0, w).xi(4)) / k - 1.0);
            };
            qInfo("box 20 kn head seas: |pitch/slope − 1| %.4f at ω = 0.1, %.4f at 0.05", dev(0.1),
                  dev(0.05));
            QVERIFY(dev(0.05) < 0.6 * dev(0.1));
        }
        {
            const Floating f = floating(makeS175(9.5, 500));
            const HydroDatabase db = solveWithPlan({HydroBody{"S175", f.bem, {}, 0.0}}, grid,
                                                   headings, {0.1}, knotsToMs(20.0));
            MotionSystem sys;
            sys.hydro = &db;
            sys.bodies = {body(f, 0.05, 8.33, 42.0, 42.0)};
            checkLongWaves("S175", sys, 0, 0.1, {0, 1, 2, 3}, 0.02);
            // The method before issue 16, for the record (docs/validation.md): STF's diffraction
            // term on the zero-speed diffraction at ω₀, F₅ − (U/(iω_e)) F₃⁰(ω₀), which scales
            // the speed term by ω₀/ω_e instead of applying the pressure operator of ω_e.
            const double k = 0.01 / kG;
            for (double kn : {5.0, 10.0, 15.0, 20.0}) {
                const double u = knotsToMs(kn);
                MotionEquations eq = assembleMotions(sys, u, 0, 0.1);
                const ExcitationCoefficients exc = interpolateExcitation(db, 0, 0.1);
                const Eigen::VectorXcd fOld =
                    exc.froudeKrylov + speedCorrectDiffraction(exc.diffraction, eq.omegaE, u);
                const Eigen::VectorXcd xi = eq.dynamic.partialPivLu().solve(fOld);
                qInfo("S175 %2.0f kn head seas, ω = 0.1, pitch/slope: %.4f now, %.4f with the "
                      "earlier diffraction speed term",
                      kn, std::abs(solveMotions(sys, u, 0, 0.1).xi(4)) / k, std::abs(xi(4)) / k);
            }
        }
    }

    void longWaveLimitsAtFiniteDepth()
    {
        // The box above in 30 m of water (5 drafts) at ω = 0.05 rad/s: k = 2.93e-3 rad/m
        // (k tanh 30k = ω²/g; kh = 0.088, a shallow-water wave), 11.5 times the deep-water
        // 2.55e-4, so that kL = 0.29 (the deep-water test above has kL = 0.1; at ω = 0.1 here kL
        // would be 0.58 and the box no longer short against the wave: |ξ3| 0.989 at rest). The
        // encounter frequencies of the plan (forward_speed.h) follow the finite-depth k: ω_e =
        // ω − kU cos μ spans 0.020 … 0.080 rad/s at 20 kn (0.047 … 0.053 with the deep-water k).
        // Heave -> 1 at 0, 10, 20 kn and pitch -> k|cos μ| at rest, within the 2 % of the
        // deep-water test. Pitch at speed is printed, not checked: it keeps a remainder of the
        // kind the deep-water test describes (the hull heaving with the surface meets a relative
        // vertical velocity at its keel, ω kT A in deep water but ω (T/h) A in shallow water,
        // whose speed term is a pitch moment), which at finite depth does not vanish with ω
        // (k ∝ ω): measured 1.8–1.9 % (10 kn) and 3.8–4.3 % (20 kn) in head seas at ω = 0.07
        // and 0.05, 5.7–6.3 % at 20 kn bow quartering, opposite in sign in following seas
        // (docs/validation.md, "Finite depth in the solver").
        const double h = 30.0, T = 6.0; // T: the box's draft
        std::vector<double> grid;
        for (int i = 0; i <= 21; ++i)
            grid.push_back(0.015 + 0.005 * i); // 0.015 … 0.12
        const std::vector<double> headings = {kPi, degToRad(135.0), 0.0, degToRad(45.0)};
        const Floating f = floating(makeBox(100.0, 20.0, T, 3.0, 500));
        const HydroDatabase db = solveWithPlan({HydroBody{"box", f.bem, {}, 0.0}}, grid, headings,
                                               {0.05, 0.07}, knotsToMs(20.0), h);
        QCOMPARE(db.depth, h);
        MotionSystem sys;
        sys.hydro = &db;
        sys.bodies = {body(f, 0.0, 6.0, 25.0, 25.0)};
        for (double w : {0.05, 0.07}) {
            const double k = waveNumber(w, kG, h);
            QVERIFY(std::abs(k * std::tanh(k * h) / (w * w / kG) - 1.0) < 1e-13);
            for (double kn : {0.0, 10.0, 20.0})
                for (int hd = 0; hd < 4; ++hd) {
                    const double u = knotsToMs(kn), mu = headings[static_cast<std::size_t>(hd)];
                    const MotionSolution s = solveMotions(sys, u, hd, w);
                    QVERIFY(s.encounterScattering && !s.extrapolated);
                    QVERIFY(std::abs(s.omegaE - (w - k * u * std::cos(mu))) < 1e-12);
                    const double heave = std::abs(s.xi(2));
                    const double pitch = std::abs(s.xi(4)) / (k * std::abs(std::cos(mu)));
                    qInfo("h 30 m, ω %.2f, %2.0f kn μ %3.0f° (ω_e %.4f): |ξ3| %.4f, "
                          "|ξ5|/(k cos μ) − 1 = %+.4f",
                          w, kn, radToDeg(mu), s.omegaE, heave, pitch - 1.0);
                    QVERIFY2(std::abs(heave - 1.0) < 0.02, "heave");
                    if (kn == 0.0)
                        QVERIFY2(std::abs(pitch - 1.0) < 0.02, "pitch at rest");
                }
        }
    }

    void zeroSpeedReproducesTheZeroSpeedProblem()
    {
        // U = 0: ω_e = ω₀, the scattering wave (μ, ω₀) at the row ω₀ is the zero-speed
        // diffraction column itself, so the motions equal those of the zero-speed database
        // without any scattering set to round-off (1e-10 relative).
        const BoxPair p;
        const std::vector<double> grid = range(0.5, 1.5, 0.25);
        const std::vector<double> headings = {kPi, degToRad(60.0)};
        const HydroDatabase db = solveWithPlan(p.bodies(), grid, headings, grid, knotsToMs(8.0));
        HydroDatabase plain = db;
        for (auto& r : plain.frequencies)
            r.scattering = ScatteringSet{};
        plain.scatteringZero = ScatteringSet{};
        MotionSystem a, b;
        a.hydro = &db;
        b.hydro = &plain;
        a.bodies = b.bodies = {body(p.box, 0.0, 1.5, 6.0, 6.0), body(p.box, 0.0, 1.5, 6.0, 6.0)};
        double worst = 0.0;
        for (int h = 0; h < 2; ++h)
            for (double w : grid) {
                const MotionSolution x = solveMotions(a, 0.0, h, w);
                const MotionSolution y = solveMotions(b, 0.0, h, w);
                QVERIFY(x.encounterScattering && !y.encounterScattering);
                worst = std::max(worst, (x.xi - y.xi).norm() / y.xi.norm());
            }
        qInfo("U = 0: scattering path vs zero-speed database, worst relative difference %.2e",
              worst);
        QVERIFY(worst < 1e-10);
    }

    void rigidFreeSurfaceScatteringIsTheDoubleBody()
    {
        // K = 0 (ω_e -> 0): ∂φ/∂z = 0 on z = 0. Independent solve: the hull and its mirror
        // image in z = 0 as one closed body in an unbounded fluid (Green function 1/r, no
        // image term), σ_D extended evenly, collocation at the centroids of both halves. It is
        // the same discrete problem assembled another way, so it agrees to round-off (1e-9).
        const Floating f = floating(makeBox(12.0, 4.0, 2.0, 1.0, 200));
        const std::vector<IncidentWave> waves = {{0.0, 0.6}, {degToRad(60.0), 1.1}};
        HydroOptions o;
        o.omegas = {0.5};
        o.headings = {0.0};
        o.computeLimits = true;
        o.rho = kRho;
        o.g = kG;
        o.scatteringWavesZero = waves;
        const Eigen::Vector3d fieldPoint(0.0, 5.0, 0.0);
        o.fieldPoints = {fieldPoint};
        NullFeedback fb;
        const HydroDatabase db = solveHydro({HydroBody{"box", f.bem, {}, 0.0}}, o, fb);
        QCOMPARE(db.scatteringZero.nWaves(), 2);
        // The double body.
        std::vector<bem::SolverPanel> panels;
        std::vector<int> wet;
        for (int i = 0; i < f.bem.nPanels(); ++i)
            if (f.bem.panel(i).kind == PanelKind::WetHull)
                wet.push_back(i);
        for (int mirror = 0; mirror < 2; ++mirror)
            for (int i : wet) {
                const Panel& pn = f.bem.panel(i);
                bem::SolverPanel sp;
                sp.nCorners = pn.nVertices();
                for (int k = 0; k < sp.nCorners; ++k) {
                    // The mirror half reverses the corner order so that its normal points out.
                    const int kk = mirror ? sp.nCorners - 1 - k : k;
                    Eigen::Vector3d v = f.bem.vertex(pn.vertices[static_cast<std::size_t>(kk)]);
                    if (mirror)
                        v.z() = -v.z();
                    sp.corners[static_cast<std::size_t>(k)] = v;
                }
                if (sp.nCorners == 3)
                    sp.corners[3] = sp.corners[2];
                sp.geometry = computePanelGeometry(sp.corners.data(), sp.nCorners);
                panels.push_back(sp);
            }
        const int n = static_cast<int>(panels.size()), nh = n / 2;
        Eigen::MatrixXd sys(n, n), s(n, n);
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j) {
                const bem::RankineValues r =
                    bem::rankineIntegrals(panels[static_cast<std::size_t>(i)].geometry.centroid,
                                          panels[static_cast<std::size_t>(j)]);
                sys(i, j) = (i == j ? 2.0 * kPi : 0.0) - r.dipole;
                s(i, j) = r.source;
            }
        const Eigen::PartialPivLU<Eigen::MatrixXd> lu(sys);
        for (int w = 0; w < 2; ++w) {
            const double k0 = waves[w].omega * waves[w].omega / kG;
            const double cm = std::cos(waves[w].direction), sm = std::sin(waves[w].direction);
            // σ_D = −∂φ_I/∂n from the panel-mean incident potential, the mean by 2 x 2 Gauss
            // points on the bilinear map of each quad (the box has quads only), as the solver
            // defines σ_D.
            Eigen::VectorXcd sigma(n);
            for (int p = 0; p < nh; ++p) {
                const auto& sp = panels[static_cast<std::size_t>(p)];
                const auto& c = sp.corners;
                auto phiI = [&](const Eigen::Vector3d& x) {
                    return cd(0.0, kG / waves[w].omega) * std::exp(k0 * x.z()) *
                           std::exp(cd(0.0, -k0 * (x.x() * cm + x.y() * sm)));
                };
                cd sum = 0.0;
                double area = 0.0;
                const double gp = 1.0 / std::sqrt(3.0);
                if (sp.nCorners == 3) { // 3 points at barycentric (2/3, 1/6, 1/6)
                    for (int v = 0; v < 3; ++v)
                        sum += phiI((2.0 / 3.0) * c[static_cast<std::size_t>(v)] +
                                    (1.0 / 6.0) * c[static_cast<std::size_t>((v + 1) % 3)] +
                                    (1.0 / 6.0) * c[static_cast<std::size_t>((v + 2) % 3)]);
                    sum /= 3.0;
                    area = 1.0;
                } else
                    for (double a : {-gp, gp})
                        for (double bb : {-gp, gp}) {
                            const Eigen::Vector3d x =
                                0.25 * ((1 - a) * (1 - bb) * c[0] + (1 + a) * (1 - bb) * c[1] +
                                        (1 + a) * (1 + bb) * c[2] + (1 - a) * (1 + bb) * c[3]);
                            const Eigen::Vector3d xu = 0.25 * (-(1 - bb) * c[0] + (1 - bb) * c[1] +
                                                               (1 + bb) * c[2] - (1 + bb) * c[3]);
                            const Eigen::Vector3d xv = 0.25 * (-(1 - a) * c[0] - (1 + a) * c[1] +
                                                               (1 + a) * c[2] + (1 - a) * c[3]);
                            const double jw = xu.cross(xv).norm();
                            sum += jw * phiI(x);
                            area += jw;
                        }
                const Eigen::Vector3d& nn = sp.geometry.normal;
                const cd dir =
                    cd(0.0, -k0 * cm * nn.x()) + cd(0.0, -k0 * sm * nn.y()) + k0 * nn.z();
                sigma(p) = sigma(p + nh) = -dir * (sum / area);
            }
            const Eigen::VectorXcd rhs = -(s.cast<cd>() * sigma);
            const Eigen::VectorXcd phi =
                lu.solve(rhs.real()).cast<cd>() + cd(0.0, 1.0) * lu.solve(rhs.imag()).cast<cd>();
            Eigen::VectorXcd pInt = Eigen::VectorXcd::Zero(6);
            for (int p = 0; p < nh; ++p) {
                const auto& g = panels[static_cast<std::size_t>(p)].geometry;
                Eigen::Matrix<double, 6, 1> n6;
                n6.head<3>() = g.normal;
                n6.tail<3>() = g.centroid.cross(g.normal);
                pInt += n6.cast<cd>() * phi(p) * g.area;
            }
            const Eigen::VectorXcd ref = db.scatteringZero.potential.col(w);
            const double e = (pInt - ref).norm() / ref.norm();
            qInfo("K = 0 scattering, wave %d: solver vs double body, relative difference %.2e", w,
                  e);
            QVERIFY(e < 1e-9);
            // Field point on z = 0 (the mirror images coincide: φ = Σ (D φ − S σ) / 4π over
            // both halves).
            cd phiF = 0.0;
            for (int p = 0; p < n; ++p) {
                const bem::RankineValues r =
                    bem::rankineIntegrals(fieldPoint, panels[static_cast<std::size_t>(p)]);
                phiF += (r.dipole * phi(p) - r.source * sigma(p)) / (4.0 * kPi);
            }
            const cd refF = db.scatteringZero.fieldPotential(0, w);
            QVERIFY2(std::abs(phiF - refF) < 1e-9 * std::abs(refF),
                     qPrintable(QString::number(std::abs(phiF - refF) / std::abs(refF))));
        }
    }

    void rigidFreeSurfaceConjugateIdentity()
    {
        // K = 0 is a real operator and conj(σ_D(μ)) = −σ_D(μ + π): so
        // P(μ + π) = −conj(P(μ)), the identity that makes following seas continuous through
        // ω_e = 0 (forward_speed.h). Round-off: 1e-12.
        const Floating f = floating(makeBox(12.0, 4.0, 2.0, 1.0, 200));
        HydroOptions o;
        o.omegas = {0.5};
        o.headings = {0.0};
        o.computeLimits = true;
        const double mu = degToRad(30.0);
        o.scatteringWavesZero = {{mu, 0.8}, {oppositeDirection(mu), 0.8}};
        NullFeedback fb;
        const HydroDatabase db = solveHydro({HydroBody{"box", f.bem, {}, 0.0}}, o, fb);
        const Eigen::VectorXcd a = db.scatteringZero.potential.col(0);
        const Eigen::VectorXcd b = db.scatteringZero.potential.col(1);
        QVERIFY((b + a.conjugate()).norm() < 1e-12 * a.norm());
    }

    void gapResonanceFollowsTheEncounterFrequency()
    {
        // Two boxes 1 m apart, head seas. Zero speed: the scattering (diffraction) heave force
        // on box b peaks at the gap resonance ω_g. At a fixed wave frequency ω₀ below ω_g and
        // rising speed, ω_e = ω₀ + k₀U sweeps through ω_g: the heave and roll scattering
        // forces on b must peak where ω_e = ω_g (within the 0.05 rad/s grid), because the
        // scattered field lives at ω_e. (The method before issue 16 took the diffraction at
        // ω₀: its heave force does not depend on U at all.)
        const BoxPair p;
        const std::vector<double> grid = range(1.2, 2.4, 0.05);
        const std::vector<double> headings = {kPi};
        const double w0 = 1.2;
        const HydroDatabase db = solveWithPlan(p.bodies(), grid, headings, {w0}, 8.0);
        // Zero speed: the roll force on b peaks sharply at the gap resonance (~1.7 rad/s for
        // this pair; its heave force has a local maximum there).
        auto peakOf = [](const std::vector<std::pair<double, double>>& curve, double lo,
                         double hi) {
            double best = -1.0, at = 0.0;
            for (const auto& [w, v] : curve)
                if (w >= lo - 1e-9 && w <= hi + 1e-9 && v > best) {
                    best = v;
                    at = w;
                }
            return at;
        };
        std::vector<std::pair<double, double>> roll0, heave0;
        for (const HydroFrequencyResult& r : db.frequencies) {
            roll0.emplace_back(r.omega, std::abs(r.diffraction(9, 0)));
            heave0.emplace_back(r.omega, std::abs(r.diffraction(8, 0)));
        }
        const double wg = peakOf(roll0, 1.3, 2.1), wgHeave = peakOf(heave0, 1.5, 1.9);
        QVERIFY2(wg > 1.4 && wg < 2.0, qPrintable(QString::number(wg)));
        const double k0 = w0 * w0 / kG;
        std::vector<std::pair<double, double>> rollU, heaveU;
        for (double we = w0; we <= 2.35; we += 0.01) {
            const double u = (we - w0) / k0; // head seas: ω_e = ω₀ + k₀ U
            const ScatteringCoefficients sc = interpolateScattering(db, {kPi, w0}, we);
            QVERIFY(sc.found);
            const Eigen::VectorXcd fd = scatteringForce(sc.potential, we, u, kRho);
            rollU.emplace_back(we, std::abs(fd(9)));
            heaveU.emplace_back(we, std::abs(fd(8)));
        }
        const double weRoll = peakOf(rollU, 1.3, 2.1), weHeave = peakOf(heaveU, 1.5, 1.9);
        qInfo("gap resonance at zero speed: roll force peak %.2f rad/s, heave %.2f; at ω₀ = %.2f "
              "and rising speed the scattering forces peak at ω_e = %.2f (roll), %.2f (heave)",
              wg, wgHeave, w0, weRoll, weHeave);
        QVERIFY(std::abs(weRoll - wg) <= 0.05 + 1e-9);
        QVERIFY(std::abs(weHeave - wgHeave) <= 0.05 + 1e-9);
    }

    void scatteringSetsRoundTripThroughTheCacheFormat()
    {
        // Rows (DHF1 v3) and run data (DHR1 v3) keep the scattering sets bit for bit.
        HydroFrequencyResult r;
        r.omega = 0.7;
        r.addedMass = Eigen::MatrixXd::Identity(6, 6);
        r.damping = Eigen::MatrixXd::Zero(6, 6);
        r.froudeKrylov = r.diffraction = Eigen::MatrixXcd::Zero(6, 2);
        r.radiatedElevation = Eigen::MatrixXcd::Zero(2, 6); // two field points
        r.diffractedElevation = Eigen::MatrixXcd::Zero(2, 2);
        r.scattering.waves = {{0.25, 0.8}, {kPi, 1.3}, {4.0, 0.2}};
        r.scattering.potential = Eigen::MatrixXcd::Random(6, 3);
        r.scattering.fieldPotential = Eigen::MatrixXcd::Random(2, 3);
        const HydroFrequencyResult back =
            store::decodeHydroFrequency(store::encodeHydroFrequency(r), "test row");
        QVERIFY(back.scattering.waves == r.scattering.waves);
        QVERIFY(back.scattering.potential == r.scattering.potential);
        QVERIFY(back.scattering.fieldPotential == r.scattering.fieldPotential);
        HydroDatabase db;
        db.bodies.resize(1);
        db.scatteringZero = r.scattering;
        HydroDatabase dbBack;
        store::decodeHydroRunData(store::encodeHydroRunData(db), "test run", dbBack);
        QVERIFY(dbBack.scatteringZero.waves == r.scattering.waves);
        QVERIFY(dbBack.scatteringZero.potential == r.scattering.potential);
        // A damaged column count is refused, not read past.
        store::Bytes bytes = store::encodeHydroFrequency(r);
        // The potential's column count: the last two blocks are [rows, cols, 6 x 3 values] and
        // [rows, cols, 2 x 3 values] (u32, u32, 16 bytes per value).
        bytes[bytes.size() - (8 + 2 * 3 * 16) - 6 * 3 * 16 - 4] ^= 0x01; // 3 -> 2 columns
        QVERIFY_THROWS_EXCEPTION(InputError, store::decodeHydroFrequency(bytes, "damaged"));
    }

    void longWaveLimitsOfThePair()
    {
        // The same long-wave limit for each body of a side-by-side pair (interaction
        // included): heave -> 1, pitch -> slope at 0, 10, 20 kn (2 %, reasoning as above):
        // two 100 x 20 x 6 m barges 3 m apart (Fn 0.33 at 20 kn).
        const Floating f = floating(makeBox(100.0, 20.0, 6.0, 3.0, 400));
        const std::vector<double> grid = {0.05, 0.1, 0.15};
        const std::vector<double> headings = {kPi, degToRad(135.0)};
        const HydroDatabase db = solveWithPlan(
            {HydroBody{"a", f.bem, {}, 0.0}, HydroBody{"b", f.bem, {0.0, -23.0, 0.0}, 0.0}}, grid,
            headings, {0.1}, knotsToMs(20.0));
        MotionSystem sys;
        sys.hydro = &db;
        sys.bodies = {body(f, 0.0, 6.0, 25.0, 25.0), body(f, 0.0, 6.0, 25.0, 25.0)};
        checkLongWaves("pair box a", sys, 0, 0.1, {0, 1}, 0.02);
        checkLongWaves("pair box b", sys, 1, 0.1, {0, 1}, 0.02);
    }
};

QTEST_APPLESS_MAIN(TestForwardSpeed)
#include "test_forward_speed.moc"
