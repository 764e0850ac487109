// SPDX-License-Identifier: GPL-3.0-or-later
// Step-response metrics with stated, configurable definitions.
#pragma once

#include <limits>
#include <vector>

namespace rehab::control {

struct Range {
    double min = std::numeric_limits<double>::quiet_NaN();
    double max = std::numeric_limits<double>::quiet_NaN();
};

Range rangeOf(const std::vector<double> &v);
Range rangeOf(const double *v, std::size_t n);

/// Definitions (stated in the UI and the report):
///  - final value y_f: the last sample of the response;
///  - rise time: from the first crossing of y0 + riseLow*(y_f - y0) to the first crossing of
///    y0 + riseHigh*(y_f - y0), each crossing linearly interpolated between samples (10-90 % by default);
///  - settling time: the time of the first sample from which every later sample stays within
///    settlingBand * |y_f - y0| of y_f (2 % by default; the thesis quotes 1 %);
///  - overshoot: (peak - y_f) / (y_f - y0) * 100, and 0 when the peak does not exceed y_f;
///  - steady-state error: setpoint - y_f.
struct StepMetricsSpec {
    double settlingBand = 0.02;
    double riseLow = 0.10;
    double riseHigh = 0.90;
};

struct StepMetrics {
    double riseTimeS = std::numeric_limits<double>::quiet_NaN();
    double settlingTimeS = std::numeric_limits<double>::quiet_NaN(); ///< NaN: not settled within the record
    double overshootPct = std::numeric_limits<double>::quiet_NaN();
    double peak = std::numeric_limits<double>::quiet_NaN();
    double peakTimeS = std::numeric_limits<double>::quiet_NaN();
    double steadyStateError = std::numeric_limits<double>::quiet_NaN();
    double finalValue = std::numeric_limits<double>::quiet_NaN();
    bool settled = false;
};

/// t and y of equal length, t increasing; setpoint is the reference the loop was asked to reach.
StepMetrics computeStepMetrics(const std::vector<double> &t, const std::vector<double> &y, double setpoint,
                               const StepMetricsSpec &spec = {});
StepMetrics computeStepMetrics(const double *t, const double *y, std::size_t n, double setpoint,
                               const StepMetricsSpec &spec);

} // namespace rehab::control
