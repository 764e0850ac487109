// SPDX-License-Identifier: GPL-3.0-or-later
// Tests of the sip-and-puff decoder on synthetic recordings with noise, drift, glitches and near-miss pulses.
#include "core/wheelchair/sip_puff_decoder.h"

#include <QtTest>

#include <cmath>
#include <random>

using namespace rehab::wheelchair;

namespace {
struct Pulse {
    double startS;
    double durationS; ///< from the start of the rise to the start of the fall
    double amplitude; ///< signed: puff > 0, sip < 0
    double dropoutAtS = -1.0; ///< a 30 ms dip to zero at this time
};

struct Recording {
    std::vector<double> t, flow;
};

/// 100 Hz samples, 40 ms edges, Gaussian noise and a linear baseline drift.
Recording synthesize(const std::vector<Pulse> &pulses, double durationS, double noiseStd, double driftTotal, unsigned seed)
{
    Recording r;
    std::mt19937 rng(seed);
    std::normal_distribution<double> noise(0.0, noiseStd);
    const double ts = 0.01, edge = 0.04;
    for (int k = 0; k * ts <= durationS + 1e-9; ++k) {
        const double t = k * ts;
        double x = driftTotal * t / durationS + noise(rng);
        for (const Pulse &p : pulses) {
            const double u = t - p.startS;
            double shape = 0.0;
            if (u >= 0.0 && u < edge)
                shape = u / edge;
            else if (u >= edge && u < p.durationS)
                shape = 1.0;
            else if (u >= p.durationS && u < p.durationS + edge)
                shape = 1.0 - (u - p.durationS) / edge;
            if (p.dropoutAtS >= 0.0 && t >= p.dropoutAtS && t < p.dropoutAtS + 0.03)
                shape = 0.0;
            x += p.amplitude * shape;
        }
        r.t.push_back(t);
        r.flow.push_back(x);
    }
    return r;
}

const std::vector<Pulse> Script{
    {1.0, 1.0, 0.7},           // forward
    {4.0, 1.0, -0.6},          // left
    {7.0, 0.5, 0.8},           // stop
    {9.0, 1.5, -0.7},          // right
    {12.0, 1.5, 0.6},          // backward
    {15.0, 0.5, -0.8},         // stop
    {17.0, 0.75, 0.7},         // near miss: between the 0.5 and 1.0 s windows
    {20.0, 2.0, -0.7},         // near miss: too long
    {23.0, 0.2, 0.7},          // near miss: too short
    {25.0, 0.01, 0.5},         // one-sample spike
    {26.0, 1.0, 0.1},          // too weak to pass the threshold: nothing at all
    {28.0, 1.0, 0.7, 28.5},    // forward, with a 30 ms dropout inside
    {31.0, 1.15, -0.7},        // left, near the edge of its window
    {39.5, 2.0, 0.7},          // still going when the recording ends
};
} // namespace

class TstSipPuffDecoder : public QObject {
    Q_OBJECT
private slots:
    void scriptWithNoiseAndDrift_data()
    {
        QTest::addColumn<double>("noise");
        QTest::addColumn<double>("drift");
        QTest::addColumn<unsigned>("seed");
        QTest::newRow("clean") << 0.0 << 0.0 << 1u;
        QTest::newRow("noise") << 0.015 << 0.0 << 2u;
        QTest::newRow("noise and drift") << 0.015 << 0.12 << 3u;
        QTest::newRow("strong drift") << 0.01 << -0.3 << 4u;
    }
    void scriptWithNoiseAndDrift()
    {
        QFETCH(double, noise);
        QFETCH(double, drift);
        QFETCH(unsigned, seed);
        const Recording rec = synthesize(Script, 40.0, noise, drift, seed);
        const DecodeResult r = decodeSipPuff(rec.t, rec.flow);
        QVERIFY(r.error.isEmpty());
        const std::vector<DriveCommand> expected{DriveCommand::Forward, DriveCommand::Left,     DriveCommand::Stop,
                                                 DriveCommand::Right,   DriveCommand::Backward, DriveCommand::Stop,
                                                 DriveCommand::Forward, DriveCommand::Left};
        QCOMPARE(r.commands.size(), expected.size());
        for (std::size_t i = 0; i < expected.size(); ++i)
            QCOMPARE(driveCommandKey(r.commands[i].command), driveCommandKey(expected[i]));
        // Commands come after their pulse ends: forward's pulse ends near 2.02 s, plus the 50 ms gap.
        QVERIFY(r.commands[0].tS > 2.0 && r.commands[0].tS < 2.15);
        QVERIFY(std::abs(r.commands[0].durationS - 1.02) < 0.05);
        QCOMPARE(r.commands[1].kind, PulseKind::Sip);
        const QStringList codes{QStringLiteral("between-windows"), QStringLiteral("too-long"), QStringLiteral("too-short"),
                                QStringLiteral("too-short"), QStringLiteral("unfinished")};
        QCOMPARE(r.rejected.size(), std::size_t(codes.size()));
        for (int i = 0; i < codes.size(); ++i) {
            QCOMPARE(r.rejected[static_cast<std::size_t>(i)].code, codes[i]);
            QVERIFY(!r.rejected[static_cast<std::size_t>(i)].reason.isEmpty());
        }
        QVERIFY(std::abs(r.rejected[0].startS - 17.0) < 0.05);
        QCOMPARE(r.rejected[1].kind, PulseKind::Sip);
    }

