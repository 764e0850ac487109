// SPDX-License-Identifier: GPL-3.0-or-later
// Tests of the first-order identification: recovery from simulated noisy steps, the filter, and the refusals.
#include "core/io/motor_step_csv.h"
#include "core/wheelchair/motor_identification.h"
#include "core/wheelchair/motor_model.h"

#include <QtTest>

#include <cmath>
#include <random>

using namespace rehab::wheelchair;

namespace {
struct Record {
    std::vector<double> t, u, y;
};

/// A 7 V step at stepS through the exact ZOH model, sampled at ts, with white noise and an offset.
Record simulateStep(const MotorModel &m, double ts, double durationS, double stepS, double noiseStd, unsigned seed,
                    double offset = 0.0)
{
    Record r;
    MotorStepper s(m, ts);
    std::mt19937 rng(seed);
    std::normal_distribution<double> noise(0.0, noiseStd);
    const int n = static_cast<int>(std::lround(durationS / ts)) + 1;
    for (int k = 0; k < n; ++k) {
        const double t = k * ts;
        const double u = t >= stepS ? 7.0 : 0.0;
        r.t.push_back(t);
        r.u.push_back(u);
        r.y.push_back(s.speed() + offset + (noiseStd > 0.0 ? noise(rng) : 0.0));
        s.step(u);
    }
    return r;
}
} // namespace

class TstIdentification : public QObject {
    Q_OBJECT
private slots:
    void noiseFreeIsExact()
    {
        const MotorModel m = paperLeftMotor();
        const Record r = simulateStep(m, 1e-3, 1.5, 0.2, 0.0, 1);
        const IdentificationResult res = identifyFirstOrder(r.t, r.u, r.y, {0.0});
        QVERIFY2(res.fit, qPrintable(res.error));
        QVERIFY(std::abs(res.fit->gain / m.gainRadSPerV - 1.0) < 1e-6);
        QVERIFY(std::abs(res.fit->timeConstantS / m.timeConstantS - 1.0) < 1e-6);
        QVERIFY(res.fit->nrmsePercent < 1e-3);
        QVERIFY(std::abs(res.fit->stepTimeS - 0.2) < 1e-12);
        QCOMPARE(res.fit->stepAmplitudeV, 7.0);
    }

    void noisyStepsWithin2Percent_data()
    {
        QTest::addColumn<bool>("left");
        QTest::addColumn<double>("noiseFraction");
        QTest::addColumn<unsigned>("seed");
        for (unsigned seed = 1; seed <= 5; ++seed) {
            QTest::addRow("left 2%% noise #%u", seed) << true << 0.02 << seed;
            QTest::addRow("right 2%% noise #%u", seed) << false << 0.02 << seed + 100;
        }
    }
    void noisyStepsWithin2Percent()
    {
        QFETCH(bool, left);
        QFETCH(double, noiseFraction);
        QFETCH(unsigned, seed);
        const MotorModel m = left ? paperLeftMotor() : paperRightMotor();
        const double final = 7.0 * m.gainRadSPerV;
        const Record r = simulateStep(m, 1e-3, 2.0, 0.2, noiseFraction * final, seed, 3.0);
        const IdentificationResult res = identifyFirstOrder(r.t, r.u, r.y); // default 50 Hz filter
        QVERIFY2(res.fit, qPrintable(res.error));
        QVERIFY2(std::abs(res.fit->gain / m.gainRadSPerV - 1.0) < 0.02, qPrintable(QString::number(res.fit->gain)));
        QVERIFY2(std::abs(res.fit->timeConstantS / m.timeConstantS - 1.0) < 0.02, qPrintable(QString::number(res.fit->timeConstantS)));
        qInfo("K %.4f (ARX %.4f), T %.5f (ARX %.5f), NRMSE %.2f %%", res.fit->gain, res.fit->arxGain, res.fit->timeConstantS,
              res.fit->arxTimeConstantS, res.fit->nrmsePercent);
        QVERIFY(res.fit->nrmsePercent > 0.0 && res.fit->nrmsePercent < 10.0);
        QCOMPARE(res.fit->residuals.size(), r.t.size());
        QVERIFY(std::abs(res.fit->restOutput - 3.0) < 1.0);
    }

