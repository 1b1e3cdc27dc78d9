// davit-cli hydro end to end (issues 4 and 5): a small hemisphere and a pair of hemispheres
// produce every file, complete and finite, readable by the CSV and WAMIT readers with the same
// numbers; bad input exits 1 with one line, wrong usage exits 2.
//
// Identities checked on the files (no reference data needed):
//  - the CSVs and the WAMIT files hold the same SI numbers (WAMIT prints 9 digits: 2e-8);
//  - total excitation = Froude-Krylov + diffraction (1e-9 relative, 12 digits printed);
//  - the heave hydrostatic stiffness of a hemisphere of radius a is ρ g π a² to the mesh's
//    waterplane-area accuracy (a 200-panel mesh inscribes its waterline polygon: 2 %);
//  - the heave Froude-Krylov force of a hemisphere at small ka is F3n(ka) ρ g A_wp with F3n from
//    the analytic tests/data/hydro/froude_krylov_hemisphere_deep.csv (0.96697916 at ka = 0.05,
//    0.93458316 at 0.1, interpolated linearly to ka = 0.051: error < 1e-5); A_wp is the mesh's
//    own waterplane (C33/ρg from davit.hst) so that faceting cancels; within 1 %.
#include "hydro/io/hydro_files.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QtTest>

#include <cmath>
#include <filesystem>
#include <fstream>

using namespace davit;
namespace fs = std::filesystem;

namespace {
// (base/units.h is not included: moc cannot parse <numbers>, which it pulls in)
const double kPiHere = std::acos(-1.0);
double degToRadHere(double d)
{
    return d * kPiHere / 180.0;
}

struct Run {
    int code;
    QString out, err;
};

Run runCli(const QStringList& args)
{
    QProcess p;
    p.start(QStringLiteral(DAVIT_CLI), args);
    p.waitForFinished(170000);
    return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1,
            QString::fromUtf8(p.readAllStandardOutput()),
            QString::fromUtf8(p.readAllStandardError())};
}

fs::path outDir(const char* name)
{
    const fs::path d =
        fs::temp_directory_path() / ("davit_hydro_cli_" + std::string(name) + "_" +
                                     std::to_string(QCoreApplication::applicationPid()));
    fs::remove_all(d);
    return d;
}

QString q(const fs::path& p)
{
    return QString::fromStdString(p.string());
}

bool close(double a, double b, double rel)
{
    return std::abs(a - b) <= rel * std::max(std::abs(a), std::abs(b)) + 1e-300;
}

/// Every value finite, every entry present (the reader fills NaN for a missing row).
void requireComplete(const HydroDatabase& db, std::size_t nOmega, int nModes, std::size_t nHead)
{
    QCOMPARE(db.nModes(), nModes);
    QCOMPARE(db.frequencies.size(), nOmega);
    QCOMPARE(db.headings.size(), nHead);
    for (const auto& f : db.frequencies) {
        QVERIFY2(f.ok, f.failure.c_str());
        QVERIFY(f.addedMass.allFinite() && f.damping.allFinite());
        QVERIFY(f.froudeKrylov.allFinite() && f.diffraction.allFinite());
        QVERIFY(f.addedMass.diagonal().minCoeff() > -1e-6 * f.addedMass.norm() ||
                nModes > 6); // single hemisphere: A_ii > 0 (no gap resonance)
    }
}

void compareCsvAndWamit(const fs::path& dir, const HydroDatabase& db)
{
    const WamitHydroData w = readWamitFiles(dir / "davit", db.rho, db.g);
    QCOMPARE(w.nModes, db.nModes());
    QCOMPARE(w.omegas.size(), db.frequencies.size());
    const int n = db.nModes();
    for (std::size_t k = 0; k < w.omegas.size(); ++k) {
        const auto& f = db.frequencies[k];
        QVERIFY(close(w.omegas[k], f.omega, 1e-8));
        const double aScale = f.addedMass.cwiseAbs().maxCoeff();
        const double bScale = f.damping.cwiseAbs().maxCoeff();
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j) {
                QVERIFY(std::abs(w.addedMass[k](i, j) - f.addedMass(i, j)) <= 2e-8 * aScale);
                QVERIFY(std::abs(w.damping[k](i, j) - f.damping(i, j)) <= 2e-8 * bScale);
            }
        const Eigen::MatrixXcd x = f.froudeKrylov + f.diffraction;
        QVERIFY((w.excitation[k] - x).cwiseAbs().maxCoeff() <= 2e-8 * x.cwiseAbs().maxCoeff());
    }
}
} // namespace

