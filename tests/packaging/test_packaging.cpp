// The Debian package end to end (issue 10): cpack builds the .deb into a temporary folder,
// dpkg-deb shows its control data and contents, dpkg -x unpacks it into a temporary root, and
// the unpacked programs run from there with nothing of the build or source tree in reach
// (resources are found at <exe>/../share/davit, core/base/paths.cpp). The desktop entry and
// the AppStream metadata pass desktop-file-validate and appstreamcli validate; the MIME type
// is compiled by update-mime-database; the icon PNGs have their nominal sizes.
//
// The headless run is the bundled demo study itself, run twice from the unpacked tree with the
// user's default cache: from scratch (the panel method of the pair and of each vessel alone,
// motions, statistics, plots: minutes, see tests/packaging/CMakeLists.txt) and again from the
// cache (seconds, byte-identical polar grids, nothing computed).
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QImage>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QMap>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>

namespace {

/// One davit-cli run of the demo study (ctest's TIMEOUT bounds the whole test).
constexpr int kDemoTimeoutMs = 2100 * 1000;

struct Run {
    int code = -1;
    QString out, err;
};

Run run(const QString& program, const QStringList& args, int timeoutMs = 120000,
        const QProcessEnvironment& env = QProcessEnvironment::systemEnvironment())
{
    QProcess p;
    p.setProcessEnvironment(env);
    p.start(program, args);
    if (!p.waitForStarted(10000))
        return {-1, {}, QStringLiteral("cannot start %1").arg(program)};
    if (!p.waitForFinished(timeoutMs)) {
        p.kill();
        p.waitForFinished(5000);
        return {-1, QString::fromUtf8(p.readAllStandardOutput()),
                QStringLiteral("timed out after %1 ms").arg(timeoutMs)};
    }
    return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1,
            QString::fromUtf8(p.readAllStandardOutput()),
            QString::fromUtf8(p.readAllStandardError())};
}

QString describe(const Run& r)
{
    return QStringLiteral("exit %1\nstdout:\n%2\nstderr:\n%3").arg(r.code).arg(r.out, r.err);
}

/// Environment of a user who has only the package: no Davit variables, its own cache and
/// settings folders, quiet progress.
QProcessEnvironment userEnvironment(const QString& home)
{
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    for (const char* v : {"DAVIT_RESOURCES", "DAVIT_CACHE", "DAVIT_NO_CATCH"})
        env.remove(QString::fromLatin1(v));
    env.insert(QStringLiteral("HOME"), home);
    env.insert(QStringLiteral("XDG_CACHE_HOME"), home + QStringLiteral("/.cache"));
    env.insert(QStringLiteral("XDG_CONFIG_HOME"), home + QStringLiteral("/.config"));
    env.insert(QStringLiteral("DAVIT_QUIET"), QStringLiteral("1"));
    env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
    return env;
}

} // namespace

class TestPackaging : public QObject {
    Q_OBJECT
private:
    QTemporaryDir m_tmp;
    QString m_deb;
    QString m_root; ///< unpacked package root (…/root/usr/bin/davit-cli)
    QString m_appId;

    QString usr(const QString& rel) const { return m_root + QStringLiteral("/usr/") + rel; }

private slots:
    void initTestCase()
    {
        QVERIFY(m_tmp.isValid());
        const QString out = m_tmp.filePath(QStringLiteral("pkg"));
        // cpack runs the project's install rules into its own staging folder and builds the
        // .deb in `out`; the build folder's own package is left alone.
        const Run r = run(QStringLiteral(DAVIT_CPACK),
                          {QStringLiteral("-G"), QStringLiteral("DEB"), QStringLiteral("-B"), out,
                           QStringLiteral("--config"), QStringLiteral(DAVIT_CPACK_CONFIG)},
                          150000);
        QVERIFY2(r.code == 0, qPrintable(describe(r)));
        const QStringList debs = QDir(out).entryList({QStringLiteral("*.deb")}, QDir::Files);
        QVERIFY2(debs.size() == 1, qPrintable(debs.join(QLatin1Char(' '))));
        m_deb = out + QLatin1Char('/') + debs.first();
        QCOMPARE(debs.first(), QStringLiteral("davit_%1_amd64.deb").arg(DAVIT_VERSION_STRING));

        m_root = m_tmp.filePath(QStringLiteral("root"));
        const Run x = run(QStringLiteral("dpkg"), {QStringLiteral("-x"), m_deb, m_root});
        QVERIFY2(x.code == 0, qPrintable(describe(x)));

        const QStringList desktops = QDir(usr(QStringLiteral("share/applications")))
                                         .entryList({QStringLiteral("*.desktop")}, QDir::Files);
        QVERIFY2(desktops.size() == 1, qPrintable(desktops.join(QLatin1Char(' '))));
        m_appId = desktops.first().chopped(int(sizeof(".desktop")) - 1);
    }

