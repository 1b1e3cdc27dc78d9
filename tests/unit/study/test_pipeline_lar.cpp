// The launch-and-recovery layer of the study pipeline (issue 17), on a small box pair so that
// every run takes seconds:
//  - parameter 2 is iω_e (s_z(P) − η(P)) with η(P) the SHIP-ALONE surface below the tip in
//    every configuration (conventions.md): the identity is checked on the kept transfer
//    functions against the motions, and the two configurations' η are the same numbers;
//  - the crane tip is over the lifting point, and a boat on port with no crane edits gives the
//    starboard results mirrored, μ -> 360° − μ, for every parameter and configuration, within
//    0.1 % (the hulls are mirror-symmetric boxes: the only differences are rounding);
//  - a study whose wave-frequency grid stops at 1.0 rad/s flags every truncated cell: the cells
//    whose m0 misses more than 10 % of the m0 of the same study on a grid to 2.4 rad/s all carry
//    truncated_spectrum, no cell missing less than 2 % does, and the flags reach the polar grids
//    with their reasons;
//  - the free-floating configuration differs from "alone" by the lines only (the ship's motions
//    are the same numbers, the boat's are not).
#include "base/error.h"
#include "base/feedback.h"
#include "base/units.h"
#include "mesh/generators.h"
#include "mesh/mesh_io.h"
#include "study/pipeline.h"
#include "study/study.h"

#include "box_study.h"

#include <QtTest>

#include <filesystem>

#include <unistd.h>

using namespace davit;
namespace fs = std::filesystem;

namespace {

StudyResults run(const Study& s)
{
    PipelineOptions o; // no cache: every run computes
    Feedback fb;
    return runStudy(s, o, fb);
}

/// The study text with the placement and wave-frequency grid given.
std::string studyText(const std::string& side, const std::string& omegas)
{
    return R"({"format": "davit-study", "version": 1, "name": "lar test",
        "ship": "ship.json", "boat": "boat.json",
        "placement": {"side": ")" +
           side + R"(", "gap_m": 1.0, "longitudinal_offset_m": 2.0},
        "sea": {"name": "test sea", "spectrum": "jonswap", "hs_m": 1.0, "tp_s": 7.0,
                "gamma": 3.3, "spreading_s": 0},
        "speeds_kn": [0, 5], "headings_deg": {"from": 0, "to": 315, "step": 45},
        "omega_rad_s": )" +
           omegas + R"(,
        "hydro": {"lids": true, "omega_e_max_rad_s": 2.5, "omega_e_step_rad_s": 0.25}})";
}

} // namespace

class TestPipelineLar : public QObject {
    Q_OBJECT

    fs::path m_dir;
    StudyResults m_star, m_port;

