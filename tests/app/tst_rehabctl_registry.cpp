// SPDX-License-Identifier: GPL-3.0-or-later
// rehabctl's command table: help at every level, errors, --version, the man pages and completion made from it, messages.
#include "../support/cli_harness.h"

#include <QDir>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QtTest>

#include <random>

using rehab::test::CliRun;
using rehab::test::runRehabctl;

namespace {
/// Every command a user can give (the device variants are one command each for help).
const QStringList Expected{"eenm design",        "eenm simulate",  "eenm margins", "eenm budget", "eenm robustness",     "eenm fatigue",        "eenm timing",         "eenm identify", "eenm stimulation", "eenm recruitment",
                           "control stability",  "control region",
                           "device push",        "device read",    "device ports",        "devsim pic18f4520",   "devsim wheelchair",
                           "report",             "wheelchair stability", "wheelchair region", "wheelchair identify", "wheelchair decode",
                           "wheelchair simulate", "wheelchair margins", "wheelchair budget"};

QString docsDir()
{
    return QDir(QStringLiteral(REHAB_BIN_DIR)).absoluteFilePath(QStringLiteral("../share"));
}

/// The option names of a command, from its help ("  --name VALUE" lines).
QStringList helpOptions(const QByteArray &help)
{
    QStringList names;
    static const QRegularExpression re(QStringLiteral("^  (?:-h, )?--([a-z0-9-]+)"), QRegularExpression::MultilineOption);
    for (auto it = re.globalMatch(QString::fromUtf8(help)); it.hasNext();) {
        const QString n = it.next().captured(1);
        if (!names.contains(n))
            names << n;
    }
    return names;
}

QStringList complete(const QStringList &words)
{
    QProcess bash;
    const QString script = QStringLiteral("source '%1'; COMP_WORDS=(%2); COMP_CWORD=%3; _rehabctl; printf '%s\\n' \"${COMPREPLY[@]}\"")
                               .arg(docsDir() + QStringLiteral("/bash-completion/completions/rehabctl"), words.join(QLatin1Char(' ')))
                               .arg(words.size() - 1);
    bash.start(QStringLiteral("bash"), {QStringLiteral("-c"), script});
    if (!bash.waitForFinished(10000))
        return {};
    return QString::fromUtf8(bash.readAllStandardOutput()).split(QLatin1Char('\n'), Qt::SkipEmptyParts);
}
} // namespace

class TstRehabctlRegistry : public QObject {
    Q_OBJECT
    QTemporaryDir m_dir;

private slots:
    void topHelpListsEveryCommand()
    {
        const CliRun r = runRehabctl({"--help"});
        QCOMPARE(r.exitCode, 0);
        QVERIFY(r.err.isEmpty());
        for (const QString &c : Expected) {
            const QStringList gc = c.split(QLatin1Char(' '));
            QVERIFY2(r.out.contains(("\n  " + gc[0] + " ").toUtf8()), qPrintable(c));
            if (gc.size() > 1)
                QVERIFY2(r.out.contains(("\n      " + gc[1] + " ").toUtf8()), qPrintable(c));
        }
        const CliRun list = runRehabctl({"--commands"});
        QCOMPARE(list.exitCode, 0);
        QStringList listed = QString::fromUtf8(list.out).split(QLatin1Char('\n'), Qt::SkipEmptyParts);
        listed.removeDuplicates();
        QCOMPARE(listed, Expected);
    }

