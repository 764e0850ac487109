// SPDX-License-Identifier: GPL-3.0-or-later
// Step-response metrics with stated, configurable definitions.
#include "core/control/step_metrics.h"

#include "core/control/settling_rule.h"

#include <algorithm>
#include <cmath>

namespace rehab::control {

Range rangeOf(const std::vector<double> &v)
{
    return rangeOf(v.data(), v.size());
}

Range rangeOf(const double *v, std::size_t n)
{
    if (n == 0)
        return {};
    const auto [lo, hi] = std::minmax_element(v, v + n);
    return {*lo, *hi};
}

namespace {
/// First time the response crosses `level` going from y0's side to the other, interpolated.
double firstCrossing(const double *t, const double *y, std::size_t n, double y0, double level)
{
    const double sign = level >= y0 ? 1.0 : -1.0;
    for (std::size_t i = 0; i < n; ++i) {
        if (sign * (y[i] - level) >= 0.0) {
            if (i == 0)
                return t[0];
            const double dy = y[i] - y[i - 1];
            const double frac = dy != 0.0 ? (level - y[i - 1]) / dy : 0.0;
            return t[i - 1] + std::clamp(frac, 0.0, 1.0) * (t[i] - t[i - 1]);
        }
    }
    return std::numeric_limits<double>::quiet_NaN();
}
} // namespace

StepMetrics computeStepMetrics(const std::vector<double> &t, const std::vector<double> &y, double setpoint,
                               const StepMetricsSpec &spec)
{
    return computeStepMetrics(t.data(), y.data(), std::min(t.size(), y.size()), setpoint, spec);
}

StepMetrics computeStepMetrics(const double *t, const double *y, std::size_t n, double setpoint,
                               const StepMetricsSpec &spec)
{
    StepMetrics m;
    if (n < 2)
        return m;
    for (std::size_t i = 0; i < n; ++i)
        if (!std::isfinite(y[i]))
            return m;
    const double y0 = y[0];
    const double yf = y[n - 1];
    m.finalValue = yf;
    m.steadyStateError = setpoint - yf;
    const double span = yf - y0;

    std::size_t peakIndex = 0;
    for (std::size_t i = 1; i < n; ++i)
        if ((span >= 0 ? y[i] > y[peakIndex] : y[i] < y[peakIndex]))
            peakIndex = i;
    m.peak = y[peakIndex];
    m.peakTimeS = t[peakIndex];
    if (span == 0.0)
        return m;
    m.overshootPct = std::max(0.0, (m.peak - yf) / span * 100.0);

    const double lowT = firstCrossing(t, y, n, y0, y0 + spec.riseLow * span);
    const double highT = firstCrossing(t, y, n, y0, y0 + spec.riseHigh * span);
    if (std::isfinite(lowT) && std::isfinite(highT))
        m.riseTimeS = highT - lowT;

    const double band = spec.settlingBand * std::abs(span);
    std::size_t firstInside = n; // index of the first sample of the in-band tail
    for (std::size_t i = n; i-- > 0;) {
        if (std::abs(y[i] - yf) > band)
            break;
        firstInside = i;
    }
    // The tail must be more than the final sample alone, and long enough that the last sample is a final value
    // and not a point of a response still on its way.
    const double tailS = firstInside < n ? t[n - 1] - t[firstInside] : 0.0;
    const double recordS = t[n - 1] - t[0];
    if (firstInside < n - 1 && tailS >= MinSettledTailFraction * recordS) {
        m.settled = true;
        m.settlingTimeS = t[firstInside];
    }
    return m;
}

} // namespace rehab::control
