// SPDX-License-Identifier: GPL-3.0-or-later
// Robustness over a family of patients against direct simulation; reproducibility; the fatigue scenario.
#include "core/control/discretize.h"
#include "core/eenm/robustness.h"

#include <QtTest>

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

QTEST_GUILESS_MAIN(TestRobustness)
#include "tst_robustness.moc"