    void commandHelp_data()
    {
        QTest::addColumn<QString>("command");
        for (const QString &c : Expected)
            QTest::newRow(qPrintable(c)) << c;
    }
    void commandHelp()
    {
        QFETCH(QString, command);
        for (const char *h : {"--help", "-h"}) {
            const CliRun r = runRehabctl(command.split(QLatin1Char(' ')) + QStringList{QString::fromLatin1(h)});
            QCOMPARE(r.exitCode, 0);
            QVERIFY2(r.err.isEmpty(), r.err.constData());
            QVERIFY2(r.out.startsWith(("usage: rehabctl " + command).toUtf8()), r.out.left(200).constData());
            QVERIFY(r.out.contains("\nExample:\n  rehabctl " + command.toUtf8()));
            // every value option tells its unit, default and range on the line after its help
            const QStringList lines = QString::fromUtf8(r.out).split(QLatin1Char('\n'));
            int valueOptions = 0;
            for (int i = 0; i < lines.size(); ++i) {
                static const QRegularExpression valueOption(QStringLiteral("^  --[a-z0-9-]+ \\S"));
                if (!valueOption.match(lines[i]).hasMatch())
                    continue;
                ++valueOptions;
                QVERIFY2(i + 2 < lines.size(), qPrintable(lines[i]));
                static const QRegularExpression facts(QStringLiteral("^      unit: [^;]+; default: [^;]+; range: .+$"));
                QVERIFY2(facts.match(lines[i + 2]).hasMatch(), qPrintable(lines[i] + QLatin1Char('\n') + lines[i + 2]));
            }
            QVERIFY(valueOptions > 0 || command == QLatin1String("device ports"));
        }
    }

    void groupHelp_data()
    {
        QTest::addColumn<QString>("group");
        QTest::addColumn<QStringList>("commands");
        QTest::newRow("eenm") << "eenm" << QStringList{"design", "simulate", "robustness", "fatigue", "timing", "identify"};
        QTest::newRow("control") << "control" << QStringList{"stability", "region"};
        QTest::newRow("device") << "device" << QStringList{"push --device pic18f4520", "push --device wheelchair", "read --device wheelchair", "ports"};
        QTest::newRow("devsim") << "devsim" << QStringList{"pic18f4520", "wheelchair"};
        QTest::newRow("wheelchair") << "wheelchair" << QStringList{"stability", "region", "identify", "decode", "simulate", "budget"};
    }
    void groupHelp()
    {
        QFETCH(QString, group);
        QFETCH(QStringList, commands);
        const CliRun r = runRehabctl({group, "--help"});
        QCOMPARE(r.exitCode, 0);
        QVERIFY(r.err.isEmpty());
        for (const QString &c : commands)
            QVERIFY2(r.out.contains(("\n  " + c + "\n").toUtf8()), qPrintable(c));
    }

    void version()
    {
        const CliRun r = runRehabctl({"--version"});
        QCOMPARE(r.exitCode, 0);
        QVERIFY(QRegularExpression(QStringLiteral("^rehabctl \\d+\\.\\d+")).match(QString::fromUtf8(r.out)).hasMatch());
    }

    void manPagesFromTheTable()
    {
        for (const char *page : {"rehabctl", "rehab-workbench"}) {
            const QString path = docsDir() + QStringLiteral("/man/man1/%1.1").arg(QLatin1String(page));
            QFile f(path);
            QVERIFY2(f.open(QIODevice::ReadOnly), qPrintable(path));
            const CliRun now = runRehabctl({"--man", QLatin1String(page)});
            QCOMPARE(now.exitCode, 0);
            QCOMPARE(f.readAll(), now.out); // made by the build from the same table: cannot drift
            QProcess man;
            QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
            env.insert(QStringLiteral("MANWIDTH"), QStringLiteral("80"));
            man.setProcessEnvironment(env);
            man.start(QStringLiteral("man"), {QStringLiteral("--warnings"), QStringLiteral("-l"), path});
            QVERIFY(man.waitForFinished(30000));
            QCOMPARE(man.exitCode(), 0);
            const QByteArray warnings = man.readAllStandardError();
            QVERIFY2(warnings.isEmpty(), warnings.constData());
            QVERIFY(man.readAllStandardOutput().contains(page == QByteArray("rehabctl") ? "EXIT STATUS" : "OPTIONS"));
        }
        QFile f(docsDir() + QStringLiteral("/man/man1/rehabctl.1"));
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QByteArray man = f.readAll();
        for (const QString &c : Expected)
            QVERIFY2(man.contains(".SS \"rehabctl " + QString(c).replace(QLatin1Char('-'), QStringLiteral("\\-")).toUtf8()), qPrintable(c));
    }

