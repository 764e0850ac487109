// SPDX-License-Identifier: GPL-3.0-or-later
// The language switch after every view of both tabs was shown: no crash, the study and chair kept, every view usable.
#include "widget_test_util.h"

#include "widgets/device/dsp_panel.h"
#include "widgets/device/pic18_panel.h"
#include "widgets/eenm/eenm_tab.h"
#include "widgets/plot/frequency_view.h"
#include "widgets/plot/response_plot.h"
#include "widgets/eenm/robustness_view.h"
#include "widgets/main_window.h"
#include "widgets/translations.h"
#include "widgets/wheelchair/chair_document.h"
#include "widgets/wheelchair/motion_view.h"
#include "widgets/wheelchair/sip_puff_view.h"
#include "widgets/wheelchair/speed_loop_view.h"
#include "widgets/wheelchair/wheelchair_tab.h"

#include <QAction>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLineEdit>
#include <QMenu>
#include <QMenuBar>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QtTest>

using namespace rehab;
using rehab::test::child;
using rehab::widgets::MainWindow;

namespace {
constexpr int RunMs = 20000; ///< a robustness or fatigue run, a connection: well under a second, generous for ASan

QTabWidget *eenmViews(MainWindow &w) { return child<QTabWidget>(w.eenmTab(), QStringLiteral("eenmViews")); }
QTabWidget *chairViews(MainWindow &w) { return w.wheelchairTab()->views(); }
} // namespace

class TestLanguageSwitch : public QObject {
    Q_OBJECT
    QTemporaryDir m_dir;
    int m_flashFiles = 0;

    /// The Device view runs its virtual chair on a flash file of this test, not the user's.
    void isolateVirtualChair(MainWindow &w)
    {
        widgets::DspPanel::VirtualOptions o;
        o.flashPath = m_dir.filePath(QStringLiteral("chair%1.flash").arg(++m_flashFiles));
        child<widgets::DspPanel>(&w, QStringLiteral("dspPanel"))->setVirtualOptions(o);
    }

    /// Shows each view of both tabs in turn, as a user looking around; ends on the Wheelchair tab's Device view.
    static void showEveryView(MainWindow &w)
    {
        w.tabs()->setCurrentWidget(w.eenmTab());
        for (int i = 0; i < eenmViews(w)->count(); ++i) {
            eenmViews(w)->setCurrentIndex(i);
            QTRY_VERIFY(eenmViews(w)->widget(i)->isVisible());
            QTest::qWait(1); // painted once
        }
        w.tabs()->setCurrentWidget(w.wheelchairTab());
        for (int i = 0; i < chairViews(w)->count(); ++i) {
            chairViews(w)->setCurrentIndex(i);
            QTRY_VERIFY(chairViews(w)->widget(i)->isVisible());
            QTest::qWait(1);
        }
        QCOMPARE(chairViews(w)->currentWidget()->objectName(), QStringLiteral("dspPanel"));
    }

    /// Language > the language, clicked in the menu as a user does (the menu is rebuilt under the click).
    static void switchTo(MainWindow &w, const QString &code, const QString &fileMenu)
    {
        QAction *a = w.findChild<QAction *>(QStringLiteral("actionLanguage_%1").arg(code));
        QVERIFY(a);
        auto *menu = qobject_cast<QMenu *>(a->parent());
        QVERIFY(menu);
        QMenuBar *bar = w.menuBar();
        QTest::mouseClick(bar, Qt::LeftButton, {}, bar->actionGeometry(menu->menuAction()).center());
        QTRY_VERIFY(menu->isVisible());
        QTest::mouseMove(menu, menu->actionGeometry(a).center());
        QTRY_COMPARE(menu->activeAction(), a);
        QTest::mouseClick(menu, Qt::LeftButton, {}, menu->actionGeometry(a).center());
        QCOMPARE(widgets::currentLanguage(), code);
        QCOMPARE(w.menuBar()->actions().first()->text(), fileMenu);
        QCoreApplication::processEvents(); // what the old widgets left queued runs now
        QTest::qWait(50);
    }

private slots:
    void initTestCase()
    {
        test::isolateSettings();
        QVERIFY(m_dir.isValid());
    }
    void init()
    {
        QSettings().clear();
        widgets::installTranslations(QStringLiteral("en"));
    }
    void cleanup() { widgets::installTranslations(QStringLiteral("en")); }

    void everyViewWorksAfterSwitchingBothWays_data()
    {
        QTest::addColumn<bool>("connected");
        QTest::addColumn<bool>("telemetry");
        QTest::newRow("not connected") << false << false;
        QTest::newRow("virtual chair connected") << true << false;
        QTest::newRow("virtual chair sending telemetry") << true << true;
    }

