// SPDX-License-Identifier: GPL-3.0-or-later
// The motor family of a speed loop: a zero spread is the single motor step bit for bit; the exact boundary counts.
#include "core/control/stability_region.h"
#include "core/wheelchair/chair_setup.h"
#include "core/wheelchair/motor_family.h"

#include <QTest>

#include <atomic>
#include <cmath>

using namespace rehab;
using namespace rehab::control;
using namespace rehab::wheelchair;

namespace {
/// The default chair's left loop as the view runs it: the cruise step of 1 s at the PWM limit.
MotorFamilySpec motorFamilyOfLeftLoop(ControllerKind kind, double kp, double ki, double kd, double delayS)
{
    const ChairSetup setup = defaultChairSetup();
    MotorFamilySpec s;
    s.nominal = setup.motor(MotorSide::Left);
    s.loop = setup.loop(MotorSide::Left);
    s.loop.controller = kind;
    s.loop.gains = {kp, ki, kd};
    s.loop.computationDelayS = delayS;
    s.step.stepRadS = cruiseShaftSpeedRadS(setup);
    s.step.durationS = 1.0;
    s.step.pwmLimitV = setup.chair.pwmLimitV;
    return s;
}

/// The largest finite upper end of a stable Kp set (the boundary a too-high Kp crosses).
double upperKpBoundary(const GainSet &set)
{
    double hi = NAN;
    for (const GainInterval &iv : set.intervals)
        if (std::isfinite(iv.hi) && !(iv.hi <= hi))
            hi = iv.hi;
    return hi;
}
} // namespace

class TestMotorFamily : public QObject {
    Q_OBJECT
private slots:
    void zeroSpreadIsTheSingleStep_data()
    {
        QTest::addColumn<int>("kindIndex"); // ControllerKind (a unity batch may declare the metatype)
        QTest::addColumn<double>("kp");
        QTest::addColumn<double>("ki");
        QTest::addColumn<double>("kd");
        QTest::addColumn<double>("delayS");
        QTest::addColumn<bool>("grid");
        QTest::newRow("P") << int(ControllerKind::P) << 0.05 << 0.0 << 0.0 << 0.0 << false;
        QTest::newRow("PI") << int(ControllerKind::PI) << 0.08 << 1.5 << 0.0 << 0.0 << false;
        QTest::newRow("PI, saturating") << int(ControllerKind::PI) << 1.0 << 20.0 << 0.0 << 0.0 << true;
        QTest::newRow("PID, 300 us delay") << int(ControllerKind::PID) << 0.08 << 1.5 << 2e-4 << 3e-4 << true;
    }
    void zeroSpreadIsTheSingleStep()
    {
        QFETCH(int, kindIndex);
        const auto kind = ControllerKind(kindIndex);
        QFETCH(double, kp);
        QFETCH(double, ki);
        QFETCH(double, kd);
        QFETCH(double, delayS);
        QFETCH(bool, grid);
        const FamilySampling sampling = grid ? FamilySampling::Grid : FamilySampling::MonteCarlo;
        MotorFamilySpec s = motorFamilyOfLeftLoop(kind, kp, ki, kd, delayS);
        s.gainSpreadPct = 0.0;
        s.timeConstantSpreadPct = 0.0;
        s.sampling = sampling;
        s.samples = 7;
        s.gridPoints = 3;
        const MotorStepResult single = simulateMotorStep(s.nominal, s.loop, s.step);
        QVERIFY(single.error.isEmpty());
        QVERIFY(!single.diverged);
        const MotorFamilyResult r = runMotorFamily(s);
        QVERIFY2(r.ok(), qPrintable(r.error));
        QCOMPARE(r.members.size(), sampling == FamilySampling::Grid ? std::size_t(10) : std::size_t(7));
        QCOMPARE(r.unstable, std::size_t(0));
        // exactly, not within a tolerance: every member runs the single step's loop on the same motor
        QCOMPARE(r.envelope.t, single.t);
        QCOMPARE(r.envelope.yMin, single.speedRadS);
        QCOMPARE(r.envelope.yMax, single.speedRadS);
        QCOMPARE(r.envelope.uMin, single.voltageV);
        QCOMPARE(r.envelope.uMax, single.voltageV);
        for (const MotorFamilyMember &m : r.members) {
            QCOMPARE(m.motor.gainRadSPerV, s.nominal.gainRadSPerV);
            QCOMPARE(m.motor.timeConstantS, s.nominal.timeConstantS);
            QVERIFY(m.stable);
            QCOMPARE(m.metrics.overshootPct, single.metrics.overshootPct);
            QCOMPARE(m.metrics.settled, single.metrics.settled);
            QCOMPARE(m.saturatedS, single.saturatedS);
        }
        if (single.metrics.settled)
            QCOMPARE(r.worstSettlingS, single.metrics.settlingTimeS);
        QCOMPARE(r.worstOvershootPct, single.metrics.overshootPct);
    }

