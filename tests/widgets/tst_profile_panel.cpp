// SPDX-License-Identifier: GPL-3.0-or-later
// The driving-profile panel driven like a user: add, duplicate, rename, delete, pick, the attendant, braking in red.
#include "widget_test_util.h"

#include "core/wheelchair/chair_study.h"
#include "widgets/main_window.h"
#include "widgets/translations.h"
#include "widgets/wheelchair/chair_document.h"
#include "widgets/wheelchair/profile_panel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QDir>
#include <QScrollArea>
#include <QScrollBar>
#include <QTabWidget>
#include <QWheelEvent>
#include <QtTest>

using namespace rehab;
using rehab::test::child;
using rehab::widgets::ChairDocument;
using rehab::widgets::ProfilePanel;

class TstProfilePanel : public QObject {
    Q_OBJECT
    static void click(QWidget *w, const char *name) { QTest::mouseClick(child<QPushButton>(w, QLatin1String(name)), Qt::LeftButton); }

private slots:
    void initTestCase()
    {
        test::isolateSettings();
        widgets::installTranslations(QStringLiteral("en"));
    }

    void addDuplicateRenamePickDelete()
    {
        ChairDocument doc;
        ProfilePanel panel(&doc);
        panel.show();
        auto *list = child<QComboBox>(&panel, QStringLiteral("profileCombo"));
        QCOMPARE(list->count(), 1);
        QVERIFY(!child<QPushButton>(&panel, QStringLiteral("deleteProfileButton"))->isEnabled()); // one profile stays
        // Duplicate the standard profile with a gentler deceleration: the copy is active, the original keeps its own.
        test::typeInto(child<QDoubleSpinBox>(&panel, QStringLiteral("decelerationSpin")), QStringLiteral("0.4"));
        QCOMPARE(doc.setup().profiles.activeProfile().decelerationMS2, 0.4);
        click(&panel, "duplicateProfileButton");
        QCOMPARE(doc.setup().profiles.profiles.size(), std::size_t(2));
        QCOMPARE(doc.setup().profiles.active, 1);
        QCOMPARE(doc.setup().profiles.activeProfile().name, doc.setup().profiles.profiles[0].name + QStringLiteral(" (copy)"));
        auto *name = child<QLineEdit>(&panel, QStringLiteral("profileNameEdit"));
        name->selectAll();
        QTest::keyClicks(name, QStringLiteral("Outdoor"));
        QCOMPARE(doc.setup().profiles.activeProfile().name, QStringLiteral("Outdoor"));
        QCOMPARE(list->itemText(1), QStringLiteral("Outdoor"));
        test::typeInto(child<QDoubleSpinBox>(&panel, QStringLiteral("tremorDampingSpin")), QStringLiteral("40"));
        QCOMPARE(doc.setup().profiles.activeProfile().tremorDampingPercent, 40.0);
        QCOMPARE(doc.setup().profiles.profiles[0].tremorDampingPercent, 0.0);
        // A name another profile has is not taken.
        name->selectAll();
        QTest::keyClicks(name, doc.setup().profiles.profiles[0].name.toUpper());
        QVERIFY(doc.setup().profiles.activeProfile().name.toCaseFolded() != doc.setup().profiles.profiles[0].name.toCaseFolded());
        QVERIFY(child<QLabel>(&panel, QStringLiteral("profileProblemLabel"))->text().contains(QStringLiteral("Another profile")));
        QVERIFY(!wheelchair::validateChairProfiles(doc.setup().profiles));
        name->selectAll();
        QTest::keyClicks(name, QStringLiteral("Outdoor"));
        QCOMPARE(doc.setup().profiles.activeProfile().name, QStringLiteral("Outdoor"));
        // Pick the first again: the setup drives with it, the edits of both are kept.
        list->setCurrentIndex(0);
        emit list->activated(0);
        QCOMPARE(doc.setup().profiles.active, 0);
        QCOMPARE(doc.setup().profiles.profiles[1].tremorDampingPercent, 40.0);
        QCOMPARE(child<QDoubleSpinBox>(&panel, QStringLiteral("tremorDampingSpin"))->value(), 0.0);
        // The attendant mark, then a new default profile, then delete it after a "Yes".
        child<QCheckBox>(&panel, QStringLiteral("attendantCheck"))->click();
        QCOMPARE(doc.setup().profiles.attendant, 0);
        QVERIFY(list->itemText(0).endsWith(QStringLiteral("(attendant)")));
        click(&panel, "addProfileButton");
        QCOMPARE(doc.setup().profiles.profiles.size(), std::size_t(3));
        QCOMPARE(doc.setup().profiles.active, 2);
        QVERIFY(doc.setup().profiles.activeProfile().decelerationMS2 == wheelchair::defaultDrivingProfile().decelerationMS2);
        QString seen;
        test::answerNextMessageBox(QMessageBox::Yes, [&](QMessageBox *box) { seen = box->text(); });
        click(&panel, "deleteProfileButton");
        QTRY_COMPARE(doc.setup().profiles.profiles.size(), std::size_t(2));
        QVERIFY(seen.contains(QStringLiteral("Profile 3")));
        QCOMPARE(doc.setup().profiles.attendant, 0);
        QVERIFY(!wheelchair::validateChairSetup(doc.setup()));
    }

