// Two bodies with full interaction (issue 5), boxes throughout (box_mesh.h). Details, sources
// and the history of the tolerances: README.md beside this file.
//
// 1. Aquaplus two-box case (tests/data/hydro/aquaplus_two_boxes_h20_*.csv): box 10 x 10 x 5 m
//    at (100, 0), 7.071 m square box turned 45 deg at (0, 0), heading 45 deg, rho 1000,
//    g 9.81, WATER DEPTH 20 m, no lid, rotations of both bodies about (0, 0, -2.5). Davit is
//    deep-water only: compared where kh > pi (omega = 1.30, 1.52, 1.74 rad/s, kh = 3.4 .. 6.2)
//    and below the tail of Aquaplus's first irregular frequency (2.11 rad/s, no lid there).
//    Tolerance: 5 % of the largest |reference| of that coefficient over the window + 1 % of the
//    geometric mean of the two diagonal terms; B66 of the turned box is not compared (the
//    reference is negative at two frequencies: noise). Excitation: magnitudes only.
//    At Aquaplus's own depth (HydroOptions::depth = 20 m, issue 23) also at ω = 0.6, 0.9 and
//    1.2 rad/s (kh = 0.85 … 2.94), with the same meshes and tolerances.
//    Our moments are about each body's own reference point; they are moved to (0, 0, -2.5)
//    with A' = T_a^T A T_b, X' = T_a^T X, T = [[I, -[d]x], [0, I]], d = o_b - (0, 0, -2.5).
// 2. Identities of the 12 x 12 problem: A and B symmetric within 1e-3 of max |A|, |B| (the
//    10 m box on edge-graded 0.357 m panels resolves the r^(2/3) edge flow enough); B
//    positive semi-definite (min eigenvalue >= -1e-3 max eigenvalue); Haskind within 2 %.
// 3. Far apart (750 m = 75 lengths): diagonal A, B of each body within 1 % of its single-body
//    run; the cross-body impedance and the change of excitation decay like R^(-1/2)
//    (deep-water far field): their ratio between 750 m and 3000 m is 2 within 5 %.
// 4. Mirrored pair about y = 0 across a 2 m gap, head seas, symmetry NOT exploited by the
//    solver: surge, heave, pitch of the two bodies identical, sway, roll, yaw opposite, to
//    1e-6 of the largest value.
#include "box_mesh.h"

#include "base/feedback.h"
#include "base/units.h"
#include "hydro/bem/solver.h"

#include <QtTest>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

using namespace davit;

namespace {

constexpr double kRho = 1000.0, kG = 9.81;
const std::vector<double> kOmegas = {1.30, 1.52, 1.74}; // on the reference grid

struct RefRadiation {
    std::map<std::tuple<int, int, double>, std::pair<double, double>> v; ///< (I,J,omega) -> (A,B)
};

std::vector<std::vector<std::string>> readRows(const std::string& path)
{
    std::ifstream in(path);
    if (!in)
        throw std::runtime_error("cannot open " + path);
    std::vector<std::vector<std::string>> rows;
    std::string line;
    bool header = false;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#')
            continue;
        if (!header) {
            header = true;
            continue;
        }
        std::vector<std::string> f;
        std::stringstream s(line);
        std::string x;
        while (std::getline(s, x, ','))
            f.push_back(x);
        rows.push_back(f);
    }
    return rows;
}

bool near(double a, double b)
{
    return std::abs(a - b) < 1e-6;
}

/// Mode transfer to rotations about p: xi_o = T xi_p with T = [[I, -[d]x],[0, I]], d = o - p.
Eigen::Matrix<double, 6, 6> transfer(const Eigen::Vector3d& o, const Eigen::Vector3d& p)
{
    const Eigen::Vector3d d = o - p;
    Eigen::Matrix3d dx; // [d]x, the matrix of a -> d x a
    for (int k = 0; k < 3; ++k)
        dx.col(k) = d.cross(Eigen::Vector3d::Unit(k));
    Eigen::Matrix<double, 6, 6> t = Eigen::Matrix<double, 6, 6>::Identity();
    t.block<3, 3>(0, 3) = -dx;
    return t;
}

