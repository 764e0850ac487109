// SPDX-License-Identifier: GPL-3.0-or-later
// Tests of the drive simulation: straight runs, turns in the paper's sign convention, PWM limits, command lists.
#include "core/control/stability_region.h"
#include "core/wheelchair/drive_simulator.h"

#include <QtTest>

#include <algorithm>
#include <cmath>
#include <optional>

using namespace rehab::wheelchair;

class TstDriveSimulator : public QObject {
    Q_OBJECT
private slots:
    void straightRun()
    {
        DriveSimParams p;
        p.durationS = 5.0;
        const DriveSimResult r = simulateDrive(p, {{0.0, DriveCommand::Forward}});
        QVERIFY(r.error.isEmpty());
        // Ramp to 0.6 m/s at 0.6 m/s^2 (1 s), then cruise: 2.7 m minus the speed loops' lag.
        QVERIFY2(r.finalPose.xM > 2.5 && r.finalPose.xM < 2.7, qPrintable(QString::number(r.finalPose.xM)));
        QVERIFY(std::abs(r.finalPose.yM) < 0.01);
        QVERIFY(std::abs(r.finalPose.headingRad) < 0.01);
        const DriveSample &last = r.trace.back();
        QVERIFY(std::abs(last.measured.vMS - 0.6) < 0.005);
        QVERIFY(std::abs(last.wheel.leftRadS - last.wheelReference.leftRadS) < 0.01 * last.wheelReference.leftRadS);
        QCOMPARE(r.leftSaturatedS, 0.0);
        QCOMPARE(r.trace.size(), std::size_t(501));
        QVERIFY(std::abs(r.distanceM - r.finalPose.xM) < 1e-3 * r.distanceM);
    }

    void turnLeftAndStop()
    {
        DriveSimParams p;
        p.durationS = 8.0;
        const CommandListResult cmds = parseCommandList(QStringLiteral("forward@0,left@3,stop@5"));
        QVERIFY(cmds.error.isEmpty());
        const DriveSimResult r = simulateDrive(p, cmds.commands);
        QVERIFY(r.error.isEmpty());
        // Left while moving first stops the chair (1 s from 0.6 m/s at 0.6 m/s2: turning while moving is not allowed),
        // then turns on the spot counterclockwise at 0.5 rad/s for about 1 s.
        QVERIFY2(r.finalPose.headingRad > 0.35 && r.finalPose.headingRad < 0.55, qPrintable(QString::number(r.finalPose.headingRad)));
        QVERIFY(std::abs(r.trace.back().measured.vMS) < 1e-3);
        QVERIFY(std::abs(r.trace.back().measured.wRadS) < 1e-3);
        // During the turn the paper's W is negative and the right wheel is the faster one.
        const DriveSample &mid = r.trace[450];
        QVERIFY(mid.measured.wRadS < -0.4);
        QVERIFY(mid.wheel.rightRadS > mid.wheel.leftRadS);
    }

    void turnWhileMovingCurvesLeft()
    {
        DriveSimParams p;
        p.durationS = 6.0;
        p.speeds.turnWhileMoving = true;
        const DriveSimResult r = simulateDrive(p, {{0.0, DriveCommand::Forward}, {2.0, DriveCommand::Left}});
        QVERIFY(r.finalPose.yM > 0.5);
        const DriveSimResult rr = simulateDrive(p, {{0.0, DriveCommand::Forward}, {2.0, DriveCommand::Right}});
        QVERIFY(rr.finalPose.yM < -0.5);
        QVERIFY(std::abs(rr.finalPose.yM + r.finalPose.yM) < 0.05); // mirror images
    }

    void pwmLimitSaturates()
    {
        DriveSimParams p;
        p.durationS = 4.0;
        p.chair.pwmLimitV = 4.0; // the right motor needs about 8 V for 0.6 m/s
        const DriveSimResult r = simulateDrive(p, {{0.0, DriveCommand::Forward}});
        QVERIFY(r.error.isEmpty());
        QVERIFY(r.rightSaturatedS > 1.0);
        for (const DriveSample &s : r.trace)
            QVERIFY(std::abs(s.rightVoltage) <= 4.0 + 1e-12);
        // The chair cannot go straight: the right wheel is slower, so it veers right.
        QVERIFY(r.finalPose.headingRad < -0.1);
    }

