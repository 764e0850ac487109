// SPDX-License-Identifier: GPL-3.0-or-later
// Tests of the hPa sip-and-puff decoder on noisy pressure recordings: tremor, drift, sub-threshold and hard puffs, dips.
#include "core/wheelchair/sip_puff_hpa.h"

#include <QtTest>

#include <cmath>
#include <numbers>
#include <random>

using namespace rehab::wheelchair;

namespace {
struct HpaPulse {
    double startS;
    double durationS;          ///< from the start of the rise to the start of the fall
    double amplitudeHpa;       ///< signed: puff > 0, sip < 0
    double dipAtS = -1.0;      ///< a 30 ms dip to 0 hPa at this time (shorter than the 50 ms minimum gap)
};

struct HpaRecording {
    std::vector<double> t, p;
};

/// 100 Hz samples in hPa, 40 ms edges; on every pulse a tremor (a 5-8 Hz oscillation of tremorFraction * |amplitude|,
/// its frequency and phase drawn per pulse), everywhere Gaussian noise and a linear baseline ramp of driftHpa.
HpaRecording synthesizeHpa(const std::vector<HpaPulse> &pulses, double durationS, double noiseHpa, double tremorFraction,
                     double driftHpa, unsigned seed)
{
    std::mt19937 rng(seed);
    std::normal_distribution<double> noise(0.0, 1.0);
    std::uniform_real_distribution<double> freq(5.0, 8.0), phase(0.0, 2.0 * std::numbers::pi);
    std::vector<std::pair<double, double>> tremor;
    for (std::size_t i = 0; i < pulses.size(); ++i)
        tremor.emplace_back(freq(rng), phase(rng));
    HpaRecording r;
    const double ts = 0.01, edge = 0.04;
    for (int k = 0; k * ts <= durationS + 1e-9; ++k) {
        const double t = k * ts;
        double x = driftHpa * t / durationS + noiseHpa * noise(rng);
        for (std::size_t i = 0; i < pulses.size(); ++i) {
            const HpaPulse &p = pulses[i];
            const double u = t - p.startS;
            double shape = 0.0;
            if (u >= 0.0 && u < edge)
                shape = u / edge;
            else if (u >= edge && u < p.durationS)
                shape = 1.0;
            else if (u >= p.durationS && u < p.durationS + edge)
                shape = 1.0 - (u - p.durationS) / edge;
            if (p.dipAtS >= 0.0 && t >= p.dipAtS && t < p.dipAtS + 0.03)
                shape = 0.0;
            const double wobble = tremorFraction * std::sin(2.0 * std::numbers::pi * tremor[i].first * t + tremor[i].second);
            x += p.amplitudeHpa * shape * (1.0 + wobble);
        }
        r.t.push_back(t);
        r.p.push_back(x);
    }
    return r;
}

/// On the default +/-20 hPa sensor: soft 4 hPa, deadband 1 hPa; the hard level is set by the tests (14 hPa: the
/// hard pulses' 18 hPa stays above it with a tremor of up to 20 %).
const std::vector<HpaPulse> HpaScript{
    {1.0, 1.0, 10.0},          // forward
    {4.0, 1.0, -9.0},          // left
    {7.0, 0.5, 11.0},          // stop
    {9.0, 1.5, -10.0},         // right
    {12.0, 1.5, 9.0, 12.7},    // backward, a 30 ms dip inside
    {15.0, 1.0, 2.0},          // sub-threshold puff (at most 2.4 hPa with its tremor): nothing at all
    {17.0, 1.0, 18.0},         // hard puff: stop at once (a forward without the hard level)
    {20.0, 0.5, -10.0},        // stop
    {22.0, 2.5, -18.0, 23.0},  // hard sip, long, with a dip: stop at once, nothing else (too long without it)
    {26.0, 1.0, 10.0, 26.4},   // forward, a 30 ms dip inside
    {29.0, 0.2, 10.0},         // too short
};
constexpr double HpaScriptEndS = 32.0;

PressureDecoderSpec hpaSpec(double hardHpa)
{
    PressureDecoderSpec s;
    s.pressure.hardThresholdHpa = hardHpa;
    return s;
}

std::vector<DriveCommand> hpaCommandsOf(const DecodeResult &r)
{
    std::vector<DriveCommand> c;
    for (const DecodedCommand &d : r.commands)
        c.push_back(d.command);
    return c;
}
} // namespace