    void controlDataNamesVersionAndRuntimeDependencies()
    {
        const Run r = run(QStringLiteral("dpkg-deb"), {QStringLiteral("--field"), m_deb});
        QVERIFY2(r.code == 0, qPrintable(describe(r)));
        QVERIFY2(r.out.contains(QStringLiteral("Package: davit\n")), qPrintable(r.out));
        QVERIFY2(r.out.contains(QStringLiteral("Version: %1\n").arg(DAVIT_VERSION_STRING)),
                 qPrintable(r.out));
        QVERIFY2(r.out.contains(QStringLiteral("Architecture: amd64\n")), qPrintable(r.out));
        const QRegularExpression dependsLine(QStringLiteral("^Depends: (.*)$"),
                                             QRegularExpression::MultilineOption);
        const QString depends = dependsLine.match(r.out).captured(1);
        // Found by dpkg-shlibdeps from the binaries ...
        for (const char* lib : {"libqt6core6", "libqt6gui6", "libqt6widgets6", "libqt6charts6",
                                "libqt6svg6", "libsqlite3-0", "libc6", "libstdc++6"})
            QVERIFY2(depends.contains(QLatin1String(lib)),
                     qPrintable(QStringLiteral("%1 missing from Depends: %2").arg(lib, depends)));
        // ... and the Qt plugins loaded at run time, which it cannot see (notes/vtk-in-qt6.md).
        for (const char* plugin : {"qt6-qpa-plugins", "libqt6sql6-sqlite", "libqt6svg6"})
            QVERIFY2(
                depends.contains(QLatin1String(plugin)),
                qPrintable(QStringLiteral("%1 missing from Depends: %2").arg(plugin, depends)));
        // Qt 5 must never be pulled in (VTK's Qt module is Qt 5: notes/vtk-in-qt6.md).
        QVERIFY2(!depends.contains(QStringLiteral("qt5")), qPrintable(depends));
    }

    void contentsAreComplete()
    {
        const Run r = run(QStringLiteral("dpkg-deb"), {QStringLiteral("--contents"), m_deb});
        QVERIFY2(r.code == 0, qPrintable(describe(r)));
        const QStringList expected = {
            QStringLiteral("./usr/bin/davit"),
            QStringLiteral("./usr/bin/davit-cli"),
            QStringLiteral("./usr/share/davit/demo/demo.davit"),
            QStringLiteral("./usr/share/davit/hulls/s175/S175_offsets_shipx_geometry.mgf"),
            QStringLiteral("./usr/share/applications/%1.desktop").arg(m_appId),
            QStringLiteral("./usr/share/metainfo/%1.metainfo.xml").arg(m_appId),
            QStringLiteral("./usr/share/mime/packages/%1.xml").arg(m_appId),
            QStringLiteral("./usr/share/icons/hicolor/scalable/apps/%1.svg").arg(m_appId),
            QStringLiteral("./usr/share/icons/hicolor/48x48/apps/%1.png").arg(m_appId),
            QStringLiteral("./usr/share/icons/hicolor/256x256/apps/%1.png").arg(m_appId),
            QStringLiteral("./usr/share/man/man1/davit-cli.1.gz"),
            QStringLiteral("./usr/share/man/man1/davit.1.gz"),
            QStringLiteral("./usr/share/doc/davit/CHANGELOG.md"),
            QStringLiteral("./usr/share/doc/davit/copyright"),
            QStringLiteral("./usr/share/davit/hulls/s175/LICENSE-MSS-MIT.txt"),
        };
        for (const QString& path : expected)
            QVERIFY2(r.out.contains(QLatin1Char(' ') + path + QLatin1Char('\n')),
                     qPrintable(QStringLiteral("%1 not in the package").arg(path)));
        // Every vessel the demo study names is in the package (relative to the study's folder).
        QFile study(usr(QStringLiteral("share/davit/demo/demo.davit")));
        QVERIFY(study.open(QIODevice::ReadOnly));
        const QJsonObject s = QJsonDocument::fromJson(study.readAll()).object();
        for (const char* key : {"ship", "boat"}) {
            const QString rel = s.value(QLatin1String(key)).toString();
            QVERIFY2(!rel.isEmpty(), key);
            const QString path = QDir::cleanPath(usr(QStringLiteral("share/davit/demo/")) + rel);
            QVERIFY2(QFile::exists(path), qPrintable(path + QStringLiteral(" is missing")));
        }
    }