    void defaultGainsAreInsideTheDigitalRegion()
    {
        const ChairParams c = defaultChair();
        for (const MotorModel &m : {c.left, c.right}) {
            const auto g = defaultSpeedGains(m, 1e-3);
            const auto set = rehab::control::stableKpSet(m.transferFunction(),
                                                         {rehab::control::ControllerKind::PI, g.ki, 0.0, 1e-3});
            QVERIFY(set.kp.contains(g.kp));
        }
    }

    void commandLists()
    {
        CommandListResult r = parseCommandList(QStringLiteral(" forward@0 , right@2.5,stop@4"));
        QVERIFY(r.error.isEmpty());
        QCOMPARE(r.commands.size(), std::size_t(3));
        QCOMPARE(r.commands[1].command, DriveCommand::Right);
        QCOMPARE(r.commands[1].tS, 2.5);
        QVERIFY(!parseCommandList(QStringLiteral("jump@1")).error.isEmpty());
        QVERIFY(!parseCommandList(QStringLiteral("forward@-1")).error.isEmpty());
        QVERIFY(!parseCommandList(QStringLiteral("forward@2,stop@1")).error.isEmpty());
        QVERIFY(!parseCommandList(QStringLiteral("")).error.isEmpty());
        DriveSimParams bad;
        bad.durationS = -1.0;
        QVERIFY(!simulateDrive(bad, {}).error.isEmpty());
        bad = {};
        bad.leftGains = rehab::control::PidGains{50.0, 0.0, 0.0}; // far outside the digital region
        bad.durationS = 20.0;
        const DriveSimResult diverged = simulateDrive(bad, {{0.0, DriveCommand::Forward}});
        QVERIFY(!diverged.error.isEmpty() || diverged.leftSaturatedS > 5.0);
    }

    /// The stopping distance is the trajectory's own: from the pose at the stop command to the pose at standstill.
    void stoppingDistanceIsTheTrajectorys_data()
    {
        QTest::addColumn<QString>("commands");
        QTest::addColumn<double>("decel");
        QTest::addColumn<double>("tremor");
        QTest::newRow("forward, chair's ramp") << "forward@0,stop@4" << 0.0 << 0.0;
        QTest::newRow("forward, hard braking") << "forward@0,stop@4" << 2.0 << 0.0;
        QTest::newRow("backward, tremor damping") << "backward@0,stop@4" << 0.0 << 30.0;
        QTest::newRow("two stops") << "forward@0,stop@3,backward@6,stop@9" << 1.0 << 10.0;
    }
    void stoppingDistanceIsTheTrajectorys()
    {
        QFETCH(QString, commands);
        QFETCH(double, decel);
        QFETCH(double, tremor);
        DriveSimParams p;
        p.durationS = 14.0;
        p.recordEveryS = 0.0; // every period: the poses at the command and at standstill are samples
        if (decel > 0.0)
            p.decelerationMS2 = decel;
        p.tremorDampingPercent = tremor;
        const CommandListResult cmds = parseCommandList(commands);
        const DriveSimResult r = simulateDrive(p, cmds.commands);
        QVERIFY2(r.error.isEmpty(), qPrintable(r.error));
        const auto stopsGiven = std::count_if(cmds.commands.begin(), cmds.commands.end(),
                                              [](const TimedCommand &c) { return c.command == DriveCommand::Stop; });
        QCOMPARE(qsizetype(r.stops.size()), qsizetype(stopsGiven));
        const auto sampleAt = [&](double t) {
            return *std::min_element(r.trace.begin(), r.trace.end(), [t](const DriveSample &a, const DriveSample &b) {
                return std::abs(a.tS - t) < std::abs(b.tS - t);
            });
        };
        for (const StopDistance &s : r.stops) {
            QVERIFY(s.reached);
            const DriveSample from = sampleAt(s.commandTimeS), to = sampleAt(s.standstillTimeS);
            QCOMPARE(from.pose.xM, s.poseAtCommand.xM);
            QCOMPARE(to.pose.xM, s.poseAtStandstill.xM);
            QCOMPARE(s.speedAtCommandMS, from.measured.vMS);
            // A straight stop: the path is the displacement, but for the heading the two unequal loops turn the chair by
            // (a few mrad): a path of length L whose heading stays within dTheta of the start has a chord of at least
            // L cos(dTheta) >= L (1 - dTheta^2 / 2); the chord is never longer than the path.
            double dTheta = 0.0;
            for (const DriveSample &x : r.trace)
                if (x.tS >= s.commandTimeS && x.tS <= s.standstillTimeS)
                    dTheta = std::max(dTheta, std::abs(x.pose.headingRad - from.pose.headingRad));
            QVERIFY(dTheta < 0.01);
            const double displacement = std::hypot(to.pose.xM - from.pose.xM, to.pose.yM - from.pose.yM);
            QVERIFY2(displacement <= s.stoppingDistanceM + 1e-12
                         && displacement >= s.stoppingDistanceM * (1.0 - dTheta * dTheta / 2.0) - 1e-12,
                     qPrintable(QStringLiteral("%1 against %2, heading within %3 rad")
                                    .arg(displacement, 0, 'g', 12)
                                    .arg(s.stoppingDistanceM, 0, 'g', 12)
                                    .arg(dTheta, 0, 'g', 3)));
            QVERIFY(s.stoppingDistanceM > 0.01);
            QCOMPARE(s.stoppingTimeS, s.standstillTimeS - s.commandTimeS);
            // Standstill at period k: both wheels below 1 mm/s at the rim, and the references they followed over the
            // period before (computed at k - 1); one period earlier that was not yet so.
            const auto k = std::size_t(std::llround(s.standstillTimeS / p.samplingTimeS));
            QVERIFY(k >= 2 && k < r.trace.size());
            const auto rim = [&](const WheelSpeeds &w) {
                return std::max(std::abs(w.leftRadS), std::abs(w.rightRadS)) * p.chair.geometry.wheelRadiusM;
            };
            const auto still = [&](std::size_t i) {
                return rim(r.trace[i].wheel) < StandstillSpeedMS && rim(r.trace[i - 1].wheelReference) < StandstillSpeedMS;
            };
            QVERIFY(still(k));
            QVERIFY(!still(k - 1));
        }
    }

