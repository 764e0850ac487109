// SPDX-License-Identifier: GPL-3.0-or-later
// The modulation law, the recruitment curve and the safety envelope against hand computations.
#include "core/eenm/stimulation.h"

#include <QtTest>

#include <cmath>
#include <limits>

using namespace rehab::eenm;

class TestStimulation : public QObject {
    Q_OBJECT
private slots:
    void chargeEnergyDensity_data();
    void chargeEnergyDensity();
    void modulationLaw_data();
    void modulationLaw();
    void recruitmentCurve_data();
    void recruitmentCurve();
    void everyLimitRefuses_data();
    void everyLimitRefuses();
    void stimulatorCheckedAtItsLargestPulse();
    void slewRampsAndStopIsImmediate();
    void invalidStimulator_data();
    void invalidStimulator();
    void uncheckedIsNeverWithin();
    void nanIsExceeded_data();
    void nanIsExceeded();
    void energyCeilingOfTheStandard_data();
    void energyCeilingOfTheStandard();
};

void TestStimulation::chargeEnergyDensity_data()
{
    QTest::addColumn<double>("currentMa");
    QTest::addColumn<double>("pulseWidthUs");
    QTest::addColumn<bool>("biphasic");
    QTest::addColumn<double>("chargeUc");
    QTest::addColumn<double>("energyMj");
    QTest::addColumn<double>("densityUcPerCm2"); // over 25 cm2
    // Q = I PW; E = I^2 R PW per phase into 500 ohm, twice for biphasic
    // 40 mA, 300 us: Q = 12 uC; E = 0.04^2 * 500 * 300e-6 = 0.24 mJ per phase; 12 / 25 = 0.48 uC/cm2
    QTest::newRow("40 mA 300 us biphasic") << 40.0 << 300.0 << true << 12.0 << 0.48 << 0.48;
    QTest::newRow("40 mA 300 us monophasic") << 40.0 << 300.0 << false << 12.0 << 0.24 << 0.48;
    // 130 mA, 500 us: 65 uC; 0.13^2 * 500 * 500e-6 = 4.225 mJ per phase
    QTest::newRow("RehaStim 2 maximum") << 130.0 << 500.0 << true << 65.0 << 8.45 << 2.6;
    // 1 A, 500 us: 500 uC; 1 * 500 * 500e-6 = 250 mJ per phase, 500 mJ for both: above IEC 60601-2-10's 300 mJ
    QTest::newRow("1 A 500 us") << 1000.0 << 500.0 << true << 500.0 << 500.0 << 20.0;
}

void TestStimulation::chargeEnergyDensity()
{
    QFETCH(double, currentMa);
    QFETCH(double, pulseWidthUs);
    QFETCH(bool, biphasic);
    QFETCH(double, chargeUc);
    QFETCH(double, energyMj);
    QFETCH(double, densityUcPerCm2);
    Pulse p;
    p.currentMa = currentMa;
    p.pulseWidthUs = pulseWidthUs;
    p.biphasic = biphasic;
    p.frequencyHz = 40.0;
    QVERIFY(std::abs(p.chargePerPhaseUc() - chargeUc) < 1e-9 * chargeUc);
    QVERIFY2(std::abs(p.energyMj(500.0) - energyMj) < 1e-9 * energyMj, qPrintable(QString::number(p.energyMj(500.0))));
    const EnvelopeCheck c = checkPulse(p, SafetyEnvelope{});
    QCOMPARE(c.margins.size(), std::size_t(6));
    QCOMPARE(c.margins[4].key, QStringLiteral("chargeDensity"));
    QVERIFY(std::abs(c.margins[4].value - densityUcPerCm2) < 1e-9);
    QCOMPARE(c.margins[5].key, QStringLiteral("energyPerPulse"));
    QVERIFY(std::abs(c.margins[5].value - energyMj) < 1e-9 * energyMj);
    QCOMPARE(c.margins[5].limit, 300.0);
}

void TestStimulation::modulationLaw_data()
{
    QTest::addColumn<QString>("modulation");
    QTest::addColumn<double>("u");
    QTest::addColumn<bool>("pulse");
    QTest::addColumn<double>("value");
    // min + (u - 0) / 0.1 (max - min): PW 20..500 us, current 1..130 mA, frequency 10..100 Hz
    QTest::newRow("pw off at 0 V") << "pw" << 0.0 << false << 0.0;
    QTest::newRow("pw off below 0 V") << "pw" << -0.05 << false << 0.0;
    QTest::newRow("pw half scale") << "pw" << 0.05 << true << 260.0;
    QTest::newRow("pw full scale") << "pw" << 0.1 << true << 500.0;
    QTest::newRow("pw above full scale") << "pw" << 0.2 << true << 500.0;
    QTest::newRow("amplitude half scale") << "amplitude" << 0.05 << true << 65.5;
    QTest::newRow("frequency quarter scale") << "frequency" << 0.025 << true << 32.5;
}

