// SPDX-License-Identifier: GPL-3.0-or-later
// The speed-loop view: spin boxes and the region marker linked both ways, unstable choices flagged, the P and digital regions.
#include "core/control/stability_region.h"
#include "core/wheelchair/speed_loop_margins.h"
#include "widgets/plot/frequency_view.h"
#include "widgets/plot/region_plot.h"
#include "widgets/plot/response_plot.h"
#include "widgets/wheelchair/chair_document.h"
#include "widgets/wheelchair/speed_loop_view.h"
#include "widgets/wheelchair/wheelchair_tab.h"
#include "widgets/spin_box.h"
#include "widgets/translations.h"

#include "widget_test_util.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QStackedWidget>
#include <QTableWidget>
#include <QTabWidget>
#include <QtTest>

#include <cmath>
#include <memory>

using namespace rehab;
using namespace rehab::widgets;
using wheelchair::MotorSide;

class TestSpeedLoopView : public QObject {
    Q_OBJECT
private:
    struct Fixture {
        std::unique_ptr<ChairDocument> document = std::make_unique<ChairDocument>();
        std::unique_ptr<SpeedLoopView> view;
        template <typename T> T *child(const QString &name) const { return view->findChild<T *>(name); }
    };

    static std::unique_ptr<Fixture> makeView()
    {
        auto f = std::make_unique<Fixture>();
        f->view = std::make_unique<SpeedLoopView>(f->document.get());
        f->view->resize(1240, 900);
        f->view->show();
        if (!QTest::qWaitForWindowExposed(f->view.get()))
            return nullptr;
        return f;
    }

    /// Press on the marker, move in steps to the pixel of (kp, ki), release there.
    static void dragMarkerTo(RegionPlot *plot, double kp, double ki)
    {
        QWidget *area = plot->plotArea();
        const QPoint from = plot->pixelOf(plot->markerKp(), plot->markerKi());
        const QPoint to = plot->pixelOf(kp, ki);
        QTest::mousePress(area, Qt::LeftButton, {}, from);
        for (int i = 1; i <= 10; ++i)
            QTest::mouseMove(area, from + (to - from) * i / 10);
        QTest::mouseRelease(area, Qt::LeftButton, {}, to);
    }

    static control::GainSet digitalKp(const wheelchair::ChairSetup &s, MotorSide side)
    {
        return control::stableKpSet(s.motor(side).transferFunction(), s.loop(side).family(true)).kp;
    }

private slots:
    void initTestCase()
    {
        test::isolateSettings();
        QLocale::setDefault(QLocale(QLocale::English, QLocale::UnitedStates));
    }

    void typingKpMovesTheMarkerAndChangesTheMetrics()
    {
        auto f = makeView();
        QVERIFY(f);
        auto *kp = f->child<QDoubleSpinBox>(QStringLiteral("leftKpSpin"));
        auto *plot = f->child<RegionPlot>(QStringLiteral("leftRegionPlot"));
        auto *metrics = f->child<QTableWidget>(QStringLiteral("leftMetricsTable"));
        QVERIFY(kp && plot && metrics);
        const double kp0 = f->document->setup().leftLoop.gains.kp;
        QCOMPARE(plot->markerKp(), kp0);
        QCOMPARE(plot->markerState(), RegionPlot::MarkerState::StableDigital);
        const QString rise0 = metrics->item(0, 0)->text();
        const QString overshoot0 = metrics->item(0, 2)->text();
        const int regions = f->view->regionComputations(MotorSide::Left);

        test::typeInto(kp, QStringLiteral("0.1500"));
        QTRY_COMPARE(f->document->setup().leftLoop.gains.kp, 0.15);
        QCOMPARE(plot->markerKp(), 0.15);
        QVERIFY(metrics->item(0, 0)->text() != rise0 || metrics->item(0, 2)->text() != overshoot0);
        QVERIFY(f->view->lastStep(MotorSide::Left).metrics.riseTimeS > 0.0);
        QCOMPARE(f->view->regionComputations(MotorSide::Left), regions); // Kp alone does not redraw the region
        // the other motor is untouched
        QCOMPARE(f->child<RegionPlot>(QStringLiteral("rightRegionPlot"))->markerKp(),
                 f->document->setup().rightLoop.gains.kp);
    }

