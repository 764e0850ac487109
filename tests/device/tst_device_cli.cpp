// SPDX-License-Identifier: GPL-3.0-or-later
// End to end through the command line: `rehabctl devsim pic18f4520` and `rehabctl device push|read`.
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

#include <csignal>

namespace {
const QString Rehabctl = QStringLiteral(REHAB_BIN_DIR "/rehabctl");

struct Run {
    int exitCode = -1;
    QByteArray out, err;
    QJsonObject json() const { return QJsonDocument::fromJson(out).object(); }
};

Run run(const QStringList &args, int timeoutMs = 30000)
{
    QProcess p;
    p.start(Rehabctl, args);
    Run r;
    if (!p.waitForFinished(timeoutMs)) {
        p.kill();
        p.waitForFinished();
    }
    r.exitCode = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
    r.out = p.readAllStandardOutput();
    r.err = p.readAllStandardError();
    return r;
}

/// A devsim process; the link exists once it has printed its first line.
struct Devsim {
    QProcess p;
    bool start(const QStringList &args, const QString &link)
    {
        p.start(Rehabctl, QStringList{QStringLiteral("devsim"), QStringLiteral("pic18f4520")} + args);
        if (!p.waitForStarted(5000))
            return false;
        for (int i = 0; i < 100 && !QFileInfo(link).isSymLink(); ++i)
            QTest::qWait(20);
        return QFileInfo(link).isSymLink();
    }
    ~Devsim()
    {
        if (p.state() != QProcess::NotRunning) {
            p.terminate();
            if (!p.waitForFinished(3000))
                p.kill();
            p.waitForFinished();
        }
    }
};
} // namespace

class TstDeviceCli : public QObject {
    Q_OBJECT
    QTemporaryDir m_dir;

private slots:
    void pushVerifiedThenRead()
    {
        const QString link = m_dir.filePath(QStringLiteral("pic-a"));
        const QString eeprom = m_dir.filePath(QStringLiteral("a.eeprom"));
        const QString audit = m_dir.filePath(QStringLiteral("audit.jsonl"));
        {
            Devsim sim;
            QVERIFY(sim.start({"--link", link, "--eeprom", eeprom, "--mode", "config", "--time-scale", "0.2", "--boot-on-open",
                               "--power-up-delay-ms", "100", "--once"},
                              link));
            const Run push = run({"device", "push", "--port", link, "--preset", "p4", "--json", "--time-scale", "0.2",
                                  "--audit-log", audit});
            QVERIFY2(push.exitCode == 0, push.out.constData());
            const QJsonObject o = push.json();
            QCOMPARE(o.value(QStringLiteral("result")).toString(), QStringLiteral("verified"));
            QVERIFY(o.value(QStringLiteral("verified")).toBool());
            QCOMPARE(o.value(QStringLiteral("sent")).toObject().value(QStringLiteral("T0CON")).toString(), QStringLiteral("08"));
            QCOMPARE(o.value(QStringLiteral("patient")).toString(), QStringLiteral("p4"));
            QVERIFY(sim.p.waitForFinished(5000)); // --once: it exits after the readout
            QCOMPARE(sim.p.exitCode(), 0);
        }
        QFile log(audit);
        QVERIFY(log.open(QIODevice::ReadOnly));
        const QJsonObject entry = QJsonDocument::fromJson(log.readLine()).object();
        QCOMPARE(entry.value(QStringLiteral("result")).toString(), QStringLiteral("verified"));
        QCOMPARE(entry.value(QStringLiteral("port")).toString(), link);

        Devsim sim;
        QVERIFY(sim.start({"--link", link, "--eeprom", eeprom, "--time-scale", "0.2", "--boot-on-open", "--power-up-delay-ms", "100"}, link));
        const Run read = run({"device", "read", "--port", link, "--json", "--wait", "5"});
        QVERIFY2(read.exitCode == 0, read.out.constData());
        const QJsonObject fields = read.json().value(QStringLiteral("fields")).toObject();
        QCOMPARE(fields.value(QStringLiteral("Kd")).toObject().value(QStringLiteral("value")).toString(), QStringLiteral("1.6860e-004"));
        QCOMPARE(fields.value(QStringLiteral("N")).toObject().value(QStringLiteral("label")).toString(), QStringLiteral("Y"));
    }

