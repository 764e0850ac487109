// SPDX-License-Identifier: GPL-3.0-or-later
// Frequency response of discrete loops: closed forms, the unwrapped phase, and the points at the margin frequencies.
#include "tests/core/control/pid_loop.h"
#include "core/control/frequency_response.h"
#include "core/control/margins.h"
#include "core/io/csv.h"

#include <QTest>

#include <cmath>
#include <numbers>
#include <stdexcept>

using namespace rehab::control;

namespace {
using rehab::test::Pi;
using rehab::test::pidLoop;
constexpr double DegPerRad = 180.0 / Pi;

/// k / (z - a)^order
TransferFunction lag(double k, double a, int order, double ts)
{
    Polynomial den = Polynomial::fromDescending({1.0});
    for (int i = 0; i < order; ++i)
        den = den * Polynomial::fromDescending({1.0, -a});
    return TransferFunction::discrete(Polynomial::fromDescending({k}), den, ts);
}


/// The distance of a phase [deg] to -180 deg, modulo 360.
double offMinus180(double deg)
{
    return std::abs(std::remainder(deg + 180.0, 360.0));
}
} // namespace

class TestFrequencyResponse : public QObject {
    Q_OBJECT

private slots:
    /// k / (z - a)^n at z = e^{jt}: |L| = k / |e^{jt} - a|^n, arg L = -n atan2(sin t, cos t - a), continuous on
    /// (0, pi] from 0 down to -n 180 deg. With few points the phase steps exceed 180 deg between grid points.
    void lagInClosedForm_data()
    {
        QTest::addColumn<double>("k");
        QTest::addColumn<double>("a");
        QTest::addColumn<int>("order");
        QTest::addColumn<int>("points");
        QTest::newRow("first order") << 0.5 << 0.8 << 1 << 200;
        QTest::newRow("third order, past -360 deg") << 0.2 << 0.9 << 3 << 300;
        QTest::newRow("third order, 6 points") << 0.2 << 0.9 << 3 << 6;
        QTest::newRow("fifth order, 4 points") << 1.0 << 0.6 << 5 << 4;
        QTest::newRow("negative pole") << 2.0 << -0.5 << 2 << 50;
    }
    void lagInClosedForm()
    {
        QFETCH(double, k);
        QFETCH(double, a);
        QFETCH(int, order);
        QFETCH(int, points);
        const double ts = 0.01;
        FrequencyGridSpec grid;
        grid.points = points;
        const FrequencyResponse r = frequencyResponse(lag(k, a, order, ts), grid);
        QCOMPARE(int(r.radS.size()), points);
        QCOMPARE(r.radS.back(), Pi / ts);
        QVERIFY(std::abs(r.radS.front() - Pi / ts / 1000.0) <= 1e-9 * r.radS.front());
        for (std::size_t i = 0; i < r.radS.size(); ++i) {
            const double t = r.radS[i] * ts;
            const std::complex<double> d(std::cos(t) - a, std::sin(t));
            const double magDb = 20.0 * std::log10(k / std::pow(std::abs(d), order));
            // atan2(sin t, cos t - a) in [0, pi] for t in (0, pi]: the closed form needs no unwrapping
            const double phase = -order * std::atan2(std::sin(t), std::cos(t) - a) * DegPerRad;
            QVERIFY2(std::abs(r.magnitudeDb[i] - magDb) <= 1e-9, qPrintable(QString::number(i)));
            QVERIFY2(std::abs(r.phaseDeg[i] - phase) <= 1e-9,
                     qPrintable(QStringLiteral("point %1: %2 vs %3").arg(i).arg(r.phaseDeg[i]).arg(phase)));
            QVERIFY(std::abs(r.value[i] - k / std::pow(d, order)) <= 1e-12 * std::abs(r.value[i]));
        }
        QVERIFY(std::abs(r.phaseDeg.back() + 180.0 * order) <= 1e-9);
    }

    /// An integrator and a double lag, k z / ((z - 1)(z - a)^2): arg L = (t - pi)/2 - 2 atan2(sin t, cos t - a),
    /// from near -90 deg (the first point in (-180, 180]) through -180 deg without a jump to +180, down to -360.
    void phaseUnwrapsAcrossMinus180()
    {
        const double ts = 0.05, a = 0.6;
        const auto loop = TransferFunction::discrete(Polynomial::fromDescending({0.3, 0.0}),
                                                     Polynomial::fromDescending({1.0, -1.0}) *
                                                         Polynomial::fromDescending({1.0, -a}) *
                                                         Polynomial::fromDescending({1.0, -a}),
                                                     ts);
        const FrequencyResponse r = frequencyResponse(loop);
        QVERIFY(r.phaseDeg.front() < -89.0 && r.phaseDeg.front() > -91.0);
        bool below = false;
        for (std::size_t i = 0; i < r.phaseDeg.size(); ++i) {
            const double t = r.radS[i] * ts;
            const double phase = ((t - Pi) / 2.0 - 2.0 * std::atan2(std::sin(t), std::cos(t) - a)) * DegPerRad;
            QVERIFY2(std::abs(r.phaseDeg[i] - phase) <= 1e-9,
                     qPrintable(QStringLiteral("point %1: %2 vs %3").arg(i).arg(r.phaseDeg[i]).arg(phase)));
            if (i > 0)
                QVERIFY2(std::abs(r.phaseDeg[i] - r.phaseDeg[i - 1]) < 10.0, qPrintable(QString::number(i)));
            below = below || r.phaseDeg[i] < -181.0;
        }
        QVERIFY(below);
        QVERIFY(std::abs(r.phaseDeg.back() + 360.0) <= 1e-9);
    }