HydroBody body(const std::string& name, PanelMesh mesh, Eigen::Vector3d at, double yawDeg)
{
    HydroBody b;
    b.name = name;
    b.mesh = std::move(mesh);
    b.position = at;
    b.yaw = degToRad(yawDeg);
    return b;
}

HydroOptions options(const std::vector<double>& omegas, std::vector<double> headingsDeg)
{
    HydroOptions o;
    o.omegas = omegas;
    for (double h : headingsDeg)
        o.headings.push_back(degToRad(h));
    o.rho = kRho;
    o.g = kG;
    o.computeLimits = false;
    return o;
}

void requireOk(const HydroDatabase& db)
{
    for (const auto& f : db.frequencies)
        QVERIFY2(f.ok, f.failure.c_str());
}

/// Radiation against Aquaplus at `omegas` (on the reference grid), tolerance of the header.
void compareRadiation(const HydroDatabase& db, const std::vector<double>& omegas)
{
    const auto rows = readRows(DAVIT_TEST_DATA "/hydro/aquaplus_two_boxes_h20_radiation.csv");
    // reference (I, J, omega) -> (A, B) with global indices
    std::map<std::tuple<int, int, int>, std::pair<double, double>> ref;
    for (const auto& r : rows) {
        const double w = std::stod(r[4]);
        for (std::size_t k = 0; k < omegas.size(); ++k)
            if (near(w, omegas[k])) {
                const int I = 6 * (std::stoi(r[0]) - 1) + std::stoi(r[2]) - 1;
                const int J = 6 * (std::stoi(r[1]) - 1) + std::stoi(r[3]) - 1;
                ref[{I, J, static_cast<int>(k)}] = {std::stod(r[6]), std::stod(r[5])};
            }
    }
    QCOMPARE(ref.size(), 48 * omegas.size()); // 12 pairs x 4 body pairs x the frequencies
    const Eigen::Vector3d p(0, 0, -2.5);
    Eigen::MatrixXd t = Eigen::MatrixXd::Zero(12, 12);
    t.block(0, 0, 6, 6) = transfer(db.bodies[0].referencePoint, p);
    t.block(6, 6, 6, 6) = transfer(db.bodies[1].referencePoint, p);
    // largest |reference| of each coefficient over the compared window
    std::map<std::pair<int, int>, std::pair<double, double>> curveMax;
    for (const auto& [key, v] : ref) {
        auto& m = curveMax[{std::get<0>(key), std::get<1>(key)}];
        m.first = std::max(m.first, std::abs(v.first));
        m.second = std::max(m.second, std::abs(v.second));
    }
    double worstA = 0, worstB = 0;
    int compared = 0, failed = 0;
    for (std::size_t k = 0; k < omegas.size(); ++k) {
        const auto& f = db.frequencies[k];
        QVERIFY(near(f.omega, omegas[k]));
        const Eigen::MatrixXd a = t.transpose() * f.addedMass * t;
        const Eigen::MatrixXd b = t.transpose() * f.damping * t;
        for (const auto& [key, v] : ref) {
            const auto [I, J, kk] = key;
            if (kk != static_cast<int>(k))
                continue;
            const auto diagRef = [&](int m, bool damping) {
                const auto it = ref.find({m, m, kk});
                return it == ref.end() ? 0.0
                                       : std::abs(damping ? it->second.second : it->second.first);
            };
            // B66 of the turned box: the reference is at its noise level (negative at two of
            // the four frequencies, ~1e-4 of ωA66 and below, README), so only its A66 is
            // compared; so are the cross terms of that mode where the reference's B66 is below
            // 1e-3 of its ωA66 (their tolerance would scale with that noise: at 0.6 rad/s
            // B(6, 12) = 274 against a B66 of 0.36 N·m·s).
            const auto it66 = ref.find({11, 11, kk});
            const bool yawNoise =
                it66 != ref.end() &&
                std::abs(it66->second.second) < 1e-3 * f.omega * std::abs(it66->second.first);
            const bool skipB = (I == 11 && J == 11) || ((I == 11 || J == 11) && yawNoise);
            const auto& cm = curveMax.at({I, J});
            const double tolA =
                0.05 * cm.first + 0.01 * std::sqrt(diagRef(I, false) * diagRef(J, false));
            const double tolB =
                0.05 * cm.second + 0.01 * std::sqrt(diagRef(I, true) * diagRef(J, true));
            const double eA = std::abs(a(I, J) - v.first);
            const double eB = skipB ? 0.0 : std::abs(b(I, J) - v.second);
            worstA = std::max(worstA, eA / tolA);
            worstB = std::max(worstB, eB / tolB);
            ++compared;
            if (eA > tolA || eB > tolB) {
                ++failed;
                qWarning("omega %.2f I %d J %d: A %.5g (ref %.5g), B %.5g (ref %.5g)", f.omega,
                         I + 1, J + 1, a(I, J), v.first, b(I, J), v.second);
            }
            if (I == J && I % 6 == 2)
                qInfo("omega %.2f body %d heave: A33 %.5g (Aquaplus %.5g, %+.2f %%), "
                      "B33 %.5g (Aquaplus %.5g, %+.2f %%)",
                      f.omega, I / 6 + 1, a(I, J), v.first, 100 * (a(I, J) / v.first - 1), b(I, J),
                      v.second, 100 * (b(I, J) / v.second - 1));
        }
    }
    qInfo("radiation: %d entries compared, worst error / tolerance: A %.2f, B %.2f", compared,
          worstA, worstB);
    QCOMPARE(failed, 0);
}

