// SPDX-License-Identifier: GPL-3.0-or-later
// End-to-end tests of `rehabctl wheelchair`: runs the built binary, checks its JSON, CSV output and bad-input handling.
#include "../support/cli_harness.h"
#include "core/io/chair_file.h"
#include "core/io/csv.h"
#include "core/wheelchair/chair_study.h"
#include "core/wheelchair/drive_simulator.h"
#include "core/wheelchair/motor_model.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include <algorithm>
#include <cmath>
#include <random>
#include <tuple>

namespace {
using Run = rehab::test::CliRun;

Run rehabctl(const QStringList &args)
{
    return rehab::test::runRehabctl(QStringList{QStringLiteral("wheelchair")} + args);
}

QJsonObject json(const Run &r)
{
    return QJsonDocument::fromJson(r.out).object();
}

void writeText(const QString &path, const QString &text)
{
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
    f.write(text.toUtf8());
}
} // namespace

class TstRehabctlWheelchair : public QObject {
    Q_OBJECT
    QTemporaryDir dir;

private slots:
    void stabilityTextbook()
    {
        const Run r = rehabctl({QStringLiteral("stability"), QStringLiteral("--num"), QStringLiteral("1"), QStringLiteral("--den"),
                                QStringLiteral("1 3 3 1"), QStringLiteral("--controller"), QStringLiteral("p"), QStringLiteral("--json")});
        QCOMPARE(r.exitCode, 0);
        const QJsonArray iv = json(r).value(QStringLiteral("kpIntervals")).toArray();
        QCOMPARE(iv.size(), 1);
        QCOMPARE(iv[0].toArray()[0].toDouble(), -1.0);
        QVERIFY(std::abs(iv[0].toArray()[1].toDouble() - 8.0) < 1e-12);
    }

    /// `control stability|region` are the commands; the `wheelchair` names are aliases that print the same bytes.
    void controlCommandsAndTheirWheelchairAliases_data()
    {
        QTest::addColumn<QStringList>("args");
        const QStringList plant{"--num", "31.59", "--den", "0.09911 1"};
        QTest::newRow("stability continuous") << QStringList{"stability"} + plant + QStringList{"--controller", "pi", "--ki", "0.8", "--json"};
        QTest::newRow("stability digital")
            << QStringList{"stability"} + plant + QStringList{"--controller", "pi", "--ki", "0.8", "--ts", "0.001", "--json"};
        QTest::newRow("stability text") << QStringList{"stability"} + plant + QStringList{"--controller", "p"};
        QTest::newRow("region") << QStringList{"region"} + plant
                                       + QStringList{"--controller", "pi", "--ki", "0:4:9", "--ts", "0.001", "--csv", "@", "--json"};
        QTest::newRow("bad input") << QStringList{"stability"} + plant + QStringList{"--controller", "pd"};
    }
    void controlCommandsAndTheirWheelchairAliases()
    {
        QFETCH(QStringList, args);
        const auto run = [&](const QString &group) {
            QStringList a = args;
            const QString csv = dir.filePath(group + QStringLiteral("_region.csv"));
            a.replaceInStrings(QStringLiteral("@"), csv);
            Run r = rehab::test::runRehabctl(QStringList{group} + a);
            QFile f(csv);
            const QByteArray rows = f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
            return std::make_tuple(r.exitCode, r.out.replace(csv.toUtf8(), "FILE"), r.err.replace(csv.toUtf8(), "FILE"), rows);
        };
        const auto [controlCode, controlOut, controlErr, controlCsv] = run(QStringLiteral("control"));
        const auto [aliasCode, aliasOut, aliasErr, aliasCsv] = run(QStringLiteral("wheelchair"));
        QCOMPARE(controlCode, aliasCode);
        QCOMPARE(controlOut, aliasOut);
        QCOMPARE(controlErr, aliasErr);
        QCOMPARE(controlCsv, aliasCsv);
        if (QTest::currentDataTag() == QLatin1String("bad input"))
            QCOMPARE(controlCode, 2);
        else
            QCOMPARE(controlCode, 0);
        if (args.contains(QStringLiteral("--csv")))
            QVERIFY(controlCsv.count('\n') >= 10); // the header and 9 Ki rows
        else if (args.contains(QStringLiteral("--json")))
            QVERIFY(!QJsonDocument::fromJson(controlOut).object().value(QStringLiteral("kpIntervals")).toArray().isEmpty());
    }

