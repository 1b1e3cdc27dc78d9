// Unit tests of core/motion: vessel files, rigid-body algebra, interpolation, forward speed
// (Timman–Newman, STF table), natural periods and tuning, roll damping, equations of motion
// against hand formulas on the WAMIT hemisphere, long-wave limits, point motions, linearisation.
#include "base/error.h"
#include "base/feedback.h"
#include "base/units.h"
#include "mesh/hydrostatics.h"
#include "motion/alongside.h"
#include "motion/coefficients.h"
#include "motion/forward_speed.h"
#include "motion/motion_system.h"
#include "motion/natural_periods.h"
#include "motion/rigid_body.h"
#include "motion/roll_damping.h"
#include "motion/vessel.h"
#include "motion/vessel_model.h"

#include <Eigen/Eigenvalues>

#include <QtTest>

#include <complex>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

using namespace davit;
using cd = std::complex<double>;

namespace {

constexpr double kRho = 1025.0;
constexpr double kG = 9.80665;
constexpr double kA = 5.0; // hemisphere radius of the WAMIT run

/// The WAMIT v6.4 hemisphere (a = 5 m, h = 50 m, heading 0) as a one-body HydroDatabase.
/// Excitation is stored as Froude–Krylov (diffraction 0): only the total enters the motions.
HydroDatabase wamitHemisphere()
{
    std::ifstream in(std::string(DAVIT_TEST_DATA) + "/motion/wamit_hemisphere_a5_h50.csv");
    if (!in)
        throw std::runtime_error("missing tests/data/motion/wamit_hemisphere_a5_h50.csv");
    HydroDatabase db;
    db.bodies.push_back({"hemisphere", Eigen::Vector3d::Zero(), 0.0, 0, 0});
    db.headings = {0.0};
    db.rho = kRho;
    db.g = kG;
    db.depth = 50.0;
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#' || line[0] == 'T')
            continue;
        std::vector<std::string> c;
        std::stringstream ss(line);
        std::string cell;
        while (std::getline(ss, cell, ','))
            c.push_back(cell);
        if (c[0] == "inf" || c[0] == "0")
            continue; // limits
        const double t = std::stod(c[0]);
        const double w = 2.0 * kPi / t;
        auto d = [&](int i) { return std::stod(c[static_cast<std::size_t>(i)]); };
        HydroFrequencyResult f;
        f.omega = w;
        f.addedMass = Eigen::MatrixXd::Zero(6, 6);
        f.damping = Eigen::MatrixXd::Zero(6, 6);
        f.addedMass(0, 0) = f.addedMass(1, 1) = kRho * d(3);
        f.damping(0, 0) = f.damping(1, 1) = kRho * w * d(4);
        f.addedMass(2, 2) = kRho * d(5);
        f.damping(2, 2) = kRho * w * d(6);
        f.addedMass(3, 3) = f.addedMass(4, 4) = kRho * d(7);
        f.damping(3, 3) = f.damping(4, 4) = kRho * w * d(8);
        // Sway-roll is the mirror of surge-pitch: A24 = −A15 (y -> −x turns pitch into −roll).
        f.addedMass(0, 4) = f.addedMass(4, 0) = kRho * d(9);
        f.damping(0, 4) = f.damping(4, 0) = kRho * w * d(10);
        f.addedMass(1, 3) = f.addedMass(3, 1) = -kRho * d(9);
        f.damping(1, 3) = f.damping(3, 1) = -kRho * w * d(10);
        f.froudeKrylov = Eigen::MatrixXcd::Zero(6, 1);
        auto x = [&](int mod, int pha) {
            return kRho * kG * d(mod) * std::exp(cd(0.0, degToRad(d(pha))));
        };
        f.froudeKrylov(0) = x(11, 12);
        f.froudeKrylov(2) = x(13, 14);
        f.froudeKrylov(4) = x(15, 16);
        // WAMIT's surge-pitch values are about a point 2 m BELOW the waterline centre: A15 =
        // 2 A11 and X5 = 2 X1 to 4 digits at every period, and A55 − 4 A15 + 4 A11 = 0.2 ρ m⁵
        // ≈ 0 (the pressure on a hemisphere passes through its centre, so about the centre
        // pitch has no added inertia). Move the moments to the centre on the waterline:
        // M' = M + (o − o') × F with o − o' = (0, 0, −2): M5' = M5 − 2 F1.
        const double dz = 2.0;
        for (Eigen::MatrixXd* m : {&f.addedMass, &f.damping}) {
            Eigen::MatrixXd& a = *m;
            const double a11 = a(0, 0), a15 = a(0, 4), a55 = a(4, 4);
            a(4, 4) = a(3, 3) = a55 - 2.0 * dz * a15 + dz * dz * a11;
            a(0, 4) = a(4, 0) = a15 - dz * a11;
            a(1, 3) = a(3, 1) = -(a15 - dz * a11);
        }
        f.froudeKrylov(4) -= dz * f.froudeKrylov(0);
        f.diffraction = Eigen::MatrixXcd::Zero(6, 1);
        db.frequencies.push_back(f);
    }
    std::sort(db.frequencies.begin(), db.frequencies.end(),
              [](const auto& a, const auto& b) { return a.omega < b.omega; });
    return db;
}

/// A floating hemisphere's mass properties, chosen (not from WAMIT): m = ρ 2/3 π a³,
/// G at zG = −2 m (ballasted, so that pitch and roll have restoring −m g zG), r = 2.5 m.
/// Exact hydrostatics of the hemisphere: ∇ = 2/3 π a³, z_B = −3a/8, Awp = π a², ∫x² = πa⁴/4.
Hydrostatics hemisphereHydrostatics()
{
    Hydrostatics h;
    h.volume = 2.0 / 3.0 * kPi * std::pow(kA, 3);
    h.centreOfBuoyancy = Eigen::Vector3d(0.0, 0.0, -3.0 * kA / 8.0);
    h.waterplaneArea = kPi * kA * kA;
    h.sxx = h.syy = kPi * std::pow(kA, 4) / 4.0;
    return h;
}
Matrix6d hemisphereBuoyancy()
{
    return hydrostaticStiffness(hemisphereHydrostatics(), MassProperties{}, kRho, kG);
}

MotionBody hemisphereBody()
{
    MotionBody b;
    b.name = "hemisphere";
    const double m = kRho * 2.0 / 3.0 * kPi * std::pow(kA, 3);
    const MassProperties mp = massFromGyradii(m, Eigen::Vector3d(0.0, 0.0, -2.0), 2.5, 2.5, 2.5);
    b.mass = rigidBodyMassMatrix(mp);
    b.stiffness = hydrostaticStiffness(hemisphereHydrostatics(), mp, kRho, kG);
    return b;
}

