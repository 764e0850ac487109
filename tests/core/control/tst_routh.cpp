// SPDX-License-Identifier: GPL-3.0-or-later
// Tests of the Routh table (special cases) and of the exact stabilizing gain set against brute-force roots.
#include "core/control/routh.h"

#include <QtTest>

#include <cmath>
#include <random>

using namespace rehab::control;
Q_DECLARE_METATYPE(rehab::control::Polynomial)

namespace {
constexpr double Inf = std::numeric_limits<double>::infinity();

Polynomial desc(std::initializer_list<double> c)
{
    return Polynomial::fromDescending(std::vector<double>(c));
}

/// Hurwitz by roots, or nullopt when a root sits too close to the imaginary axis to decide.
std::optional<bool> hurwitzByRoots(const Polynomial &p, int expectedDegree)
{
    if (p.degree() != expectedDegree)
        return false;
    bool stable = true;
    for (const auto &r : p.roots()) {
        if (std::abs(r.real()) <= 1e-7 * std::max(1.0, std::abs(r)))
            return std::nullopt;
        if (r.real() > 0.0)
            stable = false;
    }
    return stable;
}
} // namespace

class TstRouth : public QObject {
    Q_OBJECT
private slots:
    void table_data()
    {
        QTest::addColumn<Polynomial>("p");
        QTest::addColumn<int>("rhp");
        QTest::addColumn<int>("imag");
        QTest::addColumn<bool>("epsilon");
        QTest::addColumn<bool>("zeroRow");
        QTest::addColumn<bool>("hurwitz");
        QTest::newRow("stable cubic") << desc({1, 6, 11, 6}) << 0 << 0 << false << false << true;
        QTest::newRow("two rhp") << desc({1, 1, 2, 8}) << 2 << 0 << false << false << false;
        QTest::newRow("negative leading, stable") << desc({-1, -3, -3, -1}) << 0 << 0 << false << false << true;
        // Zero in the first column (Ogata): s^4 + s^3 + 2s^2 + 2s + 3 has two roots in the RHP.
        QTest::newRow("zero first column 4th") << desc({1, 1, 2, 2, 3}) << 2 << 0 << true << false << false;
        // Nise, Example 6.2: s^5 + 2s^4 + 3s^3 + 6s^2 + 5s + 3, two RHP roots.
        QTest::newRow("zero first column 5th") << desc({1, 2, 3, 6, 5, 3}) << 2 << 0 << true << false << false;
        // Row of zeros: (s^2 - 1)(s^2 + 25)(s + 2): one RHP, two on the axis.
        QTest::newRow("row of zeros 5th") << desc({1, 2, 24, 48, -25, -50}) << 1 << 2 << false << true << false;
        QTest::newRow("row of zeros (s+1)(s^2+1)") << desc({1, 1, 1, 1}) << 0 << 2 << false << true << false;
        QTest::newRow("row of zeros at s^3: (s^2+1)(s^2+4)") << desc({1, 0, 5, 0, 4}) << 0 << 4 << false << true << false;
        QTest::newRow("root at origin") << desc({1, 2, 1, 0}) << 0 << 1 << false << true << false;
    }
    void table()
    {
        QFETCH(Polynomial, p);
        QFETCH(int, rhp);
        QFETCH(int, imag);
        QFETCH(bool, epsilon);
        QFETCH(bool, zeroRow);
        QFETCH(bool, hurwitz);
        const RouthTable t = routhTable(p);
        QCOMPARE(t.rightHalfPlaneRoots, rhp);
        QCOMPARE(t.imaginaryAxisRoots, imag);
        QCOMPARE(t.epsilonUsed, epsilon);
        QCOMPARE(t.rowOfZerosFound, zeroRow);
        QCOMPARE(t.hurwitz, hurwitz);
        QCOMPARE(isHurwitz(p), hurwitz);
        QCOMPARE(static_cast<int>(t.rows.size()), p.degree() + 1);
        // Cross-check the count against the roots.
        int rootsRhp = 0;
        for (const auto &r : p.roots())
            if (r.real() > 1e-9)
                ++rootsRhp;
        QCOMPARE(rootsRhp, rhp);
    }