    /// The margins agree with the exact stable Kp set: for a P loop the gain margin is the distance to the upper Kp
    /// bound (Kp GM = Kp_max); a computation delay of one period lowers it; outside the set the loop is unstable.
    void marginsAgreeWithTheStableKpSet()
    {
        const QStringList motor{QStringLiteral("--num"), QStringLiteral("31.59"), QStringLiteral("--den"), QStringLiteral("0.09911 1"),
                                QStringLiteral("--ts"), QStringLiteral("0.02")};
        const Run set = rehabctl(QStringList{QStringLiteral("stability")} + motor
                                 + QStringList{QStringLiteral("--controller"), QStringLiteral("p"), QStringLiteral("--json")});
        QCOMPARE(set.exitCode, 0);
        const double kpMax = json(set).value(QStringLiteral("kpIntervals")).toArray()[0].toArray()[1].toDouble();
        QVERIFY(kpMax > 0.0);
        const auto margins = [&](double kp, const QStringList &more = {}) {
            return rehabctl(QStringList{QStringLiteral("margins")} + motor
                            + QStringList{QStringLiteral("--controller"), QStringLiteral("p"), QStringLiteral("--kp"), QString::number(kp, 'g', 17),
                                          QStringLiteral("--json")}
                            + more);
        };
        const Run half = margins(kpMax / 2.0);
        QCOMPARE(half.exitCode, 0);
        const QJsonObject h = json(half);
        for (const char *key : {"gainMargin", "gainMarginDb", "phaseMarginDeg", "gainCrossoverRadS", "phaseCrossoverRadS",
                                "delayMarginS", "sensitivityPeak", "bandwidthRadS", "stable"})
            QVERIFY2(h.contains(QLatin1String(key)), key);
        QVERIFY(h.value(QStringLiteral("stable")).toBool());
        QVERIFY2(std::abs(h.value(QStringLiteral("gainMargin")).toDouble() - 2.0) < 1e-9,
                 qPrintable(QString::number(h.value(QStringLiteral("gainMargin")).toDouble(), 'g', 17)));
        QVERIFY(std::abs(h.value(QStringLiteral("phaseCrossoverRadS")).toDouble() - M_PI / 0.02) < 1e-9 * M_PI / 0.02);

        const Run late = margins(kpMax / 2.0, {QStringLiteral("--delay-s"), QStringLiteral("0.02")});
        QCOMPARE(late.exitCode, 0);
        const QJsonObject l = json(late);
        QCOMPARE(l.value(QStringLiteral("delayS")).toDouble(), 0.02);
        QVERIFY(l.value(QStringLiteral("gainMargin")).toDouble() < h.value(QStringLiteral("gainMargin")).toDouble());
        QVERIFY(l.value(QStringLiteral("phaseMarginDeg")).toDouble() < h.value(QStringLiteral("phaseMarginDeg")).toDouble());

        const Run out = margins(kpMax * 1.5);
        QCOMPARE(out.exitCode, 0);
        const QJsonObject o = json(out);
        QVERIFY(!o.value(QStringLiteral("stable")).toBool());
        QCOMPARE(o.value(QStringLiteral("unstablePoles")).toInt(), 1);
        QCOMPARE(o.value(QStringLiteral("findings")).toArray()[0].toObject().value(QStringLiteral("code")).toString(),
                 QStringLiteral("unstable-loop"));

        // refused in words, exit 2: no Ts (the margins are of the digital loop), a delay beyond 10 periods
        const Run noTs = rehabctl({QStringLiteral("margins"), QStringLiteral("--num"), QStringLiteral("31.59"), QStringLiteral("--den"),
                                   QStringLiteral("0.09911 1"), QStringLiteral("--controller"), QStringLiteral("p"), QStringLiteral("--kp"),
                                   QStringLiteral("0.1")});
        QCOMPARE(noTs.exitCode, 2);
        QVERIFY2(noTs.err.contains("--ts"), noTs.err.constData());
        const Run tooLate = margins(kpMax / 2.0, {QStringLiteral("--delay-s"), QStringLiteral("0.25")});
        QCOMPARE(tooLate.exitCode, 2);
        QVERIFY2(tooLate.err.contains("--delay-s must be 0 to 10 sampling periods"), tooLate.err.constData());
    }

    void stabilityUnboundedIsNull()
    {
        const Run r = rehabctl({QStringLiteral("stability"), QStringLiteral("--num"), QStringLiteral("318.7"), QStringLiteral("--den"),
                                QStringLiteral("1 10.09"), QStringLiteral("--controller"), QStringLiteral("pi"), QStringLiteral("--ki"),
                                QStringLiteral("2"), QStringLiteral("--json")});
        QCOMPARE(r.exitCode, 0);
        const QJsonArray iv = json(r).value(QStringLiteral("kpIntervals")).toArray();
        QCOMPARE(iv.size(), 1);
        QVERIFY(std::abs(iv[0].toArray()[0].toDouble() + 10.09 / 318.7) < 1e-12);
        QVERIFY(iv[0].toArray()[1].isNull());
        // The digital loop at 10 ms is bounded.
        const Run d = rehabctl({QStringLiteral("stability"), QStringLiteral("--num"), QStringLiteral("318.7"), QStringLiteral("--den"),
                                QStringLiteral("1 10.09"), QStringLiteral("--controller"), QStringLiteral("pi"), QStringLiteral("--ki"),
                                QStringLiteral("2"), QStringLiteral("--ts"), QStringLiteral("0.01"), QStringLiteral("--json")});
        QCOMPARE(d.exitCode, 0);
        const QJsonArray div = json(d).value(QStringLiteral("kpIntervals")).toArray();
        QCOMPARE(div.size(), 1);
        QVERIFY(div[0].toArray()[1].isDouble());
        QCOMPARE(json(d).value(QStringLiteral("loop")).toString(), QStringLiteral("digital"));
    }

    void region()
    {
        const QString csv = dir.filePath(QStringLiteral("region.csv"));
        const Run r = rehabctl({QStringLiteral("region"), QStringLiteral("--num"), QStringLiteral("318.7"), QStringLiteral("--den"),
                                QStringLiteral("1 10.09"), QStringLiteral("--controller"), QStringLiteral("pid"), QStringLiteral("--ki"),
                                QStringLiteral("1:50:20"), QStringLiteral("--kd"), QStringLiteral("0:0.001:3"), QStringLiteral("--ts"),
                                QStringLiteral("0.001"), QStringLiteral("--csv"), csv});
        QCOMPARE(r.exitCode, 0);
        QFile f(csv);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QStringList lines = QString::fromUtf8(f.readAll()).split(QLatin1Char('\n'), Qt::SkipEmptyParts);
        QCOMPARE(lines.first(), QStringLiteral("ki,kd,intervals,kp_lo,kp_hi"));
        QVERIFY(lines.size() >= 61);
    }

    void identify()
    {
        // A noisy 7 V step through the paper's left motor.
        const auto m = rehab::wheelchair::paperLeftMotor();
        rehab::wheelchair::MotorStepper s(m, 1e-3);
        std::mt19937 rng(5);
        std::normal_distribution<double> noise(0.0, 3.0);
        QString text = QStringLiteral("time,voltage,speed\n");
        for (int k = 0; k <= 2000; ++k) {
            const double t = k * 1e-3, u = t >= 0.1 ? 7.0 : 0.0;
            text += QStringLiteral("%1,%2,%3\n").arg(t, 0, 'g', 10).arg(u).arg(s.speed() + noise(rng), 0, 'g', 10);
            s.step(u);
        }
        const QString path = dir.filePath(QStringLiteral("step.csv"));
        writeText(path, text);
        const Run r = rehabctl({QStringLiteral("identify"), QStringLiteral("--csv"), path, QStringLiteral("--cutoff-hz"),
                                QStringLiteral("50"), QStringLiteral("--json")});
        QCOMPARE(r.exitCode, 0);
        const QJsonObject o = json(r);
        QVERIFY(std::abs(o.value(QStringLiteral("K")).toDouble() / m.gainRadSPerV - 1.0) < 0.02);
        QVERIFY(std::abs(o.value(QStringLiteral("T")).toDouble() / m.timeConstantS - 1.0) < 0.02);
        QVERIFY(o.value(QStringLiteral("nrmse")).toDouble() > 0.0 && o.value(QStringLiteral("nrmse")).toDouble() < 5.0);
    }

