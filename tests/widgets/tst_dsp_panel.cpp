// SPDX-License-Identifier: GPL-3.0-or-later
// The wheelchair's Device view driven like a user against the in-process virtual chair over a pseudo-terminal.
#include "widget_test_util.h"

#include "core/device/audit_log.h"
#include "core/device/devsim_registry.h"
#include "core/io/chair_file.h"
#include "core/wheelchair/chair_study.h"
#include "widgets/device/dsp_panel.h"
#include "widgets/plot/strip_chart.h"
#include "widgets/spin_box.h"
#include "widgets/translations.h"
#include "widgets/wheelchair/chair_document.h"
#include "widgets/wheelchair/chair_panel.h"
#include "widgets/wheelchair/sip_puff_view.h"
#include "widgets/wheelchair/speed_loop_view.h"
#include "widgets/wheelchair/wheelchair_tab.h"

#include <QComboBox>
#include <QElapsedTimer>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QLineEdit>
#include <QPointer>
#include <QRegularExpression>
#include <QSettings>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QTabWidget>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QToolButton>
#include <QtTest>

#include <qcustomplot.h>

#include <memory>

using namespace rehab;
using namespace rehab::device;
using namespace rehab::device::dsp;
using rehab::widgets::ChairDocument;
using rehab::widgets::DspPanel;
using rehab::widgets::StripChart;

namespace {
constexpr int OpMs = 10000; ///< a push takes well under a second; generous for ASan on a shared machine

/// Clicks `button` of the next modal message box and keeps its name and text.
void answerNextBox(QMessageBox::StandardButton button, QString *name, QString *text)
{
    rehab::test::answerNextMessageBox(button, [=](QMessageBox *box) {
        *name = box->objectName();
        *text = box->text();
    });
}
} // namespace

class TestDspPanel : public QObject {
    Q_OBJECT
    QTemporaryDir m_dir;
    int m_n = 0;

    template <typename T>
    static T *child(QWidget *w, const char *name)
    {
        T *c = w->findChild<T *>(QLatin1String(name));
        if (!c)
            qFatal("no child %s", name);
        return c;
    }
    static QString text(QWidget *w, const char *label) { return child<QLabel>(w, label)->text(); }
    static void click(QWidget *w, const char *button) { QTest::mouseClick(child<QPushButton>(w, button), Qt::LeftButton); }

    /// The panel on the virtual chair with its own flash file, connected.
    void connectVirtual(DspPanel &panel, WheelchairDeviceFault fault = {})
    {
        DspPanel::VirtualOptions o;
        o.flashPath = m_dir.filePath(QStringLiteral("chair%1.flash").arg(++m_n));
        o.fault = fault;
        panel.setVirtualOptions(o);
        panel.resize(1400, 900);
        panel.show();
        QVERIFY(panel.selectPort(DspPanel::virtualPortId()));
        click(&panel, "connectButton");
        QTRY_VERIFY_WITH_TIMEOUT(!panel.busy(), OpMs); // the link answers from its own thread
        QVERIFY2(panel.isConnected(), qPrintable(text(&panel, "resultLabel")));
    }

    static void pushConfirmed(DspPanel &panel, QString *dialogText = nullptr)
    {
        QString name, body;
        answerNextBox(QMessageBox::Yes, &name, &body);
        click(&panel, "pushButton");
        QTRY_VERIFY_WITH_TIMEOUT(panel.lastPush().has_value(), OpMs);
        QCOMPARE(name, QStringLiteral("dspConfirmDialog"));
        if (dialogText)
            *dialogText = body;
    }

    static bool selectPortAndConnect(DspPanel &panel, const QString &id)
    {
        if (!panel.selectPort(id))
            return false;
        click(&panel, "connectButton");
        if (!QTest::qWaitFor([&] { return !panel.busy(); }, OpMs))
            return false;
        const bool ok = panel.isConnected();
        click(&panel, "disconnectButton");
        return ok;
    }

private slots:
    void initTestCase()
    {
        test::isolateSettings();
        // Settings and data of this process only: other test programs clear the shared ones while this one runs.
        QCoreApplication::setApplicationName(QStringLiteral("%1-%2").arg(QLatin1String("tst_dsp_panel")).arg(QCoreApplication::applicationPid()));
        QVERIFY(m_dir.isValid());
    }