    void draggingTheMarkerSetsTheSpinBoxesAndTheDocument()
    {
        auto f = makeView();
        QVERIFY(f);
        auto *plot = f->child<RegionPlot>(QStringLiteral("rightRegionPlot"));
        auto *kp = f->child<QDoubleSpinBox>(QStringLiteral("rightKpSpin"));
        auto *ki = f->child<QDoubleSpinBox>(QStringLiteral("rightKiSpin"));
        QVERIFY(plot && kp && ki);
        const wheelchair::MotorLoopSetup before = f->document->setup().rightLoop;
        const int regions = f->view->regionComputations(MotorSide::Right);
        QSignalSpy finished(plot, &RegionPlot::gainsDragFinished);
        const double targetKp = before.gains.kp + 0.3 * (plot->kpMax() - before.gains.kp);
        const double targetKi = 1.5 * before.gains.ki;
        dragMarkerTo(plot, targetKp, targetKi);
        QCOMPARE(finished.count(), 1);

        const wheelchair::MotorLoopSetup &after = f->document->setup().rightLoop;
        const double pixelKp = (plot->kpMax() - plot->kpMin()) / plot->plotArea()->width();
        const double pixelKi = (plot->kiMax() - plot->kiMin()) / plot->plotArea()->height();
        QVERIFY2(std::abs(after.gains.kp - targetKp) < 3 * pixelKp, qPrintable(QString::number(after.gains.kp)));
        QVERIFY2(std::abs(after.gains.ki - targetKi) < 3 * pixelKi, qPrintable(QString::number(after.gains.ki)));
        QCOMPARE(kp->value(), after.gains.kp);
        QCOMPARE(ki->value(), after.gains.ki);
        QCOMPARE(plot->markerKp(), after.gains.kp);
        QCOMPARE(plot->markerKi(), after.gains.ki);
        QVERIFY(f->document->isModified());
        QCOMPARE(f->view->regionComputations(MotorSide::Right), regions); // the drag never recomputed the region
        QCOMPARE(plot->markerState(), RegionPlot::MarkerState::StableDigital);
    }

    void clickingThePlotMovesTheMarker()
    {
        auto f = makeView();
        QVERIFY(f);
        auto *plot = f->child<RegionPlot>(QStringLiteral("leftRegionPlot"));
        QVERIFY(plot);
        const double kp = 0.5 * (plot->kpMin() + plot->kpMax());
        const double ki = 0.5 * (plot->kiMin() + plot->kiMax());
        QTest::mouseClick(plot->plotArea(), Qt::LeftButton, {}, plot->pixelOf(kp, ki));
        const double pixelKp = (plot->kpMax() - plot->kpMin()) / plot->plotArea()->width();
        QVERIFY(std::abs(f->document->setup().leftLoop.gains.kp - kp) < 3 * pixelKp);
        QCOMPARE(plot->markerKp(), f->document->setup().leftLoop.gains.kp);
        QCOMPARE(plot->markerState(), RegionPlot::MarkerState::StableDigital);
    }

