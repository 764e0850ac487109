// SPDX-License-Identifier: GPL-3.0-or-later
// Event-loop lag of the window while the chair's link works on its own thread: idle, pushing, and with 50 Hz telemetry.
// build/bin/bench_device_link [seconds per phase]   (default 10). Offscreen, the Device view at 1600x1000.
#include "tests/bench/bench_util.h"
#include "core/device/dsp_protocol.h"
#include "widgets/device/dsp_panel.h"
#include "widgets/translations.h"
#include "widgets/wheelchair/chair_document.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QFile>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>

#include <algorithm>
#include <cstdio>
#include <functional>
#include <vector>

using namespace rehab;
using rehab::bench::loadAverage;
using rehab::bench::percentile;

namespace {
constexpr int LagTimerMs = 5;
constexpr double GoalP95Ms = 5.0;
constexpr double GoalMaxMs = 16.0;

struct Lag {
    double p50 = 0, p95 = 0, max = 0;
    std::size_t n = 0;
};

/// Runs the event loop for `seconds` with a 5 ms precise timer and returns how late it fired; `during` is called once
/// at the start (it starts the work to be measured).
Lag measure(double seconds, const std::function<void()> &during)
{
    rehab::bench::LagProbe probe(LagTimerMs);
    if (during)
        during();
    probe.start();
    QEventLoop loop;
    QTimer::singleShot(int(seconds * 1000), &loop, &QEventLoop::quit);
    loop.exec();
    probe.stop();
    const std::vector<double> &lag = probe.lateMs();
    return {percentile(lag, 0.5), percentile(lag, 0.95), probe.maxMs(), lag.size()};
}

/// The slowest events of the last phase (QEvent type numbers: 77 UpdateRequest, 76 LayoutRequest, 1 Timer,
/// 43 MetaCall, 50 SockAct).
void slowest(const std::vector<rehab::bench::TimedApplication::Slow> &events, const rehab::bench::TimedApplication &app)
{
    std::printf("   slowest events:");
    for (const auto &e : events)
        std::printf(" %.1f ms %s/%d;", e.ms, e.receiver.constData(), e.type);
    std::printf("\n   most painted:");
    for (const auto &[what, p] : app.mostPainted(5))
        std::printf(" %s %.1f ms in %d;", what.constData(), p.ms, p.count);
    std::printf("\n");
}

void line(const char *what, const Lag &l, const Lag &idle)
{
    std::printf("%-34s n %6zu   median %6.3f ms   95th %6.3f ms   max %7.3f ms   (95th %.2fx, max %.2fx idle)   %s\n", what, l.n,
                l.p50, l.p95, l.max, idle.p95 > 0 ? l.p95 / idle.p95 : 0.0, idle.max > 0 ? l.max / idle.max : 0.0,
                l.p95 <= GoalP95Ms && l.max <= GoalMaxMs ? "goal met" : "GOAL MISSED");
}
} // namespace

