// davit-cli on hostile input (issue 15, items 1, 3-8 and 10): every case of
// tests/data/inputs/cli_cases.txt either exits 1 with exactly one line on stderr naming the
// file or key and the value, or exits 0 with finite numbers only (stdout, and the polar CSV
// files of a run); none may hang. Plus the
// cases whose input is too large to keep in the repository (made here).
#include <QProcess>
#include <QRegularExpression>
#include <QtTest>

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;

namespace {

const QString kData = QStringLiteral(DAVIT_TEST_DATA "/inputs");

struct Run {
    int code;
    QString out, err;
};

/// Runs davit-cli; a run that does not end within 60 s is a failure (hang), reported as -2.
Run runCli(const QStringList& args)
{
    QProcess p;
    p.start(QStringLiteral(DAVIT_CLI), args);
    if (!p.waitForFinished(60000)) {
        p.kill();
        p.waitForFinished();
        return {-2, {}, QStringLiteral("did not end within 60 s")};
    }
    return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1,
            QString::fromUtf8(p.readAllStandardOutput()),
            QString::fromUtf8(p.readAllStandardError())};
}

fs::path tempDir()
{
    const fs::path d = fs::temp_directory_path() / ("davit_cli_inputs_" + std::to_string(getpid()));
    fs::create_directories(d);
    return d;
}

bool hasNonFinite(const QString& text)
{
    static const QRegularExpression re(
        QStringLiteral("(?<![A-Za-z])(nan|inf|infinity)(?![A-Za-z])"),
        QRegularExpression::CaseInsensitiveOption);
    return re.match(text).hasMatch();
}

/// Checks one case; returns an empty string when it passes, else what went wrong.
QString check(int exit, const QStringList& texts, const QStringList& args, const Run& r)
{
    const QString cmd = QStringLiteral("davit-cli ") + args.join(QLatin1Char(' '));
    if (r.code != exit)
        return cmd +
               QStringLiteral(": exit %1, want %2; stderr: %3").arg(r.code).arg(exit).arg(r.err);
    if (exit == 1) {
        if (r.err.count(QLatin1Char('\n')) != 1 || !r.err.endsWith(QLatin1Char('\n')))
            return cmd + QStringLiteral(": want one line on stderr, got: ") + r.err;
        for (const QString& t : texts)
            if (!r.err.contains(t))
                return cmd + QStringLiteral(": message lacks '%1': %2").arg(t, r.err);
        return {};
    }
    for (const QString& t : texts)
        if (!(r.out + r.err).contains(t))
            return cmd + QStringLiteral(": output lacks '%1': %2%3").arg(t, r.out, r.err);
    if (hasNonFinite(r.out))
        return cmd + QStringLiteral(": prints a non-finite number: ") + r.out;
    return {};
}

} // namespace

class TestCliInputs : public QObject {
    Q_OBJECT
private:
    fs::path m_dir;
    QString m_fifo;

private slots:
    void initTestCase()
    {
        m_dir = tempDir();
        m_fifo = QString::fromStdString((m_dir / "pipe.gdf").string());
        QVERIFY(mkfifo(m_fifo.toLocal8Bit().constData(), 0600) == 0);
    }
    void cleanupTestCase() { fs::remove_all(m_dir); }

