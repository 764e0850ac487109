// SPDX-License-Identifier: GPL-3.0-or-later
// The firmware's field formats: 11-character floats, 5-digit increments.
#include "core/eenm/firmware_format.h"

#include <QtTest>

#include <cmath>

using namespace rehab::eenm;

class TestFirmwareFormat : public QObject {
    Q_OBJECT
private slots:
    void floats_data();
    void floats();
    void refused_data();
    void refused();
    void roundTrip();
    void increments();
};

void TestFirmwareFormat::floats_data()
{
    QTest::addColumn<double>("value");
    QTest::addColumn<QString>("text");
    // The thesis's own transcripts (figures 4.12-4.15).
    QTest::newRow("TS") << 1e-3 << "1.0000e-003";
    QTest::newRow("Kp") << 4.7605e-3 << "4.7605e-003";
    QTest::newRow("Ki") << 5.0198e-2 << "5.0198e-002";
    QTest::newRow("Kd") << 2.3969e-4 << "2.3969e-004";
    QTest::newRow("Y") << 1.0 << "1.0000e-000";
    QTest::newRow("rounds up a decade") << 9.99996e-3 << "1.0000e-002";
    QTest::newRow("positive exponent") << 12.5 << "1.2500e+001";
    QTest::newRow("zero") << 0.0 << "0.0000e-000";
    QTest::newRow("tiny") << 1.5e-120 << "1.5000e-120";
}

void TestFirmwareFormat::floats()
{
    QFETCH(double, value);
    QFETCH(QString, text);
    const auto s = formatFirmwareFloat(value);
    QVERIFY(s);
    QCOMPARE(*s, text);
    QCOMPARE(s->size(), FirmwareFloatWidth);
}

void TestFirmwareFormat::refused_data()
{
    QTest::addColumn<double>("value");
    QTest::newRow("negative") << -4.7605e-3;
    QTest::newRow("negative zero") << -0.0;
    QTest::newRow("NaN") << std::nan("");
    QTest::newRow("infinite") << HUGE_VAL;
}

void TestFirmwareFormat::refused()
{
    QFETCH(double, value);
    QVERIFY(!formatFirmwareFloat(value));
    QVERIFY(!firmwareRoundTrip(value));
}

void TestFirmwareFormat::roundTrip()
{
    QCOMPARE(*firmwareRoundTrip(4.76043e-3), 4.7604e-3);
    QCOMPARE(*firmwareRoundTrip(1e-3), 1e-3);
}

void TestFirmwareFormat::increments()
{
    QCOMPARE(*formatFirmwareIncrements(10000), QStringLiteral("10000"));
    QCOMPARE(*formatFirmwareIncrements(2400), QStringLiteral("02400"));
    QCOMPARE(*formatFirmwareIncrements(65535), QStringLiteral("65535"));
    QVERIFY(!formatFirmwareIncrements(65536));
    QVERIFY(!formatFirmwareIncrements(-1));
}

QTEST_GUILESS_MAIN(TestFirmwareFormat)
#include "tst_firmware_format.moc"