    void everyViewWorksAfterSwitchingBothWays()
    {
        QFETCH(bool, connected);
        QFETCH(bool, telemetry);
        MainWindow w;
        w.resize(1280, 800);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        isolateVirtualChair(w);

        // A patient and a chair of our own, both modified and not saved.
        child<QDoubleSpinBox>(w.eenmTab(), QStringLiteral("betaSpin"))->setValue(27.0);
        w.eenmTab()->designNow();
        QVERIFY(w.eenmTab()->isModified());
        auto *chairName = child<QLineEdit>(w.wheelchairTab(), QStringLiteral("chairNameEdit"));
        chairName->selectAll();
        QTest::keyClicks(chairName, QStringLiteral("Cadeira 7"));
        wheelchair::ChairSetup chair = w.wheelchairTab()->document()->setup();
        chair.leftLoop.gains.kp *= 1.25;
        w.wheelchairTab()->document()->setSetup(chair);
        w.wheelchairTab()->document()->setModified(true);
        chair = w.wheelchairTab()->document()->setup();
        QCOMPARE(chair.name, QStringLiteral("Cadeira 7"));

        showEveryView(w);
        if (connected) {
            auto *dsp = child<widgets::DspPanel>(&w, QStringLiteral("dspPanel"));
            QVERIFY(dsp->selectPort(widgets::DspPanel::virtualPortId()));
            QTest::mouseClick(child<QPushButton>(dsp, QStringLiteral("connectButton")), Qt::LeftButton);
            QTRY_VERIFY_WITH_TIMEOUT(dsp->isConnected(), RunMs);
            if (telemetry) {
                QTest::mouseClick(child<QPushButton>(dsp, QStringLiteral("telemetryButton")), Qt::LeftButton);
                QTRY_VERIFY_WITH_TIMEOUT(dsp->telemetryOn(), RunMs);
                QTRY_VERIFY_WITH_TIMEOUT(dsp->recorder().stats(1e9).received > 5, RunMs);
            }
        }

        switchTo(w, QStringLiteral("pt_BR"), QStringLiteral("&Arquivo"));
        showEveryView(w);
        isolateVirtualChair(w);
        switchTo(w, QStringLiteral("en"), QStringLiteral("&File"));

        // The study and the chair survived, still modified, the view where it was.
        QCOMPARE(w.eenmTab()->studySpec().patient.beta, 27.0);
        QVERIFY(w.eenmTab()->isModified());
        QCOMPARE(w.wheelchairTab()->document()->setup().name, QStringLiteral("Cadeira 7"));
        QCOMPARE(w.wheelchairTab()->document()->setup().leftLoop.gains.kp, chair.leftLoop.gains.kp);
        QVERIFY(w.wheelchairTab()->document()->isModified());
        QCOMPARE(w.tabs()->currentWidget(), w.wheelchairTab());
        isolateVirtualChair(w);

        // Each view again: an edit that makes it recompute, or a click.
        w.tabs()->setCurrentWidget(w.eenmTab());
        QTabWidget *ev = eenmViews(w);
        ev->setCurrentIndex(0);
        {
            QSignalSpy designed(w.eenmTab(), &widgets::EenmTab::designed);
            const QString kpBefore = child<QLineEdit>(w.eenmTab(), QStringLiteral("kpEdit"))->text();
            child<QDoubleSpinBox>(w.eenmTab(), QStringLiteral("betaSpin"))->setValue(30.0);
            QTRY_VERIFY(designed.count() > 0);
            QCOMPARE(w.eenmTab()->studySpec().patient.beta, 30.0);
            QVERIFY(child<QLineEdit>(w.eenmTab(), QStringLiteral("kpEdit"))->text() != kpBefore);
        }
        {
            // the Frequency view follows the edits after the switch
            auto *fq = w.eenmTab()->frequencyView();
            ev->setCurrentWidget(fq);
            QTRY_VERIFY(fq->isVisible());
            const QStringList before = fq->shownValues();
            // (xi, not beta: the design divides the gains by beta, and the loop C G stays the same)
            child<QDoubleSpinBox>(w.eenmTab(), QStringLiteral("xiSpin"))->setValue(0.5);
            QTRY_VERIFY(fq->shownValues() != before);
            QCOMPARE(fq->magnitudePlot()->markers().at(0).x, *w.eenmTab()->result().margins.gainCrossoverRadS);
        }
        {
            auto *rv = w.eenmTab()->robustnessView();
            ev->setCurrentWidget(rv);
            QTRY_VERIFY(rv->isVisible());
            child<QDoubleSpinBox>(rv, QStringLiteral("robustnessSamplesSpin"))->setValue(40);
            QSignalSpy done(rv, &widgets::RobustnessView::finished);
            QTest::mouseClick(child<QPushButton>(rv, QStringLiteral("robustnessRunButton")), Qt::LeftButton);
            QTRY_COMPARE_WITH_TIMEOUT(done.count(), 1, RunMs);
        }
        {
            auto *fv = w.eenmTab()->fatigueView();
            ev->setCurrentWidget(fv);
            QTRY_VERIFY(fv->isVisible());
            QSignalSpy done(fv, &widgets::FatigueView::finished);
            QTest::mouseClick(child<QPushButton>(fv, QStringLiteral("fatigueRunButton")), Qt::LeftButton);
            QTRY_COMPARE_WITH_TIMEOUT(done.count(), 1, RunMs);
        }
        {
            auto *pic = child<widgets::Pic18Panel>(w.eenmTab(), QStringLiteral("pic18Panel"));
            auto *stimulator = child<QTabWidget>(w.eenmTab(), QStringLiteral("stimulatorViews"));
            ev->setCurrentWidget(stimulator);
            stimulator->setCurrentWidget(pic);
            QTRY_VERIFY(pic->isVisible());
            auto *ports = child<QComboBox>(pic, QStringLiteral("portCombo"));
            ports->clear();
            QTest::mouseClick(child<QPushButton>(pic, QStringLiteral("refreshPortsButton")), Qt::LeftButton);
            QVERIFY(ports->findData(widgets::Pic18Panel::virtualPortId()) >= 0);
            QVERIFY(pic->selectPort(widgets::Pic18Panel::virtualPortId()));
        }

        w.tabs()->setCurrentWidget(w.wheelchairTab());
        QTabWidget *cv = chairViews(w);
        {
            auto *speed = child<widgets::SpeedLoopView>(&w, QStringLiteral("speedLoopView"));
            cv->setCurrentWidget(speed);
            QTRY_VERIFY(speed->isVisible());
            const std::vector<double> speedBefore = speed->lastStep(wheelchair::MotorSide::Left).speedRadS;
            QVERIFY(!speedBefore.empty());
            const double kp = chair.leftLoop.gains.kp * 0.5;
            child<QDoubleSpinBox>(speed, QStringLiteral("leftKpSpin"))->setValue(kp);
            QTRY_COMPARE(w.wheelchairTab()->document()->setup().leftLoop.gains.kp, child<QDoubleSpinBox>(speed, QStringLiteral("leftKpSpin"))->value());
            QTRY_VERIFY(speed->lastStep(wheelchair::MotorSide::Left).speedRadS != speedBefore);
        }
        {
            auto *motion = child<widgets::MotionView>(&w, QStringLiteral("motionView"));
            cv->setCurrentWidget(motion);
            QTRY_VERIFY(motion->isVisible());
            QSignalSpy recomputed(motion, &widgets::MotionView::recomputed);
            auto *duration = child<QDoubleSpinBox>(motion, QStringLiteral("motionDuration"));
            duration->setValue(duration->value() + 1.0);
            QTRY_VERIFY(recomputed.count() > 0);
        }
        {
            auto *sip = child<widgets::SipPuffView>(&w, QStringLiteral("sipPuffView"));
            cv->setCurrentWidget(sip);
            QTRY_VERIFY(sip->isVisible());
            child<QLineEdit>(sip, QStringLiteral("sequenceEdit"))->setText(QStringLiteral("forward@0, stop@3"));
            QTRY_COMPARE(sip->decoded().commands.size(), std::size_t(2));
            QCOMPARE(sip->decoded().commands[0].command, wheelchair::DriveCommand::Forward);
        }
        {
            auto *dsp = child<widgets::DspPanel>(&w, QStringLiteral("dspPanel"));
            cv->setCurrentWidget(dsp);
            QTRY_VERIFY(dsp->isVisible());
            // the link is handed to the rebuilt view: a chair connected before the switches still is
            QCOMPARE(dsp->isConnected(), connected);
            if (connected) {
                QTest::mouseClick(child<QPushButton>(dsp, QStringLiteral("disconnectButton")), Qt::LeftButton);
                QTRY_VERIFY_WITH_TIMEOUT(!dsp->isConnected(), RunMs);
            }
            QVERIFY(dsp->selectPort(widgets::DspPanel::virtualPortId()));
            QTest::mouseClick(child<QPushButton>(dsp, QStringLiteral("connectButton")), Qt::LeftButton);
            QTRY_VERIFY_WITH_TIMEOUT(dsp->isConnected(), RunMs);
            QTest::mouseClick(child<QPushButton>(dsp, QStringLiteral("telemetryButton")), Qt::LeftButton);
            QTRY_VERIFY_WITH_TIMEOUT(dsp->telemetryOn(), RunMs); // answered: the panel is no longer busy
            const long long before = dsp->recorder().stats(1e9).received; // it keeps the samples of before
            QTRY_VERIFY_WITH_TIMEOUT(dsp->recorder().stats(1e9).received > before + 5, RunMs);
            QTest::mouseClick(child<QPushButton>(dsp, QStringLiteral("disconnectButton")), Qt::LeftButton);
            QTRY_VERIFY_WITH_TIMEOUT(!dsp->isConnected(), RunMs);
        }
        // Once more both ways after all that, with the Device view used: still alive.
        switchTo(w, QStringLiteral("pt_BR"), QStringLiteral("&Arquivo"));
        switchTo(w, QStringLiteral("en"), QStringLiteral("&File"));
        QCOMPARE(w.eenmTab()->studySpec().patient.beta, 30.0);
    }
};

QTEST_MAIN(TestLanguageSwitch)
#include "tst_language_switch.moc"