    void workbenchManPageHasItsOptions()
    {
        QProcess w;
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
        w.setProcessEnvironment(env);
        w.start(QStringLiteral(REHAB_BIN_DIR "/rehab-workbench"), {QStringLiteral("--help")});
        QVERIFY(w.waitForFinished(30000));
        QCOMPARE(w.exitCode(), 0);
        const QStringList options = helpOptions(w.readAllStandardOutput());
        QVERIFY(options.contains(QStringLiteral("lang")) && options.contains(QStringLiteral("patient")));
        QFile f(docsDir() + QStringLiteral("/man/man1/rehab-workbench.1"));
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QByteArray man = f.readAll();
        for (const QString &o : options)
            QVERIFY2(man.contains("\\-\\-" + QString(o).replace(QLatin1Char('-'), QStringLiteral("\\-")).toUtf8()), qPrintable(o));
    }

    void completionFromTheTable_data() { commandHelp_data(); }
    void completionFromTheTable()
    {
        QFETCH(QString, command);
        const QStringList gc = command.split(QLatin1Char(' '));
        const CliRun now = runRehabctl({"--completion", "bash"});
        QFile f(docsDir() + QStringLiteral("/bash-completion/completions/rehabctl"));
        QVERIFY(f.open(QIODevice::ReadOnly));
        QCOMPARE(f.readAll(), now.out);
        QVERIFY(complete({"rehabctl", "''"}).contains(gc[0]));
        if (gc.size() > 1)
            QVERIFY2(complete({"rehabctl", gc[0], "''"}).contains(gc[1]), qPrintable(command));
        const CliRun help = runRehabctl(gc + QStringList{"--help"});
        const QStringList offered = complete(QStringList{"rehabctl"} + gc + QStringList{"--"});
        for (const QString &o : helpOptions(help.out))
            QVERIFY2(offered.contains(QStringLiteral("--") + o), qPrintable(command + QStringLiteral(": --") + o));
    }

    void usageErrorsNameTheFieldAndRange_data()
    {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<QStringList>("words");
        QTest::addColumn<QString>("notWord");
        QTest::newRow("beta range in N.s") << QStringList{"eenm", "robustness", "--preset", "avg", "--beta-range", "abc"}
                                           << QStringList{"--beta-range", "in N.s", "LO < HI"} << "volts";
        QTest::newRow("wn range in rad/s") << QStringList{"eenm", "robustness", "--preset", "avg", "--wn-range", "9:3"}
                                           << QStringList{"--wn-range", "in rad/s"} << "volts";
        QTest::newRow("xi range has no unit") << QStringList{"eenm", "robustness", "--preset", "avg", "--xi-range", "1"}
                                              << QStringList{"--xi-range", "LO:HI with"} << "volts";
        QTest::newRow("timing jitter in s") << QStringList{"eenm", "timing", "--preset", "avg", "--jitter-s", "0.5"}
                                            << QStringList{"--jitter-s", "in seconds", "0 <= LO <= HI"} << "volts";
        QTest::newRow("timing jitter across a period") << QStringList{"eenm", "timing", "--preset", "avg", "--jitter-s", "0.0005:0.0015"}
                                                       << QStringList{"--jitter-s", "within one sampling period", "0.001"} << "volts";
        QTest::newRow("timing sweep end in s") << QStringList{"eenm", "timing", "--preset", "avg", "--max-delay-s", "1"}
                                               << QStringList{"--max-delay-s", "10 sampling periods", "0.01 s"} << "volts";
        QTest::newRow("timing points") << QStringList{"eenm", "timing", "--preset", "avg", "--points", "1"}
                                       << QStringList{"--points", "2 to 201"} << "volts";
        QTest::newRow("adc range in V") << QStringList{"eenm", "simulate", "--preset", "avg", "--adc-range", "1:0"}
                                        << QStringList{"--adc-range", "in V", "-0.1:1.1"} << "volts";
        QTest::newRow("unknown device") << QStringList{"device", "push", "--device", "toaster", "--port", "/dev/null"}
                                        << QStringList{"--device", "toaster", "pic18f4520 or wheelchair"} << "Unknown";
        QTest::newRow("unknown group command") << QStringList{"wheelchair", "fly"} << QStringList{"fly", "stability"} << "usage";
    }
    void usageErrorsNameTheFieldAndRange()
    {
        QFETCH(QStringList, args);
        QFETCH(QStringList, words);
        QFETCH(QString, notWord);
        const CliRun r = runRehabctl(args);
        QCOMPARE(r.exitCode, 2);
        QVERIFY(r.out.isEmpty());
        QCOMPARE(r.err.count('\n'), 1);
        for (const QString &w : words)
            QVERIFY2(r.err.contains(w.toUtf8()), r.err.constData());
        QVERIFY2(!r.err.contains(notWord.toUtf8()), r.err.constData());
    }

