// SPDX-License-Identifier: GPL-3.0-or-later
// The recovery file: autosaved after an edit, kept by a kill or SIGTERM of the real workbench, offered and restored.
#include "widget_test_util.h"

#include "core/io/chair_file.h"
#include "core/io/patient_file.h"
#include "core/io/study_json.h"
#include "widgets/eenm/eenm_tab.h"
#include "widgets/main_window.h"
#include "widgets/session_recovery.h"
#include "widgets/translations.h"
#include "widgets/wheelchair/chair_document.h"
#include "widgets/wheelchair/wheelchair_tab.h"

#include <QDoubleSpinBox>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLineEdit>
#include <QPainter>
#include <QProcess>
#include <QScopeGuard>
#include <QSettings>
#include <QPointer>
#include <QTemporaryDir>
#include <QTimeZone>
#include <QtTest>

#include <csignal>

using namespace rehab;
using rehab::widgets::MainWindow;
using rehab::widgets::SessionRecovery;
using rehab::widgets::SessionSnapshot;

namespace {
constexpr int FastAutosaveMs = 200;
constexpr int ProcessMs = 15000; ///< the workbench starts in about a second; generous for ASan on a shared machine

/// Ends the window's recovery and marks its work saved, so that closing it at the end of a test asks nothing.
void leaveWithoutPrompts(MainWindow &w)
{
    w.sessionRecovery()->finish();
    w.eenmTab()->setModified(false);
    w.wheelchairTab()->document()->setModified(false);
}

QByteArray readAll(const QString &path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

QByteArray studyJson(const eenm::StudySpec &s)
{
    return QJsonDocument(io::studySpecToJson(s)).toJson(QJsonDocument::Compact);
}

/// Answers the message boxes as they come, one after the other, and keeps their names.
void answerBoxes(QList<QMessageBox::StandardButton> buttons, QStringList *names, QMessageBox *previous = nullptr,
                 int triesLeft = 500)
{
    QTimer::singleShot(10, qApp, [=] {
        auto *box = qobject_cast<QMessageBox *>(QApplication::activeModalWidget());
        if (!box || box == previous) {
            if (triesLeft > 0)
                answerBoxes(buttons, names, previous, triesLeft - 1);
            else
                test::closeModalGivingUp("message box");
            return;
        }
        names->append(box->objectName());
        QList<QMessageBox::StandardButton> rest = buttons;
        const QMessageBox::StandardButton button = rest.takeFirst();
        if (!rest.isEmpty())
            answerBoxes(rest, names, box);
        box->button(button)->click();
    });
}

QByteArray chairJson(const wheelchair::ChairSetup &s)
{
    return io::chairToJson(io::chairConfigOf(s));
}

/// A study far from the defaults in every field the recovery file holds.
eenm::StudySpec unusualStudy()
{
    eenm::StudySpec s;
    s.patient.id = QStringLiteral("P-042");
    s.patient.name = QStringLiteral("João da Silva");
    s.patient.notes = QStringLiteral("Lesão medular T6; joelho direito.");
    s.patient.beta = 27.5;
    s.patient.xi = 0.81;
    s.patient.wnRadS = 11.25;
    s.design.method = eenm::DesignMethod::AnalogPolePlacement;
    s.design.samplingTimeS = 2e-3;
    s.design.settlingTimeS = 0.75;
    s.design.psi = 0.9;
    s.design.overshootPct = 4.5;
    s.design.alpha = 7.0;
    s.clockMHz = 20.0;
    s.precisionFraction = 0.005;
    s.simulation = eenm::firmwareSimulation();
    s.simulation.durationS = 6.5;
    s.simulation.setpoint = 0.8;
    s.simulation.metrics.settlingBand = 0.05;
    s.simulation.metrics.riseLow = 0.05;
    s.simulation.metrics.riseHigh = 0.95;
    s.simulation.outputLimitV = 0.07;
    s.simulation.antiWindup = control::AntiWindup::BackCalculation;
    s.simulation.limitOutsideController = true;
    s.simulation.gainsOverride = control::PidGains{0.0123, 0.456, 0.00078};
    return s;
}
} // namespace

class TestSessionRecovery : public QObject {
    Q_OBJECT
    QTemporaryDir m_dir;
    QByteArray m_crashedSession; ///< the bytes of recoveryFileForTheWorkbench, made once
    int m_n = 0;