    void draggingOutOfTheRegionFlagsItAndKeepsTheChoice()
    {
        auto f = makeView();
        QVERIFY(f);
        auto *plot = f->child<RegionPlot>(QStringLiteral("leftRegionPlot"));
        auto *stack = f->child<QStackedWidget>(QStringLiteral("leftStepStack"));
        auto *warning = f->child<QLabel>(QStringLiteral("leftUnstableWarning"));
        QVERIFY(plot && stack && warning);
        const wheelchair::ChairSetup s = f->document->setup();
        const control::GainSet continuous =
            control::stableKpSet(s.chair.left.transferFunction(), s.leftLoop.family(false)).kp;
        QCOMPARE(continuous.intervals.size(), std::size_t(1));
        const double lowest = continuous.intervals.front().lo; // -1/K: below it nothing is stable
        QVERIFY(std::isfinite(lowest) && lowest < 0.0);
        QVERIFY(plot->kpMin() < 3.0 * lowest);

        // left of both regions: red, "unstable", the step replaced by the warning, the document keeps the choice
        dragMarkerTo(plot, 3.0 * lowest, s.leftLoop.gains.ki);
        QCOMPARE(plot->markerState(), RegionPlot::MarkerState::Unstable);
        QCOMPARE(plot->markerLabel(), QStringLiteral("unstable"));
        QCOMPARE(RegionPlot::stateColor(plot->markerState()), QColor(205, 30, 30));
        QCOMPARE(stack->currentWidget(), warning);
        QVERIFY2(warning->text().contains(QStringLiteral("Unstable: Kp must be between")), qPrintable(warning->text()));
        QVERIFY(warning->text().contains(QStringLiteral("for Ki = ")));
        const double kept = f->document->setup().leftLoop.gains.kp;
        QVERIFY(kept < lowest);
        QVERIFY(f->view->lastStep(MotorSide::Left).t.empty());

        // right of the digital boundary: only the continuous loop would be stable (amber), still a warning
        const control::GainSet digital = digitalKp(f->document->setup(), MotorSide::Left);
        QVERIFY(!digital.empty() && std::isfinite(digital.intervals.back().hi));
        const double beyond = 1.2 * digital.intervals.back().hi;
        QVERIFY(beyond < plot->kpMax());
        dragMarkerTo(plot, beyond, f->document->setup().leftLoop.gains.ki);
        QCOMPARE(plot->markerState(), RegionPlot::MarkerState::StableContinuousOnly);
        QVERIFY(warning->text().contains(QStringLiteral("Unstable as sampled at Ts = 1 ms")));
        QCOMPARE(stack->currentWidget(), warning);

        // back inside: the step and metrics return
        dragMarkerTo(plot, 0.5 * digital.intervals.back().hi, f->document->setup().leftLoop.gains.ki);
        QCOMPARE(plot->markerState(), RegionPlot::MarkerState::StableDigital);
        QVERIFY(stack->currentWidget() != warning);
        QVERIFY(!f->view->lastStep(MotorSide::Left).t.empty());
    }

    void pControllerShowsTheKpAxis()
    {
        auto f = makeView();
        QVERIFY(f);
        auto *kind = f->child<QComboBox>(QStringLiteral("leftKindCombo"));
        auto *plot = f->child<RegionPlot>(QStringLiteral("leftRegionPlot"));
        auto *ki = f->child<QDoubleSpinBox>(QStringLiteral("leftKiSpin"));
        QVERIFY(kind && plot && ki);
        QCOMPARE(plot->mode(), RegionPlot::Mode::KpKi);
        kind->setCurrentIndex(kind->findText(QStringLiteral("P")));
        QCOMPARE(f->document->setup().leftLoop.controller, control::ControllerKind::P);
        QCOMPARE(plot->mode(), RegionPlot::Mode::KpOnly);
        QVERIFY(!ki->isEnabled());
        QCOMPARE(plot->continuousRegion().rows.size(), std::size_t(1));
        QCOMPARE(plot->digitalRegion().rows.size(), std::size_t(1));
        const control::GainSet expected = digitalKp(f->document->setup(), MotorSide::Left);
        QCOMPARE(plot->digitalRegion().rows.front().intervals, expected.intervals);

        // dragging moves Kp only
        const double ki0 = f->document->setup().leftLoop.gains.ki;
        dragMarkerTo(plot, 0.5 * expected.intervals.back().hi, 123.0);
        QCOMPARE(f->document->setup().leftLoop.gains.ki, ki0);
        QVERIFY(std::abs(f->document->setup().leftLoop.gains.kp - 0.5 * expected.intervals.back().hi)
                < 0.02 * expected.intervals.back().hi);
    }

