// SPDX-License-Identifier: GPL-3.0-or-later
// Benchmark: a 400 x 400 (Kp x Ki) PID stability-region map, exact per-row intervals vs. a per-cell roots test.
#include "core/control/stability_region.h"

#include <QCoreApplication>

#include <algorithm>
#include <chrono>
#include <cstdio>

using namespace rehab::control;

namespace {
using Clock = std::chrono::steady_clock;

double ms(Clock::duration d)
{
    return std::chrono::duration<double, std::milli>(d).count();
}

struct Case {
    const char *name;
    TransferFunction plant;
    double ts;
    double kpMax, kiMax, kd;
};

/// Median of `repeats` runs of the exact map.
double timeMap(const Case &c, unsigned threads, int repeats, std::size_t *stableCells, RegionMap *out = nullptr)
{
    RegionMapSpec spec;
    spec.controller = ControllerKind::PID;
    spec.kpValues = linearGrid(-0.2 * c.kpMax, c.kpMax, 400);
    spec.kiValues = linearGrid(0.0, c.kiMax, 400);
    spec.kd = c.kd;
    spec.samplingTimeS = c.ts;
    spec.threads = threads;
    std::vector<double> times;
    for (int i = 0; i < repeats; ++i) {
        const auto t0 = Clock::now();
        const RegionMap m = stabilityRegionMap(c.plant, spec);
        times.push_back(ms(Clock::now() - t0));
        *stableCells = static_cast<std::size_t>(std::count(m.stable.begin(), m.stable.end(), std::uint8_t(1)));
        if (out)
            *out = m;
    }
    std::sort(times.begin(), times.end());
    return times[times.size() / 2];
}

/// The naive map: the roots of the characteristic polynomial in every cell (one thread, every 4th Ki row, time
/// scaled to the full map); counts the cells where it disagrees with the exact map.
/// Ki = 0 rows are counted apart: there z = 1 (s = 0) is an exact root, which the roots test can see as
/// |z| = 0.99999999999997 and call stable.
double timeNaive(const Case &c, const RegionMap &exact, std::size_t *mismatches, std::size_t *mismatchesKiZero)
{
    const PreparedPlant p = preparePlant(c.plant, c.ts);
    const auto kps = linearGrid(-0.2 * c.kpMax, c.kpMax, 400);
    const auto kis = linearGrid(0.0, c.kiMax, 400);
    std::vector<std::uint8_t> cells;
    const auto t0 = Clock::now();
    for (std::size_t i = 0; i < kis.size(); i += 4)
        for (double kp : kps)
            cells.push_back(loopStableByRoots(p, {ControllerKind::PID, kis[i], c.kd, c.ts}, kp) ? 1 : 0);
    const double elapsed = ms(Clock::now() - t0) * 4.0;
    *mismatches = 0;
    *mismatchesKiZero = 0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < kis.size(); i += 4)
        for (std::size_t j = 0; j < kps.size(); ++j)
            *(kis[i] == 0.0 ? mismatchesKiZero : mismatches) += cells[n++] != exact.stable[i * kps.size() + j] ? 1 : 0;
    return elapsed;
}
} // namespace

int main(int argc, char **argv)
{
    QCoreApplication app(argc, argv);
    const Polynomial motorDen = Polynomial::fromDescending({1.0, 10.09});
    const Polynomial lag = Polynomial::fromDescending({0.002, 1.0}) * Polynomial::fromDescending({0.005, 1.0});
    const std::vector<Case> cases{
        {"left motor 318.7/(s+10.09), continuous", TransferFunction::continuous(Polynomial::constant(318.7), motorDen), 0.0, 2.0, 50.0, 0.001},
        {"left motor, digital Ts = 1 ms", TransferFunction::continuous(Polynomial::constant(318.7), motorDen), 1e-3, 2.0, 50.0, 0.0005},
        {"motor x 2 lags (3rd order), continuous", TransferFunction::continuous(Polynomial::constant(318.7), motorDen * lag), 0.0, 2.0, 50.0, 0.001},
        {"motor x 2 lags (3rd order), digital Ts = 1 ms", TransferFunction::continuous(Polynomial::constant(318.7), motorDen * lag), 1e-3, 2.0, 50.0, 0.0005},
    };
    std::printf("400 x 400 PID region map (Kp x Ki at fixed Kd), median of 7 runs\n");
    std::printf("%-48s %10s %10s %14s %8s %s\n", "case", "2 threads", "1 thread", "per-cell roots", "ratio", "stable cells; roots test disagrees (Ki > 0 rows, Ki = 0 row)");
    bool allUnder = true;
    for (const Case &c : cases) {
        std::size_t s2 = 0, s1 = 0, mismatches = 0, mismatchesKiZero = 0;
        RegionMap exact;
        const double t2 = timeMap(c, 2, 7, &s2, &exact);
        const double t1 = timeMap(c, 1, 3, &s1);
        const double tn = timeNaive(c, exact, &mismatches, &mismatchesKiZero);
        allUnder = allUnder && t2 < 200.0;
        std::printf("%-48s %8.2f ms %8.2f ms %11.1f ms %7.0fx %zu; %zu, %zu\n", c.name, t2, t1, tn, tn / t2, s2, mismatches,
                    mismatchesKiZero);
    }
    std::printf("target: < 200 ms on two cores: %s\n", allUnder ? "met" : "NOT met");
    return allUnder ? 0 : 1;
}