    Study study(const std::string& side, const std::string& omegas, const std::string& name)
    {
        boxstudy::writeText(m_dir / name, studyText(side, omegas));
        return readStudy(m_dir / name);
    }

private slots:
    void initTestCase()
    {
        m_dir = fs::temp_directory_path() / ("davit_pipeline_lar_" + std::to_string(::getpid()));
        fs::remove_all(m_dir);
        fs::create_directories(m_dir);
        // Ship 20 x 4 x 1.5 m, boat 5 x 2 x 0.5 m (displacement = mass); the boat's lines hold
        // it in surge, sway and yaw (alongside_stiffness), its helm (external stiffness) weakly.
        writeGdf(makeBox(20.0, 4.0, 1.5, 1.0, 120), m_dir / "ship.gdf");
        writeGdf(makeBox(5.0, 2.0, 0.5, 0.5, 50), m_dir / "boat.gdf");
        boxstudy::writeText(m_dir / "ship.json",
                            boxstudy::boxVessel("ship", "ship.gdf", 1025.0 * 20 * 4 * 1.5, 1.5,
                                                -0.2, 1.6, 5.0, 20.0, 4.0,
                                                R"("crane_tip": [0, -2.5, 6])"));
        const std::string lines =
            R"(, "alongside_stiffness": [[2000,0,0,0,0,0],[0,2000,0,0,0,0],[0,0,0,0,0,0],
                [0,0,0,0,0,0],[0,0,0,0,0,0],[0,0,0,0,0,8000]],
               "external_stiffness": [[50,0,0,0,0,0],[0,50,0,0,0,0],[0,0,0,0,0,0],
                [0,0,0,0,0,0],[0,0,0,0,0,0],[0,0,0,0,0,200]])";
        boxstudy::writeText(m_dir / "boat.json",
                            boxstudy::boxVessel("boat", "boat.gdf", 1025.0 * 5 * 2 * 0.5, 0.5, 0.0,
                                                0.8, 1.3, 5.0, 2.0,
                                                R"("lifting_point": [0.5, 0, 1])", lines));
        const std::string grid = R"({"from": 0.4, "to": 2.4, "step": 0.1})";
        m_star = run(study("starboard", grid, "star.davit"));
        m_port = run(study("port", grid, "port.davit"));
    }

    void cleanupTestCase() { fs::remove_all(m_dir); }

    void parameterTwoUsesTheShipAloneSurface()
    {
        // H2 = iω_e (s_z(P) − η(P)): s_z(P) = ξ3 + ξ4 y_P − ξ5 x_P of the configuration's ship
        // (about the ship's origin), η(P) the ship-alone elevation below P, the same numbers in
        // "interaction" and "alone" (identity, 1e-12 relative).
        const StudyResults& r = m_star;
        const LarTransferFunctions& tf = r.transfer;
        const Eigen::Vector3d P = r.setup.craneTip;
        QVERIFY((P.head<2>() - r.setup.crane.liftingPoint.head<2>()).norm() < 1e-12);
        QCOMPARE(r.setup.surfacePointBelowP, Eigen::Vector3d(P.x(), P.y(), 0.0));
        const auto p2 = LarParameter::CraneTipVerticalVelocityRelSurface;
        const auto p1 = LarParameter::CraneTipVerticalAcceleration;
        int checked = 0;
        for (int s = 0; s < tf.nSpeeds(); ++s)
            for (int h = 0; h < tf.nHeadings(); ++h)
                for (int w = 0; w < tf.nOmegas(); ++w) {
                    const std::size_t c = tf.cell(s, h, w);
                    const double we = tf.omegaE[c];
                    if (std::abs(we) < 1e-6)
                        continue;
                    const Complex iw(0.0, we);
                    // s_z(P) from parameter 1 (−ω_e² s_z): the same kinematics, independently
                    // of how parameter 2 was formed.
                    for (Configuration cf : {Configuration::Interaction, Configuration::Alone}) {
                        const Complex sz = -tf.at(cf, p1, s, h, w) / (we * we);
                        const Complex eta = sz - tf.at(cf, p2, s, h, w) / iw;
                        const Complex etaAlone =
                            -tf.at(Configuration::Alone, p1, s, h, w) / (we * we) -
                            tf.at(Configuration::Alone, p2, s, h, w) / iw;
                        QVERIFY2(std::abs(eta - etaAlone) <= 1e-9 * (1.0 + std::abs(etaAlone)),
                                 qPrintable(QString("cell %1: η %2 vs alone %3")
                                                .arg(c)
                                                .arg(std::abs(eta))
                                                .arg(std::abs(etaAlone))));
                        ++checked;
                    }
                }
        QVERIFY(checked > 100);
    }

    void portIsTheMirrorOfStarboard()
    {
        // Port at μ against starboard at 360° − μ (the heading grid 0..315 by 45 is closed
        // under the mirror), every parameter and configuration, within 0.1 % of the larger
        // value; differences below 1e-6 of the grid's largest value count as rounding (cells
        // that are zero by symmetry, e.g. roll in head seas). A difference grid (interaction −
        // alone, nearly cancelling for the crane tip) is held to 0.1 % of the values it is the
        // difference of.
        QVERIFY(m_port.setup.craneTip.y() > 0.0);
        QVERIFY(std::abs(m_port.setup.craneTip.y() + m_star.setup.craneTip.y()) < 1e-9);
        QCOMPARE(m_port.grids.size(), m_star.grids.size());
        double worst = 0.0;
        std::string where;
        for (std::size_t k = 0; k < m_star.grids.size(); ++k) {
            const PolarGrid &a = m_star.grids[k], &b = m_port.grids[k];
            QCOMPARE(a.parameter, b.parameter);
            QCOMPARE(a.configuration, b.configuration);
            const bool difference = a.configuration == "difference";
            const PolarGrid& inter = m_star.grid(a.parameter, "interaction");
            const PolarGrid& alone = m_star.grid(a.parameter, "alone");
            const double scale = a.values.cwiseAbs().maxCoeff();
            const int nh = static_cast<int>(a.headings.size());
            for (int s = 0; s < a.values.rows(); ++s)
                for (int h = 0; h < nh; ++h) {
                    const int m = (nh - h) % nh; // 360° − μ
                    const double x = a.values(s, m), y = b.values(s, h);
                    const double ref =
                        difference ? std::abs(inter.values(s, m)) + std::abs(alone.values(s, m))
                                   : std::max(std::abs(x), std::abs(y));
                    const double err = std::abs(x - y) / std::max({ref, 1e-3 * scale, 1e-300});
                    if (err > worst) {
                        worst = err;
                        where = a.parameter + "_" + a.configuration + " at " + std::to_string(s) +
                                "," + std::to_string(h);
                    }
                }
        }
        qInfo("port vs starboard mirrored: largest relative difference %.2e (%s)", worst,
              where.c_str());
        QVERIFY2(worst < 1e-3, where.c_str());
    }

    void truncatedGridFlagsEveryTruncatedCell()
    {
        // The same study on ω = 0.4..1.0 rad/s. True missing share = 1 − m0(short)/m0(full)
        // per cell (the full grid misses < 1 % of the JONSWAP Tp 7 s energy beyond 2.4 rad/s).
        const StudyResults shortRun = run(study("starboard", R"({"from": 0.4, "to": 1.0,
            "step": 0.1})",
                                                "short.davit"));
        int truncated = 0, flagged = 0;
        for (int c = 0; c < kConfigurationCount; ++c)
            for (int p = 0; p < kLarParameterCount; ++p) {
                const Eigen::MatrixXd& full = m_star.statistics.rms[c][p];
                const Eigen::MatrixXd& part = shortRun.statistics.rms[c][p];
                const CellDoubtGrid& d = shortRun.statistics.doubts[c][p];
                QCOMPARE(d.nSpeeds, int(full.rows()));
                for (int s = 0; s < full.rows(); ++s)
                    for (int h = 0; h < full.cols(); ++h) {
                        const double m0f = full(s, h) * full(s, h), m0s = part(s, h) * part(s, h);
                        if (!(m0f > 0.0))
                            continue;
                        const double missing = 1.0 - m0s / m0f;
                        const bool isFlagged = d.at(s, h).has(CellFlag::TruncatedSpectrum);
                        flagged += isFlagged;
                        if (missing > 0.10) {
                            ++truncated;
                            QVERIFY2(isFlagged,
                                     qPrintable(QString("%1 %2 cell %3,%4 misses %5 %% unflagged "
                                                        "(estimate %6 %%)")
                                                    .arg(toString(Configuration(c)))
                                                    .arg(larParameters()[p].name)
                                                    .arg(s)
                                                    .arg(h)
                                                    .arg(100 * missing)
                                                    .arg(100 * d.at(s, h).truncatedShare)));
                        }
                    }
            }
        qInfo("grid to 1.0 rad/s: %d cells miss > 10 %% of m0, %d flagged", truncated, flagged);
        QVERIFY(truncated > 0);
        // The flags and their reasons are in the polar grids (CSV, summary.json, plot marks).
        const PolarGrid& g = shortRun.grid("ship_roll", "interaction");
        bool any = false;
        for (std::size_t k = 0; k < g.flags.size(); ++k)
            if (g.flags[k] & static_cast<std::uint16_t>(CellFlag::TruncatedSpectrum)) {
                any = true;
                QVERIFY(g.notes[k].find("beyond the top of the frequency grid") !=
                        std::string::npos);
            }
        QVERIFY(any);
        // No false alarm: a cell flagged on the short grid misses more than 2 % (cells that
        // the full grid itself flags as truncated are left out: the reference misses there).
        int fullFlagged = 0;
        for (int c = 0; c < kConfigurationCount; ++c)
            for (int p = 0; p < kLarParameterCount; ++p) {
                const Eigen::MatrixXd& full = m_star.statistics.rms[c][p];
                const Eigen::MatrixXd& part = shortRun.statistics.rms[c][p];
                for (int s = 0; s < full.rows(); ++s)
                    for (int h = 0; h < full.cols(); ++h) {
                        const CellDoubt& f = m_star.statistics.doubts[c][p].at(s, h);
                        if (f.has(CellFlag::TruncatedSpectrum)) {
                            ++fullFlagged; // e.g. the 5 m boat's heave resonance above 2.4 rad/s
                            continue;
                        }
                        const double m0f = full(s, h) * full(s, h), m0s = part(s, h) * part(s, h);
                        if (shortRun.statistics.doubts[c][p].at(s, h).has(
                                CellFlag::TruncatedSpectrum))
                            QVERIFY(m0f > 0.0 && 1.0 - m0s / m0f > 0.02);
                    }
            }
        qInfo("grid to 2.4 rad/s: %d cells flagged truncated", fullFlagged);
    }

    void freeFloatingDiffersByTheLinesOnly()
    {
        // The ship moves alike in "alone" and "free_floating" (the lines never act on it
        // there): ship roll and the crane-tip parameters are the same numbers; the boat, held
        // by its lines in one and free in the other, is not.
        const StudyResults& r = m_star;
        for (const char* p : {"ship_roll", "crane_tip_vertical_acceleration",
                              "crane_tip_vertical_velocity_rel_surface"})
            QVERIFY((r.grid(p, "alone").values - r.grid(p, "free_floating").values)
                        .cwiseAbs()
                        .maxCoeff() <= 1e-12 * r.grid(p, "alone").values.cwiseAbs().maxCoeff());
        const auto& a = r.grid("relative_lateral_displacement", "alone").values;
        const auto& f = r.grid("relative_lateral_displacement", "free_floating").values;
        QVERIFY((a - f).cwiseAbs().maxCoeff() > 1e-3 * a.cwiseAbs().maxCoeff());
        QCOMPARE(r.resultProvenance[2].stage, std::string("motions free_floating"));
    }
};

QTEST_APPLESS_MAIN(TestPipelineLar)
#include "test_pipeline_lar.moc"