    void digitalRegionLiesInsideTheContinuousOneAt20ms()
    {
        auto f = makeView();
        QVERIFY(f);
        auto *ts = f->child<QDoubleSpinBox>(QStringLiteral("leftTsSpin"));
        auto *plot = f->child<RegionPlot>(QStringLiteral("leftRegionPlot"));
        QVERIFY(ts && plot);
        const int regions = f->view->regionComputations(MotorSide::Left);
        ts->setValue(20.0);
        QCOMPARE(f->document->setup().leftLoop.samplingTimeS, 0.02);
        QCOMPARE(f->view->regionComputations(MotorSide::Left), regions + 1);
        QCOMPARE(plot->digitalRegion().name, QStringLiteral("Stable, digital at Ts = 20 ms"));
        QCOMPARE(plot->continuousRegion().name, QStringLiteral("Stable, continuous"));

        const RegionRows &digital = plot->digitalRegion();
        const RegionRows &continuous = plot->continuousRegion();
        QCOMPARE(digital.rows.size(), std::size_t(200));
        QCOMPARE(continuous.rows.size(), digital.rows.size());
        const control::TransferFunction motor = f->document->setup().chair.left.transferFunction();
        int smaller = 0;
        for (std::size_t i = 0; i < digital.rows.size(); i += 7) {
            const double ki = digital.kiValues[i];
            const control::GainSet d = control::stableKpSet(motor, {control::ControllerKind::PI, ki, 0.0, 0.02}).kp;
            const control::GainSet c = control::stableKpSet(motor, {control::ControllerKind::PI, ki, 0.0, 0.0}).kp;
            QCOMPARE(digital.rows[i].intervals, d.intervals);
            QCOMPARE(continuous.rows[i].intervals, c.intervals);
            for (const control::GainInterval &iv : d.intervals) {
                bool inside = false;
                for (const control::GainInterval &cv : c.intervals)
                    inside = inside || (iv.lo >= cv.lo - 1e-9 * std::abs(cv.lo) && iv.hi <= cv.hi); // the same -1/K
                QVERIFY2(inside, qPrintable(QStringLiteral("Ki = %1: digital (%2, %3), continuous (%4, %5)")
                                                .arg(ki).arg(iv.lo).arg(iv.hi).arg(c.intervals.front().lo)
                                                .arg(c.intervals.front().hi)));
            }
            smaller += !d.empty() && std::isfinite(d.intervals.back().hi) && !std::isfinite(c.intervals.back().hi);
        }
        QVERIFY(smaller > 10);
        // the view shows the digital boundary: Kp up to 1.5x its largest value
        double largest = 0.0;
        for (const control::GainSet &s : digital.rows)
            for (const control::GainInterval &iv : s.intervals)
                if (std::isfinite(iv.hi))
                    largest = std::max(largest, iv.hi);
        QVERIFY(largest > 0.0 && plot->kpMax() > 1.4 * largest && plot->kpMax() < 1.7 * largest);
    }
    /// Each motor's frequency view shows the margins of the document's loop (speedLoopMargins), after a typed gain and
    /// during a marker drag (before the release); the rules the loop breaks are shown beside the numbers.
    void frequencyViewFollowsEditsAndTheDrag()
    {
        auto f = makeView();
        QVERIFY(f);
        auto *freq = f->child<FrequencyView>(QStringLiteral("leftFrequencyView"));
        auto *kp = f->child<QDoubleSpinBox>(QStringLiteral("leftKpSpin"));
        QVERIFY(freq && kp);
        QVERIFY(freq->magnitudePlot()->isVisibleTo(f->view.get()));
        const auto expected = [&](MotorSide side) {
            QStringList out;
            const auto m = wheelchair::speedLoopMargins(f->document->setup().motor(side), f->document->setup().loop(side),
                                                        control::LoopSubject::LeftMotorSpeedLoop);
            for (const MarginRow &r : marginRows(m.margins))
                out << r.code + QLatin1Char('=') + r.value;
            return out;
        };
        const QStringList before = freq->shownValues();
        QCOMPARE(before, expected(MotorSide::Left));
        QVERIFY(!before.isEmpty());

        test::typeInto(kp, QStringLiteral("0.1500"));
        QTRY_COMPARE(f->document->setup().leftLoop.gains.kp, 0.15);
        QVERIFY(freq->shownValues() != before);
        QCOMPARE(freq->shownValues(), expected(MotorSide::Left));

        // a P loop near its largest stable Kp breaks the gain-margin rule: the rule is shown beside the numbers
        auto *kind = f->child<QComboBox>(QStringLiteral("leftKindCombo"));
        kind->setCurrentIndex(kind->findData(static_cast<int>(control::ControllerKind::P)));
        QTRY_COMPARE(f->document->setup().leftLoop.controller, control::ControllerKind::P);
        const double kpMax = digitalKp(f->document->setup(), MotorSide::Left).intervals.back().hi;
        test::typeInto(kp, QLocale().toString(0.8 * kpMax, 'f', 4));
        QTRY_VERIFY(!f->view->lastMargins(MotorSide::Left).findings.empty());
        QCOMPARE(f->view->lastMargins(MotorSide::Left).findings.front().code, QStringLiteral("gain-margin"));
        QVERIFY2(freq->verdictText().contains(f->view->lastMargins(MotorSide::Left).findings.front().message),
                 qPrintable(freq->verdictText()));
        QVERIFY(freq->findChild<QLabel *>(QStringLiteral("marginRule_gain-margin"))->isVisibleTo(freq));

        // during a drag of the right marker: each move redraws the right frequency view
        auto *plot = f->child<RegionPlot>(QStringLiteral("rightRegionPlot"));
        auto *rightFreq = f->child<FrequencyView>(QStringLiteral("rightFrequencyView"));
        QVERIFY(plot && rightFreq);
        const QStringList rightBefore = rightFreq->shownValues();
        const wheelchair::MotorLoopSetup start = f->document->setup().rightLoop;
        QWidget *area = plot->plotArea();
        const QPoint from = plot->pixelOf(plot->markerKp(), plot->markerKi());
        const QPoint to = plot->pixelOf(start.gains.kp + 0.3 * (plot->kpMax() - start.gains.kp), 1.5 * start.gains.ki);
        QTest::mousePress(area, Qt::LeftButton, {}, from);
        for (int i = 1; i <= 5; ++i)
            QTest::mouseMove(area, from + (to - from) * i / 5);
        QVERIFY(f->document->setup().rightLoop.gains.kp != start.gains.kp); // still dragging
        QVERIFY(rightFreq->shownValues() != rightBefore);
        QCOMPARE(rightFreq->shownValues(), expected(MotorSide::Right));
        QTest::mouseRelease(area, Qt::LeftButton, {}, to);
        QCOMPARE(rightFreq->shownValues(), expected(MotorSide::Right));
    }