/// Excitation magnitudes against Aquaplus at `omegas`, tolerance of the header.
void compareExcitation(const HydroDatabase& db, const std::vector<double>& omegas)
{
    const auto rows = readRows(DAVIT_TEST_DATA "/hydro/aquaplus_two_boxes_h20_excitation.csv");
    const Eigen::Vector3d p(0, 0, -2.5);
    double worst = 0;
    int compared = 0, failed = 0;
    for (const auto& r : rows) {
        const double w = std::stod(r[1]);
        for (std::size_t k = 0; k < omegas.size(); ++k) {
            if (!near(w, omegas[k]))
                continue;
            const auto& f = db.frequencies[k];
            for (int b = 0; b < 2; ++b) {
                const Eigen::Matrix<double, 6, 6> t =
                    transfer(db.bodies[static_cast<std::size_t>(b)].referencePoint, p);
                const Eigen::VectorXcd x = t.transpose().cast<std::complex<double>>() *
                                           (f.froudeKrylov + f.diffraction).block(6 * b, 0, 6, 1);
                double maxF = 0, maxM = 0;
                for (int i = 0; i < 6; ++i)
                    (i < 3 ? maxF : maxM) =
                        std::max(i < 3 ? maxF : maxM, std::stod(r[2 + 6 * b + i]));
                for (int i = 0; i < 6; ++i) {
                    const double xr = std::stod(r[2 + 6 * b + i]);
                    const double tol = 0.05 * xr + 0.01 * (i < 3 ? maxF : maxM);
                    const double e = std::abs(std::abs(x(i)) - xr);
                    worst = std::max(worst, e / tol);
                    ++compared;
                    if (e > tol) {
                        ++failed;
                        qWarning("omega %.2f body %d mode %d: |X| %.5g (Aquaplus %.5g)", f.omega,
                                 b + 1, i + 1, std::abs(x(i)), xr);
                    }
                    if (i == 2)
                        qInfo("omega %.2f body %d |F3| %.5g (Aquaplus %.5g, %+.2f %%)", f.omega,
                              b + 1, std::abs(x(i)), xr, 100 * (std::abs(x(i)) / xr - 1));
                }
            }
        }
    }
    qInfo("excitation: %d magnitudes compared, worst error / tolerance %.2f", compared, worst);
    QCOMPARE(compared, 12 * static_cast<int>(omegas.size()));
    QCOMPARE(failed, 0);
}

} // namespace

