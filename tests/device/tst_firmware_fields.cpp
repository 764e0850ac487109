// SPDX-License-Identifier: GPL-3.0-or-later
// The values as the PIC18F4520 firmware reads them: 11/5/2-character fields, refusals, the EEPROM layout.
#include "core/device/pic18_config.h"
#include "core/eenm/firmware_format.h"

#include <QTest>

#include <cmath>
#include <limits>

using namespace rehab::device;
using namespace rehab::eenm;

class TstFirmwareFields : public QObject {
    Q_OBJECT
private slots:
    void formatsAsTheThesis_data()
    {
        QTest::addColumn<double>("value");
        QTest::addColumn<QString>("text");
        // Figures 4.12, 4.14 and table 4.2 of the thesis.
        QTest::newRow("TS") << 1e-3 << "1.0000e-003";
        QTest::newRow("Kp fig 4.12") << 4.7605e-3 << "4.7605e-003";
        QTest::newRow("Ki fig 4.12") << 5.0198e-2 << "5.0198e-002";
        QTest::newRow("Kd fig 4.12") << 2.3969e-4 << "2.3969e-004";
        QTest::newRow("Kp fig 4.14") << 7.1660e-3 << "7.1660e-003";
        QTest::newRow("Ki fig 4.14") << 7.5563e-2 << "7.5563e-002";
        QTest::newRow("Kd fig 4.14") << 3.6080e-4 << "3.6080e-004";
        QTest::newRow("one") << 1.0 << "1.0000e-000";
        QTest::newRow("zero") << 0.0 << "0.0000e-000";
        QTest::newRow("large") << 12345.0 << "1.2345e+004";
        QTest::newRow("rounds") << 4.76054e-3 << "4.7605e-003";
        QTest::newRow("rounds up") << 9.99996 << "1.0000e+001";
    }
    void formatsAsTheThesis()
    {
        QFETCH(double, value);
        QFETCH(QString, text);
        const auto s = formatFirmwareFloat(value);
        QVERIFY(s.has_value());
        QCOMPARE(*s, text);
        QCOMPARE(s->size(), FirmwareFloatWidth);
    }

    void refusesWhatDoesNotFit_data()
    {
        QTest::addColumn<double>("value");
        QTest::newRow("negative") << -4.7605e-3;
        QTest::newRow("negative zero") << -0.0;
        QTest::newRow("nan") << std::numeric_limits<double>::quiet_NaN();
        QTest::newRow("inf") << std::numeric_limits<double>::infinity();
    }
    void refusesWhatDoesNotFit()
    {
        QFETCH(double, value);
        QVERIFY(!formatFirmwareFloat(value).has_value());
    }

    void increments()
    {
        QCOMPARE(*formatFirmwareIncrements(10000), QStringLiteral("10000"));
        QCOMPARE(*formatFirmwareIncrements(100), QStringLiteral("00100"));
        QCOMPARE(*formatFirmwareIncrements(65535), QStringLiteral("65535"));
        QVERIFY(!formatFirmwareIncrements(65536));
        QVERIFY(!formatFirmwareIncrements(-1));
    }

    void configFromValues()
    {
        Pic18Values v;
        v.kp = 4.7605e-3;
        v.ki = 5.0198e-2;
        v.kd = 2.3969e-4;
        const Pic18ConfigResult r = makePic18Config(v);
        QVERIFY2(r.config, qPrintable(r.error));
        QCOMPARE(r.config->pushBytes(), QByteArray("1.0000e-0034.7605e-0035.0198e-0022.3969e-0041.0000e-0001000008"));
        QCOMPARE(r.config->pushBytes().size(), Pic18TotalChars);
    }

    void refusesBeforeSending_data()
    {
        QTest::addColumn<double>("kd");
        QTest::addColumn<long>("increments");
        QTest::addColumn<QString>("t0con");
        QTest::addColumn<QString>("mentions");
        QTest::newRow("negative Kd") << -2.4e-4 << 10000L << "08" << "negative";
        QTest::newRow("NaN Kd") << std::numeric_limits<double>::quiet_NaN() << 10000L << "08" << "Kd";
        QTest::newRow("N too large") << 2.4e-4 << 70000L << "08" << "N = 70000";
        QTest::newRow("N zero") << 2.4e-4 << 0L << "08" << "N = 0";
        QTest::newRow("T0CON 09") << 2.4e-4 << 10000L << "09" << "T0CON";
        QTest::newRow("T0CON 3 chars") << 2.4e-4 << 10000L << "008" << "T0CON";
    }
    void refusesBeforeSending()
    {
        QFETCH(double, kd);
        QFETCH(long, increments);
        QFETCH(QString, t0con);
        QFETCH(QString, mentions);
        Pic18Values v;
        v.kp = 1e-3;
        v.ki = 1e-2;
        v.kd = kd;
        v.increments = increments;
        v.t0conCode = t0con;
        const Pic18ConfigResult r = makePic18Config(v);
        QVERIFY(!r.config);
        QVERIFY2(r.error.contains(mentions), qPrintable(r.error));
        QVERIFY2(r.error.contains(QLatin1String("Nothing was sent")), qPrintable(r.error));
    }

    void defaultsAreTheListingDefines()
    {
        const Pic18Config d = firmwareDefaults();
        QCOMPARE(d.pushBytes(), QByteArray("1.0000e-0036.3668e-0037.4033e-0023.2329e-0041.0000e-0001000008"));
        QVERIFY(!validatePic18Config(d));
    }

    void eepromLayout()
    {
        // Marker letters T P I D Y N 0 each before its characters, a 0 at offset 69.
        QCOMPARE(fieldEepromOffset(Pic18Field::Ts), 1);
        QCOMPARE(fieldEepromOffset(Pic18Field::Kp), 13);
        QCOMPARE(fieldEepromOffset(Pic18Field::Y), 49);
        QCOMPARE(fieldEepromOffset(Pic18Field::N), 61);
        QCOMPARE(fieldEepromOffset(Pic18Field::T0con), 67);
        QCOMPARE(fieldEepromOffset(Pic18Field::T0con) + fieldWidth(Pic18Field::T0con), Pic18EepromLayoutBytes - 1);
        QCOMPARE(fieldMarker(Pic18Field::T0con), '0');
        QCOMPARE(fieldPushOffset(Pic18Field::T0con), 60);
    }

    void parsedAsTheFirmware()
    {
        Pic18Config c = firmwareDefaults();
        const Pic18Parsed p = parsePic18Config(c);
        QCOMPARE(p.kp, 6.3668e-3);
        QCOMPARE(p.increments, 10000L);
        QCOMPARE(p.t0conDivisor, 8);
        QVERIFY(std::abs(p.timerPeriodS(40.0) - 1e-3) < 1e-15);
        c[Pic18Field::T0con] = "00"; // prescaler 2
        QVERIFY(std::abs(parsePic18Config(c).timerPeriodS(40.0) - 2e-3) < 1e-15);
        c[Pic18Field::Kp] = "\xff\xff\xff";  // erased EEPROM behind a marker: atof reads 0
        QCOMPARE(parsePic18Config(c).kp, 0.0);
    }
};

QTEST_GUILESS_MAIN(TstFirmwareFields)
#include "tst_firmware_fields.moc"