    /// The computation delay (µs) goes to the document and is used by the margins and the step; a wrong entry is
    /// kept, flagged, named in the pane and not used; a delay that destabilizes the loop hides the step and says why.
    void delayFieldIsUsedAndAWrongEntryIsKept()
    {
        auto f = makeView();
        QVERIFY(f);
        auto *delay = f->child<CheckedSpinBox>(QStringLiteral("leftDelaySpin"));
        auto *problem = f->child<QLabel>(QStringLiteral("leftProblemLabel"));
        auto *stack = f->child<QStackedWidget>(QStringLiteral("leftStepStack"));
        QVERIFY(delay && problem && stack);
        QCOMPARE(delay->value(), 0.0);
        QCOMPARE(f->document->setup().leftLoop.computationDelayS, 0.0);
        const double pm0 = f->view->lastMargins(MotorSide::Left).margins.phaseMarginDeg.value_or(0.0);
        const std::vector<double> speed0 = f->view->lastStep(MotorSide::Left).speedRadS;

        test::typeInto(delay, QStringLiteral("2500"));
        QTRY_COMPARE(f->document->setup().leftLoop.computationDelayS, 0.0025);
        QCOMPARE(f->view->lastMargins(MotorSide::Left).computationDelayS, 0.0025);
        QVERIFY(f->view->lastMargins(MotorSide::Left).margins.phaseMarginDeg.value_or(0.0) < pm0 - 1.0);
        QVERIFY(f->view->lastStep(MotorSide::Left).speedRadS != speed0);
        QCOMPARE(f->view->lastStep(MotorSide::Left).speedRadS[2], 0.0); // nothing reaches the motor before 2.5 ms
        QCOMPARE(f->document->setup().rightLoop.computationDelayS, 0.0); // the other motor keeps its own

        // 10 periods of the longest Ts are a delay the loop accepts: the field takes them (it stopped at 0.1 s)
        auto *ts = f->child<CheckedSpinBox>(QStringLiteral("leftTsSpin"));
        QVERIFY(ts);
        QCOMPARE_GE(delay->maximum(), 10.0 * ts->maximum() * 1000.0);
        test::typeInto(ts, QStringLiteral("100"));
        test::typeInto(delay, QStringLiteral("500000"));
        QVERIFY(delay->isAcceptable());
        QTRY_COMPARE(f->document->setup().leftLoop.computationDelayS, 0.5);
        test::typeInto(ts, QStringLiteral("1"));
        test::typeInto(delay, QStringLiteral("2500"));
        QTRY_COMPARE(f->document->setup().leftLoop.computationDelayS, 0.0025);

        test::typeInto(delay, QStringLiteral("-40"));
        QVERIFY(!delay->isAcceptable());
        QCOMPARE(delay->entry(), QStringLiteral("-40"));
        QTRY_VERIFY(problem->isVisible());
        QVERIFY2(problem->text().contains(QStringLiteral("Computation delay of the left motor")), qPrintable(problem->text()));
        QCOMPARE(f->document->setup().leftLoop.computationDelayS, 0.0025); // not used

        // a P loop at 0.6 of its largest Kp is stable without delay, unstable with 10 periods of it
        auto *kind = f->child<QComboBox>(QStringLiteral("leftKindCombo"));
        kind->setCurrentIndex(kind->findData(static_cast<int>(control::ControllerKind::P)));
        const double kpMax = digitalKp(f->document->setup(), MotorSide::Left).intervals.back().hi;
        test::typeInto(f->child<QDoubleSpinBox>(QStringLiteral("leftKpSpin")), QLocale().toString(0.6 * kpMax, 'f', 4));
        test::typeInto(delay, QStringLiteral("10000"));
        QTRY_COMPARE(f->document->setup().leftLoop.computationDelayS, 0.01);
        QVERIFY(!f->view->lastMargins(MotorSide::Left).margins.stable);
        QCOMPARE(stack->currentWidget(), f->child<QLabel>(QStringLiteral("leftUnstableWarning")));
        QVERIFY(f->child<QLabel>(QStringLiteral("leftUnstableWarning"))->text().contains(QStringLiteral("computation delay")));
        QVERIFY(f->view->lastStep(MotorSide::Left).speedRadS.empty());
    }

