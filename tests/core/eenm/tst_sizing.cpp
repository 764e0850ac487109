// SPDX-License-Identifier: GPL-3.0-or-later
// Converter bits (eqs. 2.7, 2.8) and word length (section 4.2.1.1) against the thesis's numbers.
#include "core/eenm/sizing.h"

#include <QtTest>

using namespace rehab::eenm;

class TestSizing : public QObject {
    Q_OBJECT
private slots:
    void thesisConverters();
    void thesisWordLength();
    void chapter3Example();
    void float32StallEstimate();
};

void TestSizing::thesisConverters()
{
    const ConverterSizing adc = adcBitsNeeded(-0.1, 1.1, 0.01);
    QCOMPARE_LT(std::abs(adc.exactBits - 6.9069), 1e-4);
    QCOMPARE(adc.bits, 7);
    const ConverterSizing dac = dacBitsNeeded(-0.1, 0.1, 30.5, 0.01);
    QCOMPARE_LT(std::abs(dac.exactBits - 9.2527), 1e-4);
    QCOMPARE(dac.bits, 10);
    // Exactly a power of two needs no extra bit.
    QCOMPARE(adcBitsNeeded(0.0, 1.0, 1.0 / 256).bits, 8);
}

void TestSizing::thesisWordLength()
{
    // Section 4.2.1.1: Kd = 2.3969e-4 alone needs 14 bits; Ki Ts = 5.0198e-5 = 2^-14.28 needs 16.
    const rehab::control::PidGains g{4.7605e-3, 5.0198e-2, 2.3969e-4};
    const WordLength w = wordLengthNeeded(g, 1e-3, 1.0 / 30.5);
    QCOMPARE(w.smallestName, QStringLiteral("Ki*Ts"));
    QCOMPARE_LT(std::abs(w.exponent + 14.28), 0.005);
    QCOMPARE(w.mantissaBits, 15);
    QCOMPARE(w.totalBits, 16);
    QVERIFY(w.fitsFloat32);
    const WordLength kdOnly = wordLengthNeeded({4.7605e-3, 5.0198e-2, 2.3969e-4}, 1.0, 1.0 / 30.5);
    QCOMPARE(kdOnly.smallestName, QStringLiteral("Kd"));
    QCOMPARE(kdOnly.totalBits, 14);
}

void TestSizing::chapter3Example()
{
    // Section 3.2.1.1: 7.5e-5 = 2^-13.7 -> 14 mantissa bits + sign = 15. Section 2.2.4: 1.7e-6 -> 20 bits.
    QCOMPARE(wordLengthNeeded({1.0, 7.5e-5, 1.0}, 1.0, 1.0).totalBits, 15);
    const WordLength w = wordLengthNeeded({0.1, 0.1 / 1200.0, 0.0}, 0.02, 1.0);
    QCOMPARE(w.mantissaBits, 20);
    QVERIFY(wordLengthNeeded({1.0, 1e-9, 1.0}, 1.0, 1.0).fitsFloat32 == false);
}

void TestSizing::float32StallEstimate()
{
    // I at rest = 1/30.5 = 0.0328: ulp(float) = 2^-28 (3.7e-9); Ki Ts = 5.02e-5: stall below 3.7e-5 V.
    const WordLength w = wordLengthNeeded({4.7605e-3, 5.0198e-2, 2.3969e-4}, 1e-3, 1.0 / 30.5);
    const double expected = std::ldexp(1.0, -28) / 2.0 / 5.0198e-5;
    QCOMPARE_LT(std::abs(w.integratorStallError - expected), 1e-9 * expected);
}

QTEST_GUILESS_MAIN(TestSizing)
#include "tst_sizing.moc"