    void casesOfTheDataFolder_data()
    {
        QTest::addColumn<int>("exit");
        QTest::addColumn<QStringList>("texts");
        QTest::addColumn<QStringList>("args");
        QFile f(kData + QStringLiteral("/cli_cases.txt"));
        QVERIFY(f.open(QIODevice::ReadOnly | QIODevice::Text));
        int n = 0, lineNo = 0;
        while (!f.atEnd()) {
            const QString line = QString::fromUtf8(f.readLine()).trimmed();
            ++lineNo;
            if (line.isEmpty() || line.startsWith(QLatin1Char('#')))
                continue;
            const QStringList parts = line.split(QStringLiteral(" | "));
            QVERIFY2(parts.size() == 3, qPrintable(line));
            QStringList texts;
            for (const QString& t : parts[1].split(QStringLiteral(" ; ")))
                texts << t.trimmed();
            const QStringList args = parts[2].trimmed().split(QLatin1Char(' '), Qt::SkipEmptyParts);
            QTest::newRow(qPrintable(QStringLiteral("line %1").arg(lineNo)))
                << parts[0].trimmed().toInt() << texts << args;
            ++n;
        }
        QVERIFY(n >= 40);
    }
    void casesOfTheDataFolder()
    {
        QFETCH(int, exit);
        QFETCH(QStringList, texts);
        QFETCH(QStringList, args);
        static int run = 0;
        const QString out =
            QString::fromStdString((m_dir / ("out" + std::to_string(++run))).string());
        QStringList a;
        for (QString s : args)
            a << s.replace(QStringLiteral("@D"), kData)
                     .replace(QStringLiteral("@O"), out)
                     .replace(QStringLiteral("@F"), m_fifo);
        const Run r = runCli(a);
        const QString problem = check(exit, texts, a, r);
        QVERIFY2(problem.isEmpty(), qPrintable(problem));
        if (exit == 0 && fs::exists(out.toStdString() + "/polar")) // a run's numbers are finite
            for (const auto& e : fs::directory_iterator(out.toStdString() + "/polar")) {
                QFile csv(QString::fromStdString(e.path().string()));
                QVERIFY(csv.open(QIODevice::ReadOnly | QIODevice::Text));
                QVERIFY2(!hasNonFinite(QString::fromUtf8(csv.readAll())),
                         qPrintable(csv.fileName()));
            }
        if (exit == 1) // a refused input leaves no result behind
            QVERIFY2(!fs::exists(out.toStdString() + "/summary.json") &&
                         !fs::exists(out.toStdString() + "/added_mass.csv") &&
                         !fs::exists(out.toStdString() + "/raos.csv"),
                     qPrintable(out));
    }

    /// Plain lists in a study are capped like the {from, to, step} form (item 6): a list of
    /// 100001 frequencies, and of 100001 headings, is refused naming the key and the count.
    void plainStudyListsAreCapped_data()
    {
        QTest::addColumn<QString>("key");
        QTest::newRow("omega") << QStringLiteral("omega_rad_s");
        QTest::newRow("headings") << QStringLiteral("headings_deg");
    }
    void plainStudyListsAreCapped()
    {
        QFETCH(QString, key);
        std::ifstream in((kData + QStringLiteral("/study_ok.davit")).toStdString());
        std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        std::string list = "[";
        for (int i = 0; i < 100001; ++i)
            list += (i ? "," : "") + std::to_string(0.1 + 1e-5 * i);
        list += "]";
        const std::string k = "\"" + key.toStdString() + "\": ";
        const auto at = text.find(k);
        QVERIFY(at != std::string::npos);
        const auto end = text.find('\n', at);
        text.replace(at, end - at, k + list + ",");
        // The copy lives next to the original vessels it names.
        const fs::path study = m_dir / "huge.davit";
        for (const char* f : {"box_vessel.json", "box_wet.gdf"})
            fs::copy_file(fs::path(kData.toStdString()) / f, m_dir / f,
                          fs::copy_options::overwrite_existing);
        std::ofstream(study) << text;
        const Run r =
            runCli({QStringLiteral("run"), QString::fromStdString(study.string()),
                    QStringLiteral("--out"), QString::fromStdString((m_dir / "huge_out").string()),
                    QStringLiteral("--no-cache"), QStringLiteral("--no-plots")});
        const QString problem =
            check(1,
                  {QStringLiteral("huge.davit"), QStringLiteral("'") + key + QStringLiteral("'"),
                   QStringLiteral("too many values"), QStringLiteral("got 100001"),
                   QStringLiteral("at most 100000")},
                  {QStringLiteral("run huge.davit")}, r);
        QVERIFY2(problem.isEmpty(), qPrintable(problem));
    }

    /// A mesh file over the 256 MiB limit is refused from its size, before it is read: a
    /// sparse file of 300 MiB (no disk space used).
    void oversizedMeshIsRefusedUnread()
    {
        const fs::path big = m_dir / "big.stl";
        {
            std::ofstream(big) << "solid x\n";
        }
        fs::resize_file(big, 300ull * 1024 * 1024);
        const Run r = runCli(
            {QStringLiteral("mesh"), QStringLiteral("info"), QString::fromStdString(big.string())});
        const QString problem =
            check(1,
                  {QStringLiteral("big.stl"), QStringLiteral("too large"),
                   QStringLiteral("got 300 MiB"), QStringLiteral("at most 256 MiB")},
                  {QStringLiteral("mesh info big.stl")}, r);
        QVERIFY2(problem.isEmpty(), qPrintable(problem));
        fs::remove(big);
    }
};

QTEST_APPLESS_MAIN(TestCliInputs)
#include "test_cli_inputs.moc"
