// SPDX-License-Identifier: GPL-3.0-or-later
// A family of parameter vectors drawn over ranges: a full grid or a seeded Monte Carlo draw (the robustness studies').
#pragma once

#include <cstdint>
#include <vector>

namespace rehab::control {

struct ParameterRange {
    double lo = 0.0;
    double hi = 0.0;
};

enum class FamilySampling { Grid, MonteCarlo };

/// Grid: gridPoints values per range (lo .. hi evenly, the middle when gridPoints is 1), every combination, the first
/// range varying slowest. MonteCarlo: `samples` vectors, each range drawn uniformly in turn from one std::mt19937_64
/// seeded with `seed`, so that the first n of a larger draw are the draw of n. One vector per member, one value per
/// range.
std::vector<std::vector<double>> sampleParameterFamily(const std::vector<ParameterRange> &ranges,
                                                       FamilySampling sampling, int gridPoints, int samples,
                                                       std::uint64_t seed);

} // namespace rehab::control