    /// The example calibration recording in hPa, with the thresholds in hPa or as the same fractions of 20 hPa.
    void decodePressureRecording_data()
    {
        QTest::addColumn<QStringList>("thresholds");
        QTest::newRow("hPa") << QStringList{"--threshold-hpa", "4", "--hysteresis-hpa", "1", "--hard-threshold-hpa", "14"};
        QTest::newRow("fractions of 20 hPa") << QStringList{"--threshold", "0.2", "--hysteresis", "0.05", "--hard-threshold", "0.7"};
        QTest::newRow("hPa on a 28 hPa sensor") << QStringList{"--threshold-hpa", "4", "--hysteresis-hpa", "1", "--hard-threshold-hpa",
                                                               "14", "--sensor-full-scale-hpa", "28"};
    }
    void decodePressureRecording()
    {
        QFETCH(QStringList, thresholds);
        const QString example = QStringLiteral(REHAB_SOURCE_DIR "/resources/examples/sip_puff_pressure_hpa.csv");
        const Run r = rehabctl(QStringList{"decode", "--csv", example, "--json"} + thresholds);
        QVERIFY2(r.exitCode == 0, r.err.constData());
        const QJsonObject o = json(r);
        QCOMPARE(o.value(QStringLiteral("unit")).toString(), QStringLiteral("hPa"));
        const QJsonObject th = o.value(QStringLiteral("thresholds")).toObject();
        QVERIFY(std::abs(th.value(QStringLiteral("softThresholdHpa")).toDouble() - 4.0) < 1e-12);
        QVERIFY(std::abs(th.value(QStringLiteral("deadbandHpa")).toDouble() - 1.0) < 1e-12);
        QVERIFY(std::abs(th.value(QStringLiteral("hardThresholdHpa")).toDouble() - 14.0) < 1e-12);
        const double fs = thresholds.contains(QStringLiteral("28")) ? 28.0 : 20.0;
        QCOMPARE(th.value(QStringLiteral("sensorFullScaleHpa")).toDouble(), fs);
        QVERIFY(std::abs(th.value(QStringLiteral("threshold")).toDouble() - 4.0 / fs) < 1e-12);
        const QJsonArray cmds = o.value(QStringLiteral("commands")).toArray();
        const QStringList expected{"forward", "left", "stop", "stop"};
        QCOMPARE(cmds.size(), expected.size());
        for (int i = 0; i < expected.size(); ++i) {
            QCOMPARE(cmds[i].toObject().value(QStringLiteral("command")).toString(), expected[i]);
            QCOMPARE(cmds[i].toObject().value(QStringLiteral("hard")).toBool(), i == 3);
        }
        // The hard puff starts at 10 s: stopped on its rising edge, not after the pulse.
        const double hardAt = cmds[3].toObject().value(QStringLiteral("t")).toDouble();
        QVERIFY2(hardAt > 10.0 && hardAt < 10.06, qPrintable(QString::number(hardAt)));
        const QJsonArray rej = o.value(QStringLiteral("rejected")).toArray();
        QCOMPARE(rej.size(), 1);
        QCOMPARE(rej[0].toObject().value(QStringLiteral("code")).toString(), QStringLiteral("too-short"));

        const Run text = rehabctl(QStringList{"decode", "--csv", example} + thresholds);
        QCOMPARE(text.exitCode, 0);
        QVERIFY2(text.out.contains("stop      (hard puff: stop at once)"), text.out.constData());
    }

    /// What does not fit together is refused in words (exit 2).
    void decodeUnitRefusals_data()
    {
        QTest::addColumn<bool>("pressureFile");
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<QString>("words");
        QTest::newRow("hPa thresholds on a flow recording") << false << QStringList{"--threshold-hpa", "4"}
                                                            << QStringLiteral("thresholds in hPa need --sensor-full-scale-hpa");
        QTest::newRow("hPa and fractions") << true << QStringList{"--threshold-hpa", "4", "--threshold", "0.2"}
                                           << QStringLiteral("not both");
        QTest::newRow("flow full scale on hPa") << true << QStringList{"--full-scale", "2"}
                                                << QStringLiteral("--full-scale is the scale of a flow column");
        QTest::newRow("hard below soft") << true << QStringList{"--threshold-hpa", "4", "--hard-threshold-hpa", "3"}
                                         << QStringLiteral("hard threshold (3 hPa) must be above the soft threshold (4 hPa)");
        QTest::newRow("deadband above soft") << true << QStringList{"--threshold-hpa", "4", "--hysteresis-hpa", "5"}
                                             << QStringLiteral("deadband (5 hPa) must be at least 0 hPa and below the soft threshold (4 hPa)");
        QTest::newRow("soft above the sensor") << false << QStringList{"--threshold-hpa", "30", "--sensor-full-scale-hpa", "20"}
                                               << QStringLiteral("below the sensor's full scale (20 hPa)");
    }
    void decodeUnitRefusals()
    {
        QFETCH(bool, pressureFile);
        QFETCH(QStringList, args);
        QFETCH(QString, words);
        const QString path = dir.filePath(pressureFile ? QStringLiteral("refusal_hpa.csv") : QStringLiteral("refusal_flow.csv"));
        writeText(path, pressureFile ? QStringLiteral("t_s,pressure_hpa\n0,0\n0.01,5\n0.02,0\n")
                                     : QStringLiteral("t_s,flow\n0,0\n0.01,0.5\n0.02,0\n"));
        const Run r = rehabctl(QStringList{"decode", "--csv", path} + args);
        QCOMPARE(r.exitCode, 2);
        const QString err = QString::fromUtf8(r.err).trimmed();
        QVERIFY2(err.contains(words), qPrintable(err));
    }