    void connectShowsIdentity()
    {
        ChairDocument doc;
        DspPanel panel(&doc);
        QVERIFY(!child<QPushButton>(&panel, "pushButton")->isEnabled()); // nothing to push to yet
        connectVirtual(panel);
        const QString id = text(&panel, "identityLabel");
        QVERIFY2(id.contains(QLatin1String("VWC-0001")), qPrintable(id));
        QVERIFY(id.contains(QStringLiteral("%1.%2").arg(ProtocolMajor).arg(ProtocolMinor)));
        QVERIFY(id.contains(QString::number(paramTable().size())));
        QVERIFY(id.contains(QLatin1String("telemetry")) && id.contains(QLatin1String("flash")));
        QVERIFY(child<QPushButton>(&panel, "pushButton")->isEnabled());
        QVERIFY(!child<QPushButton>(&panel, "connectButton")->isEnabled());
        QVERIFY(panel.virtualChair());
        // The console shows the handshake's frames.
        QVERIFY(child<QPlainTextEdit>(&panel, "deviceConsole")->isHidden());
        QTest::mouseClick(child<QToolButton>(&panel, "consoleToggle"), Qt::LeftButton);
        QVERIFY(child<QPlainTextEdit>(&panel, "deviceConsole")->isVisible());
        const QString console = child<QPlainTextEdit>(&panel, "deviceConsole")->toPlainText();
        QVERIFY2(console.contains(QLatin1String("-> HELLO")) && console.contains(QLatin1String("<- IDENTITY")), qPrintable(console));
        click(&panel, "disconnectButton");
        QVERIFY(!panel.isConnected());
        QVERIFY(!panel.virtualChair());
    }

    void pushIsVerified()
    {
        ChairDocument doc;
        wheelchair::ChairSetup s = doc.setup();
        s.leftLoop.gains.kp *= 1.2;
        s.chair.maxSpeedMS = 1.1;
        doc.setSetup(s);
        DspPanel panel(&doc);
        connectVirtual(panel);
        QString dialog;
        pushConfirmed(panel, &dialog);
        for (const ParamSpec &p : paramTable())
            QVERIFY2(dialog.contains(QLatin1String(p.key)), p.key);
        QVERIFY(dialog.contains(QLatin1String("V/(rad/s)")) && dialog.contains(QLatin1String("m/s^2")));
        const DspPushResult r = *panel.lastPush();
        QVERIFY2(r.verified, qPrintable(r.error));
        const ParamValues expected = io::chairConfigOf(doc.setup()).values;
        QCOMPARE(r.expectedHash, paramSetHash(expected));
        QCOMPARE(r.flashHash, r.expectedHash);
        const QString result = text(&panel, "resultLabel");
        QVERIFY2(result.contains(QLatin1String("Verified")) && result.contains(QLatin1String("#1b7a1b")), qPrintable(result));
        auto *table = child<QTableWidget>(&panel, "pushResultsTable");
        QCOMPARE(table->rowCount(), int(paramTable().size()));
        for (int row = 0; row < table->rowCount(); ++row)
            QCOMPARE(table->item(row, 3)->text(), QStringLiteral("ok"));
        const QString hashes = text(&panel, "hashLabel");
        QVERIFY2(hashes.contains(QStringLiteral("%1").arg(r.expectedHash, 8, 16, QLatin1Char('0'))) && hashes.contains(QLatin1String("(equal)")),
                 qPrintable(hashes));
        const auto flash = WheelchairVirtualDevice::readFlashFile(panel.virtualFlashPath());
        QVERIFY(flash);
        QCOMPARE(*flash, expected);
    }

    void cancelledPushSendsNothing()
    {
        ChairDocument doc;
        DspPanel panel(&doc);
        connectVirtual(panel);
        const int framesBefore = panel.virtualChair()->status().framesReceived;
        QString name, body;
        answerNextBox(QMessageBox::Cancel, &name, &body);
        click(&panel, "pushButton");
        QTRY_COMPARE(name, QStringLiteral("dspConfirmDialog"));
        QVERIFY(!panel.lastPush());
        QCOMPARE(panel.virtualChair()->status().framesReceived, framesBefore);
        QVERIFY(!QFile::exists(panel.virtualFlashPath()));
    }

