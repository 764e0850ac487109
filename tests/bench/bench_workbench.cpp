// SPDX-License-Identifier: GPL-3.0-or-later
// Workbench timings: start to a shown window, an edit to the redrawn design + 10 s simulation at 1 ms, the report, and
// an edit to the drawn envelope of a family (the Robustness view's 1,000 patients, the speed loop's 1,000 motors).
// Run offscreen or on a display: build/bin/bench_workbench [runs]. Prints medians (and p95) and the ratios to
// baselines measured in the same run, and the processor's model name.
#include "bench_util.h"

#include "core/eenm/eenm_study.h"
#include "core/eenm/robustness.h"
#include "core/wheelchair/motor_family.h"
#include "widgets/eenm/eenm_tab.h"
#include "widgets/eenm/robustness_view.h"
#include "widgets/main_window.h"
#include "widgets/plot/region_plot.h"
#include "widgets/report/eenm_report.h"
#include "widgets/translations.h"
#include "widgets/wheelchair/chair_document.h"
#include "widgets/wheelchair/speed_loop_view.h"
#include "widgets/wheelchair/wheelchair_tab.h"

#include <QApplication>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QFile>
#include <QLabel>
#include <QStandardPaths>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QThread>

#include <algorithm>
#include <cstdio>
#include <functional>
#include <vector>

