// SPDX-License-Identifier: GPL-3.0-or-later
// Measured motion recordings: accepted columns, refused files, and the comparison with the simulated response.
#include "core/io/motion_recording_csv.h"
#include "core/wheelchair/motion_recording.h"

#include <QTemporaryDir>
#include <QTest>

#include <cmath>

using namespace rehab;
using namespace rehab::wheelchair;

namespace {
const QString ExamplePath = QStringLiteral(REHAB_TEST_DATA_DIR "/../../resources/examples/chair_forward_measured.csv");

MotionRecordingResult fromText(const QString &text, const ChairGeometry &g = {})
{
    const io::CsvReadResult csv = io::parseCsv(text);
    if (!csv.table)
        return {std::nullopt, csv.error};
    return rehab::io::motionRecordingFromTable(*csv.table, g);
}

/// n rows "t,a,b" with a = fa(t), b = fb(t) every dt.
template <typename A, typename B>
QString table(const QString &header, int n, double dt, A fa, B fb)
{
    QString s = header + QLatin1Char('\n');
    for (int i = 0; i < n; ++i) {
        const double t = i * dt;
        s += QStringLiteral("%1,%2,%3\n").arg(t, 0, 'g', 17).arg(fa(t), 0, 'g', 17).arg(fb(t), 0, 'g', 17);
    }
    return s;
}

/// The simulation sampled every `every` records as a t,v,w recording text (plus an offset on v).
QString recordingOf(const MotionStepResult &sim, std::size_t every, double vOffset = 0.0)
{
    QString s = QStringLiteral("t,v,w\n");
    for (std::size_t i = 0; i < sim.t.size(); i += every)
        s += QStringLiteral("%1,%2,%3\n").arg(sim.t[i], 0, 'g', 17).arg(sim.vMS[i] + vOffset, 0, 'g', 17).arg(sim.wRadS[i], 0, 'g', 17);
    return s;
}
} // namespace

class TestMotionRecording : public QObject {
    Q_OBJECT
private slots:
    void bodySpeedsAsGiven()
    {
        QString text = QStringLiteral("Time [s],V (m/s),w,battery\n");
        for (int i = 0; i < 20; ++i)
            text += QStringLiteral("%1,%2,0.01,24.1\n").arg(0.05 * i).arg(0.025 * i);
        const auto r = fromText(text);
        QVERIFY2(r.recording, qPrintable(r.error));
        const MotionRecording &m = *r.recording;
        QCOMPARE(m.t.size(), std::size_t(20));
        QVERIFY(m.hasV() && m.hasW() && !m.hasWheels());
        QVERIFY(!m.vFromWheels && !m.wFromWheels);
        QCOMPARE(m.vMS[4], 0.1);
        QCOMPARE(m.command, DriveCommand::Forward);
        QVERIFY(!m.angular());
        QCOMPARE(m.ignoredColumns, QStringList{QStringLiteral("battery")});
    }

    void bodySpeedsFromWheels_data()
    {
        QTest::addColumn<double>("wl");
        QTest::addColumn<double>("wr");
        QTest::addColumn<int>("command");
        QTest::newRow("forward") << 3.0 << 3.1 << int(DriveCommand::Forward);
        QTest::newRow("backward") << -1.7 << -1.8 << int(DriveCommand::Backward);
        QTest::newRow("right: left wheel faster, W > 0") << 0.8 << -0.8 << int(DriveCommand::Right);
        QTest::newRow("left") << -0.8 << 0.8 << int(DriveCommand::Left);
    }
    void bodySpeedsFromWheels()
    {
        QFETCH(double, wl);
        QFETCH(double, wr);
        QFETCH(int, command);
        const ChairGeometry g{0.2, 0.5};
        const auto r = fromText(table(QStringLiteral("t,wl,wr"), 30, 0.02, [&](double t) { return wl * std::min(1.0, 4 * t); },
                                      [&](double t) { return wr * std::min(1.0, 4 * t); }),
                                g);
        QVERIFY2(r.recording, qPrintable(r.error));
        const MotionRecording &m = *r.recording;
        QVERIFY(m.vFromWheels && m.wFromWheels && m.hasWheels());
        QCOMPARE(int(m.command), command);
        const double v = g.wheelRadiusM / 2 * (wl + wr), w = g.wheelRadiusM / g.trackWidthM * (wl - wr);
        QVERIFY(std::abs(m.vMS.back() - v) < 1e-12);
        QVERIFY(std::abs(m.wRadS.back() - w) < 1e-12);
    }

