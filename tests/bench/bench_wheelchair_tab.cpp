// SPDX-License-Identifier: GPL-3.0-or-later
// Wheelchair tab timings: a drag of the speed-loop gains marker, each mouse move to the redrawn marker, step and metrics.
// Run offscreen or on a display: build/bin/bench_wheelchair_tab [moves]. Prints median, 95th percentile and max
// of the wall time and of the GUI thread's CPU time.
#include "widgets/plot/region_plot.h"
#include "widgets/plot/response_plot.h"
#include "widgets/translations.h"
#include "widgets/wheelchair/chair_document.h"
#include "widgets/wheelchair/speed_loop_view.h"
#include "widgets/wheelchair/wheelchair_tab.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QStandardPaths>
#include <QTabWidget>
#include <QThread>
#include <QTest>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <vector>

namespace {
constexpr double BudgetMs = 30.0;

/// CPU time of this thread: on a loaded machine the wall time also counts the time others had the cores.
double threadCpuMs()
{
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return double(ts.tv_sec) * 1e3 + double(ts.tv_nsec) / 1e6;
}

struct Timings {
    std::vector<double> wallMs;
    std::vector<double> cpuMs;
};

double percentile(std::vector<double> v, double p)
{
    std::sort(v.begin(), v.end());
    const auto i = static_cast<std::size_t>(std::ceil(p * static_cast<double>(v.size()))) - 1;
    return v[std::min(i, v.size() - 1)];
}

void line(const char *what, const std::vector<double> &ms, bool budgeted = true)
{
    if (ms.empty())
        return;
    const double med = percentile(ms, 0.5), p95 = percentile(ms, 0.95), max = *std::max_element(ms.begin(), ms.end());
    std::printf("%-54s median %7.2f ms   p95 %7.2f ms   max %7.2f ms", what, med, p95, max);
    if (budgeted)
        std::printf("   budget %2.0f ms: %s", BudgetMs,
                    max < BudgetMs ? "OK" : (p95 < BudgetMs ? "p95 OK, max OVER" : "OVER"));
    std::printf("\n");
}

/// One drag of the marker over `moves` mouse-move events, out to the pixel of (kpTo, kiTo) and back; each move timed
/// from the event to the marker, the step plots and the metrics updated and the motor's pane painted.
Timings drag(QWidget *pane, rehab::widgets::RegionPlot *plot, int moves, double kpTo, double kiTo, int *notUpdated)
{
    QWidget *area = plot->plotArea();
    const double kp0 = plot->markerKp(), ki0 = plot->markerKi();
    const QPoint from = plot->pixelOf(kp0, ki0);
    const QPoint to = plot->pixelOf(kpTo, kiTo);
    QTest::mousePress(area, Qt::LeftButton, {}, from);
    Timings ms;
    QPoint last = from;
    for (int i = 1; i <= moves; ++i) {
        // out and back, so the path covers the way twice at single-pixel steps
        const double f = i <= moves / 2 ? 2.0 * i / moves : 2.0 - 2.0 * i / moves;
        QPoint p = from + (to - from) * f;
        if (p == last)
            p += QPoint(0, i % 2 ? 1 : -1);
        last = p;
        const double kpBefore = plot->markerKp(), kiBefore = plot->markerKi();
        QElapsedTimer t;
        t.start();
        const double cpu0 = threadCpuMs();
        QTest::mouseMove(area, p);          // the view updates the marker, the document, the step and the metrics
        QCoreApplication::processEvents(); // the step plots' queued replots
        pane->repaint();                    // and the pane painted, now
        ms.wallMs.push_back(double(t.nsecsElapsed()) / 1e6);
        ms.cpuMs.push_back(threadCpuMs() - cpu0);
        if (plot->markerKp() == kpBefore && plot->markerKi() == kiBefore)
            ++*notUpdated;
    }
    QTest::mouseRelease(area, Qt::LeftButton, {}, last);
    return ms;
}
} // namespace

int main(int argc, char **argv)
{
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication app(argc, argv);
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName(QStringLiteral("rehab-workbench-bench"));
    rehab::widgets::installTranslations(QStringLiteral("en"));
    const int moves = argc > 1 ? std::max(20, std::atoi(argv[1])) : 200;

    rehab::widgets::WheelchairTab tab;
    tab.resize(1600, 1000);
    tab.show();
    if (!QTest::qWaitForWindowExposed(&tab))
        std::fprintf(stderr, "window not exposed\n");
    auto *view = tab.findChild<rehab::widgets::SpeedLoopView *>(QStringLiteral("speedLoopView"));
    auto *plot = tab.findChild<rehab::widgets::RegionPlot *>(QStringLiteral("leftRegionPlot"));
    if (!view || !plot) {
        std::fprintf(stderr, "speed-loop view not found\n");
        return 1;
    }
    tab.views()->setCurrentWidget(view);
    QCoreApplication::processEvents();
    using rehab::wheelchair::MotorSide;
    const int regionsBefore = view->regionComputations(MotorSide::Left);
    const rehab::wheelchair::MotorLoopSetup loop = tab.document()->setup().leftLoop;

    // A full replot of the region plot for comparison (what a drag avoids redrawing).
    std::vector<double> full;
    for (int i = 0; i < 20; ++i) {
        const double cpu0 = threadCpuMs();
        plot->replotNow();
        full.push_back(threadCpuMs() - cpu0);
    }
    QWidget *pane = tab.findChild<QWidget *>(QStringLiteral("leftLoopBox"));
    if (!pane) {
        std::fprintf(stderr, "left motor's pane not found\n");
        return 1;
    }

    // Building the view computes both motors' regions (continuous and digital, 200 Ki rows each).
    std::vector<double> build;
    for (int i = 0; i < 10; ++i) {
        rehab::widgets::ChairDocument document;
        const double cpu0 = threadCpuMs();
        rehab::widgets::SpeedLoopView built(&document);
        build.push_back(threadCpuMs() - cpu0);
    }

    std::printf("Speed-loop view in the wheelchair tab at %dx%d, %d mouse moves per drag\n", tab.width(), tab.height(), moves);
    int notUpdated = 0;
    // stable all the way: the 1 s step at 1 ms, both plots and the metrics every move
    const Timings stable = drag(pane, plot, moves, loop.gains.kp + 0.4 * (plot->kpMax() - loop.gains.kp),
                             3.0 * loop.gains.ki, &notUpdated);
    // across the digital boundary: part of the way the warning replaces the step
    const Timings across = drag(pane, plot, moves, 0.98 * plot->kpMax(), loop.gains.ki, &notUpdated);
    line("stable path: move -> marker + step + metrics, wall", stable.wallMs);
    line("stable path: the same, CPU time of the GUI thread", stable.cpuMs);
    line("across the boundary (step or warning), wall", across.wallMs);
    line("across the boundary, CPU time of the GUI thread", across.cpuMs);
    line("full replot of the region plot (CPU; not in a drag)", full, false);
    line("building the view, both regions (CPU; not in a drag)", build, false);
    double load[3] = {0, 0, 0};
    if (getloadavg(load, 3) > 0)
        std::printf("load average %.1f on %d cores while measuring (wall times include waiting for a core)\n", load[0],
                    QThread::idealThreadCount());
    std::printf("region recomputed during the drags: %d times; moves without an update: %d\n",
                view->regionComputations(MotorSide::Left) - regionsBefore, notUpdated);
    return 0;
}
