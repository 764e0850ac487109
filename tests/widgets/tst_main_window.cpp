// SPDX-License-Identifier: GPL-3.0-or-later
// The main window: EENM-PID first, the unsaved-changes prompt, settings, recent files, the language switch.
#include "widget_test_util.h"

#include "core/io/patient_file.h"
#include "widgets/device/dsp_panel.h"
#include "widgets/eenm/eenm_tab.h"
#include "widgets/main_window.h"
#include "widgets/translations.h"

#include <QAction>
#include <QComboBox>
#include <QDir>
#include "widgets/eenm/results_panel.h"
#include <QDoubleSpinBox>
#include <QLineEdit>
#include <QMenuBar>
#include <QPushButton>
#include <QSettings>
#include <QStatusBar>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QtTest>

using namespace rehab;
using rehab::widgets::MainWindow;

class TestMainWindow : public QObject {
    Q_OBJECT

    void edit(MainWindow &w)
    {
        auto *name = w.findChild<QLineEdit *>(QStringLiteral("nameEdit"));
        QVERIFY(name);
        QTest::keyClick(name, Qt::Key_End); // appends, as a user would after clicking at the end of the name
        QTest::keyClicks(name, QStringLiteral(" Joao"));
        QVERIFY(w.eenmTab()->isModified());
    }

private slots:
    void initTestCase() { test::isolateSettings(); }
    void init()
    {
        QSettings().clear();
        widgets::installTranslations(QStringLiteral("en"));
    }

    void eenmTabComesFirst()
    {
        MainWindow w;
        QCOMPARE(w.tabs()->tabText(0), QStringLiteral("EENM-PID"));
        QCOMPARE(w.tabs()->widget(0), w.eenmTab());
        QVERIFY(w.findChild<QAction *>(QStringLiteral("actionDesign"))->shortcut() == QKeySequence(Qt::Key_F5));
        QVERIFY(!w.findChild<QAction *>(QStringLiteral("actionExportReport"))->toolTip().isEmpty());
    }

    void cancelInThePromptKeepsTheWindow()
    {
        MainWindow w;
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        edit(w);
        QString seen;
        test::answerNextMessageBox(QMessageBox::Cancel, &seen);
        QVERIFY(!w.close());
        QCOMPARE(seen, QStringLiteral("unsavedChangesBox"));
        QVERIFY(w.isVisible());
        QVERIFY(w.eenmTab()->isModified());

        test::answerNextMessageBox(QMessageBox::Discard, &seen);
        QVERIFY(w.close());
        QVERIFY(!w.isVisible());
    }

    void noPromptWithoutChanges()
    {
        MainWindow w;
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QVERIFY(w.close()); // a prompt would block here with nobody to answer it
    }