class TstSipPuffHpa : public QObject {
    Q_OBJECT
private slots:
    void noisyRecordings_data()
    {
        QTest::addColumn<double>("noiseHpa");
        QTest::addColumn<double>("tremor");
        QTest::addColumn<double>("driftHpa");
        QTest::addColumn<unsigned>("seed");
        QTest::newRow("clean") << 0.0 << 0.0 << 0.0 << 1u;
        QTest::newRow("tremor") << 0.2 << 0.15 << 0.0 << 2u;
        QTest::newRow("tremor and drift up") << 0.2 << 0.15 << 3.0 << 3u;
        QTest::newRow("tremor and drift down") << 0.2 << 0.15 << -4.0 << 4u;
        QTest::newRow("strong tremor and drift") << 0.3 << 0.2 << 2.0 << 5u;
    }
    void noisyRecordings()
    {
        QFETCH(double, noiseHpa);
        QFETCH(double, tremor);
        QFETCH(double, driftHpa);
        QFETCH(unsigned, seed);
        const HpaRecording rec = synthesizeHpa(HpaScript, HpaScriptEndS, noiseHpa, tremor, driftHpa, seed);
        const DecodeResult r = decodeSipPuffPressure(rec.t, rec.p, hpaSpec(14.0));
        QVERIFY2(r.error.isEmpty(), qPrintable(r.error));
        const std::vector<DriveCommand> expected{DriveCommand::Forward, DriveCommand::Left, DriveCommand::Stop,
                                                 DriveCommand::Right,   DriveCommand::Backward, DriveCommand::Stop,
                                                 DriveCommand::Stop,    DriveCommand::Stop, DriveCommand::Forward};
        QCOMPARE(hpaCommandsOf(r), expected);
        const std::vector<bool> hard{false, false, false, false, false, true, false, true, false};
        for (std::size_t i = 0; i < expected.size(); ++i)
            QCOMPARE(r.commands[i].hard, hard[i]);
        // The hard stops come as |p| passes 14 hPa on the rising edge, not after the pulse.
        QVERIFY2(r.commands[5].tS > 17.0 && r.commands[5].tS < 17.06, qPrintable(QString::number(r.commands[5].tS)));
        QVERIFY2(r.commands[7].tS > 22.0 && r.commands[7].tS < 22.06, qPrintable(QString::number(r.commands[7].tS)));
        QCOMPARE(r.commands[7].kind, PulseKind::Sip);
        // The forward pulse is decided after its end and the confirming gap.
        QVERIFY(r.commands[0].tS > 2.0 && r.commands[0].tS < 2.15);
        // The only rejection is the 0.2 s puff: the sub-threshold puff and the rest of the hard pulses give nothing.
        QCOMPARE(r.rejected.size(), std::size_t(1));
        QCOMPARE(r.rejected[0].code, QStringLiteral("too-short"));
        QVERIFY(std::abs(r.rejected[0].startS - 29.0) < 0.05);
        for (std::size_t i = 1; i < r.commands.size(); ++i)
            QVERIFY(r.commands[i].tS >= r.commands[i - 1].tS);
    }

