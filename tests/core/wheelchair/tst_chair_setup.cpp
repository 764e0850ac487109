// SPDX-License-Identifier: GPL-3.0-or-later
// The chair setup: the motor speed-loop step against the stability regions and closed forms, and its chair file.
#include "core/io/chair_file.h"
#include "core/wheelchair/chair_setup.h"

#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

using namespace rehab;
using namespace rehab::wheelchair;

class TestChairSetup : public QObject {
    Q_OBJECT
private slots:
    void defaultLoopsSettleOnTheCruiseStep()
    {
        const ChairSetup s = defaultChairSetup();
        QVERIFY(!validateChairSetup(s));
        for (MotorSide side : {MotorSide::Left, MotorSide::Right}) {
            MotorStepSpec spec;
            spec.stepRadS = cruiseShaftSpeedRadS(s);
            spec.pwmLimitV = s.chair.pwmLimitV;
            const MotorStepResult r = simulateMotorStep(s.motor(side), s.loop(side), spec);
            QVERIFY2(r.error.isEmpty(), qPrintable(r.error));
            QVERIFY(!r.diverged);
            QVERIFY(r.metrics.settled);
            QVERIFY(std::abs(r.metrics.steadyStateError) < 1e-3 * spec.stepRadS);
            QCOMPARE(r.t.size(), std::size_t(1001));
        }
        QVERIFY(std::abs(cruiseShaftSpeedRadS(s) - 0.6 / 0.17 * 32.0) < 1e-12);
    }

    void proportionalLoopHasTheClosedFormOffset()
    {
        // P only: y_ss = K Kp / (1 + K Kp) r, exactly, for the discrete loop too (DC gain of the ZOH plant is K).
        ChairSetup s = defaultChairSetup();
        s.leftLoop.controller = control::ControllerKind::P;
        s.leftLoop.gains = {0.05, 123.0, 4.0}; // Ki and Kd must be ignored
        MotorStepSpec spec;
        spec.stepRadS = 50.0;
        spec.durationS = 2.0;
        const MotorStepResult r = simulateMotorStep(s.chair.left, s.leftLoop, spec);
        const double k = s.chair.left.gainRadSPerV * 0.05;
        QVERIFY(std::abs(r.metrics.finalValue - 50.0 * k / (1.0 + k)) < 1e-9);
        QCOMPARE(r.saturatedS, 0.0);
    }

    void divergesExactlyOutsideTheDigitalKpSet()
    {
        // The simulated loop and the Routh analysis are independent: a Kp just inside the digital set settles
        // (eventually), just outside grows. PWM limit huge so the loop stays linear.
        for (control::ControllerKind kind : {control::ControllerKind::P, control::ControllerKind::PI, control::ControllerKind::PID}) {
            ChairSetup s = defaultChairSetup();
            MotorLoopSetup loop = s.leftLoop;
            loop.controller = kind;
            loop.gains.kd = 1e-4;
            loop.samplingTimeS = 5e-3;
            const auto set = control::stableKpSet(s.chair.left.transferFunction(), loop.family(true));
            QVERIFY2(set.error.isEmpty(), qPrintable(set.error));
            QVERIFY(!set.kp.empty());
            const double hi = set.kp.intervals.back().hi;
            QVERIFY(std::isfinite(hi));
            MotorStepSpec spec;
            spec.stepRadS = 1.0;
            spec.durationS = 20.0;
            spec.pwmLimitV = 1e30;
            loop.gains.kp = hi * 0.95;
            QVERIFY(!simulateMotorStep(s.chair.left, loop, spec).diverged);
            loop.gains.kp = hi * 1.05;
            QVERIFY(simulateMotorStep(s.chair.left, loop, spec).diverged);
        }
    }

    void refusesWhatCannotBeSimulated()
    {
        ChairSetup s = defaultChairSetup();
        MotorLoopSetup loop = s.leftLoop;
        loop.samplingTimeS = 0.0;
        QVERIFY(!simulateMotorStep(s.chair.left, loop, {}).error.isEmpty());
        loop = s.leftLoop;
        loop.gains.kp = NAN;
        QVERIFY(!simulateMotorStep(s.chair.left, loop, {}).error.isEmpty());
        QVERIFY(!simulateMotorStep({-1.0, 0.1}, s.leftLoop, {}).error.isEmpty());
        s.leftLoop.gains.ki = INFINITY;
        QVERIFY(validateChairSetup(s));
    }

