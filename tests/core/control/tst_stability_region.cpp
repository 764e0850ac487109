// SPDX-License-Identifier: GPL-3.0-or-later
// Tests of the stable Kp sets of P/PI/PID loops, continuous and digital, the region map and the first-order design.
#include "core/control/discretize.h"
#include "core/control/jury.h"
#include "core/control/stability_region.h"
#include "core/io/csv.h"

#include <QtTest>

#include <cmath>
#include <random>

using namespace rehab::control;

namespace {
constexpr double Inf = std::numeric_limits<double>::infinity();

TransferFunction firstOrder(double k, double t)
{
    return TransferFunction::continuous(Polynomial::constant(k), Polynomial::fromDescending({t, 1.0}));
}

/// The left motor of the paper: 318.7 / (s + 10.09).
TransferFunction leftMotor()
{
    return TransferFunction::continuous(Polynomial::constant(318.7), Polynomial::fromDescending({1.0, 10.09}));
}
} // namespace

class TstStabilityRegion : public QObject {
    Q_OBJECT
private slots:
    void continuousPiFirstOrder()
    {
        // T s^2 + (1 + K Kp) s + K Ki: stable for Kp > -1/K when Ki > 0, never when Ki <= 0.
        const auto g = firstOrder(2.0, 0.1);
        KpSetResult r = stableKpSet(g, {ControllerKind::PI, 3.0, 0.0, 0.0});
        QVERIFY(r.error.isEmpty());
        QCOMPARE(r.kp.intervals.size(), std::size_t(1));
        QVERIFY(std::abs(r.kp.intervals[0].lo + 0.5) < 1e-12);
        QCOMPARE(r.kp.intervals[0].hi, Inf);
        QVERIFY(stableKpSet(g, {ControllerKind::PI, -1.0, 0.0, 0.0}).kp.empty());
        QVERIFY(stableKpSet(g, {ControllerKind::PI, 0.0, 0.0, 0.0}).kp.empty()); // a pole stays at s = 0
    }

    void referenceIntervalsFromScipy()
    {
        // tests/data/control/kp_intervals_reference.csv, made by make_kp_intervals.py (NumPy/SciPy brute force).
        const auto csv = rehab::io::readCsvFile(QStringLiteral(REHAB_TEST_DATA_DIR "/control/kp_intervals_reference.csv"), 17);
        QVERIFY2(csv.table, qPrintable(csv.error));
        const auto &c = csv.table->columns;
        std::size_t row = 0;
        int cases = 0;
        while (row < csv.table->rowCount()) {
            const double ts = c[0][row];
            const auto kind = static_cast<ControllerKind>(static_cast<int>(c[1][row]));
            const LoopFamilySpec spec{kind, c[2][row], c[3][row], ts};
            const auto plant = TransferFunction::continuous(Polynomial::fromDescending({c[4][row], c[5][row], c[6][row]}),
                                                            Polynomial::fromDescending({c[7][row], c[8][row], c[9][row], c[10][row], c[11][row]}));
            const std::size_t count = static_cast<std::size_t>(c[12][row]);
            const KpSetResult r = stableKpSet(plant, spec);
            QVERIFY2(r.error.isEmpty(), qPrintable(r.error));
            QCOMPARE(r.kp.intervals.size(), count);
            for (std::size_t i = 0; i < std::max<std::size_t>(count, 1); ++i, ++row) {
                if (count == 0)
                    continue;
                const GainInterval &iv = r.kp.intervals[i];
                const double lo = c[15][row] != 0.0 ? -Inf : c[13][row];
                const double hi = c[16][row] != 0.0 ? Inf : c[14][row];
                for (const auto &[mine, ref] : {std::pair{iv.lo, lo}, std::pair{iv.hi, hi}}) {
                    if (std::isinf(ref))
                        QCOMPARE(mine, ref);
                    else
                        QVERIFY2(std::abs(mine - ref) <= 1e-8 * std::max(1.0, std::abs(ref)),
                                 qPrintable(QStringLiteral("case %1: %2 vs reference %3").arg(cases).arg(mine, 0, 'g', 17).arg(ref, 0, 'g', 17)));
                }
            }
            ++cases;
        }
        QCOMPARE(cases, 10);
    }

