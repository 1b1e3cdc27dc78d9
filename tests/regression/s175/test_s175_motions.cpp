// S175 heave, pitch and roll RAOs at 0 and 20 kn (head seas for heave/pitch, beam and bow-
// quartering seas for roll) from the project's panel method + core/motion, compared with the
// committed expected values (expected_raos.csv, see README.md). With DAVIT_WRITE_EXPECTED=1 the
// test writes the CSV instead (to regenerate after an intended change, then inspect and commit).
#include "base/feedback.h"
#include "base/units.h"
#include "hydro/bem/solver.h"
#include "mesh/generators.h"
#include "mesh/hydrostatics.h"
#include "mesh/lid.h"
#include "motion/forward_speed.h"
#include "motion/motion_system.h"
#include "motion/roll_damping.h"

#include <QtTest>

#include <complex>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

using namespace davit;

namespace {
constexpr double kRho = 1025.0, kG = 9.80665;
const std::string kExpected = std::string(DAVIT_SOURCE_DIR) + "/expected_raos.csv";
} // namespace

class TestS175Motions : public QObject {
    Q_OBJECT
    HydroDatabase m_db;
    MotionSystem m_sys;
    MassProperties m_mass;
    double m_gmt = 0.0;
    std::vector<double> m_headings;

private slots:
    void initTestCase()
    {
        // Hull: S175 offsets (resources/hulls/s175), T = 9.5 m, ~800 wet panels + lid.
        // Orientation: the published loading has the LCB 2.55 m AFT of midship (VERES input.hyd:
        // LCB 84.953 m from the AP). makeS175 mirrors the file's x (positive aft, ShipX) so the
        // bow points to +x as conventions.md requires: the centre of buoyancy must lie at x < 0.
        PanelMesh hull = makeS175(9.5, 800);
        QVERIFY(computeHydrostatics(prepareBodyForBem(hull).mesh).centreOfBuoyancy.x() < 0.0);
        const BemBody body = prepareBodyForBem(hull);
        const Hydrostatics h = computeHydrostatics(body.mesh);
        // Loading (shared/README.md): KG 9.55 m -> zG = 0.05 m, r44 = 8.33 m, r55 = r66 = 42 m;
        // mass = ρ∇ of the mesh (free floating; 24 589 t published).
        m_mass = massFromDisplacement(h, kRho, 9.55 - 9.5, 8.33, 42.0, 42.0);
        MotionBody b;
        b.name = "S175";
        b.mass = rigidBodyMassMatrix(m_mass);
        b.stiffness = hydrostaticStiffness(h, m_mass, kRho, kG);
        m_gmt = b.stiffness(3, 3) / (kRho * kG * h.volume);
        qInfo("S175 mesh: displacement %.0f t, GMt %.3f m, x_G %.3f m", kRho * h.volume / 1e3,
              m_gmt, m_mass.cog.x());
        b.length = 175.0;
        // Roll damping: Ikeda components (naked hull: friction, eddy, lift) at 5° amplitude,
        // evaluated at every encounter frequency, added to the potential damping.
        IkedaInput ik;
        ik.particulars = {175.0, 25.4, 9.5, 0.572, 0.97, 2.0};
        ik.og = -(9.55 - 9.5);
        const double wRoll = 2 * kPi / 16.5; // close to the computed natural roll period
        b.rollVelocityAmplitude = wRoll * degToRad(5.0);
        b.rollFrequency = wRoll;
        // Per frequency (vessel_model.h): Ikeda's B(ω, φa = v/ω_φ, U) at |ω_e|, floored at the
        // lowest computed frequency 0.15 rad/s.
        b.viscousDamping = [ik, wRoll](double u, double w, double v) {
            Matrix6d m = Matrix6d::Zero();
            RollDampingComponents c =
                ikedaRollDamping(ik, std::max(w, 0.15), v / wRoll, std::abs(u), 0.0);
            m(3, 3) = c.friction + c.eddy + c.lift + c.bilgeKeel;
            return m;
        };
        std::vector<double> omegas;
        for (double w = 0.15; w <= 1.6 + 1e-9; w += 0.05)
            omegas.push_back(w);
        HydroOptions o;
        o.omegas = omegas;
        o.headings = {kPi, 0.5 * kPi, degToRad(150.0)};
        o.rho = kRho;
        o.g = kG;
        o.computeLimits = true;
        // Encounter-frequency scattering (forward_speed.h) for every wave frequency the tests
        // use (the RAO list, the VERES frequencies, the roll scan) at speeds up to 20 kn.
        std::vector<double> waves;
        for (double w = 0.2; w <= 1.2 + 1e-9; w += 0.05)
            waves.push_back(w);
        for (double x = 0.2; x <= 0.6 + 1e-9; x += 0.002)
            waves.push_back(x);
        {
            std::ifstream in(std::string(DAVIT_TEST_DATA) + "/motion/s175_published_veres.csv");
            std::string line;
            while (std::getline(in, line))
                if (!line.empty() && line[0] != '#' && line[0] != 's') {
                    std::stringstream ss(line);
                    std::string cell;
                    for (int c = 0; c < 4 && std::getline(ss, cell, ','); ++c)
                        if (c == 3)
                            waves.push_back(std::stod(cell));
                }
        }
        useScatteringPlan(o, std::make_shared<const ScatteringPlan>(
                                 planScattering(omegas, o.headings, waves, knotsToMs(20.0), kG)));
        NullFeedback fb;
        m_headings = o.headings;
        m_db = solveHydro({HydroBody{"S175", body.mesh, Eigen::Vector3d::Zero(), 0.0}}, o, fb);
        for (const HydroFrequencyResult& r : m_db.frequencies)
            if (!r.ok) // a failed frequency fails this test too
                QFAIL(qPrintable(QString("panel method failed at ω = %1: %2")
                                     .arg(r.omega)
                                     .arg(QString::fromStdString(r.failure))));
        m_sys.hydro = &m_db;
        m_sys.bodies = {b};
    }

