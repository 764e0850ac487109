// SPDX-License-Identifier: GPL-3.0-or-later
// Driving profiles: today's defaults, validation naming the field, the chair's profile rules, the mapping, braking, turns.
#include "core/wheelchair/chair_setup.h"
#include "core/wheelchair/chair_study.h"
#include "core/wheelchair/driving_profile.h"

#include <QtTest>

#include <cmath>
#include <functional>

using namespace rehab::wheelchair;

Q_DECLARE_METATYPE(std::function<void(DrivingProfile &)>)

namespace {
/// A profile with no default value left, none of them a short decimal.
DrivingProfile oddProfile()
{
    DrivingProfile p;
    p.name = QStringLiteral("Outdoor, slow");
    p.maxForwardSpeedMS = 0.1 + 0.2;
    p.maxReverseSpeedMS = 0.21;
    p.maxTurnRateRadS = 0.7;
    p.accelerationMS2 = 0.35;
    p.decelerationMS2 = 0.45;
    p.turnAccelerationRadS2 = 1.3;
    p.tremorDampingPercent = 37.5;
    p.pressure.sensorFullScaleHpa = 30.0;
    p.pressure.softThresholdHpa = 5.0 / 3.0;
    p.pressure.deadbandHpa = 0.4;
    p.pressure.hardThresholdHpa = 12.0;
    p.shortS = 0.4;
    p.mediumS = 0.9;
    p.longS = 1.6;
    p.toleranceS = 0.15;
    p.minGapS = 0.03;
    p.turnWhileMoving = true;
    p.brakingLimitM = 0.75;
    return p;
}
} // namespace

class TstDrivingProfile : public QObject {
    Q_OBJECT
private slots:
    /// The default chair's one profile is today's defaults exactly: the setup drives as before.
    void defaultProfileIsTodaysDefaults()
    {
        const ChairSetup s = defaultChairSetup();
        QCOMPARE(s.profiles.profiles.size(), std::size_t(1));
        QCOMPARE(s.profiles.active, 0);
        QCOMPARE(s.profiles.attendant, -1);
        QVERIFY(!s.profiles.activeProfile().name.isEmpty());
        const CommandSpeeds speeds;
        const ChairParams chair;
        const SipPuffParams sp;
        QCOMPARE(s.speeds.cruiseSpeedMS, speeds.cruiseSpeedMS);
        QCOMPARE(s.speeds.reverseSpeedMS, speeds.reverseSpeedMS);
        QCOMPARE(s.speeds.turnRateRadS, speeds.turnRateRadS);
        QCOMPARE(s.speeds.turnWhileMoving, speeds.turnWhileMoving);
        QCOMPARE(s.chair.maxAccelerationMS2, chair.maxAccelerationMS2);
        QCOMPARE(s.chair.maxAngularAccelerationRadS2, chair.maxAngularAccelerationRadS2);
        QCOMPARE(s.sipPuff.threshold, sp.threshold); // 4 hPa of 20 hPa: 0.2 exactly as the decoder's default
        QCOMPARE(s.sipPuff.hysteresis, sp.hysteresis);
        QCOMPARE(s.sipPuff.fullScale, sp.fullScale);
        QCOMPARE(s.sipPuff.shortS, sp.shortS);
        QCOMPARE(s.sipPuff.mediumS, sp.mediumS);
        QCOMPARE(s.sipPuff.longS, sp.longS);
        QCOMPARE(s.sipPuff.toleranceS, sp.toleranceS);
        QCOMPARE(s.sipPuff.minGapS, sp.minGapS);
        QCOMPARE(s.sipPuff.baselineTimeConstantS, sp.baselineTimeConstantS);
        const DrivingProfile &p = s.profiles.activeProfile();
        QCOMPARE(p.decelerationMS2, chair.maxAccelerationMS2); // today: the one V ramp both ways
        QCOMPARE(p.tremorDampingPercent, 0.0);
        QCOMPARE(p.pressure.hardThresholdHpa, 0.0);
        QVERIFY(!validateChairSetup(s));
        QVERIFY(activeProfileOf(s) == p);
    }

