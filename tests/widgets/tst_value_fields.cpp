// SPDX-License-Identifier: GPL-3.0-or-later
// Values change only when the user changes them: the wheel, wrong entries kept and flagged, the modified patient.
#include "widget_test_util.h"

#include "widgets/device/pic18_panel.h"
#include "widgets/device/dsp_panel.h"
#include "widgets/eenm/eenm_tab.h"
#include "widgets/eenm/output_limit_editor.h"
#include "widgets/eenm/robustness_view.h"
#include "widgets/plot/response_plot.h"
#include "widgets/spin_box.h"
#include "widgets/translations.h"
#include "widgets/wheelchair/chair_document.h"
#include "widgets/wheelchair/chair_panel.h"
#include "widgets/wheelchair/motion_view.h"
#include "widgets/wheelchair/sip_puff_view.h"
#include "widgets/wheelchair/speed_loop_view.h"
#include "widgets/wheelchair/wheelchair_tab.h"

#include <QAbstractSlider>
#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QTemporaryDir>
#include <QWheelEvent>
#include <QtTest>

#include <cmath>
#include <memory>

using namespace rehab;
using rehab::test::child;
using rehab::widgets::EenmTab;

namespace {

/// Turns of the wheel over `w` (negative: towards the user, "down"), as Qt delivers them to a widget.
void wheel(QWidget *w, int ticks)
{
    const QPointF local(w->width() / 2.0, w->height() / 2.0);
    QWheelEvent e(local, w->mapToGlobal(local), QPoint(), QPoint(0, 120 * ticks), Qt::NoButton, Qt::NoModifier,
                  Qt::NoScrollPhase, false);
    QApplication::sendEvent(w, &e);
}

bool isField(const QWidget *w)
{
    if (qobject_cast<const QAbstractSpinBox *>(w) || qobject_cast<const QComboBox *>(w))
        return true;
    return qobject_cast<const QAbstractSlider *>(w) && !qobject_cast<const QScrollBar *>(w);
}

/// What the user sees of a field's value.
QString shown(const QWidget *w)
{
    if (auto *s = qobject_cast<const QAbstractSpinBox *>(w))
        return s->text();
    if (auto *c = qobject_cast<const QComboBox *>(w))
        return QString::number(c->currentIndex());
    return QString::number(qobject_cast<const QAbstractSlider *>(w)->value());
}

QScrollBar *scrollBarAround(QWidget *w)
{
    for (QWidget *p = w->parentWidget(); p; p = p->parentWidget())
        if (auto *area = qobject_cast<QScrollArea *>(p))
            return area->verticalScrollBar();
    qFatal("no scroll area around %s", qPrintable(w->objectName()));
    return nullptr;
}

std::unique_ptr<QWidget> makeTab(const QString &which)
{
    if (which == QLatin1String("eenm"))
        return std::make_unique<EenmTab>();
    return std::make_unique<widgets::WheelchairTab>();
}

/// A view of either tab on its own, over `doc` (the wheelchair views).
std::unique_ptr<QWidget> makeView(const QString &which, widgets::ChairDocument *doc)
{
    if (which == QLatin1String("speedLoop"))
        return std::make_unique<widgets::SpeedLoopView>(doc);
    if (which == QLatin1String("motion"))
        return std::make_unique<widgets::MotionView>(doc);
    if (which == QLatin1String("sipPuff"))
        return std::make_unique<widgets::SipPuffView>(doc);
    if (which == QLatin1String("chair"))
        return std::make_unique<widgets::ChairPanel>(doc);
    if (which == QLatin1String("dsp"))
        return std::make_unique<widgets::DspPanel>(doc);
    if (which == QLatin1String("robustness"))
        return std::make_unique<widgets::RobustnessView>();
    if (which == QLatin1String("fatigue"))
        return std::make_unique<widgets::FatigueView>();
    if (which == QLatin1String("outputLimit"))
        return std::make_unique<widgets::OutputLimitEditor>();
    if (which == QLatin1String("pic18"))
        return std::make_unique<widgets::Pic18Panel>();
    qFatal("no view %s", qPrintable(which));
    return nullptr;
}

/// The loops and the decoder as the chair would run them.
QString chairValues(const wheelchair::ChairSetup &s)
{
    QStringList out;
    for (wheelchair::MotorSide side : {wheelchair::MotorSide::Left, wheelchair::MotorSide::Right}) {
        const wheelchair::MotorLoopSetup &l = s.loop(side);
        out << QString::number(l.gains.kp, 'g', 17) << QString::number(l.gains.ki, 'g', 17)
            << QString::number(l.gains.kd, 'g', 17) << QString::number(l.samplingTimeS, 'g', 17);
    }
    const wheelchair::SipPuffParams &p = s.sipPuff;
    for (double v : {p.fullScale, p.threshold, p.hysteresis, p.shortS, p.mediumS, p.longS, p.toleranceS, p.minGapS,
                     p.baselineTimeConstantS})
        out << QString::number(v, 'g', 17);
    return out.join(QLatin1Char(' '));
}

QString gainsOf(EenmTab &tab)
{
    return child<QLineEdit>(&tab, "kpEdit")->text() + QLatin1Char(' ') + child<QLineEdit>(&tab, "kiEdit")->text() +
           QLatin1Char(' ') + child<QLineEdit>(&tab, "kdEdit")->text();
}

/// The text of a spin box without its suffix.
QString entryOf(QAbstractSpinBox *box)
{
    QString t = box->text();
    if (auto *d = qobject_cast<QDoubleSpinBox *>(box); d && t.endsWith(d->suffix()))
        t.chop(d->suffix().size());
    return t;
}

void focusOut(QWidget *w)
{
    QFocusEvent out(QEvent::FocusOut, Qt::TabFocusReason);
    QApplication::sendEvent(w, &out);
}
} // namespace

