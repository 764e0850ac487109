// SPDX-License-Identifier: GPL-3.0-or-later
// Robustness over a family of patients against direct simulation; reproducibility; the fatigue scenario.
#include "core/control/discretize.h"
#include "core/eenm/robustness.h"

#include <QtTest>

#include <atomic>
#include <bit>
#include <cstdint>

using namespace rehab::eenm;
using namespace rehab::control;

class TestRobustness : public QObject {
    Q_OBJECT
private slots:
    void statisticsMatchDirectSimulation();
    void monteCarloIsReproducibleBySeed();
    void gridCoversTheCorners();
    void aggressiveDesignIsFlagged();
    void badRanges();
    void fatigueIntegratorKeepsUp();
    void fatigueHitsTheLimit();
    void mismatchMapByHand_data();
    void mismatchMapByHand();
    void zeroRecruitmentSpreadIsTodaysFamily();
    void higherThresholdIsAResidualDeadband();
    void slopeRatioIsAPlantGain();
    void lowPlateauNeverReachesTheSetpoint();
    void recruitmentSpreadMembersMatchTheirSingleRun();
    void badRecruitmentSpreads();
};

static StudySpec nominal()
{
    StudySpec s;
    s.patient = *presetPatient(QStringLiteral("avg"));
    s.design.settlingTimeS = 3.0;
    s.simulation.durationS = 8.0;
    return s;
}

void TestRobustness::statisticsMatchDirectSimulation()
{
    RobustnessSpec spec = robustnessAroundNominal(nominal(), 20, 20, 20);
    spec.samples = 40;
    spec.seed = 7;
    const RobustnessResult r = runRobustness(spec);
    QVERIFY2(r.ok(), qPrintable(r.error));
    QCOMPARE(r.members.size(), std::size_t{40});
    double maxSettling = 0;
    for (const FamilyMember &m : r.members) {
        StudySpec one = nominal();
        one.patient = m.patient;
        one.simulation.gainsOverride = r.gains;
        const StudyResult direct = runStudy(one);
        QVERIFY(direct.ok());
        QCOMPARE(m.outcome.metrics.settlingTimeS, direct.metrics.settlingTimeS);
        QCOMPARE(m.outcome.metrics.overshootPct, direct.metrics.overshootPct);
        QCOMPARE(m.outcome.u.max, direct.uRange.max);
        maxSettling = std::max(maxSettling, direct.metrics.settlingTimeS);
        QVERIFY(m.patient.beta >= 30.5 * 0.8 && m.patient.beta <= 30.5 * 1.2);
    }
    QCOMPARE(r.settlingTimeS.max, maxSettling);
    QVERIFY(r.settlingTimeS.min <= r.settlingTimeS.median && r.settlingTimeS.median <= r.settlingTimeS.max);
    QCOMPARE(r.envelope.t.size(), std::size_t{8001});
    for (std::size_t k = 0; k < r.envelope.t.size(); k += 500)
        QVERIFY(r.envelope.yMin[k] <= r.envelope.yMax[k]);
    QVERIFY(r.worst);
    QCOMPARE(r.members[*r.worst].outcome.metrics.settlingTimeS, maxSettling);
    QVERIFY(!r.verdict.empty());
}

void TestRobustness::monteCarloIsReproducibleBySeed()
{
    RobustnessSpec spec = robustnessAroundNominal(nominal(), 30, 30, 30);
    spec.samples = 25;
    spec.seed = 123;
    const RobustnessResult a = runRobustness(spec);
    const RobustnessResult b = runRobustness(spec);
    spec.seed = 124;
    const RobustnessResult c = runRobustness(spec);
    for (std::size_t i = 0; i < a.members.size(); ++i) {
        QCOMPARE(a.members[i].patient.beta, b.members[i].patient.beta);
        QCOMPARE(a.members[i].outcome.metrics.settlingTimeS, b.members[i].outcome.metrics.settlingTimeS);
    }
    QVERIFY(a.members[0].patient.beta != c.members[0].patient.beta);
}

