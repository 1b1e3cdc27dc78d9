// The demo study end to end (issue 8: polar CSVs with every speed x heading cell, finite, in the
// stated units; issue 9: a second run with the same cache solves no panel problem and gives
// identical results; changing only the sea state solves no panel problem either; issue 16:
// the interaction results at speed are physically plausible; issue 17: parameter 2 takes the
// ship's surface below the tip in both configurations, flags, crane and operability reach
// summary.json and the files).
#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include "base/feedback.h"
#include "ops/cell_flags.h"
#include "ops/lar_statistics.h"
#include "study/pipeline.h"
#include "study/study.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <vector>

namespace {

const QString kDemo = QStringLiteral(DAVIT_RESOURCES "/demo/demo.davit");

struct Run {
    int code = -1;
    QString err;
    QJsonObject summary;
};

Run runCli(const QStringList& args, const QString& outDir)
{
    QProcess p;
    p.setProcessChannelMode(QProcess::SeparateChannels);
    p.start(QStringLiteral(DAVIT_CLI), args);
    p.waitForFinished(2600 * 1000);
    Run r;
    r.code = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
    r.err = QString::fromUtf8(p.readAllStandardError());
    QFile f(outDir + QStringLiteral("/summary.json"));
    if (f.open(QIODevice::ReadOnly))
        r.summary = QJsonDocument::fromJson(f.readAll()).object();
    return r;
}

/// speed_kn,heading_deg,value rows of a polar CSV: (speed, heading) -> value.
QMap<QPair<double, double>, double> readCsv(const QString& path, QString* unit = nullptr)
{
    QMap<QPair<double, double>, double> cells;
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly | QIODevice::Text))
        return cells;
    bool header = false;
    while (!f.atEnd()) {
        const QString line = QString::fromUtf8(f.readLine()).trimmed();
        if (line.startsWith(QStringLiteral("# unit: ")) && unit)
            *unit = line.mid(8);
        if (line.isEmpty() || line.startsWith(QLatin1Char('#')))
            continue;
        if (!header) {
            header = true;
            continue;
        }
        const QStringList parts = line.split(QLatin1Char(',')); // speed, heading, value, flags
        if (parts.size() == 4)
            cells.insert({parts[0].toDouble(), parts[1].toDouble()}, parts[2].toDouble());
    }
    return cells;
}

const QStringList kParameters = {QStringLiteral("crane_tip_vertical_acceleration"),
                                 QStringLiteral("crane_tip_vertical_velocity_rel_surface"),
                                 QStringLiteral("boat_vertical_acceleration"),
                                 QStringLiteral("relative_vertical_velocity"),
                                 QStringLiteral("relative_lateral_velocity"),
                                 QStringLiteral("relative_vertical_displacement"),
                                 QStringLiteral("relative_lateral_displacement"),
                                 QStringLiteral("boat_roll"),
                                 QStringLiteral("ship_roll")};

} // namespace

