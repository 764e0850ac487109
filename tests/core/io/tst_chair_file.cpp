// SPDX-License-Identifier: GPL-3.0-or-later
// Chair file version 3: the driving profiles round-trip to the last bit; versions 1 and 2 open; bad files refused.
#include "core/io/chair_file.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>

using namespace rehab;
using namespace rehab::wheelchair;

namespace {
DrivingProfile profile(const QString &name, double seed)
{
    DrivingProfile p;
    p.name = name;
    p.maxForwardSpeedMS = 0.1 + 0.2 * seed; // not short decimals: a round trip must give back every bit
    p.maxReverseSpeedMS = 0.3 / 1.7;
    p.maxTurnRateRadS = 0.45 + seed / 7.0;
    p.accelerationMS2 = 1.0 / 3.0;
    p.decelerationMS2 = 0.9 * seed;
    p.turnAccelerationRadS2 = 1.7;
    p.tremorDampingPercent = 100.0 / 3.0;
    p.pressure.sensorFullScaleHpa = 25.0;
    p.pressure.softThresholdHpa = 10.0 / 3.0;
    p.pressure.deadbandHpa = 0.7;
    p.pressure.hardThresholdHpa = 12.5 + seed;
    p.shortS = 0.45;
    p.mediumS = 1.1;
    p.longS = 1.7;
    p.toleranceS = 0.18;
    p.minGapS = 0.07;
    p.turnWhileMoving = seed > 1.0;
    p.brakingLimitM = 0.8 + seed / 9.0;
    return p;
}

ChairSetup threeProfileChair()
{
    ChairSetup s = defaultChairSetup();
    s.name = QStringLiteral("Três perfis");
    s.profiles.profiles = {profile(QStringLiteral("Indoor"), 1.0), profile(QStringLiteral("Outdoor"), 2.0),
                           profile(QStringLiteral("Attendant"), 1.5)};
    s.profiles.active = 1;
    s.profiles.attendant = 2;
    applyProfile(s, s.profiles.activeProfile());
    return s;
}

QByteArray withProfiles(const QJsonArray &profiles, const QJsonValue &active, const QJsonValue &attendant = QJsonValue())
{
    QJsonObject o{{QStringLiteral("format"), QStringLiteral("rehab-workbench/chair")},
                  {QStringLiteral("version"), 3},
                  {QStringLiteral("profiles"), profiles},
                  {QStringLiteral("active_profile"), active}};
    if (!attendant.isUndefined())
        o.insert(QStringLiteral("attendant_profile"), attendant);
    return QJsonDocument(o).toJson();
}

QJsonObject profileJson(const QString &name)
{
    const QJsonObject all = QJsonDocument::fromJson(io::chairToJson(io::chairConfigOf(threeProfileChair())))
                                .object()
                                .value(QStringLiteral("profiles"))
                                .toArray()
                                .at(0)
                                .toObject();
    QJsonObject o = all;
    o.insert(QStringLiteral("name"), name);
    return o;
}
} // namespace

