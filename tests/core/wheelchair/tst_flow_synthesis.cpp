// SPDX-License-Identifier: GPL-3.0-or-later
// Tests of the flow synthesizer: pulse shapes, the decoder round trip with and without noise, spacing errors, the live source.
#include "core/wheelchair/flow_synthesis.h"

#include <QtTest>

#include <cmath>

using namespace rehab::wheelchair;

class TstFlowSynthesis : public QObject {
    Q_OBJECT
private slots:
    void pulseShape();
    void commandPulses();
    void roundTrip_data();
    void roundTrip();
    void samplingAndLength();
    void noiseIsSeeded();
    void tooCloseCommandsAreAnError();
    void invalidParams();
    void liveSourceHoldsAndReleases();
};

void TstFlowSynthesis::pulseShape()
{
    const FlowPulse p{1.0, 0.5, -2.0};
    QCOMPARE(flowPulseAt(p, 0.1, 0.99), 0.0);
    QCOMPARE(flowPulseAt(p, 0.1, 1.0), 0.0);
    QVERIFY(std::abs(flowPulseAt(p, 0.1, 1.05) + 1.0) < 1e-12); // half-way up the rise
    QCOMPARE(flowPulseAt(p, 0.1, 1.3), -2.0);
    QVERIFY(std::abs(flowPulseAt(p, 0.1, 1.55) + 1.0) < 1e-12); // half-way down: 0.5 s after the rise's half
    QCOMPARE(flowPulseAt(p, 0.1, 1.6), 0.0);
    QCOMPARE(flowPulseAt(p, 0.0, 1.2), -2.0); // square
    QCOMPARE(flowPulseAt(p, 0.0, 1.5), 0.0);
}

void TstFlowSynthesis::commandPulses()
{
    SipPuffParams d;
    d.fullScale = 500.0;
    d.shortS = 0.4;
    d.mediumS = 0.9;
    d.longS = 1.6;
    struct Row {
        DriveCommand c;
        double durationS;
        double sign;
    };
    for (const Row &row : {Row{DriveCommand::Stop, 0.4, 1.0}, Row{DriveCommand::Forward, 0.9, 1.0}, Row{DriveCommand::Backward, 1.6, 1.0},
                           Row{DriveCommand::Left, 0.9, -1.0}, Row{DriveCommand::Right, 1.6, -1.0}}) {
        const FlowPulse p = commandPulse(row.c, 2.0, d, 0.5);
        QCOMPARE(p.startS, 2.0);
        QCOMPARE(p.durationS, row.durationS);
        QCOMPARE(p.amplitude, row.sign * 250.0);
    }
}

void TstFlowSynthesis::roundTrip_data()
{
    QTest::addColumn<QString>("sequence");
    QTest::addColumn<double>("noiseFraction");
    QTest::addColumn<double>("sampleRateHz");
    QTest::newRow("all five, clean") << "forward@0,left@3,stop@6,right@8,backward@11,stop@14" << 0.0 << 100.0;
    QTest::newRow("all five, noisy") << "forward@0.5,left@3,stop@6,right@8,backward@11,stop@14" << 0.03 << 100.0;
    QTest::newRow("back to back, 1 kHz") << "forward@0,stop@1.2,left@1.9,right@3.1" << 0.01 << 1000.0;
    QTest::newRow("slow sensor") << "backward@1,right@4" << 0.0 << 20.0;
}

void TstFlowSynthesis::roundTrip()
{
    QFETCH(QString, sequence);
    QFETCH(double, noiseFraction);
    QFETCH(double, sampleRateHz);
    const CommandListResult list = parseCommandList(sequence);
    QVERIFY2(list.error.isEmpty(), qPrintable(list.error));
    FlowSynthesisParams p;
    p.noiseFraction = noiseFraction;
    p.sampleRateHz = sampleRateHz;
    p.seed = 7;
    const FlowSynthesisResult flow = synthesizeFlow(list.commands, p);
    QVERIFY2(flow.error.isEmpty(), qPrintable(flow.error));
    const DecodeResult decoded = decodeSipPuff(flow.tS, flow.flow, p.decoder);
    QVERIFY2(decoded.error.isEmpty(), qPrintable(decoded.error));
    QCOMPARE(decoded.rejected.size(), std::size_t(0));
    QCOMPARE(decoded.commands.size(), list.commands.size());
    for (std::size_t i = 0; i < list.commands.size(); ++i) {
        QCOMPARE(decoded.commands[i].command, list.commands[i].command);
        // The pulse is measured between its threshold crossings: within a sample and the edge of the window.
        QVERIFY2(std::abs(decoded.commands[i].durationS - flow.pulses[i].durationS) < p.edgeS + 2.0 / sampleRateHz,
                 qPrintable(QString::number(decoded.commands[i].durationS)));
        QVERIFY(std::abs(decoded.commands[i].startS - list.commands[i].tS) < p.edgeS + 2.0 / sampleRateHz);
    }
}

