// SPDX-License-Identifier: GPL-3.0-or-later
// Recruitment identification recovers threshold, saturation and plateau force from noisy ramps and staircases.
#include "core/eenm/recruitment_identification.h"

#include "core/eenm/patient_identification.h"

#include <QtTest>

#include <random>

using namespace rehab::eenm;

class TestRecruitmentIdentification : public QObject {
    Q_OBJECT
private slots:
    void recoversKnownCurves_data();
    void recoversKnownCurves();
    void refusals_data();
    void refusals();
    void messagesInTheUsersLocale();
};

namespace {
constexpr double Fine = 1e-3;   // the muscle is simulated at 1 kHz ...
constexpr int Decimation = 5;   // ... and recorded at 200 Hz

double activation(double pw, double th, double sat)
{
    return pw <= th ? 0.0 : pw >= sat ? 1.0 : (pw - th) / (sat - th);
}

/// An isometric recording: pulse width pw(t) for durationS, the force through the muscle's dynamics at 1 kHz
/// (independently of the fit's own discretization at the recording's period), seeded noise.
RecruitmentRecording record(const Patient &dyn, double th, double sat, double fmax, bool staircase, double fromUs,
                            double toUs, double noiseFraction, unsigned seed)
{
    const double rampS = 15.0, holdS = 3.0;
    const std::size_t n = static_cast<std::size_t>((rampS + holdS) / Fine) + 1;
    std::vector<double> pw(n), a(n);
    for (std::size_t k = 0; k < n; ++k) {
        const double t = double(k) * Fine;
        double x = std::min(1.0, t / rampS);
        if (staircase)
            x = std::floor(x * 20.0) / 20.0; // 20 steps of 0.75 s
        pw[k] = fromUs + x * (toUs - fromUs);
        a[k] = activation(pw[k], th, sat);
    }
    Patient unit = dyn;
    unit.beta = 1.0;
    const std::vector<double> f = simulatePatientResponse(unit, a, Fine);
    std::mt19937 rng(seed);
    std::normal_distribution<double> noise(0.0, noiseFraction * fmax);
    RecruitmentRecording r;
    for (std::size_t k = 0; k < n; k += Decimation) {
        r.timeS.push_back(double(k) * Fine);
        r.pulseWidthUs.push_back(pw[k]);
        r.force.push_back(fmax * f[k] + noise(rng));
    }
    return r;
}
} // namespace

void TestRecruitmentIdentification::recoversKnownCurves_data()
{
    QTest::addColumn<QString>("preset");
    QTest::addColumn<double>("th");
    QTest::addColumn<double>("sat");
    QTest::addColumn<double>("fmax");
    QTest::addColumn<bool>("staircase");
    QTest::addColumn<double>("noise");
    QTest::addColumn<unsigned>("seed");
    QTest::newRow("avg ramp, 2 % noise") << "avg" << 100.0 << 350.0 << 25.0 << false << 0.02 << 1u;
    QTest::newRow("p2 ramp, 3 % noise") << "p2" << 80.0 << 300.0 << 40.0 << false << 0.03 << 2u;
    QTest::newRow("p3 ramp, 1 % noise") << "p3" << 150.0 << 420.0 << 12.0 << false << 0.01 << 3u;
    QTest::newRow("avg staircase, 2 % noise") << "avg" << 120.0 << 380.0 << 30.0 << true << 0.02 << 4u;
    QTest::newRow("p4 staircase, 3 % noise") << "p4" << 90.0 << 330.0 << 20.0 << true << 0.03 << 5u;
}

void TestRecruitmentIdentification::recoversKnownCurves()
{
    QFETCH(QString, preset);
    QFETCH(double, th);
    QFETCH(double, sat);
    QFETCH(double, fmax);
    QFETCH(bool, staircase);
    QFETCH(double, noise);
    QFETCH(unsigned, seed);
    const Patient dyn = *presetPatient(preset);
    const RecruitmentRecording rec = record(dyn, th, sat, fmax, staircase, 0.0, 500.0, noise, seed);
    const RecruitmentIdentification r = identifyRecruitment(rec, dyn);
    QVERIFY2(r.fit, qPrintable(r.error));
    const QString got = QStringLiteral("threshold %1 us, saturation %2 us, plateau %3 N, nrmse %4 %")
                            .arg(r.fit->thresholdUs)
                            .arg(r.fit->saturationUs)
                            .arg(r.fit->maxForceN)
                            .arg(r.nrmsePct);
    QVERIFY2(std::abs(r.fit->thresholdUs - th) <= 0.03 * th, qPrintable(got));
    QVERIFY2(std::abs(r.fit->saturationUs - sat) <= 0.03 * sat, qPrintable(got));
    QVERIFY2(std::abs(r.fit->maxForceN - fmax) <= 0.02 * fmax, qPrintable(got));
    // the residual is the noise: nrmse about noise / spread of the force
    QVERIFY2(r.nrmsePct < 100.0 * 3.0 * noise, qPrintable(got));
    QCOMPARE(r.residuals.size(), rec.force.size());
    QVERIFY(std::abs(r.noiseN - noise * fmax) < 0.3 * noise * fmax);
}

void TestRecruitmentIdentification::refusals_data()
{
    QTest::addColumn<double>("fromUs");
    QTest::addColumn<double>("toUs");
    QTest::addColumn<QString>("mentions");
    // the curve: threshold 100 us, saturation 350 us
    QTest::newRow("never reaches the threshold") << 0.0 << 90.0 << "never reached the recruitment threshold";
    QTest::newRow("never reaches the plateau") << 0.0 << 250.0 << "never reaches its plateau";
    QTest::newRow("starts above the threshold") << 150.0 << 500.0 << "starts above the recruitment threshold";
}

void TestRecruitmentIdentification::refusals()
{
    QFETCH(double, fromUs);
    QFETCH(double, toUs);
    QFETCH(QString, mentions);
    const Patient dyn = *presetPatient(QStringLiteral("avg"));
    const RecruitmentRecording rec = record(dyn, 100.0, 350.0, 25.0, false, fromUs, toUs, 0.02, 7u);
    const RecruitmentIdentification r = identifyRecruitment(rec, dyn);
    QVERIFY(!r.fit);
    QVERIFY2(r.error.contains(mentions), qPrintable(r.error));
}

/// pt_BR: the numbers of a refusal have a decimal comma.
void TestRecruitmentIdentification::messagesInTheUsersLocale()
{
    const QLocale before;
    QLocale::setDefault(QLocale(QLocale::Portuguese, QLocale::Brazil));
    const Patient dyn = *presetPatient(QStringLiteral("avg"));
    const RecruitmentRecording rec = record(dyn, 100.0, 350.0, 25.0, false, 150.5, 500.0, 0.02, 7u);
    const RecruitmentIdentification r = identifyRecruitment(rec, dyn);
    QLocale::setDefault(before);
    QVERIFY(!r.fit);
    QVERIFY2(r.error.contains(QStringLiteral("150,5 us")), qPrintable(r.error));
}

QTEST_GUILESS_MAIN(TestRecruitmentIdentification)
#include "tst_recruitment_identification.moc"