    void licenceIsStated()
    {
        // GPL-3.0-or-later (Qt Charts is GPL-3 for open source): Debian copyright file
        // (machine-readable format) and AppStream project_license.
        QFile copyright(usr(QStringLiteral("share/doc/davit/copyright")));
        QVERIFY(copyright.open(QIODevice::ReadOnly));
        const QString text = QString::fromUtf8(copyright.readAll());
        QVERIFY(text.startsWith(QStringLiteral(
            "Format: https://www.debian.org/doc/packaging-manuals/copyright-format/1.0/")));
        QVERIFY(text.contains(QStringLiteral("Files: *\n")));
        QVERIFY(text.contains(QStringLiteral("License: GPL-3+\n")));
        QVERIFY(text.contains(QStringLiteral("/usr/share/common-licenses/GPL-3")));
        QFile meta(usr(QStringLiteral("share/metainfo/%1.metainfo.xml").arg(m_appId)));
        QVERIFY(meta.open(QIODevice::ReadOnly));
        QVERIFY(
            QString::fromUtf8(meta.readAll())
                .contains(QStringLiteral("<project_license>GPL-3.0-or-later</project_license>")));
    }

    void programsRunFromTheUnpackedTree()
    {
        const QProcessEnvironment env = userEnvironment(m_tmp.filePath(QStringLiteral("home")));
        const Run v =
            run(usr(QStringLiteral("bin/davit-cli")), {QStringLiteral("--version")}, 30000, env);
        QVERIFY2(v.code == 0, qPrintable(describe(v)));
        QCOMPARE(v.out.trimmed(), QStringLiteral("davit-cli %1").arg(DAVIT_VERSION_STRING));
        // The GUI's binary loads all its libraries and answers --version without a display.
        const Run g =
            run(usr(QStringLiteral("bin/davit")), {QStringLiteral("--version")}, 30000, env);
        QVERIFY2(g.code == 0, qPrintable(describe(g)));
        QVERIFY2(g.out.contains(QLatin1String(DAVIT_VERSION_STRING)), qPrintable(describe(g)));
        // No Qt 5 library is loaded by either program.
        for (const char* exe : {"bin/davit", "bin/davit-cli"}) {
            const Run l = run(QStringLiteral("ldd"), {usr(QLatin1String(exe))});
            QVERIFY2(l.code == 0, qPrintable(describe(l)));
            QVERIFY2(!l.out.contains(QStringLiteral("libQt5")), qPrintable(l.out));
            QVERIFY2(!l.out.contains(QStringLiteral("not found")), qPrintable(l.out));
        }
    }

    void resourcesAreFoundBesideTheExecutable()
    {
        // mesh generate s175 reads the S175 offsets from <exe>/../share/davit/hulls/s175.
        const QProcessEnvironment env = userEnvironment(m_tmp.filePath(QStringLiteral("home")));
        const QString gdf = m_tmp.filePath(QStringLiteral("s175.gdf"));
        const Run ok = run(usr(QStringLiteral("bin/davit-cli")),
                           {QStringLiteral("mesh"), QStringLiteral("generate"),
                            QStringLiteral("s175"), QStringLiteral("--output"), gdf},
                           60000, env);
        QVERIFY2(ok.code == 0 && QFile::exists(gdf), qPrintable(describe(ok)));
        // The same program in a second tree whose share/davit has the demo but no hulls must
        // fail naming that tree: so the run above used the package's files, not the sources.
        const QString other = m_tmp.filePath(QStringLiteral("other"));
        QVERIFY(QDir().mkpath(other + QStringLiteral("/usr/bin")));
        QVERIFY(QDir().mkpath(other + QStringLiteral("/usr/share/davit/demo")));
        QVERIFY(QFile::copy(usr(QStringLiteral("bin/davit-cli")),
                            other + QStringLiteral("/usr/bin/davit-cli")));
        QVERIFY(QFile::copy(usr(QStringLiteral("share/davit/demo/demo.davit")),
                            other + QStringLiteral("/usr/share/davit/demo/demo.davit")));
        const Run missing =
            run(other + QStringLiteral("/usr/bin/davit-cli"),
                {QStringLiteral("mesh"), QStringLiteral("generate"), QStringLiteral("s175"),
                 QStringLiteral("--output"), m_tmp.filePath(QStringLiteral("s175b.gdf"))},
                60000, env);
        QCOMPARE(missing.code, 1);
        QVERIFY2(missing.err.contains(other + QStringLiteral("/usr/share/davit/hulls")),
                 qPrintable(describe(missing)));
    }

