// SPDX-License-Identifier: GPL-3.0-or-later
// The Frequency view of the EENM-PID tab: the study's margins shown, marks at their frequencies, edits, unstable loops.
#include "widget_test_util.h"

#include "core/control/frequency_response.h"
#include "widgets/eenm/eenm_tab.h"
#include "widgets/plot/frequency_view.h"
#include "widgets/eenm/results_panel.h"
#include "widgets/plot/response_plot.h"

#include <QDoubleSpinBox>
#include <QLabel>
#include <QTabWidget>
#include <QtTest>

#include <cmath>

using namespace rehab;
using rehab::test::seriesStarting;
using rehab::widgets::EenmTab;
using rehab::widgets::FrequencyView;
using rehab::widgets::ResponsePlot;

namespace {
QStringList expectedValues(const control::StabilityMargins &m)
{
    QStringList out;
    for (const widgets::MarginRow &r : widgets::marginRows(m))
        out << r.code + QLatin1Char('=') + r.value;
    return out;
}

/// The loop k / (z - a) at Ts = 0.01 s.
control::TransferFunction lag(double k, double a)
{
    return control::TransferFunction::discrete(control::Polynomial::fromDescending({k}),
                                               control::Polynomial::fromDescending({1.0, -a}), 0.01);
}
} // namespace

class TestFrequencyView : public QObject {
    Q_OBJECT

private slots:
    void initTestCase() { test::isolateSettings(); }

    /// The tab's view shows the margins of the study the tab ran, with the marks at the crossovers.
    void showsTheStudysMargins()
    {
        EenmTab tab;
        auto *views = tab.findChild<QTabWidget *>(QStringLiteral("eenmViews"));
        QVERIFY(views);
        FrequencyView *view = tab.frequencyView();
        QVERIFY(view);
        QCOMPARE(views->indexOf(view), 3); // after Fatigue, before Stimulator
        views->setCurrentWidget(view);
        const control::StabilityMargins &m = tab.result().margins;
        QVERIFY(m.stable && m.gainCrossoverRadS && m.phaseCrossoverRadS);
        QCOMPARE(view->shownValues(), expectedValues(m));
        QVERIFY(view->shownValues().join(QLatin1Char(' ')).contains(
            QLocale().toString(*m.gainMarginDb, 'f', 2)));

        // the marks on the magnitude plot: at wc on 0 dB, at w180 on -GM dB
        const auto &marks = view->magnitudePlot()->markers();
        QCOMPARE(int(marks.size()), 2);
        QCOMPARE(marks[0].x, *m.gainCrossoverRadS);
        QCOMPARE(marks[0].y, 0.0);
        QCOMPARE(marks[1].x, *m.phaseCrossoverRadS);
        QVERIFY(std::abs(marks[1].y + *m.gainMarginDb) <= 1e-9);
        // the drawn curve passes through the marks: the margin frequencies are grid points
        const auto *curve = seriesStarting(*view->magnitudePlot(), QStringLiteral("|L"));
        QVERIFY(curve);
        const auto at = std::find(curve->x.begin(), curve->x.end(), *m.gainCrossoverRadS);
        QVERIFY(at != curve->x.end());
        QVERIFY(std::abs(curve->y[std::size_t(at - curve->x.begin())]) <= 1e-9);
        QVERIFY(seriesStarting(*view->magnitudePlot(), QStringLiteral("GM = ")));
        QCOMPARE(curve->x.back(), M_PI / tab.studySpec().design.samplingTimeS);

        // the phase plot: wc at -180 + PM, the -180 line, the PM drawn
        const auto &pmarks = view->phasePlot()->markers();
        QCOMPARE(int(pmarks.size()), 2);
        QCOMPARE(pmarks[0].x, *m.gainCrossoverRadS);
        QVERIFY(std::abs(std::remainder(pmarks[0].y + 180.0 - *m.phaseMarginDeg, 360.0)) <= 1e-9);
        QCOMPARE(pmarks[1].x, *m.phaseCrossoverRadS);
        QVERIFY(std::abs(std::remainder(pmarks[1].y + 180.0, 360.0)) <= 1e-9);
        const auto *pm = seriesStarting(*view->phasePlot(), QStringLiteral("PM = "));
        QVERIFY(pm);
        QVERIFY(std::abs(pm->y[1] - pm->y[0] - *m.phaseMarginDeg) <= 1e-9);

        // Nyquist: the -1 point, the 1/Ms circle around it, the point of the curve nearest -1 on that circle
        const auto *minusOne = seriesStarting(*view->nyquistPlot(), QStringLiteral("−1"));
        QVERIFY(minusOne);
        QCOMPARE(minusOne->x.front(), -1.0);
        const auto *msCircle = seriesStarting(*view->nyquistPlot(), QStringLiteral("1/Ms"));
        QVERIFY(msCircle);
        for (std::size_t i = 0; i < msCircle->x.size(); ++i)
            QVERIFY(std::abs(std::hypot(msCircle->x[i] + 1.0, msCircle->y[i]) - m.modulusMargin) <= 1e-12);
        const auto *nearest = seriesStarting(*view->nyquistPlot(), QStringLiteral("nearest point"));
        QVERIFY(nearest);
        QVERIFY(std::abs(std::hypot(nearest->x[0] + 1.0, nearest->y[0]) - m.modulusMargin) <= 1e-9);
        QVERIFY(view->verdictText().startsWith(QStringLiteral("Stable closed loop.")));

        // shown, the Nyquist view stays around -1 and the unit circle (the curve goes to infinity with the
        // integrator; a layout made while hidden must not leave the view wide)
        tab.resize(1280, 760);
        tab.show();
        QVERIFY(QTest::qWaitForWindowExposed(&tab));
        QTRY_VERIFY(view->nyquistPlot()->isVisible());
        view->nyquistPlot()->grab(); // laid out and drawn
        const ResponsePlot &ny = *view->nyquistPlot();
        QVERIFY2(ny.xMin() < -2.0 && ny.xMax() > 1.0 && ny.yMin() < -1.0 && ny.yMax() > 1.0,
                 qPrintable(QStringLiteral("%1 %2 %3 %4").arg(ny.xMin()).arg(ny.xMax()).arg(ny.yMin()).arg(ny.yMax())));
        QVERIFY2(ny.xMax() - ny.xMin() < 20.0 && ny.yMax() - ny.yMin() < 20.0,
                 qPrintable(QStringLiteral("%1 %2 %3 %4").arg(ny.xMin()).arg(ny.xMax()).arg(ny.yMin()).arg(ny.yMax())));

        // the results panel lists the same margins
        const QStringList panel = tab.resultsPanel()->marginTexts();
        QCOMPARE(panel.size(), int(widgets::marginRows(m).size()));
        QVERIFY(panel.join(QLatin1Char('\n')).contains(QStringLiteral("Phase margin: ")
                                                       + QLocale().toString(*m.phaseMarginDeg, 'f', 1)));
    }

