// SPDX-License-Identifier: GPL-3.0-or-later
// Tests of the flow recording CSV: round trip, column names, the unit (flow or hPa), headerless files, bad time columns.
#include "core/io/flow_recording.h"

#include <QTemporaryDir>
#include <QtTest>

using namespace rehab::io;

class TstFlowRecording : public QObject {
    Q_OBJECT
private slots:
    void roundTrip();
    void columnsByName();
    void headerless();
    void unitFromHeader_data();
    void unitFromHeader();
    void hpaRoundTrip();
    void errors();
};

void TstFlowRecording::roundTrip()
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("flow.csv"));
    const FlowRecording rec{{0.0, 0.01, 0.02}, {0.0, 0.123456789012345, -0.5}};
    QVERIFY(!writeFlowRecording(path, rec));
    const FlowRecordingReadResult r = readFlowRecording(path);
    QVERIFY2(r.recording, qPrintable(r.error));
    QCOMPARE(r.recording->tS, rec.tS);
    QCOMPARE(r.recording->flow, rec.flow);
    QVERIFY(writeFlowRecording(path, {{0.0}, {}}).has_value());
}

void TstFlowRecording::columnsByName()
{
    const auto r = parseFlowRecording(QStringLiteral("flow;pressure;Time\n0.1;5;0\n0.2;6;0.5\n"));
    QVERIFY2(r.recording, qPrintable(r.error));
    QCOMPARE(r.recording->tS, (std::vector<double>{0.0, 0.5}));
    QCOMPARE(r.recording->flow, (std::vector<double>{0.1, 0.2}));
    const auto missing = parseFlowRecording(QStringLiteral("t_s,pressure\n0,1\n1,2\n"));
    QVERIFY(!missing.recording);
    QVERIFY(missing.error.contains(QLatin1String("\"flow\"")));
    QVERIFY(missing.error.contains(QLatin1String("\"pressure_hpa\"")));
}

void TstFlowRecording::headerless()
{
    const auto r = parseFlowRecording(QStringLiteral("# a comment\n0,0.1\n0.01,0.4\n0.02,0.3\n"));
    QVERIFY2(r.recording, qPrintable(r.error));
    QCOMPARE(r.recording->flow, (std::vector<double>{0.1, 0.4, 0.3}));
}

void TstFlowRecording::unitFromHeader_data()
{
    QTest::addColumn<QString>("text");
    QTest::addColumn<int>("unit");
    QTest::newRow("t_s,pressure_hpa") << QStringLiteral("t_s,pressure_hpa\n0,0.5\n0.01,4.25\n") << int(FlowUnit::Hpa);
    QTest::newRow("upper case") << QStringLiteral("T_S;Pressure_hPa\n0;0.5\n0.01;4.25\n") << int(FlowUnit::Hpa);
    QTest::newRow("t_s,flow") << QStringLiteral("t_s,flow\n0,0.5\n0.01,4.25\n") << int(FlowUnit::Flow);
    QTest::newRow("headerless") << QStringLiteral("0,0.5\n0.01,4.25\n") << int(FlowUnit::Flow);
}

void TstFlowRecording::unitFromHeader()
{
    QFETCH(QString, text);
    QFETCH(int, unit);
    const auto r = parseFlowRecording(text);
    QVERIFY2(r.recording, qPrintable(r.error));
    QCOMPARE(int(r.recording->unit), unit);
    QCOMPARE(r.recording->flow, (std::vector<double>{0.5, 4.25}));
}

void TstFlowRecording::hpaRoundTrip()
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("pressure.csv"));
    const FlowRecording rec{{0.0, 0.01, 0.02}, {0.0, 12.345678901234, -6.5}, FlowUnit::Hpa};
    QVERIFY(!writeFlowRecording(path, rec));
    QFile f(path);
    QVERIFY(f.open(QIODevice::ReadOnly));
    QCOMPARE(f.readLine().trimmed(), QByteArray("t_s,pressure_hpa"));
    const FlowRecordingReadResult r = readFlowRecording(path);
    QVERIFY2(r.recording, qPrintable(r.error));
    QCOMPARE(r.recording->unit, FlowUnit::Hpa);
    QCOMPARE(r.recording->flow, rec.flow);
    QCOMPARE(flowUnitKey(FlowUnit::Hpa), QStringLiteral("hPa"));
}

void TstFlowRecording::errors()
{
    QVERIFY(parseFlowRecording(QStringLiteral("0,1\n0,2\n")).error.contains(QLatin1String("row 2")));
    QVERIFY(!parseFlowRecording(QStringLiteral("0,1\n")).recording);
    QVERIFY(!parseFlowRecording(QStringLiteral("0\n1\n")).recording);
    QVERIFY(readFlowRecording(QStringLiteral("/nonexistent/flow.csv")).error.contains(QLatin1String("Cannot open")));
}

QTEST_GUILESS_MAIN(TstFlowRecording)
#include "tst_flow_recording.moc"