    /// Included frequencies are on the grid exactly; the grid starts a decade below the lowest of them; ascending.
    void includedFrequenciesAreGridPoints()
    {
        const double ts = 0.001;
        FrequencyGridSpec grid;
        grid.points = 100;
        grid.includeRadS = {0.0123, 1.5, Pi / ts, 2.0 * Pi / ts, -1.0, 5.0};
        const FrequencyResponse r = frequencyResponse(lag(0.1, 0.5, 1, ts), grid);
        for (double w : {0.0123, 1.5, 5.0})
            QVERIFY2(std::find(r.radS.begin(), r.radS.end(), w) != r.radS.end(), qPrintable(QString::number(w)));
        QCOMPARE(r.radS.front(), 0.00123);
        QCOMPARE(r.radS.back(), Pi / ts);
        QCOMPARE(int(r.radS.size()), 103); // Nyquist replaces the last grid point; the others are outside
        for (std::size_t i = 1; i < r.radS.size(); ++i)
            QVERIFY(r.radS[i] > r.radS[i - 1]);
        QCOMPARE(r.magnitudeDb.size(), r.radS.size());
        QCOMPARE(r.phaseDeg.size(), r.radS.size());
        QCOMPARE(r.value.size(), r.radS.size());
    }

    void rejectsWhatIsNotADiscreteLoop()
    {
        const auto continuous = TransferFunction::continuous(Polynomial::fromDescending({1.0}),
                                                             Polynomial::fromDescending({1.0, 1.0}));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, frequencyResponse(continuous));
        FrequencyGridSpec one;
        one.points = 1;
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, frequencyResponse(lag(1.0, 0.5, 1, 0.1), one));
    }

    /// The PID loops of tests/data/control/margins_reference.csv (SciPy): with the margin frequencies included,
    /// |L| = 1 (0 dB) at every gain crossover and arg L = -180 deg at every phase crossover, to 1e-9; the phase
    /// continuous; the Nyquist point at the sensitivity peak is 1/Ms from -1.
    void marginPointsLieOnTheCurves()
    {
        const auto csv = rehab::io::readCsvFile(QStringLiteral(REHAB_TEST_DATA_DIR "/control/margins_reference.csv"), 22);
        QVERIFY2(csv.table, qPrintable(csv.error));
        const auto &c = csv.table->columns;
        int crossings = 0;
        for (std::size_t row = 0; row < csv.table->rowCount(); ++row) {
            const double ts = c[4][row];
            const auto plant = TransferFunction::discrete(Polynomial::fromDescending({c[8][row], c[9][row]}),
                                                          Polynomial::fromDescending({1.0, c[10][row], c[11][row]}), ts);
            const TransferFunction loop = pidLoop(plant, c[5][row], c[6][row], c[7][row]);
            const StabilityMargins m = discreteMargins(loop);
            FrequencyGridSpec grid;
            grid.includeRadS = marginFrequenciesRadS(m);
            const FrequencyResponse r = frequencyResponse(loop, grid);
            const QString where = QStringLiteral("case %1").arg(row);
            const auto indexOf = [&](double w) {
                const auto it = std::find(r.radS.begin(), r.radS.end(), w);
                return it == r.radS.end() ? -1 : int(it - r.radS.begin());
            };
            for (double w : m.gainCrossoversRadS) {
                const int i = indexOf(w);
                QVERIFY2(i >= 0, qPrintable(where));
                QVERIFY2(std::abs(r.magnitudeDb[std::size_t(i)]) <= 1e-9, qPrintable(where));
                ++crossings;
            }
            for (double w : m.phaseCrossoversRadS) {
                const int i = indexOf(w);
                QVERIFY2(i >= 0, qPrintable(where));
                QVERIFY2(offMinus180(r.phaseDeg[std::size_t(i)]) <= 1e-9,
                         qPrintable(where + QStringLiteral(": %1").arg(r.phaseDeg[std::size_t(i)], 0, 'g', 17)));
                ++crossings;
            }
            if (m.phaseCrossoverRadS && m.gainMarginDb) {
                const int i = indexOf(*m.phaseCrossoverRadS);
                QVERIFY2(std::abs(-r.magnitudeDb[std::size_t(i)] - *m.gainMarginDb) <= 1e-9, qPrintable(where));
            }
            if (m.gainCrossoverRadS && m.phaseMarginDeg) {
                const int i = indexOf(*m.gainCrossoverRadS);
                QVERIFY2(offMinus180(r.phaseDeg[std::size_t(i)] - *m.phaseMarginDeg) <= 1e-9, qPrintable(where));
            }
            const int peak = indexOf(m.sensitivityPeakRadS);
            QVERIFY2(peak >= 0, qPrintable(where));
            QVERIFY2(std::abs(std::abs(r.value[std::size_t(peak)] + 1.0) - m.modulusMargin) <= 1e-9 * m.modulusMargin,
                     qPrintable(where));
            // no point of the curve is nearer -1 than the modulus margin
            for (const std::complex<double> &v : r.value)
                QVERIFY2(std::abs(v + 1.0) >= m.modulusMargin * (1.0 - 1e-9), qPrintable(where));
            for (std::size_t i = 1; i < r.phaseDeg.size(); ++i)
                QVERIFY2(std::abs(r.phaseDeg[i] - r.phaseDeg[i - 1]) < 90.0, qPrintable(where));
        }
        QVERIFY(crossings > int(csv.table->rowCount())); // the table has loops with crossings of both kinds
    }
};

QTEST_GUILESS_MAIN(TestFrequencyResponse)
#include "tst_frequency_response.moc"