    /// A profile over its braking-distance limit is not pushed without a confirmation naming the distance and the
    /// limit: "No" sends nothing; "Yes" goes on to the usual confirmation and the push.
    void pushOverTheBrakingLimitAsksFirst_data()
    {
        QTest::addColumn<bool>("confirm");
        QTest::newRow("no: nothing sent") << false;
        QTest::newRow("yes: pushed") << true;
    }
    void pushOverTheBrakingLimitAsksFirst()
    {
        QFETCH(bool, confirm);
        ChairDocument doc;
        wheelchair::ChairSetup s = doc.setup();
        s.profiles.activeProfile().decelerationMS2 = 0.1; // 0.6 m/s: 1.8 m and more against 1 m
        doc.setSetup(s);
        const wheelchair::BrakingCheckResult expected = wheelchair::profileBrakingCheck(s, wheelchair::activeProfileOf(s));
        QVERIFY(expected.forwardOverLimit);
        DspPanel panel(&doc);
        connectVirtual(panel);
        const int framesBefore = panel.virtualChair()->status().framesReceived;
        QString name, body, pushName, pushBody;
        rehab::test::answerNextMessageBox(confirm ? QMessageBox::Yes : QMessageBox::No, [&](QMessageBox *box) {
            name = box->objectName();
            body = box->text();
            if (confirm) // then the usual confirmation of the push
                answerNextBox(QMessageBox::Yes, &pushName, &pushBody);
        });
        click(&panel, "pushButton");
        QTRY_COMPARE(name, QStringLiteral("brakingConfirmDialog"));
        const QString distance = QLocale().toString(expected.forward.stoppingDistanceM, 'f', 2) + QStringLiteral(" m");
        QVERIFY2(body.contains(distance) && body.contains(QStringLiteral("1.00 m allowed")) && body.contains(s.profiles.activeProfile().name),
                 qPrintable(body));
        if (!confirm) {
            QTest::qWait(50);
            QVERIFY(!panel.lastPush());
            QCOMPARE(panel.virtualChair()->status().framesReceived, framesBefore);
            QVERIFY(!QFile::exists(panel.virtualFlashPath()));
            return;
        }
        QTRY_VERIFY_WITH_TIMEOUT(panel.lastPush().has_value(), OpMs);
        QCOMPARE(pushName, QStringLiteral("dspConfirmDialog"));
        const DspPushResult push = *panel.lastPush();
        QVERIFY(push.verified);
        bool sent = false;
        for (const DspParamCheck &c : push.checks)
            if (c.key == QLatin1String("decel_m_s2")) {
                QCOMPARE(c.sent, double(0.1f));
                sent = c.ok;
            }
        QVERIFY(sent);
    }

    void readComparesAndUsesTheChairsValues()
    {
        ChairDocument doc;
        DspPanel panel(&doc);
        connectVirtual(panel);
        pushConfirmed(panel);
        QVERIFY(panel.lastPush()->verified);
        click(&panel, "readButton");
        auto *table = child<QTableWidget>(&panel, "compareTable");
        QTRY_COMPARE(table->rowCount(), int(paramTable().size()));
        QVERIFY2(text(&panel, "resultLabel").contains(QLatin1String("exactly")), qPrintable(text(&panel, "resultLabel")));
        QVERIFY(text(&panel, "hashLabel").contains(QLatin1String("committed")));
        auto *use = child<QPushButton>(&panel, "useChairValuesButton");
        QVERIFY(!use->isEnabled());
        // The document changes: the difference shows, highlighted, and nothing is applied without asking.
        const wheelchair::ChairSetup original = doc.setup();
        wheelchair::ChairSetup changed = original;
        changed.chair.geometry.wheelRadiusM = 0.2;
        changed.sipPuff.baselineTimeConstantS = 7.0; // the workbench's own, not the chair's
        doc.setSetup(changed);
        click(&panel, "readButton");
        QTRY_VERIFY(text(&panel, "resultLabel").contains(QLatin1String("differ from the chair: 1 ")));
        QVERIFY(text(&panel, "resultLabel").contains(QLatin1String("#b00020")));
        QCOMPARE(table->item(0, 1)->text(), QLocale().toString(double(0.2f), 'g', 7));
        QCOMPARE(table->item(0, 1)->background().color(), QColor(255, 224, 224));
        QCOMPARE(table->item(1, 1)->background().style(), Qt::NoBrush);
        QCOMPARE(doc.setup().chair.geometry.wheelRadiusM, 0.2);
        QVERIFY(use->isEnabled() && use->isVisible());
        click(&panel, "useChairValuesButton");
        QCOMPARE(io::chairConfigOf(doc.setup()).values, io::chairConfigOf(original).values);
        QCOMPARE(doc.setup().chair.geometry.wheelRadiusM, double(float(original.chair.geometry.wheelRadiusM)));
        QCOMPARE(doc.setup().sipPuff.baselineTimeConstantS, 7.0);
        QTRY_VERIFY(text(&panel, "resultLabel").contains(QLatin1String("exactly")));
    }

