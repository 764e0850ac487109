// SPDX-License-Identifier: GPL-3.0-or-later
// The converters as the firmware uses them, on hand-computed codes.
#include "core/control/quantizer.h"
#include "core/eenm/eenm_study.h"

#include <QtTest>

#include <random>

using namespace rehab::control;

class TestQuantizer : public QObject {
    Q_OBJECT
private slots:
    void rounding();
    void roundingMatchesLibrary();
    void firmwareAdc_data();
    void firmwareAdc();
    void firmwareDac_data();
    void firmwareDac();
    void clampInsteadOfWrap();
    void naturalOffset();
};

void TestQuantizer::rounding()
{
    QCOMPARE(applyRounding(-2.5, Rounding::TowardZero), -2.0);
    QCOMPARE(applyRounding(-2.5, Rounding::Floor), -3.0);
    QCOMPARE(applyRounding(-2.5, Rounding::Nearest), -3.0);
    QCOMPARE(applyRounding(2.5, Rounding::Nearest), 3.0);
    QCOMPARE(roundToCode(1e300, Rounding::Floor), std::int64_t(4e18));
    QCOMPARE(roundToCode(std::nan(""), Rounding::Floor), std::int64_t(0));
}

void TestQuantizer::roundingMatchesLibrary()
{
    // roundToCode() avoids std::trunc/floor/round; it must give what they give, halves and extremes included.
    std::vector<double> xs = {0.0, -0.0, 0.5, -0.5, 1.5, -1.5, 2.5, -2.5, 0.49999999999999994, -0.49999999999999994,
                              4503599627370495.5, -4503599627370495.5, 9007199254740993.0, 3.9999999999999995e18,
                              -3.9999999999999995e18, 4.5e18, -4.5e18, 1e300, -1e300, HUGE_VAL, -HUGE_VAL, 1e-320,
                              -1e-320, std::nan("")};
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> value(-3000.0, 3000.0);
    std::uniform_int_distribution<int> exponent(-60, 60);
    for (int i = 0; i < 300000; ++i) {
        const double x = value(rng);
        xs.push_back(x);
        xs.push_back(std::round(x * 2.0) / 2.0); // exact halves
        xs.push_back(std::ldexp(x, exponent(rng)));
    }
    constexpr double Limit = 4.0e18;
    for (double x : xs) {
        for (Rounding mode : {Rounding::TowardZero, Rounding::Floor, Rounding::Nearest}) {
            const std::int64_t expected =
                std::isnan(x) ? 0 : static_cast<std::int64_t>(applyRounding(std::clamp(x, -Limit, Limit), mode));
            if (roundToCode(x, mode) != expected)
                QFAIL(qPrintable(QStringLiteral("roundToCode(%1, %2)").arg(x, 0, 'g', 17).arg(int(mode))));
        }
    }
}

void TestQuantizer::firmwareAdc_data()
{
    QTest::addColumn<double>("volts");
    QTest::addColumn<int>("code");
    QTest::addColumn<bool>("overflow");
    QTest::addColumn<double>("reading");
    const double lsb = 1.2 / 1024;
    // code = floor((v + 0.1) / (1.2/1024)); the firmware reads (code - 0x55) * 1.2 / 1024.
    QTest::newRow("0 V") << 0.0 << 85 << false << 0.0;
    QTest::newRow("1 V") << 1.0 << 938 << false << 853 * lsb;
    QTest::newRow("-0.1 V") << -0.1 << 0 << false << -85 * lsb;
    QTest::newRow("below range") << -0.5 << 0 << true << -85 * lsb;
    QTest::newRow("above range") << 1.2 << 1023 << true << (1023 - 85) * lsb;
}

void TestQuantizer::firmwareAdc()
{
    QFETCH(double, volts);
    QFETCH(int, code);
    QFETCH(bool, overflow);
    QFETCH(double, reading);
    const ConverterSpec adc = rehab::eenm::firmwareAdc();
    const CodeResult r = adcConvert(volts, adc);
    QCOMPARE(r.code, std::int64_t(code));
    QCOMPARE(r.overflowed, overflow);
    QCOMPARE((r.code - adc.codeOffset) * (adc.rangeV() / 1024.0), reading);
}

void TestQuantizer::firmwareDac_data()
{
    QTest::addColumn<double>("u");
    QTest::addColumn<int>("code");
    QTest::addColumn<bool>("overflow");
    QTest::addColumn<double>("out");
    const double lsb = 0.2 / 1024;
    // code = trunc(u * 1024 / 0.2) + 0x1FF, only the low 10 bits reach the converter.
    QTest::newRow("0 V") << 0.0 << 511 << false << -0.1 + 511 * lsb;
    QTest::newRow("0.05 V") << 0.05 << 767 << false << -0.1 + 767 * lsb;
    QTest::newRow("top") << 0.1 << 1023 << false << -0.1 + 1023 * lsb;
    QTest::newRow("just above: wraps to the bottom") << 0.1002 << 0 << true << -0.1;
    QTest::newRow("-0.1 V: wraps to the top") << -0.1 << 1023 << true << -0.1 + 1023 * lsb;
    QTest::newRow("truncates toward zero") << -0.09998 << 0 << false << -0.1;
    QTest::newRow("far above wraps modulo 1024") << 0.3125 << (1600 + 511) % 1024 << true << -0.1 + ((1600 + 511) % 1024) * lsb;
}

void TestQuantizer::firmwareDac()
{
    QFETCH(double, u);
    QFETCH(int, code);
    QFETCH(bool, overflow);
    QFETCH(double, out);
    const ConverterSpec dac = rehab::eenm::firmwareDac();
    const CodeResult r = fitCode(roundToCode(u * 1024 / 0.2, dac.rounding) + dac.codeOffset, dac);
    QCOMPARE(r.code, std::int64_t(code));
    QCOMPARE(r.overflowed, overflow);
    QCOMPARE(dacOutput(r.code, dac), out);
}

void TestQuantizer::clampInsteadOfWrap()
{
    ConverterSpec dac = rehab::eenm::firmwareDac();
    dac.overflow = Overflow::Clamp;
    QCOMPARE(fitCode(1024, dac).code, std::int64_t(1023));
    QCOMPARE(fitCode(-7, dac).code, std::int64_t(0));
    QVERIFY(fitCode(-7, dac).overflowed);
    QCOMPARE(fitCode(-7, dac).rawCode, std::int64_t(-7));
    dac.overflow = Overflow::Wrap;
    QCOMPARE(fitCode(-7, dac).code, std::int64_t(1017));
}

void TestQuantizer::naturalOffset()
{
    QCOMPARE(ConverterSpec::naturalOffset(-0.1, 1.1, 10), 0x55);
    QCOMPARE(ConverterSpec::naturalOffset(-0.1, 0.1, 10), 512);
    QCOMPARE(ConverterSpec::naturalOffset(0.0, 5.0, 12), 0);
}

QTEST_GUILESS_MAIN(TestQuantizer)
#include "tst_quantizer.moc"
