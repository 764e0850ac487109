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

StepMetricsAccumulator::StepMetricsAccumulator(double setpoint, const StepMetricsSpec &spec)
    : setpoint_(setpoint), spec_(spec)
{
}

void StepMetricsAccumulator::first(double y)
{
    if (count_ == 0)
        y0_ = y;
    yf_ = y;
    finite_ = finite_ && std::isfinite(y);
    ++count_;
}

/// First time the response crosses `level` going from y0's side to the other, interpolated.
void StepMetricsAccumulator::cross(Crossing &c, double t, double y) const
{
    if (!std::isnan(c.timeS))
        return;
    const double sign = c.level >= y0_ ? 1.0 : -1.0;
    if (sign * (y - c.level) < 0.0)
        return;
    if (seen_ == 0) {
        c.timeS = t;
        return;
    }
    const double dy = y - prevY_;
    const double frac = dy != 0.0 ? (c.level - prevY_) / dy : 0.0;
    c.timeS = prevT_ + std::clamp(frac, 0.0, 1.0) * (t - prevT_);
}

void StepMetricsAccumulator::second(double t, double y)
{
    if (seen_ == 0) {
        span_ = yf_ - y0_;
        band_ = spec_.settlingBand * std::abs(span_);
        low_.level = y0_ + spec_.riseLow * span_;
        high_.level = y0_ + spec_.riseHigh * span_;
        firstT_ = t;
        maxY_ = minY_ = y;
        maxT_ = minT_ = t;
    } else {
        if (y > maxY_) { // the first sample of the peak, as the arrays' scan finds it
            maxY_ = y;
            maxT_ = t;
        }
        if (y < minY_) {
            minY_ = y;
            minT_ = t;
        }
    }
    cross(low_, t, y);
    cross(high_, t, y);
    // the in-band tail starts after the last sample outside the band around y_f
    const bool outside = std::abs(y - yf_) > band_;
    if (!outside && prevOutside_) {
        firstInside_ = seen_;
        firstInsideT_ = t;
    }
    prevOutside_ = outside;
    lastT_ = t;
    prevT_ = t;
    prevY_ = y;
    ++seen_;
}

StepMetrics StepMetricsAccumulator::result() const
{
    StepMetrics m;
    const std::size_t n = count_;
    if (n < 2 || !finite_ || seen_ != n)
        return m;
    const double yf = yf_;
    m.finalValue = yf;
    m.steadyStateError = setpoint_ - yf;
    const double span = span_;
    m.peak = span >= 0 ? maxY_ : minY_;
    m.peakTimeS = span >= 0 ? maxT_ : minT_;
    if (span == 0.0)
        return m;
    m.overshootPct = std::max(0.0, (m.peak - yf) / span * 100.0);
    if (std::isfinite(low_.timeS) && std::isfinite(high_.timeS))
        m.riseTimeS = high_.timeS - low_.timeS;
    // The tail must be more than the final sample alone, and long enough that the last sample is a final value
    // and not a point of a response still on its way.
    const std::size_t firstInside = prevOutside_ ? n : firstInside_;
    const double tailS = firstInside < n ? lastT_ - firstInsideT_ : 0.0;
    const double recordS = lastT_ - firstT_;
    if (firstInside < n - 1 && tailS >= MinSettledTailFraction * recordS) {
        m.settled = true;
        m.settlingTimeS = firstInsideT_;
    }
    return m;
}

StepMetrics computeStepMetrics(const std::vector<double> &t, const std::vector<double> &y, double setpoint,
                               const StepMetricsSpec &spec)
{
    return computeStepMetrics(t.data(), y.data(), std::min(t.size(), y.size()), setpoint, spec);
}

StepMetrics computeStepMetrics(const double *t, const double *y, std::size_t n, double setpoint,
                               const StepMetricsSpec &spec)
{
    // What StepMetricsAccumulator computes from its two passes, with the same operations on the same samples, found
    // by searches instead of one pass of every test per sample: the peak is the first largest sample, a crossing the
    // first sample at or past its level (interpolated from the one before), the settling the sample after the last
    // one outside the band (searched from the end). tst_step_metrics compares the two bit for bit.
    StepMetrics m;
    if (n < 2 || !std::all_of(y, y + n, [](double v) { return std::isfinite(v); }))
        return m;
    const double y0 = y[0];
    const double yf = y[n - 1];
    m.finalValue = yf;
    m.steadyStateError = setpoint - yf;
    const double span = yf - y0;
    const double band = spec.settlingBand * std::abs(span);
    const std::size_t peakAt = static_cast<std::size_t>(
        (span >= 0 ? std::max_element(y, y + n) : std::min_element(y, y + n)) - y);
    m.peak = y[peakAt];
    m.peakTimeS = t[peakAt];
    if (span == 0.0)
        return m;
    m.overshootPct = std::max(0.0, (m.peak - yf) / span * 100.0);
    const auto crossing = [&](double level) {
        const double sign = level >= y0 ? 1.0 : -1.0;
        std::size_t i = 0;
        while (i < n && sign * (y[i] - level) < 0.0)
            ++i;
        if (i == n)
            return std::numeric_limits<double>::quiet_NaN();
        if (i == 0)
            return t[0];
        const double dy = y[i] - y[i - 1];
        const double frac = dy != 0.0 ? (level - y[i - 1]) / dy : 0.0;
        return t[i - 1] + std::clamp(frac, 0.0, 1.0) * (t[i] - t[i - 1]);
    };
    const double low = crossing(y0 + spec.riseLow * span);
    const double high = crossing(y0 + spec.riseHigh * span);
    if (std::isfinite(low) && std::isfinite(high))
        m.riseTimeS = high - low;
    std::size_t firstInside = n; // after the last sample outside the band; 0 when none is
    while (firstInside > 0 && !(std::abs(y[firstInside - 1] - yf) > band))
        --firstInside;
    const double tailS = firstInside < n ? t[n - 1] - t[firstInside] : 0.0;
    const double recordS = t[n - 1] - t[0];
    if (firstInside < n - 1 && tailS >= MinSettledTailFraction * recordS) {
        m.settled = true;
        m.settlingTimeS = t[firstInside];
    }
    return m;
}

} // namespace rehab::control