    void telemetryPlotsAndTheFlowSensor()
    {
        ChairDocument doc;
        DspPanel panel(&doc);
        connectVirtual(panel);
        auto *left = child<StripChart>(&panel, "leftWheelPlot");
        QCOMPARE(left->pointCount(1), 0);
        int redraws = 0;
        connect(&panel, &DspPanel::telemetryRedrawn, this, [&](double) { ++redraws; });
        click(&panel, "telemetryButton");
        QTRY_VERIFY(panel.telemetryOn());
        QTRY_VERIFY_WITH_TIMEOUT(left->pointCount(1) > 10, 3000);
        const int first = left->pointCount(1);
        QTRY_VERIFY_WITH_TIMEOUT(left->pointCount(1) > first + 10, 3000);
        QCOMPARE(child<StripChart>(&panel, "flowPlot")->pointCount(0), child<StripChart>(&panel, "flowPlot")->pointCount(1));
        QVERIFY(child<StripChart>(&panel, "dutyPlot")->pointCount(0) > 0);
        // A held puff of 1 s is "forward"; the exact pulse of "left" follows.
        auto *puff = child<QPushButton>(&panel, "puffButton");
        QVERIFY(puff->isVisible());
        QTest::mousePress(puff, Qt::LeftButton);
        QTest::qWait(1000);
        QTest::mouseRelease(puff, Qt::LeftButton);
        QVERIFY(text(&panel, "flowHeldLabel").contains(QLatin1String("puffed for")));
        QTRY_VERIFY_WITH_TIMEOUT(text(&panel, "lastCommandLabel").contains(QLatin1String("Forward")), 3000);
        click(&panel, "pulseLeftButton");
        QTRY_VERIFY_WITH_TIMEOUT(text(&panel, "lastCommandLabel").contains(QLatin1String("Left")), 3000);
        const TelemetryStats s = panel.recorder().stats(1e9);
        QCOMPARE(int(s.commandCount), 2);
        QCOMPARE(int(s.gaps), 0);
        QVERIFY2(text(&panel, "telemetryRateLabel").contains(QLatin1String("samples/s")), qPrintable(text(&panel, "telemetryRateLabel")));
        QVERIFY(text(&panel, "telemetryCountersLabel").contains(QLatin1String("gaps 0")));
        // Redrawn by the timer at about 25 frames a second, not once per sample.
        QVERIFY2(redraws < s.received, qPrintable(QStringLiteral("%1 redraws, %2 samples").arg(redraws).arg(s.received)));
        QVERIFY(redraws > 10);
        click(&panel, "telemetryButton");
        QTRY_VERIFY(!panel.telemetryOn() && !panel.busy());
        // The hidden console keeps the lines; they are laid out when it is opened.
        QTest::mouseClick(child<QToolButton>(&panel, "consoleToggle"), Qt::LeftButton);
        QVERIFY(child<QPlainTextEdit>(&panel, "deviceConsole")->toPlainText().contains(QLatin1String("TELEMETRY_DATA frames")));
    }

    void linkLostDuringPushIsRed()
    {
        ChairDocument doc;
        DspPanel panel(&doc);
        connectVirtual(panel, *parseWheelchairDeviceFault(QStringLiteral("disconnect:3")));
        pushConfirmed(panel);
        QVERIFY(!panel.lastPush()->verified);
        const QString result = text(&panel, "resultLabel");
        QVERIFY2(result.contains(QLatin1String("NOT verified")) && result.contains(QLatin1String("#b00020"))
                     && result.contains(QLatin1String("Nothing was committed")),
                 qPrintable(result));
        QTRY_VERIFY(!panel.isConnected());
        // the push's result and the lost link arrive from the link's thread in either order
        QTRY_VERIFY(text(&panel, "resultLabel").contains(QLatin1String("Connect again")));
        QVERIFY(child<QPushButton>(&panel, "connectButton")->isEnabled());
        QVERIFY(!QFile::exists(panel.virtualFlashPath()));
    }