int main(int argc, char **argv)
{
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    rehab::bench::TimedApplication app(argc, argv);
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName(QStringLiteral("rehab-workbench-bench"));
    widgets::installTranslations(QStringLiteral("en"));
    const double seconds = argc > 1 ? std::max(1.0, QByteArray(argv[1]).toDouble()) : 10.0;
    QTemporaryDir dir;

    widgets::ChairDocument doc;
    widgets::DspPanel panel(&doc);
    widgets::DspPanel::VirtualOptions o;
    o.flashPath = dir.filePath(QStringLiteral("bench.flash"));
    panel.setVirtualOptions(o);
    panel.setConfirmation([](const QString &, const QString &) { return true; });
    panel.resize(1600, 1000);
    panel.show();
    if (!QTest::qWaitForWindowExposed(&panel))
        std::fprintf(stderr, "window not exposed\n");
    panel.selectPort(widgets::DspPanel::virtualPortId());
    panel.connectChair();
    if (!QTest::qWaitFor([&] { return panel.isConnected(); }, 10000)) {
        std::fprintf(stderr, "not connected to the virtual chair\n");
        return 1;
    }

    std::printf("== event-loop lag (a %d ms precise timer, late by), %.0f s per phase, load average %s\n", LagTimerMs, seconds,
                loadAverage().constData());
    app.startTiming();
    const Lag idle = measure(seconds, {});
    const auto idleSlowest = app.stopTiming();
    line("connected, idle", idle, idle);
    slowest(idleSlowest, app);

    // Pushes back to back: each one 2 x 31 + 3 requests (the hard level off first) with read-back, commit and hash check.
    int pushes = 0, verified = 0;
    int pauseMs = 0;
    bool pushing = true;
    QElapsedTimer pushClock;
    std::vector<double> pushMs;
    QObject::connect(&panel, &widgets::DspPanel::statusMessage, [&](const QString &) {
        if (!panel.lastPush() || panel.busy())
            return;
        ++pushes;
        pushMs.push_back(double(pushClock.nsecsElapsed()) / 1e6);
        verified += panel.lastPush()->verified ? 1 : 0;
        if (pushing)
            QTimer::singleShot(pauseMs, &panel, [&] {
                pushClock.start();
                panel.push();
            });
    });
    const Lag push = measure(seconds, [&] {
        pushClock.start();
        panel.push();
    });
    pushing = false;
    if (!QTest::qWaitFor([&] { return !panel.busy(); }, 5000))
        std::printf("   the last push did not end within 5 s\n");
    line("pushing (back to back, stress)", push, idle);
    std::printf("   %d pushes, %d verified, median %.1f ms each\n", pushes, verified, percentile(pushMs, 0.5));

    // As an engineer pushes: one push, its results read, the next one later.
    const int backToBack = pushes;
    pushMs.clear();
    pauseMs = 250;
    pushing = true;
    app.startTiming();
    const Lag onePush = measure(seconds, [&] {
        pushClock.start();
        panel.push();
    });
    const auto onePushSlowest = app.stopTiming();
    pushing = false;
    if (!QTest::qWaitFor([&] { return !panel.busy(); }, 5000))
        std::printf("   the last push did not end within 5 s\n");
    line("pushing (one every 250 ms)", onePush, idle);
    slowest(onePushSlowest, app);
    std::printf("   %d pushes, %d verified, median %.1f ms each\n", pushes - backToBack, verified - backToBack,
                percentile(pushMs, 0.5));

    panel.setTelemetry(true);
    if (!QTest::qWaitFor([&] { return panel.telemetryOn(); }, 5000))
        std::printf("   the telemetry did not start within 5 s\n");
    const long long before = panel.recorder().stats(1e300).received;
    app.startTiming();
    const Lag telemetry = measure(seconds, {});
    const auto telemetrySlowest = app.stopTiming();
    const long long got = panel.recorder().stats(1e300).received - before;
    line("telemetry 50 Hz, plots at 25 fps", telemetry, idle);
    std::printf("   %lld samples in %.0f s (%.1f per second)\n", got, seconds, double(got) / seconds);
    slowest(telemetrySlowest, app);
    panel.setTelemetry(false);
    if (!QTest::qWaitFor([&] { return !panel.busy(); }, 5000))
        std::printf("   the telemetry did not stop within 5 s\n");
    panel.disconnectChair();
    // Back to back is a stress figure: every sample then spans the window redrawing a push's results (~12 ms).
    const bool ok = onePush.p95 <= GoalP95Ms && onePush.max <= GoalMaxMs && telemetry.p95 <= GoalP95Ms && telemetry.max <= GoalMaxMs;
    std::printf("%s\n", ok ? "GOAL MET: p95 <= 5 ms and max <= 16 ms while pushing (one at a time) and with telemetry"
                           : "GOAL MISSED (see above; the machine's load average counts)");
    return verified == pushes && pushes > 0 ? 0 : 1;
}
