// SPDX-License-Identifier: GPL-3.0-or-later
// Tests of the sip-and-puff view: sequence to commands and path, recordings with rejected pulses, the live keyboard, playback.
#include "widgets/wheelchair/sip_puff_view.h"

#include "core/io/flow_recording.h"
#include "core/wheelchair/chair_setup.h"
#include "widgets/main_window.h"
#include "widgets/translations.h"
#include "widgets/wheelchair/chair_document.h"
#include "widgets/wheelchair/floor_plan_view.h"
#include "widgets/wheelchair/wheelchair_tab.h"
#include "widget_test_util.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QKeyEvent>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSlider>
#include <QTableWidget>
#include <QSet>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>

using namespace rehab;
using rehab::test::child;
using namespace rehab::widgets;
using namespace rehab::wheelchair;

namespace {

/// 100 Hz, a 1 s puff at 1 s (forward) and a 0.15 s puff at 4 s (too short), 20 ms edges, height 0.5.
io::FlowRecording recordingWithGlitch()
{
    io::FlowRecording r;
    for (int k = 0; k <= 600; ++k) {
        const double t = k * 0.01;
        r.tS.push_back(t);
        r.flow.push_back(flowPulseAt({1.0, 1.0, 0.5}, 0.02, t) + flowPulseAt({4.0, 0.15, 0.5}, 0.02, t));
    }
    return r;
}
} // namespace

class TstSipPuffView : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { test::isolateSettings(); }
    void sequenceDecodesAndDrives();
    void sequenceErrorsAreShown();
    void recordingListsRejectedPulse();
    void thresholdRedecodes();
    void liveKeyboardWithClock();
    void liveKeyboardRealTime();
    void playbackShowsPoseAtTime();
    void rendersInBothLanguages_data();
    void rendersInBothLanguages();
};

void TstSipPuffView::sequenceDecodesAndDrives()
{
    ChairDocument doc;
    SipPuffView view(&doc);
    view.resize(1400, 900);
    view.show();
    auto *edit = child<QLineEdit>(view, "sequenceEdit");
    edit->clear();
    QTest::keyClicks(edit, QStringLiteral("forward@0, left@3, stop@6"));
    QTRY_COMPARE(view.decoded().commands.size(), std::size_t(3));
    QCOMPARE(view.decoded().commands[0].command, DriveCommand::Forward);
    QCOMPARE(view.decoded().commands[1].command, DriveCommand::Left);
    QCOMPARE(view.decoded().commands[2].command, DriveCommand::Stop);
    QVERIFY(view.decoded().rejected.empty());

    // The flow is the synthesized sequence; the trajectory drawn is the drive simulation of what it
    // decodes to, over the recording.
    FlowSynthesisParams sp;
    sp.decoder = doc.setup().sipPuff;
    sp.tailS = 3.0; // the view records 3 s after the last pulse: the chair still moves
    const FlowSynthesisResult flow = synthesizeFlow(parseCommandList(QStringLiteral("forward@0,left@3,stop@6")).commands, sp);
    QCOMPARE(view.recording().tS.size(), flow.tS.size());
    QCOMPARE(view.recording().flow, flow.flow);
    const DriveSimResult expected = simulateDrive(driveSimParams(doc.setup(), flow.tS.back()), view.decoded().timedCommands());
    auto *plan = child<FloorPlanView>(view, "floorPlanView");
    QCOMPARE(plan->poses().size(), expected.trace.size());
    const Pose end = plan->poses().back();
    QVERIFY(std::abs(end.xM - expected.finalPose.xM) < 1e-9);
    QVERIFY(std::abs(end.yM - expected.finalPose.yM) < 1e-9);
    QVERIFY(std::abs(end.headingRad - expected.finalPose.headingRad) < 1e-9);
    // Forward about 3 s at 0.6 m/s, then "left": the chair first stops (1 s), then turns on the spot until "stop":
    // counterclockwise, heading up.
    QVERIFY2(end.xM > 1.4 && end.xM < 2.0, qPrintable(QString::number(end.xM)));
    QVERIFY2(end.headingRad > 0.5, qPrintable(QString::number(end.headingRad)));
    QVERIFY(child<QLabel>(view, "sipPuffSummary")->text().contains(QLatin1String("Commands decoded: 3; pulses rejected: 0")));
    QCOMPARE(child<QTableWidget>(view, "pulseTable")->rowCount(), 3);
}