void TestStimulation::modulationLaw()
{
    QFETCH(QString, modulation);
    QFETCH(double, u);
    QFETCH(bool, pulse);
    QFETCH(double, value);
    StimulatorSpec s;
    s.modulation = *modulationFromKey(modulation);
    QVERIFY(!validateStimulator(s));
    const auto v = modulatedValueFor(s, u);
    QCOMPARE(v.has_value(), pulse);
    if (!pulse)
        return;
    QVERIFY2(std::abs(*v - value) < 1e-9, qPrintable(QString::number(*v)));
    if (u <= s.inputMaxV)
        QVERIFY(std::abs(inputFor(s, *v) - u) < 1e-12);
    const Pulse p = pulseWith(s, *v);
    QCOMPARE(p.pulseWidthUs, s.modulation == Modulation::PulseWidth ? value : s.pulseWidthUs);
    QCOMPARE(p.currentMa, s.modulation == Modulation::Amplitude ? value : s.currentMa);
    QCOMPARE(p.frequencyHz, s.modulation == Modulation::Frequency ? value : s.frequencyHz);
    QCOMPARE(p.durationUs(), 2.0 * p.pulseWidthUs + 100.0); // biphasic with the 100 us gap
}

void TestStimulation::recruitmentCurve_data()
{
    QTest::addColumn<QString>("shape");
    QTest::addColumn<double>("chargeUc");
    QTest::addColumn<double>("activation");
    // threshold 4 uC, saturation 16 uC
    QTest::newRow("linear below threshold") << "linear" << 3.0 << 0.0;
    QTest::newRow("linear at threshold") << "linear" << 4.0 << 0.0;
    QTest::newRow("linear midway") << "linear" << 10.0 << 0.5;
    QTest::newRow("linear quarter") << "linear" << 7.0 << 0.25;
    QTest::newRow("linear above saturation") << "linear" << 20.0 << 1.0;
    // sigmoid: k = 4 / 12, a0 = 1 / (1 + e^(k 10)) = 0.034445; a(10) = (0.5 - a0) / (1 - a0) = 0.482163
    QTest::newRow("sigmoid midpoint") << "sigmoid" << 10.0 << 0.4821631;
    QTest::newRow("sigmoid at zero") << "sigmoid" << 0.0 << 0.0;
}

void TestStimulation::recruitmentCurve()
{
    QFETCH(QString, shape);
    QFETCH(double, chargeUc);
    QFETCH(double, activation);
    RecruitmentCurve c;
    c.shape = *recruitmentShapeFromKey(shape);
    QVERIFY(!validateRecruitment(c));
    QVERIFY2(std::abs(c.activation(chargeUc) - activation) < 1e-6, qPrintable(QString::number(c.activation(chargeUc), 'g', 8)));
    // the inverse gives back the charge wherever the curve is strictly increasing
    if (activation > 0.0 && activation < 1.0)
        QVERIFY(std::abs(c.inverse(activation) - chargeUc) < 1e-5); // activation given to 7 digits
    if (c.shape == RecruitmentCurve::Shape::Sigmoid)
        for (double a : {0.01, 0.2, 0.7, 0.95})
            QVERIFY(std::abs(c.activation(c.inverse(a)) - a) < 1e-9);
}

void TestStimulation::everyLimitRefuses_data()
{
    QTest::addColumn<QString>("key");
    QTest::addColumn<double>("value");
    QTest::addColumn<double>("limit");
    QTest::addColumn<double>("byPct");
    // the pulse: 40 mA, 300 us, biphasic, 40 Hz: 12 uC, 0.48 mJ, 0.48 uC/cm2 over 25 cm2
    QTest::newRow("pulse width") << "pulseWidth" << 300.0 << 250.0 << 20.0;
    QTest::newRow("current") << "current" << 40.0 << 30.0 << 100.0 / 3.0;
    QTest::newRow("frequency") << "frequency" << 40.0 << 30.0 << 100.0 / 3.0;
    QTest::newRow("charge per phase") << "chargePerPhase" << 12.0 << 10.0 << 20.0;
    QTest::newRow("charge density") << "chargeDensity" << 0.48 << 0.4 << 20.0;
    QTest::newRow("energy per pulse") << "energyPerPulse" << 0.48 << 0.4 << 20.0;
}

