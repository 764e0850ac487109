// SPDX-License-Identifier: GPL-3.0-or-later
// What the PIC18F4520 can hold and what a design produces: makePic18Config() refuses the rest before sending.
#include "core/device/pic18_config.h"

#include <QTest>

#include <cfloat>

using namespace rehab::device;

namespace {
Pic18Values thesisDesign() // patient 4, te = 4 s, Ts = 1 ms (tst_pic18_device's design)
{
    Pic18Values v;
    v.tsS = 1e-3;
    v.kp = 3.1725e-3;
    v.ki = 3.5784e-2;
    v.kd = 1.6860e-4;
    v.setpoint = 1.0;
    v.increments = 10000;
    v.t0conCode = QStringLiteral("08");
    return v;
}

void addRow(const char *name, double ts, double kp, double ki, double kd, double y, long n, const char *t0con,
            double clockMHz, const QStringList &mentions)
{
    QTest::newRow(name) << ts << kp << ki << kd << y << qlonglong(n) << QString::fromLatin1(t0con) << clockMHz << mentions;
}

void columns()
{
    QTest::addColumn<double>("ts");
    QTest::addColumn<double>("kp");
    QTest::addColumn<double>("ki");
    QTest::addColumn<double>("kd");
    QTest::addColumn<double>("y");
    QTest::addColumn<qlonglong>("n");
    QTest::addColumn<QString>("t0con");
    QTest::addColumn<double>("clockMHz");
    QTest::addColumn<QStringList>("mentions");
}

Pic18ConfigResult make()
{
    QFETCH(double, ts);
    QFETCH(double, kp);
    QFETCH(double, ki);
    QFETCH(double, kd);
    QFETCH(double, y);
    QFETCH(qlonglong, n);
    QFETCH(QString, t0con);
    QFETCH(double, clockMHz);
    return makePic18Config(Pic18Values{ts, kp, ki, kd, y, long(n), t0con}, clockMHz);
}
} // namespace

class TstPic18Values : public QObject {
    Q_OBJECT
private slots:
    void refused_data()
    {
        columns();
        const Pic18Values d = thesisDesign();
        // The cases: `--kp 1e300 --ki 1e-300 --kd 3` ended "Verified"; `--kp 99999999999` was accepted.
        addRow("Kp 1e300: beyond the float", d.tsS, 1e300, d.ki, d.kd, 1, 10000, "08", 40,
               {"Kp = 1e+300", "32-bit float", "0 or 1.1755e-38 .. 3.4028e+38"});
        addRow("Ki 1e-300: below the float", d.tsS, d.kp, 1e-300, d.kd, 1, 10000, "08", 40,
               {"Ki = 1e-300", "32-bit float", "0 or 1.1755e-38 .. 3.4028e+38"});
        addRow("Kd 3e-39, a subnormal", d.tsS, d.kp, d.ki, 3e-39, 1, 10000, "08", 40,
               {"Kd = 3e-39", "32-bit float"});
        addRow("Kd 3", d.tsS, d.kp, d.ki, 3, 1, 10000, "08", 40, {"Kd = 3", "range of the design", "0 .. 0.1 s"});
        addRow("Kp 99999999999", d.tsS, 99999999999.0, d.ki, d.kd, 1, 10000, "08", 40, {"Kp = 1e+11", "0 .. 2."});
        addRow("Kp just above 2", d.tsS, 2.001, d.ki, d.kd, 1, 10000, "08", 40, {"Kp = 2.001", "0 .. 2."});
        addRow("Ki 25", d.tsS, d.kp, 25, d.kd, 1, 10000, "08", 40, {"Ki = 25", "0 .. 20 1/s"});
        addRow("Y above the A/D", d.tsS, d.kp, d.ki, d.kd, 1.2, 10000, "08", 40, {"Y = 1.2", "A/D", "0 .. 1.0992 V"});
        addRow("TS 50 us", 5e-5, d.kp, d.ki, d.kd, 1, 500, "08", 40, {"TS = 5e-05", "Timer 0", "0.0001 .. 1.6777 s"});
        addRow("TS 2 s", 2.0, d.kp, d.ki, d.kd, 1, 19531, "07", 40, {"TS = 2 is outside", "0.0001 .. 1.6777 s"});
        addRow("TS 50 us at 20 MHz", 1e-4, d.kp, d.ki, d.kd, 1, 500, "08", 20, {"TS = 0.0001", "20 MHz", "0.0002 .. 3.3554 s"});
        // Ki is a float, but Ki TS (what the integral adds per sample) underflows it: the integral is gone.
        addRow("Ki TS below the float", d.tsS, d.kp, 1e-35, d.kd, 1, 10000, "08", 40,
               {"Ki = 1e-35", "Ki TS = 0", "instead of 1e-38", "accepted Ki = 0 or 1.1755e-35 .. 20"});
        addRow("N for 2 ms with TS 1 ms", d.tsS, d.kp, d.ki, d.kd, 1, 20000, "08", 40,
               {"N = 20000 with T0CON 08", "0.002 s at 40 MHz", "TS = 0.001 s", "use N = 10000 and T0CON 08"});
        addRow("prescaler 2 with TS 1 ms", d.tsS, d.kp, d.ki, d.kd, 1, 10000, "00", 40,
               {"N = 10000 with T0CON 00", "0.002 s", "use N = 10000 and T0CON 08"});
        addRow("N for 40 MHz on a 20 MHz board", d.tsS, d.kp, d.ki, d.kd, 1, 10000, "08", 20,
               {"N = 10000", "at 20 MHz", "use N = 5000 and T0CON 08"});
        addRow("clock above 40 MHz", d.tsS, d.kp, d.ki, d.kd, 1, 12500, "08", 50, {"50 MHz", "40 MHz"});
    }
    void refused()
    {
        QFETCH(QStringList, mentions);
        const Pic18ConfigResult r = make();
        QVERIFY2(!r.config, qPrintable(r.config ? describeConfig(*r.config) : QString()));
        for (const QString &m : mentions)
            QVERIFY2(r.error.contains(m), qPrintable(QStringLiteral("\"%1\" not in: %2").arg(m, r.error)));
        QVERIFY2(r.error.endsWith(QLatin1String("Nothing was sent.")), qPrintable(r.error));
        QVERIFY2(!r.error.contains(QLatin1Char('\n')), qPrintable(r.error)); // one line on stderr
    }