void TstSipPuffView::sequenceErrorsAreShown()
{
    ChairDocument doc;
    SipPuffView view(&doc);
    auto *edit = child<QLineEdit>(view, "sequenceEdit");
    auto *error = child<QLabel>(view, "sourceError");
    edit->setText(QStringLiteral("forward@0, jump@2"));
    QTRY_VERIFY(error->text().contains(QLatin1String("\"jump@2\"")));
    QVERIFY(view.decoded().commands.empty());
    edit->setText(QStringLiteral("forward@0, left@0.5"));
    QTRY_VERIFY(error->text().contains(QLatin1String("too soon")));
    edit->setText(QStringLiteral("backward@0"));
    QTRY_COMPARE(view.decoded().commands.size(), std::size_t(1));
    QCOMPARE(error->text(), QString());
}

void TstSipPuffView::recordingListsRejectedPulse()
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("glitch.csv"));
    QVERIFY(!io::writeFlowRecording(path, recordingWithGlitch()));
    ChairDocument doc;
    SipPuffView view(&doc);
    QVERIFY(view.loadRecording(dir.filePath(QStringLiteral("missing.csv"))).has_value());
    const auto error = view.loadRecording(path);
    QVERIFY2(!error, qPrintable(error.value_or(QString())));
    QCOMPARE(view.source(), SipPuffView::Source::Recording);
    QCOMPARE(view.decoded().commands.size(), std::size_t(1));
    QCOMPARE(view.decoded().commands[0].command, DriveCommand::Forward);
    QCOMPARE(view.decoded().rejected.size(), std::size_t(1));
    QCOMPARE(view.decoded().rejected[0].code, QStringLiteral("too-short"));
    auto *table = child<QTableWidget>(view, "pulseTable");
    QCOMPARE(table->rowCount(), 2);
    QCOMPARE(table->item(1, 3)->text(), QStringLiteral("rejected"));
    QVERIFY(table->item(1, 4)->text().contains(QLatin1String("shorter than the shortest window")));
    QVERIFY(child<QLabel>(view, "sourceLabel")->text().contains(QLatin1String("glitch.csv")));
}

void TstSipPuffView::thresholdRedecodes()
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("flow.csv"));
    QVERIFY(!io::writeFlowRecording(path, recordingWithGlitch()));
    ChairDocument doc;
    SipPuffView view(&doc);
    QVERIFY(!view.loadRecording(path));
    QCOMPARE(view.decoded().commands.size(), std::size_t(1));
    auto *threshold = child<QDoubleSpinBox>(view, "thresholdSpin");
    test::typeInto(threshold, QStringLiteral("60"));
    QTest::keyClick(threshold, Qt::Key_Enter);
    QCOMPARE(doc.setup().sipPuff.threshold, 0.6);
    QTRY_COMPARE(view.decoded().commands.size(), std::size_t(0)); // the 0.5 pulses never reach 0.6
    QVERIFY(view.decoded().rejected.empty());
    threshold->setValue(20.0);
    QTRY_COMPARE(view.decoded().commands.size(), std::size_t(1));
    // A hysteresis above the threshold is refused in words and not applied.
    child<QDoubleSpinBox>(view, "hysteresisSpin")->setValue(25.0);
    auto *error = child<QLabel>(view, "decoderError");
    QVERIFY(error->text().contains(QLatin1String("hysteresis must be at least 0 and below the threshold")));
    QCOMPARE(doc.setup().sipPuff.hysteresis, 0.05);
    // The windows move: with a 0.2 s short window (+/- 0.1 s) the 0.15 s glitch is a stop.
    child<QDoubleSpinBox>(view, "hysteresisSpin")->setValue(5.0);
    QVERIFY(error->text().isEmpty());
    child<QDoubleSpinBox>(view, "toleranceSpin")->setValue(0.1);
    child<QDoubleSpinBox>(view, "shortWindowSpin")->setValue(0.2);
    QCOMPARE(doc.setup().sipPuff.shortS, 0.2);
    QTRY_COMPARE(view.decoded().commands.size(), std::size_t(2));
    QCOMPARE(view.decoded().commands[1].command, DriveCommand::Stop);
}