    void validationNamesTheField_data()
    {
        QTest::addColumn<std::function<void(DrivingProfile &)>>("edit");
        QTest::addColumn<QString>("words");
        using F = std::function<void(DrivingProfile &)>;
        QTest::newRow("no name") << F([](DrivingProfile &p) { p.name = QStringLiteral("  "); }) << "needs a name";
        QTest::newRow("long name") << F([](DrivingProfile &p) { p.name = QString(33, QLatin1Char('x')); }) << "32 characters";
        QTest::newRow("forward 0") << F([](DrivingProfile &p) { p.maxForwardSpeedMS = 0.0; }) << "maximum forward speed must be between 0.05 and 3 m/s";
        QTest::newRow("forward NaN") << F([](DrivingProfile &p) { p.maxForwardSpeedMS = std::nan(""); }) << "maximum forward speed";
        QTest::newRow("reverse 4") << F([](DrivingProfile &p) { p.maxReverseSpeedMS = 4.0; }) << "maximum reverse speed must be between 0.05 and 3 m/s";
        QTest::newRow("turn rate") << F([](DrivingProfile &p) { p.maxTurnRateRadS = 0.01; }) << "maximum turn rate must be between 0.05 and 3 rad/s";
        QTest::newRow("acceleration") << F([](DrivingProfile &p) { p.accelerationMS2 = 3.5; }) << "acceleration must be between 0.05 and 3 m/s²";
        QTest::newRow("deceleration") << F([](DrivingProfile &p) { p.decelerationMS2 = 0.0; }) << "deceleration must be between 0.05 and 3 m/s²";
        QTest::newRow("turn acceleration") << F([](DrivingProfile &p) { p.turnAccelerationRadS2 = 11.0; }) << "turn acceleration must be between 0.1 and 10 rad/s²";
        QTest::newRow("tremor") << F([](DrivingProfile &p) { p.tremorDampingPercent = 101.0; }) << "tremor damping must be between 0 and 100 %";
        QTest::newRow("full scale") << F([](DrivingProfile &p) { p.pressure.sensorFullScaleHpa = 0.0; }) << "sensor's full scale must be between 1 and 500 hPa";
        QTest::newRow("soft") << F([](DrivingProfile &p) { p.pressure.softThresholdHpa = 19.5; }) << "soft threshold must be between 0.2 and 19 hPa";
        QTest::newRow("deadband") << F([](DrivingProfile &p) { p.pressure.deadbandHpa = 4.0; }) << "deadband must be at least 0 hPa, below the soft threshold (4 hPa)";
        QTest::newRow("hard below soft") << F([](DrivingProfile &p) { p.pressure.hardThresholdHpa = 3.0; }) << "hard threshold must be 0 hPa (none) or above the soft threshold (4 hPa)";
        QTest::newRow("hard above scale") << F([](DrivingProfile &p) { p.pressure.hardThresholdHpa = 21.0; }) << "below the sensor's full scale (20 hPa)";
        QTest::newRow("hard at the scale") << F([](DrivingProfile &p) { p.pressure.hardThresholdHpa = 20.0; }) << "which a saturated sensor reads";
        QTest::newRow("short") << F([](DrivingProfile &p) { p.shortS = 0.05; }) << "short window must be a whole number of milliseconds between 0.1 and 5 s";
        QTest::newRow("medium fraction of ms") << F([](DrivingProfile &p) { p.mediumS = 1.0005; }) << "medium window must be a whole number";
        QTest::newRow("long") << F([](DrivingProfile &p) { p.longS = 6.0; }) << "long window";
        QTest::newRow("tolerance") << F([](DrivingProfile &p) { p.toleranceS = 0.0; }) << "window tolerance";
        QTest::newRow("gap") << F([](DrivingProfile &p) { p.minGapS = -0.01; }) << "minimum gap";
        QTest::newRow("order") << F([](DrivingProfile &p) { p.mediumS = 0.4; }) << "short < medium < long";
        QTest::newRow("overlap") << F([](DrivingProfile &p) { p.toleranceS = 0.3; }) << "Profile \"Standard\"";
        QTest::newRow("braking limit") << F([](DrivingProfile &p) { p.brakingLimitM = 0.0; }) << "braking-distance limit must be between 0.1 and 20 m";
    }
    void validationNamesTheField()
    {
        QFETCH(std::function<void(DrivingProfile &)>, edit);
        QFETCH(QString, words);
        QVERIFY(!validateDrivingProfile(defaultDrivingProfile()));
        QVERIFY(!validateDrivingProfile(oddProfile()));
        DrivingProfile p = defaultDrivingProfile();
        edit(p);
        const auto e = validateDrivingProfile(p);
        QVERIFY(e);
        QVERIFY2(e->contains(words), qPrintable(*e));
    }

