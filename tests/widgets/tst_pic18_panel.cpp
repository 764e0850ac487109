// SPDX-License-Identifier: GPL-3.0-or-later
// The device panel driven like a user against the in-process virtual PIC18F4520: push, verify, faults, cancel, read.
#include "widget_test_util.h"

#include "core/device/audit_log.h"
#include "widgets/device/pic18_panel.h"
#include "widgets/eenm/eenm_tab.h"
#include "widgets/translations.h"

#include <QComboBox>
#include <QElapsedTimer>
#include <QDir>
#include <QFile>
#include <QGuiApplication>
#include <QImage>
#include <QLabel>
#include <QPlainTextEdit>
#include <QProcess>
#include <QJsonDocument>
#include <QLineEdit>
#include <QSettings>
#include <QJsonObject>
#include <QPointer>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalSpy>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QtTest>

using namespace rehab;
using namespace rehab::device;
using rehab::widgets::EenmTab;
using rehab::widgets::Pic18Panel;
using rehab::widgets::Pic18PushRequest;

namespace {
constexpr double FastScale = 0.1;   ///< the virtual board 10 times faster than the real one
constexpr int FastPushMs = 15000;   ///< a fast push takes about 1 s; generous for ASan on a shared machine
constexpr int RealTimePushMs = 30000;

/// A confirmed field as the console shows it: the sent text on one line, its echo aligned on the next.
bool echoed(const QString &console, const QString &field)
{
    const QStringList lines = console.split(QLatin1Char('\n'));
    for (qsizetype i = 0; i + 1 < lines.size(); ++i)
        if (lines[i] == QStringLiteral("\u2192 ") + field)
            return lines[i + 1] == QStringLiteral("\u2190 ") + field;
    return false;
}
} // namespace

class TestPic18Panel : public QObject {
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
    /// A panel on the virtual board, on its own EEPROM file, sending `config`.
    void setUp(Pic18Panel &panel, const Pic18ConfigResult &config, double scale = FastScale, Pic18DeviceFault fault = {})
    {
        Pic18Panel::VirtualOptions o;
        o.timeScale = scale;
        o.fault = fault;
        o.powerUpDelayMs = 50;
        o.eepromPath = m_dir.filePath(QStringLiteral("board%1.eeprom").arg(++m_n));
        panel.setVirtualOptions(o);
        panel.setRequestSource([config] { return Pic18PushRequest{config, QStringLiteral("p4")}; });
        QVERIFY(panel.selectPort(Pic18Panel::virtualPortId()));
    }
    static QString result(Pic18Panel &panel) { return child<QLabel>(&panel, "resultLabel")->text(); }
    static QString console(Pic18Panel &panel) { return child<QPlainTextEdit>(&panel, "deviceConsole")->toPlainText(); }
    static int progress(Pic18Panel &panel) { return child<QProgressBar>(&panel, "pushProgress")->value(); }
    static void clickPushAndConfirm(Pic18Panel &panel, QString *dialogName)
    {
        test::answerNextMessageBox(QMessageBox::Yes, dialogName);
        QTest::mouseClick(child<QPushButton>(&panel, "pushButton"), Qt::LeftButton);
    }

private slots:
    void initTestCase()
    {
        test::isolateSettings();
        // Settings and data of this process only: other test programs clear the shared ones while this one runs.
        QCoreApplication::setApplicationName(QStringLiteral("%1-%2").arg(QLatin1String("tst_pic18_panel")).arg(QCoreApplication::applicationPid()));
        QVERIFY(m_dir.isValid());
    }

    void portListHasTheVirtualStimulator()
    {
        Pic18Panel panel;
        auto *ports = child<QComboBox>(&panel, "portCombo");
        QCOMPARE(ports->itemData(0).toString(), Pic18Panel::virtualPortId());
        QVERIFY(ports->itemText(0).contains(QLatin1String("Virtual stimulator")));
        QVERIFY(panel.selectPort(Pic18Panel::virtualPortId()));
        QVERIFY(child<QLabel>(&panel, "stepsLabel")->text().contains(QLatin1String("sets its switch SW1")));
        QVERIFY(!panel.selectPort(QStringLiteral("/dev/no-such-port")));
        QVERIFY(!child<QPushButton>(&panel, "cancelButton")->isEnabled());
    }