const char* kVesselJson = R"({
  "format": "davit-vessel", "version": 1,
  "name": "testship",
  "hull": "hull.gdf",
  "draft": 4.0,
  "reference_point": [50.0, 0.0],
  "mass": 2.0e6,
  "centre_of_gravity": [1.0, 0.0, 2.0],
  "radii_of_gyration": [5.0, 25.0, 25.5],
  "particulars": {"lpp": 100, "beam": 14, "draft": 4, "cb": 0.55, "cm": 0.93, "bilge_radius": 1.5},
  "appendages": {
    "bilge_keels": [{"length": 25, "breadth": 0.4, "position": [0, -6.5, -3.5]}],
    "skeg": {"area": 6, "span": 1.5, "position": [-40, 0, -4.5]},
    "rudders": [{"area": 5, "span": 2.5, "position": [-48, 0, -3]}],
    "fins": [{"area": 2, "span": 1.2, "position": [5, -6.8, -3], "dihedral_deg": 20}],
    "propellers": [{"diameter": 3, "position": [-45, 2.5, -3.5]}]
  },
  "points": {"crane_tip": [0, -9, 8], "bridge": [20, 0, 12]},
  "roll_damping": {"model": "percent_critical", "percent_critical": 5},
  "target_roll_period": 9.0
})";

} // namespace

class TestMotion : public QObject {
    Q_OBJECT
private slots:
    // ---- vessel files ----
    void vesselRoundTrip()
    {
        const Vessel v = parseVessel(kVesselJson, "test.json", "/tmp/ships");
        QCOMPARE(v.name, std::string("testship"));
        QCOMPARE(v.hullPath(), std::filesystem::path("/tmp/ships/hull.gdf"));
        QCOMPARE(v.appendages.fins.at(0).dihedral, degToRad(20.0));
        QCOMPARE(v.rollDamping.model, RollDampingModel::PercentCritical);
        QCOMPARE(v.points.size(), std::size_t(2));
        const Vessel w = parseVessel(vesselToJson(v), "again.json", "/tmp/ships");
        QCOMPARE(vesselToJson(w), vesselToJson(v));
        QVERIFY((w.inertiaAboutCog() - v.inertiaAboutCog()).norm() < 1e-6);
        // File write is atomic and readable.
        const auto path = std::filesystem::temp_directory_path() / "davit_test_vessel.json";
        writeVessel(v, path);
        const Vessel r = readVessel(path);
        QCOMPARE(vesselToJson(r), vesselToJson(v));
        std::filesystem::remove(path);
    }
    void vesselErrorsNameTheKey()
    {
        auto expectKey = [](const std::string& text, const std::string& key) {
            try {
                parseVessel(text, "bad.json");
            } catch (const InputError& e) {
                if (std::string(e.what()).find(key) == std::string::npos)
                    QFAIL(("message does not name " + key + ": " + e.what()).c_str());
                return;
            }
            QFAIL(("no error for " + key).c_str());
        };
        std::string s = kVesselJson;
        auto replace = [&](const std::string& from, const std::string& to) {
            std::string t = s;
            t.replace(t.find(from), from.size(), to);
            return t;
        };
        expectKey(replace("\"cb\": 0.55", "\"cb\": \"x\""), "particulars.cb");
        expectKey(replace("\"mass\": 2.0e6", "\"mass\": -1"), "mass");
        expectKey(replace("\"mass\": 2.0e6,", ""), "mass");
        expectKey(replace("\"draft\": 4.0,", "\"draft\": 4.0, \"drafts\": 3,"), "drafts");
        expectKey(replace("\"breadth\": 0.4", "\"breadht\": 0.4"), "appendages.bilge_keels[0]");
        expectKey(replace("[1.0, 0.0, 2.0]", "[1.0, 0.0]"), "centre_of_gravity");
        expectKey(replace("\"percent_critical\", \"percent_critical\": 5", "\"percent_critical\""),
                  "roll_damping.percent_critical");
        QVERIFY_THROWS_EXCEPTION(FileError, parseVessel("{ \"name\": ", "broken.json"));
        QVERIFY_THROWS_EXCEPTION(FileError, readVessel("/nonexistent/dir/v.json"));
    }
    void namedPointsRotateWithTrimAndHeel()
    {
        Vessel v = parseVessel(kVesselJson, "t.json");
        QVERIFY((v.point("crane_tip") - Eigen::Vector3d(0, -9, 8)).norm() < 1e-12);
        v.heel = degToRad(10.0); // starboard down: the starboard crane tip y = −9 goes down
        QVERIFY(v.point("crane_tip").z() < 8.0 - 9.0 * std::sin(degToRad(10.0)) + 1.5);
        const Eigen::Vector3d p = v.point("crane_tip");
        // Rx(φ)(0, −9, 8) = (0, −9cφ − 8sφ, −9sφ + 8cφ)
        const double c = std::cos(v.heel), sn = std::sin(v.heel);
        QVERIFY((p - Eigen::Vector3d(0, -9 * c - 8 * sn, -9 * sn + 8 * c)).norm() < 1e-12);
        QVERIFY_THROWS_EXCEPTION(InputError, v.point("nowhere"));
    }

    // ---- rigid body ----
    void massMatrixAndPointTransfer()
    {
        const double m = 1000.0;
        const Eigen::Vector3d g(1.0, -2.0, 3.0);
        const Eigen::Matrix3d ig = Eigen::Vector3d(10, 20, 30).asDiagonal();
        MassProperties mp;
        mp.mass = m;
        mp.cog = g;
        mp.inertiaAtCog = ig;
        const Matrix6d mm = rigidBodyMassMatrix(mp);
        QVERIFY((mm - mm.transpose()).norm() < 1e-9);
        // Parallel axis: I_xx about o = I_G,xx + m (y² + z²) = 10 + 1000·13.
        QCOMPARE(mm(3, 3), 10.0 + m * 13.0);
        QCOMPARE(mm(1, 3), -m * g.z()); // sway–roll: −m zG
        QCOMPARE(mm(0, 4), m * g.z());  // surge–pitch: m zG
        // Kinetic energy identity: ½ ξ̇ᵀ M ξ̇ = ½ m |v_G|² + ½ ωᵀ I_G ω.
        Vector6d v;
        v << 0.3, -0.1, 0.2, 0.05, -0.02, 0.07;
        const Eigen::Vector3d vg = pointTransfer(g) * v;
        const Eigen::Vector3d om = v.tail<3>();
        QVERIFY(std::abs(v.dot(mm * v) - (m * vg.squaredNorm() + om.dot(ig * om))) < 1e-9);
        // Pure roll of a starboard point: s = ξ_r × r, (1,0,0) × (0,−9,8) = (0,−8,−9).
        Eigen::VectorXcd xi = Eigen::VectorXcd::Zero(6);
        xi(3) = 1.0;
        const Eigen::Vector3cd s =
            pointDisplacement(xi, 0, Eigen::Vector3d(0, -9, 8), Eigen::Vector3d::Zero());
        QVERIFY((s - Eigen::Vector3cd(0.0, -8.0, -9.0)).norm() < 1e-12);
    }

