// SPDX-License-Identifier: GPL-3.0-or-later
// First-order motor identification from a recorded voltage step: low-pass filter, ARX least squares, output-error refinement.
#pragma once

#include <QString>

#include <optional>
#include <vector>

namespace rehab::wheelchair {

/// Above this NRMSE [%] the first-order fit is poor: rehabctl refuses it (exit 1).
constexpr double PoorFitNrmsePercent = 20.0;

struct IdentificationParams {
    /// Cut-off of the 2nd-order Butterworth low-pass applied to both input and output (the same
    /// causal filter on both keeps the input-output relation of the model); 0 disables it.
    double cutoffHz = 50.0;
    int minSamples = 20;
};

/// The fitted model K m / (T s + 1) and how well it explains the record.
/// The discrete ARX form y(k) = a y(k-1) + b u(k-1) (deviations from the rest values) is solved by
/// least squares; K = b / (1 - a), T = -Ts / ln a. Because equation-error least squares is biased
/// under output noise, the estimate is then refined by output-error least squares (Gauss-Newton on
/// the simulated response), which the ARX solution starts.
struct FirstOrderFit {
    double gain = 0.0;          ///< K m [speed unit per volt]
    double timeConstantS = 0.0; ///< T
    double arxA = 0.0;          ///< a of the final model at the record's sampling time
    double arxB = 0.0;
    double arxGain = 0.0;       ///< K from the plain ARX least squares (before refinement)
    double arxTimeConstantS = 0.0;
    double samplingTimeS = 0.0;
    double stepTimeS = 0.0;
    double stepAmplitudeV = 0.0;
    double restInputV = 0.0;
    double restOutput = 0.0;
    /// Normalized RMS error of the simulated model against the (filtered) measurement:
    /// 100 ||y - y_model|| / ||y - mean(y)|| [%]; lower is better (above PoorFitNrmsePercent the fit is poor).
    /// fitPercent = 100 - nrmsePercent.
    double nrmsePercent = 0.0;
    double fitPercent = 0.0;
    std::vector<double> t;
    std::vector<double> measured;  ///< the filtered output
    std::vector<double> model;     ///< the simulated model output
    std::vector<double> residuals; ///< measured - model
    std::vector<QString> warnings;
};

struct IdentificationResult {
    std::optional<FirstOrderFit> fit;
    QString error; ///< why the data cannot support a fit, and what to do
};

IdentificationResult identifyFirstOrder(const std::vector<double> &timeS, const std::vector<double> &inputV,
                                        const std::vector<double> &output, const IdentificationParams &params = {});

/// The causal 2nd-order Butterworth low-pass (bilinear, prewarped), started at rest on the first sample.
std::vector<double> butterworthLowPass(const std::vector<double> &x, double cutoffHz, double samplingTimeS);

} // namespace rehab::wheelchair