    void continuousPidThirdOrder()
    {
        // 1/(s+1)^3 with PID: compare against the roots on a grid.
        const auto g = TransferFunction::continuous(Polynomial::constant(1.0), Polynomial::fromDescending({1, 3, 3, 1}));
        const PreparedPlant p = preparePlant(g, 0.0);
        const LoopFamilySpec spec{ControllerKind::PID, 0.5, 0.8, 0.0};
        const KpSetResult r = stableKpSet(p, spec);
        QVERIFY(!r.kp.empty());
        for (int i = 0; i <= 2000; ++i) {
            const double kp = -5.0 + 25.0 * i / 2000.0;
            bool nearEnd = false;
            for (const auto &iv : r.kp.intervals)
                nearEnd = nearEnd || std::abs(kp - iv.lo) < 1e-6 || std::abs(kp - iv.hi) < 1e-6;
            if (!nearEnd)
                QCOMPARE(r.kp.contains(kp), loopStableByRoots(p, spec, kp));
        }
    }

    void digitalProportionalExact()
    {
        // ZOH of K/(T s + 1): b/(z - a), a = exp(-Ts/T), b = K (1 - a). z - a + Kp b: |a - Kp b| < 1.
        const double K = 318.7 / 10.09, T = 1.0 / 10.09, ts = 0.01;
        const double a = std::exp(-ts / T), b = K * (1.0 - a);
        const KpSetResult r = stableKpSet(firstOrder(K, T), {ControllerKind::P, 0.0, 0.0, ts});
        QVERIFY(r.error.isEmpty());
        QCOMPARE(r.kp.intervals.size(), std::size_t(1));
        QVERIFY(std::abs(r.kp.intervals[0].lo - (a - 1.0) / b) < 1e-9);
        QVERIFY(std::abs(r.kp.intervals[0].hi - (a + 1.0) / b) < 1e-9);
        // The continuous P loop is stable for every Kp > -1/K: the digital region is smaller.
        const KpSetResult c = stableKpSet(firstOrder(K, T), {ControllerKind::P, 0.0, 0.0, 0.0});
        QCOMPARE(c.kp.intervals.back().hi, Inf);
    }

    void digitalPidAgainstRootsAndJury()
    {
        std::mt19937 rng(99);
        std::uniform_real_distribution<double> pole(0.5, 20.0), gain(0.5, 50.0), u(-1.0, 1.0);
        int checked = 0;
        for (int trial = 0; trial < 40; ++trial) {
            const int order = 1 + trial % 3;
            std::vector<std::complex<double>> roots;
            for (int i = 0; i < order; ++i)
                roots.emplace_back(-pole(rng), 0.0);
            const auto g = TransferFunction::continuous(Polynomial::constant(gain(rng)), Polynomial::fromRoots(roots));
            const double ts = trial % 2 ? 1e-3 : 2e-2;
            const PreparedPlant p = preparePlant(g, ts);
            QVERIFY(p.error.isEmpty());
            const ControllerKind kind = trial % 3 == 0 ? ControllerKind::PI : ControllerKind::PID;
            const LoopFamilySpec spec{kind, 5.0 * (1.0 + u(rng)), 0.002 * (1.0 + u(rng)), ts};
            const KpSetResult r = stableKpSet(p, spec);
            QVERIFY(r.error.isEmpty());
            QVERIFY(r.characteristic.discrete);
            double span = 5.0;
            for (const auto &iv : r.kp.intervals)
                for (double e : {iv.lo, iv.hi})
                    if (std::isfinite(e))
                        span = std::max(span, 1.5 * std::abs(e));
            for (int i = 0; i <= 600; ++i) {
                const double kp = -span + 2.0 * span * i / 600.0;
                bool nearEnd = false;
                for (const auto &iv : r.kp.intervals)
                    nearEnd = nearEnd || std::abs(kp - iv.lo) < 1e-6 * span || std::abs(kp - iv.hi) < 1e-6 * span;
                if (nearEnd)
                    continue;
                const bool byRoots = loopStableByRoots(p, spec, kp);
                QVERIFY2(r.kp.contains(kp) == byRoots,
                         qPrintable(QStringLiteral("trial %1 kp %2: set %3 roots %4").arg(trial).arg(kp).arg(r.kp.contains(kp)).arg(byRoots)));
                QCOMPARE(isSchurStable(r.characteristic.family.at(kp)), byRoots);
                ++checked;
            }
        }
        QVERIFY(checked > 20000);
    }