    // The board's reset button: with --reset-on-open every new open of the link is a power-up, so a second push and
    // a read work on the same devsim (before, the second push waited 60 s for a prompt that never came); SIGUSR1
    // presses the button too.
    void secondPushOnTheSameDevsim()
    {
        const QString link = m_dir.filePath(QStringLiteral("pic-r"));
        const QString eeprom = m_dir.filePath(QStringLiteral("r.eeprom"));
        Devsim sim;
        QVERIFY(sim.start({"--link", link, "--eeprom", eeprom, "--mode", "config", "--time-scale", "0.2", "--reset-on-open",
                           "--power-up-delay-ms", "100"},
                          link));
        const QStringList common{"--json", "--time-scale", "0.2", "--wait", "10", "--audit-log", m_dir.filePath(QStringLiteral("r.jsonl"))};
        const Run first = run(QStringList{"device", "push", "--port", link, "--preset", "p4"} + common);
        QVERIFY2(first.exitCode == 0, first.out.constData());
        const Run second = run(QStringList{"device", "push", "--port", link, "--preset", "p1"} + common);
        QVERIFY2(second.exitCode == 0, second.out.constData());
        QCOMPARE(second.json().value(QStringLiteral("result")).toString(), QStringLiteral("verified"));
        QCOMPARE(second.json().value(QStringLiteral("patient")).toString(), QStringLiteral("p1"));
        QByteArray out;
        QTRY_VERIFY_WITH_TIMEOUT((out += sim.p.readAllStandardOutput()).contains("[board] a client opened the link: reset"), 3000);
    }

    void sigusr1ResetsTheBoard()
    {
        const QString link = m_dir.filePath(QStringLiteral("pic-u"));
        Devsim sim;
        QVERIFY(sim.start({"--link", link, "--eeprom", m_dir.filePath(QStringLiteral("u.eeprom")), "--time-scale", "0.2",
                           "--power-up-delay-ms", "0"},
                          link));
        QByteArray out;
        QTRY_VERIFY_WITH_TIMEOUT((out += sim.p.readAllStandardOutput()).contains("kill -USR1"), 5000);
        QTRY_VERIFY_WITH_TIMEOUT((out += sim.p.readAllStandardOutput()).contains("powered up"), 5000);
        ::kill(pid_t(sim.p.processId()), SIGUSR1);
        QTRY_VERIFY_WITH_TIMEOUT((out += sim.p.readAllStandardOutput()).contains("[board] reset"), 5000);
        QTRY_VERIFY_WITH_TIMEOUT((out += sim.p.readAllStandardOutput()).count("powered up") >= 2, 5000);
    }

    void faultExitsNonZero()
    {
        const QString link = m_dir.filePath(QStringLiteral("pic-b"));
        Devsim sim;
        QVERIFY(sim.start({"--link", link, "--eeprom", m_dir.filePath(QStringLiteral("b.eeprom")), "--mode", "config",
                           "--time-scale", "0.2", "--boot-on-open", "--power-up-delay-ms", "100", "--fault", "corrupt:3"},
                          link));
        const Run push = run({"device", "push", "--port", link, "--kp", "4.7605e-3", "--ki", "5.0198e-2", "--kd", "2.3969e-4",
                              "--json", "--time-scale", "0.2", "--audit-log", m_dir.filePath(QStringLiteral("b.jsonl"))});
        QCOMPARE(push.exitCode, 1);
        const QJsonObject o = push.json();
        QCOMPARE(o.value(QStringLiteral("result")).toString(), QStringLiteral("failed"));
        QVERIFY(o.value(QStringLiteral("error")).toString().contains(QLatin1String("Echo mismatch at TS character 4")));
        QVERIFY(o.value(QStringLiteral("boardState")).toString().contains(QLatin1String("PARTIAL")));
        QCOMPARE(o.value(QStringLiteral("sent")).toObject().value(QStringLiteral("Kp")).toString(), QStringLiteral("4.7605e-003"));
    }

    void negativeGainRefusedBeforeSending()
    {
        const Run push = run({"device", "push", "--port", m_dir.filePath(QStringLiteral("nothing-here")), "--kp", "-1e-3", "--ki",
                              "1e-2", "--kd", "1e-4"});
        QCOMPARE(push.exitCode, 2);
        QVERIFY2(push.err.contains("negative") && push.err.contains("Nothing was sent"), push.err.constData());
    }

    void badFaultIsAUsageError()
    {
        const Run r = run({"devsim", "pic18f4520", "--link", m_dir.filePath(QStringLiteral("x")), "--eeprom",
                           m_dir.filePath(QStringLiteral("x.eeprom")), "--fault", "melt:3"});
        QCOMPARE(r.exitCode, 2);
        QVERIFY(r.err.contains("drop:N"));
    }
};

QTEST_GUILESS_MAIN(TstDeviceCli)
#include "tst_device_cli.moc"