void TestRobustness::gridCoversTheCorners()
{
    RobustnessSpec spec = robustnessAroundNominal(nominal(), 10, 10, 10);
    spec.sampling = FamilySampling::Grid;
    spec.gridPoints = 3;
    const RobustnessResult r = runRobustness(spec);
    QVERIFY(r.ok());
    QCOMPARE(r.members.size(), std::size_t{27});
    QCOMPARE(r.members.front().patient.beta, 30.5 * 0.9);
    QCOMPARE(r.members.back().patient.wnRadS, 14.4 * 1.1);
    QCOMPARE(r.shareMeetingSpec, 1.0); // +/-10 % is well inside what this design tolerates
}

void TestRobustness::aggressiveDesignIsFlagged()
{
    // A 0.1 s design on the firmware's D/A: a stiffer muscle makes the output wrap around.
    StudySpec s = nominal();
    s.design.settlingTimeS = 0.1;
    s.simulation = firmwareSimulation();
    s.simulation.derivative = DerivativeOn::Error;
    s.simulation.durationS = 2.0;
    RobustnessSpec spec = robustnessAroundNominal(s, 40, 40, 40);
    spec.samples = 30;
    const RobustnessResult r = runRobustness(spec);
    QVERIFY(r.ok());
    QCOMPARE_GT(r.dacWrapPlants, std::size_t{0});
    QCOMPARE_LT(r.shareMeetingSpec, 1.0);
    QVERIFY(r.verdict.front().message.contains(QLatin1String("DANGER")));
}

void TestRobustness::badRanges()
{
    RobustnessSpec spec = robustnessAroundNominal(nominal(), 150, 10, 10); // beta would go negative
    QVERIFY(runRobustness(spec).error.contains(QLatin1String("beta")));
    spec = robustnessAroundNominal(nominal(), 10, 10, 10);
    spec.samples = 0;
    QVERIFY(!runRobustness(spec).ok());
}

void TestRobustness::fatigueIntegratorKeepsUp()
{
    FatigueSpec f;
    f.nominal = nominal();
    f.finalFraction = 0.7;
    f.overTimeS = 30.0;
    f.durationS = 60.0;
    const FatigueResult r = runFatigue(f);
    QVERIFY2(r.ok(), qPrintable(r.error));
    QVERIFY(r.holdsForce);
    QCOMPARE_LT(std::abs(r.betaFraction.back() - (0.7 + 0.3 * std::exp(-2.0))), 1e-9);
    QCOMPARE_LT(std::abs(r.loop.trace.u.back() - 1.0 / (30.5 * r.betaFraction.back())), 2e-3);
    QVERIFY(!r.firstLimitS);
}

void TestRobustness::fatigueHitsTheLimit()
{
    // The clinician allows 0.04 V; at 60 % gain a force of 1 needs 0.055 V: the limit is reached.
    FatigueSpec f;
    f.nominal = nominal();
    f.nominal.simulation.outputLimitV = 0.04;
    f.profile = FatigueProfile::Linear;
    f.finalFraction = 0.6;
    f.overTimeS = 40.0;
    f.durationS = 60.0;
    f.setpointSteps = {{30.0, 0.8}};
    const FatigueResult r = runFatigue(f);
    QVERIFY(r.ok());
    QVERIFY(r.firstLimitS);
    QVERIFY(!r.holdsForce);
    QCOMPARE(r.loop.trace.r.back(), 0.8);
    QCOMPARE(r.verdict.back().code, QStringLiteral("fatigue-limit"));
}

/// The average patient's nominal curve: threshold 4 uC, saturation 16 uC, plateau 3.05 N; beta 30.5: full 0.1 V.
static RecruitmentCurve curve(double t, double s, double f)
{
    RecruitmentCurve c;
    c.thresholdUc = t;
    c.saturationUc = s;
    c.maxForceN = f;
    return c;
}

/// The same gains, timer and loop as runRobustness on the nominal patient; `map` at the plant input.
static LoopResult singleRun(const StudySpec &s, const PidGains &gains, std::optional<PlantInputMap> map,
                            double beta = 30.5, std::vector<double> inputGain = {})
{
    const StudyResult nominalStudy = runStudy(s);
    LoopConfig cfg = loopConfigFor(s, gains, nominalStudy.timer.config ? nominalStudy.timer.config->actualTsS : 0.0);
    cfg.plantInputMap = map;
    cfg.plantInputGain = std::move(inputGain);
    Patient p = s.patient;
    p.beta = beta;
    return simulateLoop(*loopPlant(plantTransferFunction(p), cfg), cfg);
}