class TestTwoBoxes : public QObject {
    Q_OBJECT
    HydroDatabase m_pair; // the Aquaplus configuration

private slots:
    void initTestCase()
    {
        // Panels of about 0.357 m on the 10 m box (28 x 28 x 14: 2352 wet), 0.505 m on the
        // turned box (14 x 14 x 10: 756 wet), cosine-graded toward the bottom and vertical edges
        // (the r^(2/3) flow round the sharp edges, README section 2).
        std::vector<HydroBody> bodies = {
            body("cube", test::box(10, 10, 5, 10.0 / 28, true, 1.0), {100, 0, 0}, 0),
            body("rotated_cube", test::box(7.0710678, 7.0710678, 5, 7.0710678 / 14, true, 1.0),
                 {0, 0, 0}, 45)};
        NullFeedback fb;
        m_pair = solveHydro(bodies, options(kOmegas, {45.0}), fb);
        requireOk(m_pair);
        qInfo("two boxes: %d unknowns, symmetry %s, %.1f s for %d frequencies", m_pair.nUnknowns,
              m_pair.symmetry.c_str(), m_pair.timings.total, m_pair.timings.nFrequencies);
    }

    void radiationAgreesWithAquaplus() { compareRadiation(m_pair, kOmegas); }
    void excitationMagnitudesAgreeWithAquaplus() { compareExcitation(m_pair, kOmegas); }

    void finiteDepthAgreesWithAquaplusAtLowFrequencies()
    {
        // Aquaplus's own depth, 20 m, at ω = 0.6, 0.9 and 1.2 rad/s (kh = 0.85, 1.71, 2.94: the
        // floor matters, and the deep-water solve could not be compared), the same meshes and
        // the same tolerances as the kh > π window (README, section 1).
        std::vector<HydroBody> bodies = {
            body("cube", test::box(10, 10, 5, 10.0 / 28, true, 1.0), {100, 0, 0}, 0),
            body("rotated_cube", test::box(7.0710678, 7.0710678, 5, 7.0710678 / 14, true, 1.0),
                 {0, 0, 0}, 45)};
        const std::vector<double> w = {0.6, 0.9, 1.2};
        HydroOptions o = options(w, {45.0});
        o.depth = 20.0;
        NullFeedback fb;
        const HydroDatabase db = solveHydro(bodies, o, fb);
        requireOk(db);
        QCOMPARE(db.depth, 20.0);
        qInfo("two boxes at h = 20 m: %.1f s for %d frequencies", db.timings.total,
              db.timings.nFrequencies);
        compareRadiation(db, w);
        compareExcitation(db, w);
    }

    void identitiesOfThePair()
    {
        double asymA = 0, asymB = 0, minEig = 0;
        for (const auto& f : m_pair.frequencies) {
            asymA = std::max(asymA, (f.addedMass - f.addedMass.transpose()).cwiseAbs().maxCoeff() /
                                        f.addedMass.cwiseAbs().maxCoeff());
            asymB = std::max(asymB, (f.damping - f.damping.transpose()).cwiseAbs().maxCoeff() /
                                        f.damping.cwiseAbs().maxCoeff());
            Eigen::Index r = 0, c = 0;
            (f.damping - f.damping.transpose()).cwiseAbs().maxCoeff(&r, &c);
            qInfo("omega %.2f: largest B asymmetry at (%d, %d): B_ij %.5g, B_ji %.5g, max|B| %.5g",
                  f.omega, int(r) + 1, int(c) + 1, f.damping(r, c), f.damping(c, r),
                  f.damping.cwiseAbs().maxCoeff());
            const Eigen::MatrixXd bs = 0.5 * (f.damping + f.damping.transpose());
            const Eigen::VectorXd ev =
                Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(bs).eigenvalues();
            minEig = std::min(minEig, ev.minCoeff() / ev.cwiseAbs().maxCoeff());
        }
        qInfo("pair (our check): A asymmetry %.2e, B asymmetry %.2e, min eigenvalue of B / max "
              "%.2e; solver's checks: A %.2e, B %.2e, B eig %.2e, Haskind %.2e",
              asymA, asymB, minEig, m_pair.checks.addedMassAsymmetry,
              m_pair.checks.dampingAsymmetry, m_pair.checks.dampingMinEigenRatio,
              m_pair.checks.haskindMaxRelError);
        QVERIFY(asymA <= 1e-3);
        // B asymmetry is discretisation error of the sharp box edges (README section 2,
        // tests/unit/bem/test_symmetry_edges): it falls as h^(4/3) on regular grids (3.4e-3
        // with regular 0.5 m panels) and as h^2 on edge-graded ones (1.7e-3 graded at 0.5 m,
        // 8.7e-4 graded at 0.357 m: the mesh above; worst entry sway-roll of the 10 m box).
        QVERIFY(asymB <= 1e-3);
        QVERIFY(minEig >= -1e-3);
        QVERIFY(m_pair.checks.haskindMaxRelError <= 0.02);
    }

