// SPDX-License-Identifier: GPL-3.0-or-later
// End to end through the command line: `rehabctl devsim wheelchair`, `rehabctl device push|read --device wheelchair`.
#include "../support/cli_harness.h"
#include "core/device/dsp_protocol.h"
#include "core/io/chair_file.h"

#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

using namespace rehab::device::dsp;

namespace {
using Run = rehab::test::CliRun;
using rehab::test::runRehabctl;

/// The virtual chair on LINK: `rehabctl devsim wheelchair --link LINK ARGS...`.
struct ChairSim : rehab::test::Devsim {
    ChairSim()
        : Devsim(QStringLiteral("wheelchair"))
    {
    }
    bool start(const QStringList &args, const QString &link) { return Devsim::start(QStringList{QStringLiteral("--link"), link} + args, link); }
};
} // namespace

class TstWheelchairCli : public QObject {
    Q_OBJECT
    QTemporaryDir m_dir;

private slots:
    void pushCommitRestartRead()
    {
        const QString link = m_dir.filePath(QStringLiteral("chair"));
        const QString flash = m_dir.filePath(QStringLiteral("flash.bin"));
        const QString config = m_dir.filePath(QStringLiteral("chair.json"));
        rehab::io::ChairConfig c;
        c.name = QStringLiteral("CLI chair");
        c.values[0] = double(0.19f);  // wheel radius
        c.values[2] = double(25.0f);  // gear ratio
        c.values[3] = double(0.125f); // left Kp
        QVERIFY(!rehab::io::writeChairFile(config, c));
        {
            ChairSim sim;
            QVERIFY(sim.start({QStringLiteral("--flash"), flash}, link));
            const Run push = runRehabctl({QStringLiteral("device"), QStringLiteral("push"), QStringLiteral("--port"), link,
                                  QStringLiteral("--device"), QStringLiteral("wheelchair"), QStringLiteral("--config"), config,
                                  QStringLiteral("--json")});
            QVERIFY2(push.exitCode == 0, push.out.constData());
            QVERIFY(push.json().value(QStringLiteral("verified")).toBool());
            qInfo("rehabctl device push: %g ms", push.json().value(QStringLiteral("elapsedMs")).toDouble());
            QVERIFY(sim.stop());
        }
        ChairSim again;
        QVERIFY(again.start({QStringLiteral("--flash"), flash}, link));
        const Run read = runRehabctl({QStringLiteral("device"), QStringLiteral("read"), QStringLiteral("--port"), link, QStringLiteral("--device"),
                              QStringLiteral("wheelchair"), QStringLiteral("--json")});
        QVERIFY2(read.exitCode == 0, read.out.constData());
        const QJsonObject o = read.json();
        const QJsonObject params = o.value(QStringLiteral("parameters")).toObject();
        for (std::size_t i = 0; i < paramTable().size(); ++i)
            QCOMPARE(params.value(QLatin1String(paramTable()[i].key)).toDouble(), c.values[i]);
        QCOMPARE(o.value(QStringLiteral("flashHash")).toString(),
                 QStringLiteral("%1").arg(paramSetHash(c.values), 8, 16, QLatin1Char('0')));
        QVERIFY(!o.value(QStringLiteral("uncommitted")).toBool());
    }