class TestDemoStudy : public QObject {
    Q_OBJECT
    QTemporaryDir m_dir;
    QString cache() const { return m_dir.filePath(QStringLiteral("cache.sqlite")); }

private slots:
    void firstRunWritesEveryCell()
    {
        QVERIFY(m_dir.isValid());
        const QString out = m_dir.filePath(QStringLiteral("run1"));
        const Run r = runCli({QStringLiteral("run"), kDemo, QStringLiteral("--out"), out,
                              QStringLiteral("--cache"), cache(), QStringLiteral("--quiet")},
                             out);
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QVERIFY(r.summary.value(QStringLiteral("solver_calls")).toInt() > 0);
        // Issue 5: the pair (and each vessel alone) solves at every frequency of the demo
        // study: a failed frequency is NaN and reported as a warning ("... failed ...").
        const QJsonArray hydro = r.summary.value(QStringLiteral("hydrodynamics")).toArray();
        QCOMPARE(hydro.size(), 3);
        for (const auto& h : hydro)
            QVERIFY(h.toObject().value(QStringLiteral("frequencies_computed")).toInt() > 0);
        for (const auto& w : r.summary.value(QStringLiteral("warnings")).toArray())
            QVERIFY2(!w.toString().contains(QStringLiteral("failed")), qPrintable(w.toString()));
        // The demo grid: 0..12 kn by 1 (13 speeds) x 0..345° by 15 (24 headings).
        for (const QString& p : kParameters)
            for (const QString& config : {QStringLiteral("alone"), QStringLiteral("interaction")}) {
                const QString base =
                    out + QStringLiteral("/polar/") + p + QLatin1Char('_') + config;
                QString unit;
                const auto cells = readCsv(base + QStringLiteral(".csv"), &unit);
                QCOMPARE(cells.size(), 13 * 24);
                for (int kn = 0; kn <= 12; ++kn)
                    for (int h = 0; h < 24; ++h) {
                        const auto it = cells.find({double(kn), 15.0 * h});
                        QVERIFY2(it != cells.end(), qPrintable(base));
                        QVERIFY2(std::isfinite(*it) && *it >= 0, qPrintable(base));
                    }
                QVERIFY2(!unit.isEmpty(), qPrintable(base));
                QVERIFY(QFile::exists(base + QStringLiteral(".png")));
                QVERIFY(QFile::exists(base + QStringLiteral(".svg")));
            }
        // Issue 17: the free-floating configuration, the operability maps of every
        // configuration, and what summary.json says about them.
        for (const QString& p : kParameters)
            QVERIFY(QFile::exists(out + QStringLiteral("/polar/") + p +
                                  QStringLiteral("_free_floating.csv")));
        const QJsonArray operability = r.summary.value(QStringLiteral("operability")).toArray();
        QCOMPARE(operability.size(), 3);
        for (const auto& o : operability) {
            const QJsonObject m = o.toObject();
            QCOMPARE(m.value(QStringLiteral("statistic")).toString(),
                     QStringLiteral("significant"));
            const QString stem = QStringLiteral("/polar/operability_") +
                                 m.value(QStringLiteral("configuration")).toString();
            for (const char* ext : {".csv", ".png", ".svg"})
                QVERIFY2(QFile::exists(out + stem + QLatin1String(ext)), qPrintable(stem));
            const double f = m.value(QStringLiteral("operable_fraction")).toDouble(-1);
            QVERIFY(f >= 0.0 && f <= 1.0);
            QVERIFY(!m.value(QStringLiteral("governing_cells")).toObject().isEmpty());
        }
        const QJsonObject crane = r.summary.value(QStringLiteral("crane")).toObject();
        QVERIFY(crane.value(QStringLiteral("over_the_lifting_point")).toBool());
        QVERIFY(crane.value(QStringLiteral("warnings")).toArray().isEmpty());
        // summary.json defines every cell flag of core/ops/cell_flags.h, in bit order, by name
        // (the reader of a flags column needs all of them; issue 16 added statically_unstable).
        const QJsonArray flagDefs = r.summary.value(QStringLiteral("definitions"))
                                        .toObject()
                                        .value(QStringLiteral("cell_flags"))
                                        .toArray();
        QCOMPARE(flagDefs.size(), davit::kCellFlagCount);
        for (int i = 0; i < davit::kCellFlagCount; ++i)
            QCOMPARE(flagDefs[i].toObject().value(QStringLiteral("name")).toString(),
                     QString::fromLatin1(davit::cellFlagInfos()[i].name));
        // The RHIB at 12 kn runs at Fn 0.65: its cells are flagged with the reason.
        bool froude = false;
        for (const auto& p : r.summary.value(QStringLiteral("parameters")).toArray()) {
            const QJsonObject g = p.toObject();
            if (g.value(QStringLiteral("parameter")).toString() != QStringLiteral("boat_roll") ||
                g.value(QStringLiteral("configuration")).toString() !=
                    QStringLiteral("interaction"))
                continue;
            for (const auto& c : g.value(QStringLiteral("flags"))
                                     .toObject()
                                     .value(QStringLiteral("cells"))
                                     .toArray())
                if (c.toObject().value(QStringLiteral("speed_kn")).toDouble() == 12.0 &&
                    c.toObject()
                        .value(QStringLiteral("reasons"))
                        .toString()
                        .contains(QStringLiteral("Froude number 0.6")))
                    froude = true;
        }
        QVERIFY(froude);
        // Roll of a port-starboard symmetric ship alone in exact head seas is zero by symmetry.
        const auto roll = readCsv(out + QStringLiteral("/polar/ship_roll_alone.csv"));
        const auto rollBeam = roll.value({0.0, 90.0});
        QVERIFY(rollBeam > 0);
        QVERIFY(roll.value({0.0, 180.0}) < 1e-6 * rollBeam);
    }
    void interactionAtSpeedIsPlausible()
    {
        // Issue 16: with the scattering at the encounter frequency the pair at speed behaves as
        // the reference paper describes (../shared/notes/reference-paper-findings.md); before,
        // following-sea cells at 10-12 kn showed 21-26° of boat roll and 14-17 m of relative
        // lateral displacement from one wave frequency answered at ω_e ≈ 0.1 rad/s.
        const QString polar = m_dir.filePath(QStringLiteral("run1/polar/"));
        const auto roll = readCsv(polar + QStringLiteral("boat_roll_interaction.csv"));
        const auto latI =
            readCsv(polar + QStringLiteral("relative_lateral_displacement_interaction.csv"));
        const auto latA =
            readCsv(polar + QStringLiteral("relative_lateral_displacement_alone.csv"));
        QCOMPARE(roll.size(), 13 * 24);
        for (int kn = 8; kn <= 12; ++kn) {
            // (1) Following sector |μ| <= 30° vs beam seas from the boat's side (boat on
            // starboard: μ = 90°, waves from starboard) at the same speed. Following seas meet
            // the boat at a low ω_e (far below its 2.6 rad/s roll resonance) with the wave
            // slope mostly along the ship (roll excitation ∝ sin μ small), while beam seas from
            // its own side excite roll fully: the following sector must roll less. The paper
            // finds following seas the best heading.
            double following = 0.0;
            for (double mu : {0.0, 15.0, 30.0, 330.0, 345.0})
                following = std::max(following, roll.value({double(kn), mu}));
            const double beam = roll.value({double(kn), 90.0});
            QVERIFY2(
                following < beam,
                qPrintable(
                    QString("%1 kn: following %2° vs beam %3°").arg(kn).arg(following).arg(beam)));
            // (2) Relative lateral displacement: the ship's reflection can at most double the
            // wave at its side (standing wave at a reflecting wall) and the boat is held
            // relative to the ship by its lines; the gap resonance adds, but potential flow
            // cannot make it an order of magnitude. Required: at most 3 x the no-interaction
            // maximum at the same speed (the earlier method gave 13 x).
            double maxI = 0.0, maxA = 0.0;
            for (int h = 0; h < 24; ++h) {
                maxI = std::max(maxI, latI.value({double(kn), 15.0 * h}));
                maxA = std::max(maxA, latA.value({double(kn), 15.0 * h}));
            }
            QVERIFY2(maxI <= 3.0 * maxA,
                     qPrintable(QString("%1 kn: %2 m vs %3 m alone").arg(kn).arg(maxI).arg(maxA)));
        }
        // (3) The largest boat roll at the highest speed (12 kn) lies in the head-sea half
        // (90° < μ < 270°): the encounter period approaches the boat's 2.4 s roll period there,
        // as the paper finds.
        double best = -1.0, at = 0.0;
        for (int h = 0; h < 24; ++h)
            if (roll.value({12.0, 15.0 * h}) > best) {
                best = roll.value({12.0, 15.0 * h});
                at = 15.0 * h;
            }
        QVERIFY2(at > 90.0 && at < 270.0, qPrintable(QString::number(at)));
    }
    void parameterTwoIsTheShipSurface()
    {
        // Issue 17: η(P) is the ship-alone surface below the tip in both configurations, so
        // parameter 2 alone and with interaction differ only by the ship's motion. Before, the
        // surface in the resonant gap gave 3.3 m/s with interaction against 1.39 m/s alone.
        // (1) On the transfer functions (kept stage 1 of an in-process run from the same
        //     cache): H2(interaction) − H2(alone) = iω_e (s_z,i(P) − s_z,a(P)) at every cell,
        //     with s_z(P) from parameter 1 (−ω_e² s_z), an identity to rounding (1e-9).
        // (2) At 0 kn the ship's motion differs only by the hydrodynamic interaction with a
        //     7 t boat beside a 3700 t ship: every cell within 1 % (the issue asks "within a
        //     few per cent"). At speed the pair's cross-body speed terms make the ship's own
        //     motion differ more in following seas (logged, docs/validation.md).
        // (3) The response spectrum S |H|² of parameter 2 peaks inside the ω grid in every
        //     cell (the gap resonance climbed to 16 (m/s)/m at the grid's top, 2.0 rad/s).
        const QString polar = m_dir.filePath(QStringLiteral("run1/polar/"));
        const QString p2 = QStringLiteral("crane_tip_vertical_velocity_rel_surface");
        const auto a = readCsv(polar + p2 + QStringLiteral("_alone.csv"));
        const auto i = readCsv(polar + p2 + QStringLiteral("_interaction.csv"));
        QCOMPARE(a.size(), 13 * 24);
        double worst = 0.0, worstAtRest = 0.0, largest = 0.0;
        std::vector<double> all;
        for (auto it = a.begin(); it != a.end(); ++it) {
            const double x = it.value(), y = i.value(it.key());
            const double rel = std::abs(y - x) / std::max(x, y);
            all.push_back(rel);
            worst = std::max(worst, rel);
            largest = std::max({largest, x, y});
            if (it.key().first == 0.0)
                worstAtRest = std::max(worstAtRest, rel);
        }
        std::sort(all.begin(), all.end());
        qInfo("parameter 2, interaction vs alone: largest %.3f m/s; relative difference at 0 kn "
              "<= %.2f %%, median %.2f %%, largest %.1f %%",
              largest, 100 * worstAtRest, 100 * all[all.size() / 2], 100 * worst);
        QVERIFY2(worstAtRest < 0.01, qPrintable(QString::number(worstAtRest)));

        davit::PipelineOptions o;
        o.cachePath = cache().toStdString();
        davit::Feedback fb;
        const davit::StudyResults r = davit::runStudy(davit::readStudy(kDemo.toStdString()), o, fb);
        QCOMPARE(r.solverCalls, 0);
        const davit::LarTransferFunctions& tf = r.transfer;
        const davit::SeaCondition sea = davit::studySeaCondition(r.setup.study);
        const auto p = davit::LarParameter::CraneTipVerticalVelocityRelSurface;
        const auto p1 = davit::LarParameter::CraneTipVerticalAcceleration;
        const auto I = davit::Configuration::Interaction, A = davit::Configuration::Alone;
        double topH = 0.0, identity = 0.0;
        std::vector<double> truncated;
        for (int s = 0; s < tf.nSpeeds(); ++s)
            for (int h = 0; h < tf.nHeadings(); ++h) {
                for (int w = 0; w < tf.nOmegas(); ++w) {
                    const double we = tf.omegaE[tf.cell(s, h, w)];
                    if (std::abs(we) < 1e-6)
                        continue;
                    const std::complex<double> ds =
                        -(tf.at(I, p1, s, h, w) - tf.at(A, p1, s, h, w)) / (we * we);
                    const std::complex<double> d = tf.at(I, p, s, h, w) - tf.at(A, p, s, h, w);
                    identity = std::max(identity, std::abs(d - std::complex<double>(0.0, we) * ds) /
                                                      (1.0 + std::abs(tf.at(A, p, s, h, w))));
                }
                for (const auto c : {A, I}) {
                    const std::vector<double> S = davit::larResponseSpectrum(tf, sea, c, p, s, h);
                    const auto peak = std::max_element(S.begin(), S.end()) - S.begin();
                    QVERIFY2(peak + 1 < static_cast<long>(S.size()),
                             qPrintable(QString("cell %1,%2 peaks at the top").arg(s).arg(h)));
                    topH = std::max(topH, std::abs(tf.at(c, p, s, h, tf.nOmegas() - 1)));
                    truncated.push_back(r.statistics.doubts[davit::index(c)][davit::index(p)]
                                            .at(s, h)
                                            .truncatedShare);
                }
            }
        QVERIFY2(identity < 1e-9, qPrintable(QString::number(identity)));
        std::sort(truncated.begin(), truncated.end());
        qInfo("parameter 2: largest |H| at the grid's top %.2f (m/s)/m; estimated share of m0 "
              "beyond 2.0 rad/s: median %.1f %%, largest %.1f %%",
              topH, 100 * truncated[truncated.size() / 2], 100 * truncated.back());
    }
    void secondRunComesFromTheCache()
    {
        const QString out = m_dir.filePath(QStringLiteral("run2"));
        const Run r = runCli({QStringLiteral("run"), kDemo, QStringLiteral("--out"), out,
                              QStringLiteral("--cache"), cache(), QStringLiteral("--quiet"),
                              QStringLiteral("--no-plots")},
                             out);
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QCOMPARE(r.summary.value(QStringLiteral("solver_calls")).toInt(), 0);
        for (const QString& p : kParameters) {
            const QString name = QStringLiteral("/polar/") + p + QStringLiteral("_interaction.csv");
            QFile a(m_dir.filePath(QStringLiteral("run1")) + name), b(out + name);
            QVERIFY(a.open(QIODevice::ReadOnly) && b.open(QIODevice::ReadOnly));
            QCOMPARE(a.readAll(), b.readAll()); // identical results, byte for byte
        }
    }
    void newSeaStateSolvesNoPanelProblem()
    {
        // A copy of the demo with Hs doubled (vessel paths made absolute).
        QFile in(kDemo);
        QVERIFY(in.open(QIODevice::ReadOnly));
        QJsonObject study = QJsonDocument::fromJson(in.readAll()).object();
        const QDir demoDir = QFileInfo(kDemo).absoluteDir();
        for (const char* key : {"ship", "boat"})
            study[QLatin1String(key)] =
                QFileInfo(demoDir.filePath(study[QLatin1String(key)].toString()))
                    .absoluteFilePath();
        QJsonObject sea = study[QStringLiteral("sea")].toObject();
        const double hs1 = sea[QStringLiteral("hs_m")].toDouble();
        sea[QStringLiteral("hs_m")] = 2 * hs1;
        study[QStringLiteral("sea")] = sea;
        const QString file = m_dir.filePath(QStringLiteral("sea2.davit"));
        QFile outFile(file);
        QVERIFY(outFile.open(QIODevice::WriteOnly));
        outFile.write(QJsonDocument(study).toJson());
        outFile.close();
        const QString out = m_dir.filePath(QStringLiteral("run3"));
        const Run r = runCli({QStringLiteral("run"), file, QStringLiteral("--out"), out,
                              QStringLiteral("--cache"), cache(), QStringLiteral("--quiet"),
                              QStringLiteral("--no-plots")},
                             out);
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QCOMPARE(r.summary.value(QStringLiteral("solver_calls")).toInt(), 0);
        // Linear response of the ship alone in head seas (no roll by symmetry, so no
        // amplitude-dependent damping): the statistic scales exactly with Hs.
        const QString name = QStringLiteral("/polar/crane_tip_vertical_acceleration_alone.csv");
        const auto a = readCsv(m_dir.filePath(QStringLiteral("run1")) + name);
        const auto b = readCsv(out + name);
        for (int kn : {0, 6, 12}) {
            const double va = a.value({double(kn), 180.0}), vb = b.value({double(kn), 180.0});
            QVERIFY(va > 0);
            QVERIFY2(std::abs(vb / va - 2.0) < 1e-6, qPrintable(QString::number(vb / va)));
        }
    }
};

QTEST_GUILESS_MAIN(TestDemoStudy)
#include "test_demo_study.moc"
