// SPDX-License-Identifier: GPL-3.0-or-later
// Step metrics against closed forms of first- and second-order responses.
#include "core/control/step_metrics.h"

#include <QtTest>

#include <bit>
#include <cmath>
#include <cstdint>
#include <functional>
#include <random>

using namespace rehab::control;

class TestStepMetrics : public QObject {
    Q_OBJECT
private slots:
    void firstOrder();
    void underdamped();
    void notSettled();
    void stillCreepingIsNotSettled_data();
    void stillCreepingIsNotSettled();
    void degenerate();
    void arraysEqualTheAccumulatorBitForBit_data();
    void arraysEqualTheAccumulatorBitForBit();
};

static void sampleResponse(double dt, double duration, const std::function<double(double)> &f, std::vector<double> &t,
                   std::vector<double> &y)
{
    for (double s = 0; s <= duration + 1e-12; s += dt) {
        t.push_back(s);
        y.push_back(f(s));
    }
}

void TestStepMetrics::firstOrder()
{
    const double tau = 0.5;
    std::vector<double> t, y;
    sampleResponse(1e-4, 20 * tau, [&](double s) { return 1.0 - std::exp(-s / tau); }, t, y);
    const StepMetrics m = computeStepMetrics(t, y, 1.0);
    QCOMPARE_LT(std::abs(m.riseTimeS - tau * std::log(9.0)), 1e-6);
    QCOMPARE_LT(std::abs(m.settlingTimeS - tau * std::log(50.0)), 2e-4);
    QCOMPARE(m.overshootPct, 0.0);
    QVERIFY(m.settled);
    QCOMPARE_LT(std::abs(m.steadyStateError), 1e-8);
    StepMetricsSpec onePct;
    onePct.settlingBand = 0.01;
    QCOMPARE_LT(std::abs(computeStepMetrics(t, y, 1.0, onePct).settlingTimeS - tau * std::log(100.0)), 2e-4);
}

void TestStepMetrics::underdamped()
{
    const double xi = 0.3, wn = 5.0, wd = wn * std::sqrt(1 - xi * xi);
    std::vector<double> t, y;
    sampleResponse(1e-4, 12.0, [&](double s) {
        return 1.0 - std::exp(-xi * wn * s) * (std::cos(wd * s) + xi / std::sqrt(1 - xi * xi) * std::sin(wd * s));
    }, t, y);
    const StepMetrics m = computeStepMetrics(t, y, 1.0);
    QCOMPARE_LT(std::abs(m.overshootPct - 100.0 * std::exp(-xi * M_PI / std::sqrt(1 - xi * xi))), 1e-3);
    QCOMPARE_LT(std::abs(m.peakTimeS - M_PI / wd), 2e-4);
    QCOMPARE_LT(std::abs(m.peak - (1.0 + std::exp(-xi * M_PI / std::sqrt(1 - xi * xi)))), 1e-6);
    // The envelope bound 4/(xi wn) is an upper bound of the 2 % settling time.
    QVERIFY(m.settlingTimeS < 4.0 / (xi * wn));
    QVERIFY(m.settlingTimeS > 2.0);
}

void TestStepMetrics::notSettled()
{
    std::vector<double> t, y;
    sampleResponse(0.01, 2.0, [](double s) { return std::sin(10 * s); }, t, y);
    const StepMetrics m = computeStepMetrics(t, y, 1.0);
    QVERIFY(!m.settled);
    QVERIFY(std::isnan(m.settlingTimeS));
}

void TestStepMetrics::stillCreepingIsNotSettled_data()
{
    // Responses that are still on their way at the end of a 10 s record, sampled every 1 ms: each is inside a band
    // around its own last sample only for its last few samples. Before, these read "settled at 9.99 s".
    QTest::addColumn<double>("tau");  // time constant of y = yEnd (1 - exp(-t / tau)) [s]
    QTest::addColumn<double>("yEnd"); // where it would end; 0.18 is an 82 % steady-state error
    QTest::addColumn<bool>("settled");
    QTest::newRow("82 % error, creeping (tau 50 s)") << 50.0 << 0.18 << false;
    QTest::newRow("ramp-like (tau 1000 s)") << 1000.0 << 1.0 << false;
    QTest::newRow("in the band for its last 6 % only (tau 5 s)") << 5.0 << 1.0 << false;
    QTest::newRow("settled by 7.3 s (tau 2 s)") << 2.0 << 1.0 << true;
    QTest::newRow("settled early (tau 0.5 s)") << 0.5 << 1.0 << true;
}