void TstSipPuffView::liveKeyboardWithClock()
{
    ChairDocument doc;
    SipPuffView view(&doc);
    view.resize(1400, 900);
    view.show();
    double nowS = 100.0;
    view.setLiveClock([&] { return nowS; });
    child<QPushButton>(view, "liveButton")->click();
    QVERIFY(view.isLive());
    QCOMPARE(view.source(), SipPuffView::Source::Live);
    auto *pad = child<QLabel>(view, "livePad");
    nowS = 100.5;
    QTest::keyPress(pad, Qt::Key_Up);
    nowS = 101.0;
    // The keyboard's auto-repeat sends release/press pairs while the key is held: ignored.
    QKeyEvent repeatRelease(QEvent::KeyRelease, Qt::Key_Up, Qt::NoModifier, QString(), true);
    QKeyEvent repeatPress(QEvent::KeyPress, Qt::Key_Up, Qt::NoModifier, QString(), true);
    QApplication::sendEvent(pad, &repeatRelease);
    QApplication::sendEvent(pad, &repeatPress);
    nowS = 101.5;
    QTest::keyRelease(pad, Qt::Key_Up);
    nowS = 103.0;
    QTRY_COMPARE(view.decoded().commands.size(), std::size_t(1));
    QCOMPARE(view.decoded().commands[0].command, DriveCommand::Forward);
    QVERIFY(std::abs(view.decoded().commands[0].startS - 0.5) < 0.03);
    QVERIFY(std::abs(view.decoded().commands[0].durationS - 1.0) < 0.03);
    // 100 Hz samples of the live trace.
    QTRY_VERIFY(view.recording().tS.size() >= 300);
    QVERIFY(std::abs(view.recording().tS[1] - 0.01) < 1e-12);
    // A sip with S; the chair is driving forward on the floor plan meanwhile.
    QTest::keyPress(pad, Qt::Key_S);
    nowS = 104.5;
    QTest::keyRelease(pad, Qt::Key_S);
    nowS = 105.0;
    QTRY_COMPARE(view.decoded().commands.size(), std::size_t(2));
    QCOMPARE(view.decoded().commands[1].command, DriveCommand::Right);
    QTRY_VERIFY(child<FloorPlanView>(view, "floorPlanView")->currentPose().xM > 0.5);

    // Off: the live trace stays as the recording and can be saved.
    child<QPushButton>(view, "liveButton")->click();
    QVERIFY(!view.isLive());
    QCOMPARE(view.source(), SipPuffView::Source::Recording);
    QCOMPARE(view.decoded().commands.size(), std::size_t(2));
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("live.csv"));
    QVERIFY(!view.saveRecording(path));
    const auto back = io::readFlowRecording(path);
    QVERIFY(back.recording);
    QCOMPARE(back.recording->flow, view.recording().flow);
}

void TstSipPuffView::liveKeyboardRealTime()
{
    ChairDocument doc;
    SipPuffView view(&doc);
    view.show();
    child<QPushButton>(view, "liveButton")->click();
    auto *pad = child<QLabel>(view, "livePad");
    QTest::qWait(200);
    QTest::keyPress(pad, Qt::Key_P);
    QTest::qWait(500); // a 0.5 s puff: stop (0.3 .. 0.7 s)
    QTest::keyRelease(pad, Qt::Key_P);
    QTRY_COMPARE(view.decoded().commands.size(), std::size_t(1));
    QCOMPARE(view.decoded().commands[0].command, DriveCommand::Stop);
    QCOMPARE(view.decoded().commands[0].kind, PulseKind::Puff);
    child<QPushButton>(view, "liveButton")->click();
}