    /// The whole family's envelope of this side is on screen and of the gains and fields shown now.
    static bool envelopeCurrent(const Fixture &f, MotorSide side)
    {
        const auto &e = f.view->lastEnvelope(side);
        if (!e || !e->ok() || f.view->envelopeIsPreview(side) || f.view->envelopeStale(side))
            return false;
        const wheelchair::MotorFamilySpec now = f.view->envelopeSpecOf(side), &shown = f.view->lastEnvelopeSpec(side);
        return now.loop.gains.kp == shown.loop.gains.kp && now.loop.gains.ki == shown.loop.gains.ki
               && now.gainSpreadPct == shown.gainSpreadPct && now.timeConstantSpreadPct == shown.timeConstantSpreadPct
               && now.samples == shown.samples;
    }

    void dragUpdatesTheEnvelopeByItself()
    {
        auto f = makeView();
        QVERIFY(f);
        // the view computes the envelope of both motors by itself when built
        QTRY_VERIFY_WITH_TIMEOUT(envelopeCurrent(*f, MotorSide::Right), 30000);
        QCOMPARE(f->view->lastEnvelope(MotorSide::Right)->members.size(), std::size_t(1000));
        const std::vector<double> before = f->view->lastEnvelope(MotorSide::Right)->envelope.yMax;
        auto *plot = f->child<RegionPlot>(QStringLiteral("rightRegionPlot"));
        auto *speed = f->child<ResponsePlot>(QStringLiteral("rightSpeedPlot"));
        QVERIFY(plot && speed);
        const wheelchair::MotorLoopSetup loop = f->document->setup().rightLoop;
        dragMarkerTo(plot, loop.gains.kp + 0.3 * (plot->kpMax() - loop.gains.kp), 1.5 * loop.gains.ki);
        QVERIFY(f->document->setup().rightLoop.gains.kp != loop.gains.kp);
        // at once: the old band greyed under the new step
        QVERIFY(f->view->envelopeStale(MotorSide::Right));
        QVERIFY(speed->drawnPointCount(QStringLiteral("Envelope of the last gains (recomputing)")) > 0);
        // then, with no call but the event loop, the new family's band
        QTRY_VERIFY_WITH_TIMEOUT(envelopeCurrent(*f, MotorSide::Right), 30000);
        QCOMPARE(f->view->lastEnvelopeSpec(MotorSide::Right).loop.gains.kp, f->document->setup().rightLoop.gains.kp);
        QCOMPARE(f->view->lastEnvelopeSpec(MotorSide::Right).loop.gains.ki, f->document->setup().rightLoop.gains.ki);
        QVERIFY(f->view->lastEnvelope(MotorSide::Right)->envelope.yMax != before);
        QVERIFY(speed->drawnPointCount(QStringLiteral("Envelope of 1000 motors (min .. max)")) > 0);
        QVERIFY(f->child<QLabel>(QStringLiteral("rightEnvelopeLabel"))->text().contains(QStringLiteral("envelope of 1000 motors")));
    }