void TestStepMetrics::stillCreepingIsNotSettled()
{
    QFETCH(double, tau);
    QFETCH(double, yEnd);
    QFETCH(bool, settled);
    std::vector<double> t, y;
    sampleResponse(1e-3, 10.0, [&](double s) { return yEnd * (1.0 - std::exp(-s / tau)); }, t, y);
    const StepMetrics m = computeStepMetrics(t, y, 1.0);
    QCOMPARE(m.settled, settled);
    QCOMPARE(std::isfinite(m.settlingTimeS), settled);
    if (settled)
    {
        // |y - y_f| <= 0.02 |y_f| from -tau ln(0.02 (1 - E) + E), E = exp(-10 / tau)
        const double e = std::exp(-10.0 / tau);
        QCOMPARE_LT(std::abs(m.settlingTimeS + tau * std::log(0.02 * (1.0 - e) + e)), 2e-3);
    }
}

void TestStepMetrics::degenerate()
{
    QVERIFY(std::isnan(computeStepMetrics(std::vector<double>{}, std::vector<double>{}, 1.0).finalValue));
    const std::vector<double> t{0, 1, 2}, flat{0, 0, 0};
    const StepMetrics m = computeStepMetrics(t, flat, 1.0);
    QCOMPARE(m.steadyStateError, 1.0);
    QVERIFY(std::isnan(m.riseTimeS));
    const std::vector<double> bad{0, NAN, 1};
    QVERIFY(std::isnan(computeStepMetrics(t, bad, 1.0).peak));
    const Range r = rangeOf({3.0, -1.0, 2.0});
    QCOMPARE(r.min, -1.0);
    QCOMPARE(r.max, 3.0);
}

QTEST_GUILESS_MAIN(TestStepMetrics)
#include "tst_step_metrics.moc"

void TestStepMetrics::arraysEqualTheAccumulatorBitForBit_data()
{
    QTest::addColumn<int>("shape");
    QTest::addColumn<int>("samples");
    QTest::newRow("underdamped, noisy") << 0 << 3001;
    QTest::newRow("decreasing step") << 1 << 2000;
    QTest::newRow("still outside the band at the end") << 2 << 1500;
    QTest::newRow("flat with plateaus: ties for the peak, dy = 0 at a crossing") << 3 << 800;
    QTest::newRow("flat: no step at all") << 4 << 500;
    QTest::newRow("a NaN") << 5 << 400;
    QTest::newRow("two samples") << 0 << 2;
    QTest::newRow("one sample") << 0 << 1;
}

void TestStepMetrics::arraysEqualTheAccumulatorBitForBit()
{
    // computeStepMetrics over arrays searches where the accumulator tests every sample: the same numbers, bit for bit,
    // on random responses of every shape (a streamed run's metrics must equal a stored run's).
    QFETCH(int, shape);
    QFETCH(int, samples);
    const auto same = [](double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); };
    std::mt19937 rng(17u + unsigned(shape));
    std::uniform_real_distribution<double> noise(-1e-3, 1e-3), spread(0.5, 2.0);
    int settled = 0;
    for (int trial = 0; trial < 40; ++trial) {
        const double wn = 5.0 * spread(rng), xi = 0.3 * spread(rng), gain = spread(rng);
        std::vector<double> t, y;
        for (int k = 0; k < samples; ++k) {
            const double s = k * 1e-3;
            const double wd = wn * std::sqrt(1.0 - xi * xi);
            double v = gain * (1.0 - std::exp(-xi * wn * s) * std::cos(wd * s)) + noise(rng);
            if (shape == 1)
                v = -v;
            if (shape == 2)
                v += 0.2 * std::sin(3.0 * s) + (k == samples - 2 ? 0.5 : 0.0); // the sample before the last is out
            if (shape == 3)
                v = std::round(v * 8.0) / 8.0;
            if (shape == 4)
                v = 1.0;
            if (shape == 5 && k == samples / 2)
                v = std::nan("");
            t.push_back(s);
            y.push_back(v);
        }
        const StepMetricsSpec spec{0.02 * spread(rng), 0.1, 0.9};
        StepMetricsAccumulator acc(gain, spec);
        for (double v : y)
            acc.first(v);
        for (std::size_t k = 0; k < y.size(); ++k)
            acc.second(t[k], y[k]);
        const StepMetrics a = acc.result();
        const StepMetrics m = computeStepMetrics(t, y, gain, spec);
        const QByteArray where = QByteArray::number(trial);
        QVERIFY2(same(a.riseTimeS, m.riseTimeS), where);
        QVERIFY2(same(a.settlingTimeS, m.settlingTimeS), where);
        QVERIFY2(same(a.overshootPct, m.overshootPct), where);
        QVERIFY2(same(a.peak, m.peak), where);
        QVERIFY2(same(a.peakTimeS, m.peakTimeS), where);
        QVERIFY2(same(a.steadyStateError, m.steadyStateError), where);
        QVERIFY2(same(a.finalValue, m.finalValue), where);
        QVERIFY2(a.settled == m.settled, where);
        if (shape == 2 && samples > 2)
            QVERIFY2(!m.settled, where);
        settled += m.settled ? 1 : 0;
    }
    // the rows reach the branches they are about
    if ((shape == 0 || shape == 3) && samples > 2)
        QVERIFY(settled > 0);
    if (shape >= 4 || samples < 3)
        QCOMPARE(settled, 0);
}
