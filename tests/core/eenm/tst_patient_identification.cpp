// SPDX-License-Identifier: GPL-3.0-or-later
// Patient identification recovers known parameters from noisy simulated recordings, and refuses bad ones.
#include "core/eenm/patient_identification.h"

#include <QtTest>

#include <random>

using namespace rehab::eenm;

class TestIdentification : public QObject {
    Q_OBJECT
private slots:
    void recoversKnownPatients_data();
    void recoversKnownPatients();
    void refusals_data();
    void refusals();
};

static ForceRecording record(const Patient &p, double noiseFraction, unsigned seed, double period = 1e-3,
                             double duration = 2.0)
{
    ForceRecording r;
    const std::size_t n = static_cast<std::size_t>(duration / period) + 1;
    for (std::size_t k = 0; k < n; ++k) {
        r.timeS.push_back(k * period);
        r.stimulus.push_back(k * period >= 0.2 ? 0.03 : 0.0);
    }
    r.force = simulatePatientResponse(p, r.stimulus, period);
    std::mt19937 rng(seed);
    std::normal_distribution<double> noise(0.0, noiseFraction * p.beta * 0.03);
    for (double &f : r.force)
        f += noise(rng);
    return r;
}

void TestIdentification::recoversKnownPatients_data()
{
    QTest::addColumn<double>("beta");
    QTest::addColumn<double>("xi");
    QTest::addColumn<double>("wn");
    QTest::addColumn<double>("noise");
    QTest::newRow("patient 1") << 30.0 << 0.68 << 14.7 << 0.01;
    QTest::newRow("patient 2") << 32.8 << 0.80 << 12.7 << 0.01;
    QTest::newRow("patient 3") << 27.0 << 0.63 << 15.8 << 0.02;
    QTest::newRow("patient 4") << 32.1 << 0.65 << 14.5 << 0.02;
    QTest::newRow("overdamped") << 12.0 << 1.4 << 9.0 << 0.01;
    QTest::newRow("lightly damped") << 45.0 << 0.25 << 22.0 << 0.02;
}

void TestIdentification::recoversKnownPatients()
{
    QFETCH(double, beta);
    QFETCH(double, xi);
    QFETCH(double, wn);
    QFETCH(double, noise);
    Patient truth;
    truth.beta = beta;
    truth.xi = xi;
    truth.wnRadS = wn;
    const ForceRecording rec = record(truth, noise, 11);
    const IdentificationResult r = identifyPatient(rec);
    QVERIFY2(r.patient, qPrintable(r.error));
    QCOMPARE_LT(std::abs(r.patient->beta / beta - 1), 0.02);
    QCOMPARE_LT(std::abs(r.patient->xi / xi - 1), 0.02);
    QCOMPARE_LT(std::abs(r.patient->wnRadS / wn - 1), 0.02);
    // With white noise of sigma = noise x the step, the fit error is that noise, not more.
    QCOMPARE_LT(r.nrmsePct, 100.0 * noise * 1.5 / 0.45);
    QCOMPARE(r.residuals.size(), rec.force.size());
    QCOMPARE_LT(std::abs(r.fitPct + r.nrmsePct - 100.0), 1e-9);
}

void TestIdentification::refusals_data()
{
    QTest::addColumn<int>("damage");
    QTest::addColumn<QString>("mentions");
    QTest::newRow("too short") << 0 << "samples";
    QTest::newRow("no step") << 1 << "never changes";
    QTest::newRow("constant force") << 2 << "constant";
    QTest::newRow("uneven time") << 3 << "equal steps";
    QTest::newRow("pulse, not a step") << 4 << "step";
    QTest::newRow("ragged columns") << 5 << "lengths";
}

void TestIdentification::refusals()
{
    QFETCH(int, damage);
    QFETCH(QString, mentions);
    ForceRecording r = record(*presetPatient(QStringLiteral("avg")), 0.01, 3);
    switch (damage) {
    case 0: r.timeS.resize(20), r.stimulus.resize(20), r.force.resize(20); break;
    case 1: std::fill(r.stimulus.begin(), r.stimulus.end(), 0.02); break;
    case 2: std::fill(r.force.begin(), r.force.end(), 1.0); break;
    case 3: r.timeS[100] += 0.0005; break;
    case 4: std::fill(r.stimulus.begin() + 500, r.stimulus.end(), 0.0); break;
    case 5: r.force.pop_back(); break;
    }
    const IdentificationResult out = identifyPatient(r);
    QVERIFY(!out.patient);
    QVERIFY2(out.error.contains(mentions), qPrintable(out.error));
}

QTEST_GUILESS_MAIN(TestIdentification)
#include "tst_patient_identification.moc"