    void chairThatStopsAnsweringIsRed()
    {
        ChairDocument doc;
        DspPanel panel(&doc);
        connectVirtual(panel, *parseWheelchairDeviceFault(QStringLiteral("stop:2"))); // HELLO 0, TELEMETRY 1
        click(&panel, "telemetryButton");
        QTRY_VERIFY_WITH_TIMEOUT(panel.recorder().size() > 5, 3000);
        click(&panel, "readButton"); // frame 2: the chair hangs
        QTRY_VERIFY_WITH_TIMEOUT(!panel.busy(), OpMs);
        const QString result = text(&panel, "resultLabel");
        QVERIFY2(result.contains(QLatin1String("could not be read")) && result.contains(QLatin1String("no answer"))
                     && result.contains(QLatin1String("#b00020")),
                 qPrintable(result));
        QTRY_VERIFY_WITH_TIMEOUT(text(&panel, "telemetryStatusLabel").contains(QLatin1String("No telemetry for")), 3000);
    }

    void guiThreadBlockedInTheMiddleOfAPush()
    {
        // The link runs on its own thread: a GUI thread that stops for 2 s (a long redraw, a slow disk) costs nothing.
        ChairDocument doc;
        wheelchair::ChairSetup s = doc.setup();
        s.rightLoop.gains.ki *= 1.3;
        doc.setSetup(s);
        DspPanel panel(&doc);
        connectVirtual(panel);
        int blockedAt = -1;
        int total = 0;
        connect(&panel, &DspPanel::pushProgress, this, [&](int done, int all) {
            total = all;
            if (blockedAt < 0 && done >= 10) {
                blockedAt = done;
                QElapsedTimer busy;
                busy.start();
                while (busy.elapsed() < 2000) {
                } // a busy sleep: no event is handled on this thread meanwhile
            }
        });
        pushConfirmed(panel);
        QVERIFY(blockedAt >= 10 && blockedAt < total);
        const DspPushResult r = *panel.lastPush();
        QVERIFY2(r.verified, qPrintable(r.error));
        QCOMPARE(r.retries, 0); // not one answer was missed while the GUI thread slept
        QCOMPARE(*WheelchairVirtualDevice::readFlashFile(panel.virtualFlashPath()), io::chairConfigOf(doc.setup()).values);
    }

    void closedInTheMiddleOfAPushIsAudited()
    {
        QFile::remove(defaultAuditLogPath());
        ChairDocument doc;
        auto *panel = new DspPanel(&doc);
        // The chair hangs at the 10th write (frame 0 is HELLO): the push is surely still writing when the window goes.
        connectVirtual(*panel, *parseWheelchairDeviceFault(QStringLiteral("stop:10")));
        const QString flash = panel->virtualFlashPath();
        QPointer<DspPanel> alive(panel);
        connect(panel, &DspPanel::pushProgress, this, [&](int done, int) {
            if (done == 5 && alive)
                QTimer::singleShot(0, this, [&] { delete alive.data(); }); // the window closes, the push not finished
        });
        panel->setConfirmation([](const QString &, const QString &) { return true; });
        click(panel, "pushButton");
        QTRY_VERIFY_WITH_TIMEOUT(!alive, OpMs);
        QFile log(defaultAuditLogPath());
        QVERIFY(log.open(QIODevice::ReadOnly));
        const QList<QByteArray> lines = log.readAll().trimmed().split('\n');
        const QJsonObject e = QJsonDocument::fromJson(lines.last()).object();
        QCOMPARE(e.value(QStringLiteral("action")).toString(), QStringLiteral("push"));
        QCOMPARE(e.value(QStringLiteral("result")).toString(), QStringLiteral("interrupted"));
        const QJsonObject d = e.value(QStringLiteral("details")).toObject();
        QCOMPARE(d.value(QStringLiteral("device")).toString(), QStringLiteral("wheelchair-dsp"));
        QVERIFY(d.value(QStringLiteral("closedDuringPush")).toBool());
        QCOMPARE(d.value(QStringLiteral("parameters")).toObject().size(), int(paramTable().size()));
        const QString message = e.value(QStringLiteral("message")).toString();
        QVERIFY2(message.contains(QLatin1String("The window was closed during the push")), qPrintable(message));
        // Stopped while writing: the audit says so, and the flash was indeed never written.
        QCOMPARE(d.value(QStringLiteral("stage")).toString(), QStringLiteral("writing"));
        const QRegularExpressionMatch m =
            QRegularExpression(QStringLiteral("(\\d+) of %1 values confirmed").arg(paramTable().size())).match(message);
        QVERIFY2(m.hasMatch() && m.captured(1).toInt() >= 5 && m.captured(1).toInt() < int(paramTable().size())
                     && message.contains(QLatin1String("nothing was committed")),
                 qPrintable(message));
        QVERIFY(!QFile::exists(flash));
    }

