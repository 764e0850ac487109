// SPDX-License-Identifier: GPL-3.0-or-later
// The pulse-level loop: linearized it settles like the linear design, without linearization it shows the deadband.
#include "core/eenm/pulse_simulation.h"

#include "core/eenm/pid_design.h"

#include <QtTest>

#include <algorithm>
#include <cmath>

using namespace rehab;
using namespace rehab::eenm;

class TestPulseSimulation : public QObject {
    Q_OBJECT
private slots:
    void linearizedSettlesLikeTheLinearDesign_data();
    void linearizedSettlesLikeTheLinearDesign();
    void withoutLinearizationTheDeadband();
    void pulsesAtTheStimulationFrequency();
    void slewLimitRampsTheStep();
    void stopIsImmediate();
    void stopBetweenSamples_data();
    void stopBetweenSamples();
    void messagesInTheUsersLocale();
    void pulseOutsideTheEnvelopeStopsTheStimulation();
};

namespace {
PulseSimulationSpec averageSpec()
{
    PulseSimulationSpec s;
    s.patient = *presetPatient(QStringLiteral("avg"));
    DesignSpec d; // z-plane, Ts = 1 ms, te = 4 s
    const DesignResult r = designPid(s.patient, d);
    s.gains = r.design->gains;
    s.samplingTimeS = d.samplingTimeS;
    return s;
}

control::LoopResult linearRun(const PulseSimulationSpec &s)
{
    return *control::simulateLoop(plantTransferFunction(s.patient), linearLoopConfigFor(s));
}

double rmsDifference(const std::vector<double> &a, const std::vector<double> &b)
{
    double sum = 0.0;
    const std::size_t n = std::min(a.size(), b.size());
    for (std::size_t i = 0; i < n; ++i)
        sum += (a[i] - b[i]) * (a[i] - b[i]);
    return std::sqrt(sum / double(n));
}
} // namespace

void TestPulseSimulation::linearizedSettlesLikeTheLinearDesign_data()
{
    QTest::addColumn<QString>("modulation");
    QTest::addColumn<QString>("shape");
    QTest::addColumn<double>("fixedPulseWidthUs");
    QTest::newRow("pulse width, linear curve") << "pw" << "linear" << 300.0;
    QTest::newRow("pulse width, sigmoid curve") << "pw" << "sigmoid" << 300.0;
    QTest::newRow("amplitude, linear curve") << "amplitude" << "linear" << 300.0;
    // 200 us at 40 mA: activation 0.33, so 1 N comes at about the nominal 40 Hz. At 300 us it would take 20 Hz, whose
    // unfused ripple (4 times the 40 Hz one) leaves the 2 % band: the physics of frequency modulation
    QTest::newRow("frequency, linear curve") << "frequency" << "linear" << 200.0;
}

void TestPulseSimulation::linearizedSettlesLikeTheLinearDesign()
{
    QFETCH(QString, modulation);
    QFETCH(QString, shape);
    QFETCH(double, fixedPulseWidthUs);
    PulseSimulationSpec s = averageSpec();
    s.stimulator.pulseWidthUs = fixedPulseWidthUs;
    s.stimulator.modulation = *modulationFromKey(modulation);
    s.recruitment.shape = *recruitmentShapeFromKey(shape);
    const PulseSimulationResult p = simulatePulses(s);
    QVERIFY2(p.ok(), qPrintable(p.error));
    const control::LoopResult lin = linearRun(s);
    const control::StepMetrics lm = control::computeStepMetrics(lin.trace.t, lin.trace.y, s.setpointN, s.metrics);
    QVERIFY(lm.settled && p.metrics.settled);
    const QString got = QStringLiteral("settles in %1 s (linear design %2 s), rms difference %3 N, ripple %4 N")
                            .arg(p.metrics.settlingTimeS)
                            .arg(lm.settlingTimeS)
                            .arg(rmsDifference(p.loop.y, lin.trace.y))
                            .arg(p.forceRippleN);
    qInfo("%s", qPrintable(got));
    QVERIFY2(std::abs(p.metrics.settlingTimeS - lm.settlingTimeS) < 0.05 * lm.settlingTimeS, qPrintable(got));
    // the difference is mostly the ripple at the stimulation frequency (rms about a third of its peak to peak)
    QVERIFY2(rmsDifference(p.loop.y, lin.trace.y) < 0.015 * s.setpointN, qPrintable(got));
    QVERIFY2(std::abs(p.meanForceLastSecondN - s.setpointN) < 0.01 * s.setpointN, qPrintable(got));
    QVERIFY(p.forceRippleN > 0.0); // the pulses show in the force
    QVERIFY(!p.refusedAtS);
}

