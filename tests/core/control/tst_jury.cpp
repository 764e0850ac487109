// SPDX-License-Identifier: GPL-3.0-or-later
// Tests of the Jury (Schur-Cohn) stability test and of the bilinear map, against the roots.
#include "core/control/jury.h"
#include "core/control/routh.h"

#include <QtTest>

#include <random>

using namespace rehab::control;

class TstJury : public QObject {
    Q_OBJECT
private slots:
    void textbook()
    {
        // z^2 - z + 0.5: roots 0.5 +/- 0.5j, |z| = 0.707.
        QVERIFY(isSchurStable(Polynomial::fromDescending({1, -1, 0.5})));
        // z^2 - 2.5 z + 1: roots 2 and 0.5.
        QVERIFY(!isSchurStable(Polynomial::fromDescending({1, -2.5, 1})));
        // Roots on the unit circle are not stable: z^2 + 1, z - 1, z + 1.
        QVERIFY(!isSchurStable(Polynomial::fromDescending({1, 0, 1})));
        QVERIFY(!isSchurStable(Polynomial::fromDescending({1, -1})));
        QVERIFY(!isSchurStable(Polynomial::fromDescending({1, 1})));
        // A root at the origin is fine: z (z - 0.9).
        QVERIFY(isSchurStable(Polynomial::fromDescending({1, -0.9, 0})));
        const JuryTable t = juryTable(Polynomial::fromDescending({1, -2.5, 1}));
        QCOMPARE(t.failedRow, 0);
        QVERIFY(!t.schurStable);
    }

    void bilinearMapsCircleToHalfPlane()
    {
        // Root z = 0.5 maps to w = (z - 1)/(z + 1) = -1/3.
        const Polynomial w = bilinearToW(Polynomial::fromDescending({1, -0.5}), 1);
        QCOMPARE(w.degree(), 1);
        QVERIFY(std::abs(w.roots().front().real() + 1.0 / 3.0) < 1e-12);
        // A root at z = -1 lowers the degree in w.
        QCOMPARE(bilinearToW(Polynomial::fromDescending({1, 1}), 1).degree(), 0);
    }

    void randomAgainstRoots()
    {
        std::mt19937 rng(7);
        std::uniform_real_distribution<double> mag(0.0, 1.3), ang(0.0, 3.14159265358979);
        int stableCount = 0;
        for (int trial = 0; trial < 3000; ++trial) {
            const int deg = 1 + trial % 7;
            std::vector<std::complex<double>> roots;
            while (static_cast<int>(roots.size()) < deg) {
                if (deg - static_cast<int>(roots.size()) >= 2 && rng() % 2) {
                    const auto z = std::polar(mag(rng), ang(rng));
                    roots.push_back(z);
                    roots.push_back(std::conj(z));
                } else {
                    roots.emplace_back(mag(rng) * (rng() % 2 ? 1.0 : -1.0), 0.0);
                }
            }
            double maxMag = 0.0;
            for (const auto &r : roots)
                maxMag = std::max(maxMag, std::abs(r));
            if (std::abs(maxMag - 1.0) < 1e-6)
                continue;
            const Polynomial p = Polynomial::fromRoots(roots) * (0.5 + trial % 3);
            const bool truth = maxMag < 1.0;
            stableCount += truth ? 1 : 0;
            QVERIFY2(isSchurStable(p) == truth, qPrintable(QStringLiteral("trial %1, max |z| %2").arg(trial).arg(maxMag)));
            const Polynomial w = bilinearToW(p, p.degree());
            QCOMPARE(w.degree() == p.degree() && isHurwitz(w), truth);
        }
        QVERIFY(stableCount > 500);
        QVERIFY(stableCount < 2900);
    }
};

QTEST_APPLESS_MAIN(TstJury)
#include "tst_jury.moc"