    /// From a steady speed v0, "stop" ramps the reference down at a: the reference travels v0^2 / (2 a), and each wheel's
    /// PI loop lags it by 1 / Kv, Kv = Km Ki (the velocity constant of a type-1 loop: lim (z - 1)/Ts C(z) G(z) = Ki Km,
    /// with G's DC gain Km). The lag of the error is the whole extra distance: the sum of (v - r) Ts over the stop is
    /// v0 / Kv, V being the mean of the wheels. What remains is the period the ramp starts in (at most v0 Ts) and the
    /// tail after standstill (below 1 mm/s, decaying with the loops' poles at 4/0.25 s = 16 /s: under 1 mm/s x 1/16 s).
    void pureDecelerationRampIsVSquaredOverTwoA_data()
    {
        QTest::addColumn<double>("v0");
        QTest::addColumn<double>("a");
        QTest::newRow("0.6 m/s at 0.6 m/s2") << 0.6 << 0.6;
        QTest::newRow("0.6 m/s at 2 m/s2") << 0.6 << 2.0;
        QTest::newRow("1.2 m/s at 0.4 m/s2") << 1.2 << 0.4;
        QTest::newRow("0.3 m/s at 1 m/s2") << 0.3 << 1.0;
    }
    void pureDecelerationRampIsVSquaredOverTwoA()
    {
        QFETCH(double, v0);
        QFETCH(double, a);
        DriveSimParams p;
        p.speeds.cruiseSpeedMS = v0;
        p.decelerationMS2 = a;
        p.durationS = 5.0 + v0 / a + 3.0;
        const DriveSimResult r = simulateDrive(p, {{0.0, DriveCommand::Forward}, {5.0, DriveCommand::Stop}});
        QVERIFY2(r.error.isEmpty(), qPrintable(r.error));
        QCOMPARE(r.stops.size(), std::size_t(1));
        const StopDistance &s = r.stops.front();
        QVERIFY(s.reached);
        QVERIFY(std::abs(s.speedAtCommandMS - v0) < 1e-6); // steady before the stop
        QCOMPARE(r.leftSaturatedS + r.rightSaturatedS, 0.0); // linear loops: the lag argument holds
        const double kvLeft = p.chair.left.gainRadSPerV * r.leftGains.ki;
        const double kvRight = p.chair.right.gainRadSPerV * r.rightGains.ki;
        const double lagS = 0.5 * (1.0 / kvLeft + 1.0 / kvRight);
        const double ramp = v0 * v0 / (2.0 * a);
        QVERIFY(s.stoppingDistanceM > ramp); // never shorter than the reference's own ramp
        const double tolerance = v0 * p.samplingTimeS + StandstillSpeedMS / 16.0;
        QVERIFY2(std::abs(s.stoppingDistanceM - (ramp + v0 * lagS)) <= tolerance,
                 qPrintable(QStringLiteral("distance %1 m, v0^2/(2a) %2 m, lag %3 m, tolerance %4 m")
                                .arg(s.stoppingDistanceM, 0, 'g', 8)
                                .arg(ramp, 0, 'g', 8)
                                .arg(v0 * lagS, 0, 'g', 8)
                                .arg(tolerance, 0, 'g', 3)));
        // The time: the ramp v0 / a and the loops' settling into the 1 mm/s band after it.
        QVERIFY(s.stoppingTimeS > v0 / a && s.stoppingTimeS < v0 / a + 1.0);
    }

