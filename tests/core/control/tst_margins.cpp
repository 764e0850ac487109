// SPDX-License-Identifier: GPL-3.0-or-later
// Stability margins of digital loops: closed forms, and SciPy's grid-and-brentq reference on PID loops of patients.
#include "tests/core/control/pid_loop.h"
#include "core/control/discretize.h"
#include "core/control/margins.h"
#include "core/io/csv.h"

#include <QTest>

#include <cmath>
#include <numbers>

using namespace rehab::control;

namespace {
using rehab::test::Pi;
using rehab::test::pidLoop;

bool near(double mine, double ref, double relative)
{
    return std::abs(mine - ref) <= relative * std::max(1.0, std::abs(ref));
}

/// The ZOH of the patient's G(s) = beta wn^2 / (s^2 + 2 xi wn s + wn^2).
TransferFunction patientPlant(double beta, double xi, double wn, double ts)
{
    return *c2dZoh(TransferFunction::continuous(Polynomial::fromDescending({beta * wn * wn}),
                                                Polynomial::fromDescending({1.0, 2.0 * xi * wn, wn * wn})),
                   ts);
}

} // namespace

class TestMargins : public QObject {
    Q_OBJECT

private slots:
    /// L(z) = k / (z - a): |e^{jt} - a| = k at cos t = (1 + a^2 - k^2) / (2a); L(-1) = -k / (1 + a); the closed-loop
    /// pole is a - k; 1 + L = (z - a + k) / (z - a).
    void firstOrderLoopInClosedForm_data()
    {
        QTest::addColumn<double>("k");
        QTest::addColumn<double>("a");
        QTest::newRow("stable, both margins") << 0.5 << 0.8;
        QTest::newRow("close to the edge") << 1.7 << 0.75;
        QTest::newRow("unstable: |L| > 1 everywhere") << 2.2 << 0.9;
        QTest::newRow("unstable pole of L") << 0.3 << 1.1;
    }
    void firstOrderLoopInClosedForm()
    {
        QFETCH(double, k);
        QFETCH(double, a);
        const double ts = 0.01;
        const StabilityMargins m = discreteMargins(TransferFunction::discrete(Polynomial::constant(k), Polynomial::fromDescending({1.0, -a}), ts));
        QCOMPARE(m.stable, std::abs(a - k) < 1.0);
        QCOMPARE(m.unstablePoles, std::abs(a - k) < 1.0 ? 0 : 1);
        QVERIFY(m.gainMargin);
        QVERIFY(near(*m.gainMargin, (1.0 + a) / k, 1e-14));
        QVERIFY(near(*m.gainMarginDb, 20.0 * std::log10((1.0 + a) / k), 1e-13));
        QVERIFY(near(*m.phaseCrossoverRadS, Pi / ts, 1e-15));
        const double cosT = (1.0 + a * a - k * k) / (2.0 * a);
        if (std::abs(cosT) >= 1.0) { // |L| never is 1
            QVERIFY(!m.phaseMarginDeg && !m.gainCrossoverRadS && !m.delayMarginS);
            QVERIFY(m.gainCrossoversRadS.empty());
        } else {
            const double t = std::acos(cosT);
            QVERIFY2(m.gainCrossoverRadS && near(*m.gainCrossoverRadS, t / ts, 1e-12),
                     qPrintable(QString::number(m.gainCrossoverRadS.value_or(-1), 'g', 17)));
            const double pm = 180.0 - std::atan2(std::sin(t), std::cos(t) - a) * 180.0 / Pi;
            QVERIFY(near(*m.phaseMarginDeg, pm, 1e-12));
            QCOMPARE(m.delayMarginS.has_value(), pm > 0.0);
            if (pm > 0.0)
                QVERIFY(near(*m.delayMarginS, pm * Pi / 180.0 / (t / ts), 1e-12));
        }
        // Ms: max |z - a| / |z - a + k| on the circle, at z = 1 or z = -1 for this loop.
        const double ms = std::max(std::abs(1.0 - a) / std::abs(1.0 - a + k), (1.0 + a) / std::abs(-1.0 - a + k));
        QVERIFY2(near(m.sensitivityPeak, ms, 1e-12), qPrintable(QString::number(m.sensitivityPeak, 'g', 17)));
        QVERIFY(near(m.modulusMargin, 1.0 / ms, 1e-12));
    }