    /// An edit of the patient or the specifications redesigns; the view follows with the new study's margins.
    void followsAnEdit_data()
    {
        QTest::addColumn<QString>("spin");
        QTest::addColumn<QString>("value");
        // (not beta: the design divides the gains by it, the loop C G stays the same)
        QTest::newRow("xi") << QStringLiteral("xiSpin") << QStringLiteral("0.45");
        QTest::newRow("wn") << QStringLiteral("wnSpin") << QStringLiteral("22");
        QTest::newRow("settling time") << QStringLiteral("settlingSpin") << QStringLiteral("1.5");
    }
    void followsAnEdit()
    {
        QFETCH(QString, spin);
        QFETCH(QString, value);
        EenmTab tab;
        FrequencyView *view = tab.frequencyView();
        const QStringList before = view->shownValues();
        const double wcBefore = view->magnitudePlot()->markers().at(0).x;
        auto *box = tab.findChild<QDoubleSpinBox *>(spin);
        QVERIFY(box);
        test::typeInto(box, value);
        QTRY_VERIFY(!tab.designPending());
        const eenm::StudyResult expected = eenm::runStudy(tab.studySpec());
        QVERIFY(expected.ok());
        QTRY_COMPARE(view->shownValues(), expectedValues(expected.margins));
        QVERIFY(view->shownValues() != before);
        QCOMPARE(view->magnitudePlot()->markers().at(0).x, *expected.margins.gainCrossoverRadS);
        QVERIFY(view->magnitudePlot()->markers().at(0).x != wcBefore);
    }

