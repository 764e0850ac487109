// SPDX-License-Identifier: GPL-3.0-or-later
// Tests of the chair's kinematics (the paper's sign convention, both ways) and of the pose integration.
#include "core/wheelchair/kinematics.h"
#include "core/wheelchair/motor_model.h"

#include <QtTest>

#include <cmath>
#include <numbers>

using namespace rehab::wheelchair;

class TstKinematics : public QObject {
    Q_OBJECT
private slots:
    void paperEquations()
    {
        const ChairGeometry g{0.2, 0.5};
        // V = R/2 (wl + wr), W = R/D (wl - wr).
        const BodySpeed b = forwardKinematics(g, {3.0, 1.0});
        QCOMPARE(b.vMS, 0.2 / 2.0 * 4.0);
        QCOMPARE(b.wRadS, 0.2 / 0.5 * 2.0);
        // Left faster: the paper's W is positive (a turn to the right).
        QVERIFY(b.wRadS > 0.0);
    }

    void roundTrip_data()
    {
        QTest::addColumn<double>("v");
        QTest::addColumn<double>("w");
        QTest::newRow("straight") << 0.8 << 0.0;
        QTest::newRow("spin") << 0.0 << 1.1;
        QTest::newRow("arc") << -0.4 << -0.7;
    }
    void roundTrip()
    {
        QFETCH(double, v);
        QFETCH(double, w);
        const ChairGeometry g;
        const WheelSpeeds ws = inverseKinematics(g, {v, w});
        const BodySpeed b = forwardKinematics(g, ws);
        QVERIFY(std::abs(b.vMS - v) < 1e-12);
        QVERIFY(std::abs(b.wRadS - w) < 1e-12);
        // wl - wr = D W / R.
        QVERIFY(std::abs((ws.leftRadS - ws.rightRadS) - g.trackWidthM * w / g.wheelRadiusM) < 1e-12);
    }

    void poseIntegration()
    {
        // Straight: 1 m/s for 2 s along x.
        Pose p = integratePose({}, {1.0, 0.0}, 2.0);
        QVERIFY(std::abs(p.xM - 2.0) < 1e-12 && std::abs(p.yM) < 1e-12);
        // W = -0.5 (paper: a left turn) for pi s at 1 m/s: half a circle of radius 2 to the left.
        Pose q;
        for (int i = 0; i < 1000; ++i)
            q = integratePose(q, {1.0, -0.5}, std::numbers::pi / 1000.0);
        QVERIFY(std::abs(q.headingRad - std::numbers::pi / 2.0) < 1e-9);
        const Pose exact = integratePose({}, {1.0, -0.5}, std::numbers::pi);
        QVERIFY(std::abs(q.xM - exact.xM) < 1e-9);
        QVERIFY(std::abs(exact.xM - 2.0) < 1e-9);
        QVERIFY(std::abs(exact.yM - 2.0) < 1e-9);
    }

    void defaultChairIsThePaper()
    {
        const ChairParams c = defaultChair();
        QVERIFY(!validateChairParams(c));
        QVERIFY(std::abs(c.left.gainRadSPerV - 318.7 / 10.09) < 1e-12);
        QVERIFY(std::abs(c.left.timeConstantS - 1.0 / 10.09) < 1e-15);
        QVERIFY(std::abs(c.right.gainRadSPerV - 135.4 / 9.835) < 1e-12);
        const auto tf = c.left.transferFunction().normalized();
        QVERIFY(std::abs(tf.num.coefficient(0) - 318.7) < 1e-9);
        QVERIFY(std::abs(tf.den.coefficient(0) - 10.09) < 1e-12);
        // The exact ZOH stepper settles to K m * 7 V.
        MotorStepper m(c.left, 1e-3);
        for (int i = 0; i < 3000; ++i)
            m.step(7.0);
        QVERIFY(std::abs(m.speed() - 7.0 * 318.7 / 10.09) < 1e-6);
        ChairParams bad = c;
        bad.geometry.trackWidthM = 0.0;
        QVERIFY(validateChairParams(bad));
    }
};

QTEST_APPLESS_MAIN(TstKinematics)
#include "tst_kinematics.moc"