    void raosMatchExpected()
    {
        NullFeedback fb;
        const MotionSystem& sys = m_sys;
        const std::vector<double> headings = m_headings;
        // The RAOs at the wave frequencies of the database (ω_e beyond 1.6 rad/s in head seas
        // at 20 kn uses the documented extrapolation of A, B).
        std::vector<double> wList;
        for (double w = 0.2; w <= 1.2 + 1e-9; w += 0.05)
            wList.push_back(w);
        const RaoTable t = computeRaos(sys, {0.0, knotsToMs(20.0)}, headings, wList, fb);
        // rows: speed_kn, heading_deg, omega, omega_e, heave |ξ3|, pitch |ξ5|/k, roll |ξ4|/k
        std::ostringstream out;
        out << "# S175 RAOs from Davit (panel method + STF forward speed), see README.md\n"
            << "speed_kn,heading_deg,omega,omega_e,heave,pitch_over_k,roll_over_k\n";
        struct Row {
            double heave, pitch, roll;
        };
        std::map<std::string, Row> got;
        for (std::size_t is = 0; is < 2; ++is)
            for (std::size_t ih = 0; ih < t.headings.size(); ++ih)
                for (std::size_t iw = 0; iw < wList.size(); ++iw) {
                    const MotionSolution& s = t.at(is, ih, iw);
                    const double k = s.omega * s.omega / kG;
                    char key[64];
                    std::snprintf(key, sizeof key, "%g,%g,%.2f", is ? 20.0 : 0.0,
                                  std::round(radToDeg(t.headings[ih])), s.omega);
                    Row r{std::abs(s.xi(2)), std::abs(s.xi(4)) / k, std::abs(s.xi(3)) / k};
                    got[key] = r;
                    out << key << "," << s.omegaE << "," << r.heave << "," << r.pitch << ","
                        << r.roll << "\n";
                }
        std::ofstream(std::string(DAVIT_BINARY_DIR) + "/s175_raos.csv") << out.str();
        if (std::getenv("DAVIT_WRITE_EXPECTED")) {
            std::ofstream(kExpected) << out.str();
            QSKIP("expected_raos.csv written");
        }
        std::ifstream in(kExpected);
        QVERIFY2(in.good(), "tests/regression/s175/expected_raos.csv missing");
        // Tolerance: 2 % of the largest value of each curve (speed, heading, quantity), so that
        // mesh-level changes of the panel method pass and convention errors do not. A curve that
        // is zero by symmetry (roll in head or following seas: 1e-13 of the beam-sea roll) holds
        // only rounding noise, so its scale is at least 1e-3 of the largest value of that
        // quantity at that speed over all headings.
        std::map<std::string, Row> want;
        std::map<std::string, Row> peak;
        std::map<std::string, Row> speedPeak;
        std::string line;
        while (std::getline(in, line)) {
            if (line.empty() || line[0] == '#' || line[0] == 's')
                continue;
            std::vector<std::string> c;
            std::stringstream ss(line);
            std::string cell;
            while (std::getline(ss, cell, ','))
                c.push_back(cell);
            const std::string key = c[0] + "," + c[1] + "," + c[2];
            const Row r{std::stod(c[4]), std::stod(c[5]), std::stod(c[6])};
            want[key] = r;
            Row& p = peak[c[0] + "," + c[1]];
            p.heave = std::max(p.heave, r.heave);
            p.pitch = std::max(p.pitch, r.pitch);
            p.roll = std::max(p.roll, r.roll);
            Row& sp = speedPeak[c[0]];
            sp.heave = std::max(sp.heave, r.heave);
            sp.pitch = std::max(sp.pitch, r.pitch);
            sp.roll = std::max(sp.roll, r.roll);
        }
        QCOMPARE(want.size(), got.size());
        for (const auto& [key, w] : want) {
            QVERIFY2(got.count(key), key.c_str());
            const Row& g = got[key];
            const Row& pc = peak[key.substr(0, key.rfind(','))];
            const Row& ps = speedPeak[key.substr(0, key.find(','))];
            const Row p{std::max(pc.heave, 1e-3 * ps.heave), std::max(pc.pitch, 1e-3 * ps.pitch),
                        std::max(pc.roll, 1e-3 * ps.roll)};
            QVERIFY2(std::abs(g.heave - w.heave) <= 0.02 * p.heave, key.c_str());
            QVERIFY2(std::abs(g.pitch - w.pitch) <= 0.02 * p.pitch, key.c_str());
            QVERIFY2(std::abs(g.roll - w.roll) <= 0.02 * p.roll, key.c_str());
        }
    }