    QString freshPath() { return m_dir.filePath(QStringLiteral("recovery%1/session-recovery.json").arg(++m_n)); }

    /// A window whose autosave goes to `path`, started (no earlier file: nothing offered).
    static void startRecovery(MainWindow &w, const QString &path, int intervalMs = FastAutosaveMs)
    {
        w.sessionRecovery()->setPath(path);
        w.sessionRecovery()->setIntervalMs(intervalMs);
        QVERIFY(!w.startSessionRecovery());
        QVERIFY(w.sessionRecovery()->isStarted());
    }

    /// A patient and a chair edited as a user would, neither saved.
    static void editBoth(MainWindow &w)
    {
        w.eenmTab()->findChild<QDoubleSpinBox *>(QStringLiteral("betaSpin"))->setValue(27.0);
        auto *name = w.findChild<QLineEdit *>(QStringLiteral("nameEdit"));
        name->selectAll();
        QTest::keyClicks(name, QStringLiteral("Maria"));
        auto *chairName = w.wheelchairTab()->findChild<QLineEdit *>(QStringLiteral("chairNameEdit"));
        chairName->selectAll();
        QTest::keyClicks(chairName, QStringLiteral("Cadeira 7"));
        wheelchair::ChairSetup chair = w.wheelchairTab()->document()->setup();
        chair.leftLoop.gains.kp *= 1.25;
        w.wheelchairTab()->document()->setSetup(chair);
        QVERIFY(w.eenmTab()->isModified());
        QVERIFY(w.wheelchairTab()->document()->isModified());
    }

    /// What the edits of editBoth() left in a snapshot.
    static void verifyEdited(const SessionSnapshot &s)
    {
        QCOMPARE(s.study.patient.beta, 27.0);
        QCOMPARE(s.study.patient.name, QStringLiteral("Maria"));
        QVERIFY(s.patientModified);
        QCOMPARE(s.chair.name, QStringLiteral("Cadeira 7"));
        QVERIFY(s.chair.leftLoop.gains.kp > wheelchair::defaultChairSetup().leftLoop.gains.kp * 1.2);
        QVERIFY(s.chairModified);
    }

    /// The recovery file of an in-process window after editBoth(), copied where the workbench looks for it.
    /// A recovery file as a crashed workbench leaves it, at the place the real workbench looks for it under
    /// dataHome. Made once by a window destroyed without a close (as by a crash), then copied: every test that needs
    /// one reads the same bytes (a window under the sanitizers takes seconds to build).
    void recoveryFileForTheWorkbench(const QString &dataHome, QString *target)
    {
        if (m_crashedSession.isEmpty()) {
            const QString path = freshPath();
            {
                MainWindow w;
                startRecovery(w, path);
                editBoth(w);
                QTRY_VERIFY_WITH_TIMEOUT(QFile::exists(path), 5000);
                QTRY_VERIFY(w.sessionRecovery()->pending().has_value() && w.sessionRecovery()->pending()->chairModified);
            } // destroyed without a close: the file stays
            m_crashedSession = readAll(path);
            QVERIFY(!m_crashedSession.isEmpty());
        }
        *target = QDir(dataHome).filePath(QStringLiteral("rehab-workbench/rehab-workbench/session-recovery.json"));
        QDir().mkpath(QFileInfo(*target).absolutePath());
        QFile out(*target);
        QVERIFY(out.open(QIODevice::WriteOnly | QIODevice::Truncate));
        QCOMPARE(out.write(m_crashedSession), qint64(m_crashedSession.size()));
    }