    void averagePatientIsSaid()
    {
        const CliRun bare = runRehabctl({"eenm", "design"});
        QCOMPARE(bare.exitCode, 0);
        QVERIFY2(bare.err.contains("using the average patient"), bare.err.constData());
        const CliRun chosen = runRehabctl({"eenm", "design", "--preset", "avg"});
        QCOMPARE(chosen.exitCode, 0);
        QVERIFY2(chosen.err.isEmpty(), chosen.err.constData());
        QCOMPARE(chosen.out, bare.out);
    }

    void reportRefusesAnotherSuffixAndIsQuiet()
    {
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.remove(QStringLiteral("XDG_RUNTIME_DIR"));
        env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
        const QString txt = m_dir.filePath(QStringLiteral("r.txt"));
        const CliRun wrong = runRehabctl({"report", "--preset", "avg", "--out", txt}, 60000, env);
        QCOMPARE(wrong.exitCode, 2);
        QVERIFY2(wrong.err.contains("--out") && wrong.err.contains(".pdf"), wrong.err.constData());
        QVERIFY(!QFileInfo::exists(txt));
        const QString pdf = m_dir.filePath(QStringLiteral("r.PDF"));
        const CliRun right = runRehabctl({"report", "--preset", "avg", "--out", pdf, "--lang", "en"}, 120000, env);
        QCOMPARE(right.exitCode, 0);
        QVERIFY2(right.err.isEmpty(), right.err.constData()); // no "QStandardPaths: XDG_RUNTIME_DIR not set"
        QFile f(pdf);
        QVERIFY(f.open(QIODevice::ReadOnly));
        QVERIFY(f.read(5) == "%PDF-");
    }

    void wheelchairIdentifyRefusesAPoorFit()
    {
        const QString path = m_dir.filePath(QStringLiteral("noise.csv"));
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly));
        std::mt19937 rng(7);
        std::uniform_real_distribution<double> u(-1.0, 1.0);
        f.write("t,u,w\n");
        for (int i = 0; i < 4000; ++i)
            f.write(QByteArray::number(i * 0.001) + ',' + QByteArray::number(u(rng)) + ',' + QByteArray::number(u(rng)) + '\n');
        f.close();
        for (const bool json : {false, true}) {
            QStringList args{"wheelchair", "identify", "--csv", path};
            if (json)
                args << "--json";
            const CliRun r = runRehabctl(args);
            QCOMPARE(r.exitCode, 1);
            QVERIFY2(r.err.contains("rehabctl: the fit is poor (NRMSE"), r.err.constData());
            QVERIFY2(r.err.contains("above 20 %"), r.err.constData());
        }
    }
};

QTEST_MAIN(TstRehabctlRegistry)
#include "tst_rehabctl_registry.moc"