    void withoutHardLevelTheHardPulsesAreOrdinary()
    {
        const HpaRecording rec = synthesizeHpa(HpaScript, HpaScriptEndS, 0.2, 0.15, 3.0, 3u);
        const DecodeResult r = decodeSipPuffPressure(rec.t, rec.p, hpaSpec(0.0));
        QVERIFY2(r.error.isEmpty(), qPrintable(r.error));
        const std::vector<DriveCommand> expected{DriveCommand::Forward, DriveCommand::Left, DriveCommand::Stop,
                                                 DriveCommand::Right,   DriveCommand::Backward, DriveCommand::Forward,
                                                 DriveCommand::Stop,    DriveCommand::Forward};
        QCOMPARE(hpaCommandsOf(r), expected);
        for (const DecodedCommand &c : r.commands)
            QVERIFY(!c.hard);
        QCOMPARE(r.rejected.size(), std::size_t(2));
        QCOMPARE(r.rejected[0].code, QStringLiteral("too-long")); // the 2.5 s sip
        QCOMPARE(r.rejected[1].code, QStringLiteral("too-short"));
    }

    /// A threshold in hPa gives the same commands as its fraction of the full scale on the normalized decoder.
    void sameAsItsFractionOnTheNormalizedDecoder_data()
    {
        QTest::addColumn<double>("fullScaleHpa");
        QTest::addColumn<double>("softHpa");
        QTest::addColumn<double>("deadbandHpa");
        QTest::addColumn<double>("hardHpa");
        QTest::newRow("defaults") << 20.0 << 4.0 << 1.0 << 0.0;
        QTest::newRow("defaults, hard 15") << 20.0 << 4.0 << 1.0 << 15.0;
        QTest::newRow("25 hPa sensor") << 25.0 << 3.3 << 0.7 << 17.5;
        QTest::newRow("high soft, no deadband") << 20.0 << 7.9 << 0.0 << 12.1;
        QTest::newRow("hard just below full scale") << 18.0 << 2.9 << 1.3 << 17.9;
    }
    void sameAsItsFractionOnTheNormalizedDecoder()
    {
        QFETCH(double, fullScaleHpa);
        QFETCH(double, softHpa);
        QFETCH(double, deadbandHpa);
        QFETCH(double, hardHpa);
        PressureDecoderSpec s;
        s.pressure = {fullScaleHpa, softHpa, deadbandHpa, hardHpa};
        const HpaRecording rec = synthesizeHpa(HpaScript, HpaScriptEndS, 0.2, 0.15, 3.0, 7u);
        const DecodeResult hpa = decodeSipPuffPressure(rec.t, rec.p, s);
        QVERIFY2(hpa.error.isEmpty(), qPrintable(hpa.error));

        SipPuffParams n; // the normalized decoder: flow = p / full scale, thresholds as fractions
        n.fullScale = 1.0;
        n.threshold = softHpa / fullScaleHpa;
        n.hysteresis = deadbandHpa / fullScaleHpa;
        n.hardThreshold = hardHpa / fullScaleHpa;
        std::vector<double> flow;
        for (double p : rec.p)
            flow.push_back(p / fullScaleHpa);
        const DecodeResult norm = decodeSipPuff(rec.t, flow, n);
        QVERIFY(norm.error.isEmpty());
        QVERIFY(!hpa.commands.empty());
        QCOMPARE(hpaCommandsOf(hpa), hpaCommandsOf(norm));
        for (std::size_t i = 0; i < hpa.commands.size(); ++i) {
            QCOMPARE(hpa.commands[i].hard, norm.commands[i].hard);
            QCOMPARE(hpa.commands[i].kind, norm.commands[i].kind);
            QVERIFY(std::abs(hpa.commands[i].tS - norm.commands[i].tS) < 1e-9);
            QVERIFY(std::abs(hpa.commands[i].durationS - norm.commands[i].durationS) < 1e-9);
        }
        QCOMPARE(hpa.rejected.size(), norm.rejected.size());
        for (std::size_t i = 0; i < hpa.rejected.size(); ++i)
            QCOMPARE(hpa.rejected[i].code, norm.rejected[i].code);

        // The params are the exact conversion.
        const SipPuffParams d = sipPuffParamsForHpa(s);
        QCOMPARE(d.fullScale, fullScaleHpa);
        QCOMPARE(d.threshold, fractionOfFullScale(softHpa, s.pressure));
        QCOMPARE(d.hysteresis, fractionOfFullScale(deadbandHpa, s.pressure));
        QCOMPARE(d.hardThreshold, fractionOfFullScale(hardHpa, s.pressure));
    }