void TstSipPuffView::playbackShowsPoseAtTime()
{
    ChairDocument doc;
    SipPuffView view(&doc);
    view.resize(1400, 900);
    view.show();
    child<QLineEdit>(view, "sequenceEdit")->setText(QStringLiteral("forward@0, right@3"));
    QTRY_COMPARE(view.decoded().commands.size(), std::size_t(2));
    const auto &trace = view.drive().trace;
    QVERIFY(trace.size() > 400);
    auto *slider = child<QSlider>(view, "playbackSlider");
    auto *plan = child<FloorPlanView>(view, "floorPlanView");
    QCOMPARE(slider->maximum(), int(trace.size()) - 1);
    // The sample at t = 2.5 s.
    const auto at = std::find_if(trace.begin(), trace.end(), [](const DriveSample &s) { return s.tS >= 2.5 - 1e-9; });
    QVERIFY(at != trace.end());
    slider->setValue(int(at - trace.begin()));
    QCOMPARE(plan->currentPose().xM, at->pose.xM);
    QCOMPARE(plan->currentPose().headingRad, at->pose.headingRad);
    QVERIFY(at->pose.xM > 0.3);
    QVERIFY(child<QLabel>(view, "playbackStatus")->text().contains(QLatin1String("command: forward")));
    view.setPlaybackTimeS(trace.back().tS);
    QCOMPARE(plan->currentPose().headingRad, trace.back().pose.headingRad);
    QVERIFY(trace.back().pose.headingRad < -0.8); // right: clockwise
    QVERIFY(child<QLabel>(view, "playbackStatus")->text().contains(QLatin1String("command: right")));

    // Play at 4x from the start to the end.
    slider->setValue(0);
    auto *speed = child<QComboBox>(view, "playbackSpeed");
    speed->setCurrentIndex(2);
    auto *play = child<QPushButton>(view, "playButton");
    play->click();
    QVERIFY(play->isChecked());
    QTRY_VERIFY(slider->value() > 0);
    QTRY_VERIFY_WITH_TIMEOUT(!play->isChecked(), 10000);
    QCOMPARE(slider->value(), slider->maximum());
    QCOMPARE(plan->currentPose().xM, trace.back().pose.xM);
}

void TstSipPuffView::rendersInBothLanguages_data()
{
    QTest::addColumn<QString>("language");
    QTest::newRow("en") << QStringLiteral("en");
    QTest::newRow("pt_BR") << QStringLiteral("pt_BR");
}

/// The window at 1600 x 1000 on the sip-and-puff view with a sequence that has a rejected pulse;
/// REHAB_GRAB_DIR keeps the PNGs for a person to look at.
void TstSipPuffView::rendersInBothLanguages()
{
    QFETCH(QString, language);
    QVERIFY(installTranslations(language));
    {
        MainWindow window;
        window.resize(1600, 1000);
        window.tabs()->setCurrentWidget(window.wheelchairTab());
        auto *views = window.wheelchairTab()->views();
        auto *view = window.findChild<SipPuffView *>(QStringLiteral("sipPuffView"));
        QVERIFY(view);
        views->setCurrentWidget(view);
        if (language == QStringLiteral("pt_BR"))
            QCOMPARE(views->tabText(views->indexOf(view)), QStringLiteral("Sopro e sucção"));
        window.show();
        QTemporaryDir dir;
        // forward, a glitch, left, forward, right, with a little noise
        io::FlowRecording rec;
        const FlowPulse pulses[] = {{1.0, 1.0, 0.55}, {3.5, 0.15, 0.5}, {5.0, 1.0, -0.6}, {8.5, 1.0, 0.6}, {11.0, 1.5, -0.5}};
        for (int k = 0; k <= 1500; ++k) {
            const double t = k * 0.01;
            double x = 0.02 * std::sin(37.0 * t);
            for (const FlowPulse &p : pulses)
                x += flowPulseAt(p, 0.04, t);
            rec.tS.push_back(t);
            rec.flow.push_back(x);
        }
        QVERIFY(!io::writeFlowRecording(dir.filePath(QStringLiteral("flow.csv")), rec));
        QVERIFY(!view->loadRecording(dir.filePath(QStringLiteral("flow.csv"))));
        QCOMPARE(view->decoded().commands.size(), std::size_t(4));
        QCOMPARE(view->decoded().rejected.size(), std::size_t(1));
        view->setPlaybackTimeS(11.5);
        QTest::qWait(50);
        const QImage img = window.grab().toImage();
        QSet<QRgb> colours;
        for (int y = 0; y < img.height(); y += 7)
            for (int x = 0; x < img.width(); x += 7)
                colours.insert(img.pixel(x, y));
        QVERIFY(colours.size() > 20);
        const QString out = qEnvironmentVariable("REHAB_GRAB_DIR");
        if (!out.isEmpty())
            img.save(QStringLiteral("%1/sip_puff_%2.png").arg(out, language));
    }
    QVERIFY(installTranslations(QStringLiteral("en")));
}

QTEST_MAIN(TstSipPuffView)
#include "tst_sip_puff_view.moc"