    void saveInThePromptWritesTheFile()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("joao.json"));
        MainWindow w;
        QVERIFY(w.savePatientTo(path)); // gives the tab a path, so Save does not ask for one
        edit(w);
        test::answerNextMessageBox(QMessageBox::Save);
        QVERIFY(w.maybeSave());
        QVERIFY(!w.eenmTab()->isModified());
        const auto reread = io::readPatientFile(path);
        QVERIFY(reread.patient.has_value());
        QVERIFY(reread.patient->name.endsWith(QStringLiteral(" Joao")));
    }

    void savedSessionReopensWithItsSpecifications()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("maria.json"));
        MainWindow w;
        auto *settling = w.findChild<QDoubleSpinBox *>(QStringLiteral("settlingSpin"));
        auto *band = w.findChild<QDoubleSpinBox *>(QStringLiteral("settlingBandSpin"));
        auto *preset = w.findChild<QComboBox *>(QStringLiteral("simPresetCombo"));
        QVERIFY(settling && band && preset);
        settling->setValue(3.0);
        QVERIFY(w.eenmTab()->isModified()); // the specifications are part of the saved session
        preset->setCurrentIndex(1);
        emit preset->activated(1); // Firmware (PIC18F4520 as programmed)
        band->setValue(1.0);
        w.eenmTab()->designNow();
        QVERIFY(w.savePatientTo(path));
        QCOMPARE(io::readPatientFile(path).version, 2);

        w.eenmTab()->newPatient();
        QCOMPARE(settling->value(), 4.0);
        QCOMPARE(preset->currentIndex(), 0);
        QVERIFY(w.openPatientFile(path));
        QCOMPARE(settling->value(), 3.0);
        QCOMPARE(band->value(), 1.0);
        QCOMPARE(preset->currentIndex(), 1);
        const eenm::StudySpec spec = w.eenmTab()->studySpec();
        QCOMPARE(spec.simulation.derivative, control::DerivativeOn::Measurement);
        QCOMPARE(spec.design.settlingTimeS, 3.0);
        QVERIFY(!w.eenmTab()->isModified());
        QVERIFY(!w.statusBar()->currentMessage().contains(QStringLiteral("defaults")));
    }

    void versionOneFileOpensWithTheDefaults_data()
    {
        QTest::addColumn<QString>("lang");
        QTest::addColumn<QString>("said");
        QTest::newRow("en") << "en" << "the specifications and the simulation are the defaults";
        QTest::newRow("pt_BR") << "pt_BR" << "as especificações e a simulação são as padrão";
    }

    void versionOneFileOpensWithTheDefaults()
    {
        QFETCH(QString, lang);
        QFETCH(QString, said);
        QVERIFY(widgets::installTranslations(lang));
        MainWindow w;
        w.findChild<QDoubleSpinBox *>(QStringLiteral("settlingSpin"))->setValue(3.0); // the session before
        w.eenmTab()->setModified(false);
        QVERIFY(w.openPatientFile(QStringLiteral(REHAB_TEST_DATA_DIR "/io/patient_v1_maria.json")));
        QCOMPARE(w.eenmTab()->studySpec().patient.name, QStringLiteral("Maria Aparecida Souza"));
        QCOMPARE(w.eenmTab()->studySpec().design.settlingTimeS, 4.0); // the default, not the previous session's
        QCOMPARE(w.eenmTab()->openedFileVersion(), 1);
        QVERIFY2(w.statusBar()->currentMessage().contains(said), qPrintable(w.statusBar()->currentMessage()));
    }

    void recentFilesAndTitle()
    {
        QTemporaryDir dir;
        const QString a = dir.filePath(QStringLiteral("a.json")), b = dir.filePath(QStringLiteral("b.json"));
        MainWindow w;
        QVERIFY(w.windowTitle().contains(QStringLiteral("Untitled")));
        QVERIFY(w.savePatientTo(a));
        QVERIFY(w.savePatientTo(b));
        QVERIFY(w.openPatientFile(a));
        QCOMPARE(w.recentFiles().size(), 2);
        QCOMPARE(w.recentFiles().first(), QFileInfo(a).absoluteFilePath());
        QVERIFY(w.windowTitle().contains(QStringLiteral("a.json")));
        auto *recent = w.findChild<QMenu *>(QStringLiteral("recentMenu"));
        QCOMPARE(recent->actions().size(), 2);
    }

    void windowStateIsRemembered()
    {
        {
            MainWindow w;
            w.show();
            QVERIFY(QTest::qWaitForWindowExposed(&w));
            w.resize(1500, 820);
            QVERIFY(w.close());
        }
        MainWindow again;
        QCOMPARE(again.size(), QSize(1500, 820));
    }

    void languageSwitchKeepsTheStudy()
    {
        MainWindow w;
        w.eenmTab()->findChild<QDoubleSpinBox *>(QStringLiteral("betaSpin"))->setValue(27.0);
        w.eenmTab()->designNow();
        const QString kp = w.findChild<QLineEdit *>(QStringLiteral("kpEdit"))->text();
        auto *pt = w.findChild<QAction *>(QStringLiteral("actionLanguage_pt_BR"));
        QVERIFY(pt);
        pt->trigger();
        QCOMPARE(widgets::currentLanguage(), QStringLiteral("pt_BR"));
        QCOMPARE(w.eenmTab()->studySpec().patient.beta, 27.0);
        QCOMPARE(w.findChild<QLineEdit *>(QStringLiteral("kpEdit"))->text(), kp);
        QCOMPARE(w.menuBar()->actions().first()->text(), QStringLiteral("&Arquivo"));
        QCOMPARE(w.findChild<QPushButton *>(QStringLiteral("designButton"))->text(), QStringLiteral("&Projetar e simular"));
        QCOMPARE(QSettings().value(QStringLiteral("language")).toString(), QStringLiteral("pt_BR"));
        w.findChild<QAction *>(QStringLiteral("actionLanguage_en"))->trigger();
        QCOMPARE(w.menuBar()->actions().first()->text(), QStringLiteral("&File"));
    }

    void languageSwitchWhileTelemetryRuns()
    {
        // The window rebuilds its widgets in the new language; the chair's link, its virtual chair and the telemetry
        // go on in the new Device view.
        QTemporaryDir dir;
        MainWindow w;
        w.resize(1280, 800);
        w.show();
        auto *panel = w.findChild<widgets::DspPanel *>(QStringLiteral("dspPanel"));
        QVERIFY(panel);
        widgets::DspPanel::VirtualOptions o;
        o.flashPath = dir.filePath(QStringLiteral("chair.flash"));
        panel->setVirtualOptions(o);
        QVERIFY(panel->selectPort(widgets::DspPanel::virtualPortId()));
        panel->connectChair();
        QTRY_VERIFY_WITH_TIMEOUT(panel->isConnected(), 10000);
        panel->setTelemetry(true);
        QTRY_VERIFY_WITH_TIMEOUT(panel->recorder().size() > 10, 5000);
        const auto *chair = panel->virtualChair();
        QVERIFY(chair && chair->status().running);
        w.findChild<QAction *>(QStringLiteral("actionLanguage_pt_BR"))->trigger();
        QCOMPARE(widgets::currentLanguage(), QStringLiteral("pt_BR"));
        auto *after = w.findChild<widgets::DspPanel *>(QStringLiteral("dspPanel"));
        QVERIFY(after && after != panel);
        QVERIFY(after->isConnected());
        QVERIFY(after->telemetryOn());
        QCOMPARE(after->virtualChair(), chair); // the same chair, still running
        const std::size_t before = after->recorder().size();
        QTRY_VERIFY_WITH_TIMEOUT(after->recorder().size() > before + 10, 5000);
        QCOMPARE(int(after->recorder().stats(1e9).gaps), 0);
        auto *telemetry = after->findChild<QPushButton *>(QStringLiteral("telemetryButton"));
        QVERIFY(telemetry && telemetry->isChecked() && telemetry->text().contains(QStringLiteral("telemetria")));
        // And back, then off: the switch can happen again and the link still answers.
        w.findChild<QAction *>(QStringLiteral("actionLanguage_en"))->trigger();
        after = w.findChild<widgets::DspPanel *>(QStringLiteral("dspPanel"));
        QVERIFY(after->isConnected() && after->telemetryOn());
        after->setTelemetry(false);
        QTRY_VERIFY_WITH_TIMEOUT(!after->telemetryOn() && !after->busy(), 5000);
        QVERIFY(after->isConnected());
        after->disconnectChair();
        QVERIFY(!after->isConnected());
    }

    void grabbedWindowShowsTheDesign_data()
    {
        QTest::addColumn<QString>("language");
        QTest::newRow("en") << QStringLiteral("en");
        QTest::newRow("pt_BR") << QStringLiteral("pt_BR");
    }

    /// Renders the window offscreen (the firmware preset with the derivative on the error and te = 0.5 s, which
    /// wraps the D/A); saved as PNG when REHAB_SCREENSHOT_DIR is set, for people to look at.
    void grabbedWindowShowsTheDesign()
    {
        QFETCH(QString, language);
        QVERIFY(widgets::installTranslations(language));
        MainWindow w;
        w.resize(1440, 880);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        auto *sim = w.findChild<QComboBox *>(QStringLiteral("simPresetCombo"));
        sim->setCurrentIndex(1);
        emit sim->activated(1);
        w.findChild<QComboBox *>(QStringLiteral("derivativeCombo"))->setCurrentIndex(0);
        w.findChild<QDoubleSpinBox *>(QStringLiteral("settlingSpin"))->setValue(0.5);
        w.eenmTab()->designNow();
        QTest::qWait(100); // layouts settle (word-wrapped labels take a second pass)
        const QImage img = w.grab().toImage();
        QVERIFY(img.width() >= 1440);
        // a real picture: many colours (plots, icons, text), not a blank or single-colour frame
        QSet<QRgb> colours;
        for (int y = 0; y < img.height(); y += 3)
            for (int x = 0; x < img.width(); x += 3)
                colours.insert(img.pixel(x, y));
        QVERIFY2(colours.size() > 100, qPrintable(QString::number(colours.size())));
        QVERIFY(w.eenmTab()->resultsPanel()->warningCodes().contains(QStringLiteral("dac-wrap")));
        const QString dir = qEnvironmentVariable("REHAB_SCREENSHOT_DIR");
        if (!dir.isEmpty())
            QVERIFY(img.save(QDir(dir).filePath(QStringLiteral("workbench_%1.png").arg(language))));
    }
};

QTEST_MAIN(TestMainWindow)
#include "tst_main_window.moc"