    /// A hard puff stops the chair at once whatever its length, and its rest gives nothing.
    void hardPulseStopsAtOnce_data()
    {
        QTest::addColumn<double>("durationS");
        QTest::addColumn<double>("amplitudeHpa");
        QTest::newRow("0.2 s puff (too short otherwise)") << 0.2 << 16.0;
        QTest::newRow("1 s puff (forward otherwise)") << 1.0 << 19.0;
        QTest::newRow("1.5 s sip (right otherwise)") << 1.5 << -16.0;
        QTest::newRow("4 s puff (too long otherwise)") << 4.0 << 17.0;
    }
    void hardPulseStopsAtOnce()
    {
        QFETCH(double, durationS);
        QFETCH(double, amplitudeHpa);
        const HpaRecording rec = synthesizeHpa({{1.0, durationS, amplitudeHpa}}, 6.0, 0.1, 0.0, 0.0, 11u);
        const DecodeResult r = decodeSipPuffPressure(rec.t, rec.p, hpaSpec(15.0));
        QVERIFY2(r.error.isEmpty(), qPrintable(r.error));
        QCOMPARE(r.commands.size(), std::size_t(1));
        QCOMPARE(r.commands[0].command, DriveCommand::Stop);
        QVERIFY(r.commands[0].hard);
        QCOMPARE(r.commands[0].kind, amplitudeHpa > 0 ? PulseKind::Puff : PulseKind::Sip);
        // The ramp passes 15 hPa at 1.0 + 0.04 * 15 / |A| s (linear between samples: exact up to the noise).
        const double expectedS = 1.0 + 0.04 * 15.0 / std::abs(amplitudeHpa);
        QVERIFY2(std::abs(r.commands[0].tS - expectedS) < 0.01, qPrintable(QString::number(r.commands[0].tS)));
        QVERIFY(r.commands[0].durationS >= 0.0 && r.commands[0].durationS < 0.04);
        QVERIFY(r.rejected.empty());
    }

    void hardPulseStillGoingAtTheEndIsNotRejected()
    {
        const HpaRecording rec = synthesizeHpa({{1.0, 10.0, 18.0}}, 4.0, 0.0, 0.0, 0.0, 1u);
        const DecodeResult r = decodeSipPuffPressure(rec.t, rec.p, hpaSpec(15.0));
        QCOMPARE(hpaCommandsOf(r), std::vector<DriveCommand>{DriveCommand::Stop});
        QVERIFY(r.rejected.empty());
    }

    void hardLevelIsOncePerPulse()
    {
        // Two hard puffs 0.5 s apart: a stop each; a hard puff with a short dip: one stop.
        const HpaRecording rec = synthesizeHpa({{1.0, 0.3, 18.0}, {1.8, 0.3, 18.0}, {3.0, 1.0, 18.0, 3.5}}, 5.0, 0.0, 0.0, 0.0, 1u);
        const DecodeResult r = decodeSipPuffPressure(rec.t, rec.p, hpaSpec(15.0));
        QCOMPARE(hpaCommandsOf(r), (std::vector<DriveCommand>{DriveCommand::Stop, DriveCommand::Stop, DriveCommand::Stop}));
        QVERIFY(r.commands[2].tS < 3.05);
        QVERIFY(r.rejected.empty());
    }