void TestRobustness::mismatchMapByHand_data()
{
    QTest::addColumn<double>("threshold");
    QTest::addColumn<double>("saturation");
    QTest::addColumn<double>("plateau");
    QTest::addColumn<double>("v");
    QTest::addColumn<double>("expected");
    // v asks for a0 = v / 0.1 V, the charge 4 + 12 a0 uC; the patient gives a = (q - T) / (S - T), 0.1 V x a F / F0
    QTest::newRow("nominal curve: the identity") << 4.0 << 16.0 << 3.05 << 0.05 << 0.05;
    QTest::newRow("threshold 5: 10 uC gives 5/11") << 5.0 << 16.0 << 3.05 << 0.05 << 0.1 * 5.0 / 11.0;
    QTest::newRow("threshold 5: inside the deadband") << 5.0 << 16.0 << 3.05 << 0.008 << 0.0;
    QTest::newRow("threshold 3: a jump at the first pulse") << 3.0 << 16.0 << 3.05 << 1e-6 << 0.1 * (4.0 + 12e-5 - 3.0) / 13.0;
    QTest::newRow("saturation 14: slope 1.2") << 4.0 << 14.0 << 3.05 << 0.05 << 0.06;
    QTest::newRow("saturation 14: plateau at 0.1 V") << 4.0 << 14.0 << 3.05 << 0.09 << 0.1;
    QTest::newRow("plateau 1.525 N: half the force") << 4.0 << 16.0 << 1.525 << 0.05 << 0.025;
    QTest::newRow("no negative pulses") << 3.0 << 16.0 << 3.05 << -0.02 << 0.0;
    QTest::newRow("beyond full activation: the plateau") << 4.0 << 16.0 << 3.05 << 0.3 << 0.1;
}

void TestRobustness::mismatchMapByHand()
{
    QFETCH(double, threshold);
    QFETCH(double, saturation);
    QFETCH(double, plateau);
    QFETCH(double, v);
    QFETCH(double, expected);
    const auto map = recruitmentMismatchMap(RecruitmentCurve{}, curve(threshold, saturation, plateau), StimulatorSpec{}, 30.5);
    QVERIFY(map);
    QCOMPARE_LT(std::abs(map->apply(v) - expected), 1e-15);
    // the composition itself: the nominal inverse, then the patient's curve
    if (v > 0.0 && v < 0.1) {
        const double q = RecruitmentCurve{}.inverse(v / 0.1);
        QCOMPARE_LT(std::abs(map->apply(v) - 0.1 * (plateau / 3.05) * curve(threshold, saturation, plateau).activation(q)),
                    1e-15);
    }
}

void TestRobustness::zeroRecruitmentSpreadIsTodaysFamily()
{
    // Spreads of 0: no map at the plant input, so every member is the batch of the linear model, bit for bit; and the
    // muscle parameters drawn are those drawn with a spread (the curves come from a stream of their own).
    RobustnessSpec spec = robustnessAroundNominal(nominal(), 20, 20, 20);
    spec.samples = 24;
    spec.seed = 5;
    const RobustnessResult r = runRobustness(spec);
    QVERIFY2(r.ok(), qPrintable(r.error));
    const StudyResult study = runStudy(spec.nominal);
    const LoopConfig cfg = loopConfigFor(spec.nominal, r.gains, study.timer.config ? study.timer.config->actualTsS : 0.0);
    std::vector<StateSpace> plants;
    for (const FamilyMember &m : r.members) {
        QVERIFY(!m.inputMap);
        QVERIFY(!m.patient.name.contains(QLatin1String("µC")));
        plants.push_back(*loopPlant(plantTransferFunction(m.patient), cfg));
    }
    const auto plain = simulateBatch(plants, cfg, spec.nominal.simulation.metrics, 1);
    for (std::size_t i = 0; i < plants.size(); ++i) {
        QCOMPARE(std::bit_cast<std::uint64_t>(r.members[i].outcome.metrics.settlingTimeS),
                 std::bit_cast<std::uint64_t>(plain[i].metrics.settlingTimeS));
        QCOMPARE(std::bit_cast<std::uint64_t>(r.members[i].outcome.y.max), std::bit_cast<std::uint64_t>(plain[i].y.max));
        QCOMPARE(std::bit_cast<std::uint64_t>(r.members[i].outcome.u.min), std::bit_cast<std::uint64_t>(plain[i].u.min));
    }
    QCOMPARE(r.neverReachSetpoint, std::size_t{0});
    spec.recruitment.thresholdPct = 30;
    const RobustnessResult withSpread = runRobustness(spec);
    QVERIFY2(withSpread.ok(), qPrintable(withSpread.error));
    for (std::size_t i = 0; i < r.members.size(); ++i) {
        QCOMPARE(withSpread.members[i].patient.beta, r.members[i].patient.beta);
        QCOMPARE(withSpread.members[i].patient.wnRadS, r.members[i].patient.wnRadS);
        QVERIFY(withSpread.members[i].inputMap);
        QCOMPARE_GE(withSpread.members[i].recruitment.thresholdUc, 4.0 * 0.7);
        QCOMPARE_LE(withSpread.members[i].recruitment.thresholdUc, 4.0 * 1.3);
        QCOMPARE(withSpread.members[i].recruitment.saturationUc, 16.0);
    }
}