    void chairProfileRules()
    {
        ChairProfiles c;
        QVERIFY(!validateChairProfiles(c));
        c.profiles.clear();
        QVERIFY(validateChairProfiles(c)->contains(QStringLiteral("1 to 8")));
        for (int i = 0; i < MaxProfiles; ++i) {
            DrivingProfile p = oddProfile();
            p.name = QStringLiteral("P%1").arg(i);
            c.profiles.push_back(p);
        }
        c.attendant = MaxProfiles - 1;
        QVERIFY(!validateChairProfiles(c));
        c.profiles.push_back(oddProfile());
        QVERIFY(validateChairProfiles(c)->contains(QStringLiteral("this one has 9")));
        c.profiles.pop_back();
        c.profiles[3].name = QStringLiteral("p1 "); // names compare trimmed, case-folded
        QVERIFY(validateChairProfiles(c)->contains(QStringLiteral("Two driving profiles")));
        c.profiles[3].name = QStringLiteral("P3");
        c.active = 8;
        QVERIFY(validateChairProfiles(c)->contains(QStringLiteral("Exactly one")));
        c.active = 2;
        c.attendant = 8;
        QVERIFY(validateChairProfiles(c)->contains(QStringLiteral("attendant")));
        c.attendant = -1;
        QVERIFY(!validateChairProfiles(c));
        QCOMPARE(c.indexOf(QStringLiteral("P5")), 5);
        QCOMPARE(c.indexOf(QStringLiteral("none")), -1);
        c.profiles[4].brakingLimitM = 50.0; // any profile's field, not only the active one's
        QVERIFY(validateChairProfiles(c)->contains(QStringLiteral("Profile \"P4\"")));
    }

