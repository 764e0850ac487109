// SPDX-License-Identifier: GPL-3.0-or-later
// Tests of the flow recording CSV: round trip, column names, headerless files, bad time columns.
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
}

void TstFlowRecording::headerless()
{
    const auto r = parseFlowRecording(QStringLiteral("# a comment\n0,0.1\n0.01,0.4\n0.02,0.3\n"));
    QVERIFY2(r.recording, qPrintable(r.error));
    QCOMPARE(r.recording->flow, (std::vector<double>{0.1, 0.4, 0.3}));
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