    void digitalHigherOrderAgainstRoots()
    {
        // Plants of order 4 to 6 (PID: z-degree up to 8) at moderate sampling: exact set vs. roots, unless
        // the result carries the ill-conditioning warning.
        std::mt19937 rng(2024);
        std::uniform_real_distribution<double> pole(0.5, 12.0), u(-1.0, 1.0);
        int checked = 0, warned = 0;
        for (int trial = 0; trial < 24; ++trial) {
            const int order = 4 + trial % 3;
            std::vector<std::complex<double>> roots;
            for (int i = 0; i < order; ++i)
                roots.emplace_back(-pole(rng), 0.0);
            const auto g = TransferFunction::continuous(Polynomial::fromDescending({1.0, 2.0 + u(rng)}) * (20.0 * (1.5 + u(rng))),
                                                        Polynomial::fromRoots(roots));
            const double ts = trial % 2 ? 0.02 : 0.05;
            const PreparedPlant p = preparePlant(g, ts);
            const LoopFamilySpec spec{trial % 4 == 0 ? ControllerKind::PI : ControllerKind::PID, 1.0 + u(rng), 0.01 * (1.0 + u(rng)), ts};
            const KpSetResult r = stableKpSet(p, spec);
            QVERIFY(r.error.isEmpty());
            if (!r.warning.isEmpty()) {
                ++warned;
                continue;
            }
            double span = 5.0;
            for (const auto &iv : r.kp.intervals)
                for (double e : {iv.lo, iv.hi})
                    if (std::isfinite(e))
                        span = std::max(span, 1.5 * std::abs(e));
            for (int i = 0; i <= 300; ++i) {
                const double kp = -span + 2.0 * span * i / 300.0;
                bool nearEnd = false;
                for (const auto &iv : r.kp.intervals)
                    nearEnd = nearEnd || std::abs(kp - iv.lo) < 1e-6 * span || std::abs(kp - iv.hi) < 1e-6 * span;
                if (nearEnd)
                    continue;
                QVERIFY2(r.kp.contains(kp) == loopStableByRoots(p, spec, kp),
                         qPrintable(QStringLiteral("trial %1 kp %2").arg(trial).arg(kp)));
                ++checked;
            }
        }
        qInfo("%d of 24 loops warned as ill-conditioned, %d points checked", warned, checked);
        QVERIFY(warned <= 4);
        QVERIFY(checked > 5000);
    }

    void digitalRegionIsSmallerForTheMotor()
    {
        // PI on the paper's left motor at Ts = 10 ms: the continuous Kp set is unbounded, the digital one is not.
        const LoopFamilySpec c{ControllerKind::PI, 2.0, 0.0, 0.0};
        LoopFamilySpec d = c;
        d.samplingTimeS = 0.01;
        const GainSet cs = stableKpSet(leftMotor(), c).kp;
        const GainSet ds = stableKpSet(leftMotor(), d).kp;
        QCOMPARE(cs.intervals.back().hi, Inf);
        QVERIFY(!ds.empty());
        QVERIFY(std::isfinite(ds.intervals.back().hi));
        QVERIFY(ds.intervals.front().lo >= cs.intervals.front().lo - 1e-9);
    }

    void regionMapMatchesRoots()
    {
        RegionMapSpec spec;
        spec.controller = ControllerKind::PID;
        spec.kpValues = linearGrid(-0.5, 1.5, 60);
        spec.kiValues = linearGrid(-2.0, 40.0, 50);
        spec.kd = 0.001;
        spec.samplingTimeS = 0.005;
        spec.threads = 2;
        const RegionMap m = stabilityRegionMap(leftMotor(), spec);
        QVERIFY(m.error.isEmpty());
        QCOMPARE(m.stable.size(), std::size_t(60 * 50));
        const PreparedPlant p = preparePlant(leftMotor(), spec.samplingTimeS);
        int stableCells = 0;
        for (std::size_t i = 0; i < spec.kiValues.size(); ++i)
            for (std::size_t j = 0; j < spec.kpValues.size(); ++j) {
                const bool truth = loopStableByRoots(p, {spec.controller, spec.kiValues[i], spec.kd, spec.samplingTimeS}, spec.kpValues[j]);
                QCOMPARE(m.at(i, j), truth);
                stableCells += truth ? 1 : 0;
            }
        QVERIFY(stableCells > 100);
        QVERIFY(stableCells < 2900);
        spec.threads = 1;
        QCOMPARE(stabilityRegionMap(leftMotor(), spec).stable, m.stable);
    }

