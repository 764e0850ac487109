// SPDX-License-Identifier: GPL-3.0-or-later
// Loop-simulator throughput: firmware preset and ideal loop on one core, the batch on all cores,
// and the ratio to SciPy's dlsim on the same ideal loop, measured in the same run.
#include "core/control/discretize.h"
#include "core/control/loop_simulator.h"
#include "core/eenm/eenm_study.h"

#include <QCoreApplication>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>

#include <chrono>
#include <cstdio>
#include <ctime>
#include <random>

using namespace rehab::control;
using namespace rehab::eenm;
using Clock = std::chrono::steady_clock;

namespace {
double secondsSince(Clock::time_point t0)
{
    return std::chrono::duration<double>(Clock::now() - t0).count();
}

/// Processor time of the whole process (all threads): on a shared machine it shows the work when the wall
/// clock also counts the waiting.
double cpuSecondsSince(std::clock_t c0)
{
    return static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
}

/// Best of `repeats` runs of one long loop (2 million steps, recorded); returns loop steps per second.
double stepsPerSecond(const StateSpace &plant, const LoopConfig &cfg, int repeats)
{
    double best = 0.0;
    LoopTrace trace; // reused: the first run pays for the memory, the others measure the loop
    std::vector<LoopEvent> events;
    for (int i = 0; i < repeats; ++i) {
        const auto t0 = Clock::now();
        simulateLoopInto(plant, cfg, trace, &events);
        const double s = secondsSince(t0);
        best = std::max(best, static_cast<double>(trace.t.size()) / s);
    }
    return best;
}
} // namespace

int main(int argc, char **argv)
{
    QCoreApplication app(argc, argv);
    StudySpec spec;
    spec.patient = *presetPatient(QStringLiteral("avg"));
    spec.design.settlingTimeS = 3.0;
    const StudyResult study = runStudy(spec);
    const PidGains gains = study.design.design->gains;
    const StateSpace plant = c2dZoh(*realize(plantTransferFunction(spec.patient)), 1e-3);

    spec.simulation = idealSimulation();
    spec.simulation.durationS = 2000.0; // 2 million steps
    const LoopConfig ideal = loopConfigFor(spec, gains, 1e-3);
    spec.simulation = firmwareSimulation();
    spec.simulation.durationS = 2000.0;
    const LoopConfig firmware = loopConfigFor(spec, gains, 1e-3);

    const double idealRate = stepsPerSecond(plant, ideal, 5);
    const double firmwareRate = stepsPerSecond(plant, firmware, 5);
    std::printf("ideal loop, one core:     %.1f M steps/s\n", idealRate / 1e6);
    std::printf("firmware loop, one core:  %.1f M steps/s (target >= 20)\n", firmwareRate / 1e6);

    // Batch: 10,000 patients x 10 s at 1 ms, firmware preset, one thread and all threads.
    std::mt19937 rng(42);
    std::uniform_real_distribution<double> spread(0.7, 1.3);
    std::vector<StateSpace> plants;
    for (int i = 0; i < 10000; ++i) {
        Patient p = spec.patient;
        p.beta *= spread(rng);
        p.xi *= spread(rng);
        p.wnRadS *= spread(rng);
        plants.push_back(c2dZoh(*realize(plantTransferFunction(p)), 1e-3));
    }
    const double steps = 10000.0 * 10001.0;
    for (const auto &[name, base] : {std::pair{"firmware", firmware}, std::pair{"ideal", ideal}}) {
        LoopConfig batchCfg = base;
        batchCfg.durationS = 10.0;
        // one plant at a time through the traced path, as a single simulation runs it: the reference for the batch
        auto t0 = Clock::now();
        auto c0 = std::clock();
        LoopTrace trace;
        std::vector<LoopEvent> events;
        for (const StateSpace &p : plants) {
            simulateLoopInto(p, batchCfg, trace, &events);
            computeStepMetrics(trace.t, trace.y, batchCfg.setpoint);
        }
        const double perPlant = secondsSince(t0);
        const double perPlantCpu = cpuSecondsSince(c0);
        t0 = Clock::now();
        c0 = std::clock();
        simulateBatch(plants, batchCfg, {}, 1);
        const double oneThread = secondsSince(t0);
        const double oneThreadCpu = cpuSecondsSince(c0);
        t0 = Clock::now();
        c0 = std::clock();
        simulateBatch(plants, batchCfg, {}, 0);
        const double allThreads = secondsSince(t0);
        const double allThreadsCpu = cpuSecondsSince(c0);
        std::printf("batch 10000 x 10 s at 1 ms, %s loop (with metrics): 1 thread %.2f s (%.1f M steps/s), all "
                    "threads %.2f s (%.1f M steps/s), speed-up %.2f\n",
                    name, oneThread, steps / oneThread / 1e6, allThreads, steps / allThreads / 1e6,
                    oneThread / allThreads);
        std::printf("  processor time: per-plant traced path %.2f s, batch 1 thread %.2f s (%.2fx faster), all threads "
                    "%.2f s; per-plant path wall %.2f s\n",
                    perPlantCpu, oneThreadCpu, perPlantCpu / oneThreadCpu, allThreadsCpu, perPlant);
    }

    // SciPy's dlsim on the same ideal closed loop (tests/bench/make_scipy_baseline.py), timed now, on this machine.
    const QString script = QStringLiteral(REHAB_SOURCE_DIR "/tests/bench/make_scipy_baseline.py");
    if (QFile::exists(script) && QFile::exists(QStringLiteral("/usr/bin/python3"))) {
        QProcess py;
        py.start(QStringLiteral("/usr/bin/python3"), {script, QStringLiteral("--json"), QStringLiteral("--settling"), QStringLiteral("3")});
        py.waitForFinished(300000);
        const QJsonArray runs = QJsonDocument::fromJson(py.readAllStandardOutput()).object().value(QStringLiteral("runs")).toArray();
        const double scipyRate = runs.isEmpty() ? 0.0 : runs.last().toObject().value(QStringLiteral("stepsPerSecond")).toDouble();
        if (scipyRate > 0)
            std::printf("scipy.signal.dlsim, same ideal loop (100 s): %.2f M steps/s -> ideal loop %.0fx, firmware loop "
                        "%.0fx SciPy\n",
                        scipyRate / 1e6, idealRate / scipyRate, firmwareRate / scipyRate);
        else
            std::printf("scipy baseline failed: %s\n", py.readAllStandardError().constData());
    }
    return 0;
}
