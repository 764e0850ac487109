// SPDX-License-Identifier: GPL-3.0-or-later
// Timer 0 of the PIC18F4520: increments, prescaler, T0CON code and the period really obtained.
#include "core/eenm/pic_timer.h"

#include <QtTest>

using namespace rehab::eenm;

class TestPicTimer : public QObject {
    Q_OBJECT
private slots:
    void settings_data();
    void settings();
    void unreachable_data();
    void unreachable();
};

void TestPicTimer::settings_data()
{
    QTest::addColumn<double>("ts");
    QTest::addColumn<double>("mhz");
    QTest::addColumn<int>("increments");
    QTest::addColumn<int>("prescaler");
    QTest::addColumn<QString>("code");
    QTest::addColumn<double>("actual");
    QTest::addColumn<bool>("exact");
    // The thesis: 1 ms at 40 MHz is 10000 increments, no prescaler, "08".
    QTest::newRow("thesis") << 1e-3 << 40.0 << 10000 << 1 << "08" << 1e-3 << true;
    QTest::newRow("edge 16 bit") << 65535 * 4 / 40e6 << 40.0 << 65535 << 1 << "08" << 65535 * 4 / 40e6 << true;
    // 10 ms at 40 MHz: N = 100000 -> prescaler 2 ("00"), 50000 increments.
    QTest::newRow("10 ms") << 1e-2 << 40.0 << 50000 << 2 << "00" << 1e-2 << true;
    // 100 ms: N = 1e6 -> ratio 15.26 -> prescaler 16 ("03"), floor(62500) increments.
    QTest::newRow("100 ms") << 0.1 << 40.0 << 62500 << 16 << "03" << 0.1 << true;
    // 1 s: N = 1e7 -> ratio 152.6 -> 256 ("07"), floor(39062.5) = 39062 -> 0.9999872 s.
    QTest::newRow("1 s") << 1.0 << 40.0 << 39062 << 256 << "07" << 39062.0 * 256 * 4 / 40e6 << false;
    // 0.3 ms at 32 MHz: 2400 increments.
    QTest::newRow("32 MHz") << 3e-4 << 32.0 << 2400 << 1 << "08" << 3e-4 << true;
    // A period that is not a whole number of increments is floored.
    QTest::newRow("fraction") << 1.00001e-3 << 40.0 << 10000 << 1 << "08" << 1e-3 << false;
}

void TestPicTimer::settings()
{
    QFETCH(double, ts);
    QFETCH(double, mhz);
    QFETCH(int, increments);
    QFETCH(int, prescaler);
    QFETCH(QString, code);
    QFETCH(double, actual);
    QFETCH(bool, exact);
    const PicTimerResult r = picTimer0(ts, mhz);
    QVERIFY2(r.config, qPrintable(r.error));
    QCOMPARE(r.config->increments, long(increments));
    QCOMPARE(r.config->prescaler, prescaler);
    QCOMPARE(r.config->t0conCode, code);
    QCOMPARE_LT(std::abs(r.config->actualTsS - actual), 1e-12 * actual);
    QCOMPARE(r.config->matchesRequest, exact);
    QCOMPARE(r.config->warning.isEmpty(), exact);
}

void TestPicTimer::unreachable_data()
{
    QTest::addColumn<double>("ts");
    QTest::addColumn<double>("mhz");
    QTest::addColumn<QString>("mentions");
    QTest::newRow("too long") << 2.0 << 40.0 << "too long";
    QTest::newRow("shorter than an increment") << 1e-8 << 40.0 << "shorter";
    QTest::newRow("zero clock") << 1e-3 << 0.0 << "clock";
    QTest::newRow("negative Ts") << -1e-3 << 40.0 << "Ts";
}

void TestPicTimer::unreachable()
{
    QFETCH(double, ts);
    QFETCH(double, mhz);
    QFETCH(QString, mentions);
    const PicTimerResult r = picTimer0(ts, mhz);
    QVERIFY(!r.config);
    QVERIFY2(r.error.contains(mentions), qPrintable(r.error));
}

QTEST_GUILESS_MAIN(TestPicTimer)
#include "tst_pic_timer.moc"
