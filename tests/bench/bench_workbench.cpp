// SPDX-License-Identifier: GPL-3.0-or-later
// Workbench timings: start to a shown window, an edit to the redrawn design + 10 s simulation at 1 ms, the report.
// Run offscreen or on a display: build/bin/bench_workbench [runs]. Prints medians and the budget ratios.
#include "core/eenm/eenm_study.h"
#include "widgets/eenm/eenm_tab.h"
#include "widgets/main_window.h"
#include "widgets/report/eenm_report.h"
#include "widgets/translations.h"

#include <QApplication>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
#include <cstdio>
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

    std::printf("bench_workbench (%s platform, %d runs, 10 s at Ts = 1 ms = %zu samples)\n",
                qPrintable(QGuiApplication::platformName()), runs, tab->result().loop->trace.t.size());
    line("runStudy alone (baseline)", median(studyMs), 30.0);
    line("edit -> redraw (design+simulate+plots)", median(editMs), 30.0, "baseline", median(studyMs));
    line("start -> window shown (single run)", startMs, 1500.0);
    line("report PDF (study + render + write)", median(reportMs), 2000.0, "baseline", median(studyMs));
    delete window;
    return 0;
}