    /// The setup, the drive simulation, the decoder and the study all see the profile's numbers; back bit for bit.
    void mappingBothWays()
    {
        ChairSetup s = defaultChairSetup();
        const DrivingProfile p = oddProfile();
        applyProfile(s, p);
        QCOMPARE(s.speeds.cruiseSpeedMS, p.maxForwardSpeedMS);
        QCOMPARE(s.speeds.reverseSpeedMS, p.maxReverseSpeedMS);
        QCOMPARE(s.speeds.turnRateRadS, p.maxTurnRateRadS);
        QVERIFY(s.speeds.turnWhileMoving);
        QCOMPARE(s.chair.maxAccelerationMS2, p.accelerationMS2);
        QCOMPARE(s.chair.maxAngularAccelerationRadS2, p.turnAccelerationRadS2);
        QCOMPARE(s.sipPuff.threshold, fractionOfFullScale(p.pressure.softThresholdHpa, p.pressure));
        QCOMPARE(s.sipPuff.hysteresis, 0.4 / 30.0);
        QCOMPARE(s.sipPuff.longS, 1.6);
        QCOMPARE(s.sipPuff.fullScale, 1.0); // the sensor's raw scale is the chair's
        QCOMPARE(s.sipPuff.hardThreshold, fractionOfFullScale(p.pressure.hardThresholdHpa, p.pressure)); // the decoder's
        QVERIFY(s.sipPuff.hardThreshold > 0.0);
        s.profiles.activeProfile() = p;
        QVERIFY(activeProfileOf(s) == p);
        s.speeds.cruiseSpeedMS = 0.9; // an edit of the setup is the active profile's edit
        s.sipPuff.threshold = 0.25;
        const DrivingProfile edited = activeProfileOf(s);
        QCOMPARE(edited.maxForwardSpeedMS, 0.9);
        QCOMPARE(edited.pressure.softThresholdHpa, 0.25 * 30.0);
        QCOMPARE(edited.pressure.hardThresholdHpa, p.pressure.hardThresholdHpa);
        s.sipPuff.hardThreshold = 0.0; // the hard level turned off in the setup (e.g. the Device view): the profile's too
        QCOMPARE(activeProfileOf(s).pressure.hardThresholdHpa, 0.0);
        QCOMPARE(edited.decelerationMS2, p.decelerationMS2);

        DriveSimParams sim;
        applyToDriveSim(sim, p);
        QCOMPARE(sim.speeds.cruiseSpeedMS, p.maxForwardSpeedMS);
        QCOMPARE(*sim.accelerationMS2, p.accelerationMS2);
        QCOMPARE(*sim.decelerationMS2, p.decelerationMS2);
        QCOMPARE(sim.tremorDampingPercent, p.tremorDampingPercent);
        QCOMPARE(sim.chair.maxAngularAccelerationRadS2, p.turnAccelerationRadS2);

        ChairStudySpec spec;
        applyProfile(spec, p);
        QCOMPARE(*spec.decelerationMS2, p.decelerationMS2);
        QCOMPARE(spec.tremorDampingPercent, p.tremorDampingPercent);
        QVERIFY(spec.braking);
        QCOMPARE(spec.braking->limitM, p.brakingLimitM);
        QCOMPARE(spec.braking->forwardTopSpeedMS, p.maxForwardSpeedMS);
        QCOMPARE(spec.braking->reverseTopSpeedMS, p.maxReverseSpeedMS);
        QCOMPARE(spec.braking->decelerationMS2, p.decelerationMS2);
        QCOMPARE(spec.braking->tremorDampingPercent, p.tremorDampingPercent);
    }

    void selectingAProfileKeepsTheEdits()
    {
        ChairSetup s = defaultChairSetup();
        DrivingProfile q = oddProfile();
        s.profiles.profiles.push_back(q);
        s.speeds.cruiseSpeedMS = 0.8; // edit of the active "Standard"
        QVERIFY(selectProfile(s, 1));
        QCOMPARE(s.profiles.active, 1);
        QCOMPARE(s.speeds.cruiseSpeedMS, q.maxForwardSpeedMS);
        QCOMPARE(s.profiles.profiles[0].maxForwardSpeedMS, 0.8);
        QVERIFY(selectProfile(s, 0));
        QCOMPARE(s.speeds.cruiseSpeedMS, 0.8);
        QVERIFY(s.profiles.profiles[1] == q);
        QVERIFY(!selectProfile(s, 2));
        QCOMPARE(s.profiles.active, 0);
    }

