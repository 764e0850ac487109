// SPDX-License-Identifier: GPL-3.0-or-later
// The telemetry ring (wrap, gaps, drops, restarts, rate, window), the parameter-set comparison, the console lines.
#include "core/device/dsp_monitor.h"

#include <QtTest>

using namespace rehab::device;
using namespace rehab::device::dsp;

namespace {
TelemetrySample sample(std::uint32_t counter, std::uint8_t command = 0)
{
    TelemetrySample s;
    s.counter = counter;
    s.timeMs = counter * std::uint32_t(TelemetryPeriodMs);
    s.wheelLeftRadS = float(counter);
    s.flow = float(counter) * 0.5f;
    s.command = command;
    return s;
}
} // namespace

class TstDspMonitor : public QObject {
    Q_OBJECT
private slots:
    void ringKeepsTheNewestInOrder()
    {
        TelemetryRecorder r(8);
        for (std::uint32_t c = 0; c < 20; ++c)
            r.add(sample(c), c * 0.02);
        QCOMPARE(r.size(), std::size_t(8));
        QCOMPARE(r.at(0).sample.counter, 12u);
        QCOMPARE(r.at(7).sample.counter, 19u);
        const TelemetryStats s = r.stats(19 * 0.02);
        QCOMPARE(int(s.received), 20);
        QCOMPARE(int(s.gaps), 0);
        QCOMPARE(int(s.dropped), 0);
    }

    void gapsAndDropsFromTheCounter()
    {
        TelemetryRecorder r;
        std::uint32_t counters[] = {0, 1, 2, 5, 6, 10, 11};
        double t = 0.0;
        for (std::uint32_t c : counters)
            r.add(sample(c, 3), t += 0.02);
        const TelemetryStats s = r.stats(t);
        QCOMPARE(int(s.gaps), 2);
        QCOMPARE(int(s.dropped), 2 + 3);
        QCOMPARE(int(s.restarts), 0);
        QCOMPARE(int(*s.lastCommand), 3);
        // The chair restarts: its counter goes back; the plots start again, nothing counts as dropped.
        r.add(sample(0), t += 0.02);
        const TelemetryStats after = r.stats(t);
        QCOMPARE(int(after.restarts), 1);
        QCOMPARE(int(after.dropped), 5);
        QCOMPARE(r.size(), std::size_t(1));
    }

    void rateOverTheLastSecondsAndSilence()
    {
        TelemetryRecorder r;
        for (int i = 0; i < 250; ++i) // 5 s at 50 Hz
            r.add(sample(std::uint32_t(i)), i * 0.02);
        const double end = 249 * 0.02;
        QVERIFY(std::abs(r.stats(end).rateHz - 50.0) < 1.0);
        QCOMPARE(r.stats(end).silentS, 0.0);
        // Nothing arrives for 3 s: the rate falls to 0 and the silence shows.
        const TelemetryStats quiet = r.stats(end + 3.0);
        QCOMPARE(quiet.rateHz, 0.0);
        QVERIFY(std::abs(quiet.silentS - 3.0) < 1e-9);
        // Half the samples lost: 25 Hz.
        TelemetryRecorder half;
        for (int i = 0; i < 250; i += 2)
            half.add(sample(std::uint32_t(i)), i * 0.02);
        QVERIFY(std::abs(half.stats(248 * 0.02).rateHz - 25.0) < 1.0);
        QCOMPARE(int(half.stats(0).dropped), 124);
    }

    void windowHoldsTheLastSeconds()
    {
        TelemetryRecorder r;
        for (std::uint32_t c = 0; c < 1500; ++c) // 30 s
            r.add(sample(c, std::uint8_t(c % 5)), c * 0.02);
        TelemetryColumns cols;
        r.window(20.01, cols);
        QCOMPARE(cols.size(), std::size_t(1001)); // 20 s at 20 ms, both ends
        QCOMPARE(cols.tS.back(), 29.98);
        QCOMPARE(cols.tS.front(), 9.98);
        QCOMPARE(cols.wheelLeftRadS.back(), 1499.0);
        QCOMPARE(cols.flow.back(), 749.5);
        QCOMPARE(cols.command.back(), double(1499 % 5));
        QCOMPARE(cols.refLeftRadS.size(), cols.size());
        TelemetryRecorder empty;
        empty.window(20.0, cols);
        QCOMPARE(cols.size(), std::size_t(0));
    }

    void comparisonMarksDifferences()
    {
        const ParamValues doc = defaultParamValues();
        ParamComparison same = compareParamSets(doc, doc);
        QVERIFY(same.error.isEmpty());
        QCOMPARE(same.differences, 0);
        QCOMPARE(same.rows.size(), paramTable().size());
        ParamValues dev = doc;
        dev[3] += 1.0;
        dev[20] = 0.3;
        const ParamComparison c = compareParamSets(doc, dev);
        QCOMPARE(c.differences, 2);
        QVERIFY(c.rows[3].differs);
        QCOMPARE(QByteArray(c.rows[3].spec->key), QByteArray(paramTable()[3].key));
        QVERIFY(!c.rows[4].differs);
        QVERIFY(!compareParamSets(doc, ParamValues(3, 0.0)).error.isEmpty());
    }

    void consoleLines()
    {
        QCOMPARE(msgTypeName(0x01), QStringLiteral("HELLO"));
        QCOMPARE(msgTypeName(0x90), QStringLiteral("TELEMETRY_DATA"));
        QCOMPARE(msgTypeName(0x42), QStringLiteral("0x42"));
        // docs/dsp-protocol.md: TELEMETRY on, SEQ 6.
        const QString line = frameConsoleLine(Frame{0x06, 6, QByteArray(1, '\x01')});
        QVERIFY2(line.startsWith(QLatin1String("TELEMETRY")) && line.endsWith(QLatin1String("a5 01 06 06 01 fa 53")), qPrintable(line));
    }
};

QTEST_GUILESS_MAIN(TstDspMonitor)
#include "tst_dsp_monitor.moc"