void TestStimulation::everyLimitRefuses()
{
    QFETCH(QString, key);
    QFETCH(double, value);
    QFETCH(double, limit);
    QFETCH(double, byPct);
    Pulse p;
    p.currentMa = 40.0;
    p.pulseWidthUs = 300.0;
    p.frequencyHz = 40.0;
    SafetyEnvelope e;
    QVERIFY(checkPulse(p, e).within());
    if (key == QLatin1String("pulseWidth"))
        e.maxPulseWidthUs = limit;
    else if (key == QLatin1String("current"))
        e.maxCurrentMa = limit;
    else if (key == QLatin1String("frequency"))
        e.maxFrequencyHz = limit;
    else if (key == QLatin1String("chargePerPhase"))
        e.maxChargePerPhaseUc = limit;
    else if (key == QLatin1String("chargeDensity"))
        e.maxChargeDensityUcPerCm2 = limit;
    else
        e.maxEnergyPerPulseMj = limit;
    const EnvelopeCheck c = checkPulse(p, e);
    QVERIFY(!c.within());
    QCOMPARE(c.exceeded.size(), std::size_t(1)); // that limit alone
    QCOMPARE(c.exceeded[0].key, key);
    QVERIFY(std::abs(c.exceeded[0].value - value) < 1e-9);
    QVERIFY(std::abs(c.exceeded[0].margin - (limit - value)) < 1e-9);
    QVERIFY(std::abs(-c.exceeded[0].marginPct - byPct) < 1e-9);
    const QStringList words = c.violations();
    QCOMPARE(words.size(), 1);
    QVERIFY2(words[0].contains(limitName(key)) && words[0].contains(QStringLiteral("exceeds its limit of %1").arg(limit, 0, 'g', 4)) &&
                 words[0].contains(QStringLiteral("by %1").arg(value - limit, 0, 'g', 4)),
             qPrintable(words[0]));
}

void TestStimulation::stimulatorCheckedAtItsLargestPulse()
{
    StimulatorSpec s; // PW modulation up to 500 us at 40 mA: 20 uC
    SafetyEnvelope e;
    EnvelopeCheck c = checkStimulator(s, e);
    QVERIFY(c.within());
    QCOMPARE(c.margins[0].value, 500.0);
    QVERIFY(std::abs(c.margins[3].value - 20.0) < 1e-9);
    QVERIFY(std::abs(c.margins[3].margin - 45.0) < 1e-9);
    e.maxPulseWidthUs = 400.0; // the patient's limit below the law's range: refused, not clamped
    c = checkStimulator(s, e);
    QCOMPARE(c.exceeded.size(), std::size_t(1));
    QCOMPARE(c.exceeded[0].key, QStringLiteral("pulseWidth"));
    QCOMPARE(c.exceeded[0].margin, -100.0);
    s.modulation = Modulation::Frequency; // fixed 300 us now; the law's largest rate 100 Hz against 50
    e.maxFrequencyHz = 50.0;
    c = checkStimulator(s, e);
    QCOMPARE(c.exceeded.size(), std::size_t(1));
    QCOMPARE(c.exceeded[0].key, QStringLiteral("frequency"));
    QCOMPARE(c.exceeded[0].value, 100.0);
}

void TestStimulation::slewRampsAndStopIsImmediate()
{
    SlewLimiter l(50.0, 20.0); // 50 us per pulse, from the 20 us minimum
    const double up[] = {70, 120, 170, 220, 270, 300, 300};
    for (double v : up)
        QCOMPARE(l.next(300.0), std::optional<double>(v));
    const double down[] = {250, 200, 150, 100, 100};
    for (double v : down)
        QCOMPARE(l.next(100.0), std::optional<double>(v));
    // a command of no pulse ramps down to the minimum, then no pulse
    QCOMPARE(l.next(std::nullopt), std::optional<double>(50.0));
    QCOMPARE(l.next(std::nullopt), std::optional<double>());
    for (double v : {70.0, 120.0, 170.0})
        QCOMPARE(l.next(500.0), std::optional<double>(v));
    l.stop(); // from 170 us to nothing at the very next pulse: never rate-limited
    QVERIFY(l.stopped());
    QCOMPARE(l.next(500.0), std::optional<double>());
    QCOMPARE(l.next(500.0), std::optional<double>());
}

void TestStimulation::invalidStimulator_data()
{
    QTest::addColumn<int>("which");
    QTest::addColumn<QString>("mentions");
    QTest::newRow("input range") << 0 << "input range";
    QTest::newRow("pulse does not fit") << 1 << "does not fit";
    QTest::newRow("fixed current outside") << 2 << "fixed current";
    QTest::newRow("negative gap") << 3 << "interphase gap";
}