    // ---- wave numbers and interpolation ----
    void finiteDepthWaveNumberMatchesWamit()
    {
        // WAMIT's k column (h = 50 m): T = 36 s -> 8.091853e-3, T = 10 s -> 4.154100e-2 1/m.
        QVERIFY(std::abs(waveNumber(2 * kPi / 36.0, kG, 50.0) / 8.091853e-3 - 1.0) < 1e-6);
        QVERIFY(std::abs(waveNumber(2 * kPi / 10.0, kG, 50.0) / 4.154100e-2 - 1.0) < 1e-6);
        QCOMPARE(waveNumber(1.0, kG, std::numeric_limits<double>::infinity()), 1.0 / kG);
    }
    void interpolationIsLinearAndFlagsExtrapolation()
    {
        HydroDatabase db = wamitHemisphere();
        const auto& f = db.frequencies;
        const double w = 0.5 * (f[10].omega + f[11].omega);
        const RadiationCoefficients r = interpolateRadiation(db, w);
        QVERIFY(!r.extrapolated);
        QCOMPARE(r.addedMass(2, 2), 0.5 * (f[10].addedMass(2, 2) + f[11].addedMass(2, 2)));
        const RadiationCoefficients at = interpolateRadiation(db, f[5].omega);
        QCOMPARE(at.damping(2, 2), f[5].damping(2, 2));
        QVERIFY(interpolateRadiation(db, 0.5 * f.front().omega).extrapolated);
        // Below the first frequency B is quadratic in ω (coefficients.h: B = O(ω³) in 3D deep
        // water; quadratic keeps B/ω -> 0 for the speed terms): a quarter at half ω₁.
        QCOMPARE(interpolateRadiation(db, 0.5 * f.front().omega).damping(2, 2),
                 0.25 * f.front().damping(2, 2));
        QVERIFY(interpolateRadiation(db, 2.0 * f.back().omega).extrapolated);
        // Excitation at a computed frequency is returned exactly.
        const ExcitationCoefficients e = interpolateExcitation(db, 0, f[7].omega);
        QVERIFY(std::abs(e.froudeKrylov(2) - f[7].froudeKrylov(2)) <
                1e-9 * std::abs(f[7].froudeKrylov(2)));
        QVERIFY_THROWS_EXCEPTION(InputError, findHeading(db, degToRad(90.0)));
    }

    // ---- equations of motion vs hand formulas ----
    void hemisphereHeaveRaoEqualsHandFormula()
    {
        // Independent hand formula for the uncoupled heave of a free-floating hemisphere,
        // straight from the WAMIT columns: ξ3 = X3 / (C33 − ω²(m + A33) + iω B33) with
        // m = ρ 2/3 π a³, C33 = ρ g π a². Identity: tolerance 1e-9 relative.
        HydroDatabase db = wamitHemisphere();
        MotionSystem sys;
        sys.hydro = &db;
        sys.bodies = {hemisphereBody()};
        const double m = kRho * 2.0 / 3.0 * kPi * std::pow(kA, 3);
        const double c33 = kRho * kG * kPi * kA * kA;
        for (const HydroFrequencyResult& f : db.frequencies) {
            const double w = f.omega;
            const cd hand = f.froudeKrylov(2) /
                            (c33 - w * w * (m + f.addedMass(2, 2)) + cd(0.0, w * f.damping(2, 2)));
            const MotionSolution s = solveMotions(sys, 0.0, 0, w);
            QVERIFY2(std::abs(s.xi(2) - hand) < 1e-9 * std::abs(hand),
                     qPrintable(QString("T = %1 s").arg(2 * kPi / w)));
        }
        // Spot value at T = 5 s, hand-computed from the CSV row (X3 = ρg 30.65265 ∠25°,
        // A33 = ρ 122.6476, B33 = ρω 75.63223): |ξ3| = 0.8446, phase 21.08°... checked to 0.1 %.
        const double w = 2.0 * kPi / 5.0;
        const MotionSolution s = solveMotions(sys, 0.0, 0, w);
        const double a33 = kRho * 122.6476, b33 = kRho * w * 75.63223;
        const cd x3 = kRho * kG * 30.65265 * std::exp(cd(0, degToRad(25.0)));
        const cd hand = x3 / (c33 - w * w * (m + a33) + cd(0, w * b33));
        QVERIFY(std::abs(s.xi(2) - hand) < 1e-6 * std::abs(hand));
    }
    void longWavesHeaveToOnePitchToSlope()
    {
        // Long-wave limit (the body follows the surface): |ξ3| -> 1 and ξ5 -> i k (waves
        // along +x: η = e^{i(ωt − kx)}, slope ∂η/∂x = −ik η, positive pitch = bow down = −slope).
        // Coupled surge–heave–pitch with the WAMIT coefficients (h = 50 m). The error is
        // O((ω/ω_n)²) + O(ka); at the longest wave (T = 60 s, ka = 0.017, (ω/ω_heave)² = 0.007)
        // it must be below 1 % and shrink monotonically over the three longest waves.
        HydroDatabase db = wamitHemisphere();
        MotionSystem sys;
        sys.hydro = &db;
        sys.bodies = {hemisphereBody()};
        double prevHeave = 1e9, prevPitch = 1e9;
        for (int i = 2; i >= 0; --i) {
            const double w = db.frequencies[static_cast<std::size_t>(i)].omega;
            const double k = waveNumber(w, kG, db.depth);
            const MotionSolution s = solveMotions(sys, 0.0, 0, w);
            const double eHeave = std::abs(s.xi(2) - 1.0);
            const double ePitch = std::abs(s.xi(4) / cd(0.0, k) - 1.0);
            qInfo("T = %.1f s: |xi3 - 1| = %.4f, |xi5/(ik) - 1| = %.4f", 2 * kPi / w, eHeave,
                  ePitch);
            QVERIFY(eHeave <= prevHeave);
            QVERIFY(ePitch <= prevPitch);
            prevHeave = eHeave;
            prevPitch = ePitch;
        }
        QVERIFY(prevHeave < 0.01);
        QVERIFY(prevPitch < 0.01);
    }