    /// Gains that make the loop unstable: said in words with the number of poles, and the rule each number breaks.
    void saysWhenTheLoopIsUnstable_data()
    {
        QTest::addColumn<double>("gainScale");
        QTest::addColumn<int>("poles");
        QTest::newRow("the design's gains times twice its gain margin") << 2.0 << -1;
        QTest::newRow("k / (z - a), |L| > 1 everywhere") << 0.0 << 1;
    }
    void saysWhenTheLoopIsUnstable()
    {
        QFETCH(double, gainScale);
        QFETCH(int, poles);
        FrequencyView view;
        control::StabilityMargins m;
        if (gainScale > 0.0) {
            eenm::StudySpec spec;
            spec.patient = *eenm::presetPatient(QStringLiteral("avg"));
            const eenm::StudyResult nominal = eenm::runStudy(spec);
            QVERIFY(nominal.margins.stable && nominal.margins.gainMargin);
            control::PidGains g = nominal.design.design->gains;
            const double scale = gainScale * *nominal.margins.gainMargin;
            g.kp *= scale;
            g.ki *= scale;
            g.kd *= scale;
            spec.simulation.gainsOverride = g;
            const eenm::StudyResult r = eenm::runStudy(spec);
            QVERIFY(r.design.design);
            m = r.margins;
            view.showStudy(r);
        } else {
            const control::TransferFunction loop = lag(2.2, 0.9);
            m = control::discreteMargins(loop);
            view.showLoop(loop, m, control::marginFindings(m, control::LoopSubject::PatientLoop));
        }
        QVERIFY(!m.stable);
        if (poles > 0)
            QCOMPARE(m.unstablePoles, poles);
        const QString text = view.verdictText();
        QVERIFY2(text.startsWith(QStringLiteral("Unstable closed loop: poles on or outside the unit circle: %1.").arg(m.unstablePoles)), qPrintable(text));
        QVERIFY2(text.contains(QStringLiteral("Do not use them.")), qPrintable(text)); // marginFindings' own words
        const auto *rule = view.findChild<QLabel *>(QStringLiteral("marginRule_closed-loop"));
        QVERIFY(rule && rule->isVisibleTo(&view));
        QVERIFY(view.shownValues().join(QLatin1Char(' ')).contains(
            QStringLiteral("closed-loop=UNSTABLE (poles on or outside the unit circle: %1)").arg(m.unstablePoles)));
        // for a person to look at (REHAB_GRAB_DIR): the unstable loop as the view shows it
        if (const QString dir = qEnvironmentVariable("REHAB_GRAB_DIR"); !dir.isEmpty()) {
            view.resize(900, 700);
            QString tag = QString::fromLatin1(QTest::currentDataTag()).left(12);
            for (QChar &c : tag)
                if (!c.isLetterOrNumber())
                    c = QLatin1Char('_');
            QVERIFY(view.grab().save(QStringLiteral("%1/frequency_unstable_%2.png").arg(dir, tag)));
        }
    }

    /// A stable loop that breaks the rules: each broken rule's text of marginFindings beside its number.
    void showsTheRuleEachNumberBreaks()
    {
        FrequencyView view;
        const control::TransferFunction loop = lag(1.7, 0.75); // stable, GM and PM small (tst_margins)
        const control::StabilityMargins m = control::discreteMargins(loop);
        QVERIFY(m.stable);
        const auto findings = control::marginFindings(m, control::LoopSubject::PatientLoop);
        QVERIFY(!findings.empty());
        for (const eenm::Diagnostic &d : findings) {
            const auto *rule = view.findChild<QLabel *>(QStringLiteral("marginRule_") + d.code);
            QVERIFY2(!rule || !rule->isVisibleTo(&view), qPrintable(d.code)); // nothing before the loop is shown
        }
        view.showLoop(loop, m, findings);
        for (const eenm::Diagnostic &d : findings) {
            const auto *rule = view.findChild<QLabel *>(QStringLiteral("marginRule_") + d.code);
            QVERIFY2(rule, qPrintable(d.code));
            QVERIFY(rule->isVisibleTo(&view));
            QCOMPARE(rule->text(), d.message);
        }
        QVERIFY(view.verdictText().contains(QStringLiteral("Margin rules broken: %1.").arg(findings.size())));
    }
};

QTEST_MAIN(TestFrequencyView)
#include "tst_frequency_view.moc"