namespace {
double median(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

void line(const char *what, double ms, double budgetMs, const char *baselineName = nullptr, double baselineMs = 0)
{
    std::printf("%-44s median %8.2f ms   budget %6.0f ms   %5.1f %% of budget", what, ms, budgetMs, 100.0 * ms / budgetMs);
    if (baselineName)
        std::printf("   (%.2fx %s)", ms / baselineMs, baselineName);
    std::printf("   %s\n", ms < budgetMs ? "OK" : "OVER");
}

/// "median m ms  p95 p ms  (r x name)" of an edit -> drawn time, with its ratio to a baseline of the same run.
void edits(const char *what, const std::vector<double> &ms, const char *baselineName, double baselineMs)
{
    const double med = rehab::bench::percentile(ms, 0.5), p95 = rehab::bench::percentile(ms, 0.95);
    std::printf("%-52s median %8.2f ms   p95 %8.2f ms   (%6.1fx / %6.1fx %s)\n", what, med, p95, med / baselineMs,
                p95 / baselineMs, baselineName);
}

void baseline(const char *what, const std::vector<double> &ms)
{
    std::printf("%-52s median %8.2f ms   p95 %8.2f ms\n", what, rehab::bench::percentile(ms, 0.5),
                rehab::bench::percentile(ms, 0.95));
}

/// The "model name" line of /proc/cpuinfo.
QByteArray cpuModel()
{
    QFile f(QStringLiteral("/proc/cpuinfo"));
    if (f.open(QIODevice::ReadOnly))
        for (const QByteArray &l : f.readAll().split('\n'))
            if (l.startsWith("model name"))
                return l.mid(l.indexOf(':') + 1).trimmed();
    return "unknown";
}

/// Runs the event loop until done() or timeoutMs; false on timeout.
bool waitFor(const std::function<bool()> &done, int timeoutMs = 60000)
{
    QElapsedTimer t;
    t.start();
    while (!done()) {
        if (t.elapsed() > timeoutMs)
            return false;
        QCoreApplication::processEvents(QEventLoop::WaitForMoreEvents, 5);
    }
    return true;
}

double msOf(const QElapsedTimer &t)
{
    return double(t.nsecsElapsed()) / 1e6;
}
} // namespace

int main(int argc, char **argv)
{
    QElapsedTimer sinceStart;
    sinceStart.start();
    QApplication app(argc, argv);
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName(QStringLiteral("rehab-workbench-bench"));
    const int runs = argc > 1 ? std::max(3, std::atoi(argv[1])) : 30;
    rehab::widgets::installTranslations(QStringLiteral("en"));

    // 1. process start (QApplication included) to the main window shown with the average patient designed
    auto *window = new rehab::widgets::MainWindow;
    window->show();
    if (!QTest::qWaitForWindowExposed(window))
        std::fprintf(stderr, "window not exposed\n");
    const double startMs = double(sinceStart.nsecsElapsed()) / 1e6;

    // 2. an edit of beta to the redrawn results and plots (design + 10 s at 1 ms simulation + replot)
    rehab::widgets::EenmTab *tab = window->eenmTab();
    auto *beta = tab->findChild<QDoubleSpinBox *>(QStringLiteral("betaSpin"));
    std::vector<double> editMs, studyMs;
    rehab::eenm::StudySpec spec = tab->studySpec();
    for (int i = 0; i < runs; ++i) {
        QElapsedTimer t;
        t.start();
        beta->setValue(28.0 + 0.1 * i); // as typing does; the debounce timer is then skipped:
        const double a = double(t.nsecsElapsed()) / 1e6;
        tab->designNow();
        const double b = double(t.nsecsElapsed()) / 1e6;
        QCoreApplication::processEvents(); // paint
        editMs.push_back(double(t.nsecsElapsed()) / 1e6);
        if (qEnvironmentVariableIsSet("BENCH_VERBOSE"))
            std::printf("edit %.2f design %.2f paint %.2f\n", a, b - a, editMs.back() - b);

        spec.patient.beta = 28.0 + 0.1 * i;
        t.restart();
        const auto r = rehab::eenm::runStudy(spec);
        studyMs.push_back(double(t.nsecsElapsed()) / 1e6);
        if (!r.ok())
            return 1;
    }

    // 3. the report for the current study
    QTemporaryDir dir;
    std::vector<double> reportMs;
    for (int i = 0; i < std::max(3, runs / 5); ++i) {
        QElapsedTimer t;
        t.start();
        const auto s = tab->studySpec();
        if (auto e = rehab::widgets::writeEenmReport(dir.filePath(QStringLiteral("r.pdf")), s, rehab::eenm::runStudy(s))) {
            std::fprintf(stderr, "%s\n", qPrintable(*e));
            return 1;
        }
        reportMs.push_back(double(t.nsecsElapsed()) / 1e6);
    }

    // 4. the Robustness view: an edit of the design (the settling time asked for: new gains) to the first 100 and to
    //    the whole 1,000-patient family drawn; baselines: one study and runRobustness of the same family alone
    auto *views = tab->findChild<QTabWidget *>(QStringLiteral("eenmViews"));
    rehab::widgets::RobustnessView *robustness = tab->robustnessView();
    auto *settling = tab->findChild<QDoubleSpinBox *>(QStringLiteral("settlingSpin"));
    if (!views || !robustness || !settling) {
        std::fprintf(stderr, "robustness view or settling-time field not found\n");
        return 1;
    }
    robustness->setMonteCarlo(1000, 1);
    views->setCurrentWidget(robustness);
    if (!waitFor([&] { return robustness->currentRun() != nullptr; })) {
        std::fprintf(stderr, "the robustness view computed nothing\n");
        return 1;
    }
    const int familyRuns = std::max(5, runs / 2);
    std::vector<double> toFirstPatients, toAllPatients, robustnessAlone;
    {
        bool previewed = false, finished = false;
        QElapsedTimer clock;
        QObject scope; // the connections end with this block: the view keeps running after it
        QObject::connect(robustness, &rehab::widgets::RobustnessView::previewShown, &scope, [&] {
            previewed = true;
            toFirstPatients.push_back(msOf(clock));
        });
        QObject::connect(robustness, &rehab::widgets::RobustnessView::finished, &scope, [&] { finished = true; });
        const double te0 = settling->value();
        for (int i = 0; i < familyRuns; ++i) {
            previewed = finished = false;
            clock.start();
            settling->setValue(te0 + 0.01 * (i + 1)); // as typing does; a new value every time (new gains)
            tab->designNow();
            if (!waitFor([&] { return finished; })) {
                auto *status = robustness->findChild<QLabel *>(QStringLiteral("robustnessStatus"));
                std::fprintf(stderr, "the robustness view did not finish (te %g, visible %d, status: %s)\n",
                             settling->value(), int(robustness->isVisible()), status ? qPrintable(status->text()) : "?");
                return 1;
            }
            QCoreApplication::processEvents(); // paint
            toAllPatients.push_back(msOf(clock));
            if (!previewed)
                std::fprintf(stderr, "edit %d: no preview of the first patients\n", i);
            const rehab::eenm::RobustnessSpec rs = robustness->robustnessSpec();
            QElapsedTimer alone;
            alone.start();
            const auto rr = rehab::eenm::runRobustness(rs);
            robustnessAlone.push_back(msOf(alone));
            if (!rr.ok() || rr.members.size() != 1000)
                return 1;
        }
        settling->setValue(te0);
        tab->designNow();
    }

    // 5. the speed loop's envelope: a move of the gains marker (during a drag) to the first 100 and to all 1,000
    //    motors drawn; baselines: one motor step and runMotorFamily of the same family alone
    std::vector<double> toFirstMotors, toAllMotors, familyAlone, oneMotorStep;
    std::size_t motors = 0;
    {
        using rehab::wheelchair::MotorSide;
        rehab::widgets::WheelchairTab chair;
        chair.resize(1600, 1000);
        chair.show();
        if (!QTest::qWaitForWindowExposed(&chair))
            std::fprintf(stderr, "wheelchair tab not exposed\n");
        auto *speed = chair.findChild<rehab::widgets::SpeedLoopView *>(QStringLiteral("speedLoopView"));
        auto *plot = chair.findChild<rehab::widgets::RegionPlot *>(QStringLiteral("leftRegionPlot"));
        if (!speed || !plot) {
            std::fprintf(stderr, "speed-loop view not found\n");
            return 1;
        }
        chair.views()->setCurrentWidget(speed);
        const auto current = [&] {
            return speed->lastEnvelope(MotorSide::Left) && !speed->envelopeIsPreview(MotorSide::Left)
                   && !speed->envelopeStale(MotorSide::Left);
        };
        if (!waitFor(current)) {
            std::fprintf(stderr, "the speed-loop view drew no envelope\n");
            return 1;
        }
        bool previewed = false, whole = false;
        QElapsedTimer clock;
        QObject scope;
        QObject::connect(speed, &rehab::widgets::SpeedLoopView::envelopeDrawn, &scope, [&](MotorSide side, bool all) {
            if (side != MotorSide::Left)
                return;
            if (all) {
                whole = true;
            } else {
                previewed = true;
                toFirstMotors.push_back(msOf(clock));
            }
        });
        QWidget *area = plot->plotArea();
        const QPoint from = plot->pixelOf(plot->markerKp(), plot->markerKi());
        QTest::mousePress(area, Qt::LeftButton, {}, from);
        for (int i = 0; i < familyRuns; ++i) {
            previewed = whole = false;
            const QPoint to = from + QPoint(3 * (i % 7) + 2, -(i % 5) - 1);
            clock.start();
            QTest::mouseMove(area, to); // the marker, the nominal step and its metrics at once; the envelope after
            if (!waitFor([&] { return whole; })) {
                std::fprintf(stderr, "no envelope after move %d\n", i);
                return 1;
            }
            QCoreApplication::processEvents(); // paint
            toAllMotors.push_back(msOf(clock));
            if (!previewed)
                std::fprintf(stderr, "move %d: no preview of the first motors\n", i);
            const rehab::wheelchair::MotorFamilySpec fs = speed->envelopeSpecOf(MotorSide::Left);
            QElapsedTimer alone;
            alone.start();
            const auto fr = rehab::wheelchair::runMotorFamily(fs);
            familyAlone.push_back(msOf(alone));
            motors = fr.members.size();
            alone.restart();
            const auto one = rehab::wheelchair::simulateMotorStep(fs.nominal, fs.loop, fs.step);
            oneMotorStep.push_back(msOf(alone));
            if (!fr.ok() || !one.error.isEmpty())
                return 1;
        }
        QTest::mouseRelease(area, Qt::LeftButton, {}, from);
    }

    std::printf("bench_workbench (%s platform, %d runs, 10 s at Ts = 1 ms = %zu samples)\n",
                qPrintable(QGuiApplication::platformName()), runs, tab->result().loop->trace.t.size());
    std::printf("CPU: %s, %d threads; load average %s\n", cpuModel().constData(), QThread::idealThreadCount(),
                rehab::bench::loadAverage().constData());
    line("runStudy alone (baseline)", median(studyMs), 30.0);
    line("edit -> redraw (design+simulate+plots)", median(editMs), 30.0, "baseline", median(studyMs));
    line("start -> window shown (single run)", startMs, 1500.0);
    line("report PDF (study + render + write)", median(reportMs), 2000.0, "baseline", median(studyMs));
    std::printf("\nEdit -> envelope drawn, %d edits each (ratios: median / p95 over the baseline's median)\n", familyRuns);
    const double study = rehab::bench::percentile(studyMs, 0.5);
    const double robustAlone = rehab::bench::percentile(robustnessAlone, 0.5);
    baseline("runRobustness of the 1,000 patients alone", robustnessAlone);
    edits("Robustness: settling edit -> first 100 patients drawn", toFirstPatients, "one runStudy", study);
    edits("Robustness: settling edit -> 1,000 patients drawn", toAllPatients, "one runStudy", study);
    edits("Robustness: settling edit -> 1,000 patients drawn", toAllPatients, "runRobustness alone", robustAlone);
    const double step = rehab::bench::percentile(oneMotorStep, 0.5);
    const double motorAlone = rehab::bench::percentile(familyAlone, 0.5);
    baseline("one motor step (1 s at 1 ms) alone", oneMotorStep);
    baseline("runMotorFamily of the motors alone", familyAlone);
    std::printf("(%zu motors, K and T +/- 10 %%, debounce %d ms)\n", motors, rehab::widgets::SpeedLoopView::EnvelopeDebounceMs);
    edits("Speed loop: marker move -> first 100 motors drawn", toFirstMotors, "one motor step", step);
    edits("Speed loop: marker move -> all motors drawn", toAllMotors, "one motor step", step);
    edits("Speed loop: marker move -> all motors drawn", toAllMotors, "runMotorFamily alone", motorAlone);
    delete window;
    return 0;
}