    // ---- forward speed ----
    void encounterFrequencyAndFroudeWarning()
    {
        // Head seas (μ = 180°): ω_e = ω + kU; following: ω − kU.
        const double w = 0.8, k = w * w / kG, u = 10.0;
        QCOMPARE(encounterFrequency(w, k, u, kPi), w + k * u);
        QVERIFY(std::abs(encounterFrequency(w, k, u, 0.0) - (w - k * u)) < 1e-15);
        // RHIB L = 9 m at 12 kn: Fn = 6.17 / sqrt(9.81·9) = 0.66 > 0.4 -> warning; frigate
        // L = 120 m at 20 kn: Fn = 0.30 -> none.
        auto warn = speedWarnings({"rhib", "frigate"}, {9.0, 120.0}, knotsToMs(12.0), kG);
        QCOMPARE(warn.size(), std::size_t(1));
        QVERIFY(warn[0].find("rhib") != std::string::npos);
        QVERIFY(speedWarnings({"frigate"}, {120.0}, knotsToMs(20.0), kG).empty());
    }
    void timmanNewmanAndStfTable()
    {
        // Random symmetric zero-speed A⁰, B⁰ (12 x 12: a pair). Timman–Newman:
        // A_jk(U) = A_kj(−U), B_jk(U) = B_kj(−U), to round-off.
        std::mt19937 rng(7);
        std::uniform_real_distribution<double> u(-1.0, 1.0);
        const int n = 12;
        Eigen::MatrixXd a0(n, n), b0(n, n);
        for (int i = 0; i < n; ++i)
            for (int j = 0; j <= i; ++j) {
                a0(i, j) = a0(j, i) = 1e6 * u(rng);
                b0(i, j) = b0(j, i) = 1e5 * u(rng);
            }
        const double we = 0.7, speed = 7.5;
        Eigen::MatrixXd ap, bp, am, bm;
        speedCorrectRadiation(a0, b0, we, speed, ap, bp);
        speedCorrectRadiation(a0, b0, we, -speed, am, bm);
        QVERIFY((ap - am.transpose()).norm() < 1e-12 * ap.norm());
        QVERIFY((bp - bm.transpose()).norm() < 1e-12 * bp.norm());
        QVERIFY((ap - a0).norm() > 1e-3 * a0.norm()); // the correction is not trivial
        // Salvesen, Tuck & Faltinsen (1970) Table 1 (no transom terms), body 1 (offset 6):
        const double u2 = speed * speed, w2 = we * we;
        for (int o : {0, 6}) {
            auto A = [&](int i, int j) { return a0(o + i - 1, o + j - 1); };
            auto B = [&](int i, int j) { return b0(o + i - 1, o + j - 1); };
            auto Ap = [&](int i, int j) { return ap(o + i - 1, o + j - 1); };
            auto Bp = [&](int i, int j) { return bp(o + i - 1, o + j - 1); };
            const double tol = 1e-9 * a0.norm();
            QVERIFY(std::abs(Ap(3, 3) - A(3, 3)) < tol);
            QVERIFY(std::abs(Ap(3, 5) - (A(3, 5) - speed / w2 * B(3, 3))) < tol);
            QVERIFY(std::abs(Bp(3, 5) - (B(3, 5) + speed * A(3, 3))) < tol);
            QVERIFY(std::abs(Ap(5, 3) - (A(5, 3) + speed / w2 * B(3, 3))) < tol);
            QVERIFY(std::abs(Bp(5, 3) - (B(5, 3) - speed * A(3, 3))) < tol);
            QVERIFY(std::abs(Ap(2, 6) - (A(2, 6) + speed / w2 * B(2, 2))) < tol);
            QVERIFY(std::abs(Bp(2, 6) - (B(2, 6) - speed * A(2, 2))) < tol);
            QVERIFY(std::abs(Ap(6, 2) - (A(6, 2) - speed / w2 * B(2, 2))) < tol);
            QVERIFY(std::abs(Bp(6, 2) - (B(6, 2) + speed * A(2, 2))) < tol);
            QVERIFY(std::abs(Ap(4, 6) - (A(4, 6) + speed / w2 * B(4, 2))) < tol);
            QVERIFY(std::abs(Bp(4, 6) - (B(4, 6) - speed * A(4, 2))) < tol);
            // A55 = A55⁰ + U²/ω² A33⁰ (+ U/ω² (B53 − B35) = 0 here, symmetric B⁰)
            QVERIFY(std::abs(Ap(5, 5) - (A(5, 5) + u2 / w2 * A(3, 3))) < tol);
            QVERIFY(std::abs(Bp(5, 5) - (B(5, 5) + u2 / w2 * B(3, 3))) < tol);
            QVERIFY(std::abs(Ap(6, 6) - (A(6, 6) + u2 / w2 * A(2, 2))) < tol);
            QVERIFY(std::abs(Bp(6, 6) - (B(6, 6) + u2 / w2 * B(2, 2))) < tol);
        }
        // Diffraction: F5 − U/(iω) F3, F6 + U/(iω) F2.
        Eigen::VectorXcd fd = Eigen::VectorXcd::Zero(6);
        fd << cd(1, 2), cd(3, -1), cd(-2, 0.5), cd(0.1, 0.2), cd(4, 4), cd(-1, 1);
        const Eigen::VectorXcd fu = speedCorrectDiffraction(fd, we, speed);
        const cd c = speed / cd(0.0, we);
        QVERIFY(std::abs(fu(4) - (fd(4) - c * fd(2))) < 1e-12);
        QVERIFY(std::abs(fu(5) - (fd(5) + c * fd(1))) < 1e-12);
        QVERIFY(std::abs(fu(2) - fd(2)) == 0.0);
    }
    void zeroSpeedLimitAndFollowingSeas()
    {
        HydroDatabase db = wamitHemisphere();
        db.headings = {0.0};
        MotionSystem sys;
        sys.hydro = &db;
        sys.bodies = {hemisphereBody()};
        sys.bodies[0].externalStiffness(0, 0) = 1e5; // weak surge spring: ω_e -> 0 stays regular
        sys.bodies[0].externalStiffness(1, 1) = 1e5;
        sys.bodies[0].externalStiffness(5, 5) = 1e6;
        // U -> 0 is continuous.
        const double w = db.frequencies[20].omega;
        const MotionSolution s0 = solveMotions(sys, 0.0, 0, w);
        const MotionSolution s1 = solveMotions(sys, 1e-7, 0, w);
        QVERIFY((s0.xi - s1.xi).norm() < 1e-5 * s0.xi.norm());
        // Following seas faster than the waves: ω_e < 0 and the solution is the conjugate of
        // the one at |ω_e| with conjugated forcing (header of motion_system.h).
        const double u = 8.0;
        const double wf = 1.2; // k U = 0.147·8 = 1.17: ω_e = 0.03 ... choose faster
        const MotionSolution sf = solveMotions(sys, 2.0 * u, 0, wf);
        QVERIFY(sf.omegaE < 0.0);
        MotionEquations eq = assembleMotions(sys, 2.0 * u, 0, wf);
        const double we = std::abs(eq.omegaE);
        const Eigen::MatrixXcd z = (-we * we * (eq.mass + eq.addedMass) + eq.stiffness).cast<cd>() +
                                   cd(0, we) * eq.damping.cast<cd>();
        const Eigen::VectorXcd back = z * sf.xi.conjugate();
        QVERIFY((back - eq.force.conjugate()).norm() < 1e-9 * eq.force.norm());
    }