class TstChairFile : public QObject {
    Q_OBJECT
private slots:
    void profilesRoundTripToTheLastBit()
    {
        const ChairSetup s = threeProfileChair();
        QVERIFY(!validateChairSetup(s));
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("c.json"));
        QVERIFY(!io::writeChairFile(path, io::chairConfigOf(s)));
        const io::ChairFileResult r = io::readChairFile(path);
        QVERIFY2(r.config, qPrintable(r.error));
        QVERIFY(r.defaulted.isEmpty());
        QCOMPARE(r.config->profiles.profiles.size(), std::size_t(3));
        for (std::size_t i = 0; i < 3; ++i)
            QVERIFY2(r.config->profiles.profiles[i] == s.profiles.profiles[i], qPrintable(s.profiles.profiles[i].name));
        QCOMPARE(r.config->profiles.active, 1);
        QCOMPARE(r.config->profiles.attendant, 2);
        const ChairSetup back = io::chairSetupOf(*r.config);
        QVERIFY(back.profiles == s.profiles);
        QCOMPARE(back.speeds.cruiseSpeedMS, s.profiles.profiles[1].maxForwardSpeedMS); // the profile's exact double
        QCOMPARE(back.sipPuff.threshold, s.sipPuff.threshold);
        QVERIFY(back.speeds.turnWhileMoving);
        // The DSP's copy of the active profile, as float32.
        QCOMPARE(device::dsp::paramValue(r.config->values, "cruise_speed_m_s"), double(float(0.1 + 0.4)));
        QCOMPARE(device::dsp::paramValue(r.config->values, "sp_short_ms"), 450.0);
        // Written again: the same bytes.
        QCOMPARE(io::chairToJson(io::chairConfigOf(back)), io::chairToJson(io::chairConfigOf(s)));
        // No attendant: null in the file, none back.
        ChairSetup none = s;
        none.profiles.attendant = -1;
        const auto rn = io::chairFromJson(io::chairToJson(io::chairConfigOf(none)));
        QVERIFY2(rn.config, qPrintable(rn.error));
        QCOMPARE(rn.config->profiles.attendant, -1);
    }

    /// The parameters the active profile sets come from it, not from "parameters".
    void theActiveProfileWinsOverParameters()
    {
        QJsonObject o = QJsonDocument::fromJson(io::chairToJson(io::chairConfigOf(threeProfileChair()))).object();
        QJsonObject params = o.value(QStringLiteral("parameters")).toObject();
        params.insert(QStringLiteral("cruise_speed_m_s"), 1.5);
        o.insert(QStringLiteral("parameters"), params);
        const auto r = io::chairFromJson(QJsonDocument(o).toJson());
        QVERIFY2(r.config, qPrintable(r.error));
        QCOMPARE(device::dsp::paramValue(r.config->values, "cruise_speed_m_s"), double(float(0.1 + 0.4)));
    }

    void versionOneOpensWithOneProfile()
    {
        const auto r = io::readChairFile(QStringLiteral(REHAB_TEST_DATA_DIR "/io/chair_v1.json"));
        QVERIFY2(r.config, qPrintable(r.error));
        QCOMPARE(r.config->profiles.profiles.size(), std::size_t(1));
        QCOMPARE(r.config->profiles.active, 0);
        QCOMPARE(r.config->profiles.attendant, -1);
        const DrivingProfile &p = r.config->profiles.profiles[0];
        QCOMPARE(p.name, defaultDrivingProfile().name);
        QCOMPARE(p.maxForwardSpeedMS, 0.5);
        QCOMPARE(p.maxReverseSpeedMS, 0.25);
        QCOMPARE(p.maxTurnRateRadS, double(0.4f)); // from the float32 the file's set holds
        QCOMPARE(p.accelerationMS2, double(0.4f));
        QCOMPARE(p.decelerationMS2, double(0.4f)); // before 2.0 the acceleration ramp also braked
        QCOMPARE(p.pressure.softThresholdHpa, hpaOfFraction(double(0.25f), p.pressure));
        QCOMPARE(p.pressure.deadbandHpa, 1.0);     // the default set's f32(0.05) is the default profile's 1 hPa
        QCOMPARE(p.shortS, 0.4);
        QCOMPARE(p.mediumS, 0.9);
        QCOMPARE(p.longS, 1.4);
        QCOMPARE(p.toleranceS, 0.15);
        QCOMPARE(p.minGapS, 0.05);
        QVERIFY(!p.turnWhileMoving);
        const ChairSetup s = io::chairSetupOf(*r.config);
        QCOMPARE(s.name, QStringLiteral("Clinic chair 2019"));
        QCOMPARE(s.speeds.cruiseSpeedMS, 0.5);
        QCOMPARE(s.sipPuff.shortS, 0.4);
        QVERIFY(!validateChairSetup(s));
    }

    void versionTwoOpensWithOneProfile()
    {
        const auto r = io::readChairFile(QStringLiteral(REHAB_TEST_DATA_DIR "/io/chair_v2.json"));
        QVERIFY2(r.config, qPrintable(r.error));
        QCOMPARE(r.config->profiles.profiles.size(), std::size_t(1));
        const DrivingProfile &p = r.config->profiles.profiles[0];
        QCOMPARE(p.maxForwardSpeedMS, double(0.7f));
        QCOMPARE(p.turnAccelerationRadS2, 1.5);
        QCOMPARE(p.pressure.deadbandHpa, hpaOfFraction(double(0.08f), p.pressure));
        QVERIFY(p.turnWhileMoving); // version 2's "commands"
        const ChairSetup s = io::chairSetupOf(*r.config);
        QCOMPARE(s.chair.left.gainRadSPerV, 30.5);
        QVERIFY(s.speeds.turnWhileMoving);
        // Saved again it is version 3 and reads back the same profile.
        const QByteArray v3 = io::chairToJson(io::chairConfigOf(s));
        QCOMPARE(QJsonDocument::fromJson(v3).object().value(QStringLiteral("version")).toInt(), 3);
        const auto again = io::chairFromJson(v3);
        QVERIFY2(again.config, qPrintable(again.error));
        QVERIFY(again.config->profiles.profiles[0] == p);
    }

    void newerVersionRefusedInWords()
    {
        const auto r = io::chairFromJson(R"({"format":"rehab-workbench/chair","version":4,"profiles":[]})");
        QVERIFY(!r.config);
        QVERIFY2(r.error.contains(QStringLiteral("version 4")) && r.error.contains(QStringLiteral("up to version 3"))
                     && r.error.contains(QStringLiteral("Update the workbench")),
                 qPrintable(r.error));
    }

    void badProfilesRefusedNamingTheField_data()
    {
        QTest::addColumn<QByteArray>("json");
        QTest::addColumn<QString>("words");
        const QJsonObject a = profileJson(QStringLiteral("A"));
        QJsonObject soft = a;
        soft.insert(QStringLiteral("soft_threshold_hpa"), 30.0);
        QJsonObject decel = a;
        decel.insert(QStringLiteral("deceleration_m_s2"), 9.0);
        QJsonObject text = a;
        text.insert(QStringLiteral("tremor_damping_percent"), QStringLiteral("lots"));
        QJsonObject unknown = a;
        unknown.insert(QStringLiteral("top_speed"), 1.0);
        QJsonObject turn = a;
        turn.insert(QStringLiteral("turn_while_moving"), 1);
        QJsonObject noName = a;
        noName.remove(QStringLiteral("name"));
        QJsonArray nine;
        for (int i = 0; i < 9; ++i)
            nine.append(profileJson(QStringLiteral("P%1").arg(i)));
        QTest::newRow("soft threshold") << withProfiles({soft}, QStringLiteral("A")) << "soft threshold must be between 0.25 and 23.75 hPa";
        QTest::newRow("deceleration") << withProfiles({decel}, QStringLiteral("A")) << "Profile \"A\": The deceleration must be between";
        QTest::newRow("not a number") << withProfiles({text}, QStringLiteral("A")) << "\"tremor_damping_percent\" is not a number";
        QTest::newRow("unknown field") << withProfiles({unknown}, QStringLiteral("A")) << "unknown field \"top_speed\"";
        QTest::newRow("turn flag") << withProfiles({turn}, QStringLiteral("A")) << "\"turn_while_moving\" must be true or false";
        QTest::newRow("no name") << withProfiles({noName}, QStringLiteral("A")) << "profile 1 has no \"name\"";
        QTest::newRow("same name twice") << withProfiles({a, profileJson(QStringLiteral("a"))}, QStringLiteral("A")) << "Two driving profiles";
        QTest::newRow("nine") << withProfiles(nine, QStringLiteral("P0")) << "1 to 8 driving profiles; this one has 9";
        QTest::newRow("no profiles") << withProfiles({}, QStringLiteral("A")) << "needs \"profiles\"";
        QTest::newRow("active unknown") << withProfiles({a}, QStringLiteral("B")) << "\"active_profile\" must be the name";
        QTest::newRow("no active") << withProfiles({a}, QJsonValue()) << "\"active_profile\" must be the name";
        QTest::newRow("attendant unknown") << withProfiles({a}, QStringLiteral("A"), QStringLiteral("C")) << "\"attendant_profile\" must be the name";
    }
    void badProfilesRefusedNamingTheField()
    {
        QFETCH(QByteArray, json);
        QFETCH(QString, words);
        const auto r = io::chairFromJson(json);
        QVERIFY(!r.config);
        QVERIFY2(r.error.contains(words), qPrintable(r.error));
    }

    /// A field missing from a version-3 profile takes the default and is listed.
    void missingProfileFieldsDefault()
    {
        QJsonObject a = profileJson(QStringLiteral("A"));
        a.remove(QStringLiteral("braking_limit_m"));
        const auto r = io::chairFromJson(withProfiles({a}, QStringLiteral("A")));
        QVERIFY2(r.config, qPrintable(r.error));
        QCOMPARE(r.config->profiles.profiles[0].brakingLimitM, defaultDrivingProfile().brakingLimitM);
        QVERIFY(r.defaulted.contains(QStringLiteral("profiles[0].braking_limit_m")));
    }
};

QTEST_GUILESS_MAIN(TstChairFile)
#include "tst_chair_file.moc"
