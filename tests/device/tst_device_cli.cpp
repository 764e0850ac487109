// SPDX-License-Identifier: GPL-3.0-or-later
// End to end through the command line: `rehabctl devsim pic18f4520` and `rehabctl device push|read`.
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include "../support/cli_harness.h"

#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

#include <csignal>

namespace {
using Run = rehab::test::CliRun;
using rehab::test::Background;
using rehab::test::Devsim;
using rehab::test::runRehabctl;

const QByteArray ResetRequest = "set SW1 to normal and reset the board within";
const QStringList FastBoard{"--time-scale", "0.2", "--boot-on-open", "--power-up-delay-ms", "100"};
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
            const Run push = runRehabctl({"device", "push", "--port", link, "--preset", "p4", "--json", "--time-scale", "0.2",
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
        const Run read = runRehabctl({"device", "read", "--port", link, "--json", "--wait", "5"});
        QVERIFY2(read.exitCode == 0, read.out.constData());
        const QJsonObject fields = read.json().value(QStringLiteral("fields")).toObject();
        QCOMPARE(fields.value(QStringLiteral("Kd")).toObject().value(QStringLiteral("value")).toString(), QStringLiteral("1.6860e-004"));
        // The N field is "N"; the firmware's own label for it ("Y = 10000") is kept apart.
        const QJsonObject n = fields.value(QStringLiteral("N")).toObject();
        QCOMPARE(n.value(QStringLiteral("label")).toString(), QStringLiteral("N"));
        QCOMPARE(n.value(QStringLiteral("firmwareLabel")).toString(), QStringLiteral("Y"));
        QCOMPARE(n.value(QStringLiteral("value")).toString(), QStringLiteral("10000"));
        QCOMPARE(fields.value(QStringLiteral("Y")).toObject().value(QStringLiteral("label")).toString(), QStringLiteral("Y"));
        QCOMPARE(fields.value(QStringLiteral("T0CON")).toObject().value(QStringLiteral("label")).toString(), QStringLiteral("T0CON"));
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
        const Run first = runRehabctl(QStringList{"device", "push", "--port", link, "--preset", "p4"} + common);
        QVERIFY2(first.exitCode == 0, first.out.constData());
        const Run second = runRehabctl(QStringList{"device", "push", "--port", link, "--preset", "p1"} + common);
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

    void corruptSaysWhatHappenedAndReadsBack()
    {
        // corrupt:3 flips the lowest bit of TS's 4th character: '0' is stored and echoed as '1'.
        const QString link = m_dir.filePath(QStringLiteral("pic-b"));
        const QString eeprom = m_dir.filePath(QStringLiteral("b.eeprom"));
        Devsim sim;
        QVERIFY(sim.start(QStringList{"--link", link, "--eeprom", eeprom, "--mode", "config", "--fault", "corrupt:3"} + FastBoard, link));
        Background push({"device", "push", "--port", link, "--kp", "4.7605e-3", "--ki", "5.0198e-2", "--kd", "2.3969e-4", "--json",
                         "--time-scale", "0.2", "--readback-wait", "30", "--audit-log", m_dir.filePath(QStringLiteral("b.jsonl"))});
        QTRY_VERIFY_WITH_TIMEOUT(push.errContains(ResetRequest), 20000);
        // The user resets the board with SW1 at normal (a new virtual board on the same EEPROM, as the reset of
        // branch virtual-devices is not there yet).
        sim.stop();
        Devsim normal;
        QVERIFY(normal.start(QStringList{"--link", link, "--eeprom", eeprom, "--once"} + FastBoard, link));
        QCOMPARE(push.finish(), 1);
        const QJsonObject o = push.json();
        QCOMPARE(o.value(QStringLiteral("result")).toString(), QStringLiteral("failed"));
        const QString error = o.value(QStringLiteral("error")).toString();
        QVERIFY2(error.contains(QLatin1String("Echo mismatch at TS character 4 of 11: sent '0', the board echoed '1', which "
                                              "is what it stored in EEPROM")),
                 qPrintable(error));
        const QString state = o.value(QStringLiteral("boardState")).toString();
        QVERIFY2(state.contains(QLatin1String("TS is partly written (3 of 11 characters confirmed, then character 4 stored "
                                              "as '1' instead of '0'")),
                 qPrintable(state));
        QVERIFY2(!state.contains(QLatin1String("without its echo")), qPrintable(state)); // its echo came back
        QCOMPARE(o.value(QStringLiteral("sent")).toObject().value(QStringLiteral("Kp")).toString(), QStringLiteral("4.7605e-003"));

        const QJsonObject back = o.value(QStringLiteral("readBack")).toObject();
        QVERIFY2(back.value(QStringLiteral("ok")).toBool(), qPrintable(back.value(QStringLiteral("error")).toString()));
        const QJsonObject held = back.value(QStringLiteral("fields")).toObject();
        const QJsonObject ts = held.value(QStringLiteral("TS")).toObject();
        QVERIFY(ts.value(QStringLiteral("stored")).toBool());
        QVERIFY(!ts.value(QStringLiteral("asSent")).toBool());
        QVERIFY2(ts.value(QStringLiteral("holds")).toString().startsWith(QLatin1String("1.01")),
                 qPrintable(ts.value(QStringLiteral("holds")).toString()));
        const QJsonObject kp = held.value(QStringLiteral("Kp")).toObject();
        QVERIFY(!kp.value(QStringLiteral("stored")).toBool()); // never reached: the firmware's default
        QCOMPARE(kp.value(QStringLiteral("holds")).toString(), QStringLiteral("6.3668e-003"));
        QCOMPARE(kp.value(QStringLiteral("sent")).toString(), QStringLiteral("4.7605e-003"));
        QCOMPARE(held.size(), 7);
    }

    void disconnectReadsBackFieldByField()
    {
        // disconnect:20 stores Kp's 10th character, then the link disappears (the cable pulled).
        const QString link = m_dir.filePath(QStringLiteral("pic-c"));
        const QString eeprom = m_dir.filePath(QStringLiteral("c.eeprom"));
        Devsim sim;
        QVERIFY(sim.start(QStringList{"--link", link, "--eeprom", eeprom, "--mode", "config", "--fault", "disconnect:20"} + FastBoard, link));
        Background push({"device", "push", "--port", link, "--kp", "4.7605e-3", "--ki", "5.0198e-2", "--kd", "2.3969e-4",
                         "--time-scale", "0.2", "--readback-wait", "30", "--audit-log", m_dir.filePath(QStringLiteral("c.jsonl"))});
        QTRY_VERIFY_WITH_TIMEOUT(push.errContains(ResetRequest), 20000);
        QVERIFY2(push.err.contains("The connection to the board was lost"), push.err.constData());
        sim.stop();
        Devsim normal;
        QVERIFY(normal.start(QStringList{"--link", link, "--eeprom", eeprom, "--once"} + FastBoard, link));
        QCOMPARE(push.finish(), 1);
        const QString out = QString::fromUtf8(push.out);
        QVERIFY2(out.contains(QLatin1String("The board now holds (its boot readout), field by field:")), push.out.constData());
        const auto line = [&out](const char *field) {
            for (const QString &l : out.split(QLatin1Char('\n')))
                if (l.trimmed().startsWith(QLatin1String(field) + QLatin1Char(' ')))
                    return l;
            return QString();
        };
        QVERIFY2(line("TS").contains(QLatin1String("sent 1.0000e-003")) && line("TS").contains(QLatin1String("holds 1.0000e-003"))
                     && line("TS").endsWith(QLatin1String("as sent")),
                 qPrintable(line("TS")));
        QVERIFY2(line("Kp").contains(QLatin1String("holds 4.7605e-00")) && line("Kp").endsWith(QLatin1String("DIFFERENT")),
                 qPrintable(line("Kp")));
        QVERIFY2(line("Ki").contains(QLatin1String("NOT STORED")) && line("Ki").contains(QLatin1String("holds 7.4033e-002")),
                 qPrintable(line("Ki")));
        QVERIFY2(line("T0CON").contains(QLatin1String("NOT STORED")), qPrintable(line("T0CON")));
        QVERIFY(!out.contains(QLatin1String("connection to the board was lost"))); // errors go to stderr
    }

    void readBackGivesUpWhenNobodyResets()
    {
        // stop:14: the board hangs at Kp's 4th character; nobody resets it within --readback-wait.
        const QString link = m_dir.filePath(QStringLiteral("pic-d"));
        Devsim sim;
        QVERIFY(sim.start(QStringList{"--link", link, "--eeprom", m_dir.filePath(QStringLiteral("d.eeprom")), "--mode", "config",
                                      "--fault", "stop:14"}
                              + FastBoard,
                          link));
        const Run push = runRehabctl({"device", "push", "--port", link, "--kp", "4.7605e-3", "--ki", "5.0198e-2", "--kd", "2.3969e-4",
                              "--json", "--time-scale", "0.2", "--readback-wait", "1.5", "--audit-log",
                              m_dir.filePath(QStringLiteral("d.jsonl"))});
        QCOMPARE(push.exitCode, 1);
        QVERIFY2(push.json().value(QStringLiteral("error")).toString().contains(QLatin1String("No echo for Kp character 4 of 11")),
                 push.out.constData());
        const QJsonObject back = push.json().value(QStringLiteral("readBack")).toObject();
        QCOMPARE(back.value(QStringLiteral("ok")).toBool(true), false);
        QVERIFY2(back.value(QStringLiteral("error")).toString().contains(QLatin1String("What the board holds is not known")),
                 push.out.constData());
        QVERIFY(push.err.contains(ResetRequest));
    }

    void refusedBeforeSending_data()
    {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<QStringList>("mentions");
        const QStringList gains{"--kp", "3.1725e-3", "--ki", "3.5784e-2"};
        // The two commands.
        QTest::newRow("1e300, 1e-300, 3") << QStringList{"--kp", "1e300", "--ki", "1e-300", "--kd", "3"}
                                          << QStringList{"Kp = 1e+300", "32-bit float", "0 or 1.1755e-38 .. 3.4028e+38"};
        QTest::newRow("dry-run Kp 99999999999") << QStringList{"--dry-run", "--kp", "99999999999", "--ki", "1e-2", "--kd", "1e-4"}
                                                << QStringList{"Kp = 1e+11", "range of the design", "0 .. 2."};
        QTest::newRow("Ki 1e-300") << QStringList{"--kp", "1e-3", "--ki", "1e-300", "--kd", "1e-4"}
                                   << QStringList{"Ki = 1e-300", "0 or 1.1755e-38 .. 3.4028e+38"};
        QTest::newRow("Kd 3") << (gains + QStringList{"--kd", "3"}) << QStringList{"Kd = 3", "0 .. 0.1 s"};
        QTest::newRow("Y 1.5") << (gains + QStringList{"--kd", "1.686e-4", "--y", "1.5"}) << QStringList{"Y = 1.5", "0 .. 1.0992 V"};
        QTest::newRow("TS 50 us") << (gains + QStringList{"--kd", "1.686e-4", "--ts", "5e-5"})
                                  << QStringList{"TS = 5e-05", "0.0001 .. 1.6777 s"};
        QTest::newRow("N for 2 ms") << (gains + QStringList{"--kd", "1.686e-4", "--increments", "20000", "--t0con", "08", "--dry-run"})
                                    << QStringList{"N = 20000 with T0CON 08", "use N = 10000 and T0CON 08"};
        QTest::newRow("Ki TS underflows") << QStringList{"--kp", "1e-3", "--ki", "1e-35", "--kd", "1e-4", "--dry-run"}
                                          << QStringList{"Ki TS = 0", "accepted Ki = 0 or 1.1755e-35 .. 20"};
    }
    void refusedBeforeSending()
    {
        QFETCH(QStringList, args);
        QFETCH(QStringList, mentions);
        const Run push = runRehabctl(QStringList{"device", "push", "--port", m_dir.filePath(QStringLiteral("nothing-here"))} + args);
        QCOMPARE(push.exitCode, 2);
        const QString err = QString::fromUtf8(push.err);
        for (const QString &m : mentions)
            QVERIFY2(err.contains(m), qPrintable(QStringLiteral("\"%1\" not in: %2").arg(m, err)));
        QVERIFY2(err.contains(QLatin1String("Nothing was sent")), qPrintable(err));
        QCOMPARE(push.err.count('\n'), 1); // one line
        QVERIFY2(push.out.isEmpty(), push.out.constData());
    }

    void acceptedDryRun()
    {
        const Run push = runRehabctl({"device", "push", "--dry-run", "--kp", "2", "--ki", "20", "--kd", "0.1", "--y", "1.0992"});
        QVERIFY2(push.exitCode == 0, push.err.constData());
        QVERIFY2(push.out.contains("Kp = 2.0000e-000, Ki = 2.0000e+001, Kd = 1.0000e-001, Y = 1.0992e-000"), push.out.constData());
    }

    void portThatDoesNotExist_data()
    {
        QTest::addColumn<QStringList>("args");
        QTest::newRow("push") << QStringList{"push", "--kp", "1e-3", "--ki", "1e-2", "--kd", "1e-4"};
        QTest::newRow("push --json") << QStringList{"push", "--kp", "1e-3", "--ki", "1e-2", "--kd", "1e-4", "--json"};
        QTest::newRow("read") << QStringList{"read", "--wait", "1"};
        QTest::newRow("read --json") << QStringList{"read", "--wait", "1", "--json"};
    }
    void portThatDoesNotExist()
    {
        QFETCH(QStringList, args);
        const QString port = m_dir.filePath(QStringLiteral("no-such-dir/ttyXYZ"));
        const Run r = runRehabctl(QStringList{"device"} + args + QStringList{"--port", port});
        QCOMPARE(r.exitCode, 1);
        const QString expected = QStringLiteral("Cannot open %1: no such port. Check the cable and the port name (rehabctl "
                                                "device ports, or ls /dev/ttyUSB*).")
                                     .arg(port);
        const bool json = args.contains(QLatin1String("--json"));
        const QString where = json ? r.json().value(QStringLiteral("error")).toString() : QString::fromUtf8(r.err);
        QVERIFY2(where.contains(expected), qPrintable(where));
        const QString all = QString::fromUtf8(r.out + r.err);
        QVERIFY2(!all.contains(QLatin1String("connection to the board was lost")), qPrintable(all));
        QVERIFY2(!all.contains(QLatin1String("..")), qPrintable(all));
        QVERIFY2(!all.contains(QLatin1String("uses it")), qPrintable(all));
        if (!json)
            QVERIFY2(!r.out.contains("Cannot open"), r.out.constData()); // errors on stderr only
    }

    void portsListsWhatExists()
    {
        const Run r = runRehabctl({"device", "ports", "--json"});
        QCOMPARE(r.exitCode, 0);
        QVERIFY(r.json().value(QStringLiteral("ports")).isArray());
        for (const QJsonValue &v : r.json().value(QStringLiteral("ports")).toArray())
            QVERIFY(QFileInfo::exists(v.toObject().value(QStringLiteral("port")).toString()));
    }

    void negativeGainRefusedBeforeSending()
    {
        const Run push = runRehabctl({"device", "push", "--port", m_dir.filePath(QStringLiteral("nothing-here")), "--kp", "-1e-3", "--ki",
                              "1e-2", "--kd", "1e-4"});
        QCOMPARE(push.exitCode, 2);
        QVERIFY2(push.err.contains("negative") && push.err.contains("Nothing was sent"), push.err.constData());
    }

    void badFaultIsAUsageError()
    {
        const Run r = runRehabctl({"devsim", "pic18f4520", "--link", m_dir.filePath(QStringLiteral("x")), "--eeprom",
                           m_dir.filePath(QStringLiteral("x.eeprom")), "--fault", "melt:3"});
        QCOMPARE(r.exitCode, 2);
        QVERIFY(r.err.contains("drop:N"));
    }
};

QTEST_GUILESS_MAIN(TstDeviceCli)
#include "tst_device_cli.moc"
