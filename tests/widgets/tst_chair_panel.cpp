// SPDX-License-Identifier: GPL-3.0-or-later
// The chair panel driven like a user: typing into the fields, the pole forms, the problem line, motor identification.
#include "widget_test_util.h"

#include "core/io/csv.h"
#include "widgets/main_window.h"
#include "widgets/plot/response_plot.h"
#include "widgets/translations.h"
#include "widgets/wheelchair/chair_document.h"
#include "widgets/wheelchair/chair_panel.h"
#include "widgets/wheelchair/motor_identify_dialog.h"
#include "widgets/wheelchair/wheelchair_tab.h"

#include <QCheckBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QGroupBox>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>

using namespace rehab;
using rehab::test::child;
using rehab::wheelchair::MotorSide;
using rehab::widgets::ChairDocument;
using rehab::widgets::ChairPanel;
using rehab::widgets::MotorIdentifyDialog;

namespace {

/// A voltage step into K m / (T s + 1), sampled exactly (ZOH) at 1 ms, with a deterministic ±2 % disturbance.
QString writeStep(const QDir &dir, const char *name, double gain, double timeConstantS, double stepV)
{
    std::vector<double> t, u, y;
    const double ts = 1e-3, a = std::exp(-ts / timeConstantS);
    double speed = 0.0;
    unsigned lcg = 12345u;
    for (int k = 0; k <= 1200; ++k) {
        t.push_back(k * ts);
        u.push_back(k >= 200 ? stepV : 0.0);
        lcg = lcg * 1103515245u + 12345u;
        const double noise = (double((lcg >> 8) & 0xffff) / 65535.0 - 0.5) * 0.04 * gain * std::abs(stepV);
        y.push_back(speed + noise);
        speed = a * speed + (1.0 - a) * gain * u.back();
    }
    const QString path = dir.filePath(QLatin1String(name));
    if (auto e = io::writeCsvFile(path, {QStringLiteral("time_s"), QStringLiteral("voltage_v"), QStringLiteral("speed_rad_s")},
                                  {&t, &u, &y}))
        qFatal("%s", qPrintable(*e));
    return path;
}
} // namespace

class TestChairPanel : public QObject {
    Q_OBJECT

private slots:
    void initTestCase() { test::isolateSettings(); }
    void init() { widgets::installTranslations(QStringLiteral("en")); }

    void typingEditsTheDocumentWithoutRoundingTheRest()
    {
        ChairDocument doc;
        ChairPanel panel(&doc);
        panel.show();
        QVERIFY(!doc.isModified()); // building the panel is not an edit
        QCOMPARE(child<QLabel>(&panel, "leftPoleFormLabel")->text(), QStringLiteral("318.7 / (s + 10.09)"));
        QCOMPARE(child<QLabel>(&panel, "rightPoleFormLabel")->text(), QStringLiteral("135.4 / (s + 9.835)"));
        QSignalSpy changes(&doc, &ChairDocument::setupChanged);
        test::typeInto(child<QDoubleSpinBox>(&panel, "wheelRadiusSpin"), QStringLiteral("0.25"));
        QCOMPARE(doc.setup().chair.geometry.wheelRadiusM, 0.25);
        QVERIFY(doc.isModified());
        QVERIFY(!changes.isEmpty());
        // the other fields show rounded values; the document keeps the exact ones
        QCOMPARE(doc.setup().chair.left.gainRadSPerV, wheelchair::paperLeftMotor().gainRadSPerV);
        QCOMPARE(doc.setup().chair.left.timeConstantS, wheelchair::paperLeftMotor().timeConstantS);

        test::typeInto(child<QDoubleSpinBox>(&panel, "leftTimeConstantSpin"), QStringLiteral("0.2"));
        QCOMPARE(doc.setup().chair.left.timeConstantS, 0.2);
        QCOMPARE(doc.setup().chair.left.gainRadSPerV, wheelchair::paperLeftMotor().gainRadSPerV);
        QCOMPARE(child<QLabel>(&panel, "leftPoleFormLabel")->text(), QStringLiteral("157.9 / (s + 5)"));

        test::typeInto(child<QDoubleSpinBox>(&panel, "cruiseSpeedSpin"), QStringLiteral("0.8"));
        QCOMPARE(doc.setup().speeds.cruiseSpeedMS, 0.8);
        child<QCheckBox>(&panel, "turnWhileMovingCheck")->click();
        QVERIFY(doc.setup().speeds.turnWhileMoving);
        auto *name = child<QLineEdit>(&panel, "chairNameEdit");
        name->selectAll();
        QTest::keyClicks(name, QStringLiteral("Cadeira 7"));
        QCOMPARE(doc.setup().name, QStringLiteral("Cadeira 7"));
    }

