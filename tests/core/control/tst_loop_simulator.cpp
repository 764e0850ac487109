// SPDX-License-Identifier: GPL-3.0-or-later
// The digital loop on hand-computed sequences: PID law, derivative modes, float32, events, batch.
#include "core/control/loop_simulator.h"
#include "core/control/loop_lanes.h"
#include "core/control/discretize.h"
#include "core/eenm/eenm_study.h"

#include <QtTest>

#include <bit>
#include <cstdint>
#include <random>

using namespace rehab::control;

class TestLoopSimulator : public QObject {
    Q_OBJECT
private slots:
    void derivativeOnError();
    void derivativeOnMeasurement();
    void float32FollowsFirmwareOrder();
    void dacWrapIsReported();
    void saturationIsReported();
    void divergenceStops();
    void timerPeriodDiffersFromTs();
    void batchEqualsSingleRuns();
    void batchMatchesSingleRunsBitForBit_data();
    void batchMatchesSingleRunsBitForBit();
    void batchLaneKeepsEverySample();
    void everyLaneMatchesTheSingleRun_data();
    void everyLaneMatchesTheSingleRun();
    void laneKernelKeepsEverySampleOfEveryLane_data();
    void laneKernelKeepsEverySampleOfEveryLane();
    void invalidConfig();
    void antiWindupShortensRecovery();
    void fatigueNeedsMoreStimulus();
};

// x(k+1) = 0.5 x(k) + u(k), y = x
static StateSpace firstOrder(double a = 0.5, double b = 1.0)
{
    StateSpace ss;
    ss.a = Eigen::MatrixXd::Constant(1, 1, a);
    ss.b = Eigen::VectorXd::Constant(1, b);
    ss.c = Eigen::RowVectorXd::Constant(1, 1.0);
    ss.samplingTimeS = 0.1;
    return ss;
}

static LoopConfig baseConfig()
{
    LoopConfig c;
    c.samplingTimeS = 0.1;
    c.durationS = 0.2; // three samples
    c.gains = {0.2, 1.0, 0.01};
    return c;
}

void TestLoopSimulator::derivativeOnError()
{
    // k=0: e=1, D=0.1*(1-0)=0.1, I=0.1, P=0.2 -> u=0.4; x=0.4
    // k=1: e=0.6, D=0.1*(0.6-1)=-0.04, I=0.16, P=0.12 -> u=0.24; x=0.44
    // k=2: e=0.56, D=-0.004, I=0.216, P=0.112 -> u=0.324
    const LoopResult r = simulateLoop(firstOrder(), baseConfig());
    QCOMPARE(r.trace.t.size(), std::size_t{3});
    const double y[] = {0.0, 0.4, 0.44};
    const double u[] = {0.4, 0.24, 0.324};
    for (int k = 0; k < 3; ++k) {
        QCOMPARE_LT(std::abs(r.trace.y[k] - y[k]), 1e-15);
        QCOMPARE_LT(std::abs(r.trace.u[k] - u[k]), 1e-15);
        QCOMPARE_LT(std::abs(r.trace.e[k] - (1.0 - y[k])), 1e-15);
        QCOMPARE(r.trace.r[k], 1.0);
    }
    QCOMPARE(r.trace.t[2], 0.2);
    QVERIFY(r.events.empty());
}

void TestLoopSimulator::derivativeOnMeasurement()
{
    // k=0: D=0.1*(0-0)=0 -> u=0.3; x=0.3.  k=1: e=0.7, D=0.1*(0-0.3)=-0.03, I=0.17, P=0.14 -> u=0.28
    LoopConfig c = baseConfig();
    c.derivative = DerivativeOn::Measurement;
    const LoopResult r = simulateLoop(firstOrder(), c);
    QCOMPARE_LT(std::abs(r.trace.u[0] - 0.3), 1e-15);
    QCOMPARE_LT(std::abs(r.trace.y[1] - 0.3), 1e-15);
    QCOMPARE_LT(std::abs(r.trace.u[1] - 0.28), 1e-15);
}