void TestPulseSimulation::withoutLinearizationTheDeadband()
{
    PulseSimulationSpec s = averageSpec();
    const PulseSimulationResult linearized = simulatePulses(s);
    s.linearize = false;
    const PulseSimulationResult direct = simulatePulses(s);
    QVERIFY(linearized.ok() && direct.ok());
    // below the threshold (100 us = 0.0167 V of the 0.1 V for 20 .. 500 us) the pulses give no force: the
    // integrator has to wind up through the deadband first
    const QString got = QStringLiteral("first force: linearized %1 s, direct %2 s; force at 0.5 s: %3 vs %4 N")
                            .arg(linearized.firstForceS)
                            .arg(direct.firstForceS)
                            .arg(linearized.loop.y[500])
                            .arg(direct.loop.y[500]);
    qInfo("%s", qPrintable(got));
    // linearized: the second pulse (25 ms) is above the threshold; the first is the slew limit's 20 + 50 us
    QVERIFY2(linearized.firstForceS < 0.026, qPrintable(got));
    QVERIFY2(direct.firstForceS > 0.1, qPrintable(got));
    QVERIFY2(!direct.pulses.t.empty() && direct.pulses.t.front() < direct.firstForceS, qPrintable(got)); // pulses, no force
    QVERIFY2(direct.loop.y[500] < 0.8 * linearized.loop.y[500], qPrintable(got)); // the lost force
    QVERIFY2(rmsDifference(direct.loop.y, linearized.loop.y) > 0.02 * s.setpointN, qPrintable(got));
}

void TestPulseSimulation::pulsesAtTheStimulationFrequency()
{
    PulseSimulationSpec s = averageSpec(); // 10 s, 1 kHz loop, 40 Hz pulses
    const PulseSimulationResult p = simulatePulses(s);
    QVERIFY(p.ok());
    QCOMPARE(p.loop.t.size(), std::size_t(10001));
    QCOMPARE(p.pulses.t.size(), std::size_t(401)); // t = 0, 25 ms, ..., 10 s
    for (std::size_t i = 1; i < p.pulses.t.size(); ++i)
        QVERIFY(std::abs(p.pulses.t[i] - p.pulses.t[i - 1] - 0.025) < 1e-9);
    // frequency modulation: the interval follows the command
    s.stimulator.modulation = Modulation::Frequency;
    const PulseSimulationResult f = simulatePulses(s);
    QVERIFY(f.ok());
    const auto [lo, hi] = std::minmax_element(f.pulses.frequencyHz.begin(), f.pulses.frequencyHz.end());
    QVERIFY2(*hi - *lo > 1.0, qPrintable(QStringLiteral("%1 .. %2 Hz").arg(*lo).arg(*hi)));
    for (std::size_t i = 1; i + 1 < f.pulses.t.size(); ++i)
        QVERIFY(std::abs(f.pulses.t[i + 1] - f.pulses.t[i] - 1.0 / f.pulses.frequencyHz[i]) < 1.001e-3); // within a Ts
}

void TestPulseSimulation::slewLimitRampsTheStep()
{
    PulseSimulationSpec s = averageSpec();
    s.linearize = false;
    s.gains.kp *= 50.0; // a strong step of the command at t = 0
    s.envelope.maxPulseWidthStepUs = 5.0;
    const PulseSimulationResult p = simulatePulses(s);
    QVERIFY(p.ok());
    QVERIFY(p.slewLimitedPulses > 0);
    QCOMPARE(p.pulses.pulseWidthUs.front(), 25.0); // the 20 us minimum + 5
    for (std::size_t i = 1; i < p.pulses.pulseWidthUs.size(); ++i)
        QVERIFY(std::abs(p.pulses.pulseWidthUs[i] - p.pulses.pulseWidthUs[i - 1]) <= 5.0 + 1e-9);
}