void TestRobustness::higherThresholdIsAResidualDeadband()
{
    // Grid of 2 on the threshold alone (the muscle parameters at their nominal values): 3 and 5 uC around 4 uC.
    RobustnessSpec spec = robustnessAroundNominal(nominal(), 0, 0, 0);
    spec.sampling = FamilySampling::Grid;
    spec.gridPoints = 2;
    spec.recruitment.thresholdPct = 25;
    const RobustnessResult r = runRobustness(spec);
    QVERIFY2(r.ok(), qPrintable(r.error));
    QCOMPARE(r.members.size(), std::size_t{16}); // 2 x 2 x 2 copies of the nominal muscle, x 2 thresholds
    const FamilyMember &high = r.members[1];
    QCOMPARE(high.recruitment.thresholdUc, 5.0);
    QVERIFY(high.inputMap);
    QCOMPARE_LT(std::abs(high.inputMap->offsetV - 0.1 / 12.0), 1e-15); // 1 uC of 12: 1/12 of the 0.1 V
    QCOMPARE_LT(std::abs(high.inputMap->gain - 12.0 / 11.0), 1e-15);
    // The integrator crosses the deadband: at steady state u = d + r / (g beta), above the nominal r / beta.
    const LoopResult run = singleRun(spec.nominal, r.gains, high.inputMap);
    const LoopResult plain = singleRun(spec.nominal, r.gains, std::nullopt);
    const double uSteady = 0.1 / 12.0 + 1.0 / (30.5 * 12.0 / 11.0);
    QCOMPARE_LT(std::abs(run.trace.u.back() - uSteady), 1e-4);
    QCOMPARE_LT(std::abs(plain.trace.u.back() - 1.0 / 30.5), 1e-4);
    QCOMPARE_LT(std::abs(run.trace.y.back() - 1.0), 0.02);
    QVERIFY(high.reachesSetpoint);
    QVERIFY(high.outcome.metrics.settled);
    QCOMPARE(high.outcome.metrics.settlingTimeS, computeStepMetrics(run.trace.t, run.trace.y, 1.0,
                                                                     spec.nominal.simulation.metrics).settlingTimeS);
    const StudyResult nominalRun = runStudy(spec.nominal);
    qInfo("settling: nominal curve %g s, threshold 5 uC %g s, threshold 3 uC %g s", nominalRun.metrics.settlingTimeS,
          high.outcome.metrics.settlingTimeS, r.members[0].outcome.metrics.settlingTimeS);

    // The clinician's limit of 0.035 V holds the nominal patient's 1/30.5 = 0.0328 V, not the 0.0384 V the higher
    // threshold needs: that patient's force stops at 30.5 x 12/11 x (0.035 - 1/120) = 0.887 N, the lost force.
    spec.nominal.simulation.outputLimitV = 0.035;
    const RobustnessResult limited = runRobustness(spec);
    QVERIFY2(limited.ok(), qPrintable(limited.error));
    QVERIFY(limited.members[0].reachesSetpoint);
    QVERIFY(!limited.members[1].reachesSetpoint);
    QVERIFY(!limited.members[1].meetsSpec);
    QCOMPARE_LT(std::abs(limited.members[1].outcome.metrics.finalValue - 30.5 * 12.0 / 11.0 * (0.035 - 0.1 / 12.0)), 1e-3);
    QCOMPARE(limited.neverReachSetpoint, std::size_t{8});
    QCOMPARE(limited.shareMeetingSpec, 0.5);
}