    void refusesAContinuousOrImproperLoop()
    {
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                                 discreteMargins(TransferFunction::continuous(Polynomial::constant(1), Polynomial::fromDescending({1, 1}))));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, discreteMargins(TransferFunction::discrete(Polynomial::fromDescending({1, 0, 0}),
                                                                                                   Polynomial::fromDescending({1, 0.5}), 0.01)));
    }

    /// tests/data/control/margins_reference.csv, made by make_margins.py (SciPy: a 400,000-point grid, brentq on each
    /// crossing, numpy.roots for the closed loop): the presets' designs and 40 random patients and gains.
    void agreesWithTheScipyReference()
    {
        const auto csv = rehab::io::readCsvFile(QStringLiteral(REHAB_TEST_DATA_DIR "/control/margins_reference.csv"), 22);
        QVERIFY2(csv.table, qPrintable(csv.error));
        const auto &c = csv.table->columns;
        double worst = 0.0;
        int unstable = 0, withGm = 0;
        for (std::size_t row = 0; row < csv.table->rowCount(); ++row) {
            const double ts = c[4][row];
            const QString where = QStringLiteral("case %1").arg(row);
            // The stored plant is the 50-digit ZOH rounded to double; this program's own ZOH agrees with it.
            const auto plant = TransferFunction::discrete(Polynomial::fromDescending({c[8][row], c[9][row]}),
                                                          Polynomial::fromDescending({1.0, c[10][row], c[11][row]}), ts);
            const TransferFunction own = patientPlant(c[1][row], c[2][row], c[3][row], ts);
            const double bScale = std::max(std::abs(c[8][row]), std::abs(c[9][row]));
            for (int i = 0; i < 2; ++i) {
                QVERIFY2(std::abs(own.num.coefficient(i) - plant.num.coefficient(i)) <= 1e-11 * bScale, qPrintable(where));
                QVERIFY2(std::abs(own.den.coefficient(i) - plant.den.coefficient(i)) <= 1e-13, qPrintable(where));
            }
            const StabilityMargins m = discreteMargins(pidLoop(plant, c[5][row], c[6][row], c[7][row]));
            QCOMPARE(m.unstablePoles, int(c[12][row]));
            QCOMPARE(m.stable, c[12][row] == 0.0);
            unstable += m.stable ? 0 : 1;
            QCOMPARE(int(m.gainCrossoversRadS.size()), int(c[20][row]));
            QCOMPARE(int(m.phaseCrossoversRadS.size()), int(c[21][row]));
            const auto check = [&](const char *what, std::optional<double> mine, double ref, double tol) {
                if (ref == -1.0) {
                    QVERIFY2(!mine, qPrintable(where + QLatin1String(": ") + QLatin1String(what) + QLatin1String(" should not exist")));
                    return;
                }
                QVERIFY2(mine, qPrintable(where + QLatin1String(": no ") + QLatin1String(what)));
                const double rel = std::abs(*mine - ref) / std::max(1e-300, std::abs(ref));
                worst = std::max(worst, rel);
                QVERIFY2(rel <= tol, qPrintable(QStringLiteral("%1: %2 %3 vs %4").arg(where, QLatin1String(what)).arg(*mine, 0, 'g', 17).arg(ref, 0, 'g', 17)));
            };
            check("gain margin", m.gainMargin, c[13][row], 1e-9);
            check("phase crossover", m.phaseCrossoverRadS, c[14][row], 1e-9);
            if (c[20][row] > 0)
                check("phase margin", m.phaseMarginDeg, c[15][row], 1e-9);
            check("gain crossover", m.gainCrossoverRadS, c[16][row], 1e-9);
            check("delay margin", m.delayMarginS, c[17][row], 1e-9);
            check("sensitivity peak", m.sensitivityPeak, c[18][row], 1e-9);
            // The -3 dB point of a fast-sampled loop sits at w Ts ~ 1e-3, where N and N + D are sums of nearly
            // cancelling terms: both methods keep ~9 digits there.
            check("bandwidth", m.bandwidthRadS, c[19][row], 1e-8);
            withGm += m.gainMargin ? 1 : 0;
        }
        QVERIFY(unstable > 0 && unstable < int(csv.table->rowCount())); // both verdicts are exercised
        QVERIFY(withGm > 0);
        qInfo("%zu loops, %d unstable; largest relative difference from SciPy %.2g", csv.table->rowCount(), unstable, worst);
    }
};

QTEST_GUILESS_MAIN(TestMargins)
#include "tst_margins.moc"
