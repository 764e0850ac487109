// SPDX-License-Identifier: GPL-3.0-or-later
// A family of parameter vectors drawn over ranges: a full grid or a seeded Monte Carlo draw (the robustness studies').
#include "core/control/parameter_family.h"

#include <algorithm>
#include <random>

namespace rehab::control {

std::vector<std::vector<double>> sampleParameterFamily(const std::vector<ParameterRange> &ranges,
                                                       FamilySampling sampling, int gridPoints, int samples,
                                                       std::uint64_t seed)
{
    std::vector<std::vector<double>> out;
    if (ranges.empty())
        return out;
    if (sampling == FamilySampling::Grid) {
        const int n = std::max(1, gridPoints);
        const auto axis = [n](const ParameterRange &r, int i) {
            return n == 1 ? 0.5 * (r.lo + r.hi) : r.lo + (r.hi - r.lo) * i / (n - 1);
        };
        std::vector<int> index(ranges.size(), 0); // an odometer, the last range turning fastest
        while (true) {
            std::vector<double> v(ranges.size());
            for (std::size_t d = 0; d < ranges.size(); ++d)
                v[d] = axis(ranges[d], index[d]);
            out.push_back(std::move(v));
            std::size_t d = ranges.size();
            while (d > 0 && ++index[d - 1] == n)
                index[--d] = 0;
            if (d == 0)
                break;
        }
    } else {
        std::mt19937_64 rng(seed);
        std::uniform_real_distribution<double> unit(0.0, 1.0);
        for (int i = 0; i < samples; ++i) {
            std::vector<double> v(ranges.size());
            for (std::size_t d = 0; d < ranges.size(); ++d)
                v[d] = ranges[d].lo + (ranges[d].hi - ranges[d].lo) * unit(rng);
            out.push_back(std::move(v));
        }
    }
    return out;
}

} // namespace rehab::control