    void portListTakesATypedLinkAndRemembersIt()
    {
        QSettings().remove(QStringLiteral("device/wheelchairRecentPorts"));
        // A chair served like `rehabctl devsim wheelchair --link PATH`, outside the panel.
        WheelchairDeviceParams p;
        p.linkPath = m_dir.filePath(QStringLiteral("typed-chair"));
        p.flashPath = m_dir.filePath(QStringLiteral("typed.flash"));
        p.serial = "VWC-TYPED";
        WheelchairVirtualDevice chair;
        QVERIFY(!chair.start(p));
        {
            ChairDocument doc;
            DspPanel panel(&doc);
            panel.show();
            auto *combo = child<QComboBox>(&panel, "portCombo");
            QVERIFY(combo->isEditable());
            combo->lineEdit()->clear();
            QTest::keyClicks(combo->lineEdit(), p.linkPath);
            click(&panel, "connectButton");
            QTRY_VERIFY_WITH_TIMEOUT(!panel.busy(), OpMs);
            QVERIFY2(panel.isConnected(), qPrintable(text(&panel, "resultLabel")));
            QVERIFY(text(&panel, "identityLabel").contains(QLatin1String("VWC-TYPED")));
            QVERIFY(!panel.virtualChair());
            click(&panel, "disconnectButton");
        }
        ChairDocument doc;
        DspPanel again(&doc);
        auto *combo = child<QComboBox>(&again, "portCombo");
        const int i = combo->findData(p.linkPath);
        QVERIFY(i >= 0);
        QVERIFY2(combo->itemText(i).contains(QLatin1String("used recently")), qPrintable(combo->itemText(i)));
        chair.stop();
    }

    void runningDevsimLinksAreListed()
    {
        QTemporaryDir registry;
        qputenv("REHAB_DEVSIM_DIR", registry.path().toLocal8Bit());
        WheelchairDeviceParams p;
        p.linkPath = m_dir.filePath(QStringLiteral("announced-chair"));
        WheelchairVirtualDevice chair;
        QVERIFY(!chair.start(p));
        const auto running = announceDevsimLink({QStringLiteral("wheelchair"), p.linkPath, chair.slaveName(), QCoreApplication::applicationPid()});
        QVERIFY(running);
        // One whose process is gone (killed without cleaning up): not listed, and its file is removed.
        const auto stale = announceDevsimLink({QStringLiteral("wheelchair"), p.linkPath, QStringLiteral("/dev/pts/999"), 0x7ffffff0});
        QVERIFY(stale);
        // A stimulator's link is not a chair's.
        const auto pic = announceDevsimLink({QStringLiteral("pic18f4520"), p.linkPath, chair.slaveName(), QCoreApplication::applicationPid() + 0});
        QVERIFY(pic && *pic != *running);
        ChairDocument doc;
        DspPanel panel(&doc);
        auto *combo = child<QComboBox>(&panel, "portCombo");
        const int i = combo->findData(p.linkPath);
        QVERIFY(i >= 0);
        QVERIFY2(combo->itemText(i).contains(QLatin1String("rehabctl devsim")) && combo->itemText(i).contains(chair.slaveName()),
                 qPrintable(combo->itemText(i)));
        QCOMPARE(int(runningDevsimLinks(QStringLiteral("wheelchair")).size()), 1);
        QVERIFY(!QFile::exists(*stale));
        QVERIFY(selectPortAndConnect(panel, p.linkPath));
        withdrawDevsimLink(*running);
        withdrawDevsimLink(*pic);
        QVERIFY(runningDevsimLinks().empty());
        qunsetenv("REHAB_DEVSIM_DIR");
    }

