// SPDX-License-Identifier: GPL-3.0-or-later
// The linear and angular motion responses: targets, kinematic consistency, metrics against the drive simulation.
#include "core/wheelchair/motion_response.h"

#include <QTest>

#include <cmath>

using namespace rehab::wheelchair;

class TestMotionResponse : public QObject {
    Q_OBJECT
private slots:
    void forwardReachesCruiseWithoutTurning()
    {
        const ChairSetup s = defaultChairSetup();
        const MotionStepResult r = simulateMotionStep(s, {DriveCommand::Forward, 4.0, 0.0, {}});
        QVERIFY2(r.error.isEmpty(), qPrintable(r.error));
        QVERIFY(!r.angular);
        QCOMPARE(r.targetVMS, s.speeds.cruiseSpeedMS);
        QCOMPARE(r.targetWRadS, 0.0);
        QCOMPARE(r.t.size(), std::size_t(4001));
        QVERIFY(std::abs(r.vMS.back() - s.speeds.cruiseSpeedMS) < 1e-3);
        QVERIFY(r.metrics.settled);
        // The V reference ramps at the chair's acceleration limit: it reaches cruise after V / a.
        const double rampEnd = s.speeds.cruiseSpeedMS / s.chair.maxAccelerationMS2;
        QVERIFY(r.metrics.settlingTimeS > rampEnd * 0.9);
        // Two different motors under their own loops still drive straight (within a small transient).
        QVERIFY(r.crossMotionPeak < 0.05);
        // Kinematics: V = R/2 (wl + wr) at every sample.
        for (std::size_t k = 0; k < r.t.size(); k += 97)
            QVERIFY(std::abs(r.vMS[k] - s.chair.geometry.wheelRadiusM / 2 * (r.leftWheelRadS[k] + r.rightWheelRadS[k])) < 1e-12);
    }

    void turnsOnTheSpot()
    {
        const ChairSetup s = defaultChairSetup();
        const MotionStepResult left = simulateMotionStep(s, {DriveCommand::Left, 3.0, 0.01, {}});
        QVERIFY(left.angular);
        QCOMPARE(left.targetWRadS, -s.speeds.turnRateRadS);
        QVERIFY(std::abs(left.wRadS.back() + s.speeds.turnRateRadS) < 1e-3);
        QVERIFY(left.crossMotionPeak < 0.05);
        QCOMPARE(left.t.size(), std::size_t(301));
        const MotionStepResult right = simulateMotionStep(s, {DriveCommand::Right, 3.0, 0.01, {}});
        QVERIFY(std::abs(right.wRadS.back() - s.speeds.turnRateRadS) < 1e-3);
    }

    void limitsAndErrors()
    {
        ChairSetup s = defaultChairSetup();
        s.speeds.cruiseSpeedMS = 2.5; // beyond maxSpeedMS
        const MotionStepResult r = simulateMotionStep(s, {DriveCommand::Forward, 6.0, 0.0, {}});
        QCOMPARE(r.targetVMS, s.chair.maxSpeedMS);
        QVERIFY(!simulateMotionStep(s, {DriveCommand::Stop, 1.0, 0.0, {}}).error.isEmpty());
        s.leftLoop.gains.kp = NAN;
        QVERIFY(!simulateMotionStep(s, {DriveCommand::Forward, 1.0, 0.0, {}}).error.isEmpty());
    }
};

QTEST_GUILESS_MAIN(TestMotionResponse)
#include "tst_motion_response.moc"