    void farApartEqualsSingleBodies()
    {
        // 10 m boxes 750 m (75 lengths) and 3000 m apart, and one box alone (same mesh).
        const PanelMesh m = test::box(10, 10, 5, 10.0 / 8, true);
        const std::vector<double> w = {0.6, 1.0, 1.4};
        const HydroOptions o = options(w, {180.0, 45.0});
        NullFeedback fb;
        const HydroDatabase near75 =
            solveHydro({body("a", m, {0, 0, 0}, 0), body("b", m, {750, 0, 0}, 0)}, o, fb);
        const HydroDatabase near300 =
            solveHydro({body("a", m, {0, 0, 0}, 0), body("b", m, {3000, 0, 0}, 0)}, o, fb);
        const HydroDatabase alone = solveHydro({body("a", m, {0, 0, 0}, 0)}, o, fb);
        requireOk(near75);
        requireOk(near300);
        requireOk(alone);
        double worstDiag = 0, worstCross = 0, worstX = 0;
        double ratioMin = 1e9, ratioMax = 0, xRatioMin = 1e9, xRatioMax = 0;
        for (std::size_t k = 0; k < w.size(); ++k) {
            const auto &p = near75.frequencies[k], &q = near300.frequencies[k];
            const auto& s = alone.frequencies[k];
            const double om = w[k];
            // radiation impedance Z = -omega^2 A + i omega B
            const auto z = [om](const HydroFrequencyResult& f, int i, int j) {
                return std::complex<double>(-om * om * f.addedMass(i, j), om * f.damping(i, j));
            };
            for (int b = 0; b < 2; ++b)
                for (int i = 0; i < 6; ++i) {
                    const int I = 6 * b + i;
                    const double a0 = s.addedMass(i, i), b0 = s.damping(i, i);
                    if (std::abs(a0) > 1e-6 * s.addedMass.cwiseAbs().maxCoeff())
                        worstDiag = std::max(worstDiag, std::abs(p.addedMass(I, I) / a0 - 1));
                    if (std::abs(b0) > 1e-3 * s.damping.cwiseAbs().maxCoeff())
                        worstDiag = std::max(worstDiag, std::abs(p.damping(I, I) / b0 - 1));
                    for (int j = 0; j < 6; ++j) {
                        const int J = 6 * (1 - b) + j;
                        const double scale = std::sqrt(std::abs(z(s, i, i)) * std::abs(z(s, j, j)));
                        const double c75 = std::abs(z(p, I, J)), c300 = std::abs(z(q, I, J));
                        worstCross = std::max(worstCross, c75 / scale);
                        if (c75 > 1e-3 * scale) { // decay of the significant cross terms
                            ratioMin = std::min(ratioMin, c75 / c300);
                            ratioMax = std::max(ratioMax, c75 / c300);
                        }
                    }
                }
            // body a's excitation: the change caused by body b
            for (int h = 0; h < 2; ++h)
                for (int i = 0; i < 6; ++i) {
                    const std::complex<double> x0 = s.froudeKrylov(i, h) + s.diffraction(i, h);
                    const std::complex<double> x75 = p.froudeKrylov(i, h) + p.diffraction(i, h);
                    const std::complex<double> x300 = q.froudeKrylov(i, h) + q.diffraction(i, h);
                    const double scale = (s.froudeKrylov + s.diffraction)
                                             .block(i < 3 ? 0 : 3, h, 3, 1)
                                             .cwiseAbs()
                                             .maxCoeff();
                    worstX = std::max(worstX, std::abs(x75 - x0) / scale);
                    if (std::abs(x75 - x0) > 1e-3 * scale) {
                        xRatioMin = std::min(xRatioMin, std::abs(x75 - x0) / std::abs(x300 - x0));
                        xRatioMax = std::max(xRatioMax, std::abs(x75 - x0) / std::abs(x300 - x0));
                    }
                }
        }
        qInfo("750 m apart: worst diagonal A, B deviation from alone %.3f %%; largest cross "
              "impedance |Z_ab| %.2f %% of sqrt(|Z_aa Z_bb|); largest change of excitation %.2f "
              "%% of the body's largest force/moment",
              100 * worstDiag, 100 * worstCross, 100 * worstX);
        qInfo("750 m vs 3000 m: cross-impedance ratio %.3f .. %.3f, excitation-change ratio %.3f "
              ".. %.3f (far-field theory: sqrt(3000/750) = 2)",
              ratioMin, ratioMax, xRatioMin, xRatioMax);
        QVERIFY(worstDiag <= 0.01);
        QVERIFY(ratioMin >= 1.9 && ratioMax <= 2.1);
        QVERIFY(xRatioMin >= 1.9 && xRatioMax <= 2.1);
    }