void TstFlowSynthesis::samplingAndLength()
{
    FlowSynthesisParams p;
    p.sampleRateHz = 50.0;
    p.tailS = 2.0;
    const FlowSynthesisResult r = synthesizeFlow({{1.0, DriveCommand::Backward}}, p);
    QVERIFY(r.error.isEmpty());
    // 1 s + 1.5 s + edge + 2 s tail, every 20 ms from 0.
    QCOMPARE(r.tS.front(), 0.0);
    QVERIFY(std::abs(r.tS[1] - 0.02) < 1e-12);
    QVERIFY(std::abs(r.tS.back() - 4.54) < 0.02 + 1e-9);
    QCOMPARE(r.tS.size(), r.flow.size());
    const double peak = *std::max_element(r.flow.begin(), r.flow.end());
    QCOMPARE(peak, 0.6 * p.decoder.fullScale);
    QCOMPARE(*std::min_element(r.flow.begin(), r.flow.end()), 0.0);
    // No commands: the tail alone.
    const FlowSynthesisResult idle = synthesizeFlow({}, p);
    QVERIFY(idle.error.isEmpty());
    QCOMPARE(idle.tS.size(), std::size_t(101));
}

void TstFlowSynthesis::noiseIsSeeded()
{
    FlowSynthesisParams p;
    p.noiseFraction = 0.05;
    p.seed = 3;
    const auto a = synthesizeFlow({{0.0, DriveCommand::Forward}}, p);
    const auto b = synthesizeFlow({{0.0, DriveCommand::Forward}}, p);
    p.seed = 4;
    const auto c = synthesizeFlow({{0.0, DriveCommand::Forward}}, p);
    QCOMPARE(a.flow, b.flow);
    QVERIFY(a.flow != c.flow);
    double sum2 = 0.0;
    int n = 0;
    for (std::size_t i = 0; i < a.tS.size(); ++i)
        if (a.tS[i] > 1.2) { // after the pulse: noise only
            sum2 += a.flow[i] * a.flow[i];
            ++n;
        }
    const double rms = std::sqrt(sum2 / n);
    QVERIFY2(rms > 0.03 && rms < 0.07, qPrintable(QString::number(rms)));
}

void TstFlowSynthesis::tooCloseCommandsAreAnError()
{
    const FlowSynthesisResult r = synthesizeFlow({{0.0, DriveCommand::Forward}, {0.8, DriveCommand::Left}}, {});
    QVERIFY(r.error.contains(QLatin1String("left at 0.8 s comes too soon")));
    QVERIFY(r.tS.empty());
    QVERIFY(r.pulses.empty());
    // Right after the pulse, its edge and the gap, it is fine.
    QVERIFY(synthesizeFlow({{0.0, DriveCommand::Forward}, {1.1, DriveCommand::Left}}, {}).error.isEmpty());
}

void TstFlowSynthesis::invalidParams()
{
    FlowSynthesisParams p;
    p.amplitudeFraction = 0.15; // below the 0.2 threshold
    QVERIFY(synthesizeFlow({{0.0, DriveCommand::Stop}}, p).error.contains(QLatin1String("above the threshold")));
    p = {};
    p.sampleRateHz = 0.0;
    QVERIFY(!synthesizeFlow({}, p).error.isEmpty());
    p = {};
    p.decoder.hysteresis = 0.5;
    QCOMPARE(synthesizeFlow({}, p).error, *validateSipPuffParams(p.decoder));
    p = {};
    p.edgeS = 0.3;
    QVERIFY(!synthesizeFlow({}, p).error.isEmpty());
    QVERIFY(!validateFlowSynthesisParams(FlowSynthesisParams{}));
}

void TstFlowSynthesis::liveSourceHoldsAndReleases()
{
    FlowSynthesisParams p;
    LiveFlowSource live(p);
    live.advanceTo(0.5);
    QCOMPARE(live.tS().size(), std::size_t(51));
    live.setBreath(LiveFlowSource::Breath::Sip, 0.505);
    live.advanceTo(1.0);
    QCOMPARE(live.flow().back(), -0.6);
    live.setBreath(LiveFlowSource::Breath::None, 1.505);
    live.advanceTo(3.0);
    QCOMPARE(live.flow().back(), 0.0);
    QVERIFY(std::abs(live.tS().back() - 3.0) < 1e-9);
    // The held breath decodes as the window it lasted: a 1 s sip is left.
    const DecodeResult d = decodeSipPuff(live.tS(), live.flow(), p.decoder);
    QCOMPARE(d.commands.size(), std::size_t(1));
    QCOMPARE(d.commands.front().command, DriveCommand::Left);
    QVERIFY(std::abs(d.commands.front().durationS - 1.0) < 0.03);
}

QTEST_GUILESS_MAIN(TstFlowSynthesis)
#include "tst_flow_synthesis.moc"