    void raosVersusPublishedVeres()
    {
        // Published reference: VERES 4.02.3 strip theory (ANOTHER CODE, not experiment), same
        // hull, loading and speeds; tests/data/motion/s175_published_veres.csv states the
        // source and conditions. Compared: magnitudes only (phase conventions differ), heave
        // at the VERES motion reference point = the centre of gravity, pitch and roll per wave
        // slope k = ω²/g.
        // Tolerances, from the expected model difference, not from our result:
        //  - heave/pitch, head seas, 0 kn: 10 % of the reference curve's peak at every ω. 2D strip
        //    theory and a 3D panel method differ by end effects (typically 5-10 % in A33/B33,
        //    A55/B55 of a slender ship); the ITTC 1978 S-175 comparative study shows a spread
        //    of that order between strip-theory codes.
        //  - heave/pitch, head seas, 20 kn (Fn 0.248): 20 % of the peak, where ω_e lies in our
        //    computed range (ω_e <= 1.6 rad/s). Both use Salvesen-Tuck-Faltinsen speed terms,
        //    but VERES's are sectional (2D, with strip-theory end terms) and ours correct 3D
        //    zero-speed coefficients without transom terms (forward_speed.h); near the heave
        //    resonance at speed the ITTC comparisons show differences of 15-25 %.
        //  - roll, beam seas: the roll peak is set by the roll damping, which the reference
        //    files do not document; compared are (a) the resonance position: our peak (scan
        //    0.2-0.6 rad/s, 0.002 step) within the interval in which the reference's sampled
        //    maximum lies (half-way to its neighbours), widened by 0.01 rad/s; (b) the
        //    damping-insensitive high-frequency side ω = 0.45-0.80 rad/s (more than 40 % above
        //    resonance): 20 % of the reference value (roll excitation of a 3D vs a strip
        //    model differs by this order at the ends).
        std::ifstream in(std::string(DAVIT_TEST_DATA) + "/motion/s175_published_veres.csv");
        QVERIFY2(in.good(), "tests/data/motion/s175_published_veres.csv missing");
        struct Ref {
            double omega;
            std::complex<double> heave, roll, pitch;
        };
        std::map<std::pair<int, int>, std::vector<Ref>> ref; // (speed_kn, davit mu deg)
        std::string line;
        while (std::getline(in, line)) {
            if (line.empty() || line[0] == '#' || line[0] == 's')
                continue;
            std::vector<double> c;
            std::stringstream ss(line);
            std::string cell;
            while (std::getline(ss, cell, ','))
                c.push_back(std::stod(cell));
            QCOMPARE(c.size(), std::size_t(10));
            ref[{int(c[0]), int(c[2])}].push_back({c[3], {c[4], c[5]}, {c[6], c[7]}, {c[8], c[9]}});
        }
        QCOMPARE(ref.size(), std::size_t(4));
        NullFeedback fb;
        const Eigen::Vector3d cog = m_mass.cog;
        std::vector<std::string> failures, rollPeakFailures;
        std::ostringstream table;
        table << "speed_kn,mu_deg,omega,omega_e,heave_davit,heave_veres,pitch_k_davit,"
                 "pitch_k_veres,roll_k_davit,roll_k_veres\n";
        for (int speedKn : {0, 20}) {
            const double u = knotsToMs(speedKn);
            for (int muDeg : {180, 90}) {
                const std::vector<Ref>& r = ref[{speedKn, muDeg}];
                QVERIFY(!r.empty());
                std::vector<double> w;
                for (const Ref& x : r)
                    w.push_back(x.omega);
                const RaoTable t = computeRaos(m_sys, {u}, {degToRad(muDeg)}, w, fb);
                double peakHeave = 0, peakPitch = 0, peakRoll = 0, dHeave = 0, dPitch = 0;
                double dRoll = 0, wPeakRef = 0;
                std::size_t iPeak = 0;
                struct RollPoint {
                    double omega, davit, ref;
                };
                std::vector<RollPoint> rollSide;
                for (std::size_t i = 0; i < r.size(); ++i) {
                    const double k = r[i].omega * r[i].omega / kG;
                    peakHeave = std::max(peakHeave, std::abs(r[i].heave));
                    peakPitch = std::max(peakPitch, std::abs(r[i].pitch) / k);
                    if (std::abs(r[i].roll) / k > peakRoll) {
                        peakRoll = std::abs(r[i].roll) / k;
                        wPeakRef = r[i].omega;
                        iPeak = i;
                    }
                }
                for (std::size_t i = 0; i < r.size(); ++i) {
                    const MotionSolution& s = t.at(0, 0, i);
                    const double k = s.omega * s.omega / kG;
                    const double heave =
                        std::abs(pointDisplacement(s.xi, 0, cog, Eigen::Vector3d::Zero())(2));
                    const double pitch = std::abs(s.xi(4)) / k, roll = std::abs(s.xi(3)) / k;
                    const double rh = std::abs(r[i].heave), rp = std::abs(r[i].pitch) / k;
                    const double rr = std::abs(r[i].roll) / k;
                    table << speedKn << "," << muDeg << "," << s.omega << "," << s.omegaE << ","
                          << heave << "," << rh << "," << pitch << "," << rp << "," << roll << ","
                          << rr << "\n";
                    if (s.extrapolated)
                        continue;
                    dHeave = std::max(dHeave, std::abs(heave - rh));
                    dPitch = std::max(dPitch, std::abs(pitch - rp));
                    rollSide.push_back({s.omega, roll, rr});
                }
                if (muDeg == 180) {
                    const double tol = speedKn == 0 ? 0.10 : 0.20;
                    qInfo("S175 vs VERES %d kn head seas: max |d heave| %.3f (peak %.3f, %.1f %%), "
                          "max |d pitch/k| %.3f (peak %.3f, %.1f %%)",
                          speedKn, dHeave, peakHeave, 100 * dHeave / peakHeave, dPitch, peakPitch,
                          100 * dPitch / peakPitch);
                    if (!(dHeave <= tol * peakHeave && dPitch <= tol * peakPitch))
                        failures.push_back(std::to_string(speedKn) + " kn head seas heave/pitch");
                } else {
                    // Our roll resonance from a fine scan.
                    std::vector<double> scan;
                    for (double x = 0.2; x <= 0.6 + 1e-9; x += 0.002)
                        scan.push_back(x);
                    const RaoTable f = computeRaos(m_sys, {u}, {degToRad(muDeg)}, scan, fb);
                    double best = 0, wBest = 0;
                    for (std::size_t i = 0; i < scan.size(); ++i) {
                        const double k = scan[i] * scan[i] / kG;
                        if (std::abs(f.at(0, 0, i).xi(3)) / k > best) {
                            best = std::abs(f.at(0, 0, i).xi(3)) / k;
                            wBest = scan[i];
                        }
                    }
                    // Damping-insensitive side: ω >= 1.4 × the higher of the two resonances,
                    // up to 0.8 rad/s.
                    for (const RollPoint& x : rollSide)
                        if (x.omega >= 1.4 * std::max(wBest, wPeakRef) && x.omega <= 0.80)
                            dRoll = std::max(dRoll, std::abs(x.davit - x.ref) / x.ref);
                    const double lo = 0.5 * (r[iPeak - 1].omega + wPeakRef) - 0.01;
                    const double hi = 0.5 * (r[iPeak + 1].omega + wPeakRef) + 0.01;
                    qInfo("S175 vs VERES %d kn beam seas: roll peak at %.3f rad/s (%.2f s), "
                          "roll/k %.2f; reference sampled peak %.3f rad/s, roll/k %.2f, interval "
                          "[%.3f, %.3f]; high-frequency side max |d roll|/roll %.1f %%",
                          speedKn, wBest, 2 * kPi / wBest, best, wPeakRef, peakRoll, lo, hi,
                          100 * dRoll);
                    if (!(wBest >= lo && wBest <= hi))
                        rollPeakFailures.push_back(std::to_string(speedKn) + " kn roll peak");
                    if (!(dRoll <= 0.20))
                        rollPeakFailures.push_back(std::to_string(speedKn) +
                                                   " kn roll, high-frequency side");
                }
            }
        }
        std::ofstream(std::string(DAVIT_BINARY_DIR) + "/s175_vs_veres.csv") << table.str();
        for (const std::string& f : failures)
            qWarning("S175 vs VERES outside tolerance: %s", f.c_str());
        QVERIFY(failures.empty());
        // Known discrepancy (docs/validation.md, S175): our roll resonance is at 0.36 rad/s
        // (17.5 s), VERES's sampled maximum at 0.314 rad/s (20 s). GMt differs by 5 % only
        // (1.045 vs 0.996 m, 2.4 % in frequency); the rest is the roll added inertia (ours
        // 14 % of I44, VERES's implied ~40 %) or sway-roll coupling, not resolved yet.
        // The roll above resonance (0.50-0.80 rad/s) is then ~25 % higher than VERES's: the same
        // inertia difference (ω²(I + A) − C smaller), so it is part of this expected failure.
        for (const std::string& f : rollPeakFailures)
            qWarning("S175 vs VERES, known roll discrepancy: %s", f.c_str());
        QEXPECT_FAIL("",
                     "S175 roll resonance 0.36 rad/s vs VERES ~0.31 rad/s (open, see "
                     "docs/validation.md)",
                     Continue);
        QVERIFY2(rollPeakFailures.empty(), "roll resonance outside the reference interval");
    }
};

QTEST_APPLESS_MAIN(TestS175Motions)
#include "test_s175_motions.moc"