    /// The real workbench on an isolated home, started until it offers the recovery file.
    static void startWorkbench(QProcess &proc, const QString &home)
    {
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
        env.insert(QStringLiteral("XDG_DATA_HOME"), QDir(home).filePath(QStringLiteral("data")));
        env.insert(QStringLiteral("XDG_CONFIG_HOME"), QDir(home).filePath(QStringLiteral("config")));
        env.insert(QStringLiteral("HOME"), home);
        env.remove(QStringLiteral("QT_LOGGING_RULES"));
        proc.setProcessEnvironment(env);
        proc.setProcessChannelMode(QProcess::SeparateChannels);
        proc.start(QStringLiteral(REHAB_BIN_DIR "/rehab-workbench"), {QStringLiteral("--lang"), QStringLiteral("en")});
        QVERIFY2(proc.waitForStarted(ProcessMs), qPrintable(proc.errorString()));
    }

    static bool offered(QProcess &proc, QByteArray &err)
    {
        err += proc.readAllStandardError();
        return err.contains("offering to restore");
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

    void snapshotRoundTrips_data()
    {
        QTest::addColumn<bool>("unusual");
        QTest::addColumn<bool>("patientModified");
        QTest::addColumn<bool>("chairModified");
        QTest::newRow("defaults, patient modified") << false << true << false;
        QTest::newRow("every field changed, both modified") << true << true << true;
        QTest::newRow("every field changed, chair modified") << true << false << true;
    }

    void snapshotRoundTrips()
    {
        QFETCH(bool, unusual);
        QFETCH(bool, patientModified);
        QFETCH(bool, chairModified);
        SessionSnapshot s;
        if (unusual) {
            s.study = unusualStudy();
            s.patientPath = QStringLiteral("/home/fisio/pacientes/joão.json");
            s.chair.name = QStringLiteral("Cadeira 7");
            s.chair.leftLoop.gains.kp = 0.031;
            s.chair.rightLoop.gains.ki = 1.7;
            s.chair.chair.maxSpeedMS = 0.9;
            s.chair.speeds.turnWhileMoving = true;
            s.chairPath = QStringLiteral("/home/eng/cadeira.chair.json");
        }
        s.patientModified = patientModified;
        s.chairModified = chairModified;
        s.savedAt = QDateTime(QDate(2026, 12, 17), QTime(12, 34, 56, 789), QTimeZone::utc());
        s.pid = 4242;
        QString error;
        const auto back = widgets::sessionFromJson(widgets::sessionToJson(s), &error);
        QVERIFY2(back, qPrintable(error));
        QCOMPARE(studyJson(back->study), studyJson(s.study));
        QCOMPARE(back->study.patient.notes, s.study.patient.notes);
        QCOMPARE(back->study.simulation.metrics.riseLow, s.study.simulation.metrics.riseLow);
        QCOMPARE(back->study.simulation.metrics.riseHigh, s.study.simulation.metrics.riseHigh);
        QCOMPARE(back->study.simulation.gainsOverride.has_value(), s.study.simulation.gainsOverride.has_value());
        QCOMPARE(back->study.simulation.outputLimitV, s.study.simulation.outputLimitV);
        QCOMPARE(back->patientPath, s.patientPath);
        QCOMPARE(back->patientModified, patientModified);
        QCOMPARE(chairJson(back->chair), chairJson(s.chair));
        QCOMPARE(back->chair.speeds.turnWhileMoving, s.chair.speeds.turnWhileMoving);
        QCOMPARE(back->chairPath, s.chairPath);
        QCOMPARE(back->chairModified, chairModified);
        QCOMPARE(back->savedAt, s.savedAt);
        QCOMPARE(back->pid, qint64(4242));
    }

    /// The study in a recovery file is a patient file, read by the patient file's reader (one reader of a study).
    void theStudyIsAPatientFile()
    {
        widgets::SessionSnapshot s;
        s.study.patient.name = QStringLiteral("Maria");
        s.study.patient.notes = QStringLiteral("left quadriceps");
        s.study.patient.beta = 31.5;
        s.study.simulation.outputLimitV = 0.07;
        const QJsonObject root = QJsonDocument::fromJson(widgets::sessionToJson(s)).object();
        QCOMPARE(root.value(QStringLiteral("version")).toInt(), widgets::SessionFileVersion);
        const QJsonObject study = root.value(QStringLiteral("patient")).toObject().value(QStringLiteral("study")).toObject();
        QCOMPARE(study, QJsonDocument::fromJson(io::patientToJson(s.study)).object());
        const io::PatientFileResult read = io::patientFromJson(QJsonDocument(study).toJson());
        QVERIFY2(read.patient, qPrintable(read.error));
        QCOMPARE(studyJson(read.session), studyJson(s.study));
    }

    void damagedStudyIsRefusedNotReplaced_data()
    {
        QTest::addColumn<QString>("section");
        QTest::addColumn<QString>("key");
        QTest::addColumn<QJsonValue>("value");
        QTest::addColumn<QString>("message"); // part of the error
        QTest::newRow("beta not a number") << QStringLiteral("patient") << QStringLiteral("beta")
                                           << QJsonValue(QStringLiteral("x")) << QStringLiteral("beta");
        QTest::newRow("negative wn") << QStringLiteral("patient") << QStringLiteral("wnRadS") << QJsonValue(-3.0)
                                     << QStringLiteral("invalid parameters");
        QTest::newRow("settling time gone") << QStringLiteral("specifications") << QStringLiteral("settlingTimeS")
                                            << QJsonValue(QJsonValue::Undefined) << QStringLiteral("settlingTimeS");
        QTest::newRow("duration 0") << QStringLiteral("simulation") << QStringLiteral("durationS") << QJsonValue(0.0)
                                    << QStringLiteral("simulated time");
    }

    /// A study that cannot be read is refused with the reason: it used to come back as the defaults (the average
    /// patient, 4 s settling) without a word, which the clinician would take for the recovered study.
    void damagedStudyIsRefusedNotReplaced()
    {
        QFETCH(QString, section);
        QFETCH(QString, key);
        QFETCH(QJsonValue, value);
        QFETCH(QString, message);
        QJsonObject root = QJsonDocument::fromJson(widgets::sessionToJson(widgets::SessionSnapshot{})).object();
        QJsonObject patient = root.value(QStringLiteral("patient")).toObject();
        QJsonObject study = patient.value(QStringLiteral("study")).toObject();
        QJsonObject part = study.value(section).toObject();
        if (value.isUndefined())
            part.remove(key);
        else
            part.insert(key, value);
        study.insert(section, part);
        patient.insert(QStringLiteral("study"), study);
        root.insert(QStringLiteral("patient"), patient);
        QString error;
        QVERIFY(!widgets::sessionFromJson(QJsonDocument(root).toJson(), &error));
        QVERIFY2(error.contains(QLatin1String("patient study")) && error.contains(message), qPrintable(error));
    }

    void damagedFilesAreRefused_data()
    {
        QTest::addColumn<QByteArray>("json");
        QTest::newRow("cut short") << QByteArray("{\"format\": \"rehab-workbench/session-recovery\", \"vers");
        QTest::newRow("another format") << QByteArray("{\"format\": \"rehab-workbench/patient\", \"version\": 1}");
        QTest::newRow("newer version") << QByteArray("{\"format\": \"rehab-workbench/session-recovery\", \"version\": 99}");
    }

    void damagedFilesAreRefused()
    {
        QFETCH(QByteArray, json);
        QString error;
        QVERIFY(!widgets::sessionFromJson(json, &error));
        QVERIFY(!error.isEmpty());
    }

    void autosavesOnlyWhatIsUnsaved()
    {
        const QString path = freshPath();
        MainWindow w;
        startRecovery(w, path);
        // Nothing changed: nothing written.
        QTest::qWait(3 * FastAutosaveMs);
        QVERIFY(!QFile::exists(path));
        editBoth(w);
        QTRY_VERIFY_WITH_TIMEOUT(QFile::exists(path), 5000);
        QTRY_VERIFY(w.sessionRecovery()->pending().has_value() && w.sessionRecovery()->pending()->chairModified);
        verifyEdited(*w.sessionRecovery()->pending());
        // Both saved to their files: nothing left to recover, the file goes.
        QVERIFY(w.savePatientTo(m_dir.filePath(QStringLiteral("maria%1.json").arg(m_n))));
        QVERIFY(w.saveChairTo(m_dir.filePath(QStringLiteral("cadeira%1.chair.json").arg(m_n))));
        QTRY_VERIFY_WITH_TIMEOUT(!QFile::exists(path), 5000);
    }

    void defaultIntervalIsAFewSeconds()
    {
        SessionRecovery r;
        QCOMPARE(r.intervalMs(), SessionRecovery::AutosaveIntervalMs);
        QVERIFY(SessionRecovery::AutosaveIntervalMs >= 1000 && SessionRecovery::AutosaveIntervalMs <= 10000);
        QVERIFY(r.path().endsWith(QLatin1String("/session-recovery.json")));
        // Not started: changes write nothing (a window whose offer is still unanswered must not touch the file).
        r.markChanged();
        QVERIFY(!r.savePending());
    }

    void cleanCloseRemovesTheFile()
    {
        const QString path = freshPath();
        MainWindow w;
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        startRecovery(w, path);
        editBoth(w);
        QTRY_VERIFY_WITH_TIMEOUT(QFile::exists(path), 5000);
        // The unsaved-changes prompts are kept: discard the chair, then the patient.
        QStringList seen;
        answerBoxes({QMessageBox::Discard, QMessageBox::Discard}, &seen);
        QVERIFY(w.close());
        QCOMPARE(seen, QStringList({QStringLiteral("unsavedChairBox"), QStringLiteral("unsavedChangesBox")}));
        QVERIFY(!QFile::exists(path));
    }

    void cancelledCloseKeepsTheFile()
    {
        const QString path = freshPath();
        MainWindow w;
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        startRecovery(w, path);
        editBoth(w);
        QTRY_VERIFY_WITH_TIMEOUT(QFile::exists(path), 5000);
        test::answerNextMessageBox(QMessageBox::Cancel);
        QVERIFY(!w.close());
        QVERIFY(QFile::exists(path));
        leaveWithoutPrompts(w);
    }

    /// Two workbenches open at once: each writes its own file, neither offers the other's work while it is open,
    /// and when the second one dies its work is offered to the next window, the first one still open.
    void twoWorkbenchesKeepTheirOwnFiles()
    {
        // QLockFile takes a lock whose process runs under another name than the application's for stale: the
        // workbench's name is its program's; here, the test program's for the time of this test.
        const QString appName = QCoreApplication::applicationName();
        QCoreApplication::setApplicationName(QFileInfo(QCoreApplication::applicationFilePath()).fileName());
        const auto restoreName = qScopeGuard([&] { QCoreApplication::setApplicationName(appName); });
        const QString path = freshPath();
        const QString second = QFileInfo(path).dir().filePath(QStringLiteral("session-recovery-2.json"));

        MainWindow first;
        startRecovery(first, path);
        editBoth(first);
        QTRY_VERIFY_WITH_TIMEOUT(QFile::exists(path), 5000);
        const QByteArray firstsFile = readAll(path);

        QString secondSeenBy;
        {
            MainWindow other;
            other.sessionRecovery()->setPath(path);
            other.sessionRecovery()->setIntervalMs(FastAutosaveMs);
            QVERIFY(!other.sessionRecovery()->pending().has_value()); // the first window is open: not offered
            QVERIFY(!other.startSessionRecovery());
            QCOMPARE(other.sessionRecovery()->path(), second);
            other.eenmTab()->findChild<QDoubleSpinBox *>(QStringLiteral("betaSpin"))->setValue(31.0);
            QTRY_VERIFY_WITH_TIMEOUT(QFile::exists(second), 5000);
            QCOMPARE(readAll(path), firstsFile); // the first window's file untouched
        } // the second window dies without a close: its file stays, its lock goes

        MainWindow next;
        next.show();
        QVERIFY(QTest::qWaitForWindowExposed(&next));
        next.sessionRecovery()->setPath(path);
        test::answerNextMessageBox(QMessageBox::Yes, &secondSeenBy);
        QVERIFY(next.startSessionRecovery());
        QCOMPARE(secondSeenBy, QStringLiteral("sessionRecoveryBox"));
        QCOMPARE(next.sessionSnapshot().study.patient.beta, 31.0); // the second window's work, not the first's
        QCOMPARE(next.sessionRecovery()->path(), second);
        QCOMPARE(readAll(path), firstsFile);

        leaveWithoutPrompts(first);
        leaveWithoutPrompts(next);
        QVERIFY(!QFile::exists(path));
        QVERIFY(!QFile::exists(second));
    }

    void sigtermSavesAtOnce()
    {
        const QString path = freshPath();
        MainWindow w;
        startRecovery(w, path, SessionRecovery::AutosaveIntervalMs);
        static int signalled = 0;
        widgets::handleTerminationSignals([window = QPointer<MainWindow>(&w)](int signal) {
            signalled = signal;
            if (window)
                window->saveSessionBeforeExit();
        });
        editBoth(w);
        QVERIFY(w.sessionRecovery()->savePending());
        QVERIFY(!QFile::exists(path)); // the autosave is seconds away
        QElapsedTimer clock;
        clock.start();
        ::raise(SIGTERM);
        QTRY_COMPARE(signalled, int(SIGTERM));
        QVERIFY(QFile::exists(path));
        QVERIFY2(clock.elapsed() < SessionRecovery::AutosaveIntervalMs, "written by the signal, not by the timer");
        verifyEdited(*w.sessionRecovery()->pending());
    }

    void killedWorkbenchOffersAndRestores_data()
    {
        QTest::addColumn<bool>("sigterm");
        QTest::newRow("SIGKILL") << false;
        QTest::newRow("SIGTERM") << true;
    }

    /// The real workbench finds the file, offers it and is killed while asking: the file is untouched; a new
    /// window then offers it again and restores the study and the chair, modified and not saved.
    void killedWorkbenchOffersAndRestores()
    {
        QFETCH(bool, sigterm);
        QTemporaryDir home;
        QVERIFY(home.isValid());
        QString file;
        recoveryFileForTheWorkbench(QDir(home.path()).filePath(QStringLiteral("data")), &file);
        QVERIFY(!QTest::currentTestFailed() && !file.isEmpty());
        const QByteArray written = readAll(file);
        QVERIFY(!written.isEmpty());

        QProcess proc;
        startWorkbench(proc, home.path());
        QByteArray err;
        QTRY_VERIFY2_WITH_TIMEOUT(offered(proc, err), err.constData(), ProcessMs);
        if (sigterm) {
            proc.terminate();
            QVERIFY(proc.waitForFinished(ProcessMs));
            QCOMPARE(proc.exitStatus(), QProcess::NormalExit);
            QCOMPARE(proc.exitCode(), 0);
        } else {
            proc.kill();
            QVERIFY(proc.waitForFinished(ProcessMs));
            QCOMPARE(proc.exitStatus(), QProcess::CrashExit);
        }
        QCOMPARE(readAll(file), written); // asked, not answered: nothing touched

        // Started again (in this process): offered and restored.
        MainWindow w;
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        w.sessionRecovery()->setPath(file);
        QString seen;
        test::answerNextMessageBox(QMessageBox::Yes, &seen);
        QVERIFY(w.startSessionRecovery());
        QCOMPARE(seen, QStringLiteral("sessionRecoveryBox"));
        verifyEdited(w.sessionSnapshot());
        QCOMPARE(w.findChild<QLineEdit *>(QStringLiteral("nameEdit"))->text(), QStringLiteral("Maria"));
        QVERIFY(w.eenmTab()->patientPath().isEmpty()); // never saved: still no file
        QVERIFY(w.isWindowModified());
        QVERIFY(QFile::exists(file)); // still the only copy until the user saves
        // A clean close (discarding) removes it.
        QStringList prompts;
        answerBoxes({QMessageBox::Discard, QMessageBox::Discard}, &prompts);
        QVERIFY(w.close());
        QCOMPARE(prompts.size(), 2);
        QVERIFY(!QFile::exists(file));
    }

    /// REHAB_GRAB_DIR keeps PNGs of the offer over the window, for a person to read.
    void offerIsTranslatedAndReadable_data()
    {
        QTest::addColumn<QString>("language");
        QTest::addColumn<QSize>("size");
        QTest::addColumn<QString>("title");
        QTest::addColumn<QString>("restore");
        for (const QSize size : {QSize(1280, 800), QSize(1920, 1080)}) {
            const QByteArray tag = QByteArray::number(size.width()) + 'x' + QByteArray::number(size.height());
            QTest::newRow(("en " + tag).constData()) << QStringLiteral("en") << size << QStringLiteral("Restore the unsaved work?")
                                                     << QStringLiteral("&Restore");
            QTest::newRow(("pt_BR " + tag).constData()) << QStringLiteral("pt_BR") << size
                                                        << QStringLiteral("Restaurar o trabalho não salvo?")
                                                        << QStringLiteral("&Restaurar");
        }
    }

    void offerIsTranslatedAndReadable()
    {
        QFETCH(QString, language);
        QFETCH(QSize, size);
        QFETCH(QString, title);
        QFETCH(QString, restore);
        QTemporaryDir home;
        QString file;
        recoveryFileForTheWorkbench(home.path(), &file);
        QVERIFY(!QTest::currentTestFailed() && !file.isEmpty());
        QVERIFY(widgets::installTranslations(language));
        MainWindow w;
        w.resize(size);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        w.sessionRecovery()->setPath(file);
        QString seenTitle, seenText, seenButton;
        QImage boxImage;
        test::answerNextMessageBox(QMessageBox::Discard, [&](QMessageBox *box) {
            seenTitle = box->windowTitle();
            seenText = box->text();
            seenButton = box->button(QMessageBox::Yes)->text();
            boxImage = box->grab().toImage();
        });
        QVERIFY(!w.startSessionRecovery());
        QCOMPARE(seenTitle, title);
        QCOMPARE(seenButton, restore);
        QVERIFY2(seenText.contains(QLatin1String("Maria")) && seenText.contains(QLatin1String("<li>")), qPrintable(seenText));
        QVERIFY(!boxImage.isNull() && boxImage.width() < size.width());
        const QString dir = qEnvironmentVariable("REHAB_GRAB_DIR");
        if (!dir.isEmpty()) {
            QImage shot = w.grab().toImage();
            QPainter p(&shot);
            p.drawImage((shot.width() - boxImage.width()) / 2, (shot.height() - boxImage.height()) / 3, boxImage);
            p.end();
            QVERIFY(shot.save(dir + QStringLiteral("/session_recovery_%1_%2x%3.png").arg(language).arg(size.width()).arg(size.height())));
        }
        QVERIFY(widgets::installTranslations(QStringLiteral("en")));
    }

    void discardedSessionIsSetAside()
    {
        QTemporaryDir home;
        QString file;
        recoveryFileForTheWorkbench(home.path(), &file);
        QVERIFY(!QTest::currentTestFailed() && !file.isEmpty());
        const QByteArray written = readAll(file);
        MainWindow w;
        w.sessionRecovery()->setPath(file);
        test::answerNextMessageBox(QMessageBox::Discard);
        QVERIFY(!w.startSessionRecovery());
        QVERIFY(w.eenmTab()->studySpec().patient.beta != 27.0);
        QVERIFY(!w.eenmTab()->isModified());
        QVERIFY(!QFile::exists(file));
        QCOMPARE(readAll(QFileInfo(file).dir().filePath(QStringLiteral("session-recovery.discarded.json"))), written);
    }
};

QTEST_MAIN(TestSessionRecovery)
#include "tst_session_recovery.moc"
