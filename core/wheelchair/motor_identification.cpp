// SPDX-License-Identifier: GPL-3.0-or-later
// First-order motor identification from a recorded voltage step: low-pass filter, ARX least squares, output-error refinement.
#include "core/wheelchair/motor_identification.h"

#include <QCoreApplication>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace rehab::wheelchair {

namespace {
QString tr(const char *text)
{
    return QCoreApplication::translate("rehab::wheelchair", text);
}

/// Simulated first-order response from rest with its sensitivities to K and a.
struct Simulation {
    std::vector<double> y, dK, dA;
};

Simulation simulate(const std::vector<double> &u, double K, double a)
{
    Simulation s;
    const std::size_t n = u.size();
    s.y.assign(n, 0.0);
    s.dK.assign(n, 0.0);
    s.dA.assign(n, 0.0);
    for (std::size_t k = 1; k < n; ++k) {
        s.y[k] = a * s.y[k - 1] + (1.0 - a) * K * u[k - 1];
        s.dK[k] = a * s.dK[k - 1] + (1.0 - a) * u[k - 1];
        s.dA[k] = s.y[k - 1] + a * s.dA[k - 1] - K * u[k - 1];
    }
    return s;
}

double sumSquares(const std::vector<double> &a, const std::vector<double> &b)
{
    double s = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i)
        s += (a[i] - b[i]) * (a[i] - b[i]);
    return s;
}
} // namespace

std::vector<double> butterworthLowPass(const std::vector<double> &x, double cutoffHz, double ts)
{
    if (x.empty())
        return {};
    const double k = std::tan(std::numbers::pi * cutoffHz * ts);
    const double q = std::numbers::sqrt2;
    const double norm = 1.0 / (1.0 + q * k + k * k);
    const double b0 = k * k * norm, b1 = 2.0 * b0, b2 = b0;
    const double a1 = 2.0 * (k * k - 1.0) * norm, a2 = (1.0 - q * k + k * k) * norm;
    // Transposed direct form II, state set for a steady input equal to the first sample.
    double z1 = (1.0 - b0) * x[0];
    double z2 = (b2 - a2) * x[0];
    std::vector<double> y(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) {
        const double out = b0 * x[i] + z1;
        z1 = b1 * x[i] - a1 * out + z2;
        z2 = b2 * x[i] - a2 * out;
        y[i] = out;
    }
    return y;
}