    /// Kp between the boundary of the family's weakest corner (K high, T short) and the nominal's: the nominal is
    /// stable, that corner is not, and every member is stable exactly when chair_study's stable Kp set holds its Kp.
    void cornerBeyondTheBoundaryIsUnstable_data()
    {
        QTest::addColumn<int>("kindIndex"); // ControllerKind (a unity batch may declare the metatype)
        QTest::addColumn<double>("ki");
        QTest::newRow("P") << int(ControllerKind::P) << 0.0;
        QTest::newRow("PI") << int(ControllerKind::PI) << 5.0;
    }
    void cornerBeyondTheBoundaryIsUnstable()
    {
        QFETCH(int, kindIndex);
        const auto kind = ControllerKind(kindIndex);
        QFETCH(double, ki);
        MotorFamilySpec s = motorFamilyOfLeftLoop(kind, 0.0, ki, 0.0, 0.0);
        s.gainSpreadPct = 20.0;
        s.timeConstantSpreadPct = 20.0;
        s.sampling = FamilySampling::Grid;
        s.gridPoints = 2;
        const MotorModel corner{s.nominal.gainRadSPerV * 1.2, s.nominal.timeConstantS * 0.8};
        const double nominalHi = upperKpBoundary(stableKpSet(s.nominal.transferFunction(), s.loop.family(true)).kp);
        const double cornerHi = upperKpBoundary(stableKpSet(corner.transferFunction(), s.loop.family(true)).kp);
        QVERIFY(std::isfinite(nominalHi) && std::isfinite(cornerHi));
        QVERIFY(cornerHi < nominalHi);
        s.loop.gains.kp = 0.5 * (cornerHi + nominalHi);

        const MotorFamilyResult r = runMotorFamily(s);
        QVERIFY2(r.ok(), qPrintable(r.error));
        QCOMPARE(r.members.size(), std::size_t(5));
        QVERIFY(r.members[0].stable); // the nominal
        std::size_t unstable = 0;
        bool cornerSeen = false;
        for (const MotorFamilyMember &m : r.members) {
            MotorLoopSetup loop = s.loop;
            const bool exact = stableKpSet(m.motor.transferFunction(), loop.family(true)).kp.contains(loop.gains.kp);
            QCOMPARE(m.stable, exact);
            unstable += exact ? 0 : 1;
            if (m.motor.gainRadSPerV == corner.gainRadSPerV && m.motor.timeConstantS == corner.timeConstantS) {
                cornerSeen = true;
                QVERIFY(!m.stable);
            }
        }
        QVERIFY(cornerSeen);
        QVERIFY(unstable >= 1);
        QCOMPARE(r.unstable, unstable);
        // the envelope is of the stable members only: the PWM limit keeps a runaway bounded, it must not widen it
        QVERIFY(!r.envelope.t.empty());
    }

    /// The preview of the view: the first n motors of a seeded draw are the draw of n.
    void firstOfTheDrawIsTheSmallerDraw()
    {
        MotorFamilySpec s = motorFamilyOfLeftLoop(ControllerKind::PI, 0.08, 1.5, 0.0, 0.0);
        s.samples = 300;
        s.seed = 7;
        const MotorFamilyResult all = runMotorFamily(s);
        s.samples = 100;
        const MotorFamilyResult first = runMotorFamily(s);
        QVERIFY(all.ok() && first.ok());
        QCOMPARE(first.members.size(), std::size_t(100));
        for (std::size_t i = 0; i < first.members.size(); ++i) {
            QCOMPARE(first.members[i].motor.gainRadSPerV, all.members[i].motor.gainRadSPerV);
            QCOMPARE(first.members[i].motor.timeConstantS, all.members[i].motor.timeConstantS);
        }
        // drawn within the spreads, and not all the same
        double kLo = 1e300, kHi = 0;
        for (const MotorFamilyMember &m : all.members) {
            QVERIFY(m.motor.gainRadSPerV >= s.nominal.gainRadSPerV * 0.9 && m.motor.gainRadSPerV <= s.nominal.gainRadSPerV * 1.1);
            QVERIFY(m.motor.timeConstantS >= s.nominal.timeConstantS * 0.9 && m.motor.timeConstantS <= s.nominal.timeConstantS * 1.1);
            kLo = std::min(kLo, m.motor.gainRadSPerV);
            kHi = std::max(kHi, m.motor.gainRadSPerV);
        }
        QVERIFY(kHi - kLo > 0.15 * s.nominal.gainRadSPerV);
        // a wider family's band holds the narrower one's
        for (std::size_t k = 0; k < first.envelope.t.size(); ++k) {
            QVERIFY(all.envelope.yMin[k] <= first.envelope.yMin[k]);
            QVERIFY(all.envelope.yMax[k] >= first.envelope.yMax[k]);
        }
        QVERIFY(all.envelope.yMax[100] > all.envelope.yMin[100]);
    }

    void refusesWrongSpreadsAndStopsWhenCancelled()
    {
        MotorFamilySpec s = motorFamilyOfLeftLoop(ControllerKind::PI, 0.08, 1.5, 0.0, 0.0);
        s.gainSpreadPct = 100.0;
        QVERIFY(!runMotorFamily(s).ok());
        s.gainSpreadPct = -1.0;
        QVERIFY(!runMotorFamily(s).ok());
        s.gainSpreadPct = 10.0;
        s.samples = 0;
        QVERIFY(!runMotorFamily(s).ok());
        s.samples = 500;
        const std::atomic<bool> cancelled{true};
        const MotorFamilyResult r = runMotorFamily(s, &cancelled);
        QVERIFY(!r.ok());
        QVERIFY(r.members.empty());
    }
};

QTEST_GUILESS_MAIN(TestMotorFamily)
#include "tst_motor_family.moc"