class TestValueFields : public QObject {
    Q_OBJECT

private slots:
    void initTestCase() { test::isolateSettings(); }
    void init() { widgets::installTranslations(QStringLiteral("en")); }

    // ---- the wheel ----

    void unfocusedFieldsIgnoreTheWheel_data()
    {
        QTest::addColumn<QString>("tab");
        QTest::newRow("EENM-PID") << QStringLiteral("eenm");
        QTest::newRow("wheelchair") << QStringLiteral("wheelchair");
    }

    /// Every spin box, combo box and slider of the tab: three turns over it while it has no focus change nothing
    /// (the issue: 3 ticks took xi from 0.700 to 0.670), and the wheel does not give it focus.
    void unfocusedFieldsIgnoreTheWheel()
    {
        QFETCH(QString, tab);
        const auto w = makeTab(tab);
        w->resize(1280, 800);
        w->show();
        QVERIFY(QTest::qWaitForWindowExposed(w.get()));
        int checked = 0;
        for (QWidget *f : w->findChildren<QWidget *>()) {
            if (!isField(f))
                continue;
            ++checked;
            QVERIFY2((f->focusPolicy() & Qt::WheelFocus) != Qt::WheelFocus, qPrintable(f->objectName()));
            const QString before = shown(f);
            wheel(f, -3);
            wheel(f, 2);
            QVERIFY2(shown(f) == before, qPrintable(QStringLiteral("%1 (%2): %3 -> %4")
                                                        .arg(f->objectName(), QLatin1String(f->metaObject()->className()),
                                                             before, shown(f))));
        }
        QVERIFY2(checked >= 15, qPrintable(QString::number(checked)));
    }

    void wheelOverUnfocusedFieldScrollsThePanel_data()
    {
        QTest::addColumn<QString>("name");
        QTest::newRow("xi") << QStringLiteral("xiSpin");
        QTest::newRow("settling time") << QStringLiteral("settlingSpin");
        QTest::newRow("Simulation preset") << QStringLiteral("simPresetCombo");
        QTest::newRow("derivative") << QStringLiteral("derivativeCombo");
        QTest::newRow("arithmetic") << QStringLiteral("arithmeticCombo");
    }

    void wheelOverUnfocusedFieldScrollsThePanel()
    {
        QFETCH(QString, name);
        EenmTab tab;
        tab.resize(1280, 500); // the left panel is taller than its scroll area
        tab.show();
        QVERIFY(QTest::qWaitForWindowExposed(&tab));
        auto *field = tab.findChild<QWidget *>(name);
        QVERIFY(field);
        QScrollBar *bar = scrollBarAround(field);
        QVERIFY(bar->maximum() > 0);
        bar->setValue(bar->maximum() / 2);
        const int at = bar->value();
        const QString before = shown(field);
        const QString gains = gainsOf(tab);
        wheel(field, -3);
        QCOMPARE(shown(field), before);
        QVERIFY2(bar->value() > at, qPrintable(QStringLiteral("%1 -> %2").arg(at).arg(bar->value())));
        QVERIFY(!tab.designPending());
        QCOMPARE(gainsOf(tab), gains);
    }