    void twoQuickMovesGiveOneRunOfTheLast()
    {
        auto f = makeView();
        QVERIFY(f);
        QTRY_VERIFY_WITH_TIMEOUT(envelopeCurrent(*f, MotorSide::Left), 30000);
        const int runs = f->view->envelopeRuns(MotorSide::Left);
        auto *plot = f->child<RegionPlot>(QStringLiteral("leftRegionPlot"));
        QWidget *area = plot->plotArea();
        const QPoint from = plot->pixelOf(plot->markerKp(), plot->markerKi());
        QTest::mousePress(area, Qt::LeftButton, {}, from);
        QTest::mouseMove(area, from + QPoint(12, -6));
        const double firstKp = f->document->setup().leftLoop.gains.kp;
        QTest::mouseMove(area, from + QPoint(24, -12)); // within the debounce time of the first
        QTest::mouseRelease(area, Qt::LeftButton, {}, from + QPoint(24, -12));
        const double lastKp = f->document->setup().leftLoop.gains.kp;
        QVERIFY(lastKp != firstKp);
        QCOMPARE(f->view->envelopeRuns(MotorSide::Left), runs); // nothing started during the moves
        QTRY_VERIFY_WITH_TIMEOUT(envelopeCurrent(*f, MotorSide::Left), 30000);
        QCOMPARE(f->view->envelopeRuns(MotorSide::Left), runs + 1);
        QCOMPARE(f->view->lastEnvelopeSpec(MotorSide::Left).loop.gains.kp, lastKp);
    }

    void envelopeContainsTheNominalStepAndFollowsTheSpreads()
    {
        auto f = makeView();
        QVERIFY(f);
        QTRY_VERIFY_WITH_TIMEOUT(envelopeCurrent(*f, MotorSide::Left), 30000);
        const auto &e = *f->view->lastEnvelope(MotorSide::Left);
        const wheelchair::MotorStepResult &step = f->view->lastStep(MotorSide::Left);
        QCOMPARE(e.envelope.t, step.t);
        bool wide = false;
        for (std::size_t k = 0; k < step.t.size(); ++k) {
            QVERIFY2(e.envelope.yMin[k] <= step.speedRadS[k] && step.speedRadS[k] <= e.envelope.yMax[k], qPrintable(QString::number(k)));
            QVERIFY(e.envelope.uMin[k] <= step.voltageV[k] && step.voltageV[k] <= e.envelope.uMax[k]);
            wide = wide || e.envelope.yMax[k] - e.envelope.yMin[k] > 1.0;
        }
        QVERIFY(wide); // K and T +/- 10 % by default: a band, not a line
        // no spread: the band is the step itself
        auto *k = f->child<QDoubleSpinBox>(QStringLiteral("leftGainSpreadSpin"));
        auto *t = f->child<QDoubleSpinBox>(QStringLiteral("leftTimeSpreadSpin"));
        auto *n = f->child<QDoubleSpinBox>(QStringLiteral("leftFamilySizeSpin"));
        QVERIFY(k && t && n);
        k->setValue(0.0);
        t->setValue(0.0);
        n->setValue(50.0);
        QTRY_VERIFY_WITH_TIMEOUT(envelopeCurrent(*f, MotorSide::Left), 30000);
        const auto &flat = *f->view->lastEnvelope(MotorSide::Left);
        QCOMPARE(flat.members.size(), std::size_t(50));
        QCOMPARE(flat.envelope.yMin, step.speedRadS);
        QCOMPARE(flat.envelope.yMax, step.speedRadS);
    }