    void parameterNamesAreShownWhole()
    {
        ChairDocument doc;
        DspPanel panel(&doc);
        connectVirtual(panel);
        pushConfirmed(panel);
        auto *table = child<QTableWidget>(&panel, "pushResultsTable");
        QVERIFY(table->isVisible());
        const QFontMetrics fm(table->font());
        // the first clipped name, or nothing; the rows take their wrapped height once the columns have their widths
        const auto clipped = [&]() -> QString {
            for (int row = 0; row < table->rowCount(); ++row) {
                const QTableWidgetItem *name = table->item(row, 0);
                const QRect cell = table->visualItemRect(name).adjusted(3, 0, -3, 0); // the delegate's text margins
                const QRect need = fm.boundingRect(QRect(0, 0, cell.width(), 10000), Qt::TextWordWrap, name->text());
                if (need.width() > cell.width() || need.height() > cell.height())
                    return QStringLiteral("%1: needs %2x%3, the cell is %4x%5")
                        .arg(name->text())
                        .arg(need.width())
                        .arg(need.height())
                        .arg(cell.width())
                        .arg(cell.height());
            }
            return QString();
        };
        QTRY_VERIFY2(clipped().isEmpty(), qPrintable(clipped()));
    }

    void wrongEntryInAChairViewBlocksThePush_data()
    {
        QTest::addColumn<QString>("view");
        QTest::addColumn<QString>("field");
        QTest::addColumn<QString>("typed");
        QTest::newRow("chair panel: wheel radius") << QStringLiteral("chair") << QStringLiteral("wheelRadiusSpin")
                                                   << QStringLiteral("9");
        QTest::newRow("speed loops: Kp") << QStringLiteral("speedLoop") << QStringLiteral("leftKpSpin")
                                         << QStringLiteral("5000");
        QTest::newRow("speed loops: Ts") << QStringLiteral("speedLoop") << QStringLiteral("rightTsSpin")
                                         << QStringLiteral("0");
        QTest::newRow("sip-and-puff: threshold") << QStringLiteral("sipPuff") << QStringLiteral("thresholdSpin")
                                                 << QStringLiteral("200");
    }

    /// A red field in a view of the chair (an entry out of range, kept and not used) blocks the push: the chair must
    /// not get the last valid value while the screen shows something else.
    void wrongEntryInAChairViewBlocksThePush()
    {
        QFETCH(QString, view);
        QFETCH(QString, field);
        QFETCH(QString, typed);
        ChairDocument doc;
        std::unique_ptr<QWidget> editor;
        if (view == QLatin1String("chair"))
            editor = std::make_unique<widgets::ChairPanel>(&doc);
        else if (view == QLatin1String("speedLoop"))
            editor = std::make_unique<widgets::SpeedLoopView>(&doc);
        else
            editor = std::make_unique<widgets::SipPuffView>(&doc);
        DspPanel panel(&doc);
        connectVirtual(panel);
        auto *box = child<widgets::CheckedSpinBox>(editor.get(), qPrintable(field));
        editor->show();
        const QString valid = box->entry();
        test::typeInto(box, typed);
        QVERIFY(!box->isAcceptable());
        QVERIFY(!doc.wrongEntries().isEmpty());
        const auto before = WheelchairVirtualDevice::readFlashFile(panel.virtualFlashPath());
        bool asked = false;
        panel.setConfirmation([&](const QString &, const QString &) { return asked = true; });
        click(&panel, "pushButton");
        QVERIFY(!asked);
        QVERIFY(!panel.busy());
        QVERIFY(!panel.lastPush().has_value());
        const QString result = text(&panel, "resultLabel");
        QVERIFY2(result.contains(QLatin1String("wrong entry")) && result.contains(QLatin1String("Nothing was sent")), qPrintable(result));
        QVERIFY2(result.contains(box->fieldName()), qPrintable(result));
        QCOMPARE(WheelchairVirtualDevice::readFlashFile(panel.virtualFlashPath()), before);
        // Corrected, it goes.
        test::typeInto(box, valid);
        QVERIFY(box->isAcceptable());
        QVERIFY(doc.wrongEntries().isEmpty());
        click(&panel, "pushButton");
        QTRY_VERIFY_WITH_TIMEOUT(panel.lastPush().has_value(), OpMs);
        QVERIFY(asked);
        QVERIFY2(panel.lastPush()->verified, qPrintable(panel.lastPush()->error));
    }