    // ---- natural periods and tuning ----
    void naturalPeriodsIncludeAddedMassAtResonance()
    {
        HydroDatabase db = wamitHemisphere();
        const MotionBody b = hemisphereBody();
        const NaturalPeriods p = naturalPeriods(db, 0, b.mass, b.stiffness);
        QVERIFY(p.converged);
        // The fixed point: ω_n² (m + A33(ω_n)) = C33.
        const double wn = 2 * kPi / p.heave;
        const double a33 = interpolateRadiation(db, wn).addedMass(2, 2);
        QVERIFY(std::abs(wn * wn * (b.mass(2, 2) + a33) / b.stiffness(2, 2) - 1.0) < 1e-8);
        // Roll: sway-eliminated inertia at ω_n, ω_n² I = C44.
        const double wr = 2 * kPi / p.roll;
        QVERIFY(std::abs(wr * wr * effectiveRollInertia(db, 0, b.mass, wr) / b.stiffness(3, 3) -
                         1.0) < 1e-8);
        // Elimination is independent of the reference point height: moving o down by 1 m
        // (zG -> −1 m, same body) gives the same roll inertia about the rotation centre only if
        // A transforms too — so check instead the constant-A analytic case below.
        HydroDatabase flat = db;
        for (auto& f : flat.frequencies)
            f.addedMass = db.frequencies[30].addedMass;
        const NaturalPeriods q = naturalPeriods(flat, 0, b.mass, b.stiffness);
        const double ih = b.mass(2, 2) + flat.frequencies[0].addedMass(2, 2);
        QVERIFY(std::abs(q.heave - 2 * kPi * std::sqrt(ih / b.stiffness(2, 2))) < 1e-8 * q.heave);
    }
    void rollPeriodTuning()
    {
        HydroDatabase db = wamitHemisphere();
        Vessel v;
        v.name = "hemi";
        v.mass = kRho * 2.0 / 3.0 * kPi * std::pow(kA, 3);
        v.centreOfGravity = Eigen::Vector3d(0, 0, -2.0);
        v.radiiOfGyration = Eigen::Vector3d(2.5, 2.5, 2.5);
        v.particulars = {10.0, 10.0, 5.0, 0.5, 0.8, 1.0};
        v.draft = 5.0;
        const Matrix6d cb = hemisphereBuoyancy();
        const double before =
            naturalPeriods(db, 0, vesselMassMatrix(v), vesselRestoring(v, cb, kG)).roll;
        const double target = 1.3 * before;
        Vessel a = v;
        const RollTuningResult r1 =
            tuneRollPeriod(a, cb, db, 0, target, RollTuning::CentreOfGravityHeight);
        QVERIFY(std::abs(r1.period - target) < 1e-5);
        QVERIFY(a.centreOfGravity.z() > v.centreOfGravity.z()); // higher G: longer period
        const double check =
            naturalPeriods(db, 0, vesselMassMatrix(a), vesselRestoring(a, cb, kG)).roll;
        QVERIFY(std::abs(check - target) < 1e-5);
        Vessel b = v;
        const RollTuningResult r2 =
            tuneRollPeriod(b, cb, db, 0, target, RollTuning::RollRadiusOfGyration);
        QVERIFY(std::abs(r2.period - target) < 1e-5);
        QVERIFY(b.radiiOfGyration->x() > 2.5);
        Vessel c = v;
        QVERIFY_THROWS_EXCEPTION(InputError, tuneRollPeriod(c, cb, db, 0, 0.01 * before,
                                                            RollTuning::RollRadiusOfGyration));
    }