    void validationInHpa_data()
    {
        QTest::addColumn<double>("fullScaleHpa");
        QTest::addColumn<double>("softHpa");
        QTest::addColumn<double>("deadbandHpa");
        QTest::addColumn<double>("hardHpa");
        QTest::addColumn<QString>("words");
        QTest::newRow("full scale 0") << 0.0 << 4.0 << 1.0 << 0.0 << QStringLiteral("full scale must be a pressure above 0 hPa");
        QTest::newRow("soft 0") << 20.0 << 0.0 << 0.0 << 0.0 << QStringLiteral("soft threshold (0 hPa) must be above 0 hPa");
        QTest::newRow("soft at full scale") << 20.0 << 20.0 << 1.0 << 0.0 << QStringLiteral("below the sensor's full scale (20 hPa)");
        QTest::newRow("deadband = soft") << 20.0 << 4.0 << 4.0 << 0.0 << QStringLiteral("deadband (4 hPa) must be at least 0 hPa and below the soft threshold (4 hPa)");
        QTest::newRow("deadband < 0") << 20.0 << 4.0 << -0.5 << 0.0 << QStringLiteral("deadband (-0.5 hPa)");
        QTest::newRow("hard below soft") << 20.0 << 4.0 << 1.0 << 3.5 << QStringLiteral("hard threshold (3.5 hPa) must be above the soft threshold (4 hPa)");
        QTest::newRow("hard over full scale") << 20.0 << 4.0 << 1.0 << 21.0 << QStringLiteral("below the sensor's full scale (20 hPa)");
        QTest::newRow("hard at full scale (never passed)") << 20.0 << 4.0 << 1.0 << 20.0 << QStringLiteral("which a saturated sensor reads");
        QTest::newRow("not a number") << 20.0 << qQNaN() << 1.0 << 0.0 << QStringLiteral("soft threshold (nan hPa)");
    }
    void validationInHpa()
    {
        QFETCH(double, fullScaleHpa);
        QFETCH(double, softHpa);
        QFETCH(double, deadbandHpa);
        QFETCH(double, hardHpa);
        QFETCH(QString, words);
        const SipPuffPressure p{fullScaleHpa, softHpa, deadbandHpa, hardHpa};
        const auto e = validateSipPuffPressure(p);
        QVERIFY(e);
        QVERIFY2(e->contains(words), qPrintable(*e));
        PressureDecoderSpec s;
        s.pressure = p;
        QCOMPARE(decodeSipPuffPressure({0.0, 0.01}, {0.0, 0.0}, s).error, *e);
        QVERIFY(!validateSipPuffPressure({}));
        QVERIFY(!validateSipPuffPressure({20.0, 4.0, 1.0, 19.9}));
    }

    void normalizedDecoderRefusesABadHardLevel()
    {
        SipPuffParams p;
        p.hardThreshold = 0.1; // below the threshold 0.2
        QVERIFY(validateSipPuffParams(p));
        p.hardThreshold = 1.2;
        QVERIFY(validateSipPuffParams(p));
        p.hardThreshold = 1.0; // the full scale: a saturated sensor reads it and never passes it
        QVERIFY(validateSipPuffParams(p));
        p.hardThreshold = 0.99;
        QVERIFY(!validateSipPuffParams(p));
    }

    /// The one function that puts the hPa thresholds into the chair's SipPuffParams keeps its sensor scale and windows.
    void chairThresholdsFromHpa()
    {
        SipPuffParams chair;
        chair.fullScale = 512.0; // sensor units
        chair.shortS = 0.4;
        chair.minGapS = 0.08;
        const SipPuffPressure p{25.0, 5.0, 1.5, 20.0};
        const SipPuffParams out = withPressureThresholds(chair, p);
        QCOMPARE(out.fullScale, 512.0);
        QCOMPARE(out.shortS, 0.4);
        QCOMPARE(out.minGapS, 0.08);
        QCOMPARE(out.threshold, 0.2);
        QCOMPARE(out.hysteresis, 0.06);
        QCOMPARE(out.hardThreshold, 0.8);
        const SipPuffPressure back = pressureThresholdsOf(out, 25.0);
        QCOMPARE(back.softThresholdHpa, 5.0);
        QCOMPARE(back.deadbandHpa, 1.5);
        QCOMPARE(back.hardThresholdHpa, 20.0);
    }
};

QTEST_APPLESS_MAIN(TstSipPuffHpa)
#include "tst_sip_puff_hpa.moc"
