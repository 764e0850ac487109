// SPDX-License-Identifier: GPL-3.0-or-later
// The Timing view of the EENM-PID tab: computed on a worker when shown and when the study changes, greyed meanwhile.
#include "widget_test_util.h"

#include "widgets/eenm/eenm_tab.h"
#include "widgets/eenm/timing_view.h"
#include "widgets/plot/response_plot.h"
#include "widgets/spin_box.h"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QTabWidget>
#include <QtTest>

using namespace rehab;
using rehab::test::seriesStarting;
using rehab::widgets::EenmTab;
using rehab::widgets::TimingView;

namespace {

QTabWidget *views(EenmTab &tab)
{
    return tab.findChild<QTabWidget *>(QStringLiteral("eenmViews"));
}
} // namespace

class TestTimingView : public QObject {
    Q_OBJECT

private slots:
    void initTestCase() { test::isolateSettings(); }

    /// Nothing is computed while the view is hidden; shown, it computes the study the tab shows, on a worker.
    void computesWhenShown()
    {
        EenmTab tab;
        tab.resize(1280, 800);
        tab.show();
        TimingView *view = tab.timingView();
        QVERIFY(view);
        QCOMPARE(views(tab)->tabText(views(tab)->indexOf(view)), QStringLiteral("Timing"));
        QTest::qWait(3 * TimingView::DebounceMs);
        QVERIFY(!view->currentRun()); // hidden: not computed
        QVERIFY(!view->isRunning());

        views(tab)->setCurrentWidget(view);
        QTRY_VERIFY_WITH_TIMEOUT(view->currentRun() != nullptr, 20000);
        const widgets::TimingRun &run = *view->currentRun();
        QVERIFY2(run.result.ok(), qPrintable(run.result.error));
        // the study the tab shows, as the controls give the sweep and the jitter
        const eenm::TimingSpec spec = view->timingSpec();
        QCOMPARE(run.spec.study.patient.beta, tab.studySpec().patient.beta);
        QCOMPARE(int(run.result.points.size()), spec.delayPoints);
        QCOMPARE(int(run.result.jitter.size()), spec.jitterRuns);
        const eenm::TimingResult again = eenm::runTiming(spec);
        QCOMPARE(run.result.largestDelayS.has_value(), again.largestDelayS.has_value());
        if (again.largestDelayS)
            QCOMPARE(*run.result.largestDelayS, *again.largestDelayS);
        QCOMPARE(run.result.jitterShareMeetingSpec, again.jitterShareMeetingSpec);

        // the plots: the sweep in microseconds, its limit, the jitter runs, the marks
        const widgets::ResponsePlot &settling = *view->settlingPlot();
        const auto *sweep = seriesStarting(settling, QStringLiteral("Constant delay"));
        QVERIFY(sweep);
        QCOMPARE(sweep->x.size(), run.result.points.size());
        QCOMPARE(sweep->x.back(), run.result.points.back().delayS * 1e6);
        QVERIFY(seriesStarting(settling, QStringLiteral("Specification: at most")));
        const auto *jitter = seriesStarting(settling, QStringLiteral("With jitter"));
        QVERIFY(jitter);
        QVERIFY(jitter->x.size() > 0);
        bool nominalMarked = false;
        for (const widgets::PlotMarker &m : settling.markers())
            nominalMarked = nominalMarked || m.label.startsWith(QStringLiteral("The controller's own delay"));
        QVERIFY(nominalMarked);
        QVERIFY(seriesStarting(*view->marginPlot(), QStringLiteral("Phase margin")));
        QVERIFY(!view->findChild<QLabel *>(QStringLiteral("timingSummary"))->text().isEmpty());
    }

    /// A change of the study greys the last run until the new one replaces it; a burst of edits makes one run.
    void aChangedStudyIsRecomputedAndGreyedMeanwhile()
    {
        EenmTab tab;
        tab.resize(1280, 800);
        tab.show();
        TimingView *view = tab.timingView();
        views(tab)->setCurrentWidget(view);
        QTRY_VERIFY_WITH_TIMEOUT(view->currentRun() != nullptr, 20000);
        QWidget *results = view->findChild<widgets::ResponsePlot *>(QStringLiteral("timingSettlingPlot"))->parentWidget();
        QVERIFY(results->isEnabled());
        const double before = view->currentRun()->result.nominal.metrics.settlingTimeS;

        QSignalSpy finished(view, &TimingView::finished);
        QSignalSpy designed(&tab, &EenmTab::designed);
        auto *beta = tab.findChild<QDoubleSpinBox *>(QStringLiteral("betaSpin"));
        QVERIFY(beta);
        auto *te = tab.findChild<QDoubleSpinBox *>(QStringLiteral("settlingSpin"));
        QVERIFY(te);
        te->setValue(2.0);
        QTRY_VERIFY(designed.count() > 0);
        QVERIFY(view->isStale());
        QVERIFY(!view->currentRun()); // the report takes no greyed run
        QVERIFY(!results->isEnabled());
        QTRY_VERIFY_WITH_TIMEOUT(!view->isStale(), 20000);
        QVERIFY(results->isEnabled());
        QCOMPARE(finished.count(), 1);
        QVERIFY(view->currentRun());
        QCOMPARE(view->currentRun()->spec.study.design.settlingTimeS, 2.0);
        QVERIFY(view->currentRun()->result.nominal.metrics.settlingTimeS != before);

        // the view's own controls: debounced into one run
        finished.clear();
        auto *points = view->findChild<QDoubleSpinBox *>(QStringLiteral("timingPointsSpin"));
        for (int n : {11, 12, 13, 14})
            points->setValue(n);
        QTRY_VERIFY_WITH_TIMEOUT(!view->isStale() && !view->isRunning(), 20000);
        QCOMPARE(finished.count(), 1);
        QCOMPARE(int(view->currentRun()->result.points.size()), 14);

        // without jitter: no jitter runs, no jitter points
        view->findChild<QCheckBox *>(QStringLiteral("timingJitterCheck"))->setChecked(false);
        QTRY_VERIFY_WITH_TIMEOUT(!view->isStale() && !view->isRunning(), 20000);
        QVERIFY(view->currentRun()->result.jitter.empty());
        QVERIFY(!seriesStarting(*view->settlingPlot(), QStringLiteral("With jitter")));
    }

    /// A jitter range across a period boundary is refused in words, and nothing stale is left as if current.
    void aJitterAcrossTwoPeriodsIsRefused()
    {
        EenmTab tab;
        tab.show();
        TimingView *view = tab.timingView();
        views(tab)->setCurrentWidget(view);
        view->setJitter(true, 0.5, 1.5, 10, 1);
        QTRY_VERIFY_WITH_TIMEOUT(!view->isStale() && !view->isRunning() && view->currentRun(), 20000);
        QVERIFY(!view->currentRun()->result.ok());
        const QString status = view->findChild<QLabel *>(QStringLiteral("timingStatus"))->text();
        QVERIFY2(status.contains(QStringLiteral("within one sampling period")), qPrintable(status));
        QVERIFY(!seriesStarting(*view->settlingPlot(), QStringLiteral("Constant delay")));
    }
};

QTEST_MAIN(TestTimingView)
#include "tst_timing_view.moc"