    void unstableCornerIsCountedInTheLabel()
    {
        auto f = makeView();
        QVERIFY(f);
        QTRY_VERIFY_WITH_TIMEOUT(envelopeCurrent(*f, MotorSide::Left), 30000);
        // Kp a little inside the nominal's digital boundary: motors with a higher gain are beyond theirs
        const wheelchair::ChairSetup &s = f->document->setup();
        double hi = 0.0;
        for (const control::GainInterval &iv : digitalKp(s, MotorSide::Left).intervals)
            if (std::isfinite(iv.hi))
                hi = std::max(hi, iv.hi);
        QVERIFY(hi > 0.0);
        wheelchair::MotorLoopSetup loop = s.leftLoop;
        loop.gains.kp = 0.97 * hi;
        f->document->setLoop(MotorSide::Left, loop);
        QTRY_VERIFY_WITH_TIMEOUT(envelopeCurrent(*f, MotorSide::Left), 30000);
        const auto &e = *f->view->lastEnvelope(MotorSide::Left);
        QVERIFY(e.unstable > 0);
        QVERIFY(e.members.front().stable);
        QVERIFY(f->child<QLabel>(QStringLiteral("leftEnvelopeLabel"))->text().contains(QStringLiteral("make this loop unstable")));
    }

    /// REHAB_GRAB_DIR keeps PNGs of the tab at 1600x1000, 1280x800 and 1920x1080 (the left envelope drawn; PI stable, PID with Kd, an unstable right loop) for a person to look at.
    void rendersInBothLanguages_data()
    {
        QTest::addColumn<QString>("language");
        QTest::addColumn<QSize>("size");
        for (const QString &language : {QStringLiteral("en"), QStringLiteral("pt_BR")})
            for (const QSize size : {QSize(1600, 1000), QSize(1280, 800), QSize(1920, 1080)})
                QTest::addRow("%s %dx%d", qPrintable(language), size.width(), size.height()) << language << size;
    }
    void rendersInBothLanguages()
    {
        QFETCH(QString, language);
        QFETCH(QSize, size);
        QVERIFY(installTranslations(language));
        QLocale::setDefault(language == QLatin1String("pt_BR") ? QLocale(QLocale::Portuguese, QLocale::Brazil)
                                                               : QLocale(QLocale::English, QLocale::UnitedStates));
        {
            WheelchairTab tab;
            tab.resize(size);
            auto *views = tab.findChild<QTabWidget *>(QStringLiteral("wheelchairViews"));
            auto *view = tab.findChild<SpeedLoopView *>(QStringLiteral("speedLoopView"));
            QVERIFY(views && view);
            QCOMPARE(views->indexOf(view), 0);
            QCOMPARE(views->tabText(0), language == QLatin1String("pt_BR") ? QStringLiteral("Malhas de velocidade")
                                                                           : QStringLiteral("Speed loops"));
            wheelchair::MotorLoopSetup right = tab.document()->setup().rightLoop;
            right.gains.kp = -1.0; // outside both regions
            tab.document()->setLoop(MotorSide::Right, right);
            tab.show();
            QVERIFY(QTest::qWaitForWindowExposed(&tab));
            // the left motor's envelope drawn (the right loop is unstable: no step, no envelope)
            QTRY_VERIFY_WITH_TIMEOUT(view->lastEnvelope(MotorSide::Left) && !view->envelopeIsPreview(MotorSide::Left)
                                         && !view->envelopeStale(MotorSide::Left),
                                     30000);
            QVERIFY(!view->lastEnvelope(MotorSide::Right));
            QCoreApplication::processEvents(); // the plots' queued replots
            const QImage image = tab.grab().toImage();
            QVERIFY(!image.isNull());
            const QString dir = qEnvironmentVariable("REHAB_GRAB_DIR");
            if (!dir.isEmpty())
                QVERIFY(image.save(dir + QStringLiteral("/speed_loops_%1_%2x%3.png").arg(language).arg(size.width()).arg(size.height())));
        }
        QVERIFY(installTranslations(QStringLiteral("en")));
        QLocale::setDefault(QLocale(QLocale::English, QLocale::UnitedStates));
    }
};

QTEST_MAIN(TestSpeedLoopView)
#include "tst_speed_loop_view.moc"