    /// A normalized flow recording with hPa thresholds and the sensor's scale decodes as the same fractions.
    void decodeFlowWithHpaThresholds()
    {
        QString text = QStringLiteral("t_s,flow\n");
        for (int k = 0; k <= 500; ++k) {
            const double t = k * 0.01;
            text += QStringLiteral("%1,%2\n").arg(t).arg(t >= 1.0 && t < 2.0 ? 0.7 : (t >= 3.0 && t < 3.5 ? 0.35 : 0.0));
        }
        const QString path = dir.filePath(QStringLiteral("flow_hpa_thresholds.csv"));
        writeText(path, text);
        // 0.35 of full scale on a 20 hPa sensor is 7 hPa: a pulse with the default 4 hPa, nothing with 8 hPa.
        const Run lo = rehabctl({"decode", "--csv", path, "--json", "--sensor-full-scale-hpa", "20", "--threshold-hpa", "4"});
        QVERIFY2(lo.exitCode == 0, lo.err.constData());
        QCOMPARE(json(lo).value(QStringLiteral("unit")).toString(), QStringLiteral("flow"));
        QCOMPARE(json(lo).value(QStringLiteral("commands")).toArray().size(), 2);
        const Run hi = rehabctl({"decode", "--csv", path, "--json", "--sensor-full-scale-hpa", "20", "--threshold-hpa", "8"});
        QVERIFY2(hi.exitCode == 0, hi.err.constData());
        const QJsonArray cmds = json(hi).value(QStringLiteral("commands")).toArray();
        QCOMPARE(cmds.size(), 1);
        QCOMPARE(cmds[0].toObject().value(QStringLiteral("command")).toString(), QStringLiteral("forward"));
        QVERIFY(std::abs(json(hi).value(QStringLiteral("thresholds")).toObject().value(QStringLiteral("threshold")).toDouble() - 0.4) < 1e-12);
    }

    void decodeAndSimulateFlow()
    {
        QString text = QStringLiteral("t,flow\n");
        for (int k = 0; k <= 800; ++k) {
            const double t = k * 0.01;
            double f = 0.0;
            if (t >= 1.0 && t < 2.0)
                f = 0.7; // puff 1 s: forward
            if (t >= 4.0 && t < 4.15)
                f = -0.7; // sip 0.15 s: too short
            if (t >= 5.0 && t < 5.5)
                f = 0.7; // puff 0.5 s: stop
            text += QStringLiteral("%1,%2\n").arg(t).arg(f);
        }
        const QString path = dir.filePath(QStringLiteral("flow.csv"));
        writeText(path, text);
        const Run r = rehabctl({QStringLiteral("decode"), QStringLiteral("--csv"), path, QStringLiteral("--json")});
        QCOMPARE(r.exitCode, 0);
        const QJsonArray cmds = json(r).value(QStringLiteral("commands")).toArray();
        QCOMPARE(cmds.size(), 2);
        QCOMPARE(cmds[0].toObject().value(QStringLiteral("command")).toString(), QStringLiteral("forward"));
        QVERIFY(cmds[0].toObject().value(QStringLiteral("t")).toDouble() > 2.0);
        QCOMPARE(cmds[1].toObject().value(QStringLiteral("command")).toString(), QStringLiteral("stop"));
        const QJsonArray rej = json(r).value(QStringLiteral("rejected")).toArray();
        QCOMPARE(rej.size(), 1);
        QCOMPARE(rej[0].toObject().value(QStringLiteral("code")).toString(), QStringLiteral("too-short"));

        const QString traj = dir.filePath(QStringLiteral("traj.csv"));
        const Run s = rehabctl({QStringLiteral("simulate"), QStringLiteral("--flow"), path, QStringLiteral("--csv"), traj,
                                QStringLiteral("--json")});
        QCOMPARE(s.exitCode, 0);
        const double x = json(s).value(QStringLiteral("finalPose")).toObject().value(QStringLiteral("x")).toDouble();
        QVERIFY(x > 1.0 && x < 2.5);
        const rehab::io::CsvReadResult t = rehab::io::readCsvFile(traj, 14);
        QVERIFY2(t.table, qPrintable(t.error));
        QCOMPARE(t.table->header.first(), QStringLiteral("t"));
    }

    /// A pressure_hpa recording (the Device view's calibration) drives the chair as `decode` reads it: in hPa on the
    /// profile's sensor (20 hPa, soft 4, deadband 1), not as a normalized flow (its 1.5 hPa drift alone passed 0.2).
    void simulateReadsAPressureRecordingInHpa()
    {
        const QString example = QStringLiteral(REHAB_SOURCE_DIR "/resources/examples/sip_puff_pressure_hpa.csv");
        const Run d = rehabctl({"decode", "--csv", example, "--threshold-hpa", "4", "--hysteresis-hpa", "1", "--json"});
        QVERIFY2(d.exitCode == 0, d.err.constData());
        const Run s = rehabctl({"simulate", "--flow", example, "--json"});
        QVERIFY2(s.exitCode == 0, s.err.constData());
        const QJsonArray decoded = json(d).value(QStringLiteral("commands")).toArray();
        const QJsonArray driven = json(s).value(QStringLiteral("commands")).toArray();
        QVERIFY(decoded.size() >= 3);
        QCOMPARE(driven.size(), decoded.size());
        for (int i = 0; i < decoded.size(); ++i) {
            QCOMPARE(driven[i].toObject().value(QStringLiteral("command")).toString(),
                     decoded[i].toObject().value(QStringLiteral("command")).toString());
            QVERIFY(std::abs(driven[i].toObject().value(QStringLiteral("t")).toDouble()
                             - decoded[i].toObject().value(QStringLiteral("t")).toDouble()) < 1e-9);
        }
    }

    void simulateCommands()
    {
        const QString traj = dir.filePath(QStringLiteral("cmd.csv"));
        const Run r = rehabctl({QStringLiteral("simulate"), QStringLiteral("--commands"), QStringLiteral("forward@0,left@3,stop@5"),
                                QStringLiteral("--duration"), QStringLiteral("8"), QStringLiteral("--csv"), traj, QStringLiteral("--json")});
        QCOMPARE(r.exitCode, 0);
        const QJsonObject o = json(r);
        QCOMPARE(o.value(QStringLiteral("commands")).toArray().size(), 3);
        const double heading = o.value(QStringLiteral("finalPose")).toObject().value(QStringLiteral("heading")).toDouble();
        // "left" while moving first stops the chair (1 s), then turns on the spot for about 1 s.
        QVERIFY(heading > 0.35 && heading < 0.55);
        QVERIFY(QFile::exists(traj));
    }