void TestRobustness::slopeRatioIsAPlantGain()
{
    // Saturation 14 uC instead of 16 (threshold 4): the patient's slope is 12/10 = 1.2 times the nominal one, and
    // the map is u -> 1.2 u below the plateau: exactly the plant input gain 1.2 (bit for bit), and beta x 1.2.
    RobustnessSpec spec = robustnessAroundNominal(nominal(), 0, 0, 0);
    spec.nominal.simulation.setpoint = 0.5; // the command stays inside 0 .. 0.1 V / 1.2 ...
    spec.nominal.simulation.derivative = DerivativeOn::Measurement; // ... without the derivative kick
    spec.sampling = FamilySampling::Grid;
    spec.gridPoints = 2;
    spec.recruitment.saturationPct = 12.5;
    const RobustnessResult r = runRobustness(spec);
    QVERIFY2(r.ok(), qPrintable(r.error));
    const FamilyMember &steep = r.members[0];
    QCOMPARE(steep.recruitment.saturationUc, 14.0);
    QCOMPARE(steep.inputMap->gain, 1.2);
    QCOMPARE(steep.inputMap->offsetV, 0.0);
    QCOMPARE_GT(steep.outcome.u.min, 0.0);
    QCOMPARE_LT(steep.outcome.u.max, 0.1 / 1.2);
    const LoopResult gained = singleRun(spec.nominal, r.gains, std::nullopt, 30.5, {1.2});
    const StepMetrics m = computeStepMetrics(gained.trace.t, gained.trace.y, 0.5, spec.nominal.simulation.metrics);
    QCOMPARE(std::bit_cast<std::uint64_t>(steep.outcome.metrics.settlingTimeS), std::bit_cast<std::uint64_t>(m.settlingTimeS));
    QCOMPARE(std::bit_cast<std::uint64_t>(steep.outcome.y.max), std::bit_cast<std::uint64_t>(rangeOf(gained.trace.y).max));
    // The robustness run of beta x 1.2 (the same design): the same to rounding (another discretized plant)
    RobustnessSpec stiff = robustnessAroundNominal(spec.nominal, 0, 0, 0);
    stiff.beta = {30.5 * 1.2, 30.5 * 1.2};
    stiff.samples = 1;
    const RobustnessResult k = runRobustness(stiff);
    QVERIFY2(k.ok(), qPrintable(k.error));
    QCOMPARE_LT(std::abs(k.members[0].outcome.y.max - steep.outcome.y.max), 1e-12);
    QCOMPARE_LT(std::abs(k.members[0].outcome.metrics.overshootPct - steep.outcome.metrics.overshootPct), 1e-9);
    QCOMPARE_LT(std::abs(k.members[0].outcome.metrics.settlingTimeS - steep.outcome.metrics.settlingTimeS), 1.5e-3);
    // and it differs from the nominal curve's member (saturation 18 uC: slope 12/14)
    QVERIFY(r.members[1].outcome.y.max != steep.outcome.y.max);
}

