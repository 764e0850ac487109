// SPDX-License-Identifier: GPL-3.0-or-later
// The batch's loop kernel: eight plants of one order in SIMD lanes, each lane bit for bit the single simulation.
#pragma once

#include "core/control/loop_simulator.h"

#include <array>
#include <cstddef>
#include <vector>

namespace rehab::control::detail {

/// Plants side by side in one kernel call (8 floats or 2 x 4 doubles: one AVX2 register of each).
constexpr int LaneCount = 8;
/// The largest plant order a lane block holds (as simulateLoop's).
constexpr int LaneMaxOrder = 16;

/// Eight discretized plants of one order, structure of arrays: coefficient [i] of lane l is at [i][l].
struct LaneBlock {
    int n = 0;
    alignas(64) double a[LaneMaxOrder * LaneMaxOrder][LaneCount];
    alignas(64) double b[LaneMaxOrder][LaneCount];
    alignas(64) double c[LaneMaxOrder][LaneCount];
    alignas(64) double d[LaneCount];
    /// The plant input map of each lane, when `mapped`; otherwise every lane takes the config's plantInputMap.
    PlantInputMap map[LaneCount];
    bool mapped = false;

    /// Lane `lane` takes `plant` (its order must be n, at most LaneMaxOrder).
    void set(int lane, const StateSpace &plant);
    /// Lane `lane`'s plant receives map.apply(v) for the applied voltage v (and the block becomes `mapped`).
    void setMap(int lane, const PlantInputMap &m)
    {
        map[lane] = m;
        mapped = true;
    }
};

/// What the kernel keeps of each lane: y and u per sample (lane after lane: y(lane)[k]), where it diverged (the
/// sample count when it did not) and its numbers of samples in D/A wrap-around and in saturation (D/A clamp and
/// actuator), as the events of the single simulation would add them up.
struct LaneOutput {
    std::size_t count = 0;    ///< samples per lane
    std::vector<double> y, u; ///< sized count * LaneCount by the kernel
    std::array<std::size_t, LaneCount> end{}, dacWrap{}, saturation{};

    const double *yOf(int lane) const { return y.data() + static_cast<std::size_t>(lane) * count; }
    const double *uOf(int lane) const { return u.data() + static_cast<std::size_t>(lane) * count; }
};

/// Whether this processor runs the AVX2 kernel.
bool laneKernelHasAvx2();
/// The kernel runLaneBlock picks on this processor ("avx2" or "baseline x86-64").
const char *laneKernelTarget();

/// The kernel's builds: the best this processor runs, or one of them (Avx2 only where laneKernelHasAvx2()).
enum class LaneKernel { Best, Avx2, Baseline };

/// Runs the loop of `config` (validated) on the eight plants of `block`.
void runLaneBlock(const LaneBlock &block, const LoopConfig &config, LaneOutput &out,
                  LaneKernel kernel = LaneKernel::Best);

} // namespace rehab::control::detail