    /// `simulate --chair FILE --profile NAME` drives with that profile: the core's chair study with the profile
    /// applied gives the same stop, the JSON names the profile and its braking check; a name the file lacks, or
    /// --profile without --chair, exits 2 in words.
    void simulateWithAProfile()
    {
        using namespace rehab::wheelchair;
        ChairSetup s = defaultChairSetup();
        DrivingProfile outdoor = defaultDrivingProfile();
        outdoor.name = QStringLiteral("Outdoor");
        outdoor.maxForwardSpeedMS = 0.9;
        outdoor.decelerationMS2 = 0.3;
        outdoor.tremorDampingPercent = 20.0;
        outdoor.brakingLimitM = 0.5;
        s.profiles.profiles.push_back(outdoor);
        const QString chair = dir.filePath(QStringLiteral("profiles.json"));
        QVERIFY(!rehab::io::writeChairFile(chair, rehab::io::chairConfigOf(s)));
        const Run r = rehabctl({QStringLiteral("simulate"), QStringLiteral("--chair"), chair, QStringLiteral("--profile"),
                                QStringLiteral("Outdoor"), QStringLiteral("--commands"), QStringLiteral("forward@0,stop@4"),
                                QStringLiteral("--json")});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        const QJsonObject o = json(r);
        QCOMPARE(o.value(QStringLiteral("profile")).toString(), QStringLiteral("Outdoor"));
        QCOMPARE(o.value(QStringLiteral("decelerationMS2")).toDouble(), 0.3);
        QCOMPARE(o.value(QStringLiteral("tremorDampingPercent")).toDouble(), 20.0);
        const QJsonObject braking = o.value(QStringLiteral("braking")).toObject();
        QVERIFY(braking.value(QStringLiteral("overLimit")).toBool()); // about 0.9^2 / 0.6 + 0.2 * 0.9 m > 0.5 m
        QCOMPARE(braking.value(QStringLiteral("limitM")).toDouble(), 0.5);
        ChairStudySpec spec;
        spec.setup = rehab::io::chairSetupOf(*rehab::io::readChairFile(chair).config);
        QVERIFY(selectProfile(spec.setup, 1));
        applyProfile(spec, spec.setup.profiles.activeProfile());
        spec.loops = spec.regions = false;
        spec.motionCommands.clear();
        spec.commands = {{0.0, DriveCommand::Forward}, {4.0, DriveCommand::Stop}};
        const ChairStudyResult core = runChairStudy(spec);
        QVERIFY2(core.ok() && core.drive, qPrintable(core.error));
        const QJsonArray stops = o.value(QStringLiteral("stops")).toArray();
        QCOMPARE(stops.size(), 1);
        QCOMPARE(stops.at(0).toObject().value(QStringLiteral("stoppingDistanceM")).toDouble(), core.drive->stops.at(0).stoppingDistanceM);
        QVERIFY(stops.at(0).toObject().value(QStringLiteral("speedMS")).toDouble() > 0.89);
        QCOMPARE(braking.value(QStringLiteral("forwardStoppingDistanceM")).toDouble(), core.braking->forward.stoppingDistanceM);
        // The active profile ("Standard") without --profile: today's defaults.
        const Run standard = rehabctl({QStringLiteral("simulate"), QStringLiteral("--chair"), chair, QStringLiteral("--commands"),
                                       QStringLiteral("forward@0,stop@4"), QStringLiteral("--json")});
        QCOMPARE(standard.exitCode, 0);
        QCOMPARE(json(standard).value(QStringLiteral("profile")).toString(), s.profiles.profiles[0].name);
        QVERIFY(json(standard).value(QStringLiteral("stops")).toArray().at(0).toObject().value(QStringLiteral("speedMS")).toDouble() < 0.61);
        // The braking check is of what the run drives with: the Standard profile (limit 1 m, within it at 0.6 m/s and
        // 0.6 m/s^2) driven at 1.5 m/s braking at 0.2 m/s^2 stops after more than 1.5^2 / 0.4 = 5.6 m: over the limit.
        const Run faster = rehabctl({QStringLiteral("simulate"), QStringLiteral("--chair"), chair, QStringLiteral("--cruise"),
                                     QStringLiteral("1.5"), QStringLiteral("--decel-mps2"), QStringLiteral("0.2"),
                                     QStringLiteral("--commands"), QStringLiteral("forward@0,stop@8"), QStringLiteral("--json")});
        QVERIFY2(faster.exitCode == 0, faster.err.constData());
        QVERIFY(!json(standard).value(QStringLiteral("braking")).toObject().value(QStringLiteral("overLimit")).toBool());
        const QJsonObject fasterBraking = json(faster).value(QStringLiteral("braking")).toObject();
        QVERIFY(fasterBraking.value(QStringLiteral("overLimit")).toBool());
        QVERIFY(fasterBraking.value(QStringLiteral("forwardStoppingDistanceM")).toDouble() > 5.6);
        const Run unknown = rehabctl({QStringLiteral("simulate"), QStringLiteral("--chair"), chair, QStringLiteral("--profile"),
                                      QStringLiteral("Beach"), QStringLiteral("--commands"), QStringLiteral("forward@0")});
        QCOMPARE(unknown.exitCode, 2);
        QVERIFY2(unknown.err.contains("no profile \"Beach\"") && unknown.err.contains("\"Outdoor\""), unknown.err.constData());
        const Run alone = rehabctl({QStringLiteral("simulate"), QStringLiteral("--profile"), QStringLiteral("Outdoor"),
                                    QStringLiteral("--commands"), QStringLiteral("forward@0")});
        QCOMPARE(alone.exitCode, 2);
        QVERIFY(alone.err.contains("--profile NAME needs --chair FILE"));
    }