void TestLoopSimulator::float32FollowsFirmwareOrder()
{
    // A plant that never moves (b = 0): e = 1 every sample, so the law is easy to follow by hand in float.
    LoopConfig c = baseConfig();
    c.samplingTimeS = 0.01;
    c.plantPeriodS = 0.01;
    c.durationS = 0.05;
    c.gains = {0.1, 0.3, 0.7};
    c.arithmetic = Arithmetic::Float32;
    const LoopResult r = simulateLoop(firstOrder(0.5, 0.0), c);
    float integral = 0.0f;
    float errorPrev = 0.0f;
    for (std::size_t k = 0; k < r.trace.u.size(); ++k) {
        const float e = 1.0f - 0.0f;
        const float d = (0.7f / 0.01f) * (e - errorPrev);
        integral = integral + 0.3f * e * 0.01f;
        const float p = 0.1f * e;
        const float u = p + integral + d;
        errorPrev = e;
        QCOMPARE(r.trace.u[k], static_cast<double>(u));
    }
    // The same run in double differs (0.1 and 0.3 are not floats).
    c.arithmetic = Arithmetic::Double;
    const LoopResult rd = simulateLoop(firstOrder(0.5, 0.0), c);
    QVERIFY(rd.trace.u[3] != r.trace.u[3]);
    QCOMPARE_LT(std::abs(rd.trace.u[3] - r.trace.u[3]), 1e-6);
}

void TestLoopSimulator::dacWrapIsReported()
{
    // u(0) = 0.4 V asked of a firmware D/A that spans -0.1 .. 0.1 V: the code wraps.
    LoopConfig c = baseConfig();
    c.dac = rehab::eenm::firmwareDac();
    const LoopResult r = simulateLoop(firstOrder(), c);
    QVERIFY(!r.events.empty());
    const LoopEvent &e = r.events.front();
    QCOMPARE(e.kind, LoopEvent::Kind::DacWrap);
    QCOMPARE(e.startS, 0.0);
    QCOMPARE_LT(std::abs(r.trace.u[0] - 0.4), 1e-12);
    QVERIFY(e.worstValue >= 0.4); // the wrapped output never lifts the plant: u keeps growing
    // trunc(0.4 * 5120) + 511 = 2559 -> 2559 mod 1024 = 511 -> -0.1 + 511 * 0.2/1024
    QCOMPARE(r.trace.uApplied[0], -0.1 + 511 * 0.2 / 1024);
    QCOMPARE(eventKindKey(e.kind), QStringLiteral("dac-wrap"));
}

void TestLoopSimulator::saturationIsReported()
{
    LoopConfig c = baseConfig();
    c.actuatorMaxV = 0.25;
    c.durationS = 1.0;
    const LoopResult r = simulateLoop(firstOrder(), c);
    QVERIFY(!r.events.empty());
    QCOMPARE(r.events.front().kind, LoopEvent::Kind::ActuatorSaturation);
    QCOMPARE(r.trace.uApplied[0], 0.25);
    QCOMPARE_LT(std::abs(r.trace.y[1] - 0.25), 1e-15);
    for (double v : r.trace.uApplied)
        QVERIFY(v <= 0.25);
}

void TestLoopSimulator::divergenceStops()
{
    LoopConfig c = baseConfig();
    c.gains = {-5.0, 0.0, 0.0};
    c.durationS = 100.0;
    const LoopResult r = simulateLoop(firstOrder(1.2), c);
    QVERIFY(r.diverged);
    QVERIFY(r.trace.t.size() < c.sampleCount());
    for (double y : r.trace.y)
        QVERIFY(std::isfinite(y));
}

void TestLoopSimulator::timerPeriodDiffersFromTs()
{
    LoopConfig c = baseConfig();
    c.plantPeriodS = 0.125;
    c.durationS = 1.0;
    QCOMPARE(c.sampleCount(), std::size_t{9});
    const LoopResult r = simulateLoop(firstOrder(), c);
    QCOMPARE(r.trace.t.back(), 1.0);
}

void TestLoopSimulator::batchEqualsSingleRuns()
{
    const rehab::eenm::Patient p = *rehab::eenm::presetPatient(QStringLiteral("p2"));
    std::vector<StateSpace> plants;
    for (int i = 0; i < 7; ++i) {
        rehab::eenm::Patient q = p;
        q.beta *= 0.8 + 0.05 * i;
        plants.push_back(c2dZoh(*realize(rehab::eenm::plantTransferFunction(q)), 1e-3));
    }
    LoopConfig c;
    c.gains = {4e-3, 4e-2, 2e-4};
    c.durationS = 5.0;
    c.derivative = DerivativeOn::Measurement;
    c.arithmetic = Arithmetic::Float32;
    c.adc = rehab::eenm::firmwareAdc();
    c.dac = rehab::eenm::firmwareDac();
    const auto batch = simulateBatch(plants, c, {}, 2);
    QCOMPARE(batch.size(), plants.size());
    for (std::size_t i = 0; i < plants.size(); ++i) {
        const LoopResult single = simulateLoop(plants[i], c);
        const StepMetrics m = computeStepMetrics(single.trace.t, single.trace.y, 1.0);
        QCOMPARE(batch[i].metrics.settlingTimeS, m.settlingTimeS);
        QCOMPARE(batch[i].metrics.peak, m.peak);
        QCOMPARE(batch[i].u.max, rangeOf(single.trace.u).max);
        QVERIFY(!batch[i].diverged);
    }
}

