// SPDX-License-Identifier: GPL-3.0-or-later
// Loop-simulator throughput against a plain C-style loop of the same steps timed in the same run: the single loop, the
// batch (SIMD lanes) on one and on all threads, the whole `rehabctl eenm robustness` process, and SciPy's dlsim.
#include "core/control/discretize.h"
#include "core/control/loop_simulator.h"
#include "core/control/loop_lanes.h"
#include "core/eenm/eenm_study.h"
#include "core/eenm/robustness.h"

#include <QCoreApplication>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <random>
#include <sys/resource.h>
#include <thread>

using namespace rehab::control;
using namespace rehab::eenm;
using Clock = std::chrono::steady_clock;

namespace {
/// The one-minute load average (a shared machine: the wall-clock ratios mean little when it is above the cores).
QByteArray loadAverage()
{
    QFile f(QStringLiteral("/proc/loadavg"));
    return f.open(QIODevice::ReadOnly) ? f.readAll().split(' ').first() : QByteArray("?");
}

/// The processor's model name, as /proc/cpuinfo has it.
QByteArray cpuModel()
{
    QFile f(QStringLiteral("/proc/cpuinfo"));
    if (!f.open(QIODevice::ReadOnly))
        return "?";
    for (const QByteArray &line : f.readAll().split('\n'))
        if (line.startsWith("model name"))
            return line.mid(line.indexOf(':') + 1).trimmed();
    return "?";
}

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

/// The baseline: the loop of `cfg` written as one would in plain C, one plant after the other, no traces, no events,
/// no metrics (the converters' modes of the firmware preset, or none). Returns a checksum so that nothing is elided.
template <typename Real>
double plainLoop(const std::vector<StateSpace> &plants, const LoopConfig &cfg)
{
    const std::size_t count = cfg.sampleCount();
    const Real ts = Real(cfg.samplingTimeS), kp = Real(cfg.gains.kp), ki = Real(cfg.gains.ki);
    const Real kdts = Real(cfg.gains.kd) / ts, r = Real(cfg.setpoint);
    const bool conv = cfg.adc.enabled && cfg.dac.enabled, onMeasurement = cfg.derivative == DerivativeOn::Measurement;
    const double adcLow = cfg.adc.lowV, adcLsb = cfg.adc.lsbV(), dacLow = cfg.dac.lowV, dacLsb = cfg.dac.lsbV();
    const long adcMax = long(cfg.adc.codeCount()) - 1, adcOffset = cfg.adc.codeOffset;
    const long dacMask = long(cfg.dac.codeCount()) - 1, dacOffset = cfg.dac.codeOffset;
    const Real adcScale = Real(cfg.adc.rangeV()) / Real(cfg.adc.codeCount());
    const Real dacCodes = Real(cfg.dac.codeCount()), dacRange = Real(cfg.dac.rangeV());
    double checksum = 0.0;
    for (const StateSpace &ss : plants) {
        const int n = ss.order();
        double a[16 * 16], b[16], c[16], x[16] = {}, next[16];
        for (int i = 0; i < n; ++i) {
            b[i] = ss.b(i);
            c[i] = ss.c(i);
            for (int j = 0; j < n; ++j)
                a[i * n + j] = ss.a(i, j);
        }
        Real integral = 0, prevSensor = 0, prevError = 0;
        for (std::size_t k = 0; k < count; ++k) {
            double y = 0.0;
            for (int i = 0; i < n; ++i)
                y += c[i] * x[i];
            Real sensor;
            if (conv) {
                long code = long(std::floor((y - adcLow) / adcLsb));
                code = code < 0 ? 0 : (code > adcMax ? adcMax : code);
                sensor = Real(code - adcOffset) * adcScale;
            } else {
                sensor = Real(y);
            }
            const Real e = r - sensor;
            integral += ki * e * ts;
            const Real d = onMeasurement ? kdts * (prevSensor - sensor) : kdts * (e - prevError);
            prevSensor = sensor;
            prevError = e;
            const Real u = kp * e + integral + d;
            double applied = double(u);
            if (conv)
                applied = dacLow + double(((long(double(u * dacCodes / dacRange)) + dacOffset) & dacMask)) * dacLsb;
            for (int i = 0; i < n; ++i) {
                double acc = b[i] * applied;
                for (int j = 0; j < n; ++j)
                    acc += a[i * n + j] * x[j];
                next[i] = acc;
            }
            std::copy(next, next + n, x);
            checksum += y;
        }
    }
    return checksum;
}

/// Wall-clock and processor seconds of one measured run (the best of several: the one of least wall time).
struct Timing {
    double wall = HUGE_VAL;
    double cpu = 0.0;
};

/// Best of three runs of `fn`.
template <typename Fn>
Timing bestOf3(Fn &&fn)
{
    Timing best;
    for (int i = 0; i < 3; ++i) {
        const auto t0 = Clock::now();
        const auto c0 = std::clock();
        fn();
        const double wall = secondsSince(t0);
        if (wall < best.wall)
            best = {wall, cpuSecondsSince(c0)};
    }
    return best;
}

/// Best of three runs of the plain loop over `plants`.
Timing plainSeconds(const std::vector<StateSpace> &plants, const LoopConfig &cfg)
{
    return bestOf3([&] {
        const double sum = cfg.arithmetic == Arithmetic::Float32 ? plainLoop<float>(plants, cfg)
                                                                 : plainLoop<double>(plants, cfg);
        if (sum == 1.2345) // never: keeps the checksum alive
            std::printf("!");
    });
}

/// Processor seconds of the finished child processes so far (user + system).
double childCpuSeconds()
{
    rusage u{};
    getrusage(RUSAGE_CHILDREN, &u);
    return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + double(u.ru_utime.tv_usec + u.ru_stime.tv_usec) / 1e6;
}

/// One line of a table: wall and processor time, and both ratios to the baseline.
void row(const char *name, const Timing &t, const Timing &base, double steps)
{
    std::printf("  %-32s %7.3f s wall %7.3f s processor %7.1f M steps/s  ratio %.3f wall, %.3f processor\n", name,
                t.wall, t.cpu, steps / t.wall / 1e6, t.wall / base.wall, t.cpu / base.cpu);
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

    std::printf("machine: %s; batch kernel: %s, %d lanes; %u threads\n", cpuModel().constData(), detail::laneKernelTarget(),
                detail::LaneCount, std::max(1u, std::thread::hardware_concurrency()));
    const double idealRate = stepsPerSecond(plant, ideal, 5);
    const double firmwareRate = stepsPerSecond(plant, firmware, 5);
    std::printf("ideal loop, one core:     %.1f M steps/s\n", idealRate / 1e6);
    std::printf("firmware loop, one core:  %.1f M steps/s (target >= 20)\n", firmwareRate / 1e6);

    // Batch: 10,000 patients x 10 s at 1 ms, firmware preset and ideal loop, against the plain C loop of the same
    // steps timed just before (ratio = time / plain loop's time: below 1 is faster than the plain loop).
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
        const Timing plain = plainSeconds(plants, batchCfg);
        // one plant at a time through the traced path, as a single simulation runs it
        Timing perPlant;
        {
            const auto t0 = Clock::now();
            const auto c0 = std::clock();
            LoopTrace trace;
            std::vector<LoopEvent> events;
            for (const StateSpace &p : plants) {
                simulateLoopInto(p, batchCfg, trace, &events);
                computeStepMetrics(trace.t, trace.y, batchCfg.setpoint);
            }
            perPlant = {secondsSince(t0), cpuSecondsSince(c0)};
        }
        const Timing oneThread = bestOf3([&] { simulateBatch(plants, batchCfg, {}, 1); });
        const Timing allThreads = bestOf3([&] { simulateBatch(plants, batchCfg, {}, 0); });
        std::printf("%s loop, 10000 x 10 s at 1 ms (best of 3; ratio = time / the plain loop's, below 1 is faster):\n",
                    name);
        row("plain C loop (baseline)", plain, plain, steps);
        row("single loop, plant by plant", perPlant, plain, steps);
        row("batch, 1 thread (with metrics)", oneThread, plain, steps);
        row("batch, all threads", allThreads, plain, steps);
        std::printf("  all threads / 1 thread: %.2fx faster (wall); load average now %s\n", oneThread.wall / allThreads.wall,
                    loadAverage().constData());
    }