    /// A chair file with two profiles, the active one far from the defaults: the push carries the active profile's
    /// values (ids 14-31 as the profile sets them), verified end to end; a 1.0 chair refuses the 2.0 host in words.
    void pushCarriesTheActiveProfile()
    {
        const QString link = m_dir.filePath(QStringLiteral("chair-profile"));
        const QString flash = m_dir.filePath(QStringLiteral("flash-profile.bin"));
        const QString config = m_dir.filePath(QStringLiteral("chair-profile.json"));
        rehab::wheelchair::ChairSetup s = rehab::wheelchair::defaultChairSetup();
        rehab::wheelchair::DrivingProfile p = rehab::wheelchair::defaultDrivingProfile();
        p.name = QStringLiteral("Outdoor");
        p.maxForwardSpeedMS = 0.45;
        p.accelerationMS2 = 0.3;
        p.decelerationMS2 = 0.35;
        p.tremorDampingPercent = 25.0;
        p.pressure.softThresholdHpa = 5.0;
        p.pressure.hardThresholdHpa = 10.0;
        p.turnWhileMoving = true;
        s.profiles.profiles.push_back(p);
        QVERIFY(rehab::wheelchair::selectProfile(s, 1));
        QVERIFY(!rehab::io::writeChairFile(config, rehab::io::chairConfigOf(s)));
        // The same profile with a braking limit it does not meet (it stops after about 0.3 m from 0.45 m/s).
        const QString overLimit = m_dir.filePath(QStringLiteral("chair-over-limit.json"));
        s.profiles.activeProfile().brakingLimitM = 0.1;
        QVERIFY(!rehab::io::writeChairFile(overLimit, rehab::io::chairConfigOf(s)));
        {
            ChairSim sim;
            QVERIFY(sim.start({QStringLiteral("--flash"), flash}, link));
            const Run refusedOverLimit = runRehabctl({QStringLiteral("device"), QStringLiteral("push"), QStringLiteral("--port"), link,
                                                      QStringLiteral("--device"), QStringLiteral("wheelchair"),
                                                      QStringLiteral("--config"), overLimit});
            QCOMPARE(refusedOverLimit.exitCode, 2);
            QVERIFY2(refusedOverLimit.err.contains("more than its braking limit of 0.10 m"), refusedOverLimit.err.constData());
            QVERIFY2(refusedOverLimit.err.contains("Nothing was sent") && refusedOverLimit.err.contains("--accept-over-braking-limit"),
                     refusedOverLimit.err.constData());
            const Run before = runRehabctl({QStringLiteral("device"), QStringLiteral("read"), QStringLiteral("--port"), link,
                                            QStringLiteral("--device"), QStringLiteral("wheelchair"), QStringLiteral("--json")});
            QCOMPARE(before.json().value(QStringLiteral("parameters")).toObject().value(QStringLiteral("cruise_speed_m_s")).toDouble(),
                     double(0.6f)); // the chair's defaults: nothing written
            const Run push = runRehabctl({QStringLiteral("device"), QStringLiteral("push"), QStringLiteral("--port"), link,
                                          QStringLiteral("--device"), QStringLiteral("wheelchair"), QStringLiteral("--config"), config,
                                          QStringLiteral("--json")});
            QVERIFY2(push.exitCode == 0, push.out.constData());
            QVERIFY(push.json().value(QStringLiteral("verified")).toBool());
            const Run read = runRehabctl({QStringLiteral("device"), QStringLiteral("read"), QStringLiteral("--port"), link,
                                          QStringLiteral("--device"), QStringLiteral("wheelchair"), QStringLiteral("--json")});
            QVERIFY2(read.exitCode == 0, read.out.constData());
            const QJsonObject params = read.json().value(QStringLiteral("parameters")).toObject();
            const auto held = [&](const char *key) { return params.value(QLatin1String(key)).toDouble(); };
            QCOMPARE(held("cruise_speed_m_s"), double(0.45f));
            QCOMPARE(held("max_accel_m_s2"), double(0.3f));
            QCOMPARE(held("decel_m_s2"), double(0.35f));
            QCOMPARE(held("tremor_damping_pct"), 25.0);
            QCOMPARE(held("sp_threshold"), double(0.25f));     // 5 hPa of the 20 hPa sensor
            QCOMPARE(held("sp_hard_threshold"), 0.5);          // 10 hPa
            QCOMPARE(held("turn_while_moving"), 1.0);
            QVERIFY(sim.stop());
        }
        ChairSim old;
        QVERIFY(old.start({QStringLiteral("--protocol"), QStringLiteral("1.0")}, link));
        const Run refused = runRehabctl({QStringLiteral("device"), QStringLiteral("push"), QStringLiteral("--port"), link,
                                         QStringLiteral("--device"), QStringLiteral("wheelchair"), QStringLiteral("--config"), config});
        QCOMPARE(refused.exitCode, 1);
        QVERIFY2(refused.err.contains("refused HELLO 2.0") && refused.err.contains("Update the chair's firmware"), refused.err.constData());
    }

    void faultGivesAClearErrorAndExit1()
    {
        const QString link = m_dir.filePath(QStringLiteral("chair2"));
        const QString flash = m_dir.filePath(QStringLiteral("flash2.bin"));
        const QString config = m_dir.filePath(QStringLiteral("chair2.json"));
        QVERIFY(!rehab::io::writeChairFile(config, rehab::io::ChairConfig{}));
        ChairSim sim;
        QVERIFY(sim.start({QStringLiteral("--flash"), flash, QStringLiteral("--fault"), QStringLiteral("stop:3")}, link));
        const Run push = runRehabctl({QStringLiteral("device"), QStringLiteral("push"), QStringLiteral("--port"), link, QStringLiteral("--device"),
                              QStringLiteral("wheelchair"), QStringLiteral("--config"), config});
        QCOMPARE(push.exitCode, 1);
        // a diagnostic: on stderr, and nothing on stdout but the chair's identity line
        QVERIFY2(push.err.contains("no answer") && push.err.contains("Nothing was committed"), push.err.constData());
        QVERIFY(!push.out.contains("no answer"));
        QVERIFY(!QFile::exists(flash));
    }

    void usageErrors()
    {
        QCOMPARE(runRehabctl({QStringLiteral("device"), QStringLiteral("push"), QStringLiteral("--device"), QStringLiteral("toaster")}).exitCode, 2);
        QCOMPARE(runRehabctl({QStringLiteral("device"), QStringLiteral("push"), QStringLiteral("--device"), QStringLiteral("wheelchair"),
                      QStringLiteral("--port"), QStringLiteral("/nonexistent")})
                     .exitCode,
                 2); // no --config
        const QString newer = m_dir.filePath(QStringLiteral("newer.json"));
        QFile f(newer);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(R"({"format":"rehab-workbench/chair","version":7,"parameters":{}})");
        f.close();
        const Run r = runRehabctl({QStringLiteral("device"), QStringLiteral("push"), QStringLiteral("--device"), QStringLiteral("wheelchair"),
                           QStringLiteral("--port"), QStringLiteral("/nonexistent"), QStringLiteral("--config"), newer});
        QCOMPARE(r.exitCode, 2);
        QVERIFY(r.err.contains("version 7"));
        QCOMPARE(runRehabctl({QStringLiteral("devsim"), QStringLiteral("wheelchair"), QStringLiteral("--link"), m_dir.filePath(QStringLiteral("x")),
                      QStringLiteral("--fault"), QStringLiteral("boom")})
                     .exitCode,
                 2);
    }

    void keysNeedATerminal()
    {
        // QProcess gives the command a pipe on stdin, never a terminal.
        const QString link = m_dir.filePath(QStringLiteral("chair-keys"));
        const Run r = runRehabctl({QStringLiteral("devsim"), QStringLiteral("wheelchair"), QStringLiteral("--link"), link, QStringLiteral("--keys")});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains("--keys needs a terminal on standard input") && r.err.contains("--flow-script"), r.err.constData());
        QVERIFY(!QFileInfo(link).isSymLink()); // refused before the chair started
    }
};

QTEST_GUILESS_MAIN(TstWheelchairCli)
#include "tst_wheelchair_cli.moc"