void TestPulseSimulation::stopIsImmediate()
{
    PulseSimulationSpec s = averageSpec();
    s.envelope.maxPulseWidthStepUs = 1.0; // a slow ramp down would take hundreds of pulses
    s.stopAtS = 5.0;
    const PulseSimulationResult p = simulatePulses(s);
    QVERIFY(p.ok());
    QCOMPARE(p.stoppedAtS, std::optional<double>(5.0));
    QVERIFY(!p.pulses.t.empty());
    QVERIFY2(p.pulses.t.back() < 5.0, qPrintable(QString::number(p.pulses.t.back())));
    QVERIFY(p.pulses.pulseWidthUs.back() > 100.0); // it was stimulating right up to the stop
    QVERIFY(p.loop.y.back() < 0.05 * s.setpointN); // the muscle relaxes
}

void TestPulseSimulation::stopBetweenSamples_data()
{
    QTest::addColumn<double>("frequencyHz");
    QTest::addColumn<double>("stopAtS");
    QTest::addColumn<int>("pulses");
    // 33 Hz: pulse 67 at 2.030303 s, between the samples at 2.030 and 2.031 s
    QTest::newRow("33 Hz, stop 0.1 ms before a pulse") << 33.0 << 2.0302 << 67;
    QTest::newRow("33 Hz, stop at the pulse") << 33.0 << 67.0 / 33.0 << 67;
    QTest::newRow("33 Hz, stop just after the pulse") << 33.0 << 2.0304 << 68;
    QTest::newRow("40 Hz, stop on a sample and a pulse") << 40.0 << 2.0 << 80;
}

/// No pulse at or after the stop, even between two samples of the loop; stoppedAtS is the time asked.
void TestPulseSimulation::stopBetweenSamples()
{
    QFETCH(double, frequencyHz);
    QFETCH(double, stopAtS);
    QFETCH(int, pulses);
    PulseSimulationSpec s = averageSpec();
    s.stimulator.frequencyHz = frequencyHz;
    s.durationS = 3.0;
    s.stopAtS = stopAtS;
    const PulseSimulationResult p = simulatePulses(s);
    QVERIFY2(p.ok(), qPrintable(p.error));
    QCOMPARE(p.stoppedAtS, std::optional<double>(stopAtS));
    QVERIFY2(p.pulses.t.back() < stopAtS, qPrintable(QString::number(p.pulses.t.back(), 'g', 10)));
    QCOMPARE(int(p.pulses.t.size()), pulses);
}

/// pt_BR: the numbers of a message the view shows have a decimal comma.
void TestPulseSimulation::messagesInTheUsersLocale()
{
    const QLocale before;
    QLocale::setDefault(QLocale(QLocale::Portuguese, QLocale::Brazil));
    PulseSimulationSpec s = averageSpec();
    s.stimulator.modulation = Modulation::Frequency;
    s.stimulator.pulseWidthUs = 87.5; // 3.5 uC at 40 mA, below the 4 uC threshold
    s.stimulator.currentMa = 40.0;
    const PulseSimulationResult p = simulatePulses(s);
    QLocale::setDefault(before);
    QVERIFY(!p.ok());
    QVERIFY2(p.error.contains(QStringLiteral("87,5 us")), qPrintable(p.error));
}

void TestPulseSimulation::pulseOutsideTheEnvelopeStopsTheStimulation()
{
    PulseSimulationSpec s = averageSpec();
    // 1 N needs about 200 us at 40 mA (8 uC); the patient's limit 6 uC (150 us)
    s.envelope.maxChargePerPhaseUc = 6.0;
    const PulseSimulationResult p = simulatePulses(s);
    QVERIFY(p.ok());
    QVERIFY(p.refusedAtS);
    QCOMPARE(p.refusedPulse.exceeded.size(), std::size_t(1));
    QCOMPARE(p.refusedPulse.exceeded[0].key, QStringLiteral("chargePerPhase"));
    QVERIFY(p.refusedPulse.exceeded[0].value > 6.0);
    for (std::size_t i = 0; i < p.pulses.t.size(); ++i) {
        QVERIFY(p.pulses.t[i] < *p.refusedAtS); // nothing delivered from the refused pulse on
        QVERIFY(p.pulses.chargeUc[i] <= 6.0);   // and nothing delivered was clamped to the limit
    }
}

QTEST_GUILESS_MAIN(TestPulseSimulation)
#include "tst_pulse_simulation.moc"
