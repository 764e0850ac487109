// SPDX-License-Identifier: GPL-3.0-or-later
// Polynomials and transfer functions: arithmetic, roots, DC gain, interconnections.
#include "core/control/polynomial.h"
#include "core/control/transfer_function.h"

#include <QtTest>

#include <algorithm>

using namespace rehab::control;

class TestPolynomial : public QObject {
    Q_OBJECT
private slots:
    void construction();
    void arithmetic();
    void evaluation();
    void roots_data();
    void roots();
    void fromRootsRoundTrip();
    void division();
    void transferFunctions();
};

void TestPolynomial::construction()
{
    const Polynomial p = Polynomial::fromDescending({1.0, 2.0, 3.0});
    QCOMPARE(p.degree(), 2);
    QCOMPARE(p.coefficient(0), 3.0);
    QCOMPARE(p.coefficient(2), 1.0);
    QCOMPARE(p.coefficient(5), 0.0);
    QCOMPARE(p.descending(), (std::vector<double>{1.0, 2.0, 3.0}));
    QCOMPARE(Polynomial::fromDescending({0.0, 0.0, 4.0}).degree(), 0);
    QVERIFY(Polynomial::fromAscending({0.0, 0.0}).isZero());
    QCOMPARE(Polynomial().degree(), -1);
}

void TestPolynomial::arithmetic()
{
    const Polynomial a = Polynomial::fromDescending({1.0, 1.0});  // s + 1
    const Polynomial b = Polynomial::fromDescending({1.0, -1.0}); // s - 1
    QCOMPARE((a * b).descending(), (std::vector<double>{1.0, 0.0, -1.0}));
    QCOMPARE((a + b).descending(), (std::vector<double>{2.0, 0.0}));
    QCOMPARE((a - a).degree(), -1);
    QCOMPARE((a * 3.0).descending(), (std::vector<double>{3.0, 3.0}));
    QCOMPARE(Polynomial::fromDescending({1, 0, 0, 5}).derivative().descending(), (std::vector<double>{3, 0, 0}));
}

void TestPolynomial::evaluation()
{
    const Polynomial p = Polynomial::fromDescending({2.0, -3.0, 1.0});
    QCOMPARE(p.evaluate(2.0), 3.0);
    const auto v = p.evaluate(std::complex<double>(0.0, 1.0)); // -2 - 3i + 1
    QCOMPARE(v, std::complex<double>(-1.0, -3.0));
}

void TestPolynomial::roots_data()
{
    QTest::addColumn<QVector<double>>("descending");
    QTest::addColumn<QVector<double>>("realParts");
    QTest::addColumn<QVector<double>>("imagParts");
    QTest::newRow("(s+1)^3") << QVector<double>{1, 3, 3, 1} << QVector<double>{-1, -1, -1} << QVector<double>{0, 0, 0};
    QTest::newRow("s^2+1") << QVector<double>{1, 0, 1} << QVector<double>{0, 0} << QVector<double>{-1, 1};
    QTest::newRow("zero roots") << QVector<double>{1, -2, 0, 0} << QVector<double>{0, 0, 2} << QVector<double>{0, 0, 0};
    QTest::newRow("scaled") << QVector<double>{2, -10, 12} << QVector<double>{2, 3} << QVector<double>{0, 0};
}

void TestPolynomial::roots()
{
    QFETCH(QVector<double>, descending);
    QFETCH(QVector<double>, realParts);
    QFETCH(QVector<double>, imagParts);
    auto r = Polynomial::fromDescending(std::vector<double>(descending.begin(), descending.end())).roots();
    QCOMPARE(r.size(), std::size_t(realParts.size()));
    auto byKey = [](const std::complex<double> &a, const std::complex<double> &b) {
        return a.real() < b.real() - 1e-6 || (std::abs(a.real() - b.real()) <= 1e-6 && a.imag() < b.imag());
    };
    std::sort(r.begin(), r.end(), byKey);
    for (int i = 0; i < realParts.size(); ++i) {
        // A triple root is only known to about cbrt(eps).
        QCOMPARE_LT(std::abs(r[std::size_t(i)] - std::complex<double>(realParts[i], imagParts[i])), 1e-4);
    }
}

void TestPolynomial::fromRootsRoundTrip()
{
    const std::vector<std::complex<double>> roots{{-1.0, 2.0}, {-1.0, -2.0}, {-3.0, 0.0}};
    const Polynomial p = Polynomial::fromRoots(roots); // (s^2 + 2s + 5)(s + 3)
    QCOMPARE(p.descending(), (std::vector<double>{1.0, 5.0, 11.0, 15.0}));
}

void TestPolynomial::division()
{
    const Polynomial n = Polynomial::fromDescending({1.0, 0.0, -1.0, 4.0});
    const Polynomial d = Polynomial::fromDescending({1.0, 2.0});
    const auto qr = n.divide(d);
    const Polynomial back = qr.quotient * d + qr.remainder;
    QCOMPARE(back.descending(), n.descending());
    QVERIFY(qr.remainder.degree() < d.degree());
}

void TestPolynomial::transferFunctions()
{
    // G(s) = 6324.48 / (s^2 + 19.872 s + 207.36): the average patient, DC gain beta = 30.5.
    const auto g = TransferFunction::continuous(Polynomial::constant(30.5 * 14.4 * 14.4),
                                                Polynomial::fromDescending({1.0, 2 * 0.69 * 14.4, 14.4 * 14.4}));
    QCOMPARE_LT(std::abs(g.dcGain() - 30.5), 1e-12);
    QVERIFY(g.isStrictlyProper());
    QCOMPARE(g.poles().size(), std::size_t{2});
    for (const auto &p : g.poles())
        QCOMPARE_LT(std::abs(std::abs(p) - 14.4), 1e-9); // |p| = wn
    const auto integrator = TransferFunction::discrete(Polynomial::fromDescending({1.0, 0.0}),
                                                       Polynomial::fromDescending({1.0, -1.0}), 0.1);
    QVERIFY(std::isinf(integrator.dcGain()));
    const auto loop = g.unityFeedback();
    QCOMPARE_LT(std::abs(loop.dcGain() - 30.5 / 31.5), 1e-12);
    const auto twice = g.series(g);
    QCOMPARE_LT(std::abs(twice.dcGain() - 30.5 * 30.5), 1e-9);
}

QTEST_GUILESS_MAIN(TestPolynomial)
#include "tst_polynomial.moc"