    /// Harder braking stops shorter; tremor damping stops longer, by at most v0 tau (a first-order lag's mean delay).
    void decelerationAndTremorDamping()
    {
        const auto stopFrom = [](std::optional<double> decel, double tremor) {
            DriveSimParams p;
            p.durationS = 12.0;
            p.decelerationMS2 = decel;
            p.tremorDampingPercent = tremor;
            const DriveSimResult r = simulateDrive(p, {{0.0, DriveCommand::Forward}, {5.0, DriveCommand::Stop}});
            return r.stops.empty() ? StopDistance{} : r.stops.front();
        };
        const StopDistance base = stopFrom(std::nullopt, 0.0);
        const StopDistance same = stopFrom(0.6, 0.0); // the chair's ramp, given
        QCOMPARE(same.stoppingDistanceM, base.stoppingDistanceM);
        QVERIFY(stopFrom(1.2, 0.0).stoppingDistanceM < base.stoppingDistanceM);
        QVERIFY(stopFrom(0.3, 0.0).stoppingDistanceM > base.stoppingDistanceM);
        double previous = base.stoppingDistanceM;
        for (const double pct : {10.0, 40.0, 100.0}) {
            const StopDistance d = stopFrom(std::nullopt, pct);
            QVERIFY(d.reached);
            QVERIFY2(d.stoppingDistanceM > previous, qPrintable(QString::number(pct)));
            QVERIFY(d.stoppingDistanceM <= base.stoppingDistanceM + 0.6 * pct / 100.0 * TremorDampingFullScaleS + 1e-3);
            previous = d.stoppingDistanceM;
        }
    }

    void stopsThatDoNotReachStandstill()
    {
        DriveSimParams p;
        p.durationS = 6.2;
        const DriveSimResult r = simulateDrive(p, parseCommandList(QStringLiteral("stop@0,forward@1,stop@3,forward@3.2,stop@6")).commands);
        QVERIFY(r.error.isEmpty());
        QCOMPARE(r.stops.size(), std::size_t(3));
        QVERIFY(r.stops[0].reached); // standing already: 0 m at once
        QCOMPARE(r.stops[0].stoppingDistanceM, 0.0);
        QCOMPARE(r.stops[0].stoppingTimeS, 0.0);
        QVERIFY(!r.stops[1].reached); // "forward" again after 0.2 s
        QVERIFY(std::abs(r.stops[1].stoppingTimeS - 0.2) < 1e-9);
        QVERIFY(r.stops[1].stoppingDistanceM > 0.05);
        QVERIFY(!r.stops[2].reached); // the run ends 0.2 s after it
        QVERIFY(std::abs(r.stops[2].standstillTimeS - 6.2) < 1e-9);
    }

    void rampAndDampingOptionsAreChecked_data()
    {
        QTest::addColumn<double>("accel");
        QTest::addColumn<double>("decel");
        QTest::addColumn<double>("tremor");
        QTest::addColumn<QString>("message");
        QTest::newRow("zero deceleration") << 0.6 << 0.0 << 0.0 << "deceleration";
        QTest::newRow("negative acceleration") << -1.0 << 0.6 << 0.0 << "acceleration";
        QTest::newRow("deceleration too high") << 0.6 << 5.5 << 0.0 << "at most 5";
        QTest::newRow("damping above 100 %") << 0.6 << 0.6 << 101.0 << "tremor damping";
        QTest::newRow("damping NaN") << 0.6 << 0.6 << std::nan("") << "tremor damping";
    }
    void rampAndDampingOptionsAreChecked()
    {
        QFETCH(double, accel);
        QFETCH(double, decel);
        QFETCH(double, tremor);
        QFETCH(QString, message);
        DriveSimParams p;
        p.accelerationMS2 = accel;
        p.decelerationMS2 = decel;
        p.tremorDampingPercent = tremor;
        const auto e = validateDriveSimParams(p);
        QVERIFY(e.has_value());
        QVERIFY2(e->contains(message), qPrintable(*e));
    }
};

QTEST_APPLESS_MAIN(TstDriveSimulator)
#include "tst_drive_simulator.moc"