    void chairFileKeepsTheWholeSetup()
    {
        ChairSetup s = defaultChairSetup();
        s.name = QStringLiteral("Cadeira 2");
        s.chair.left = {28.5, 0.12};
        s.rightLoop.controller = control::ControllerKind::PID;
        s.rightLoop.gains = {0.2, 3.0, 0.001};
        s.sipPuff.threshold = 0.3;
        s.speeds.cruiseSpeedMS = 0.8;
        s.speeds.turnWhileMoving = true;
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("c.json"));
        QVERIFY(!io::writeChairFile(path, io::chairConfigOf(s)));
        const auto r = io::readChairFile(path);
        QVERIFY2(r.config, qPrintable(r.error));
        const ChairSetup back = io::chairSetupOf(*r.config);
        QCOMPARE(back.name, s.name);
        QCOMPARE(back.chair.left.gainRadSPerV, 28.5);
        QCOMPARE(back.chair.left.timeConstantS, 0.12);
        QVERIFY(back.rightLoop.controller == control::ControllerKind::PID);
        QCOMPARE(back.rightLoop.gains.kd, double(0.001f)); // as the DSP holds it: float32
        // The active driving profile's values come back exact (the file keeps the profile's doubles; the DSP's set
        // holds them as float32).
        QCOMPARE(back.sipPuff.threshold, s.sipPuff.threshold);
        QCOMPARE(back.speeds.cruiseSpeedMS, 0.8);
        QCOMPARE(device::dsp::paramValue(io::chairConfigOf(back).values, "cruise_speed_m_s"), double(0.8f));
        QCOMPARE(back.chair.gearRatio, 32.0);
        QVERIFY(back.speeds.turnWhileMoving);
        // Version 1 (no motors): the paper's motors.
        const auto v1 = io::chairFromJson(R"({"format":"rehab-workbench/chair","version":1,"parameters":{"gear_ratio":20}})");
        QVERIFY(v1.config);
        QCOMPARE(io::chairSetupOf(*v1.config).chair.right.gainRadSPerV, paperRightMotor().gainRadSPerV);
        QVERIFY(!io::chairSetupOf(*v1.config).speeds.turnWhileMoving);
        QVERIFY(!io::chairFromJson(R"({"format":"rehab-workbench/chair","version":2,"commands":{"turn_while_moving":1}})").config);
        const auto bad = io::chairFromJson(
            R"({"format":"rehab-workbench/chair","version":2,"motors":{"left":{"gain_rad_s_per_v":-3,"time_constant_s":0.1}}})");
        QVERIFY(!bad.config);
        QVERIFY(bad.error.contains(QLatin1String("left")));
        const auto badKind = io::chairFromJson(
            R"({"format":"rehab-workbench/chair","version":2,"motors":{"right":{"gain_rad_s_per_v":3,"time_constant_s":0.1,"controller":"lqr"}}})");
        QVERIFY(!badKind.config);
    }

    /// The limits are float32 values, as the chair holds them: the float nearest 1.2 m (1.20000005) and the float
    /// nearest 0.01 are inside, a file written from what the chair holds at its limits reads back; the next float
    /// above a limit is outside.
    void chairFileLimitsAreTheDevicesFloats_data()
    {
        QTest::addColumn<QString>("key");
        QTest::addColumn<double>("value");
        QTest::addColumn<bool>("accepted");
        QTest::newRow("track width f32(1.2)") << QStringLiteral("track_width_m") << double(1.2f) << true;
        QTest::newRow("track width 1.2") << QStringLiteral("track_width_m") << 1.2 << true;
        QTest::newRow("track width next float") << QStringLiteral("track_width_m") << double(std::nextafter(1.2f, 2.0f)) << false;
        QTest::newRow("threshold f32(0.01)") << QStringLiteral("sp_threshold") << double(0.01f) << true;
        QTest::newRow("threshold previous float") << QStringLiteral("sp_threshold") << double(std::nextafter(0.01f, 0.0f)) << false;
        QTest::newRow("threshold f32(0.95)") << QStringLiteral("sp_threshold") << double(0.95f) << true;
    }

    void chairFileLimitsAreTheDevicesFloats()
    {
        QFETCH(QString, key);
        QFETCH(double, value);
        QFETCH(bool, accepted);
        QJsonObject params{{key, value}};
        if (key == QLatin1String("sp_threshold"))
            params.insert(QStringLiteral("sp_hysteresis"), 0.005); // below any threshold tried
        const QJsonObject file{{QStringLiteral("format"), QStringLiteral("rehab-workbench/chair")},
                               {QStringLiteral("version"), 2},
                               {QStringLiteral("parameters"), params}};
        const auto r = io::chairFromJson(QJsonDocument(file).toJson());
        QCOMPARE(bool(r.config), accepted);
        if (accepted)
            QCOMPARE(device::dsp::paramValue(r.config->values, qPrintable(key)), double(float(value))); // as the chair holds it
        else
            QVERIFY2(r.error.contains(key), qPrintable(r.error));
    }
};

QTEST_GUILESS_MAIN(TestChairSetup)
#include "tst_chair_setup.moc"