IdentificationResult identifyFirstOrder(const std::vector<double> &t, const std::vector<double> &uRaw,
                                        const std::vector<double> &yRaw, const IdentificationParams &params)
{
    IdentificationResult r;
    const std::size_t n = t.size();
    if (uRaw.size() != n || yRaw.size() != n) {
        r.error = tr("The time, voltage and speed columns have different lengths.");
        return r;
    }
    if (n < static_cast<std::size_t>(std::max(params.minSamples, 4))) {
        r.error = tr("The record is too short (%1 samples): record at least %2 samples covering the step and the "
                     "settled speed.")
                      .arg(n)
                      .arg(std::max(params.minSamples, 4));
        return r;
    }
    for (std::size_t i = 0; i < n; ++i)
        if (!std::isfinite(t[i]) || !std::isfinite(uRaw[i]) || !std::isfinite(yRaw[i])) {
            r.error = tr("Row %1 has a value that is not a finite number.").arg(i + 1);
            return r;
        }
    std::vector<double> dts(n - 1);
    for (std::size_t i = 1; i < n; ++i) {
        dts[i - 1] = t[i] - t[i - 1];
        if (!(dts[i - 1] > 0.0)) {
            r.error = tr("The time column must increase on every row (row %1 does not).").arg(i + 1);
            return r;
        }
    }
    const double ts = (t.back() - t.front()) / static_cast<double>(n - 1); // the mean period
    for (std::size_t i = 0; i < dts.size(); ++i)
        if (std::abs(dts[i] - ts) > 0.02 * ts) {
            r.error = tr("The samples are not equally spaced (row %1: %2 s instead of %3 s): resample the record at a "
                         "constant rate first.")
                          .arg(i + 2)
                          .arg(dts[i])
                          .arg(ts);
            return r;
        }
    if (!(params.cutoffHz >= 0.0) || !std::isfinite(params.cutoffHz)) {
        r.error = tr("The filter cut-off must be a positive frequency in Hz (or 0 for no filter).");
        return r;
    }
    if (params.cutoffHz > 0.0 && params.cutoffHz >= 0.45 / ts) {
        r.error = tr("The filter cut-off %1 Hz is not below half the sampling rate (%2 Hz): lower it, or use 0 to skip "
                     "the filter.")
                      .arg(params.cutoffHz)
                      .arg(0.5 / ts);
        return r;
    }
    // The step: the input's largest departure from its first value.
    const double u0 = uRaw.front();
    double amplitude = 0.0;
    for (double v : uRaw)
        if (std::abs(v - u0) > std::abs(amplitude))
            amplitude = v - u0;
    const double uScale = std::max({std::abs(u0), std::abs(amplitude), 1e-300});
    if (std::abs(amplitude) <= 1e-9 * uScale) {
        r.error = tr("The input voltage is constant: the record has no step to identify from.");
        return r;
    }
    std::size_t stepIndex = 0;
    while (stepIndex < n && std::abs(uRaw[stepIndex] - u0) < 0.5 * std::abs(amplitude))
        ++stepIndex;
    if (n - stepIndex < static_cast<std::size_t>(std::max(params.minSamples / 2, 10))) {
        r.error = tr("The step comes too close to the end of the record (%1 samples after it): record the response "
                     "until the speed settles.")
                      .arg(n - stepIndex);
        return r;
    }
    double yMin = yRaw.front(), yMax = yRaw.front();
    for (double v : yRaw) {
        yMin = std::min(yMin, v);
        yMax = std::max(yMax, v);
    }
    if (yMax - yMin <= 1e-9 * std::max({std::abs(yMax), std::abs(yMin), 1e-300})) {
        r.error = tr("The measured speed is constant: the motor did not respond (check the wiring and the column order: "
                     "time, voltage, speed).");
        return r;
    }

    const std::vector<double> u = params.cutoffHz > 0.0 ? butterworthLowPass(uRaw, params.cutoffHz, ts) : uRaw;
    const std::vector<double> y = params.cutoffHz > 0.0 ? butterworthLowPass(yRaw, params.cutoffHz, ts) : yRaw;
    double y0 = 0.0;
    if (stepIndex > 0) {
        for (std::size_t i = 0; i < stepIndex; ++i)
            y0 += y[i];
        y0 /= static_cast<double>(stepIndex);
    } else {
        y0 = y.front();
    }
    std::vector<double> ud(n), yd(n);
    for (std::size_t i = 0; i < n; ++i) {
        ud[i] = u[i] - u0;
        yd[i] = y[i] - y0;
    }

    // ARX least squares: yd(k) = a yd(k-1) + b ud(k-1).
    Eigen::Matrix2d ata = Eigen::Matrix2d::Zero();
    Eigen::Vector2d atb = Eigen::Vector2d::Zero();
    for (std::size_t k = 1; k < n; ++k) {
        const Eigen::Vector2d phi(yd[k - 1], ud[k - 1]);
        ata += phi * phi.transpose();
        atb += phi * yd[k];
    }
    const Eigen::Vector2d theta = ata.ldlt().solve(atb);
    const double aArx = theta(0), bArx = theta(1);
    if (!(aArx > 0.0 && aArx < 1.0) || !std::isfinite(bArx)) {
        r.error = tr("The response does not look like a stable first-order step (ARX pole a = %1): check that the "
                     "record is a single voltage step with the speed settling afterwards.")
                      .arg(aArx);
        return r;
    }
    FirstOrderFit f;
    f.samplingTimeS = ts;
    f.arxGain = bArx / (1.0 - aArx);
    f.arxTimeConstantS = -ts / std::log(aArx);

    // Output-error refinement (Levenberg-Marquardt on K and a).
    double K = f.arxGain, a = aArx;
    Simulation sim = simulate(ud, K, a);
    double cost = sumSquares(sim.y, yd);
    double lambda = 1e-3;
    for (int it = 0; it < 60; ++it) {
        Eigen::Matrix2d jtj = Eigen::Matrix2d::Zero();
        Eigen::Vector2d jtr = Eigen::Vector2d::Zero();
        for (std::size_t k = 0; k < n; ++k) {
            const Eigen::Vector2d j(sim.dK[k], sim.dA[k]);
            jtj += j * j.transpose();
            jtr += j * (yd[k] - sim.y[k]);
        }
        bool improved = false;
        for (int tries = 0; tries < 10 && !improved; ++tries) {
            Eigen::Matrix2d m = jtj;
            m.diagonal() *= 1.0 + lambda;
            const Eigen::Vector2d step = m.ldlt().solve(jtr);
            const double kNew = K + step(0), aNew = a + step(1);
            if (aNew > 0.0 && aNew < 1.0 && std::isfinite(kNew)) {
                Simulation trial = simulate(ud, kNew, aNew);
                const double c = sumSquares(trial.y, yd);
                if (c < cost) {
                    const double rel = (cost - c) / std::max(cost, 1e-300);
                    K = kNew;
                    a = aNew;
                    cost = c;
                    sim = std::move(trial);
                    lambda = std::max(lambda / 10.0, 1e-9);
                    improved = true;
                    if (rel < 1e-12)
                        it = 1000;
                    break;
                }
            }
            lambda *= 10.0;
        }
        if (!improved)
            break;
    }
    f.gain = K;
    f.arxA = a;
    f.arxB = (1.0 - a) * K;
    f.timeConstantS = -ts / std::log(a);
    f.stepTimeS = t[stepIndex];
    f.stepAmplitudeV = amplitude;
    f.restInputV = u0;
    f.restOutput = y0;
    f.t = t;
    f.measured = y;
    f.model.resize(n);
    f.residuals.resize(n);
    double mean = 0.0;
    for (double v : y)
        mean += v;
    mean /= static_cast<double>(n);
    double num = 0.0, den = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        f.model[i] = sim.y[i] + y0;
        f.residuals[i] = y[i] - f.model[i];
        num += f.residuals[i] * f.residuals[i];
        den += (y[i] - mean) * (y[i] - mean);
    }
    f.nrmsePercent = 100.0 * std::sqrt(num / den);
    f.fitPercent = 100.0 - f.nrmsePercent;
    const double after = t.back() - t[stepIndex];
    if (f.timeConstantS * 3.0 > after)
        f.warnings.push_back(tr("The record ends %1 s after the step, less than 3 time constants (T = %2 s): the gain "
                                "is extrapolated; record longer.")
                                 .arg(after)
                                 .arg(f.timeConstantS));
    if (f.timeConstantS < 3.0 * ts)
        f.warnings.push_back(tr("The time constant (%1 s) is close to the sampling period (%2 s): sample faster.")
                                 .arg(f.timeConstantS)
                                 .arg(ts));
    if (params.cutoffHz > 0.0 && 1.0 / (2.0 * std::numbers::pi * f.timeConstantS) > 0.3 * params.cutoffHz)
        f.warnings.push_back(tr("The motor's bandwidth is close to the filter cut-off (%1 Hz): raise the cut-off.").arg(params.cutoffHz));
    if (f.nrmsePercent > PoorFitNrmsePercent)
        f.warnings.push_back(tr("The fit is poor (NRMSE %1 %): the motor may not be first order, or the record is noisy.")
                                 .arg(f.nrmsePercent, 0, 'f', 1));
    r.fit = std::move(f);
    return r;
}

} // namespace rehab::wheelchair
