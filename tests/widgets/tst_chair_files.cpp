// SPDX-License-Identifier: GPL-3.0-or-later
// Chair files in the main window: new/open/save through the File menu's methods, the unsaved-chair prompt, the title.
#include "widget_test_util.h"

#include "core/io/chair_file.h"
#include "widgets/eenm/eenm_tab.h"
#include "widgets/main_window.h"
#include "widgets/translations.h"
#include "widgets/wheelchair/chair_document.h"
#include "widgets/wheelchair/wheelchair_tab.h"

#include <QAction>
#include <QDoubleSpinBox>
#include <QFile>
#include <QMenu>
#include <QMenuBar>
#include <QSettings>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QtTest>

using namespace rehab;
using rehab::widgets::MainWindow;

class TestChairFiles : public QObject {
    Q_OBJECT

    static QDoubleSpinBox *radius(MainWindow &w)
    {
        return w.wheelchairTab()->findChild<QDoubleSpinBox *>(QStringLiteral("wheelRadiusSpin"));
    }
    static widgets::ChairDocument *doc(MainWindow &w) { return w.wheelchairTab()->document(); }

private slots:
    void initTestCase() { test::isolateSettings(); }
    void init()
    {
        QSettings().clear();
        widgets::installTranslations(QStringLiteral("en"));
    }

    void fileMenuHasTheChairActions()
    {
        MainWindow w;
        const QList<QAction *> file = w.menuBar()->actions().first()->menu()->actions();
        for (const char *name : {"actionNewChair", "actionOpenChair", "actionSaveChair", "actionSaveChairAs"}) {
            auto *a = w.findChild<QAction *>(QLatin1String(name));
            QVERIFY2(a, name);
            QVERIFY(file.contains(a));
            QVERIFY(!a->toolTip().isEmpty());
        }
        QCOMPARE(w.findChild<QAction *>(QStringLiteral("actionSaveChairAs"))->text(), QStringLiteral("Save chair as…"));
    }

    void saveThenOpenRoundTrips()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("cadeira.chair.json"));
        MainWindow w;
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        w.tabs()->setCurrentWidget(w.wheelchairTab());
        QVERIFY(w.windowTitle().contains(QStringLiteral("Untitled chair")));
        test::typeInto(radius(w), QStringLiteral("0.2"));
        QVERIFY(doc(w)->isModified());
        QVERIFY(w.isWindowModified());
        wheelchair::ChairSetup s = doc(w)->setup();
        s.chair.left = {25.0, 0.08};
        s.speeds.turnWhileMoving = true;
        doc(w)->setSetup(s);

        QVERIFY(w.saveChairTo(path));
        QVERIFY(!doc(w)->isModified());
        QVERIFY(!w.isWindowModified());
        QVERIFY(w.windowTitle().contains(QStringLiteral("cadeira.chair.json")));
        QCOMPARE(w.recentChairFiles(), QStringList{QFileInfo(path).absoluteFilePath()});
        QVERIFY(io::readChairFile(path).config.has_value());

        w.findChild<QAction *>(QStringLiteral("actionNewChair"))->trigger(); // not modified: no prompt
        QCOMPARE(radius(w)->value(), 0.17);
        QVERIFY(doc(w)->path().isEmpty());
        QVERIFY(w.windowTitle().contains(QStringLiteral("Untitled chair")));

        w.tabs()->setCurrentWidget(w.eenmTab());
        QVERIFY(!w.windowTitle().contains(QStringLiteral("chair")));
        QVERIFY(w.openChairFile(path));
        QCOMPARE(w.tabs()->currentWidget(), w.wheelchairTab());
        QVERIFY(w.windowTitle().contains(QStringLiteral("cadeira.chair.json")));
        QCOMPARE(radius(w)->value(), 0.2);
        QCOMPARE(doc(w)->setup().chair.geometry.wheelRadiusM, double(0.2f)); // as the DSP holds it
        QCOMPARE(doc(w)->setup().chair.left.gainRadSPerV, 25.0);
        QCOMPARE(doc(w)->setup().chair.left.timeConstantS, 0.08);
        QVERIFY(doc(w)->setup().speeds.turnWhileMoving);
        QVERIFY(!doc(w)->isModified());
        auto *recent = w.findChild<QMenu *>(QStringLiteral("recentChairMenu"));
        QCOMPARE(recent->actions().size(), 1);
    }

    void badFileIsReportedAndChangesNothing()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("bad.chair.json"));
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(R"({"format":"rehab-workbench/chair","version":9})");
        f.close();
        MainWindow w;
        test::typeInto(radius(w), QStringLiteral("0.3"));
        QString seen;
        test::answerNextMessageBox(QMessageBox::Ok, &seen);
        QVERIFY(!w.openChairFile(path));
        QCOMPARE(seen, QStringLiteral("errorBox"));
        QCOMPARE(doc(w)->setup().chair.geometry.wheelRadiusM, 0.3);
        QVERIFY(doc(w)->isModified());
        QVERIFY(w.recentChairFiles().isEmpty());
    }

    void unsavedChairIsAskedAboutOnClose()
    {
        MainWindow w;
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        test::typeInto(radius(w), QStringLiteral("0.3"));
        QString seen;
        test::answerNextMessageBox(QMessageBox::Cancel, &seen);
        QVERIFY(!w.close());
        QCOMPARE(seen, QStringLiteral("unsavedChairBox"));
        QVERIFY(w.isVisible());
        QCOMPARE(doc(w)->setup().chair.geometry.wheelRadiusM, 0.3);
        // New chair asks too, and Cancel keeps what was typed
        test::answerNextMessageBox(QMessageBox::Cancel, &seen);
        w.findChild<QAction *>(QStringLiteral("actionNewChair"))->trigger();
        QCOMPARE(doc(w)->setup().chair.geometry.wheelRadiusM, 0.3);
        test::answerNextMessageBox(QMessageBox::Discard, &seen);
        QVERIFY(w.close());
        QVERIFY(!w.isVisible());
    }

    void saveInThePromptWritesTheChair()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("c.chair.json"));
        MainWindow w;
        QVERIFY(w.saveChairTo(path)); // gives the chair a path, so Save does not ask for one
        test::typeInto(radius(w), QStringLiteral("0.22"));
        test::answerNextMessageBox(QMessageBox::Save);
        QVERIFY(w.maybeSave());
        QVERIFY(!doc(w)->isModified());
        const auto reread = io::readChairFile(path);
        QVERIFY(reread.config.has_value());
        QCOMPARE(io::chairSetupOf(*reread.config).chair.geometry.wheelRadiusM, double(0.22f));
    }

    void languageSwitchKeepsTheChairAndTheTab()
    {
        MainWindow w;
        w.tabs()->setCurrentWidget(w.wheelchairTab());
        test::typeInto(radius(w), QStringLiteral("0.3"));
        w.findChild<QAction *>(QStringLiteral("actionLanguage_pt_BR"))->trigger();
        QCOMPARE(w.tabs()->currentWidget(), w.wheelchairTab());
        QCOMPARE(radius(w)->value(), 0.3);
        QCOMPARE(radius(w)->text(), QStringLiteral("0,300 m"));
        QVERIFY(doc(w)->isModified());
        QVERIFY(w.windowTitle().contains(QStringLiteral("Cadeira sem título")));
        QCOMPARE(w.findChild<QAction *>(QStringLiteral("actionSaveChairAs"))->text(), QStringLiteral("Salvar cadeira como…"));
    }
};

QTEST_MAIN(TestChairFiles)
#include "tst_chair_files.moc"