    void followsTheDocumentWithoutEchoingIt()
    {
        ChairDocument doc;
        ChairPanel panel(&doc);
        QSignalSpy changes(&doc, &ChairDocument::setupChanged);
        doc.setMotor(MotorSide::Right, wheelchair::MotorModel::fromPoleForm(400.0, 20.0));
        QCOMPARE(changes.size(), 1); // the panel did not write back
        QCOMPARE(child<QDoubleSpinBox>(&panel, "rightGainSpin")->value(), 20.0);
        QCOMPARE(child<QDoubleSpinBox>(&panel, "rightTimeConstantSpin")->value(), 0.05);
        QCOMPARE(child<QLabel>(&panel, "rightPoleFormLabel")->text(), QStringLiteral("400 / (s + 20)"));
        wheelchair::ChairSetup s = doc.setup();
        s.chair.geometry.trackWidthM = 0.62;
        s.speeds.turnWhileMoving = true;
        doc.setSetup(s);
        QCOMPARE(changes.size(), 2);
        QCOMPARE(child<QDoubleSpinBox>(&panel, "trackWidthSpin")->value(), 0.62);
        QVERIFY(child<QCheckBox>(&panel, "turnWhileMovingCheck")->isChecked());
        doc.newChair();
        QCOMPARE(child<QDoubleSpinBox>(&panel, "trackWidthSpin")->value(), 0.56);
        QCOMPARE(changes.size(), 3);
    }

    void invalidValueIsKeptAndExplained()
    {
        ChairDocument doc;
        ChairPanel panel(&doc);
        panel.show();
        auto *problem = child<QLabel>(&panel, "chairProblemLabel");
        QVERIFY(problem->isHidden());
        test::typeInto(child<QDoubleSpinBox>(&panel, "leftGainSpin"), QStringLiteral("0"));
        QCOMPARE(doc.setup().chair.left.gainRadSPerV, 0.0); // what was typed is in the document
        QVERIFY(!problem->isHidden());
        QVERIFY2(problem->text().contains(QStringLiteral("motor gain must be positive")), qPrintable(problem->text()));
        QCOMPARE(child<QDoubleSpinBox>(&panel, "leftGainSpin")->value(), 0.0);
        test::typeInto(child<QDoubleSpinBox>(&panel, "leftGainSpin"), QStringLiteral("30"));
        QVERIFY(problem->isHidden());
        test::typeInto(child<QDoubleSpinBox>(&panel, "rightTimeConstantSpin"), QStringLiteral("0"));
        QVERIFY(problem->text().contains(QStringLiteral("time constant must be positive")));
        QCOMPARE(child<QLabel>(&panel, "rightPoleFormLabel")->text(), QStringLiteral("—"));
        const QString shots = qEnvironmentVariable("REHAB_SCREENSHOT_DIR");
        if (!shots.isEmpty())
            QVERIFY(panel.grab().save(QDir(shots).filePath(QStringLiteral("chair_panel_invalid.png"))));
    }

    void numbersFollowTheLocale()
    {
        QVERIFY(widgets::installTranslations(QStringLiteral("pt_BR")));
        ChairDocument doc;
        ChairPanel panel(&doc);
        QCOMPARE(child<QLabel>(&panel, "leftPoleFormLabel")->text(), QStringLiteral("318,7 / (s + 10,09)"));
        QCOMPARE(child<QDoubleSpinBox>(&panel, "wheelRadiusSpin")->text(), QStringLiteral("0,170 m"));
        QVERIFY(child<QDoubleSpinBox>(&panel, "wheelRadiusSpin")->toolTip().contains(QStringLiteral("0,05")));
        QCOMPARE(child<QGroupBox>(&panel, "motorsGroup")->title(), QStringLiteral("Motores"));
    }