    void isTheDeviceViewOfTheWheelchairTab()
    {
        widgets::WheelchairTab tab;
        auto *views = tab.findChild<QTabWidget *>(QStringLiteral("wheelchairViews"));
        QVERIFY(views);
        const int i = views->count() - 1;
        QCOMPARE(views->tabText(i), QStringLiteral("Device"));
        QCOMPARE(views->widget(i)->objectName(), QStringLiteral("dspPanel"));
    }

    void screenshotsInBothLanguages()
    {
        // Connected, after a push, with telemetry; saved for a person to look at when REHAB_SCREENSHOT_DIR is set.
        const QString dir = qEnvironmentVariable("REHAB_SCREENSHOT_DIR");
        int shot = 0;
        for (const QString &lang : {QStringLiteral("en"), QStringLiteral("pt_BR")})
        for (const QSize size : {QSize(1280, 800), QSize(1920, 1080)}) {
            QVERIFY(widgets::installTranslations(lang));
            widgets::WheelchairTab tab;
            tab.resize(size);
            auto *panel = child<DspPanel>(&tab, "dspPanel");
            auto *views = child<QTabWidget>(&tab, "wheelchairViews");
            views->setCurrentWidget(panel);
            tab.show();
            QVERIFY(QTest::qWaitForWindowExposed(&tab));
            DspPanel::VirtualOptions o;
            o.flashPath = m_dir.filePath(QStringLiteral("shot-%1.flash").arg(++shot));
            panel->setVirtualOptions(o);
            QVERIFY(panel->selectPort(DspPanel::virtualPortId()));
            click(panel, "connectButton");
            QTRY_VERIFY_WITH_TIMEOUT(panel->isConnected(), OpMs);
            if (lang == QLatin1String("pt_BR"))
                QVERIFY2(text(panel, "resultLabel").contains(QStringLiteral("Conectado à cadeira de rodas virtual")),
                         qPrintable(text(panel, "resultLabel")));
            panel->setConfirmation([](const QString &, const QString &) { return true; });
            click(panel, "pushButton");
            QTRY_VERIFY_WITH_TIMEOUT(panel->lastPush().has_value(), OpMs);
            QVERIFY(panel->lastPush()->verified);
            click(panel, "telemetryButton");
            QTest::qWait(200);
            panel->virtualChair()->sendPulse(wheelchair::DriveCommand::Forward);
            QTest::qWait(1500);
            panel->virtualChair()->sendPulse(wheelchair::DriveCommand::Left);
            QTest::qWait(1300);
            QTRY_VERIFY(child<StripChart>(panel, "flowPlot")->pointCount(0) > 100);
            // With the frames console open: the plots are shorter and their legends must still leave the data free.
            QTest::mouseClick(child<QToolButton>(panel, "consoleToggle"), Qt::LeftButton);
            QTest::qWait(3 * DspPanel::RedrawIntervalMs);
            for (const char *name : {"leftWheelPlot", "rightWheelPlot", "dutyPlot", "flowPlot"}) {
                auto *plot = child<StripChart>(panel, name)->findChild<QCustomPlot *>(QStringLiteral("customPlot"));
                const double legendBottom = plot->legend->outerRect().bottom();
                for (int g = 0; g < plot->graphCount(); ++g) {
                    if (plot->graph(g)->valueAxis() != plot->yAxis)
                        continue;
                    bool found = false;
                    const QCPRange r = plot->graph(g)->data()->valueRange(found);
                    if (found)
                        QVERIFY2(plot->yAxis->coordToPixel(r.upper) > legendBottom,
                                 qPrintable(QStringLiteral("%1: data at %2 px, legend down to %3 px")
                                                .arg(QLatin1String(name))
                                                .arg(plot->yAxis->coordToPixel(r.upper))
                                                .arg(legendBottom)));
                }
            }
            const QImage image = tab.grab().toImage();
            QCOMPARE(image.size(), tab.size()); // at least the tab's minimum size (wider than 1280 in pt_BR)
            if (lang == QLatin1String("pt_BR"))
                QVERIFY2(text(panel, "resultLabel").contains(QLatin1String("Verificado")), qPrintable(text(panel, "resultLabel")));
            if (!dir.isEmpty())
                QVERIFY(image.save(QStringLiteral("%1/dsp-panel-%2-%3x%4.png").arg(dir, lang).arg(size.width()).arg(size.height())));
            click(panel, "disconnectButton");
        }
        QVERIFY(widgets::installTranslations(QStringLiteral("en")));
    }
};

QTEST_MAIN(TestDspPanel)
#include "tst_dsp_panel.moc"