    /// The polar CSVs of a run: file name -> content. Every data row of a polar grid is
    /// speed_kn,heading_deg,value,flags (three finite numbers and the cell's flags, possibly
    /// empty; docs/cli.md); of an operability grid (operability_<configuration>.csv)
    /// speed_kn,heading_deg,utilisation,operable,governing,flags (three finite numbers, the
    /// governing parameter, the flags). A file whose data rows are not expectedRows good rows
    /// is replaced by "bad rows: N".
    static QMap<QString, QByteArray> polarCsvs(const QString& out, int expectedRows)
    {
        QMap<QString, QByteArray> files;
        const QDir dir(out + QStringLiteral("/polar"));
        for (const QString& name : dir.entryList({QStringLiteral("*.csv")}, QDir::Files)) {
            QFile f(dir.filePath(name));
            if (!f.open(QIODevice::ReadOnly))
                continue;
            const QByteArray text = f.readAll();
            files.insert(name, text);
            const bool operability = name.startsWith(QStringLiteral("operability_"));
            const qsizetype columns = operability ? 6 : 4;
            const int numbers = 3;
            int rows = 0;
            bool header = false;
            for (const QByteArray& line : text.split('\n')) {
                if (line.isEmpty() || line.startsWith('#'))
                    continue;
                if (!header) {
                    header = true;
                    continue;
                }
                const QList<QByteArray> cells = line.split(',');
                bool ok = cells.size() == columns;
                for (int c = 0; ok && c < numbers; ++c) {
                    bool number = false;
                    const double v = cells[c].toDouble(&number);
                    ok = number && std::isfinite(v);
                }
                if (ok && operability)
                    ok = !cells[4].isEmpty(); // the governing parameter
                if (!ok)
                    qWarning("%s: not a good row: %s", qPrintable(name), line.data());
                rows += ok ? 1 : 1000000; // a bad row makes the count fail below
            }
            if (rows != expectedRows)
                files.insert(name, QByteArray("bad rows: ") + QByteArray::number(rows));
        }
        return files;
    }