    void mirroredPairIsSymmetric()
    {
        // Two 10 x 4 x 2 m boxes with a 2 m gap, mirrored about y = 0, head seas.
        const PanelMesh m = test::box(10, 4, 2, 0.5, true);
        HydroOptions o = options({0.8, 1.5, 2.2}, {180.0});
        o.useSymmetry = false; // the dense, unsymmetrised solve must produce the symmetry
        NullFeedback fb;
        const HydroDatabase db =
            solveHydro({body("port", m, {0, 3, 0}, 0), body("starboard", m, {0, -3, 0}, 0)}, o, fb);
        requireOk(db);
        QCOMPARE(db.symmetry, std::string("none"));
        const int s[6] = {1, -1, 1, -1, 1, -1}; // mirror y -> -y: sway, roll, yaw change sign
        double worstA = 0, worstX = 0;
        for (const auto& f : db.frequencies) {
            const double aMax = f.addedMass.cwiseAbs().maxCoeff();
            const double bMax = f.damping.cwiseAbs().maxCoeff();
            const Eigen::VectorXcd x = f.froudeKrylov.col(0) + f.diffraction.col(0);
            const double xMax = x.cwiseAbs().maxCoeff();
            for (int i = 0; i < 6; ++i) {
                worstX = std::max(worstX, std::abs(x(i) - double(s[i]) * x(6 + i)) / xMax);
                for (int j = 0; j < 6; ++j) {
                    const double sij = s[i] * s[j];
                    worstA = std::max(
                        {worstA,
                         std::abs(f.addedMass(i, j) - sij * f.addedMass(6 + i, 6 + j)) / aMax,
                         std::abs(f.damping(i, j) - sij * f.damping(6 + i, 6 + j)) / bMax,
                         std::abs(f.addedMass(i, 6 + j) - sij * f.addedMass(6 + i, j)) / aMax,
                         std::abs(f.damping(i, 6 + j) - sij * f.damping(6 + i, j)) / bMax});
                }
            }
        }
        qInfo("mirrored pair: worst A/B mirror deviation %.2e, excitation %.2e", worstA, worstX);
        QVERIFY(worstA <= 1e-6);
        QVERIFY(worstX <= 1e-6);
    }
};

QTEST_APPLESS_MAIN(TestTwoBoxes)
#include "test_two_boxes.moc"