    void textbookThirdOrder()
    {
        // k / (s + 1)^3: -1 < k < 8.
        const StableGainResult r = stableGainSet({desc({1, 3, 3, 1}), Polynomial::constant(1.0)});
        QVERIFY(r.error.isEmpty());
        QCOMPARE(r.stable.intervals.size(), std::size_t(1));
        QCOMPARE(r.stable.intervals[0].lo, -1.0);
        QVERIFY(std::abs(r.stable.intervals[0].hi - 8.0) < 1e-12);
        QVERIFY(!r.stable.contains(8.0));
        QVERIFY(!r.stable.contains(-1.0));
        QVERIFY(r.stable.contains(7.999));
    }

    void unboundedAndEmpty()
    {
        // (s + 2)/(s + 1)^2: stable for every k > -1/2.
        StableGainResult r = stableGainSet({desc({1, 2, 1}), desc({1, 2})});
        QCOMPARE(r.stable.intervals.size(), std::size_t(1));
        QCOMPARE(r.stable.intervals[0].lo, -0.5);
        QCOMPARE(r.stable.intervals[0].hi, Inf);
        // 1/(s^2 + 1): s^2 + 1 + k never has damping: empty.
        r = stableGainSet({desc({1, 0, 1}), Polynomial::constant(1.0)});
        QVERIFY(r.stable.empty());
        // A gain that does not enter the polynomial: stable for all k.
        r = stableGainSet({desc({1, 1}), Polynomial()});
        QCOMPARE(r.stable.intervals.size(), std::size_t(1));
        QCOMPARE(r.stable.intervals[0].lo, -Inf);
        QCOMPARE(r.stable.intervals[0].hi, Inf);
        // The zero family is refused.
        r = stableGainSet({Polynomial(), Polynomial()});
        QVERIFY(!r.error.isEmpty());
    }

    void degreeDropIsExcluded()
    {
        // Biproper (s + 2)/(s + 1): (1 + k) s + (1 + 2k); at k = -1 the degree drops (ill-posed loop).
        const StableGainResult r = stableGainSet({desc({1, 1}), desc({1, 2})});
        QCOMPARE(r.stable.intervals.size(), std::size_t(2));
        QCOMPARE(r.stable.intervals[0].lo, -Inf);
        QCOMPARE(r.stable.intervals[0].hi, -1.0);
        QCOMPARE(r.stable.intervals[1].lo, -0.5);
        QCOMPARE(r.stable.intervals[1].hi, Inf);
    }

    void isolatedUnstablePoint()
    {
        // s^3 + k s^2 + k s + (2k - 1): Delta_2 = (k - 1)^2, so the roots touch the axis at k = 1 only
        // (there the table has a row of zeros: (s + 1)(s^2 + 1)). Stable set (1/2, 1) U (1, inf).
        const StableGainResult r = stableGainSet({desc({1, 0, 0, -1}), desc({1, 1, 2})});
        QCOMPARE(r.stable.intervals.size(), std::size_t(2));
        QVERIFY(std::abs(r.stable.intervals[0].lo - 0.5) < 1e-12);
                QCOMPARE(r.stable.intervals[1].hi, Inf);
        // The excluded point is 1 to rounding, and it is the only gap.
        QVERIFY(std::abs(r.stable.intervals[0].hi - 1.0) < 1e-12);
        QCOMPARE(r.stable.intervals[0].hi, r.stable.intervals[1].lo);
        QVERIFY(!r.stable.contains(r.stable.intervals[0].hi));
        QVERIFY(r.stable.contains(1.0 - 1e-6) && r.stable.contains(1.0 + 1e-6));
        QVERIFY(routhTable(desc({1, 1, 1, 1})).rowOfZerosFound);
    }

    void zeroInFirstColumnAtBoundary()
    {
        // s^4 + s^3 + 2 s^2 + 2 s + k: the s^2 row starts with 0 for every k: never stable.
        const StableGainResult r = stableGainSet({desc({1, 1, 2, 2, 0}), Polynomial::constant(1.0)});
        QVERIFY(r.stable.empty());
    }