class TestHydroCli : public QObject {
    Q_OBJECT
private slots:
    void singleHemisphere()
    {
        const fs::path dir = outDir("single");
        const Run r = runCli({"hydro", "hemisphere:radius=2", "--panels", "200", "--omega",
                              "0.5,1.2,2.0", "--headings", "0,90", "--out", q(dir), "--quiet"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        for (const char* name :
             {"added_mass.csv", "damping.csv", "added_mass_limits.csv", "excitation.csv",
              "hydrostatics.csv", "davit.1", "davit.3", "davit.3fk", "davit.3sc", "davit.hst",
              "davit_wamit_README.txt", "run.json"}) {
            QVERIFY2(fs::exists(dir / name), name);
            QVERIFY2(fs::file_size(dir / name) > 0, name);
        }
        const HydroDatabase db = readHydroCsv(dir);
        requireComplete(db, 3, 6, 2);
        QCOMPARE(db.addedMassZero.rows(), 6);
        QCOMPARE(db.addedMassInfinity.rows(), 6);
        QVERIFY(db.addedMassZero.allFinite() && db.addedMassInfinity.allFinite());
        compareCsvAndWamit(dir, db);

        // Heave hydrostatics and the long-wave Froude-Krylov limit (header comment).
        const double a = 2.0, rho = db.rho, g = db.g;
        const WamitHydroData w = readWamitFiles(dir / "davit", rho, g);
        const double c33 = rho * g * kPiHere * a * a;
        QVERIFY2(close(w.stiffness(2, 2), c33, 0.02),
                 qPrintable(QString::number(w.stiffness(2, 2) / c33)));
        const double ka = 0.5 * 0.5 / g * a; // 0.051
        const double f3n = 0.96697916 + (ka - 0.05) / 0.05 * (0.93458316 - 0.96697916);
        const double f3 = std::abs(db.frequencies[0].froudeKrylov(2, 0));
        QVERIFY2(close(f3, f3n * w.stiffness(2, 2), 0.01),
                 qPrintable(QString::number(f3 / (f3n * w.stiffness(2, 2)))));

        QFile jf(q(dir / "run.json"));
        QVERIFY(jf.open(QIODevice::ReadOnly));
        QJsonParseError perr;
        const QJsonObject j = QJsonDocument::fromJson(jf.readAll(), &perr).object();
        QVERIFY2(perr.error == QJsonParseError::NoError, qPrintable(perr.errorString()));
        QCOMPARE(j["bodies"].toArray().size(), 1);
        QCOMPARE(j["bodies"].toArray()[0].toObject()["mesh_hash"].toString().size(), 16);
        QVERIFY(j["timings_s"].toObject().contains("solve"));
        QVERIFY(j["checks"].toObject()["haskind_max_rel_error"].toDouble() < 0.05);
        QCOMPARE(j["rho_kg_m3"].toDouble(), 1025.0);
        // The settings record the options as given (the headings were once recorded as the
        // default 0:180:5 because the option had already been consumed).
        QCOMPARE(j["settings"].toObject()["headings_deg"].toString(), QString("0,90"));
        QCOMPARE(j["settings"].toObject()["omega"].toString(), QString("0.5,1.2,2.0"));
        for (const auto& e : fs::directory_iterator(dir))
            QVERIFY(e.path().string().find(".tmp-") == std::string::npos);
        fs::remove_all(dir);
    }

    void pairOfHemispheres()
    {
        const fs::path dir = outDir("pair");
        const Run r = runCli({"hydro",
                              "hemisphere:radius=2",
                              "--panels",
                              "120",
                              "hemisphere:radius=1.5",
                              "--panels",
                              "100",
                              "--at",
                              "8,-3,0,30",
                              "--omega",
                              "0.8:1.6:2",
                              "--headings",
                              "180",
                              "--rho",
                              "1000",
                              "--g",
                              "9.81",
                              "--out",
                              q(dir),
                              "--quiet"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const HydroDatabase db = readHydroCsv(dir);
        requireComplete(db, 2, 12, 1);
        QCOMPARE(db.rho, 1000.0);
        QCOMPARE(db.g, 9.81);
        QVERIFY(close(db.bodies[1].referencePoint.x(), 8.0, 1e-12));
        QVERIFY(close(db.bodies[1].referencePoint.y(), -3.0, 1e-12));
        QVERIFY(close(db.bodies[1].yaw, degToRadHere(30.0), 1e-11));
        compareCsvAndWamit(dir, db);
        // Cross-body blocks are present and non-zero (the bodies interact at 4.5 m gap).
        const auto& f = db.frequencies[0];
        QVERIFY(std::abs(f.addedMass(2, 8)) > 1e-4 * std::abs(f.addedMass(2, 2)));
        fs::remove_all(dir);
    }

    void gapDampingPair()
    {
        // Two hemispheres 0.4 m apart with the damping lid: the run records ε and the number of
        // lid panels, and the damped run differs from the undamped one (the lid is used).
        double b22[2] = {0, 0};
        for (int pass = 0; pass < 2; ++pass) {
            const fs::path dir = outDir(pass ? "gap1" : "gap0");
            QStringList args = {"hydro",
                                "hemisphere:radius=1",
                                "--panels",
                                "120",
                                "hemisphere:radius=1",
                                "--panels",
                                "120",
                                "--at",
                                "0,2.4,0",
                                "--omega",
                                "2.5",
                                "--headings",
                                "90",
                                "--out",
                                q(dir),
                                "--quiet"};
            if (pass)
                args << "--gap-damping"
                     << "0.05";
            const Run r = runCli(args);
            QVERIFY2(r.code == 0, qPrintable(r.err));
            QFile f(q(dir / "run.json"));
            QVERIFY(f.open(QIODevice::ReadOnly));
            const QJsonObject settings =
                QJsonDocument::fromJson(f.readAll()).object().value("settings").toObject();
            if (pass) {
                QCOMPARE(settings.value("gap_damping").toString(), QString("0.05"));
                QVERIFY(settings.value("gap_lid_panels").toString().toInt() > 0);
            } else {
                QVERIFY(!settings.contains("gap_damping"));
            }
            const HydroDatabase db = readHydroCsv(dir);
            requireComplete(db, 1, 12, 1);
            b22[pass] = db.frequencies[0].damping(1, 1);
            fs::remove_all(dir);
        }
        QVERIFY(std::abs(b22[1] - b22[0]) > 1e-6 * std::abs(b22[0]));
    }

    void finiteDepth()
    {
        // --depth: the run, its files and run.json carry the depth; the excitation of the files
        // satisfies the finite-depth energy identity B33 = k|X3|²/(4ρ g c_g) (k tanh kh =
        // ω²/g, c_g = (ω/2k)(1 + 2kh/sinh 2kh)) within 2 % on this 200-panel mesh (the same
        // identity the unit tests check to 1.5 % on their own meshes).
        const fs::path dir = outDir("depth");
        const Run r =
            runCli({"hydro", "hemisphere:radius=2", "--panels", "200", "--omega", "0.6,1.2",
                    "--headings", "0", "--depth", "6", "--out", q(dir), "--quiet"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const HydroDatabase db = readHydroCsv(dir);
        requireComplete(db, 2, 6, 1);
        QCOMPARE(db.depth, 6.0);
        compareCsvAndWamit(dir, db);
        for (const auto& f : db.frequencies) {
            const double w = f.omega, h = 6.0, g = db.g;
            double k = w * w / g; // Newton on k tanh kh = ω²/g
            for (int i = 0; i < 60; ++i)
                k -= (k * std::tanh(k * h) - w * w / g) /
                     (std::tanh(k * h) + k * h / std::pow(std::cosh(k * h), 2));
            const double cg = w / (2 * k) * (1 + 2 * k * h / std::sinh(2 * k * h));
            const double b33 = k * std::norm(f.excitation()(2, 0)) / (4 * db.rho * g * cg);
            QVERIFY2(close(f.damping(2, 2), b33, 0.02),
                     qPrintable(QString::number(f.damping(2, 2) / b33)));
        }
        QFile jf(q(dir / "run.json"));
        QVERIFY(jf.open(QIODevice::ReadOnly));
        const QJsonObject j = QJsonDocument::fromJson(jf.readAll()).object();
        QCOMPARE(j["depth_m"].toDouble(), 6.0);
        fs::remove_all(dir);
    }

    void badInputExitsOneWithOneLine()
    {
        const fs::path dir = outDir("bad");
        const QList<QStringList> cases = {
            {"hydro", "hemisphere", "--omega", "-1,1", "--out", q(dir)},
            {"hydro", "submarine", "--omega", "1", "--out", q(dir)},
            {"hydro", "/nonexistent/hull.gdf", "--omega", "1", "--out", q(dir)},
            {"hydro", "hemisphere", "--omega", "1", "--rho", "0", "--out", q(dir)},
            {"hydro", "hemisphere", "--panels", "5", "--omega", "1", "--out", q(dir)},
            {"hydro", "hemisphere:radius=-2", "--omega", "1", "--out", q(dir)},
            {"hydro", "hemisphere", "hemisphere", "--at", "1,0,0", "--omega", "1", "--out",
             q(dir)}, // overlapping bodies
            {"hydro", "hemisphere", "--omega", "1", "--gap-damping", "2", "--out", q(dir)},
            {"hydro", "hemisphere", "--omega", "1", "--gap-damping", "-0.1", "--out", q(dir)},
            {"hydro", "hemisphere", "--omega", "1", "--depth", "4", "--out", q(dir)}, // keel -5 m
            {"hydro", "hemisphere", "--omega", "1", "--depth", "0", "--out", q(dir)},
        };
        for (const auto& args : cases) {
            const Run r = runCli(args);
            QVERIFY2(r.code == 1,
                     qPrintable(args.join(' ') + " -> " + QString::number(r.code) + ": " + r.err));
            QVERIFY2(r.err.count(QLatin1Char('\n')) == 1, qPrintable(r.err));
            QVERIFY(!fs::exists(dir / "added_mass.csv"));
        }
    }

    void wrongUsageExitsTwo()
    {
        const fs::path dir = outDir("usage");
        const QList<QStringList> cases = {
            {"hydro", "hemisphere", "--out", q(dir)},                               // no --omega
            {"hydro", "hemisphere", "--omega", "1"},                                // no --out
            {"hydro", "--omega", "1", "--out", q(dir)},                             // no MESH
            {"hydro", "hemisphere", "hemisphere", "--omega", "1", "--out", q(dir)}, // no --at
            {"hydro", "--at", "1,2,3", "hemisphere", "--omega", "1", "--out", q(dir)},
            {"hydro", "hemisphere", "--omega", "a:b:c", "--out", q(dir)},
            {"hydro", "hemisphere", "--frobnicate", "--omega", "1", "--out", q(dir)},
        };
        for (const auto& args : cases) {
            const Run r = runCli(args);
            QVERIFY2(r.code == 2,
                     qPrintable(args.join(' ') + " -> " + QString::number(r.code) + ": " + r.err));
        }
        QVERIFY(!fs::exists(dir));
    }
};

QTEST_APPLESS_MAIN(TestHydroCli)
#include "test_hydro_cli.moc"