    void demoStudyRunsHeadless()
    {
        // The bundled demo study itself (frigate + RHIB, 13 speeds x 24 headings x 37 wave
        // frequencies, panel method at 30 frequencies per configuration) from the unpacked
        // tree, headless, with the user's default cache (XDG_CACHE_HOME of the temporary home):
        // first from scratch, then again from that cache.
        const QString study = usr(QStringLiteral("share/davit/demo/demo.davit"));
        const QString home = m_tmp.filePath(QStringLiteral("home"));
        const QProcessEnvironment env = userEnvironment(home);
        const QString cli = usr(QStringLiteral("bin/davit-cli"));
        const QString out1 = m_tmp.filePath(QStringLiteral("demo1"));
        const QString out2 = m_tmp.filePath(QStringLiteral("demo2"));
        const QString cache = home + QStringLiteral("/.cache/davit/cache.sqlite");
        // DAVIT_TEST_SEED_CACHE=FILE: start from a copy of a cache that already holds the demo
        // (e.g. make demo's ~/.cache/davit/cache.sqlite) instead of from scratch; the package is
        // then checked the same way except for the speed-up of the second run.
        const QString seed = qEnvironmentVariable("DAVIT_TEST_SEED_CACHE");
        const bool seeded = !seed.isEmpty() && QFile::exists(seed);
        if (seeded) {
            QVERIFY(QDir().mkpath(home + QStringLiteral("/.cache/davit")));
            QVERIFY2(QFile::copy(seed, cache), qPrintable(seed));
            qInfo("first run starts from a copy of %s", qPrintable(seed));
        }
        QElapsedTimer t;
        t.start();
        const Run first = run(cli, {QStringLiteral("run"), study, QStringLiteral("--out"), out1},
                              kDemoTimeoutMs, env);
        const double s1 = t.elapsed() / 1000.0;
        qInfo("davit-cli run on the demo study from the package, from scratch: %.1f s", s1);
        QVERIFY2(first.code == 0, qPrintable(describe(first)));
        QVERIFY2(QFile::exists(cache), qPrintable(cache));
        t.restart();
        const Run second = run(cli, {QStringLiteral("run"), study, QStringLiteral("--out"), out2},
                               kDemoTimeoutMs, env);
        const double s2 = t.elapsed() / 1000.0;
        qInfo("again with the cache (%.1f MB): %.1f s (%.0fx faster)",
              QFileInfo(cache).size() / 1e6, s2, s1 / s2);
        QVERIFY2(second.code == 0, qPrintable(describe(second)));

        for (const QString& out : {out1, out2}) {
            QFile summaryFile(out + QStringLiteral("/summary.json"));
            QVERIFY2(summaryFile.open(QIODevice::ReadOnly), qPrintable(out));
            const QJsonObject summary = QJsonDocument::fromJson(summaryFile.readAll()).object();
            QCOMPARE(summary.value(QStringLiteral("davit_version")).toString(),
                     QStringLiteral(DAVIT_VERSION_STRING));
            QCOMPARE(summary.value(QStringLiteral("study")).toString(), study);
            QCOMPARE(summary.value(QStringLiteral("cache")).toString(), cache);
            // The nine quantities (seven parameters of conventions.md + both rolls), each in the
            // three configurations (alone = no interaction, boat held by its lines; interaction;
            // free floating) and the difference interaction - alone: 9 x 4 grids; every cell of
            // 13 x 24 finite.
            const QJsonArray params = summary.value(QStringLiteral("parameters")).toArray();
            QCOMPARE(params.size(), 36);
            for (const QJsonValue& p : params) {
                const QJsonObject o = p.toObject();
                const QString stem = o.value(QStringLiteral("parameter")).toString() +
                                     QLatin1Char('_') +
                                     o.value(QStringLiteral("configuration")).toString();
                QCOMPARE(o.value(QStringLiteral("summary"))
                             .toObject()
                             .value(QStringLiteral("finite_cells"))
                             .toInt(),
                         13 * 24);
                for (const char* ext : {".csv", ".png", ".svg"})
                    QVERIFY2(
                        QFile::exists(out + QStringLiteral("/polar/") + stem + QLatin1String(ext)),
                        qPrintable(stem + QLatin1String(ext)));
            }
        }
        const auto csv1 = polarCsvs(out1, 13 * 24);
        const auto csv2 = polarCsvs(out2, 13 * 24);
        QCOMPARE(csv1.size(), 36 + 3); // the grids above and one operability grid per configuration
        for (auto it = csv1.cbegin(); it != csv1.cend(); ++it)
            QVERIFY2(!it.value().startsWith("bad rows"),
                     qPrintable(it.key() + QStringLiteral(": ") + QString::fromUtf8(it.value())));
        // The second run computed nothing and wrote the same grids byte for byte.
        QVERIFY(csv1 == csv2);
        QFile summaryFile(out2 + QStringLiteral("/summary.json"));
        QVERIFY(summaryFile.open(QIODevice::ReadOnly));
        const QJsonObject summary = QJsonDocument::fromJson(summaryFile.readAll()).object();
        QCOMPARE(summary.value(QStringLiteral("solver_calls")).toInt(-1), 0);
        QCOMPARE(summary.value(QStringLiteral("motion_solves")).toInt(-1), 0);
        const QJsonArray results = summary.value(QStringLiteral("results")).toArray();
        QCOMPARE(results.size(), 5); // motions x 3, statistics, polar grids
        for (const QJsonValue& r : results)
            QCOMPARE(r.toObject().value(QStringLiteral("source")).toString(),
                     QStringLiteral("from cache"));
        // Issue 9's speed-up with the cache is shown by the counts above (no panel-method and no
        // motion solve in the second run) and logged with its times; it is not asserted, since
        // a ratio of wall times depends on the machine's load.
    }

    void desktopEntryValidates()
    {
        const QString file = usr(QStringLiteral("share/applications/%1.desktop").arg(m_appId));
        const Run r = run(QStringLiteral("desktop-file-validate"), {file});
        QVERIFY2(r.code == 0 && r.out.trimmed().isEmpty(), qPrintable(describe(r)));
        QFile f(file);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QString text = QString::fromUtf8(f.readAll());
        QVERIFY(text.contains(QStringLiteral("\nExec=davit %f\n")));
        QVERIFY(text.contains(QStringLiteral("\nMimeType=application/x-davit-study;\n")));
        QVERIFY(text.contains(QStringLiteral("\nIcon=%1\n").arg(m_appId)));
    }