    void portListTakesATypedLinkAndRemembersIt()
    {
        QSettings().remove(QStringLiteral("device/pic18RecentPorts"));
        // A board served like `rehabctl devsim pic18f4520 --link PATH --mode config`, outside the panel.
        Pic18DeviceParams p;
        p.linkPath = m_dir.filePath(QStringLiteral("typed-board"));
        p.eepromPath = m_dir.filePath(QStringLiteral("typed.eeprom"));
        p.mode = Pic18DeviceParams::Mode::Config;
        p.timeScale = FastScale;
        p.powerUpDelayMs = 50;
        p.powerUpWhenOpened = true;
        Pic18VirtualDevice board;
        QVERIFY(!board.start(p));
        {
            Pic18Panel panel;
            const Pic18ConfigResult config = makePic18Config(Pic18Values{});
            panel.setRequestSource([config] { return Pic18PushRequest{config, QStringLiteral("p1")}; });
            panel.setConfirmation([](const QString &, const QString &) { return true; });
            auto *combo = child<QComboBox>(&panel, "portCombo");
            QVERIFY(combo->isEditable());
            combo->lineEdit()->clear();
            QTest::keyClicks(combo->lineEdit(), p.linkPath);
            QVERIFY(child<QLabel>(&panel, "stepsLabel")->text().contains(QLatin1String("SW1")));
            QSignalSpy finished(&panel, &Pic18Panel::pushFinished);
            QTest::mouseClick(child<QPushButton>(&panel, "pushButton"), Qt::LeftButton);
            QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, FastPushMs);
            const auto r = finished.at(0).at(0).value<Pic18PushResult>();
            QVERIFY2(r.verified(), qPrintable(r.message));
        }
        Pic18Panel again;
        auto *combo = child<QComboBox>(&again, "portCombo");
        const int i = combo->findData(p.linkPath);
        QVERIFY(i >= 0);
        QVERIFY2(combo->itemText(i).contains(QLatin1String("used recently")), qPrintable(combo->itemText(i)));
        board.stop();
    }

    void refusesADesignThatCannotBeSent()
    {
        Pic18Panel panel;
        Pic18Values v;
        v.kp = -3.1725e-3; // a negative gain has no 11-character form the firmware reads
        const Pic18ConfigResult refused = makePic18Config(v);
        QVERIFY(!refused.config);
        setUp(panel, refused);
        bool asked = false;
        panel.setConfirmation([&](const QString &, const QString &) { return asked = true; });
        QTest::mouseClick(child<QPushButton>(&panel, "pushButton"), Qt::LeftButton);
        QVERIFY(!asked);
        QVERIFY(!panel.busy());
        QVERIFY2(result(panel).contains(QLatin1String("cannot be sent")), qPrintable(result(panel)));
        QVERIFY(result(panel).contains(refused.error.toHtmlEscaped()));
        QVERIFY(console(panel).isEmpty());
    }

    /// A gain no design produces (Kd = 3 s) is refused before anything is sent, naming the field and the range, in
    /// en and pt_BR (decimal comma); REHAB_GRAB_DIR keeps PNGs at 1280x800 and 1920x1080 for a person to look at.
    void refusalNamesTheFieldAndTheRange_data()
    {
        QTest::addColumn<QString>("language");
        QTest::addColumn<QString>("expected");
        QTest::newRow("en") << "en" << "Kd = 3 is outside the range of the design: accepted 0 .. 0.1 s. Nothing was sent.";
        QTest::newRow("pt_BR") << "pt_BR" << "Kd = 3 está fora da faixa do projeto: aceito 0 .. 0,1 s. Nada foi enviado.";
    }
    void refusalNamesTheFieldAndTheRange()
    {
        QFETCH(QString, language);
        QFETCH(QString, expected);
        QVERIFY(rehab::widgets::installTranslations(language)); // and the locale: decimal comma in pt_BR
        Pic18Values v;
        v.kp = 3.1725e-3;
        v.ki = 3.5784e-2;
        v.kd = 3.0;
        const Pic18ConfigResult refused = makePic18Config(v);
        QCOMPARE(refused.error, expected);
        for (const QSize size : {QSize(1280, 800), QSize(1920, 1080)}) {
            Pic18Panel panel;
            setUp(panel, refused);
            bool asked = false;
            panel.setConfirmation([&](const QString &, const QString &) { return asked = true; });
            panel.resize(size);
            panel.show();
            QTest::mouseClick(child<QPushButton>(&panel, "pushButton"), Qt::LeftButton);
            QVERIFY(!asked);
            QVERIFY2(result(panel).contains(expected), qPrintable(result(panel)));
            QVERIFY(console(panel).isEmpty());
            QCoreApplication::processEvents(); // the layout gives the result its height, as the event loop would
            const QImage image = panel.grab().toImage();
            QCOMPARE(image.size(), size);
            const QString dir = qEnvironmentVariable("REHAB_GRAB_DIR");
            if (!dir.isEmpty())
                QVERIFY(image.save(dir + QStringLiteral("/pic18_refusal_%1_%2.png").arg(language).arg(size.width())));
        }
        QVERIFY(rehab::widgets::installTranslations(QStringLiteral("en")));
    }

    void declinedConfirmationSendsNothing()
    {
        Pic18Panel panel;
        setUp(panel, makePic18Config(Pic18Values{}));
        QString text;
        panel.setConfirmation([&](const QString &, const QString &t) {
            text = t;
            return false;
        });
        QTest::mouseClick(child<QPushButton>(&panel, "pushButton"), Qt::LeftButton);
        QVERIFY(!panel.busy());
        QVERIFY(console(panel).isEmpty());
        // The exact strings the firmware gets.
        const Pic18Config sent = *makePic18Config(Pic18Values{}).config;
        for (Pic18Field f : Pic18Fields) {
            QVERIFY2(text.contains(QString::fromLatin1(sent[f])), sent[f].constData());
            QVERIFY(text.contains(fieldName(f)));
        }
        QVERIFY(text.contains(QLatin1String("1.0000e-003")));
    }

    void pushVerifiedOnTheVirtualStimulator()
    {
        Pic18Panel panel;
        setUp(panel, makePic18Config({3e-3, 3.1725e-3, 3.5784e-2, 1.686e-4, 1.0, 30000, QStringLiteral("08")}));
        QSignalSpy finished(&panel, &Pic18Panel::pushFinished);
        QString dialog;
        clickPushAndConfirm(panel, &dialog);
        QCOMPARE(dialog, QStringLiteral("pic18ConfirmDialog"));
        QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, FastPushMs);
        const auto r = finished.at(0).at(0).value<Pic18PushResult>();
        QVERIFY2(r.verified(), qPrintable(r.message));
        QVERIFY2(result(panel).contains(QLatin1String("Verified")), qPrintable(result(panel)));
        QVERIFY(result(panel).contains(QLatin1String("#1b7a1b")));
        QCOMPARE(progress(panel), 62);
        const QString c = console(panel);
        QVERIFY2(c.contains(QStringLiteral("Iniciando configuração")), qPrintable(c)); // Latin-1 decoded
        QVERIFY2(echoed(c, QStringLiteral("3.1725e-003")), qPrintable(c));
        QVERIFY(echoed(c, QStringLiteral("30000")));
        QVERIFY2(!c.contains(QLatin1String("33..11")), qPrintable(c)); // not interleaved character by character
        QVERIFY(c.contains(QLatin1String("Final da leitura")));
        QVERIFY(child<QPushButton>(&panel, "pushButton")->isEnabled());
        QVERIFY(!child<QPushButton>(&panel, "cancelButton")->isEnabled());
        // The board's memory holds it: the EEPROM file in the folder the panel was given.
        QVERIFY(Pic18VirtualDevice::readEepromFile(panel.virtualEepromPath()).contains("P3.1725e-003"));
        // And the audit log has the push.
        QFile log(defaultAuditLogPath());
        QVERIFY(log.open(QIODevice::ReadOnly));
        QVERIFY(log.readAll().contains("3.1725e-003"));

        // Read configuration: the next boot shows the same values as the design.
        QSignalSpy read(&panel, &Pic18Panel::readFinished);
        QTest::mouseClick(child<QPushButton>(&panel, "readButton"), Qt::LeftButton);
        QTRY_COMPARE_WITH_TIMEOUT(read.count(), 1, FastPushMs);
        QVERIFY2(result(panel).contains(QLatin1String("holds exactly the values of this design")), qPrintable(result(panel)));
        QVERIFY(result(panel).contains(QLatin1String("Kp (proportional gain) = 3.1725e-003")));
    }

    void faultGivesNotVerifiedAndPartialConfiguration_data()
    {
        QTest::addColumn<QString>("fault");
        QTest::addColumn<QString>("firstBadField");
        QTest::newRow("corrupt in Kp") << QStringLiteral("corrupt:14") << QStringLiteral("Kp (proportional gain)");
        QTest::newRow("drop in Ki") << QStringLiteral("drop:25") << QStringLiteral("Ki (integral gain)");
        QTest::newRow("stops in Y") << QStringLiteral("stop:50") << QStringLiteral("Y (target force (setpoint))");
    }
    void faultGivesNotVerifiedAndPartialConfiguration()
    {
        QFETCH(QString, fault);
        QFETCH(QString, firstBadField);
        Pic18Panel panel;
        setUp(panel, makePic18Config({1e-3, 3.1725e-3, 3.5784e-2, 1.686e-4, 1.0, 10000, QStringLiteral("08")}), FastScale,
              *parsePic18DeviceFault(fault));
        QSignalSpy finished(&panel, &Pic18Panel::pushFinished);
        QSignalSpy read(&panel, &Pic18Panel::readFinished);
        clickPushAndConfirm(panel, nullptr);
        QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, FastPushMs);
        const QString text = result(panel);
        QVERIFY2(text.contains(QLatin1String("NOT verified")), qPrintable(text));
        QVERIFY(text.contains(QLatin1String("partial configuration")));
        QVERIFY(text.contains(QLatin1String("#b00020")));
        QVERIFY2(text.contains(firstBadField.toHtmlEscaped() + QLatin1String(": not confirmed")), qPrintable(text));
        QVERIFY(!text.contains(QLatin1String("TS (sampling time): not confirmed")));
        QVERIFY(progress(panel) < 62);
        QVERIFY(progress(panel) > 10);
        // Then the board's boot readout is read back (the virtual board is reset with SW1 at normal) and the result
        // says, field by field, what it now holds, under the fault.
        QTRY_COMPARE_WITH_TIMEOUT(read.count(), 1, FastPushMs);
        QVERIFY(read.at(0).at(0).value<Pic18ReadResult>().ok());
        const QString held = result(panel);
        QVERIFY2(held.contains(QLatin1String("partial configuration")), qPrintable(held));
        QVERIFY2(held.contains(QLatin1String("The board now holds (its boot readout), field by field:")), qPrintable(held));
        QVERIFY2(held.contains(QLatin1String("<b>TS</b>")) && held.contains(QLatin1String("as sent")), qPrintable(held));
        QVERIFY2(held.contains(QLatin1String("DIFFERENT")) || held.contains(QLatin1String("not stored")), qPrintable(held));
        if (qEnvironmentVariableIsSet("REHAB_GRAB_DIR")) {
            panel.resize(1280, 800);
            panel.show();
            QVERIFY(QTest::qWaitForWindowExposed(&panel));
            panel.grab().save(QDir(qEnvironmentVariable("REHAB_GRAB_DIR")).filePath(QStringLiteral("pic18_fault_%1.png").arg(QString::fromLatin1(QTest::currentDataTag()).replace(QLatin1Char(' '), QLatin1Char('_')))));
        }
        QVERIFY(child<QPushButton>(&panel, "pushButton")->isEnabled());
    }

    void cancelSaysWhatTheBoardHolds()
    {
        Pic18Panel panel;
        setUp(panel, makePic18Config(Pic18Values{}));
        QSignalSpy finished(&panel, &Pic18Panel::pushFinished);
        auto *bar = child<QProgressBar>(&panel, "pushProgress");
        auto *cancel = child<QPushButton>(&panel, "cancelButton");
        connect(bar, &QProgressBar::valueChanged, this, [cancel](int v) {
            if (v == 15 && cancel->isEnabled())
                cancel->click();
        });
        clickPushAndConfirm(panel, nullptr);
        QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, FastPushMs);
        QCOMPARE(finished.at(0).at(0).value<Pic18PushResult>().outcome, Pic18PushResult::Outcome::Cancelled);
        QVERIFY2(result(panel).contains(QLatin1String("Cancelled: the stimulator holds a partial configuration")),
                 qPrintable(result(panel)));
        QVERIFY(result(panel).contains(QLatin1String("Stored as sent: TS.")));
        // The cancel crosses to the link's thread: a character already in flight may still be confirmed.
        QVERIFY2(progress(panel) >= 15 && progress(panel) <= 17, qPrintable(QString::number(progress(panel))));
    }

    void guiThreadBlockedInTheMiddleOfAPush()
    {
        // The link runs on its own thread: each echo is seen when it arrives, not when the GUI thread gets to it.
        Pic18Panel panel;
        setUp(panel, makePic18Config({3e-3, 3.1725e-3, 3.5784e-2, 1.686e-4, 1.0, 30000, QStringLiteral("08")}));
        QSignalSpy finished(&panel, &Pic18Panel::pushFinished);
        auto *bar = child<QProgressBar>(&panel, "pushProgress");
        bool blocked = false;
        connect(bar, &QProgressBar::valueChanged, this, [&](int v) {
            if (!blocked && v >= 20) {
                blocked = true;
                QElapsedTimer busy;
                busy.start();
                while (busy.elapsed() < 2000) {
                } // a busy sleep: no event is handled on this thread meanwhile
            }
        });
        clickPushAndConfirm(panel, nullptr);
        QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, FastPushMs);
        QVERIFY(blocked);
        const auto r = finished.at(0).at(0).value<Pic18PushResult>();
        QVERIFY2(r.verified(), qPrintable(r.message));
        const int echoMs = Pic18ProtocolOptions{}.scaled(FastScale).echoMs;
        QVERIFY2(r.timing.echoWaitMaxMs < echoMs,
                 qPrintable(QStringLiteral("the slowest echo took %1 ms (timeout %2 ms)").arg(r.timing.echoWaitMaxMs).arg(echoMs)));
    }

    void closedInTheMiddleOfAPushIsAudited()
    {
        QFile::remove(defaultAuditLogPath());
        auto *panel = new Pic18Panel;
        setUp(*panel, makePic18Config({1e-3, 3.1725e-3, 3.5784e-2, 1.686e-4, 1.0, 10000, QStringLiteral("08")}));
        QPointer<Pic18Panel> alive(panel);
        auto *bar = child<QProgressBar>(panel, "pushProgress");
        connect(bar, &QProgressBar::valueChanged, this, [&](int v) {
            if (v == 20 && alive)
                QTimer::singleShot(0, this, [&] { delete alive.data(); }); // the window closes, the push not finished
        });
        clickPushAndConfirm(*panel, nullptr);
        QTRY_VERIFY_WITH_TIMEOUT(!alive, FastPushMs);
        QFile log(defaultAuditLogPath());
        QVERIFY(log.open(QIODevice::ReadOnly));
        const QJsonObject e = QJsonDocument::fromJson(log.readAll().trimmed().split('\n').last()).object();
        QCOMPARE(e.value(QStringLiteral("action")).toString(), QStringLiteral("push"));
        QCOMPARE(e.value(QStringLiteral("result")).toString(), QStringLiteral("cancelled"));
        QCOMPARE(e.value(QStringLiteral("patient")).toString(), QStringLiteral("p4"));
        const QJsonObject d = e.value(QStringLiteral("details")).toObject();
        QVERIFY(d.value(QStringLiteral("closedDuringPush")).toBool());
        const int confirmed = d.value(QStringLiteral("confirmedChars")).toInt();
        QVERIFY2(confirmed >= 20 && confirmed < 62, qPrintable(QString::number(confirmed)));
        const QString message = e.value(QStringLiteral("message")).toString();
        QVERIFY2(message.contains(QLatin1String("The window was closed during the push")) && message.contains(QLatin1String("TS")),
                 qPrintable(message));
    }

    void realTimePushTakesAsLongAsTheFirmware()
    {
        Pic18Panel panel;
        setUp(panel, makePic18Config({1e-3, 3.1725e-3, 3.5784e-2, 1.686e-4, 1.0, 10000, QStringLiteral("08")}), 1.0);
        QSignalSpy finished(&panel, &Pic18Panel::pushFinished);
        QElapsedTimer clock;
        clock.start();
        clickPushAndConfirm(panel, nullptr);
        QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, RealTimePushMs);
        const qint64 ms = clock.elapsed();
        const auto r = finished.at(0).at(0).value<Pic18PushResult>();
        QVERIFY2(r.verified(), qPrintable(r.message));
        qInfo("real-time push in the panel: %lld ms from the click to the verified result (first character to last echo "
              "%lld ms; 62 x 40 ms = 2480 ms)",
              ms, r.timing.lastEchoMs - r.timing.firstCharMs);
        QVERIFY(r.timing.lastEchoMs - r.timing.firstCharMs >= 61 * 40);
        QVERIFY(child<QLabel>(&panel, "fieldLabel")->text().contains(QLatin1String("62 of 62")));
    }

    void tabSendsItsOwnDesign()
    {
        EenmTab tab;
        tab.resize(1280, 800); // laid out, so that the click lands on the button inside the nested Stimulator view
        tab.show();
        auto *views = child<QTabWidget>(&tab, "eenmViews");
        views->setCurrentIndex(5);
        QCOMPARE(views->count(), 6); // step response, robustness, fatigue, frequency, timing, stimulator
        auto *panel = child<Pic18Panel>(&tab, "pic18Panel");
        auto *stimulator = child<QTabWidget>(&tab, "stimulatorViews"); // the device, then the Stimulation view
        QCOMPARE(views->indexOf(stimulator), 5);
        QCOMPARE(stimulator->indexOf(panel), 0);
        const Pic18PushRequest r = widgets::pic18RequestForStudy(tab.studySpec(), tab.result());
        QVERIFY2(r.config.config, qPrintable(r.config.error));
        const Pic18Config &c = *r.config.config;
        QCOMPARE(c[Pic18Field::Ts], QByteArray("1.0000e-003"));
        QCOMPARE(c[Pic18Field::N], QByteArray("10000"));
        QCOMPARE(c[Pic18Field::T0con], QByteArray("08"));
        QString shown;
        panel->setConfirmation([&](const QString &, const QString &t) {
            shown = t;
            return false;
        });
        QTest::mouseClick(child<QPushButton>(panel, "pushButton"), Qt::LeftButton);
        QVERIFY(shown.contains(QString::fromLatin1(c[Pic18Field::Kp])));

        // Optional screenshots for a person to look at (REHAB_SCREENSHOT_DIR), in English and pt_BR.
        const QString dir = qEnvironmentVariable("REHAB_SCREENSHOT_DIR");
        for (const QString &lang : {QStringLiteral("en"), QStringLiteral("pt_BR")})
        for (const QSize size : {QSize(1280, 800), QSize(1920, 1080)}) {
            QVERIFY(widgets::installTranslations(lang));
            EenmTab t;
            t.resize(size);
            auto *p = child<Pic18Panel>(&t, "pic18Panel");
            setUp(*p, r.config);
            auto *tabs = child<QTabWidget>(&t, "eenmViews");
            tabs->setCurrentIndex(tabs->indexOf(p));
            QSignalSpy finished(p, &Pic18Panel::pushFinished);
            p->setConfirmation([](const QString &, const QString &) { return true; });
            child<QPushButton>(p, "pushButton")->click();
            if (!dir.isEmpty()) {
                t.show();
                QVERIFY(QTest::qWaitForWindowExposed(&t));
            }
            QTRY_VERIFY2_WITH_TIMEOUT(finished.count() == 1, qPrintable(result(*p)), FastPushMs);
            if (!dir.isEmpty() && QGuiApplication::platformName() == QLatin1String("xcb")) { // under xvfb-run
                QTest::qWait(300);
                QCOMPARE(QProcess::execute(QStringLiteral("import"),
                                           {QStringLiteral("-window"), QStringLiteral("root"),
                                            QStringLiteral("%1/screen-%2-%3x%4.png").arg(dir, lang).arg(size.width()).arg(size.height())}),
                         0);
            }
            const QImage image = t.grab().toImage();
            QCOMPARE(image.size(), t.size()); // at least the tab's minimum size
            if (lang == QLatin1String("pt_BR"))
                QVERIFY2(result(*p).contains(QLatin1String("Verificad")), qPrintable(result(*p)));
            if (!dir.isEmpty())
                QVERIFY(image.save(QStringLiteral("%1/panel-%2-%3x%4.png").arg(dir, lang).arg(size.width()).arg(size.height())));
        }
        QVERIFY(widgets::installTranslations(QStringLiteral("en")));
    }
};

QTEST_MAIN(TestPic18Panel)
#include "tst_pic18_panel.moc"