    void loneWheelColumn()
    {
        // With v and w given, a single wheel column is not needed: ignored. Without them it is refused.
        QString text = QStringLiteral("t,v,w,wl\n");
        for (int i = 0; i < 12; ++i)
            text += QStringLiteral("%1,0.4,0,9\n").arg(0.1 * i);
        const auto ok = fromText(text);
        QVERIFY2(ok.recording, qPrintable(ok.error));
        QCOMPARE(ok.recording->ignoredColumns, QStringList{QStringLiteral("wl")});
        QVERIFY(!ok.recording->hasWheels());
        const auto refused = fromText(text.replace(QStringLiteral("t,v,w,wl"), QStringLiteral("t,v,x,wr")));
        QVERIFY(!refused.recording);
        QVERIFY2(refused.error.contains(QStringLiteral("only one wheel speed (wr)")), qPrintable(refused.error));
    }

    void refusedFiles_data()
    {
        QTest::addColumn<QString>("text");
        QTest::addColumn<QString>("says");
        const QString rows = table(QString(), 12, 0.1, [](double t) { return t; }, [](double) { return 0.0; }).mid(1);
        QTest::newRow("no header") << rows << "no header row";
        QTest::newRow("no time column") << QStringLiteral("v,w,x\n") + rows << "no time column";
        QTest::newRow("header wider than the data") << QStringLiteral("t,v,w,wl\n") + rows << "header names 4 columns";
        QTest::newRow("no speed") << QStringLiteral("t,x,y\n") + rows << "no speed";
        QTest::newRow("duplicate") << QStringLiteral("t,v,V [m/s]\n") + rows << "two columns";
        QTest::newRow("too few samples") << QStringLiteral("t,v,w\n0,0,0\n0.1,0.1,0\n0.2,0.2,0\n") << "3 samples";
        QString back = QStringLiteral("t,v,w\n") + rows;
        back.replace(QStringLiteral("\n0.5,"), QStringLiteral("\n0.3,"));
        QTest::newRow("time goes back") << back << "does not increase at data row 6";
        QString repeat = QStringLiteral("t,v,w\n") + rows;
        repeat.replace(QStringLiteral("\n0.5,"), QStringLiteral("\n0.40000000000000002,"));
        QTest::newRow("repeated time") << repeat << "does not increase";
        QTest::newRow("not moving") << table(QStringLiteral("t,v,w"), 12, 0.1, [](double) { return 0.0; },
                                             [](double) { return 1e-4; })
                                    << "does not move";
    }
    void refusedFiles()
    {
        QFETCH(QString, text);
        QFETCH(QString, says);
        const auto r = fromText(text);
        QVERIFY(!r.recording);
        QVERIFY2(r.error.contains(says), qPrintable(r.error));
    }