static bool sameBits(double a, double b)
{
    return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

/// Random muscles around p2, with a third-order plant in the middle so the batch's groups of equal order break.
static std::vector<StateSpace> randomFamily(int count, unsigned seed)
{
    const rehab::eenm::Patient p = *rehab::eenm::presetPatient(QStringLiteral("p2"));
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> gain(0.3, 3.0), spread(0.5, 1.5);
    std::vector<StateSpace> plants;
    for (int i = 0; i < count; ++i) {
        rehab::eenm::Patient q = p;
        q.beta *= gain(rng);
        q.xi *= spread(rng);
        q.wnRadS *= spread(rng);
        TransferFunction tf = rehab::eenm::plantTransferFunction(q);
        if (i == count / 2)
            tf.den = tf.den * Polynomial::fromAscending({1.0, 0.02}); // a pole at -50 rad/s
        plants.push_back(c2dZoh(*realize(tf), 1e-3));
    }
    return plants;
}

static LoopConfig firmwareLike()
{
    LoopConfig c;
    c.gains = {4e-3, 4e-2, 2e-4};
    c.durationS = 2.0;
    c.derivative = DerivativeOn::Measurement;
    c.arithmetic = Arithmetic::Float32;
    c.adc = rehab::eenm::firmwareAdc();
    c.dac = rehab::eenm::firmwareDac();
    return c;
}

/// Runs `plants` in a batch and each alone; every outcome (metrics, ranges, event counts) must be the single run's bit
/// for bit, and the envelope that of the single traces. Counts the plants that diverged, wrapped, saturated.
/// With `maps`, plant i receives maps[i] of its applied voltage: alone, as the config's plantInputMap.
static void compareBatchWithSingleRuns(const std::vector<StateSpace> &plants, const LoopConfig &c,
                                       const StepMetricsSpec &spec, unsigned threads, int &diverged, int &wrapping,
                                       int &saturating, const std::vector<PlantInputMap> &maps = {})
{
    LoopEnvelope envelope;
    const auto batch = maps.empty() ? simulateBatch(plants, c, spec, threads, &envelope)
                                    : simulateBatch(plants, maps, c, spec, threads, &envelope);
    QCOMPARE(batch.size(), plants.size());

    const std::size_t n = c.sampleCount();
    std::vector<double> yMin(n, HUGE_VAL), yMax(n, -HUGE_VAL), uMin(n, HUGE_VAL), uMax(n, -HUGE_VAL);
    for (std::size_t i = 0; i < plants.size(); ++i) {
        LoopConfig alone = c;
        if (!maps.empty())
            alone.plantInputMap = maps[i];
        const LoopResult single = simulateLoop(plants[i], alone);
        const StepMetrics m = computeStepMetrics(single.trace.t, single.trace.y, c.setpoint, spec);
        const BatchOutcome &b = batch[i];
        const QByteArray where = QByteArray::number(qulonglong(i));
        QVERIFY2(b.diverged == single.diverged, where);
        QVERIFY2(sameBits(b.metrics.riseTimeS, m.riseTimeS), where);
        QVERIFY2(sameBits(b.metrics.settlingTimeS, m.settlingTimeS), where);
        QVERIFY2(sameBits(b.metrics.overshootPct, m.overshootPct), where);
        QVERIFY2(sameBits(b.metrics.peak, m.peak), where);
        QVERIFY2(sameBits(b.metrics.peakTimeS, m.peakTimeS), where);
        QVERIFY2(sameBits(b.metrics.steadyStateError, m.steadyStateError), where);
        QVERIFY2(sameBits(b.metrics.finalValue, m.finalValue), where);
        QVERIFY2(b.metrics.settled == m.settled, where);
        const Range y = rangeOf(single.trace.y), u = rangeOf(single.trace.u);
        QVERIFY2(sameBits(b.y.min, y.min) && sameBits(b.y.max, y.max), where);
        QVERIFY2(sameBits(b.u.min, u.min) && sameBits(b.u.max, u.max), where);
        std::size_t wrap = 0, saturation = 0;
        for (const LoopEvent &e : single.events) {
            if (e.kind == LoopEvent::Kind::DacWrap)
                wrap += e.samples;
            else if (e.kind == LoopEvent::Kind::ActuatorSaturation || e.kind == LoopEvent::Kind::DacClamp)
                saturation += e.samples;
        }
        QVERIFY2(b.dacWrapSamples == wrap, where);
        QVERIFY2(b.saturationSamples == saturation, where);
        diverged += single.diverged ? 1 : 0;
        wrapping += wrap > 0 ? 1 : 0;
        saturating += saturation > 0 ? 1 : 0;
        if (!single.diverged) {
            for (std::size_t k = 0; k < n; ++k) {
                yMin[k] = std::min(yMin[k], single.trace.y[k]);
                yMax[k] = std::max(yMax[k], single.trace.y[k]);
                uMin[k] = std::min(uMin[k], single.trace.u[k]);
                uMax[k] = std::max(uMax[k], single.trace.u[k]);
            }
        }
    }
    QCOMPARE(envelope.t.size(), n);
    for (std::size_t k = 0; k < n; ++k) {
        QVERIFY2(envelope.yMin[k] == yMin[k] && envelope.yMax[k] == yMax[k], QByteArray::number(qulonglong(k)));
        QVERIFY2(envelope.uMin[k] == uMin[k] && envelope.uMax[k] == uMax[k], QByteArray::number(qulonglong(k)));
    }
}

void TestLoopSimulator::batchMatchesSingleRunsBitForBit_data()
{
    QTest::addColumn<int>("variant");
    QTest::newRow("firmware preset, D/A wraps") << 0;
    QTest::newRow("firmware preset, actuator limit") << 1;
    QTest::newRow("double, no converters, some unstable") << 2;
    QTest::newRow("output limit, back-calculation, profiles") << 3;
    QTest::newRow("clamping converters, rounding to nearest") << 4;
}

void TestLoopSimulator::batchMatchesSingleRunsBitForBit()
{
    // The batch runs plants side by side and keeps only y and u; each plant's outcome must be exactly what
    // simulateLoop() gives it alone: every metric, range and event count, bit for bit, and the envelope.
    QFETCH(int, variant);
    const std::vector<StateSpace> plants = randomFamily(301, 7u + unsigned(variant));
    LoopConfig c = firmwareLike();
    c.gains = {2e-2, 0.3, 1e-3}; // strong enough that part of the family wraps the D/A
    if (variant == 1)
        c.actuatorMaxV = 0.05;
    if (variant == 2) {
        c = LoopConfig{};
        c.durationS = 2.0;
        c.gains = {0.5, 0.5, 0.1}; // the derivative kick makes the most sensitive plants diverge
    }
    if (variant == 3) {
        c.gains = {4e-3, 4e-2, 2e-4};
        c.dac.enabled = false;
        c.outputLimitMaxV = 0.03;
        c.outputLimitMinV = 0.0;
        c.antiWindup = AntiWindup::BackCalculation;
        c.setpointProfile = {1.0, 1.0, 1.0, 0.5};
        c.setpointProfile.resize(1200, 1.2);
        for (std::size_t k = 0; k < c.sampleCount(); ++k)
            c.plantInputGain.push_back(1.0 - 0.2 * double(k) / double(c.sampleCount()));
    }
    if (variant == 4) {
        c.adc.rounding = Rounding::Nearest;
        c.dac.rounding = Rounding::Nearest;
        c.dac.overflow = Overflow::Clamp;
        c.derivative = DerivativeOn::Error;
    }
    const StepMetricsSpec spec{0.05, 0.1, 0.9};
    int diverged = 0, wrapping = 0, saturating = 0;
    compareBatchWithSingleRuns(plants, c, spec, 2, diverged, wrapping, saturating);
    if (QTest::currentTestFailed())
        return;
    qInfo("%d plants: %d diverged, %d wrap the D/A, %d saturate", int(plants.size()), diverged, wrapping, saturating);
    // the family exercises what the variant is about
    if (variant == 0)
        QVERIFY(wrapping > 0 && wrapping < int(plants.size()));
    if (variant == 1 || variant == 4)
        QVERIFY(saturating > 0);
    if (variant == 2)
        QVERIFY(diverged > 0 && diverged < int(plants.size()));
}

void TestLoopSimulator::everyLaneMatchesTheSingleRun_data()
{
    QTest::addColumn<int>("variant");
    QTest::addColumn<int>("plants");
    const char *names[] = {
        "firmware preset (float, A/D, D/A wraps)",
        "float, output limit, conditional integration",
        "float, output limit, back-calculation, exponential fatigue, setpoint steps",
        "float, linear fatigue, actuator saturation",
        "double, no converters, some diverge",
        "double, clamping converters to nearest, output limit, conditional integration",
        "float, 12-bit A/D and 8-bit D/A to nearest, clamped, derivative on error",
        "firmware preset, computation delay (third-order plants)",
        "float, 31-bit D/A (codes beyond the 32-bit lanes)",
        "firmware preset, a recruitment mismatch map per plant (deadband, gain, plateau)",
        "double, no converters, the config's map for every plant",
    };
    for (int variant = 0; variant < int(std::size(names)); ++variant)
        for (int plants : {1, 7, 8, 9, 17})
            QTest::addRow("%s, %d plants", names[variant], plants) << variant << plants;
}

/// The configuration and the random plants of row `variant` of the lane tests (see everyLaneMatchesTheSingleRun_data).
static void laneVariant(int variant, int plants, LoopConfig &c, std::vector<StateSpace> &family,
                        std::vector<PlantInputMap> &maps)
{
    maps.clear();
    c = firmwareLike();
    c.gains = {0.12, 0.3, 1e-3}; // Kp e(0) beyond the D/A's 0.1 V: the first samples wrap
    family = randomFamily(plants, 100u * unsigned(variant) + unsigned(plants));
    const std::size_t n = c.sampleCount();
    const auto fatigue = [&](bool exponential) {
        for (std::size_t k = 0; k < n; ++k) {
            const double t = double(k) * 1e-3;
            c.plantInputGain.push_back(exponential ? 0.6 + 0.4 * std::exp(-t / 0.7) : 1.0 - 0.4 * std::min(1.0, t / 1.5));
        }
    };
    switch (variant) {
    case 1:
        c.gains = {4e-3, 4e-2, 2e-4};
        c.outputLimitMinV = 0.0;
        c.outputLimitMaxV = 0.02;
        c.antiWindup = AntiWindup::ConditionalIntegration;
        break;
    case 2:
        c.gains = {4e-3, 4e-2, 2e-4};
        c.outputLimitMinV = -0.01;
        c.outputLimitMaxV = 0.025;
        c.antiWindup = AntiWindup::BackCalculation;
        fatigue(true);
        c.setpointProfile.assign(n, 1.0);
        for (std::size_t k = n / 3; k < n; ++k)
            c.setpointProfile[k] = k < 2 * n / 3 ? 0.4 : 1.3;
        break;
    case 3:
        c.gains = {4e-3, 4e-2, 2e-4};
        c.actuatorMinV = -0.02;
        c.actuatorMaxV = 0.03;
        fatigue(false);
        break;
    case 4:
        c = LoopConfig{};
        c.durationS = 2.0;
        c.gains = {0.5, 0.5, 0.1};
        family.front().b *= 1000.0; // a muscle a thousand times as strong: the loop diverges
        break;
    case 5:
        c.arithmetic = Arithmetic::Double;
        c.adc.rounding = Rounding::Nearest;
        c.dac.rounding = Rounding::Nearest;
        c.dac.overflow = Overflow::Clamp;
        c.adc.overflow = Overflow::Clamp;
        c.outputLimitMaxV = 0.15; // beyond the D/A's 0.1 V: the converter clamps first
        c.antiWindup = AntiWindup::ConditionalIntegration;
        break;
    case 6:
        c.derivative = DerivativeOn::Error;
        c.adc.bits = 12;
        c.adc.rounding = Rounding::Nearest;
        c.dac.bits = 8;
        c.dac.codeOffset = 127;
        c.dac.rounding = Rounding::Nearest;
        c.dac.overflow = Overflow::Clamp;
        break;
    case 7: {
        c.computationDelayS = 0.37e-3;
        family.clear();
        const rehab::eenm::Patient p = *rehab::eenm::presetPatient(QStringLiteral("avg"));
        std::mt19937 rng{static_cast<unsigned>(plants)};
        std::uniform_real_distribution<double> spread(0.5, 2.0);
        for (int i = 0; i < plants; ++i) {
            rehab::eenm::Patient q = p;
            q.beta *= spread(rng);
            q.xi *= spread(rng);
            q.wnRadS *= spread(rng);
            family.push_back(*loopPlant(rehab::eenm::plantTransferFunction(q), c));
        }
        Q_ASSERT(family.front().order() == 3);
        break;
    }
    case 8:
        c.dac.bits = 31;
        c.dac.lowV = -0.1;
        c.dac.highV = 0.1;
        c.dac.codeOffset = 1 << 30;
        break;
    case 9: { // every plant its own map: deadbands both ways, gain errors, plateaus below and above the D/A's top
        c.gains = {4e-3, 4e-2, 2e-4};
        std::mt19937 rng{static_cast<unsigned>(plants) + 9u};
        std::uniform_real_distribution<double> gain(0.6, 1.5), offset(-0.01, 0.03), top(0.03, 0.12);
        for (int i = 0; i < plants; ++i)
            maps.push_back({gain(rng), offset(rng), 0.1, top(rng)});
        break;
    }
    case 10:
        c = LoopConfig{};
        c.durationS = 2.0;
        c.gains = {4e-3, 4e-2, 2e-4};
        c.plantInputMap = PlantInputMap{1.2, 0.004, 0.05, 0.05};
        break;
    default: break;
    }
}

void TestLoopSimulator::everyLaneMatchesTheSingleRun()
{
    // The batch's SIMD lanes (eight plants a kernel call, groups padded) against the single simulation, bit for bit,
    // for every preset, anti-windup mode, limit, wrap and fatigue profile, and batch sizes around the lane width.
    QFETCH(int, variant);
    QFETCH(int, plants);
    LoopConfig c;
    std::vector<StateSpace> family;
    std::vector<PlantInputMap> maps;
    laneVariant(variant, plants, c, family, maps);
    if (variant == 7)
        QCOMPARE(family.front().order(), 3);
    QVERIFY(!validateLoopConfig(c));
    int diverged = 0, wrapping = 0, saturating = 0;
    compareBatchWithSingleRuns(family, c, {0.02, 0.1, 0.9}, unsigned(plants % 2 + 1), diverged, wrapping, saturating,
                               maps);
    if (QTest::currentTestFailed())
        return;
    if (variant == 9 || variant == 10) { // the maps change the runs: without them no plant runs the same
        LoopConfig plain = c;
        plain.plantInputMap.reset();
        const auto mapped = maps.empty() ? simulateBatch(family, c, {0.02, 0.1, 0.9}, 1)
                                         : simulateBatch(family, maps, c, {0.02, 0.1, 0.9}, 1);
        const auto without = simulateBatch(family, plain, {0.02, 0.1, 0.9}, 1);
        for (std::size_t i = 0; i < family.size(); ++i)
            QVERIFY(!sameBits(mapped[i].y.max, without[i].y.max));
    }
    if (variant == 0 || variant == 7)
        QVERIFY(wrapping > 0);
    if (plants == 17 && (variant == 3 || variant == 5 || variant == 6))
        QVERIFY(saturating > 0);
    if (plants >= 7 && variant == 4)
        QVERIFY(diverged > 0 && diverged < plants);
}

void TestLoopSimulator::laneKernelKeepsEverySampleOfEveryLane_data()
{
    everyLaneMatchesTheSingleRun_data();
}

void TestLoopSimulator::laneKernelKeepsEverySampleOfEveryLane()
{
    // The kernel itself, eight plants a call (a family of fewer padded with its last plant): y and u of every lane at
    // every sample, where it diverged, and its event counts, against the single simulation's trace and events.
    QFETCH(int, variant);
    QFETCH(int, plants);
    LoopConfig c;
    std::vector<StateSpace> family;
    std::vector<PlantInputMap> maps;
    laneVariant(variant, plants, c, family, maps);
    const std::size_t n = c.sampleCount();
    rehab::control::detail::LaneBlock block;
    rehab::control::detail::LaneOutput out;
    for (std::size_t first = 0; first < family.size(); first += rehab::control::detail::LaneCount) {
        const std::size_t group = std::min<std::size_t>(rehab::control::detail::LaneCount, family.size() - first);
        if (std::any_of(family.begin() + long(first), family.begin() + long(first + group),
                        [&](const StateSpace &p) { return p.order() != family[first].order(); }))
            continue; // the kernel takes plants of one order (the batch splits its groups there)
        block.mapped = false;
        for (int l = 0; l < rehab::control::detail::LaneCount; ++l) {
            block.set(l, family[first + std::min<std::size_t>(std::size_t(l), group - 1)]);
            if (!maps.empty())
                block.setMap(l, maps[first + std::min<std::size_t>(std::size_t(l), group - 1)]);
        }
        // both builds of the kernel: the AVX2 one (where the processor has it) and the baseline x86-64 one
        rehab::control::detail::LaneOutput baseline;
        rehab::control::detail::runLaneBlock(block, c, baseline, rehab::control::detail::LaneKernel::Baseline);
        rehab::control::detail::runLaneBlock(block, c, out);
        QVERIFY(baseline.end == out.end && baseline.dacWrap == out.dacWrap && baseline.saturation == out.saturation);
        for (int l = 0; l < rehab::control::detail::LaneCount; ++l)
            for (std::size_t k = 0; k < out.end[std::size_t(l)]; ++k)
                if (!sameBits(baseline.yOf(l)[k], out.yOf(l)[k]) || !sameBits(baseline.uOf(l)[k], out.uOf(l)[k]))
                    QFAIL(qPrintable(QStringLiteral("the baseline kernel differs: lane %1, sample %2").arg(l).arg(k)));
        for (std::size_t l = 0; l < std::size_t(rehab::control::detail::LaneCount); ++l) {
            LoopConfig alone = c;
            if (!maps.empty())
                alone.plantInputMap = maps[first + std::min(l, group - 1)];
            const LoopResult single = simulateLoop(family[first + std::min(l, group - 1)], alone);
            const QByteArray where = QByteArray::number(qulonglong(first + l));
            QCOMPARE(out.end[l], single.diverged ? single.samples : n);
            for (std::size_t k = 0; k < out.end[l]; ++k) {
                if (!sameBits(out.yOf(int(l))[k], single.trace.y[k])
                    || !sameBits(out.uOf(int(l))[k], single.trace.u[k]))
                    QFAIL(qPrintable(QStringLiteral("plant %1, sample %2: y %3 u %4, alone y %5 u %6")
                                         .arg(QString::fromLatin1(where)).arg(k)
                                         .arg(out.yOf(int(l))[k], 0, 'g', 17)
                                         .arg(out.uOf(int(l))[k], 0, 'g', 17)
                                         .arg(single.trace.y[k], 0, 'g', 17).arg(single.trace.u[k], 0, 'g', 17)));
            }
            std::size_t wrap = 0, saturation = 0;
            for (const LoopEvent &e : single.events) {
                if (e.kind == LoopEvent::Kind::DacWrap)
                    wrap += e.samples;
                else if (e.kind == LoopEvent::Kind::ActuatorSaturation || e.kind == LoopEvent::Kind::DacClamp)
                    saturation += e.samples;
            }
            QVERIFY2(out.dacWrap[l] == wrap, where);
            QVERIFY2(out.saturation[l] == saturation, where);
        }
    }
}

void TestLoopSimulator::batchLaneKeepsEverySample()
{
    // Four copies of one plant side by side: the envelope is that plant's trace, sample by sample, bit for bit.
    const std::vector<StateSpace> family = randomFamily(12, 3u);
    LoopConfig c = firmwareLike();
    c.gains = {2e-2, 0.3, 1e-3};
    for (const StateSpace &plant : family) {
        const LoopResult single = simulateLoop(plant, c);
        QVERIFY(!single.diverged);
        LoopEnvelope e;
        simulateBatch(std::vector<StateSpace>(4, plant), c, {}, 1, &e);
        QCOMPARE(e.yMin.size(), single.trace.y.size());
        for (std::size_t k = 0; k < single.trace.y.size(); ++k) {
            QVERIFY(sameBits(e.yMin[k], single.trace.y[k]) && sameBits(e.yMax[k], single.trace.y[k]));
            QVERIFY(sameBits(e.uMin[k], single.trace.u[k]) && sameBits(e.uMax[k], single.trace.u[k]));
            QVERIFY(sameBits(e.t[k], single.trace.t[k]));
        }
    }
}

void TestLoopSimulator::invalidConfig()
{
    {
        LoopConfig mapped = baseConfig();
        mapped.plantInputMap = PlantInputMap{std::nan(""), 0.0, 1.0, 1.0};
        QVERIFY(validateLoopConfig(mapped));
        mapped.plantInputMap = PlantInputMap{1.0, 0.0, 0.0, 1.0};
        QVERIFY(validateLoopConfig(mapped));
        mapped.plantInputMap = PlantInputMap{1.2, -0.1, 1.0, 1.0};
        QVERIFY(!validateLoopConfig(mapped));
        // a batch whose maps do not match its plants runs none of them
        const auto none = simulateBatch({firstOrder(), firstOrder()}, {PlantInputMap{}}, baseConfig(), {});
        QVERIFY(none.size() == 2 && none[0].diverged && none[1].diverged);
    }
    LoopConfig c = baseConfig();
    c.samplingTimeS = 0.0;
    QVERIFY(validateLoopConfig(c));
    QVERIFY(simulateLoop(firstOrder(), c).diverged);
    c = baseConfig();
    c.gains.kp = std::nan("");
    QVERIFY(validateLoopConfig(c)->contains(QLatin1String("gains")));
    c = baseConfig();
    c.dac = rehab::eenm::firmwareDac();
    c.dac.highV = -1.0;
    QVERIFY(validateLoopConfig(c)->contains(QLatin1String("D/A")));
    QVERIFY(!validateLoopConfig(baseConfig()));
}

// Time from the setpoint drop at `dropS` until y stays within 2 % of the new setpoint.
static double recoveryTime(const LoopTrace &tr, double dropS, double target)
{
    double last = dropS;
    for (std::size_t k = 0; k < tr.t.size(); ++k)
        if (tr.t[k] >= dropS && std::abs(tr.y[k] - target) > 0.02 * target)
            last = tr.t[k];
    return last - dropS;
}

void TestLoopSimulator::antiWindupShortensRecovery()
{
    // The average patient needs 1/30.5 = 0.0328 V for a force of 1; the clinician allows 0.02 V. After 4 s the
    // setpoint drops to 0.4 (0.0131 V): a wound-up integrator keeps the stimulus at the limit far longer.
    const StateSpace plant = c2dZoh(*realize(rehab::eenm::plantTransferFunction(*rehab::eenm::presetPatient(QStringLiteral("avg")))), 1e-3);
    LoopConfig c;
    c.gains = {4.7604e-3, 5.0196e-2, 2.3968e-4};
    c.durationS = 12.0;
    c.outputLimitMaxV = 0.02;
    c.outputLimitMinV = 0.0;
    c.setpointProfile.assign(c.sampleCount(), 1.0);
    std::fill(c.setpointProfile.begin() + 4000, c.setpointProfile.end(), 0.4);
    double recovery[3];
    const AntiWindup modes[] = {AntiWindup::None, AntiWindup::ConditionalIntegration, AntiWindup::BackCalculation};
    for (int i = 0; i < 3; ++i) {
        c.antiWindup = modes[i];
        const LoopResult r = simulateLoop(plant, c);
        QVERIFY(!r.diverged);
        QVERIFY(!r.events.empty());
        QCOMPARE(r.events.front().kind, LoopEvent::Kind::OutputLimit);
        for (double u : r.trace.u)
            QVERIFY(u <= 0.02 && u >= 0.0);
        QCOMPARE(r.trace.r[3999], 1.0);
        QCOMPARE(r.trace.r[4000], 0.4);
        recovery[i] = recoveryTime(r.trace, 4.0, 0.4);
    }
    qInfo("recovery after the drop: none %.3f s, conditional %.3f s, back-calculation %.3f s", recovery[0], recovery[1],
          recovery[2]);
    QCOMPARE_GT(recovery[0], 2.0 * recovery[1]);
    QCOMPARE_GT(recovery[0], 2.0 * recovery[2]);
}

void TestLoopSimulator::fatigueNeedsMoreStimulus()
{
    // The muscle's gain falls linearly to 60 % over 20 s, then holds: during the fall the integrator lags the
    // ramp (a type-1 loop against a ramp disturbance), afterwards it restores the force with 1/0.6 the stimulus.
    const StateSpace plant = c2dZoh(*realize(rehab::eenm::plantTransferFunction(*rehab::eenm::presetPatient(QStringLiteral("avg")))), 1e-3);
    LoopConfig c;
    c.gains = {4.7604e-3, 5.0196e-2, 2.3968e-4};
    c.durationS = 40.0;
    const std::size_t n = c.sampleCount();
    for (std::size_t k = 0; k < n; ++k)
        c.plantInputGain.push_back(std::max(0.6, 1.0 - 0.4 * double(k) / 20000.0));
    const LoopResult r = simulateLoop(plant, c);
    QCOMPARE_GT(1.0 - r.trace.y[19999], 0.015); // lagging the fatigue
    QCOMPARE_LT(std::abs(r.trace.y.back() - 1.0), 0.005);
    QCOMPARE_LT(std::abs(r.trace.u.back() - 1.0 / (30.5 * 0.6)), 1e-3);
}

QTEST_GUILESS_MAIN(TestLoopSimulator)
#include "tst_loop_simulator.moc"