    void wheelChangesAFieldOnlyWithFocus()
    {
        EenmTab tab;
        tab.show();
        tab.activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(&tab));
        auto *xi = child<QDoubleSpinBox>(&tab, "xiSpin");
        wheel(xi, -3);
        QCOMPARE(xi->value(), 0.69);
        QVERIFY(!xi->hasFocus()); // the wheel does not give it focus either
        xi->setFocus();
        QTRY_VERIFY(xi->hasFocus());
        wheel(xi, -3);
        QCOMPARE(xi->value(), 0.66); // 0.69 - 3 x 0.01
        QVERIFY(tab.designPending());
        auto *derivative = child<QComboBox>(&tab, "derivativeCombo");
        derivative->setFocus();
        QTRY_VERIFY(derivative->hasFocus());
        const int before = derivative->currentIndex(); // the firmware preset's: on the measurement
        wheel(derivative, before == 0 ? -1 : 1);
        QCOMPARE(derivative->currentIndex(), before == 0 ? 1 : 0);
    }

    void wheelOverUnfocusedChairFieldScrollsThePanel()
    {
        widgets::WheelchairTab tab;
        tab.resize(1280, 500);
        tab.show();
        QVERIFY(QTest::qWaitForWindowExposed(&tab));
        auto *radius = child<QDoubleSpinBox>(&tab, "wheelRadiusSpin");
        QScrollBar *bar = child<QScrollArea>(&tab, "chairParametersScroll")->verticalScrollBar();
        QVERIFY(bar->maximum() > 0);
        const double before = radius->value();
        wheel(radius, -3);
        QCOMPARE(radius->value(), before);
        QVERIFY(bar->value() > 0);
    }

    // ---- wrong entries ----

    void wrongEntryIsKeptFlaggedAndNotUsed_data()
    {
        QTest::addColumn<QString>("field");
        QTest::addColumn<QString>("typed");
        QTest::addColumn<QString>("label");   // where the message is
        QTest::addColumn<QString>("message"); // part of it
        QTest::newRow("negative wn") << QStringLiteral("wnSpin") << QStringLiteral("-5")
                                     << QStringLiteral("patientProblemLabel") << QStringLiteral("0.001 to 10000 rad/s");
        QTest::newRow("letters in beta") << QStringLiteral("betaSpin") << QStringLiteral("3x")
                                         << QStringLiteral("patientProblemLabel") << QStringLiteral("is not a number");
        QTest::newRow("huge beta") << QStringLiteral("betaSpin") << QStringLiteral("99999999")
                                   << QStringLiteral("patientProblemLabel") << QStringLiteral("0.001 to 10000 N·s");
        QTest::newRow("empty xi") << QStringLiteral("xiSpin") << QString() << QStringLiteral("patientProblemLabel")
                                  << QStringLiteral("Damping ξ is empty");
        QTest::newRow("settling time 0") << QStringLiteral("settlingSpin") << QStringLiteral("0")
                                         << QStringLiteral("specProblemLabel")
                                         << QStringLiteral("Desired settling time: 0 is outside the accepted range, "
                                                           "0.001 to 10000 s");
        QTest::newRow("30-bit A/D") << QStringLiteral("adcBitsSpin") << QStringLiteral("30")
                                    << QStringLiteral("specProblemLabel") << QStringLiteral("1 to 24 bits");
        QTest::newRow("output limit 500 V") << QStringLiteral("outputLimitSpin") << QStringLiteral("500")
                                            << QStringLiteral("specProblemLabel")
                                            << QStringLiteral("Clinical output limit: 500 is outside the accepted "
                                                              "range, 0.0001 to 100 V");
    }

    /// "-5" for wn stays "-5" (not 5.000), letters stay, 99999999 is not clamped to 9999, a settling time of 0
    /// does not revert to 4 s; the field is red with the accepted range named, and the last valid design stays,
    /// marked stale, until the entry is fixed.
    void wrongEntryIsKeptFlaggedAndNotUsed()
    {
        QFETCH(QString, field);
        QFETCH(QString, typed);
        QFETCH(QString, label);
        QFETCH(QString, message);
        EenmTab tab;
        tab.show();
        QVERIFY(QTest::qWaitForWindowExposed(&tab));
        auto *box = child<QAbstractSpinBox>(&tab, qPrintable(field));
        if (!box->isEnabled()) { // the converter fields with the converter on, the limit with the limit on
            child<QCheckBox>(&tab, field == QLatin1String("outputLimitSpin") ? "outputLimitCheck" : "adcEnabledCheck")
                ->setChecked(true);
            tab.designNow();
        }
        QVERIFY(box->isEnabled());
        const QString valid = entryOf(box);
        const QString gains = gainsOf(tab);
        auto *stale = child<QLabel>(&tab, "staleLabel");
        auto *problem = child<QLabel>(&tab, qPrintable(label));
        QVERIFY(!stale->isVisibleTo(&tab));
        QVERIFY(!problem->isVisibleTo(&tab));

        test::typeInto(box, typed);
        QCOMPARE(entryOf(box), typed);
        focusOut(box); // Qt rewrites the text from the value here
        QCOMPARE(entryOf(box), typed);
        QTest::keyClick(box, Qt::Key_Return); // and here
        QCOMPARE(entryOf(box), typed);
        QVERIFY(box->property("invalid").toBool());
        QVERIFY(problem->isVisibleTo(&tab));
        QVERIFY2(problem->text().contains(message), qPrintable(problem->text()));
        QTRY_VERIFY(!tab.designPending());
        QVERIFY(stale->isVisibleTo(&tab));
        QCOMPARE(gainsOf(tab), gains); // the last valid design stays
        QVERIFY(!child<QWidget>(&tab, "resultsPanel")->isEnabled());

        // nothing of it reaches the stimulator, a file or a report
        auto *device = tab.findChild<widgets::Pic18Panel *>();
        QVERIFY(device);
        bool asked = false;
        device->setConfirmation([&asked](const QString &, const QString &) {
            asked = true;
            return false;
        });
        device->push();
        QVERIFY(!asked);
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("p.json"));
        QVERIFY(tab.savePatient(path).has_value() == (label == QLatin1String("patientProblemLabel")));
        QVERIFY(tab.exportReport(dir.filePath(QStringLiteral("r.pdf"))).has_value());

        // fixed: designed again, nothing red
        test::typeInto(box, valid);
        QTRY_VERIFY(!tab.designPending());
        QVERIFY(!box->property("invalid").toBool());
        QVERIFY(!problem->isVisibleTo(&tab));
        QVERIFY(!stale->isVisibleTo(&tab));
        QCOMPARE(gainsOf(tab), gains);
        device->push();
        QVERIFY(asked);
    }

    void implausiblePatientIsWarnedNotRefused_data()
    {
        QTest::addColumn<QString>("field");
        QTest::addColumn<QString>("typed");
        QTest::addColumn<QString>("warning");
        QTest::newRow("beta 300") << QStringLiteral("betaSpin") << QStringLiteral("300") << QStringLiteral("β = 300 N·s");
        QTest::newRow("xi 0.1") << QStringLiteral("xiSpin") << QStringLiteral("0.1") << QStringLiteral("ξ = 0.1");
        QTest::newRow("wn in Hz") << QStringLiteral("wnSpin") << QStringLiteral("2.3") << QStringLiteral("not Hz");
    }

    void implausiblePatientIsWarnedNotRefused()
    {
        QFETCH(QString, field);
        QFETCH(QString, typed);
        QFETCH(QString, warning);
        EenmTab tab;
        tab.show();
        QVERIFY(QTest::qWaitForWindowExposed(&tab));
        auto *label = child<QLabel>(&tab, "patientWarningLabel");
        QVERIFY(!label->isVisibleTo(&tab)); // the average patient is plausible
        const QString gains = gainsOf(tab);
        test::typeInto(child<QAbstractSpinBox>(&tab, qPrintable(field)), typed);
        QTRY_VERIFY(!tab.designPending());
        QVERIFY(label->isVisibleTo(&tab));
        QVERIFY2(label->text().contains(warning), qPrintable(label->text()));
        QVERIFY(!child<QLabel>(&tab, "staleLabel")->isVisibleTo(&tab));
        QVERIFY(gainsOf(tab) != gains); // designed with it
        QVERIFY(!child<QLabel>(&tab, "patientProblemLabel")->isVisibleTo(&tab));
    }

    void wrongChairEntryIsKeptAndNotWritten_data()
    {
        QTest::addColumn<QString>("field");
        QTest::addColumn<QString>("typed");
        QTest::addColumn<QString>("message");
        QTest::newRow("radius 5 m") << QStringLiteral("wheelRadiusSpin") << QStringLiteral("5")
                                    << QStringLiteral("0.05 to 0.5 m");
        QTest::newRow("letters") << QStringLiteral("cruiseSpeedSpin") << QStringLiteral("fast")
                                 << QStringLiteral("\"fast\" is not a number");
        QTest::newRow("negative T") << QStringLiteral("leftTimeConstantSpin") << QStringLiteral("-2")
                                    << QStringLiteral("Left motor's time constant T: -2 is outside");
    }

    void wrongChairEntryIsKeptAndNotWritten()
    {
        QFETCH(QString, field);
        QFETCH(QString, typed);
        QFETCH(QString, message);
        widgets::ChairDocument doc;
        widgets::ChairPanel panel(&doc);
        panel.show();
        QVERIFY(QTest::qWaitForWindowExposed(&panel));
        const wheelchair::ChairSetup before = doc.setup();
        auto *box = child<QDoubleSpinBox>(&panel, qPrintable(field));
        const QString valid = entryOf(box);
        test::typeInto(box, typed);
        focusOut(box);
        QCOMPARE(entryOf(box), typed);
        QVERIFY(box->property("invalid").toBool());
        QVERIFY(!doc.isModified());
        QCOMPARE(doc.setup().chair.geometry.wheelRadiusM, before.chair.geometry.wheelRadiusM);
        QCOMPARE(doc.setup().speeds.cruiseSpeedMS, before.speeds.cruiseSpeedMS);
        QCOMPARE(doc.setup().chair.left.timeConstantS, before.chair.left.timeConstantS);
        auto *problem = child<QLabel>(&panel, "chairProblemLabel");
        QVERIFY(problem->isVisibleTo(&panel));
        QVERIFY2(problem->text().contains(message), qPrintable(problem->text()));
        // another field edited meanwhile: it goes through, the wrong one still does not
        test::typeInto(child<QDoubleSpinBox>(&panel, "turnRateSpin"), QStringLiteral("0.4"));
        QCOMPARE(doc.setup().speeds.turnRateRadS, 0.4);
        QCOMPARE(entryOf(box), typed);
        test::typeInto(box, valid);
        QVERIFY(!box->property("invalid").toBool());
        QVERIFY(!problem->isVisibleTo(&panel));
    }


    // ---- wrong entries in the other views ----

    void wrongViewEntryIsKeptFlaggedAndRefused_data()
    {
        QTest::addColumn<QString>("view");
        QTest::addColumn<QString>("field");
        QTest::addColumn<QString>("typed");
        QTest::addColumn<QString>("name");   // the field as the messages name it
        QTest::addColumn<bool>("pushed");    // a value the chair runs: reported to the document (the push refuses)
        QTest::newRow("speed loop Kp") << QStringLiteral("speedLoop") << QStringLiteral("leftKpSpin")
                                       << QStringLiteral("5000") << QStringLiteral("Kp of the left motor") << true;
        QTest::newRow("speed loop Ki letters") << QStringLiteral("speedLoop") << QStringLiteral("rightKiSpin")
                                               << QStringLiteral("2x") << QStringLiteral("Ki of the right motor") << true;
        QTest::newRow("speed loop Ts 0") << QStringLiteral("speedLoop") << QStringLiteral("rightTsSpin")
                                         << QStringLiteral("0")
                                         << QStringLiteral("Sampling period Ts of the right motor") << true;
        QTest::newRow("speed loop settling") << QStringLiteral("speedLoop") << QStringLiteral("leftSettlingSpin")
                                             << QStringLiteral("99")
                                             << QStringLiteral("Settling time of the left motor") << false;
        QTest::newRow("speed loop damping") << QStringLiteral("speedLoop") << QStringLiteral("leftDampingSpin")
                                            << QStringLiteral("0.1") << QStringLiteral("Damping of the left motor")
                                            << false;
        QTest::newRow("motion duration") << QStringLiteral("motion") << QStringLiteral("motionDuration")
                                         << QStringLiteral("100") << QStringLiteral("Duration") << false;
        QTest::newRow("decoder threshold") << QStringLiteral("sipPuff") << QStringLiteral("thresholdSpin")
                                           << QStringLiteral("200")
                                           << QStringLiteral("Threshold (% of full scale)") << true;
        QTest::newRow("decoder long window") << QStringLiteral("sipPuff") << QStringLiteral("longWindowSpin")
                                             << QStringLiteral("9")
                                             << QStringLiteral("Long window (backward, right)") << true;
        QTest::newRow("pulse height") << QStringLiteral("sipPuff") << QStringLiteral("pulseHeightSpin")
                                      << QStringLiteral("500") << QStringLiteral("Pulse height (% of full scale)")
                                      << false;
        QTest::newRow("robustness beta") << QStringLiteral("robustness") << QStringLiteral("robustnessBetaSpin")
                                         << QStringLiteral("150") << QStringLiteral("β range") << false;
        QTest::newRow("robustness patients") << QStringLiteral("robustness") << QStringLiteral("robustnessSamplesSpin")
                                             << QStringLiteral("0") << QStringLiteral("Patients") << false;
        QTest::newRow("fatigue session") << QStringLiteral("fatigue") << QStringLiteral("fatigueDurationSpin")
                                         << QStringLiteral("99999") << QStringLiteral("Session") << false;
    }

    /// What the EENM panels and the chair panel do, in the views that had plain spin boxes (issue 11): the entry is
    /// kept as typed and red, the value used stays the last valid one, and what would use it refuses, naming it.
    void wrongViewEntryIsKeptFlaggedAndRefused()
    {
        QFETCH(QString, view);
        QFETCH(QString, field);
        QFETCH(QString, typed);
        QFETCH(QString, name);
        QFETCH(bool, pushed);
        widgets::ChairDocument doc;
        const auto w = makeView(view, &doc);
        w->resize(1280, 800);
        w->show();
        QVERIFY(QTest::qWaitForWindowExposed(w.get()));
        auto *box = child<widgets::CheckedSpinBox>(w.get(), qPrintable(field));
        const double value = box->value();
        const QString chairBefore = chairValues(doc.setup());

        test::pasteInto(box, typed); // typed, "5000" would be used as 500 on the way, as in the EENM panels
        focusOut(box); // Qt rewrites the text from the value here
        QTest::keyClick(box, Qt::Key_Return); // and here
        QCOMPARE(box->entry(), typed);
        QVERIFY(box->property("invalid").toBool());
        QCOMPARE(box->value(), value);
        QVERIFY2(box->problem() && box->problem()->startsWith(name), qPrintable(box->problem().value_or(QString())));
        QTest::qWait(2 * widgets::MotionView::DebounceMs); // anything scheduled has run
        QCOMPARE(chairValues(doc.setup()), chairBefore);
        QVERIFY(!doc.isModified());
        const QString wrong = doc.wrongEntries().join(QLatin1Char(' '));
        QVERIFY2(wrong.contains(name) == pushed, qPrintable(wrong));

        // the view says so, and what would use it refuses, naming it
        QString said;
        if (view == QLatin1String("speedLoop")) {
            const QString side = field.startsWith(QLatin1String("left")) ? QStringLiteral("left") : QStringLiteral("right");
            said = child<QLabel>(w.get(), qPrintable(side + QStringLiteral("ProblemLabel")))->text();
            child<QPushButton>(w.get(), qPrintable(side + QStringLiteral("DesignButton")))->click();
            const QString note = child<QLabel>(w.get(), qPrintable(side + QStringLiteral("DesignNote")))->text();
            QVERIFY2(note.contains(name), qPrintable(note));
            QCOMPARE(chairValues(doc.setup()), chairBefore); // not designed
        } else if (view == QLatin1String("motion")) {
            auto *motion = static_cast<widgets::MotionView *>(w.get());
            said = child<QLabel>(w.get(), "motionError")->text();
            QVERIFY(std::abs(motion->linear().t.back() - value) < 1e-3); // simulated for the last valid duration
            QTemporaryDir dir;
            const QString path = dir.filePath(QStringLiteral("m.csv"));
            const auto e = motion->exportCsv(path);
            QVERIFY(e.has_value());
            QVERIFY2(e->contains(name), qPrintable(*e));
            QVERIFY(!QFile::exists(path));
        } else if (view == QLatin1String("sipPuff")) {
            said = child<QLabel>(w.get(), field == QLatin1String("pulseHeightSpin") ? "sourceError" : "decoderError")->text();
        } else if (view == QLatin1String("robustness")) {
            auto *r = static_cast<widgets::RobustnessView *>(w.get());
            r->run();
            QVERIFY(!r->isRunning());
            QVERIFY(!r->lastRun());
            said = child<QLabel>(w.get(), "robustnessStatus")->text();
        } else {
            auto *f = static_cast<widgets::FatigueView *>(w.get());
            f->run();
            QVERIFY(!f->isRunning());
            QVERIFY(!f->lastRun());
            said = child<QLabel>(w.get(), "fatigueStatus")->text();
        }
        QVERIFY2(said.contains(name), qPrintable(said));

        // corrected, nothing red and nothing refused
        test::typeInto(box, QLocale().toString(value));
        QVERIFY(!box->property("invalid").toBool());
        QVERIFY(!box->problem());
        QVERIFY(doc.wrongEntries().isEmpty());
    }

    void everyFieldOfAViewIsWheelGuarded_data()
    {
        QTest::addColumn<QString>("view");
        for (const char *v : {"speedLoop", "motion", "sipPuff", "chair", "dsp", "robustness", "fatigue", "outputLimit",
                              "pic18"})
            QTest::newRow(v) << QString::fromLatin1(v);
    }

    /// The views guard their own fields, so that a view shown outside its tab (or built after the tab's guard ran)
    /// does not take a wheel turn meant for the page.
    void everyFieldOfAViewIsWheelGuarded()
    {
        QFETCH(QString, view);
        widgets::ChairDocument doc;
        const auto w = makeView(view, &doc);
        int fields = 0;
        for (QWidget *f : w->findChildren<QWidget *>()) {
            if (!isField(f))
                continue;
            ++fields;
            QVERIFY2(widgets::wheelGuarded(f), qPrintable(QStringLiteral("%1 (%2)").arg(f->objectName(),
                                                                                    QLatin1String(f->metaObject()->className()))));
        }
        QVERIFY(fields > 0);
    }

    // ---- the patient's name follows its parameters ----

    void editedPresetIsMarkedModified()
    {
        EenmTab tab;
        tab.show();
        QVERIFY(QTest::qWaitForWindowExposed(&tab));
        auto *name = child<QLineEdit>(&tab, "nameEdit");
        auto *id = child<QLineEdit>(&tab, "idEdit");
        const QString average = name->text();
        QCOMPARE(id->text(), QStringLiteral("avg"));
        test::typeInto(child<QDoubleSpinBox>(&tab, "betaSpin"), QStringLiteral("28"));
        QCOMPARE(name->text(), QStringLiteral("%1 (modified)").arg(average));
        QVERIFY(id->text().isEmpty());
        QTRY_VERIFY(!tab.designPending());
        // the legend and the comparison say so
        bool found = false;
        for (const widgets::PlotSeriesData &s : tab.forcePlot()->series())
            if (s.name.startsWith(QStringLiteral("y(t)")))
                found = s.name.contains(QStringLiteral("(modified)"));
        QVERIFY(found);
        QVERIFY(tab.addComparison());
        found = false;
        for (const widgets::PlotSeriesData &s : tab.forcePlot()->series())
            found = found || (s.name.startsWith(average) && s.name.contains(QStringLiteral("(modified)")));
        QVERIFY(found);
        // back to the preset's values: its name again
        test::typeInto(child<QDoubleSpinBox>(&tab, "betaSpin"), QStringLiteral("30.5"));
        QCOMPARE(name->text(), average);
        QCOMPARE(id->text(), QStringLiteral("avg"));
        // typed into another preset's values: that preset
        test::typeInto(child<QDoubleSpinBox>(&tab, "betaSpin"), QStringLiteral("32.1"));
        test::typeInto(child<QDoubleSpinBox>(&tab, "xiSpin"), QStringLiteral("0.65"));
        test::typeInto(child<QDoubleSpinBox>(&tab, "wnSpin"), QStringLiteral("14.5"));
        QCOMPARE(id->text(), QStringLiteral("p4"));
        QCOMPARE(name->text(), eenm::presetPatient(QStringLiteral("p4"))->name);
        // a name the user typed is the user's: edits of the parameters leave it alone
        name->selectAll();
        QTest::keyClicks(name, QStringLiteral("Joao Souza"));
        test::typeInto(child<QDoubleSpinBox>(&tab, "betaSpin"), QStringLiteral("25"));
        test::typeInto(child<QDoubleSpinBox>(&tab, "wnSpin"), QStringLiteral("11"));
        QCOMPARE(name->text(), QStringLiteral("Joao Souza"));
        QVERIFY(id->text().isEmpty()); // the preset's key was not typed: it goes
    }

    void editedSavedPatientIsMarkedModified()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("maria.json"));
        {
            EenmTab writer;
            eenm::StudySpec spec = writer.studySpec();
            spec.patient.name = QStringLiteral("Maria Silva");
            spec.patient.id = QStringLiteral("HC-1234");
            spec.patient.beta = 28.25;
            writer.setStudySpec(spec);
            QVERIFY(!writer.savePatient(path));
        }
        EenmTab tab;
        QVERIFY(!tab.openPatient(path));
        auto *name = child<QLineEdit>(&tab, "nameEdit");
        auto *id = child<QLineEdit>(&tab, "idEdit");
        test::typeInto(child<QDoubleSpinBox>(&tab, "wnSpin"), QStringLiteral("13"));
        QCOMPARE(name->text(), QStringLiteral("Maria Silva (modified)"));
        QCOMPARE(id->text(), QStringLiteral("HC-1234")); // her record number still
        QCOMPARE(tab.studySpec().patient.beta, 28.25);
    }

    // ---- what the user sees ----

    void grabbedWithWrongEntries_data()
    {
        QTest::addColumn<QString>("language");
        QTest::addColumn<QSize>("size");
        for (const char *lang : {"en", "pt_BR"})
            for (const QSize &size : {QSize(1280, 800), QSize(1920, 1080)})
                QTest::addRow("%s %dx%d", lang, size.width(), size.height()) << QString::fromLatin1(lang) << size;
    }

    /// The EENM-PID tab with a wrong wn, an implausible beta and a wrong settling time, and the wheelchair tab with
    /// a wrong wheel radius; REHAB_GRAB_DIR keeps the PNGs for a person to look at.
    void grabbedWithWrongEntries()
    {
        QFETCH(QString, language);
        QFETCH(QSize, size);
        QVERIFY(widgets::installTranslations(language));
        const QString decimal = QLocale().decimalPoint();
        EenmTab tab;
        tab.resize(size);
        tab.show();
        QVERIFY(QTest::qWaitForWindowExposed(&tab));
        test::typeInto(child<QDoubleSpinBox>(&tab, "betaSpin"), QStringLiteral("300"));
        QTRY_VERIFY(!tab.designPending());
        test::typeInto(child<QDoubleSpinBox>(&tab, "wnSpin"), QStringLiteral("-5"));
        test::typeInto(child<QDoubleSpinBox>(&tab, "settlingSpin"), QStringLiteral("0"));
        QTRY_VERIFY(!tab.designPending());
        QVERIFY(child<QLabel>(&tab, "staleLabel")->isVisible());
        QVERIFY(child<QLabel>(&tab, "patientProblemLabel")->text().contains(QStringLiteral("0") + decimal + QStringLiteral("001")));
        QVERIFY(child<QLabel>(&tab, "patientWarningLabel")->isVisible() == false); // beta is fine, wn is wrong
        // the plausibility warning shows once the patient is valid
        test::typeInto(child<QDoubleSpinBox>(&tab, "wnSpin"), QStringLiteral("14%1%2").arg(decimal, QStringLiteral("4")));
        QVERIFY(child<QLabel>(&tab, "patientWarningLabel")->isVisible());
        QTest::qWait(50);
        widgets::WheelchairTab chair;
        chair.resize(size);
        chair.show();
        QVERIFY(QTest::qWaitForWindowExposed(&chair));
        test::typeInto(child<QDoubleSpinBox>(&chair, "wheelRadiusSpin"), QStringLiteral("5"));
        QVERIFY(child<QLabel>(&chair, "chairProblemLabel")->isVisible());
        QTest::qWait(50);
        const QString dir = qEnvironmentVariable("REHAB_GRAB_DIR");
        if (!dir.isEmpty()) {
            const QString tag = QStringLiteral("%1_%2x%3").arg(language).arg(size.width()).arg(size.height());
            QVERIFY(tab.grab().save(QDir(dir).filePath(QStringLiteral("value_fields_eenm_%1.png").arg(tag))));
            QVERIFY(chair.grab().save(QDir(dir).filePath(QStringLiteral("value_fields_chair_%1.png").arg(tag))));
        }
        widgets::installTranslations(QStringLiteral("en"));
    }
};

QTEST_MAIN(TestValueFields)
#include "tst_value_fields.moc"