    void driftBreaksDecoderWithoutBaselineTracking()
    {
        const Recording rec = synthesize(Script, 40.0, 0.01, 0.3, 5);
        SipPuffParams p;
        p.baselineTimeConstantS = 0.0;
        const DecodeResult r = decodeSipPuff(rec.t, rec.flow, p);
        QVERIFY(r.error.isEmpty());
        // The drifting baseline holds the flow above the threshold: the late pulses are lost.
        QVERIFY(r.commands.size() < 8);
    }

    /// A long puff just below the release level, then a sip as weak: neither is a command. When the baseline followed
    /// everything below the release level, the puff pulled it up and the sip then passed the threshold ('left').
    void subThresholdPulsesLeaveTheBaseline_data()
    {
        QTest::addColumn<double>("amplitude");
        QTest::newRow("just below the release level (0.145)") << 0.145;
        QTest::newRow("between the quiet band and the release level (0.1)") << 0.1;
    }
    void subThresholdPulsesLeaveTheBaseline()
    {
        QFETCH(double, amplitude);
        const Recording rec = synthesize({{1.0, 3.0, amplitude}, {4.2, 1.0, -amplitude}, {7.0, 1.0, 0.7}}, 10.0, 0.002, 0.0, 3);
        const DecodeResult r = decodeSipPuff(rec.t, rec.flow); // threshold 0.2, hysteresis 0.05: release at 0.15
        QVERIFY(r.error.isEmpty());
        QCOMPARE(r.commands.size(), std::size_t(1)); // only the real puff at 7 s
        QCOMPARE(r.commands[0].command, DriveCommand::Forward);
        QVERIFY(std::abs(r.commands[0].startS - 7.0) < 0.05);
        QVERIFY(r.rejected.empty());
    }

    void hysteresisSuppressesChatter()
    {
        // A 1 s puff whose plateau chatters +/- 0.04 around 0.22, just above the threshold.
        Recording rec;
        for (int k = 0; k <= 300; ++k) {
            const double t = k * 0.01;
            rec.t.push_back(t);
            rec.flow.push_back(t >= 1.0 && t < 2.0 ? 0.22 + (k % 2 ? 0.04 : -0.04) : 0.0);
        }
        DecodeResult r = decodeSipPuff(rec.t, rec.flow);
        QCOMPARE(r.commands.size(), std::size_t(1));
        QCOMPARE(r.commands[0].command, DriveCommand::Forward);
        QVERIFY(r.rejected.empty());
        // Without hysteresis and without the confirming gap the same signal breaks into glitches.
        SipPuffParams p;
        p.hysteresis = 0.0;
        p.minGapS = 0.0;
        r = decodeSipPuff(rec.t, rec.flow, p);
        QVERIFY(r.commands.empty());
        QVERIFY(r.rejected.size() > 10);
    }

    void configurableWindows()
    {
        const Recording rec = synthesize({{1.0, 2.0, 0.7}}, 5.0, 0.0, 0.0, 1);
        SipPuffParams p;
        p.shortS = 1.0;
        p.mediumS = 2.0;
        p.longS = 3.0;
        p.toleranceS = 0.3;
        const DecodeResult r = decodeSipPuff(rec.t, rec.flow, p);
        QCOMPARE(r.commands.size(), std::size_t(1));
        QCOMPARE(r.commands[0].command, DriveCommand::Forward);
    }

    void badParameters()
    {
        SipPuffParams p;
        p.toleranceS = 0.3; // 0.5 + 0.3 overlaps 1.0 - 0.3
        QVERIFY(validateSipPuffParams(p));
        p = {};
        p.hysteresis = 0.3;
        QVERIFY(validateSipPuffParams(p));
        p = {};
        p.threshold = 1.5;
        QVERIFY(validateSipPuffParams(p));
        QVERIFY(!validateSipPuffParams({}));
        QVERIFY(!decodeSipPuff({0.0, 0.0}, {0.0, 0.0}).error.isEmpty());
        QVERIFY(!decodeSipPuff({0.0}, {0.0}).error.isEmpty());
    }
};

QTEST_APPLESS_MAIN(TstSipPuffDecoder)
#include "tst_sip_puff_decoder.moc"
