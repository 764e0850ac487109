// SPDX-License-Identifier: GPL-3.0-or-later
// Tests of the drive simulation: straight runs, turns in the paper's sign convention, PWM limits, command lists.
#include "core/control/stability_region.h"
#include "core/wheelchair/drive_simulator.h"

#include <QtTest>

#include <cmath>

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
        // Left turns on the spot counterclockwise at 0.5 rad/s for about 2 s.
        QVERIFY2(r.finalPose.headingRad > 0.8 && r.finalPose.headingRad < 1.05, qPrintable(QString::number(r.finalPose.headingRad)));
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
};

QTEST_APPLESS_MAIN(TstDriveSimulator)
#include "tst_drive_simulator.moc"