    /// --delay-s reaches both speed loops of the drive: the final pose is the core's drive simulation with that delay
    /// (tst_speed_loop_margins checks the delayed motor against the loop simulator's c2dZohDelayed), differs from the
    /// undelayed run, and the JSON says the delay used. A delay outside 0 .. 10 periods exits 2 naming --delay-s.
    void simulateWithComputationDelay_data()
    {
        QTest::addColumn<QString>("delay");
        QTest::addColumn<double>("delayS");
        QTest::newRow("none") << QString() << 0.0;
        QTest::newRow("2.5 periods") << QStringLiteral("0.0025") << 0.0025;
        QTest::newRow("10 periods") << QStringLiteral("0.01") << 0.01;
    }
    void simulateWithComputationDelay()
    {
        QFETCH(QString, delay);
        QFETCH(double, delayS);
        const QString csv = dir.filePath(QStringLiteral("delay_%1.csv").arg(QTest::currentDataTag()).replace(QLatin1Char(' '), QLatin1Char('_')));
        QStringList args{QStringLiteral("simulate"), QStringLiteral("--commands"), QStringLiteral("forward@0,right@2,stop@3"),
                         QStringLiteral("--duration"), QStringLiteral("4"), QStringLiteral("--csv"), csv, QStringLiteral("--json")};
        if (!delay.isEmpty())
            args << QStringLiteral("--delay-s") << delay;
        const Run r = rehabctl(args);
        QCOMPARE(r.exitCode, 0);
        QCOMPARE(json(r).value(QStringLiteral("delayS")).toDouble(-1.0), delayS);
        const rehab::io::CsvReadResult t = rehab::io::readCsvFile(csv, 14);
        QVERIFY2(t.table, qPrintable(t.error));
        const std::vector<double> &wl = t.table->columns[10];
        const std::vector<double> &wr = t.table->columns[11];

        // the core's drive with the same delay, sample by sample (the CSV keeps 17 significant digits)
        rehab::wheelchair::DriveSimParams p;
        p.durationS = 4.0;
        p.leftComputationDelayS = p.rightComputationDelayS = delayS;
        const std::vector<rehab::wheelchair::TimedCommand> cmds{{0.0, rehab::wheelchair::DriveCommand::Forward},
                                                                {2.0, rehab::wheelchair::DriveCommand::Right},
                                                                {3.0, rehab::wheelchair::DriveCommand::Stop}};
        const rehab::wheelchair::DriveSimResult core = rehab::wheelchair::simulateDrive(p, cmds);
        QVERIFY2(core.error.isEmpty(), qPrintable(core.error));
        QCOMPARE(wl.size(), core.trace.size());
        p.leftComputationDelayS = p.rightComputationDelayS = 0.0;
        const rehab::wheelchair::DriveSimResult prompt = rehab::wheelchair::simulateDrive(p, cmds);
        double worst = 0.0, fromPrompt = 0.0;
        for (std::size_t i = 0; i < wl.size(); ++i) {
            worst = std::max({worst, std::abs(wl[i] - core.trace[i].wheel.leftRadS), std::abs(wr[i] - core.trace[i].wheel.rightRadS)});
            fromPrompt = std::max(fromPrompt, std::abs(wl[i] - prompt.trace[i].wheel.leftRadS));
        }
        QVERIFY2(worst < 1e-9, qPrintable(QString::number(worst, 'g', 3)));
        if (delayS > 0.0)
            QVERIFY2(fromPrompt > 1e-3, qPrintable(QString::number(fromPrompt, 'g', 3))); // the wheels lag
        else
            QCOMPARE(fromPrompt, 0.0);
    }

    /// `simulate --decel-mps2 --accel-mps2 --tremor-damping --json`: one `stoppingDistanceM` (and its time) per stop,
    /// the core's, and the CSV's x, y at the stop and at standstill give it back.
    void simulateStoppingDistances_data()
    {
        QTest::addColumn<QStringList>("options");
        QTest::addColumn<double>("decel");
        QTest::addColumn<double>("accel");
        QTest::addColumn<double>("tremor");
        QTest::newRow("the chair's ramp") << QStringList{} << 0.6 << 0.6 << 0.0;
        QTest::newRow("hard braking") << QStringList{"--decel-mps2", "1.5"} << 1.5 << 0.6 << 0.0;
        QTest::newRow("soft start, damping") << QStringList{"--accel-mps2", "0.3", "--decel-mps2", "0.8", "--tremor-damping", "25"}
                                             << 0.8 << 0.3 << 25.0;
    }
    void simulateStoppingDistances()
    {
        QFETCH(QStringList, options);
        QFETCH(double, decel);
        QFETCH(double, accel);
        QFETCH(double, tremor);
        const QString csv = dir.filePath(QStringLiteral("stops_%1.csv").arg(QTest::currentDataTag()).replace(QLatin1Char(' '), QLatin1Char('_')));
        const Run r = rehabctl(QStringList{"simulate", "--commands", "forward@0,stop@5,backward@8,stop@11", "--ts", "0.001", "--csv", csv, "--json"}
                               + options);
        QCOMPARE(r.exitCode, 0);
        const QJsonObject o = json(r);
        QCOMPARE(o.value(QStringLiteral("decelerationMS2")).toDouble(), decel);
        QCOMPARE(o.value(QStringLiteral("accelerationMS2")).toDouble(), accel);
        QCOMPARE(o.value(QStringLiteral("tremorDampingPercent")).toDouble(), tremor);
        const QJsonArray stops = o.value(QStringLiteral("stops")).toArray();
        QCOMPARE(stops.size(), 2);

        rehab::wheelchair::DriveSimParams p;
        p.durationS = 16.0;
        p.accelerationMS2 = accel;
        p.decelerationMS2 = decel;
        p.tremorDampingPercent = tremor;
        const rehab::wheelchair::DriveSimResult core = rehab::wheelchair::simulateDrive(
            p, rehab::wheelchair::parseCommandList(QStringLiteral("forward@0,stop@5,backward@8,stop@11")).commands);
        QCOMPARE(core.stops.size(), std::size_t(2));
        const rehab::io::CsvReadResult t = rehab::io::readCsvFile(csv, 14);
        QVERIFY2(t.table, qPrintable(t.error));
        const std::vector<double> &ct = t.table->columns[0], &cx = t.table->columns[1], &cy = t.table->columns[2];
        const auto rowAt = [&](double when) {
            return std::size_t(std::lower_bound(ct.begin(), ct.end(), when - 1e-9) - ct.begin());
        };
        for (qsizetype i = 0; i < 2; ++i) {
            const QJsonObject s = stops[i].toObject();
            const rehab::wheelchair::StopDistance &c = core.stops[std::size_t(i)];
            QCOMPARE(s.value(QStringLiteral("stoppingDistanceM")).toDouble(), c.stoppingDistanceM);
            QCOMPARE(s.value(QStringLiteral("stoppingTimeS")).toDouble(), c.stoppingTimeS);
            QVERIFY(s.value(QStringLiteral("reached")).toBool());
            QVERIFY(c.stoppingDistanceM > c.speedAtCommandMS * c.speedAtCommandMS / (2.0 * decel)); // the ramp's own
            // The CSV (every 10 ms): its row at the command and the last row (standing since) span the distance, up to
            // what the chair creeps after standstill (below 1 mm/s, decaying) .
            const std::size_t from = rowAt(c.commandTimeS);
            const std::size_t to = i == 0 ? rowAt(8.0) : ct.size() - 1;
            QCOMPARE(ct[from], c.commandTimeS);
            const double span = std::hypot(cx[to] - cx[from], cy[to] - cy[from]);
            QVERIFY2(std::abs(span - c.stoppingDistanceM) < 1e-3,
                     qPrintable(QStringLiteral("CSV %1 m, JSON %2 m").arg(span, 0, 'g', 9).arg(c.stoppingDistanceM, 0, 'g', 9)));
        }
        // Harder braking stops shorter than the chair's ramp.
        if (decel > 0.6 && tremor == 0.0)
            QVERIFY(stops[0].toObject().value(QStringLiteral("stoppingDistanceM")).toDouble() < 0.3);
    }