    void identificationAppliesOnlyOnConfirmation()
    {
        QTemporaryDir dir;
        const QString path = writeStep(QDir(dir.path()), "right.csv", 20.0, 0.05, 6.0);
        ChairDocument doc;
        ChairPanel panel(&doc);
        const wheelchair::MotorModel before = doc.setup().chair.right;

        bool seen = false;
        auto e = panel.identifyFromRecording(MotorSide::Right, path, [&seen](MotorIdentifyDialog &d) {
            seen = true;
            [&] {
                QVERIFY(d.applyButton()->isEnabled());
                QCOMPARE(d.applyButton()->text(), QStringLiteral("&Apply to the right motor"));
                QCOMPARE(d.speedPlot()->series().size(), std::size_t(3)); // recorded, filtered, model
                QCOMPARE(d.residualPlot()->series().size(), std::size_t(1));
                QCOMPARE(d.voltagePlot()->series().front().y.back(), 6.0);
                QVERIFY2(d.summary()->text().contains(QStringLiteral("NRMSE")), qPrintable(d.summary()->text()));
                QVERIFY(d.summary()->text().contains(QStringLiteral("135.4 / (s + 9.835)"))); // the motor now
            }();
            return false; // "Keep the motor as is"
        });
        QVERIFY(seen);
        QVERIFY(!e);
        QCOMPARE(doc.setup().chair.right.gainRadSPerV, before.gainRadSPerV);
        QVERIFY(!doc.isModified());

        QSignalSpy status(&panel, &ChairPanel::statusMessage);
        e = panel.identifyFromRecording(MotorSide::Right, path, [](MotorIdentifyDialog &d) {
            QTimer::singleShot(0, d.applyButton(), &QPushButton::click);
            return d.exec() == QDialog::Accepted;
        });
        QVERIFY(!e);
        const wheelchair::MotorModel after = doc.setup().chair.right;
        QVERIFY2(std::abs(after.gainRadSPerV - 20.0) < 0.2, qPrintable(QString::number(after.gainRadSPerV)));
        QVERIFY2(std::abs(after.timeConstantS - 0.05) < 0.001, qPrintable(QString::number(after.timeConstantS)));
        QCOMPARE(doc.setup().chair.left.gainRadSPerV, wheelchair::paperLeftMotor().gainRadSPerV);
        QVERIFY(doc.isModified());
        QCOMPARE(child<QDoubleSpinBox>(&panel, "rightGainSpin")->value(), std::round(after.gainRadSPerV * 1000.0) / 1000.0);
        QCOMPARE(child<QLabel>(&panel, "rightPoleFormLabel")->text(), widgets::motorPoleFormText(after));
        QVERIFY(child<QLabel>(&panel, "rightPoleFormLabel")->text() != QStringLiteral("135.4 / (s + 9.835)"));
        QCOMPARE(status.size(), 1);
        QVERIFY(status.front().front().toString().contains(QStringLiteral("right.csv")));
    }

    void refusedRecordingIsExplained()
    {
        QTemporaryDir dir;
        const QString flat = writeStep(QDir(dir.path()), "flat.csv", 20.0, 0.05, 0.0);
        ChairDocument doc;
        ChairPanel panel(&doc);
        bool seen = false;
        const auto e = panel.identifyFromRecording(MotorSide::Left, flat, [&seen](MotorIdentifyDialog &d) {
            seen = true;
            [&] {
                QVERIFY(!d.applyButton()->isEnabled());
                QVERIFY2(d.summary()->text().contains(QStringLiteral("cannot support a fit")), qPrintable(d.summary()->text()));
                QVERIFY(d.summary()->text().contains(QStringLiteral("no step to identify from")));
                QCOMPARE(d.speedPlot()->series().size(), std::size_t(1)); // the recording is shown
                QVERIFY(d.residualPlot()->isHidden());
                const QString shots = qEnvironmentVariable("REHAB_SCREENSHOT_DIR");
                if (!shots.isEmpty())
                    QVERIFY(d.grab().save(QDir(shots).filePath(QStringLiteral("motor_identify_refused.png"))));
            }();
            return true; // even a confirmation cannot apply a refused fit
        });
        QVERIFY(seen);
        QVERIFY(e);
        QVERIFY2(e->contains(QStringLiteral("constant")), qPrintable(*e));
        QCOMPARE(doc.setup().chair.left.gainRadSPerV, wheelchair::paperLeftMotor().gainRadSPerV);
        QVERIFY(!doc.isModified());

        seen = false;
        const auto missing = panel.identifyFromRecording(MotorSide::Left, dir.filePath(QStringLiteral("none.csv")),
                                                         [&seen](MotorIdentifyDialog &) { return seen = true; });
        QVERIFY(!seen); // nothing to show
        QVERIFY(missing);
        QVERIFY(missing->contains(QStringLiteral("none.csv")));
    }