    // The whole process of the command against the plain loop of the same 1,000 plants (the study's family,
    // third order with the interrupt's computation delay), timed in this run.
    const QString rehabctl = QCoreApplication::applicationDirPath() + QStringLiteral("/rehabctl");
    if (QFile::exists(rehabctl)) {
        const QStringList args{QStringLiteral("eenm"), QStringLiteral("robustness"), QStringLiteral("--preset"),
                               QStringLiteral("avg"), QStringLiteral("--firmware"), QStringLiteral("--samples"),
                               QStringLiteral("1000"), QStringLiteral("--seed"), QStringLiteral("1"),
                               QStringLiteral("--json")};
        Timing process;
        for (int i = 0; i < 3; ++i) {
            QProcess run;
            const double c0 = childCpuSeconds();
            const auto t0 = Clock::now();
            run.start(rehabctl, args);
            run.waitForFinished(120000);
            if (secondsSince(t0) < process.wall)
                process = {secondsSince(t0), childCpuSeconds() - c0};
        }
        StudySpec nominal;
        nominal.patient = *presetPatient(QStringLiteral("avg"));
        nominal.simulation = firmwareSimulation();
        RobustnessSpec rs = robustnessAroundNominal(nominal, 20, 20, 20);
        rs.samples = 1000;
        rs.seed = 1;
        RobustnessResult r;
        const Timing inProcess = bestOf3([&] { r = runRobustness(rs); });
        const StudyResult study = runStudy(nominal);
        const LoopConfig cfg = loopConfigFor(nominal, r.gains, study.timer.config ? study.timer.config->actualTsS : 0.0);
        std::vector<StateSpace> family;
        for (const FamilyMember &m : r.members)
            family.push_back(*loopPlant(plantTransferFunction(m.patient), cfg));
        const Timing plain = plainSeconds(family, cfg);
        const double familySteps = double(family.size()) * double(cfg.sampleCount());
        std::printf("rehabctl eenm robustness --preset avg --firmware --samples 1000 --seed 1 --json (%zu plants of "
                    "order %d; goal: the whole process at most 0.15 of the plain loop):\n",
                    family.size(), family.empty() ? 0 : family.front().order());
        row("plain C loop (baseline)", plain, plain, familySteps);
        row("whole rehabctl process", process, plain, familySteps);
        row("runRobustness in this process", inProcess, plain, familySteps);
    } else {
        std::printf("rehabctl not built next to this benchmark: no whole-process figure\n");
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
