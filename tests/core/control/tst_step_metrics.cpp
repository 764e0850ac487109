// SPDX-License-Identifier: GPL-3.0-or-later
// Step metrics against closed forms of first- and second-order responses.
#include "core/control/step_metrics.h"

#include <QtTest>

#include <cmath>
#include <functional>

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