void TestStimulation::invalidStimulator()
{
    QFETCH(int, which);
    QFETCH(QString, mentions);
    StimulatorSpec s;
    switch (which) {
    case 0: s.inputMaxV = 0.0; break;
    case 1: s.modulation = Modulation::Frequency; s.frequencyMaxHz = 1000.0; s.pulseWidthUs = 500.0; break; // 1100 us in 1 ms
    case 2: s.currentMa = 200.0; break;
    default: s.interphaseGapUs = -1.0; break;
    }
    const auto e = validateStimulator(s);
    QVERIFY(e);
    QVERIFY2(e->contains(mentions), qPrintable(*e));
}

/// An envelope check that was never made is not "within"; checkStimulator and checkPulse check their inputs.
void TestStimulation::uncheckedIsNeverWithin()
{
    QVERIFY(!EnvelopeCheck{}.within());
    const EnvelopeCheck ok = checkStimulator(StimulatorSpec{}, SafetyEnvelope{});
    QVERIFY(ok.checked && ok.within() && ok.error.isEmpty());
    StimulatorSpec bad;
    bad.inputMaxV = 0.0;
    const EnvelopeCheck c = checkStimulator(bad, SafetyEnvelope{});
    QVERIFY(!c.checked && !c.within());
    QVERIFY2(c.error.contains(QStringLiteral("input range")), qPrintable(c.error));
    SafetyEnvelope zero;
    zero.maxCurrentMa = 0.0;
    const EnvelopeCheck z = checkPulse(largestPulse(StimulatorSpec{}), zero);
    QVERIFY(!z.checked && !z.within() && !z.error.isEmpty());
}

void TestStimulation::nanIsExceeded_data()
{
    QTest::addColumn<int>("which");
    QTest::newRow("pulse width NaN") << 0;
    QTest::newRow("current NaN") << 1;
    QTest::newRow("limit NaN") << 2;
    QTest::newRow("electrode area NaN") << 3;
}

void TestStimulation::nanIsExceeded()
{
    QFETCH(int, which);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    LimitMargin m;
    m.margin = nan;
    QVERIFY(m.exceeded());
    Pulse p = largestPulse(StimulatorSpec{});
    SafetyEnvelope e;
    switch (which) {
    case 0: p.pulseWidthUs = nan; break;
    case 1: p.currentMa = nan; break;
    case 2: e.maxChargePerPhaseUc = nan; break;
    default: e.electrodeAreaCm2 = nan; break;
    }
    QVERIFY(!checkPulse(p, e).within());
}

void TestStimulation::energyCeilingOfTheStandard_data()
{
    QTest::addColumn<double>("maxEnergyMj");
    QTest::addColumn<double>("loadOhm");
    QTest::addColumn<bool>("accepted");
    QTest::newRow("300 mJ into 500 ohm") << 300.0 << 500.0 << true;
    QTest::newRow("0.5 mJ") << 0.5 << 500.0 << true;
    QTest::newRow("1000 mJ into 500 ohm") << 1000.0 << 500.0 << false;
    QTest::newRow("300.01 mJ") << 300.01 << 500.0 << false;
    QTest::newRow("1000 mJ into 1000 ohm") << 1000.0 << 1000.0 << false;
    QTest::newRow("301 mJ into 100 ohm") << 301.0 << 100.0 << false;
}

/// IEC 60601-2-10's 300 mJ per pulse can be lowered, never raised; a 500 mJ pulse never passes.
void TestStimulation::energyCeilingOfTheStandard()
{
    QFETCH(double, maxEnergyMj);
    QFETCH(double, loadOhm);
    QFETCH(bool, accepted);
    SafetyEnvelope e;
    e.maxEnergyPerPulseMj = maxEnergyMj;
    e.loadOhm = loadOhm;
    const auto err = validateEnvelope(e);
    QCOMPARE(!err.has_value(), accepted);
    if (accepted)
        return;
    QVERIFY2(err->contains(QStringLiteral("IEC 60601-2-10")) && err->contains(QStringLiteral("300 mJ")), qPrintable(*err));
    Pulse big; // 1 A for 500 us into 500 ohm, monophasic: 250 mJ; biphasic 500 mJ
    big.currentMa = 1000.0;
    big.pulseWidthUs = 500.0;
    big.frequencyHz = 40.0;
    e.maxCurrentMa = 2000.0;
    e.maxChargePerPhaseUc = 1000.0;
    e.maxChargeDensityUcPerCm2 = 100.0;
    QVERIFY(!checkPulse(big, e).within());
}

QTEST_GUILESS_MAIN(TestStimulation)
#include "tst_stimulation.moc"