    void simulateRefusesBadRamps_data()
    {
        QTest::addColumn<QStringList>("options");
        QTest::addColumn<QString>("field");
        QTest::newRow("zero deceleration") << QStringList{"--decel-mps2", "0"} << "deceleration";
        QTest::newRow("acceleration too high") << QStringList{"--accel-mps2", "9"} << "at most 5";
        QTest::newRow("damping above 100") << QStringList{"--tremor-damping", "120"} << "tremor damping";
        QTest::newRow("damping not a number") << QStringList{"--tremor-damping", "lots"} << "--tremor-damping";
    }
    void simulateRefusesBadRamps()
    {
        QFETCH(QStringList, options);
        QFETCH(QString, field);
        const Run r = rehabctl(QStringList{"simulate", "--commands", "forward@0,stop@2"} + options);
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(QString::fromUtf8(r.err).contains(field), r.err.constData());
    }

    void simulateRefusesABadDelay_data()
    {
        QTest::addColumn<QStringList>("more");
        QTest::addColumn<QString>("says");
        const QString range = QStringLiteral("--delay-s: The computation delay must be between 0 and 10 sampling periods");
        QTest::newRow("beyond 10 periods") << QStringList{QStringLiteral("--delay-s"), QStringLiteral("0.0101")} << range;
        QTest::newRow("negative") << QStringList{QStringLiteral("--delay-s"), QStringLiteral("-0.001")} << range;
        QTest::newRow("beyond 10 periods of --ts") << QStringList{QStringLiteral("--ts"), QStringLiteral("0.0001"),
                                                                   QStringLiteral("--delay-s"), QStringLiteral("0.002")}
                                                   << range;
        QTest::newRow("not a number") << QStringList{QStringLiteral("--delay-s"), QStringLiteral("soon")}
                                      << QStringLiteral("--delay-s: \"soon\" is not a finite number");
    }
    void simulateRefusesABadDelay()
    {
        QFETCH(QStringList, more);
        QFETCH(QString, says);
        const Run r = rehabctl(QStringList{QStringLiteral("simulate"), QStringLiteral("--commands"), QStringLiteral("forward@0"),
                                           QStringLiteral("--json")}
                               + more);
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(QString::fromUtf8(r.err).contains(says), r.err.constData());
        QVERIFY(r.out.isEmpty());
    }

    void badInput_data()
    {
        QTest::addColumn<QStringList>("args");
        QTest::newRow("no command") << QStringList{};
        QTest::newRow("unknown command") << QStringList{QStringLiteral("fly")};
        QTest::newRow("bad coefficient") << QStringList{QStringLiteral("stability"), QStringLiteral("--num"), QStringLiteral("1 x"),
                                                        QStringLiteral("--den"), QStringLiteral("1 1"), QStringLiteral("--controller"),
                                                        QStringLiteral("p")};
        QTest::newRow("missing den") << QStringList{QStringLiteral("stability"), QStringLiteral("--num"), QStringLiteral("1"),
                                                    QStringLiteral("--controller"), QStringLiteral("p")};
        QTest::newRow("improper plant") << QStringList{QStringLiteral("stability"), QStringLiteral("--num"), QStringLiteral("1 0 0"),
                                                       QStringLiteral("--den"), QStringLiteral("1 1"), QStringLiteral("--controller"),
                                                       QStringLiteral("p")};
        QTest::newRow("bad controller") << QStringList{QStringLiteral("stability"), QStringLiteral("--num"), QStringLiteral("1"),
                                                       QStringLiteral("--den"), QStringLiteral("1 1"), QStringLiteral("--controller"),
                                                       QStringLiteral("pd")};
        QTest::newRow("negative ts") << QStringList{QStringLiteral("stability"), QStringLiteral("--num"), QStringLiteral("1"),
                                                    QStringLiteral("--den"), QStringLiteral("1 1"), QStringLiteral("--controller"),
                                                    QStringLiteral("p"), QStringLiteral("--ts"), QStringLiteral("-1")};
        QTest::newRow("bad grid") << QStringList{QStringLiteral("region"), QStringLiteral("--num"), QStringLiteral("1"),
                                                 QStringLiteral("--den"), QStringLiteral("1 1"), QStringLiteral("--controller"),
                                                 QStringLiteral("pi"), QStringLiteral("--ki"), QStringLiteral("5:1:10"),
                                                 QStringLiteral("--csv"), QStringLiteral("/tmp/x.csv")};
        QTest::newRow("missing file") << QStringList{QStringLiteral("identify"), QStringLiteral("--csv"), QStringLiteral("/nonexistent/step.csv")};
        QTest::newRow("bad windows") << QStringList{QStringLiteral("decode"), QStringLiteral("--csv"), QStringLiteral("/nonexistent.csv"),
                                                    QStringLiteral("--tolerance"), QStringLiteral("0.4")};
        QTest::newRow("bad command list") << QStringList{QStringLiteral("simulate"), QStringLiteral("--commands"), QStringLiteral("jump@1")};
        QTest::newRow("both sources") << QStringList{QStringLiteral("simulate"), QStringLiteral("--commands"), QStringLiteral("stop@0"),
                                                     QStringLiteral("--flow"), QStringLiteral("f.csv")};
        QTest::newRow("unknown option") << QStringList{QStringLiteral("decode"), QStringLiteral("--frobnicate")};
    }
    void badInput()
    {
        QFETCH(QStringList, args);
        const Run r = rehabctl(args);
        QCOMPARE(r.exitCode, 2);
        const QString err = QString::fromUtf8(r.err).trimmed();
        QVERIFY2(!err.isEmpty() && !err.contains(QLatin1Char('\n')), qPrintable(err));
        QVERIFY(r.out.isEmpty());
    }