    void accepted_data()
    {
        columns();
        const Pic18Values d = thesisDesign();
        addRow("thesis design", d.tsS, d.kp, d.ki, d.kd, 1, 10000, "08", 40, {"3.1725e-003", "3.5784e-002", "1.6860e-004"});
        addRow("firmware defaults", 1e-3, 6.3668e-3, 7.4033e-2, 3.2329e-4, 1, 10000, "08", 40, {"6.3668e-003"});
        addRow("PI (Kd = 0)", d.tsS, d.kp, d.ki, 0, 1, 10000, "08", 40, {"Kd = 0.0000e-000"});
        addRow("upper limits", d.tsS, 2, 20, 0.1, 1.0992, 10000, "08", 40, {"2.0000e-000", "2.0000e+001", "1.0000e-001", "1.0992e-000"});
        addRow("TS 100 us", 1e-4, d.kp, d.ki, d.kd, 1, 1000, "08", 40, {"N = 01000"});
        addRow("TS 3 ms", 3e-3, d.kp, d.ki, d.kd, 1, 30000, "08", 40, {"N = 30000"});
        addRow("TS 100 ms, prescaler 16", 0.1, d.kp, d.ki, d.kd, 1, 62500, "03", 40, {"T0CON = 03"});
        addRow("TS 1.6 s, prescaler 256", 1.6, d.kp, d.ki, d.kd, 1, 62500, "07", 40, {"T0CON = 07"});
        addRow("TS 1 ms at 20 MHz", 1e-3, d.kp, d.ki, d.kd, 1, 5000, "08", 20, {"N = 05000"});
        // The timer's period is within one count of TS: 0.7 ms at 40 MHz is 7000 increments exactly.
        addRow("TS 0.7 ms", 7e-4, d.kp, d.ki, d.kd, 1, 7000, "08", 40, {"TS = 7.0000e-004"});
        addRow("Ki TS just above the float's underflow", d.tsS, d.kp, 2e-35, d.kd, 1, 10000, "08", 40, {"Ki = 2.0000e-035"});
        addRow("zeros (Pic18Values{})", 1e-3, 0, 0, 0, 1, 10000, "08", 40, {"Kp = 0.0000e-000"});
    }
    void accepted()
    {
        QFETCH(QStringList, mentions);
        const Pic18ConfigResult r = make();
        QVERIFY2(r.config, qPrintable(r.error));
        const QString text = describeConfig(*r.config);
        for (const QString &m : mentions)
            QVERIFY2(text.contains(m), qPrintable(QStringLiteral("\"%1\" not in: %2").arg(m, text)));
    }

    void limitsAsDocumented()
    {
        QCOMPARE(Pic18Limits::floatMax(), double(FLT_MAX));
        QCOMPARE(Pic18Limits::floatMin(), double(FLT_MIN));
        QCOMPARE(Pic18Limits::tsMinS(40.0), 1e-4);
        QVERIFY(std::abs(Pic18Limits::tsMaxS(40.0) - 1.6776960) < 1e-7); // 65535 x 256 x 4 / 40 MHz
        QCOMPARE(Pic18Limits::SetpointMax, 1.09921875);                   // A/D code 1023: (1023 - 0x55) x 1.2 / 1024
        // The upper gain limits sit about 10 times above the fastest design of the thesis's patients.
        QVERIFY(Pic18Limits::KpMax > 10 * 0.18 && Pic18Limits::KiMax > 10 * 1.7 && Pic18Limits::KdMax > 10 * 8.6e-3);
    }
};

QTEST_GUILESS_MAIN(TstPic18Values)
#include "tst_pic18_values.moc"