    void lowPassFilter()
    {
        // DC passes with unit gain; at the cut-off the 2nd-order Butterworth attenuates by 1/sqrt(2).
        const double ts = 1e-3, fc = 50.0;
        std::vector<double> dc(200, 2.5);
        QVERIFY(std::abs(butterworthLowPass(dc, fc, ts).back() - 2.5) < 1e-12);
        std::vector<double> sine(4000);
        for (std::size_t i = 0; i < sine.size(); ++i)
            sine[i] = std::sin(2.0 * M_PI * fc * ts * static_cast<double>(i));
        const auto out = butterworthLowPass(sine, fc, ts);
        double peak = 0.0;
        for (std::size_t i = 3000; i < out.size(); ++i)
            peak = std::max(peak, std::abs(out[i]));
        QVERIFY(std::abs(peak - 1.0 / std::sqrt(2.0)) < 0.01);
    }

    void refusals()
    {
        const Record good = simulateStep(paperLeftMotor(), 1e-3, 1.0, 0.1, 0.0, 1);
        // Too short.
        Record shortRec = good;
        shortRec.t.resize(10);
        shortRec.u.resize(10);
        shortRec.y.resize(10);
        QVERIFY(identifyFirstOrder(shortRec.t, shortRec.u, shortRec.y).error.contains(QStringLiteral("too short")));
        // No step.
        Record flat = good;
        std::fill(flat.u.begin(), flat.u.end(), 7.0);
        QVERIFY(identifyFirstOrder(flat.t, flat.u, flat.y).error.contains(QStringLiteral("no step")));
        // Constant output.
        Record dead = good;
        std::fill(dead.y.begin(), dead.y.end(), 0.0);
        QVERIFY(identifyFirstOrder(dead.t, dead.u, dead.y).error.contains(QStringLiteral("constant")));
        // Step at the very end.
        Record late = good;
        for (std::size_t i = 0; i < late.u.size(); ++i)
            late.u[i] = i + 5 >= late.u.size() ? 7.0 : 0.0;
        QVERIFY(identifyFirstOrder(late.t, late.u, late.y).error.contains(QStringLiteral("end of the record")));
        // Irregular sampling.
        Record jitter = good;
        jitter.t[50] += 0.0005;
        QVERIFY(identifyFirstOrder(jitter.t, jitter.u, jitter.y).error.contains(QStringLiteral("equally spaced")));
        // Cut-off above Nyquist.
        QVERIFY(identifyFirstOrder(good.t, good.u, good.y, {600.0}).error.contains(QStringLiteral("half the sampling rate")));
        // Not a first-order response: the speed runs away.
        Record runaway = good;
        for (std::size_t i = 0; i < runaway.y.size(); ++i)
            runaway.y[i] = std::exp(5.0 * runaway.t[i]);
        QVERIFY(!identifyFirstOrder(runaway.t, runaway.u, runaway.y).fit);
        // Too few CSV columns.
        rehab::io::CsvTable table;
        table.columns = {good.t, good.u};
        QVERIFY(rehab::io::identifyMotorStep(table).error.contains(QStringLiteral("three columns")));
    }

    void shortRecordWarns()
    {
        const Record r = simulateStep(paperLeftMotor(), 1e-3, 0.3, 0.1, 0.0, 1);
        const IdentificationResult res = identifyFirstOrder(r.t, r.u, r.y);
        QVERIFY(res.fit);
        QVERIFY(!res.fit->warnings.empty());
    }
};

QTEST_APPLESS_MAIN(TstIdentification)
#include "tst_motor_identification.moc"
