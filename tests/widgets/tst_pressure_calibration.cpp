// SPDX-License-Identifier: GPL-3.0-or-later
// The Device view's sip-and-puff calibration: the virtual chair's pressure in hPa on a pty, dragged thresholds, a decoded recording.
#include "widget_test_util.h"

#include "core/io/flow_recording.h"
#include "virtual/flow_script.h"
#include "widgets/device/dsp_panel.h"
#include "widgets/device/pressure_calibration.h"
#include "widgets/spin_box.h"
#include "widgets/wheelchair/chair_document.h"

#include <QLabel>
#include <QMouseEvent>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QTemporaryDir>
#include <QtTest>

#include <qcustomplot.h>

using namespace rehab;
using rehab::widgets::ChairDocument;
using rehab::widgets::DspPanel;
using rehab::widgets::PressureCalibration;

namespace {
constexpr int CalibOpMs = 10000;

template <typename T>
T *calibChild(QWidget *w, const char *name)
{
    T *c = w->findChild<T *>(QLatin1String(name));
    if (!c)
        qFatal("no child %s", name);
    return c;
}

double calibSpin(QWidget *w, const char *name)
{
    return calibChild<widgets::CheckedSpinBox>(w, name)->value();
}

/// A press at `from`, a move with the left button held to `to`, a release: what a drag sends the plot.
void calibDrag(QCustomPlot *plot, QPoint from, QPoint to)
{
    QMouseEvent press(QEvent::MouseButtonPress, from, plot->mapToGlobal(from), Qt::LeftButton, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(plot, &press);
    const QPoint mid = (from + to) / 2;
    for (QPoint p : {mid, to}) {
        QMouseEvent move(QEvent::MouseMove, p, plot->mapToGlobal(p), Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(plot, &move);
    }
    QMouseEvent release(QEvent::MouseButtonRelease, to, plot->mapToGlobal(to), Qt::LeftButton, Qt::NoButton, Qt::NoModifier);
    QApplication::sendEvent(plot, &release);
}

double graphMaxAbs(QCustomPlot *plot)
{
    double m = 0.0;
    for (auto it = plot->graph(0)->data()->constBegin(); it != plot->graph(0)->data()->constEnd(); ++it)
        m = std::max(m, std::abs(it->value));
    return m;
}
} // namespace

class TestPressureCalibration : public QObject {
    Q_OBJECT
    QTemporaryDir m_dir;
    int m_n = 0;

    void connectVirtual(DspPanel &panel, const QString &script)
    {
        DspPanel::VirtualOptions o;
        o.flashPath = m_dir.filePath(QStringLiteral("calib%1.flash").arg(++m_n));
        o.flowScript = device::parseFlowScript(script);
        QVERIFY(o.flowScript.error.isEmpty());
        panel.setVirtualOptions(o);
        panel.resize(1400, 900);
        panel.show();
        QVERIFY(panel.selectPort(DspPanel::virtualPortId()));
        QTest::mouseClick(calibChild<QPushButton>(&panel, "connectButton"), Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(!panel.busy(), CalibOpMs);
        QVERIFY(panel.isConnected());
    }

private slots:
    void initTestCase()
    {
        test::isolateSettings();
        QCoreApplication::setApplicationName(QStringLiteral("tst_pressure_calibration-%1").arg(QCoreApplication::applicationPid()));
        QVERIFY(m_dir.isValid());
    }

    /// The trace gets the virtual chair's flow sensor from its telemetry over the pty, in hPa of the field's scale.
    void traceShowsTheChairsPressureInHpa()
    {
        ChairDocument doc;
        DspPanel panel(&doc);
        connectVirtual(panel, QStringLiteral("0 0\n0.5 0.5\n60 0.5\n")); // raw 0.5 of the full scale 1 from 0.5 s
        PressureCalibration *c = panel.calibration();
        QCOMPARE(c->rawFullScale(), 1.0);
        QCOMPARE(calibSpin(&panel, "sensorFullScaleHpaSpin"), 20.0);
        QCOMPARE(calibSpin(&panel, "softThresholdHpaSpin"), 4.0); // the chair's 0.2 of 20 hPa
        QTest::mouseClick(calibChild<QPushButton>(&panel, "telemetryButton"), Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(c->plot()->graph(0)->dataCount() > 20, CalibOpMs);
        QTRY_VERIFY_WITH_TIMEOUT(std::abs(graphMaxAbs(c->plot()) - 10.0) < 1e-4, CalibOpMs); // 0.5 / 1 * 20 hPa
        calibChild<widgets::CheckedSpinBox>(&panel, "sensorFullScaleHpaSpin")->setValue(30.0);
        QTRY_VERIFY_WITH_TIMEOUT(std::abs(graphMaxAbs(c->plot()) - 15.0) < 1e-4, CalibOpMs);
        QTest::mouseClick(calibChild<QPushButton>(&panel, "telemetryButton"), Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(!panel.busy() && !panel.telemetryOn(), CalibOpMs);
    }

    /// Dragging a line with the mouse sets its field, in hPa, and the fraction the DSP gets.
    void draggingALineSetsItsField_data()
    {
        QTest::addColumn<int>("level");
        QTest::addColumn<double>("fromHpa");
        QTest::addColumn<double>("toHpa");
        QTest::addColumn<QString>("field");
        QTest::addColumn<double>("expected");
        QTest::newRow("puff soft 4 -> 8") << int(PressureCalibration::Level::Soft) << 4.0 << 8.0 << QStringLiteral("softThresholdHpaSpin") << 8.0;
        QTest::newRow("sip soft -4 -> -6") << int(PressureCalibration::Level::Soft) << -4.0 << -6.0 << QStringLiteral("softThresholdHpaSpin") << 6.0;
        QTest::newRow("puff release 3 -> 2") << int(PressureCalibration::Level::Release) << 3.0 << 2.0 << QStringLiteral("deadbandHpaSpin") << 2.0;
        QTest::newRow("sip hard -15 -> -12") << int(PressureCalibration::Level::Hard) << -15.0 << -12.0 << QStringLiteral("hardThresholdHpaSpin") << 12.0;
    }
    void draggingALineSetsItsField()
    {
        QFETCH(int, level);
        QFETCH(double, fromHpa);
        QFETCH(double, toHpa);
        QFETCH(QString, field);
        QFETCH(double, expected);
        PressureCalibration c;
        c.setPressure({20.0, 4.0, 1.0, 15.0});
        c.resize(1000, 800);
        c.show();
        QVERIFY(QTest::qWaitForWindowExposed(&c));
        c.plot()->replot();
        QCustomPlot *plot = c.plot();
        const int x = int(plot->xAxis->coordToPixel(10.0));
        const auto px = [&](double hpa) { return QPoint(x, int(std::lround(plot->yAxis->coordToPixel(hpa)))); };
        const double pixelHpa = std::abs(plot->yAxis->pixelToCoord(0) - plot->yAxis->pixelToCoord(1));
        calibDrag(plot, px(fromHpa), px(toHpa));
        const double got = calibSpin(&c, qPrintable(field));
        QVERIFY2(std::abs(got - expected) <= pixelHpa + 0.01, qPrintable(QString::number(got)));
        QVERIFY(std::abs(c.levelHpa(PressureCalibration::Level(level)) - std::abs(toHpa)) <= pixelHpa + 0.01);
        // The fields say the fraction of the full scale the DSP will get.
        const QString words = calibChild<QLabel>(&c, "thresholdFractionsLabel")->text();
        const double soft = calibSpin(&c, "softThresholdHpaSpin");
        QVERIFY2(words.contains(QLocale().toString(soft / 20.0, 'f', 4)), qPrintable(words));
        // A press far from every line drags nothing.
        const double before = calibSpin(&c, "softThresholdHpaSpin");
        QVERIFY(std::abs(px(-11.0).y() - px(-before).y()) > 2 * PressureCalibration::DragPixels);
        calibDrag(plot, px(-11.0), px(-1.0)); // 3 hPa from the sip soft line, 4 from the hard one
        QCOMPARE(calibSpin(&c, "softThresholdHpaSpin"), before);
    }

    /// Record, Save recording... and Decode: the recording of the virtual chair's scripted pulses decodes to them.
    void savedRecordingDecodesToTheScript()
    {
        ChairDocument doc;
        DspPanel panel(&doc);
        connectVirtual(panel, QStringLiteral("1.5 forward\n4 left\n6.5 stop\n"));
        PressureCalibration *c = panel.calibration();
        QPushButton *record = calibChild<QPushButton>(&panel, "recordPressureButton");
        QVERIFY(!calibChild<QPushButton>(&panel, "savePressureButton")->isEnabled());
        QTest::mouseClick(record, Qt::LeftButton);
        QVERIFY(c->isRecording());
        QTest::mouseClick(calibChild<QPushButton>(&panel, "telemetryButton"), Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(!c->recording().tS.empty() && c->recording().tS.back() > 8.0, 20000);
        QTest::mouseClick(record, Qt::LeftButton);
        QVERIFY(!c->isRecording());
        QVERIFY(c->recording().tS.front() < 1.4); // the recording starts before the first pulse

        const QString path = m_dir.filePath(QStringLiteral("calibration.csv"));
        test::acceptNextFileDialog(path);
        QTest::mouseClick(calibChild<QPushButton>(&panel, "savePressureButton"), Qt::LeftButton);
        QTRY_VERIFY(QFile::exists(path));
        const io::FlowRecordingReadResult read = io::readFlowRecording(path);
        QVERIFY2(read.recording, qPrintable(read.error));
        QCOMPARE(read.recording->unit, io::FlowUnit::Hpa);
        wheelchair::PressureDecoderSpec spec;
        spec.windows = doc.setup().sipPuff;
        const wheelchair::DecodeResult r = wheelchair::decodeSipPuffPressure(read.recording->tS, read.recording->flow, spec);
        QVERIFY2(r.error.isEmpty(), qPrintable(r.error));
        QCOMPARE(r.commands.size(), std::size_t(3));
        QCOMPARE(r.commands[0].command, wheelchair::DriveCommand::Forward);
        QCOMPARE(r.commands[1].command, wheelchair::DriveCommand::Left);
        QCOMPARE(r.commands[2].command, wheelchair::DriveCommand::Stop);
        QVERIFY(r.rejected.empty());
        // The pulses are 0.6 of the full scale: 12 hPa on the 20 hPa sensor.
        double peak = 0.0;
        for (double p : read.recording->flow)
            peak = std::max(peak, std::abs(p));
        QVERIFY(std::abs(peak - 12.0) < 1e-3);

        QTest::mouseClick(calibChild<QPushButton>(&panel, "decodePressureButton"), Qt::LeftButton);
        const QString listed = calibChild<QPlainTextEdit>(&panel, "pressureDecodeText")->toPlainText();
        QCOMPARE(listed.count(QLatin1Char('\n')), 2);
        QVERIFY2(listed.contains(QLatin1String("forward (puff of")) && listed.contains(QLatin1String("left (sip of"))
                     && listed.contains(QLatin1String("stop (puff of")), qPrintable(listed));
        // A soft threshold well above the 12 hPa pulses (and the baseline the decoder tracks below it): nothing passes,
        // said in words.
        calibChild<widgets::CheckedSpinBox>(&panel, "softThresholdHpaSpin")->setValue(19.0);
        QTest::mouseClick(calibChild<QPushButton>(&panel, "decodePressureButton"), Qt::LeftButton);
        QCOMPARE(calibChild<QPlainTextEdit>(&panel, "pressureDecodeText")->toPlainText(),
                 QStringLiteral("No puff or sip passed the soft threshold."));
        QTest::mouseClick(calibChild<QPushButton>(&panel, "telemetryButton"), Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(!panel.busy() && !panel.telemetryOn(), CalibOpMs);
    }

    /// "Use in the chair setup": the hPa thresholds become the setup's fractions; nothing is pushed.
    void thresholdsGoIntoTheChairSetup()
    {
        ChairDocument doc;
        wheelchair::ChairSetup s = doc.setup();
        s.sipPuff.fullScale = 512.0; // the DSP's raw units
        doc.setSetup(s);
        DspPanel panel(&doc);
        QCOMPARE(panel.calibration()->rawFullScale(), 512.0);
        panel.calibration()->setPressure({25.0, 5.0, 1.5, 20.0});
        QTest::mouseClick(calibChild<QPushButton>(&panel, "usePressureThresholdsButton"), Qt::LeftButton);
        QCOMPARE(doc.setup().sipPuff.threshold, 0.2);
        QCOMPARE(doc.setup().sipPuff.hysteresis, 0.06);
        QCOMPARE(doc.setup().sipPuff.hardThreshold, 0.8);
        QCOMPARE(doc.setup().sipPuff.fullScale, 512.0);
        QVERIFY(!panel.lastPush());
        // The active driving profile holds them in hPa on the scale they were dragged on (25 hPa, not the profile's
        // earlier 20: converted on 20, the soft threshold would read 4 hPa), and a new panel shows them again.
        const wheelchair::DrivingProfile profile = wheelchair::activeProfileOf(doc.setup());
        QCOMPARE(profile.pressure.sensorFullScaleHpa, 25.0);
        QCOMPARE(profile.pressure.softThresholdHpa, 5.0);
        QCOMPARE(profile.pressure.deadbandHpa, 1.5);
        QCOMPARE(profile.pressure.hardThresholdHpa, 20.0);
        {
            DspPanel again(&doc);
            QCOMPARE(again.calibration()->pressure().softThresholdHpa, 5.0);
            QCOMPARE(again.calibration()->pressure().sensorFullScaleHpa, 25.0);
        }
        // The profile's hard level changed elsewhere (its panel): the tab takes it, and 'Use' does not put the old one back.
        {
            wheelchair::ChairSetup edited = doc.setup();
            wheelchair::DrivingProfile p = wheelchair::activeProfileOf(edited);
            p.pressure.hardThresholdHpa = 15.0;
            edited.profiles.activeProfile() = p;
            wheelchair::applyProfile(edited, p);
            doc.setSetup(edited);
        }
        QCOMPARE(panel.calibration()->pressure().hardThresholdHpa, 15.0);
        QTest::mouseClick(calibChild<QPushButton>(&panel, "usePressureThresholdsButton"), Qt::LeftButton);
        QCOMPARE(wheelchair::activeProfileOf(doc.setup()).pressure.hardThresholdHpa, 15.0);
        QCOMPARE(wheelchair::activeProfileOf(doc.setup()).pressure.softThresholdHpa, 5.0);
        // Thresholds that do not hold together do not reach the setup.
        panel.calibration()->setPressure({25.0, 5.0, 6.0, 0.0});
        QTest::mouseClick(calibChild<QPushButton>(&panel, "usePressureThresholdsButton"), Qt::LeftButton);
        QCOMPARE(doc.setup().sipPuff.hysteresis, 0.06);
        QVERIFY(calibChild<QLabel>(&panel, "thresholdFractionsLabel")->text().contains(QLatin1String("deadband (6 hPa)")));
    }
};

QTEST_MAIN(TestPressureCalibration)
#include "tst_pressure_calibration.moc"
