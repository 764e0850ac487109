// SPDX-License-Identifier: GPL-3.0-or-later
// The virtual chair's flow script: its parser and the flow sensor's value it gives over time.
#include "virtual/flow_script.h"

#include <QtTest>

using namespace rehab::device;

class TstFlowScript : public QObject {
    Q_OBJECT

private slots:
    void parse_data()
    {
        QTest::addColumn<QString>("text");
        QTest::addColumn<int>("points");
        QTest::addColumn<QString>("error"); // a part of the message, empty when the script is good
        QTest::newRow("comments, commas, a command") << "# comment\n0 0\n1, 0.5\n2 left\n" << 3 << "";
        QTest::newRow("semicolons and blank lines") << "\n0;0.1\n\n  3   -0.4  # sip\n" << 2 << "";
        QTest::newRow("times decrease") << "1 0.5\n0.5 0.1\n" << 0 << "Line 2";
        QTest::newRow("not a command") << "1 sideways\n" << 0 << "sideways";
        QTest::newRow("negative time") << "-1 0.5\n" << 0 << "Line 1";
        QTest::newRow("three columns") << "1 0.5 2\n" << 0 << "Line 1";
        QTest::newRow("not a number") << "soon 0.5\n" << 0 << "Line 1";
    }
    void parse()
    {
        QFETCH(QString, text);
        QFETCH(int, points);
        QFETCH(QString, error);
        const FlowScript s = parseFlowScript(text);
        QCOMPARE(int(s.points.size()), points);
        if (error.isEmpty())
            QVERIFY2(s.error.isEmpty(), qPrintable(s.error));
        else
            QVERIFY2(s.error.contains(error), qPrintable(s.error));
    }

    void commandBecomesAPulse()
    {
        const FlowScript s = parseFlowScript(QStringLiteral("2 left\n"));
        QCOMPARE(s.points.size(), std::size_t(1));
        QCOMPARE(*s.points[0].command, 3);
        const rehab::wheelchair::SipPuffParams decoder;
        // left: a sip (negative) of the medium window, 0.6 of full scale at its middle.
        QCOMPARE(flowScriptValueAt(s, 1.0, decoder), 0.0);
        QCOMPARE(flowScriptValueAt(s, 2.0 + decoder.mediumS / 2, decoder), -FlowScriptPulseAmplitude * decoder.fullScale);
        QCOMPARE(flowScriptValueAt(s, 2.0 + decoder.mediumS + 0.5, decoder), 0.0);
    }

    void flowIsInterpolated_data()
    {
        QTest::addColumn<double>("t");
        QTest::addColumn<double>("flow");
        QTest::newRow("before the first point") << 0.5 << 0.0;
        QTest::newRow("on a point") << 1.0 << 0.2;
        QTest::newRow("between") << 1.5 << 0.4;
        QTest::newRow("after the last") << 5.0 << 0.6;
    }
    void flowIsInterpolated()
    {
        QFETCH(double, t);
        QFETCH(double, flow);
        const FlowScript s = parseFlowScript(QStringLiteral("1 0.2\n2 0.6\n"));
        QCOMPARE(flowScriptValueAt(s, t, {}), flow);
    }
};

QTEST_GUILESS_MAIN(TstFlowScript)
#include "tst_flow_script.moc"