    // ---- roll damping ----
    void foilDampingMatrix()
    {
        // Rudder at (x, 0, z): n = y, nᵀJ = [0, 1, 0, −z, 0, x]; B = k (nᵀJ)ᵀ(nᵀJ),
        // k = ½ ρ U A C_Lα.
        Foil f{5.0, 2.5, Eigen::Vector3d(-48.0, 0.0, -3.0), 0.0};
        const double u = 10.0;
        const Matrix6d b = foilDamping(f, true, u, kRho);
        const double k = 0.5 * kRho * u * 5.0 * helmboldLiftSlope(2.0 * 2.5 * 2.5 / 5.0);
        QVERIFY(std::abs(b(1, 1) - k) < 1e-9 * k);
        QVERIFY(std::abs(b(1, 3) - 3.0 * k) < 1e-9 * k);
        QVERIFY(std::abs(b(1, 5) + 48.0 * k) < 1e-9 * k);
        QVERIFY(std::abs(b(3, 3) - 9.0 * k) < 1e-9 * k);
        QVERIFY(std::abs(b(5, 5) - 48.0 * 48.0 * k) < 1e-9 * k);
        QCOMPARE(b(2, 2), 0.0);
        QVERIFY(foilDamping(f, true, 0.0, kRho).isZero());
        // Helmbold limits: slender wing πΛ/2 as Λ -> 0, 2π as Λ -> ∞.
        QVERIFY(std::abs(helmboldLiftSlope(1e-4) / (kPi * 1e-4 / 2.0) - 1.0) < 1e-3);
        QVERIFY(std::abs(helmboldLiftSlope(1e5) / (2.0 * kPi) - 1.0) < 1e-4);
    }
    void foilLiftStiffnessMatrix()
    {
        // Galilean identity: a yaw angle ψ in the stream −U x̂ gives a rudder the same inflow as
        // a sway velocity v = −U ψ (both give the normal component U ψ), so the lift stiffness
        // of the yaw column equals −B(:, sway)/U and the rest of the matrix is zero:
        // C = −k (nᵀJ)ᵀ ẑ₆ᵀ with k = ½ ρ A C_Lα, i.e. C₁₅ = −k, C₃₅ = k z, C₅₅ = −k x (> 0 aft).
        Foil f{5.0, 2.5, Eigen::Vector3d(-48.0, 0.0, -3.0), 0.0};
        const double u = 10.0;
        const Matrix6d c = foilLiftStiffness(f, true, kRho);
        const Matrix6d b = foilDamping(f, true, u, kRho);
        QVERIFY((c.col(5) + b.col(1) / u).norm() < 1e-12 * b.norm() / u);
        QVERIFY(c.leftCols<5>().isZero());
        const double k = 0.5 * kRho * 5.0 * helmboldLiftSlope(2.0 * 2.5 * 2.5 / 5.0);
        QVERIFY(std::abs(c(5, 5) - 48.0 * k) < 1e-9 * k); // weathervane: restoring aft
        QVERIFY(std::abs(c(3, 5) + 3.0 * k) < 1e-9 * k);
        // A horizontal fin (normal z, x̂ × ẑ = −ŷ): a pitch θ (bow down) gives the inflow the
        // normal component −U θ (the flow meets the fin from above), as a heave velocity
        // w = U θ does, so C(:, pitch) = B(:, heave)/U.
        Foil fin{2.0, 1.0, Eigen::Vector3d(10.0, 5.0, -4.0), 0.0};
        const Matrix6d cf = foilLiftStiffness(fin, false, kRho);
        const Matrix6d bf = foilDamping(fin, false, u, kRho);
        QVERIFY((cf.col(4) - bf.col(2) / u).norm() < 1e-12 * bf.norm() / u);
        QVERIFY(cf.leftCols<4>().isZero() && cf.col(5).isZero());
        // The sum over a vessel's appendages.
        Appendages a;
        a.rudders = {f, f};
        a.fins = {fin};
        QVERIFY((appendageLiftStiffness(a, kRho) - (2.0 * c + cf)).norm() < 1e-9 * c.norm());
    }
    void ikedaSpeedDependence()
    {
        IkedaInput in;
        in.particulars = {175.0, 25.4, 9.5, 0.572, 0.97, 2.0}; // S175
        in.og = -(9.55 - 9.5);                                 // KG 9.55 m, d 9.5 m
        in.bilgeKeels = {{43.75, 0.45, Eigen::Vector3d(0, -11, -8)}};
        const double w = 2 * kPi / 20.0, phi = degToRad(10.0), b44 = 1e6;
        const RollDampingComponents c0 = ikedaRollDamping(in, w, phi, 0.0, b44);
        QCOMPARE(c0.lift, 0.0);
        QCOMPARE(c0.waveSpeedFactor, 1.0);
        QVERIFY(c0.friction > 0 && c0.eddy > 0 && c0.bilgeKeel > 0);
        const double u = knotsToMs(20.0);
        const RollDampingComponents c1 = ikedaRollDamping(in, w, phi, u, b44);
        // Ikeda's speed factors: friction × (1 + 4.1 U/(ωL)); eddy × (0.04K)²/(1+(0.04K)²).
        QVERIFY(std::abs(c1.friction / c0.friction - (1.0 + 4.1 * u / (w * 175.0))) < 1e-12);
        const double kk = 0.04 * w * 175.0 / u;
        QVERIFY(std::abs(c1.eddy / c0.eddy - kk * kk / (1 + kk * kk)) < 1e-12);
        QVERIFY(c1.lift > 0.0);
        QCOMPARE(c1.bilgeKeel, c0.bilgeKeel);
        // S175 is inside Kawahara's validity range.
        QVERIFY2(ikedaWarnings(in, w).empty(),
                 ikedaWarnings(in, w).empty() ? "" : ikedaWarnings(in, w)[0].c_str());
        // Nondimensional total B̂44 of a cargo ship at 10°, zero speed is O(0.005 .. 0.02)
        // (Kawahara et al. 2011, Fig. 10-14): check the viscous part is in that range.
        const double scale =
            kRho * 175.0 * 25.4 * 9.5 * 0.572 * 25.4 * 25.4 / std::sqrt(25.4 / (2 * kG));
        const double bhat = (c0.friction + c0.eddy + c0.bilgeKeel) / scale;
        qInfo("S175 B44hat viscous at 10 deg: F %.5f E %.5f BK %.5f", c0.friction / scale,
              c0.eddy / scale, c0.bilgeKeel / scale);
        QVERIFY(bhat > 0.002 && bhat < 0.03);
    }
    void percentCriticalAndLinearisation()
    {
        HydroDatabase db = wamitHemisphere();
        MotionSystem sys;
        sys.hydro = &db;
        sys.bodies = {hemisphereBody()};
        MotionBody& b = sys.bodies[0];
        b.externalStiffness(0, 0) = b.externalStiffness(1, 1) = 1e4;
        b.externalStiffness(5, 5) = 1e5;
        // Quadratic roll damping Bq φ̇|φ̇| -> harmonic equivalent (8/3π) Bq v (v = amplitude):
        // with the statistical amplitude v = sqrt(9π/8) σ this is sqrt(8/π) Bq σ.
        const double bq = 5e6;
        b.viscousDamping = [bq](double, double, double v) {
            Matrix6d m = Matrix6d::Zero();
            m(3, 3) = 8.0 / (3.0 * kPi) * bq * v;
            return m;
        };
        db.headings = {0.0};
        // Make roll excited: rotate the heading's excitation into sway/roll (mirror of
        // surge/pitch: F2 = F1, F4 = −F5) for this test.
        for (auto& f : db.frequencies) {
            f.froudeKrylov(1) = f.froudeKrylov(0);
            f.froudeKrylov(3) = -f.froudeKrylov(4);
        }
        std::vector<double> omegas;
        for (double w = 0.3; w <= 3.0 + 1e-9; w += 0.02)
            omegas.push_back(w);
        // JONSWAP-free test spectrum: Pierson–Moskowitz, Hs = 2 m, Tp = 6 s.
        const double hs = 2.0, wp = 2 * kPi / 6.0;
        auto pm = [=](double w) {
            return 5.0 / 16.0 * hs * hs * std::pow(wp, 4) / std::pow(w, 5) *
                   std::exp(-1.25 * std::pow(wp / w, 4));
        };
        b.rollVelocityAmplitude = 0.1;
        const RollLinearisation r = linearizeRollDamping(sys, 0, 0.0, 0, omegas, pm);
        QVERIFY(r.converged);
        qInfo("linearisation: %d iterations, sigma_rollrate %.5f rad/s, B44eq %.4g", r.iterations,
              r.rollVelocityRms, r.equivalentRollDamping);
        QVERIFY(std::abs(r.equivalentRollDamping - std::sqrt(8.0 / kPi) * bq * r.rollVelocityRms) <
                1e-3 * r.equivalentRollDamping);
        // Fixed point: recomputing σ with the converged damping returns σ (to the tolerance).
        double m2 = 0.0, prev = 0.0;
        for (std::size_t i = 0; i < omegas.size(); ++i) {
            const MotionSolution s = solveMotions(sys, 0.0, 0, omegas[i]);
            const double v = std::norm(s.xi(3)) * s.omegaE * s.omegaE * pm(omegas[i]);
            if (i)
                m2 += 0.5 * (v + prev) * (omegas[i] - omegas[i - 1]);
            prev = v;
        }
        QVERIFY(std::abs(std::sqrt(m2) / r.rollVelocityRms - 1.0) < 1e-3);
    }
    void ikedaFrequencyTrend()
    {
        // Analytic ω dependence of Ikeda's components at a fixed roll amplitude (roll_damping.h):
        // friction B_F ∝ ω C_f with C_f ∝ (T)^{-1/2}, T = 2π/ω  ->  B_F ∝ sqrt(ω) at U = 0, times
        // (1 + 4.1 U/(ωL)) at speed; eddy B_E ∝ ω̂ φa ∝ ω at U = 0; bilge keels ∝ ω̂ ∝ ω;
        // lift has no ω. Exact identities of the formulas: 1e-12.
        IkedaInput in;
        in.particulars = {175.0, 25.4, 9.5, 0.572, 0.97, 2.0}; // S175
        in.og = -(9.55 - 9.5);
        in.bilgeKeels = {{43.75, 0.45, Eigen::Vector3d(0, -11, -8)}};
        const double w = 2 * kPi / 20.0, phi = degToRad(5.0), u = knotsToMs(20.0);
        const RollDampingComponents a = ikedaRollDamping(in, w, phi, 0.0, 0.0);
        const RollDampingComponents b = ikedaRollDamping(in, 2 * w, phi, 0.0, 0.0);
        QVERIFY(std::abs(b.friction / a.friction - std::sqrt(2.0)) < 1e-12);
        QVERIFY(std::abs(b.eddy / a.eddy - 2.0) < 1e-12);
        QVERIFY(std::abs(b.bilgeKeel / a.bilgeKeel - 2.0) < 1e-12);
        const RollDampingComponents as = ikedaRollDamping(in, w, phi, u, 0.0);
        const RollDampingComponents bs = ikedaRollDamping(in, 2 * w, phi, u, 0.0);
        const double speedRatio = (1.0 + 4.1 * u / (2 * w * 175.0)) / (1.0 + 4.1 * u / (w * 175.0));
        QVERIFY(std::abs(bs.friction / as.friction - std::sqrt(2.0) * speedRatio) < 1e-12);
        QCOMPARE(bs.lift, as.lift);
    }
    void vesselIkedaDampingPerFrequency()
    {
        // The vessel's damping function is Ikeda's B(ω, φa = v/ω_φ, U) at every |ω_e|: at the
        // natural roll frequency it equals the value evaluated once at ω_φ (the former model),
        // elsewhere it follows vesselRollDamping at that ω (identity: 1e-9 relative).
        HydroDatabase db = wamitHemisphere();
        Vessel v = parseVessel(kVesselJson, "t.json");
        v.mass = kRho * 2.0 / 3.0 * kPi * std::pow(kA, 3);
        v.centreOfGravity = Eigen::Vector3d(0, 0, -2.0);
        v.radiiOfGyration = Eigen::Vector3d(2.5, 2.5, 2.5);
        v.rollDamping.model = RollDampingModel::Ikeda;
        v.rollDamping.referenceRollAmplitude = degToRad(5.0);
        const VesselDynamics d = makeVesselDynamics(v, hemisphereBuoyancy(), db, 0);
        const double wr = 2 * kPi / d.periods.roll;
        QVERIFY(std::abs(d.body.rollFrequency - wr) < 1e-12);
        const double crit = 0.0; // not used by the Ikeda model
        const double vel = wr * degToRad(5.0);
        for (double u : {0.0, 5.0}) {
            const double atRoll = d.body.viscousDamping(u, wr, vel)(3, 3);
            const double old = vesselRollDamping(v, db, 0, wr, u, degToRad(5.0), crit).additional();
            QVERIFY2(std::abs(atRoll - old) < 1e-9 * std::abs(old),
                     qPrintable(QString("U %1: %2 vs %3").arg(u).arg(atRoll).arg(old)));
            for (double w : {0.5 * wr, 1.5 * wr}) {
                const double got = d.body.viscousDamping(u, w, vel)(3, 3);
                const double want =
                    vesselRollDamping(v, db, 0, w, u, degToRad(5.0), crit).additional();
                QVERIFY2(
                    std::abs(got - want) < 1e-9 * std::abs(want),
                    qPrintable(QString("U %1 ω %2: %3 vs %4").arg(u).arg(w).arg(got).arg(want)));
                QVERIFY(std::abs(got - atRoll) > 1e-3 * atRoll); // it does depend on ω
            }
            // ω_e -> 0 (following seas) is accepted and floored at the lowest database ω.
            const double w0 = frequencyRange(db).first;
            QCOMPARE(d.body.viscousDamping(u, 0.0, vel)(3, 3),
                     d.body.viscousDamping(u, w0, vel)(3, 3));
        }
    }
    void linearisationWithPerFrequencyIkeda()
    {
        // Statistical linearisation with the per-frequency Ikeda damping converges, and the
        // result is a fixed point (σ recomputed with the converged damping returns σ, 1e-3).
        HydroDatabase db = wamitHemisphere();
        Vessel v = parseVessel(kVesselJson, "t.json");
        v.mass = kRho * 2.0 / 3.0 * kPi * std::pow(kA, 3);
        v.centreOfGravity = Eigen::Vector3d(0, 0, -2.0);
        v.radiiOfGyration = Eigen::Vector3d(2.5, 2.5, 2.5);
        v.rollDamping.model = RollDampingModel::Ikeda;
        v.rollDamping.referenceRollAmplitude = degToRad(5.0);
        db.headings = {0.0};
        for (auto& f : db.frequencies) { // roll excitation as in percentCriticalAndLinearisation
            f.froudeKrylov(1) = f.froudeKrylov(0);
            f.froudeKrylov(3) = -f.froudeKrylov(4);
        }
        const VesselDynamics d = makeVesselDynamics(v, hemisphereBuoyancy(), db, 0);
        MotionSystem sys;
        sys.hydro = &db;
        sys.bodies = {d.body};
        sys.bodies[0].externalStiffness(0, 0) = sys.bodies[0].externalStiffness(1, 1) = 1e4;
        sys.bodies[0].externalStiffness(5, 5) = 1e5;
        std::vector<double> omegas;
        for (double w = 0.3; w <= 3.0 + 1e-9; w += 0.02)
            omegas.push_back(w);
        const double hs = 2.0, wp = 2 * kPi / 6.0;
        auto pm = [=](double w) {
            return 5.0 / 16.0 * hs * hs * std::pow(wp, 4) / std::pow(w, 5) *
                   std::exp(-1.25 * std::pow(wp / w, 4));
        };
        for (double u : {0.0, 5.0}) {
            MotionSystem s = sys;
            const RollLinearisation r = linearizeRollDamping(s, 0, u, 0, omegas, pm);
            qInfo("per-frequency Ikeda, U = %.0f m/s: %d iterations, converged %d, sigma_rate "
                  "%.5f rad/s, B44eq(w_roll) %.4g",
                  u, r.iterations, int(r.converged), r.rollVelocityRms, r.equivalentRollDamping);
            QVERIFY(r.converged);
            double m2 = 0.0, prev = 0.0;
            for (std::size_t i = 0; i < omegas.size(); ++i) {
                const MotionSolution m = solveMotions(s, u, 0, omegas[i]);
                const double x = std::norm(m.xi(3)) * m.omegaE * m.omegaE * pm(omegas[i]);
                if (i)
                    m2 += 0.5 * (x + prev) * (omegas[i] - omegas[i - 1]);
                prev = x;
            }
            QVERIFY(std::abs(std::sqrt(m2) / r.rollVelocityRms - 1.0) < 1e-3);
        }
    }
    void vesselDynamicsPercentCritical()
    {
        HydroDatabase db = wamitHemisphere();
        Vessel v = parseVessel(kVesselJson, "t.json");
        v.mass = kRho * 2.0 / 3.0 * kPi * std::pow(kA, 3);
        v.centreOfGravity = Eigen::Vector3d(0, 0, -2.0);
        v.radiiOfGyration = Eigen::Vector3d(2.5, 2.5, 2.5);
        v.appendages = {};
        const VesselDynamics d = makeVesselDynamics(v, hemisphereBuoyancy(), db, 0);
        const double wr = 2 * kPi / d.periods.roll;
        const double crit =
            2.0 * std::sqrt(d.body.stiffness(3, 3) * effectiveRollInertia(db, 0, d.body.mass, wr));
        // Percent of critical is frequency independent: the same at ω_φ and 2 ω_φ.
        QVERIFY(std::abs(d.body.viscousDamping(0.0, wr, 0.1)(3, 3) - 0.05 * crit) < 1e-6 * crit);
        QVERIFY(std::abs(d.body.viscousDamping(0.0, 2 * wr, 0.1)(3, 3) - 0.05 * crit) <
                1e-6 * crit);
        QVERIFY(std::abs(d.rollDamping.percentCritical - 0.05 * crit) < 1e-6 * crit);
    }
    void alongsideCouplingIdentities()
    {
        // alongside.h: C = Dᵀ K D is symmetric, positive semi-definite, and exerts no force
        // when the pair moves as one rigid body (ξ_b = T ξ_s). Exact identities: 1e-9.
        Matrix6d k = Matrix6d::Zero();
        k(0, 0) = 3e3;
        k(1, 1) = 2e3;
        k(5, 5) = 1.6e4;
        k(1, 5) = k(5, 1) = 1e3;
        const Eigen::Vector3d os(0, 0, 0), ob(4.0, -9.0, 0.0);
        const double yaw = degToRad(10.0);
        const Eigen::MatrixXd c = alongsideCoupling(k, os, ob, yaw);
        QCOMPARE(c.rows(), 12);
        QVERIFY((c - c.transpose()).norm() < 1e-12 * c.norm());
        const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(c);
        QVERIFY(eig.eigenvalues().minCoeff() > -1e-9 * eig.eigenvalues().maxCoeff());
        std::mt19937 rng(7);
        std::uniform_real_distribution<double> u(-1.0, 1.0);
        for (int trial = 0; trial < 5; ++trial) {
            Vector6d xs;
            for (int i = 0; i < 6; ++i)
                xs(i) = u(rng);
            Matrix6d t = Matrix6d::Identity();
            t.topRows<3>() = pointTransfer(ob - os);
            Eigen::VectorXd x(12);
            x << xs, t * xs;
            QVERIFY((c * x).norm() < 1e-9 * c.norm() * x.norm());
        }
        // A relative sway of the boat alone is resisted by the (rotated) sway stiffness.
        Eigen::VectorXd x = Eigen::VectorXd::Zero(12);
        x(7) = 1.0;
        const double ky =
            std::cos(yaw) * std::cos(yaw) * k(1, 1) + std::sin(yaw) * std::sin(yaw) * k(0, 0);
        QVERIFY(std::abs((c * x)(7) - ky) < 1e-9 * ky);
    }
    void combinedWithoutInteractionEqualsSingles()
    {
        // Two single-body databases combined without interaction and without lines give each
        // body's single RAO exactly (block diagonal system): 1e-10.
        const HydroDatabase one = wamitHemisphere();
        const HydroDatabase two = combineWithoutInteraction(one, one);
        QCOMPARE(two.nBodies(), 2);
        MotionSystem s1, s2;
        s1.hydro = &one;
        s1.bodies = {hemisphereBody()};
        s2.hydro = &two;
        s2.bodies = {hemisphereBody(), hemisphereBody()};
        for (double w : {0.4, 0.8, 1.2}) {
            const MotionSolution a = solveMotions(s1, 0.0, 0, w);
            const MotionSolution b = solveMotions(s2, 0.0, 0, w);
            QVERIFY((b.xi.head(6) - a.xi).norm() < 1e-10 * a.xi.norm());
            QVERIFY((b.xi.tail(6) - a.xi).norm() < 1e-10 * a.xi.norm());
        }
        HydroDatabase other = one;
        other.headings.push_back(1.0);
        QVERIFY_THROWS_EXCEPTION(InputError, combineWithoutInteraction(one, other));
    }
    void restraintGovernedPerBodyExternalOnly()
    {
        // Issue 17: bit b of restraintGoverned is set where body b's own external stiffness in
        // sway (or yaw) exceeds its inertia ω_e² |M + A| (motion_system.h); the coupling (the
        // boat's lines) does not count. Body 1 gets a sway spring of 2 × its inertia at
        // 0.4 rad/s: set there, clear at 1.2 rad/s where the inertia has grown about ninefold
        // (ω² × (M + A), A of the WAMIT hemisphere); body 0 is held only by a stiff line to
        // body 1 (1e9 N/m, far above any inertia here) and is never flagged.
        const HydroDatabase one = wamitHemisphere();
        const HydroDatabase two = combineWithoutInteraction(one, one);
        MotionSystem sys;
        sys.hydro = &two;
        sys.bodies = {hemisphereBody(), hemisphereBody()};
        const auto inertia = [&](double w) {
            const MotionEquations eq = assembleMotions(sys, 0.0, 0, w);
            return w * w * std::abs(eq.mass(7, 7) + eq.addedMass(7, 7));
        };
        const double k = 2.0 * inertia(0.4);
        QVERIFY(inertia(1.2) > 2.0 * k); // the premise of the clear case
        sys.bodies[1].externalStiffness(1, 1) = k;
        sys.couplingStiffness = Eigen::MatrixXd::Zero(12, 12);
        const double line = 1e9;
        sys.couplingStiffness(1, 1) = sys.couplingStiffness(7, 7) = line;
        sys.couplingStiffness(1, 7) = sys.couplingStiffness(7, 1) = -line;
        QCOMPARE(solveMotions(sys, 0.0, 0, 0.4).restraintGoverned, std::uint32_t{2});
        QCOMPARE(solveMotions(sys, 0.0, 0, 1.2).restraintGoverned, std::uint32_t{0});
        // Yaw counts the same way, for the body that carries the spring.
        sys.bodies[1].externalStiffness(1, 1) = 0.0;
        sys.bodies[0].externalStiffness(5, 5) = 1e12;
        QCOMPARE(solveMotions(sys, 0.0, 0, 1.2).restraintGoverned, std::uint32_t{1});
    }
    void farApartPairOfUncoupledBodiesEqualsSingle()
    {
        // A two-body database whose cross-body blocks are zero (bodies infinitely far apart)
        // must reproduce each single-body RAO exactly (the solver's block structure).
        HydroDatabase one = wamitHemisphere();
        HydroDatabase two = one;
        two.bodies.push_back({"second", Eigen::Vector3d(0.0, 500.0, 0.0), 0.0, 0, 0});
        for (std::size_t i = 0; i < two.frequencies.size(); ++i) {
            auto& f = two.frequencies[i];
            const auto& g = one.frequencies[i];
            f.addedMass = Eigen::MatrixXd::Zero(12, 12);
            f.damping = Eigen::MatrixXd::Zero(12, 12);
            f.addedMass.topLeftCorner(6, 6) = f.addedMass.bottomRightCorner(6, 6) = g.addedMass;
            f.damping.topLeftCorner(6, 6) = f.damping.bottomRightCorner(6, 6) = g.damping;
            f.froudeKrylov = Eigen::MatrixXcd::Zero(12, 1);
            f.froudeKrylov.topRows(6) = g.froudeKrylov;
            // Heading 0 travels along x: same phase at y = 500 m.
            f.froudeKrylov.bottomRows(6) = g.froudeKrylov;
            f.diffraction = Eigen::MatrixXcd::Zero(12, 1);
        }
        MotionSystem s1, s2;
        s1.hydro = &one;
        s1.bodies = {hemisphereBody()};
        s2.hydro = &two;
        s2.bodies = {hemisphereBody(), hemisphereBody()};
        NullFeedback fb;
        const RaoTable t1 = computeRaos(s1, {0.0, 3.0}, {0.0}, {0.4, 0.9, 1.5}, fb);
        const RaoTable t2 = computeRaos(s2, {0.0, 3.0}, {0.0}, {0.4, 0.9, 1.5}, fb);
        for (std::size_t i = 0; i < t1.solutions.size(); ++i) {
            const Eigen::VectorXcd& a = t1.solutions[i].xi;
            const Eigen::VectorXcd& b = t2.solutions[i].xi;
            QVERIFY((a - b.head(6)).norm() < 1e-10 * a.norm());
            QVERIFY((a - b.tail(6)).norm() < 1e-10 * a.norm());
        }
    }
};

QTEST_APPLESS_MAIN(TestMotion)
#include "test_motion.moc"