    void exampleRecordingGivesThePapersLeftMotor()
    {
        ChairDocument doc;
        ChairPanel panel(&doc);
        doc.setMotor(MotorSide::Left, {10.0, 0.5});
        const QString example = QStringLiteral(REHAB_SOURCE_DIR "/resources/examples/motor_left_step.csv");
        const auto e = panel.identifyFromRecording(MotorSide::Left, example, [](MotorIdentifyDialog &) { return true; });
        QVERIFY2(!e, qPrintable(e.value_or(QString())));
        const wheelchair::MotorModel m = doc.setup().chair.left;
        const wheelchair::MotorModel paper = wheelchair::paperLeftMotor();
        QVERIFY2(std::abs(m.gainRadSPerV / paper.gainRadSPerV - 1.0) < 0.02, qPrintable(QString::number(m.gainRadSPerV)));
        QVERIFY2(std::abs(m.timeConstantS / paper.timeConstantS - 1.0) < 0.03, qPrintable(QString::number(m.timeConstantS)));
    }

    void grabbedPanelAndDialog_data()
    {
        QTest::addColumn<QString>("language");
        QTest::newRow("en") << QStringLiteral("en");
        QTest::newRow("pt_BR") << QStringLiteral("pt_BR");
    }

    /// The window at 1600x1000 on the Wheelchair tab and the dialog on the example recording; saved as PNG when
    /// REHAB_SCREENSHOT_DIR is set, for people to look at.
    void grabbedPanelAndDialog()
    {
        QFETCH(QString, language);
        QSettings().clear();
        QVERIFY(widgets::installTranslations(language));
        widgets::MainWindow w;
        w.resize(1600, 1000);
        w.tabs()->setCurrentWidget(w.wheelchairTab());
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        auto *panel = child<ChairPanel>(w.wheelchairTab(), "chairPanel");
        QVERIFY(panel->isVisible());
        // every field fits: the panel is not wider than its scroll area
        auto *scroll = child<QWidget>(w.wheelchairTab(), "chairParametersScroll");
        QVERIFY2(panel->width() <= scroll->width(), qPrintable(QStringLiteral("%1 > %2").arg(panel->width()).arg(scroll->width())));
        QTest::qWait(50);
        const QString dir = qEnvironmentVariable("REHAB_SCREENSHOT_DIR");
        if (!dir.isEmpty())
            QVERIFY(w.grab().save(QDir(dir).filePath(QStringLiteral("chair_panel_%1.png").arg(language))));
        MotorIdentifyDialog d(MotorSide::Left, wheelchair::paperLeftMotor(), &w);
        QVERIFY(!d.load(QStringLiteral(REHAB_SOURCE_DIR "/resources/examples/motor_left_step.csv")));
        d.show();
        QVERIFY(QTest::qWaitForWindowExposed(&d));
        QTest::qWait(50);
        if (!dir.isEmpty())
            QVERIFY(d.grab().save(QDir(dir).filePath(QStringLiteral("motor_identify_%1.png").arg(language))));
        QVERIFY(d.summary()->text().contains(language == QLatin1String("en") ? QStringLiteral("Fitted") : QStringLiteral("Ajustado")));
    }
};

QTEST_MAIN(TestChairPanel)
#include "tst_chair_panel.moc"
