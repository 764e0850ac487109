// SPDX-License-Identifier: GPL-3.0-or-later
// Exact ZOH discretization against closed forms (the Octave/SciPy comparison is in tst_reference).
#include "core/control/discretize.h"

#include <QtTest>

#include <cmath>

using namespace rehab::control;

class TestDiscretize : public QObject {
    Q_OBJECT
private slots:
    void firstOrder();
    void doubleIntegrator();
    void secondOrderDcGainAndPoles();
    void realizationRoundTrip();
    void rejectsImproper();
};

void TestDiscretize::firstOrder()
{
    // K/(T s + 1) -> K (1 - a) / (z - a), a = exp(-Ts/T)
    const double k = 31.6, t = 0.0991, ts = 1e-3;
    const auto g = TransferFunction::continuous(Polynomial::constant(k), Polynomial::fromDescending({t, 1.0}));
    const auto d = c2dZoh(g, ts);
    QVERIFY(d);
    const double a = std::exp(-ts / t);
    const auto n = d->normalized();
    QCOMPARE(n.den.degree(), 1);
    QCOMPARE(n.num.degree(), 0);
    QCOMPARE_LT(std::abs(n.den.coefficient(0) + a), 1e-15);
    QCOMPARE_LT(std::abs(n.num.coefficient(0) - k * (1 - a)), 1e-12 * k);
}

void TestDiscretize::doubleIntegrator()
{
    // 1/s^2 -> Ts^2 (z + 1) / (2 (z - 1)^2)
    const double ts = 0.1;
    const auto d = c2dZoh(TransferFunction::continuous(Polynomial::constant(1.0), Polynomial::fromDescending({1, 0, 0})), ts);
    QVERIFY(d);
    const auto n = d->normalized();
    QCOMPARE_LT(std::abs(n.num.coefficient(1) - ts * ts / 2), 1e-15);
    QCOMPARE_LT(std::abs(n.num.coefficient(0) - ts * ts / 2), 1e-15);
    QCOMPARE_LT(std::abs(n.den.coefficient(1) + 2.0), 1e-12);
    QCOMPARE_LT(std::abs(n.den.coefficient(0) - 1.0), 1e-12);
}

void TestDiscretize::secondOrderDcGainAndPoles()
{
    const double wn = 14.4, xi = 0.69, beta = 30.5, ts = 1e-3;
    const auto g = TransferFunction::continuous(Polynomial::constant(beta * wn * wn), Polynomial::fromDescending({1, 2 * xi * wn, wn * wn}));
    const auto d = c2dZoh(g, ts);
    QVERIFY(d);
    QCOMPARE_LT(std::abs(d->dcGain() - beta), 1e-9 * beta); // ZOH keeps the DC gain
    const auto cp = g.poles();
    for (const auto &zp : d->poles()) {
        double best = 1e9;
        for (const auto &sp : cp)
            best = std::min(best, std::abs(zp - std::exp(sp * ts))); // z = e^{s Ts}
        QCOMPARE_LT(best, 1e-12);
    }
    QCOMPARE(d->num.degree(), 1); // one zero
}

void TestDiscretize::realizationRoundTrip()
{
    const auto g = TransferFunction::continuous(Polynomial::fromDescending({2.0, 3.0, 1.0}),
                                                Polynomial::fromDescending({1.0, 6.0, 11.0, 6.0}));
    const auto ss = realize(g);
    QVERIFY(ss);
    QCOMPARE(ss->order(), 3);
    const auto back = toTransferFunction(*ss);
    for (int i = 0; i <= 3; ++i) {
        QCOMPARE_LT(std::abs(back.den.coefficient(i) - g.den.coefficient(i)), 1e-10);
        QCOMPARE_LT(std::abs(back.num.coefficient(i) - g.num.coefficient(i)), 1e-10);
    }
}

void TestDiscretize::rejectsImproper()
{
    const auto g = TransferFunction::continuous(Polynomial::fromDescending({1.0, 0.0, 0.0}), Polynomial::fromDescending({1.0, 1.0}));
    QVERIFY(!realize(g));
    QVERIFY(!c2dZoh(g, 0.1));
    QVERIFY(!c2dZoh(TransferFunction::continuous(Polynomial::constant(1), Polynomial::fromDescending({1, 1})), 0.0));
}

QTEST_GUILESS_MAIN(TestDiscretize)
#include "tst_discretize.moc"