    void metainfoValidates()
    {
        const QString file = usr(QStringLiteral("share/metainfo/%1.metainfo.xml").arg(m_appId));
        const Run r = run(QStringLiteral("appstreamcli"),
                          {QStringLiteral("validate"), QStringLiteral("--no-net"), file});
        QVERIFY2(r.code == 0, qPrintable(describe(r)));
        QFile f(file);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QString text = QString::fromUtf8(f.readAll());
        QVERIFY(text.contains(QStringLiteral("<release version=\"%1\"").arg(DAVIT_VERSION_STRING)));
        QVERIFY(text.contains(
            QStringLiteral("<launchable type=\"desktop-id\">%1.desktop<").arg(m_appId)));
    }

    void mimeTypeClaimsStudyFiles()
    {
        // Compile the package's MIME file alone into a private database and look for the glob.
        const QString mime = m_tmp.filePath(QStringLiteral("mime"));
        QVERIFY(QDir().mkpath(mime + QStringLiteral("/packages")));
        QVERIFY(QFile::copy(usr(QStringLiteral("share/mime/packages/%1.xml").arg(m_appId)),
                            mime + QStringLiteral("/packages/davit.xml")));
        const Run r = run(QStringLiteral("update-mime-database"), {mime});
        QVERIFY2(r.code == 0 && !r.err.contains(QStringLiteral("rror")), qPrintable(describe(r)));
        QFile globs(mime + QStringLiteral("/globs2"));
        QVERIFY(globs.open(QIODevice::ReadOnly));
        QVERIFY(QString::fromUtf8(globs.readAll())
                    .contains(QStringLiteral(":application/x-davit-study:*.davit")));
    }

    void iconsHaveTheirSizes()
    {
        const QDir hicolor(usr(QStringLiteral("share/icons/hicolor")));
        int found = 0;
        for (const QString& sub : hicolor.entryList({QStringLiteral("*x*")}, QDir::Dirs)) {
            const int n = sub.section(QLatin1Char('x'), 0, 0).toInt();
            const QImage img(hicolor.filePath(sub + QStringLiteral("/apps/%1.png").arg(m_appId)));
            QVERIFY2(!img.isNull(), qPrintable(sub));
            QCOMPARE(img.size(), QSize(n, n));
            // Drawn, not blank: the icon's centre pixel is opaque.
            QVERIFY2(qAlpha(img.pixel(n / 2, n / 2)) > 0, qPrintable(sub));
            ++found;
        }
        QVERIFY2(found >= 6, qPrintable(QString::number(found)));
    }

    void manPageHasVersion()
    {
        const Run r =
            run(QStringLiteral("gzip"),
                {QStringLiteral("-dc"), usr(QStringLiteral("share/man/man1/davit-cli.1.gz"))});
        QVERIFY2(r.code == 0, qPrintable(describe(r)));
        QVERIFY(r.out.contains(QStringLiteral(".TH DAVIT-CLI 1")));
        QVERIFY(r.out.contains(QStringLiteral("Davit %1").arg(DAVIT_VERSION_STRING)));
        // Every subcommand of `davit-cli --help` is described in the man page.
        const Run h = run(usr(QStringLiteral("bin/davit-cli")), {QStringLiteral("--help")}, 30000,
                          userEnvironment(m_tmp.filePath(QStringLiteral("home"))));
        QVERIFY2(h.code == 0, qPrintable(describe(h)));
        const QRegularExpression cmd(QStringLiteral("^  (\\w[\\w-]*) "),
                                     QRegularExpression::MultilineOption);
        int n = 0;
        for (auto it = cmd.globalMatch(h.out.section(QStringLiteral("Commands:"), 1)); it.hasNext();
             ++n) {
            const QString name = it.next().captured(1);
            QVERIFY2(r.out.contains(QStringLiteral(".BI \"%1 ").arg(name)) ||
                         r.out.contains(QStringLiteral(".BI %1 ").arg(name)),
                     qPrintable(QStringLiteral("davit-cli %1 is not in the man page").arg(name)));
        }
        QVERIFY(n >= 1);
    }
};

QTEST_APPLESS_MAIN(TestPackaging)
#include "test_packaging.moc"