    // `wheelchair budget`: the sums of docs/dsp-protocol.md section 11 (292 cycles for PI at 150 MHz, 192 for P, 356 for
    // PID), the keys of `eenm budget --json`, exit 1 on an overrun.
    void budget_data()
    {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<int>("exitCode");
        QTest::addColumn<double>("totalCycles");
        QTest::addColumn<double>("periodUs");
        QTest::addColumn<QString>("finding");
        QTest::newRow("default: PI at 1 ms") << QStringList{} << 0 << 292.0 << 1000.0 << QString();
        QTest::newRow("P at 1 ms") << QStringList{"--controller", "p"} << 0 << 192.0 << 1000.0 << QString();
        QTest::newRow("PID at 0.5 ms") << QStringList{"--controller", "pid", "--ts", "0.0005"} << 0 << 356.0 << 500.0
                                       << QString();
        QTest::newRow("PI at 1 us: overrun") << QStringList{"--ts", "1e-6"} << 1 << 292.0 << 1.0 << "isr-overrun";
        QTest::newRow("PI at 2 us: little idle") << QStringList{"--ts", "2e-6"} << 0 << 292.0 << 2.0 << "isr-idle";
    }
    void budget()
    {
        QFETCH(QStringList, args);
        QFETCH(int, exitCode);
        QFETCH(double, totalCycles);
        QFETCH(double, periodUs);
        QFETCH(QString, finding);
        const Run r = rehabctl(QStringList{QStringLiteral("budget"), QStringLiteral("--json")} + args);
        QCOMPARE(r.exitCode, exitCode);
        const QJsonObject b = json(r);
        for (const char *key : {"rows", "clockMHz", "tadUs", "totalCycles", "totalUs", "lowUs", "highUs", "adcUs",
                                "controlLawUs", "delayS", "periodUs", "fits", "idleFraction", "findings"})
            QVERIFY2(b.contains(QLatin1String(key)), key);
        QCOMPARE(b.value(QStringLiteral("totalCycles")).toDouble(), totalCycles);
        QCOMPARE_LT(std::abs(b.value(QStringLiteral("totalUs")).toDouble() - totalCycles / 150.0), 1e-9);
        QCOMPARE_LT(std::abs(b.value(QStringLiteral("periodUs")).toDouble() - periodUs), 1e-9);
        QCOMPARE(b.value(QStringLiteral("fits")).toBool(), exitCode == 0);
        double sum = 0.0;
        for (const QJsonValue &v : b.value(QStringLiteral("rows")).toArray())
            sum += v.toObject().value(QStringLiteral("cycles")).toDouble();
        QCOMPARE(sum, totalCycles);
        const QJsonArray findings = b.value(QStringLiteral("findings")).toArray();
        QCOMPARE(findings.size(), finding.isEmpty() ? 0 : 1);
        if (!finding.isEmpty())
            QCOMPARE(findings.first().toObject().value(QStringLiteral("code")).toString(), finding);
        // The text form says the same.
        const Run text = rehabctl(QStringList{QStringLiteral("budget")} + args);
        QCOMPARE(text.exitCode, exitCode);
        QVERIFY2(text.out.contains(QStringLiteral("Total %1 cycles").arg(totalCycles).toUtf8()), text.out.constData());
    }

    void budgetRefusesBadInput_data()
    {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<QString>("words");
        QTest::newRow("controller") << QStringList{"--controller", "pd"} << "--controller";
        QTest::newRow("zero Ts") << QStringList{"--ts", "0"} << "--ts";
        QTest::newRow("clock above 150 MHz") << QStringList{"--clock-mhz", "200"} << "--clock-mhz";
    }
    void budgetRefusesBadInput()
    {
        QFETCH(QStringList, args);
        QFETCH(QString, words);
        const Run r = rehabctl(QStringList{QStringLiteral("budget")} + args);
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(QString::fromUtf8(r.err).contains(words), r.err.constData());
        QVERIFY(r.out.isEmpty());
    }

    void identifyRefusesConstantInput()
    {
        QString text = QStringLiteral("t,u,y\n");
        for (int k = 0; k < 100; ++k)
            text += QStringLiteral("%1,7,%2\n").arg(k * 1e-3).arg(k);
        const QString path = dir.filePath(QStringLiteral("flat.csv"));
        writeText(path, text);
        const Run r = rehabctl({QStringLiteral("identify"), QStringLiteral("--csv"), path, QStringLiteral("--json")});
        QCOMPARE(r.exitCode, 2);
        QVERIFY(QString::fromUtf8(r.err).contains(QStringLiteral("no step")));
    }
};

QTEST_GUILESS_MAIN(TstRehabctlWheelchair)
#include "tst_rehabctl_wheelchair.moc"