    void readFileNamesTheFile()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("broken.csv"));
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("t,v\n0,0\n0.1,abc\n");
        f.close();
        const auto r = rehab::io::readMotionRecording(path, {});
        QVERIFY(!r.recording);
        QVERIFY2(r.error.startsWith(QStringLiteral("broken.csv: ")), qPrintable(r.error));
        QVERIFY(!rehab::io::readMotionRecording(dir.filePath(QStringLiteral("missing.csv")), {}).recording);
    }

    void comparisonOfTheSimulationWithItself()
    {
        const ChairSetup s = defaultChairSetup();
        const MotionStepResult sim = simulateMotionStep(s, {DriveCommand::Forward, 4.0, 0.0, {}});
        const auto r = fromText(recordingOf(sim, 20));
        QVERIFY2(r.recording, qPrintable(r.error));
        const MotionComparison c = compareMotion(*r.recording, sim);
        QVERIFY2(c.error.isEmpty(), qPrintable(c.error));
        QCOMPARE(c.v.samples, std::size_t(201));
        QVERIFY(c.v.rmsError < 1e-12 && c.w.rmsError < 1e-12);
        QVERIFY(c.v.nrmsePercent < 1e-9);
        QVERIFY(std::isnan(c.w.nrmsePercent)); // W of a straight run: no NRMSE
        QCOMPARE(c.fromS, 0.0);
        QCOMPARE(c.toS, 4.0);
    }

    void comparisonOfAKnownOffset()
    {
        const ChairSetup s = defaultChairSetup();
        const MotionStepResult sim = simulateMotionStep(s, {DriveCommand::Forward, 4.0, 0.0, {}});
        const auto r = fromText(recordingOf(sim, 40, 0.02));
        QVERIFY(r.recording);
        const MotionRecording &m = *r.recording;
        const MotionComparison c = compareMotion(m, sim);
        QVERIFY(std::abs(c.v.rmsError - 0.02) < 1e-12);
        QVERIFY(std::abs(c.v.maxDeviation - 0.02) < 1e-12);
        double mean = 0.0;
        for (double v : m.vMS)
            mean += v / double(m.vMS.size());
        double spread = 0.0;
        for (double v : m.vMS)
            spread += (v - mean) * (v - mean);
        const double expected = 100.0 * std::sqrt(double(m.vMS.size()) * 0.02 * 0.02 / spread);
        QVERIFY(std::abs(c.v.nrmsePercent - expected) < 1e-9 * expected);
    }

    void interpolatesBetweenSimulatedSamples()
    {
        // A recording between the simulation's samples: the simulated V is piecewise linear in the ramp, so the
        // interpolated value is exact there; the recording here is the ramp itself, offset by half a record.
        const ChairSetup s = defaultChairSetup();
        const MotionStepResult sim = simulateMotionStep(s, {DriveCommand::Forward, 4.0, 0.01, {}});
        QString text = QStringLiteral("t,v\n");
        for (int i = 0; i < 50; ++i) {
            const double t = 0.105 + 0.01 * i;
            const std::size_t k = std::size_t(std::floor(t / 0.01));
            const double f = (t - sim.t[k]) / (sim.t[k + 1] - sim.t[k]);
            text += QStringLiteral("%1,%2\n").arg(t, 0, 'g', 17).arg(sim.vMS[k] + f * (sim.vMS[k + 1] - sim.vMS[k]), 0, 'g', 17);
        }
        const auto r = fromText(text);
        QVERIFY2(r.recording, qPrintable(r.error));
        const MotionComparison c = compareMotion(*r.recording, sim);
        QVERIFY(c.v.rmsError < 1e-12);
        QVERIFY(!c.w.available);
    }

    void overlapIsNeeded()
    {
        const ChairSetup s = defaultChairSetup();
        const MotionStepResult sim = simulateMotionStep(s, {DriveCommand::Forward, 2.0, 0.0, {}});
        const auto late = fromText(table(QStringLiteral("t,v,w"), 20, 0.1, [](double t) { return 0.1 * t; }, [](double) { return 0.0; })
                                       .replace(QStringLiteral("\n0,"), QStringLiteral("\n-5,")));
        QVERIFY(late.recording);
        // Rows from t = 0.1 .. 1.9: 19 rows overlap; with a recording shifted by 10 s none do.
        QCOMPARE(compareMotion(*late.recording, sim).v.samples, std::size_t(19));
        MotionRecording shifted = *late.recording;
        for (double &t : shifted.t)
            t += 10.0;
        const MotionComparison c = compareMotion(shifted, sim);
        QVERIFY2(c.error.contains(QStringLiteral("lengthen the simulated duration")), qPrintable(c.error));
    }

    void exampleRecording()
    {
        const ChairSetup s = defaultChairSetup();
        const auto r = rehab::io::readMotionRecording(ExamplePath, s.chair.geometry);
        QVERIFY2(r.recording, qPrintable(r.error));
        const MotionRecording &m = *r.recording;
        QCOMPARE(m.command, DriveCommand::Forward);
        QVERIFY(m.vFromWheels && m.wFromWheels);
        QCOMPARE(m.t.size(), std::size_t(201));
        const MotionStepResult sim = simulateMotionStep(s, {m.command, 4.0, 0.0, {}});
        const MotionComparison c = compareMotion(m, sim);
        QVERIFY2(c.error.isEmpty(), qPrintable(c.error));
        qInfo("example vs default chair: V RMS %.4g m/s, NRMSE %.3g %%, max %.3g m/s at %.3g s; W RMS %.3g rad/s, max %.3g",
              c.v.rmsError, c.v.nrmsePercent, c.v.maxDeviation, c.v.maxDeviationTimeS, c.w.rmsError, c.w.maxDeviation);
        // Noise of 0.03 rad/s per wheel is R/2 sqrt(2) 0.03 = 3.6 mm/s on V; the gain errors add a transient.
        QVERIFY(c.v.rmsError > 0.002 && c.v.rmsError < 0.02);
        QVERIFY(c.v.nrmsePercent > 0.5 && c.v.nrmsePercent < 10.0);
        QVERIFY(c.w.rmsError > 0.005 && c.w.rmsError < 0.05);
        QVERIFY(std::isnan(c.w.nrmsePercent));
    }

    void exportBothResponses()
    {
        const ChairSetup s = defaultChairSetup();
        const MotionStepResult lin = simulateMotionStep(s, {DriveCommand::Forward, 2.0, 0.01, {}});
        const MotionStepResult ang = simulateMotionStep(s, {DriveCommand::Left, 2.0, 0.01, {}});
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("motion.csv"));
        QVERIFY(!rehab::io::writeMotionResponsesCsv(path, lin, ang));
        const io::CsvReadResult back = io::readCsvFile(path);
        QVERIFY2(back.table, qPrintable(back.error));
        QCOMPARE(back.table->header.size(), 15);
        QCOMPARE(back.table->header[9], QStringLiteral("angular_w"));
        QCOMPARE(back.table->rowCount(), lin.t.size());
        QCOMPARE(back.table->columns[9].back(), ang.wRadS.back());
        QCOMPARE(back.table->columns[2][50], lin.vMS[50]);
        const MotionStepResult shorter = simulateMotionStep(s, {DriveCommand::Left, 1.0, 0.01, {}});
        QVERIFY(rehab::io::writeMotionResponsesCsv(path, lin, shorter).has_value());
    }
};

QTEST_GUILESS_MAIN(TestMotionRecording)
#include "tst_motion_recording.moc"