    void sweepRows()
    {
        RegionSweepSpec s;
        s.controller = ControllerKind::PID;
        s.kiValues = linearGrid(1.0, 10.0, 4);
        s.kdValues = linearGrid(0.0, 0.01, 3);
        const RegionSweepResult r = sweepStabilityRegion(leftMotor(), s);
        QVERIFY(r.error.isEmpty());
        QCOMPARE(r.rows.size(), std::size_t(12));
        QCOMPARE(r.rows[4].ki, 4.0);
        QCOMPARE(r.rows[4].kd, 0.005);
        for (const auto &row : r.rows)
            QVERIFY(!row.kp.empty());
        // The PI sweep ignores the Kd values.
        s.controller = ControllerKind::PI;
        QCOMPARE(sweepStabilityRegion(leftMotor(), s).rows.size(), std::size_t(4));
    }

    void illConditionedDigitalLoopWarns()
    {
        // A 6th-order plant under PID at Ts = 5 ms: every root near z = 1, the z coefficients lose the
        // digits that decide stability. The answer must then carry a warning (the roots disagree).
        const auto g = TransferFunction::continuous(
            Polynomial::fromDescending({1, 2, 3}),
            Polynomial::fromRoots({{-1, 0}, {-2, 1}, {-2, -1}, {-5, 0}, {-8, 3}, {-8, -3}}));
        const KpSetResult bad = stableKpSet(g, {ControllerKind::PID, 2.0, 0.01, 0.005});
        QVERIFY(!bad.warning.isEmpty());
        // Well-conditioned cases carry none.
        QVERIFY(stableKpSet(g, {ControllerKind::PID, 2.0, 0.01, 0.05}).warning.isEmpty());
        QVERIFY(stableKpSet(leftMotor(), {ControllerKind::PID, 5.0, 0.0005, 1e-3}).warning.isEmpty());
    }

    void badPlantsAreRefused()
    {
        QVERIFY(!stableKpSet(TransferFunction::continuous(Polynomial::fromDescending({1, 0, 0}), Polynomial::fromDescending({1, 1})),
                             {ControllerKind::P, 0, 0, 0})
                     .error.isEmpty());
        QVERIFY(!stableKpSet(TransferFunction::continuous(Polynomial(), Polynomial::fromDescending({1, 1})), {ControllerKind::P, 0, 0, 0})
                     .error.isEmpty());
    }

    void firstOrderDesign()
    {
        const double K = 318.7 / 10.09, T = 1.0 / 10.09;
        FirstOrderDesignSpec spec;
        spec.controller = ControllerKind::PI;
        spec.settlingTimeS = 0.2;
        spec.damping = 1.0;
        spec.samplingTimeS = 1e-3;
        const FirstOrderDesignResult r = designFirstOrderPid(K, T, spec);
        QVERIFY(r.design);
        const FirstOrderDesign &d = *r.design;
        const double wn = 20.0, a = 1.0 / T, b = K / T;
        QVERIFY(std::abs(d.naturalFrequencyRadS - wn) < 1e-12);
        QVERIFY(std::abs(d.gains.kp - (2.0 * wn - a) / b) < 1e-12);
        QVERIFY(std::abs(d.gains.ki - wn * wn / b) < 1e-12);
        // The continuous closed loop has the placed double pole at -wn.
        const Polynomial cl = Polynomial::fromDescending({1.0, a + b * d.gains.kp, b * d.gains.ki});
        for (const auto &root : cl.roots())
            QVERIFY(std::abs(root - std::complex<double>(-wn, 0.0)) < 1e-4);
        QVERIFY(d.stableContinuous);
        QVERIFY(d.stableDigital);
        QVERIFY(d.digitalKpMargin > 0.5);
        // A much too fast target at a slow sampling rate falls outside the digital region.
        spec.settlingTimeS = 0.004;
        spec.samplingTimeS = 0.01;
        const FirstOrderDesignResult fast = designFirstOrderPid(K, T, spec);
        QVERIFY(fast.design);
        QVERIFY(fast.design->stableContinuous);
        QVERIFY(!fast.design->stableDigital);
        QVERIFY(!fast.design->warnings.empty());
        // Refusals.
        QVERIFY(!designFirstOrderPid(K, -1.0, spec).error.isEmpty());
        spec.controller = ControllerKind::P;
        QVERIFY(!designFirstOrderPid(K, T, spec).error.isEmpty());
    }
};

QTEST_APPLESS_MAIN(TstStabilityRegion)
#include "tst_stability_region.moc"