void TestRobustness::lowPlateauNeverReachesTheSetpoint()
{
    // Plateau 3.05 N -/+ 70 %: 0.915 N cannot give the 1 N asked for, whatever the integrator does.
    RobustnessSpec spec = robustnessAroundNominal(nominal(), 0, 0, 0);
    spec.sampling = FamilySampling::Grid;
    spec.gridPoints = 2;
    spec.recruitment.plateauPct = 70;
    const RobustnessResult r = runRobustness(spec);
    QVERIFY2(r.ok(), qPrintable(r.error));
    std::size_t weak = 0;
    for (const FamilyMember &m : r.members) {
        const bool isWeak = m.recruitment.maxForceN < 1.0;
        weak += isWeak ? 1 : 0;
        QCOMPARE(m.reachesSetpoint, !isWeak);
        if (isWeak) // the plateau: 0.1 V x 0.3 x 30.5 = 0.915 N (and the muscle's overshoot of the step onto it)
            QCOMPARE_LT(std::abs(m.outcome.metrics.finalValue - 0.1 * 0.3 * 30.5), 1e-4);
    }
    QCOMPARE(weak, std::size_t{8});
    QCOMPARE(r.neverReachSetpoint, weak);
    QCOMPARE(r.shareMeetingSpec, 0.5);
    const auto it = std::find_if(r.verdict.begin(), r.verdict.end(),
                                 [](const Diagnostic &d) { return d.code == QLatin1String("family-never-reaches"); });
    QVERIFY(it != r.verdict.end());
    QVERIFY(it->message.contains(QLatin1String("8 of 16")));
}

void TestRobustness::recruitmentSpreadMembersMatchTheirSingleRun()
{
    // Monte Carlo over every spread: each member's outcome is its single run with its map, bit for bit.
    RobustnessSpec spec = robustnessAroundNominal(nominal(), 20, 20, 20);
    spec.samples = 19;
    spec.recruitment = {30, 15, 20};
    const RobustnessResult r = runRobustness(spec);
    QVERIFY2(r.ok(), qPrintable(r.error));
    std::atomic<bool> never{false};
    const RobustnessResult chunked = runRobustness(spec, &never);
    for (std::size_t i = 0; i < r.members.size(); ++i) {
        const FamilyMember &m = r.members[i];
        const Patient p = m.patient;
        const StudyResult st = runStudy(spec.nominal);
        LoopConfig cfg = loopConfigFor(spec.nominal, r.gains, st.timer.config ? st.timer.config->actualTsS : 0.0);
        cfg.plantInputMap = m.inputMap;
        const LoopResult alone = simulateLoop(*loopPlant(plantTransferFunction(p), cfg), cfg);
        const StepMetrics mt = computeStepMetrics(alone.trace.t, alone.trace.y, cfg.setpoint, spec.nominal.simulation.metrics);
        QCOMPARE(std::bit_cast<std::uint64_t>(m.outcome.metrics.settlingTimeS), std::bit_cast<std::uint64_t>(mt.settlingTimeS));
        QCOMPARE(std::bit_cast<std::uint64_t>(m.outcome.y.max), std::bit_cast<std::uint64_t>(rangeOf(alone.trace.y).max));
        QCOMPARE(std::bit_cast<std::uint64_t>(m.outcome.u.min), std::bit_cast<std::uint64_t>(rangeOf(alone.trace.u).min));
        QCOMPARE(std::bit_cast<std::uint64_t>(chunked.members[i].outcome.y.max), std::bit_cast<std::uint64_t>(m.outcome.y.max));
        QVERIFY(!alone.diverged);
    }
}

void TestRobustness::badRecruitmentSpreads()
{
    RobustnessSpec spec = robustnessAroundNominal(nominal(), 10, 10, 10);
    spec.samples = 4;
    spec.recruitment.thresholdPct = 100;
    QVERIFY(runRobustness(spec).error.contains(QLatin1String("recruitment")));
    spec.recruitment = {90, 90, 0}; // threshold 7.6 uC, saturation 1.6 uC on the grid's corner: crossed curves
    spec.sampling = FamilySampling::Grid;
    spec.gridPoints = 2;
    QVERIFY(runRobustness(spec).error.contains(QLatin1String("narrow")));
    spec.sampling = FamilySampling::MonteCarlo;
    spec.recruitment = {10, 0, 0};
    StimulationSettings sigmoid;
    sigmoid.recruitment.shape = RecruitmentCurve::Shape::Sigmoid;
    spec.nominal.stimulation = sigmoid;
    QVERIFY(runRobustness(spec).error.contains(QLatin1String("piecewise-linear")));
    spec.recruitment = {};
    QVERIFY(runRobustness(spec).ok()); // without a spread the curve's shape does not enter
}

QTEST_GUILESS_MAIN(TestRobustness)
#include "tst_robustness.moc"