    /// Each profile's braking check: from its top speeds at its deceleration (and its tremor damping) against its
    /// limit, by the study's brakingCheck.
    void brakingCheckPerProfile_data()
    {
        QTest::addColumn<double>("forward");
        QTest::addColumn<double>("decel");
        QTest::addColumn<double>("tremor");
        QTest::addColumn<double>("limit");
        QTest::addColumn<bool>("over");
        // v^2 / (2 a): 1.2 m/s at 0.3 m/s2 is 2.4 m; at 1.5 m/s2 0.48 m.
        QTest::newRow("gentle deceleration over 1 m") << 1.2 << 0.3 << 0.0 << 1.0 << true;
        QTest::newRow("firm deceleration within 1 m") << 1.2 << 1.5 << 0.0 << 1.0 << false;
        QTest::newRow("firm, but 100 % tremor damping over 1 m") << 1.2 << 1.5 << 100.0 << 1.0 << true;
        QTest::newRow("today's default within 1 m") << 0.6 << 0.6 << 0.0 << 1.0 << false;
    }
    void brakingCheckPerProfile()
    {
        QFETCH(double, forward);
        QFETCH(double, decel);
        QFETCH(double, tremor);
        QFETCH(double, limit);
        QFETCH(bool, over);
        DrivingProfile p = defaultDrivingProfile();
        p.maxForwardSpeedMS = forward;
        p.decelerationMS2 = decel;
        p.tremorDampingPercent = tremor;
        p.brakingLimitM = limit;
        const ChairSetup s = defaultChairSetup();
        const BrakingCheckResult r = profileBrakingCheck(s, p);
        QVERIFY2(r.ok(), qPrintable(r.error));
        QCOMPARE(r.limitM, limit);
        QCOMPARE(r.forwardOverLimit, over);
        QVERIFY(!r.reverseOverLimit); // 0.3 m/s
        QVERIFY(r.forward.stoppingDistanceM > forward * forward / (2 * decel));
        if (tremor == 0.0)
            QVERIFY(r.forward.stoppingDistanceM < forward * forward / (2 * decel) + 0.1 * forward);
        else
            QVERIFY(r.forward.stoppingDistanceM > forward * forward / (2 * decel) + 0.5 * forward); // ~tau * v more
        // The same numbers as brakingCheck on the profile's own spec: one path.
        ChairSetup applied = s;
        applyProfile(applied, p);
        const BrakingCheckResult same = brakingCheck(applied, brakingSpecOf(s, p));
        QCOMPARE(same.forward.stoppingDistanceM, r.forward.stoppingDistanceM);
        QCOMPARE(r.confirmationText().isEmpty(), !over);
        if (over)
            QVERIFY(r.confirmationText().contains(QLocale().toString(r.forward.stoppingDistanceM, 'f', 2)));
    }

    /// Without turning while moving, "left"/"right" while moving first stops the chair (at the deceleration), then
    /// turns it on the spot: W's reference is 0 whenever V's is not.
    void turnWhileMovingNotAllowedStopsFirst_data()
    {
        QTest::addColumn<bool>("allowed");
        QTest::addColumn<double>("tremor");
        QTest::newRow("not allowed") << false << 0.0;
        QTest::newRow("not allowed, tremor damping") << false << 30.0;
        QTest::newRow("allowed") << true << 0.0;
    }
    void turnWhileMovingNotAllowedStopsFirst()
    {
        QFETCH(bool, allowed);
        QFETCH(double, tremor);
        DrivingProfile prof = defaultDrivingProfile();
        prof.turnWhileMoving = allowed;
        prof.decelerationMS2 = 0.4;
        prof.tremorDampingPercent = tremor;
        DriveSimParams p;
        p.durationS = 8.0;
        applyToDriveSim(p, prof);
        const DriveSimResult r = simulateDrive(p, {{0.0, DriveCommand::Forward}, {3.0, DriveCommand::Left}});
        QVERIFY2(r.error.isEmpty(), qPrintable(r.error));
        bool turnedWhileMoving = false;
        double firstTurnS = -1.0;
        for (const DriveSample &s : r.trace) {
            if (std::abs(s.reference.vMS) >= StandstillSpeedMS && s.reference.wRadS != 0.0)
                turnedWhileMoving = true;
            if (firstTurnS < 0.0 && s.reference.wRadS != 0.0)
                firstTurnS = s.tS;
        }
        QCOMPARE(turnedWhileMoving, allowed);
        QVERIFY(firstTurnS >= 3.0);
        if (!allowed) {
            QVERIFY2(firstTurnS >= 3.0 + 0.6 / 0.4 - 0.02, qPrintable(QString::number(firstTurnS))); // V first ramps to 0
            QVERIFY(std::abs(r.trace.back().reference.wRadS + 0.5) < 1e-6); // then the turn
            QVERIFY(std::abs(r.trace.back().measured.vMS) < 2e-3);
        } else {
            QVERIFY(firstTurnS < 3.0 + 0.02);
            QVERIFY(std::abs(r.trace.back().reference.vMS - 0.6) < 1e-9); // turning keeps V
        }
    }
};

QTEST_GUILESS_MAIN(TstDrivingProfile)
#include "tst_driving_profile.moc"