    /// The braking check of the active profile: red, naming the distance and the limit, when over it.
    void brakingCheckShownRedOverTheLimit_data()
    {
        QTest::addColumn<QString>("decel");
        QTest::addColumn<bool>("over");
        QTest::newRow("0.6 m/s2: within 1 m") << QStringLiteral("0.6") << false;
        QTest::newRow("0.15 m/s2: over 1 m") << QStringLiteral("0.15") << true;
    }
    void brakingCheckShownRedOverTheLimit()
    {
        QFETCH(QString, decel);
        QFETCH(bool, over);
        ChairDocument doc;
        ProfilePanel panel(&doc);
        panel.show();
        test::typeInto(child<QDoubleSpinBox>(&panel, QStringLiteral("decelerationSpin")), decel);
        const wheelchair::BrakingCheckResult b =
            wheelchair::profileBrakingCheck(doc.setup(), wheelchair::activeProfileOf(doc.setup()));
        QCOMPARE(b.overLimit(), over);
        auto *label = child<QLabel>(&panel, QStringLiteral("profileBrakingLabel"));
        QVERIFY2(label->text().contains(QLocale().toString(b.forward.stoppingDistanceM, 'f', 2) + QStringLiteral(" m"))
                     && label->text().contains(QStringLiteral("limit 1.00 m")),
                 qPrintable(label->text()));
        QCOMPARE(label->property("overLimit").toBool(), over);
        QCOMPARE(label->styleSheet().contains(QStringLiteral("#c02020")), over);
        QCOMPARE(label->text().startsWith(QStringLiteral("Over the braking limit")), over);
    }

    /// The wheelchair tab with two profiles, the active one over its limit, scrolled to the profiles, at both sizes and
    /// in both languages: the panel is inside the side column (no horizontal clipping) and the red verdict is shown in
    /// the user's language. With REHAB_GRAB_DIR the window is saved as profiles_WxH_LANG.png to look at.
    void tabShowsTheProfiles_data()
    {
        QTest::addColumn<QString>("language");
        QTest::addColumn<QSize>("size");
        for (const char *language : {"en", "pt_BR"})
            for (const QSize size : {QSize(1280, 800), QSize(1920, 1080)})
                QTest::addRow("%dx%d/%s", size.width(), size.height(), language) << QString::fromLatin1(language) << size;
    }
    void tabShowsTheProfiles()
    {
        QFETCH(QString, language);
        QFETCH(QSize, size);
        QVERIFY(widgets::installTranslations(language));
        QLocale::setDefault(language == QLatin1String("pt_BR") ? QLocale(QLocale::Portuguese, QLocale::Brazil)
                                                               : QLocale(QLocale::English, QLocale::UnitedStates));
        widgets::MainWindow w;
        w.resize(size);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        auto *tabs = w.findChild<QTabWidget *>();
        QVERIFY(tabs);
        auto *panel = w.findChild<ProfilePanel *>(QStringLiteral("profilePanel"));
        QVERIFY(panel);
        for (int i = 0; i < tabs->count(); ++i)
            if (tabs->widget(i)->isAncestorOf(panel))
                tabs->setCurrentIndex(i);
        click(panel, "duplicateProfileButton");
        test::typeInto(child<QDoubleSpinBox>(panel, QStringLiteral("decelerationSpin")), language == QLatin1String("pt_BR") ? QStringLiteral("0,15") : QStringLiteral("0.15"));
        test::typeInto(child<QDoubleSpinBox>(panel, QStringLiteral("tremorDampingSpin")), QStringLiteral("20"));
        auto *scroll = w.findChild<QScrollArea *>(QStringLiteral("chairParametersScroll"));
        QVERIFY(scroll);
        QCoreApplication::processEvents();
        scroll->ensureWidgetVisible(panel, 0, 0);
        QCoreApplication::processEvents();
        auto *label = child<QLabel>(panel, QStringLiteral("profileBrakingLabel"));
        QVERIFY(label->property("overLimit").toBool());
        QVERIFY(label->isVisible());
        QVERIFY2(panel->width() <= scroll->viewport()->width(), qPrintable(QStringLiteral("%1 > %2").arg(panel->width()).arg(scroll->viewport()->width())));
        QVERIFY(label->height() >= label->heightForWidth(label->width()));
        if (language == QLatin1String("pt_BR"))
            QVERIFY2(label->text().contains(QStringLiteral("limite")), qPrintable(label->text()));
        const QString dir = qEnvironmentVariable("REHAB_GRAB_DIR");
        if (!dir.isEmpty())
            QVERIFY(w.grab().toImage().save(QDir(dir).filePath(QStringLiteral("profiles_%1x%2_%3.png").arg(size.width()).arg(size.height()).arg(language))));
        widgets::installTranslations(QStringLiteral("en"));
        QLocale::setDefault(QLocale(QLocale::English, QLocale::UnitedStates));
    }

    /// The mouse wheel over a field that does not have the focus changes nothing (the project's spin box guard).
    void wheelDoesNotChangeValues()
    {
        ChairDocument doc;
        ProfilePanel panel(&doc);
        panel.show();
        auto *limit = child<QDoubleSpinBox>(&panel, QStringLiteral("brakingLimitSpin"));
        child<QLineEdit>(&panel, QStringLiteral("profileNameEdit"))->setFocus();
        const QPointF at(limit->width() / 2.0, limit->height() / 2.0);
        QWheelEvent e(at, limit->mapToGlobal(at), QPoint(), QPoint(0, 120 * 3), Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
        QApplication::sendEvent(limit, &e);
        QCOMPARE(doc.setup().profiles.activeProfile().brakingLimitM, 1.0);
        QCOMPARE(limit->value(), 1.0);
    }
};

QTEST_MAIN(TstProfilePanel)
#include "tst_profile_panel.moc"