    void firstColumnInGainMatchesNumericTable()
    {
        const AffineFamily f{desc({1, 4, 6, 4, 1}), desc({1, 2})};
        const RouthFirstColumnInGain c = routhFirstColumnInGain(f);
        QCOMPARE(c.numerators.size(), std::size_t(5));
        for (double k : {-0.3, 0.5, 2.0, 7.5}) {
            const RouthTable t = routhTable(f.at(k));
            for (std::size_t i = 0; i < c.numerators.size(); ++i) {
                const double sym = c.numerators[i].evaluate(k) / c.denominators[i].evaluate(k);
                QVERIFY2(std::abs(sym - t.firstColumn[i]) <= 1e-9 * std::max(1.0, std::abs(sym)),
                         qPrintable(QStringLiteral("k %1 row %2: %3 vs %4").arg(k).arg(i).arg(sym).arg(t.firstColumn[i])));
            }
        }
    }

    void randomPlantsAgainstBruteForce()
    {
        std::mt19937 rng(20240607);
        std::uniform_real_distribution<double> re(-4.0, 1.0), im(0.0, 3.0), coef(-2.0, 2.0);
        int checkedPoints = 0;
        int families = 0;
        for (int trial = 0; trial < 90; ++trial) {
            const int denDeg = 1 + trial % 6;
            std::vector<std::complex<double>> roots;
            while (static_cast<int>(roots.size()) < denDeg) {
                if (denDeg - static_cast<int>(roots.size()) >= 2 && rng() % 2) {
                    const std::complex<double> z(re(rng), im(rng));
                    roots.push_back(z);
                    roots.push_back(std::conj(z));
                } else {
                    roots.emplace_back(re(rng), 0.0);
                }
            }
            const Polynomial d = Polynomial::fromRoots(roots);
            const int numDeg = static_cast<int>(rng() % static_cast<unsigned>(denDeg)); // strictly proper
            std::vector<double> nc(static_cast<std::size_t>(numDeg) + 1);
            for (double &c : nc)
                c = coef(rng);
            if (std::abs(nc.back()) < 0.2)
                nc.back() = 0.5;
            const Polynomial n = Polynomial::fromAscending(nc);
            // P, PI and PID families in Kp with random fixed gains.
            const Polynomial s = desc({1, 0});
            const double ki = coef(rng), kd = coef(rng) * 0.2;
            const std::vector<AffineFamily> fams{{d, n}, {s * d + n * ki, s * n},
                                                 {s * d + (s * s * kd + Polynomial::constant(ki)) * n, s * n}};
            for (const AffineFamily &f : fams) {
                ++families;
                const StableGainResult r = stableGainSet(f);
                QVERIFY(r.error.isEmpty());
                const int deg = f.degree();
                double span = 20.0;
                for (double b : r.boundaries)
                    span = std::max(span, 2.0 * std::abs(b) + 1.0);
                span = std::min(span, 1e4);
                for (int i = 0; i <= 250; ++i) {
                    const double k = -span + 2.0 * span * i / 250.0;
                    const auto truth = hurwitzByRoots(f.at(k), deg);
                    if (!truth)
                        continue;
                    ++checkedPoints;
                    QVERIFY2(r.stable.contains(k) == *truth,
                             qPrintable(QStringLiteral("trial %1 k %2: set says %3").arg(trial).arg(k).arg(r.stable.contains(k))));
                }
                // Each finite end is a real transition: stable just inside, unstable just outside.
                for (const GainInterval &iv : r.stable.intervals) {
                    for (double end : {iv.lo, iv.hi}) {
                        if (!std::isfinite(end))
                            continue;
                        const double h = 1e-6 * std::max(1.0, std::abs(end));
                        const double inside = end == iv.lo ? end + h : end - h;
                        const auto t = hurwitzByRoots(f.at(inside), deg);
                        if (t)
                            QVERIFY2(*t, qPrintable(QStringLiteral("trial %1: end %2 not stable inside").arg(trial).arg(end)));
                    }
                }
            }
        }
        QVERIFY(families == 270);
        QVERIFY(checkedPoints > 50000);
    }
};

QTEST_APPLESS_MAIN(TstRouth)
#include "tst_routh.moc"
