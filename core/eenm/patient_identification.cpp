// SPDX-License-Identifier: GPL-3.0-or-later
// Patient identification: beta, xi and wn of the 2nd-order muscle model from a recorded stimulation step.
#include "core/eenm/patient_identification.h"

#include "core/control/discretize.h"

#include <QCoreApplication>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace rehab::eenm {

namespace {
QString tr(const char *text)
{
    return QCoreApplication::translate("rehab::eenm", text);
}

constexpr std::size_t MinSamples = 50;
constexpr int MaxIterations = 100;

double sumSquares(const std::vector<double> &a, const std::vector<double> &b)
{
    double s = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i)
        s += (a[i] - b[i]) * (a[i] - b[i]);
    return s;
}

Patient fromLog(const Eigen::Vector3d &q)
{
    Patient p;
    p.beta = std::exp(q(0));
    p.xi = std::exp(q(1));
    p.wnRadS = std::exp(q(2));
    return p;
}

/// Initial guess from the step: beta from the final values, xi from the overshoot, wn from the peak time
/// (underdamped) or the 10-90 % rise time (no overshoot: taken as critically damped, rise = 3.36 / wn).
Patient initialGuess(const ForceRecording &r, std::size_t stepIndex)
{
    const std::size_t n = r.force.size();
    const std::size_t tail = std::max<std::size_t>(1, n / 10);
    const auto meanOf = [](const std::vector<double> &v, std::size_t from, std::size_t to) {
        return std::accumulate(v.begin() + static_cast<long>(from), v.begin() + static_cast<long>(to), 0.0)
               / static_cast<double>(to - from);
    };
    const double f0 = stepIndex > 0 ? meanOf(r.force, 0, stepIndex) : r.force.front();
    const double u0 = stepIndex > 0 ? meanOf(r.stimulus, 0, stepIndex) : 0.0;
    const double ff = meanOf(r.force, n - tail, n);
    const double uf = meanOf(r.stimulus, n - tail, n);
    Patient p;
    p.beta = std::max(1e-6, std::abs((ff - f0) / (uf - u0)));
    const double span = ff - f0;
    const double t0 = r.timeS[stepIndex];
    std::size_t peak = stepIndex;
    for (std::size_t i = stepIndex; i < n; ++i)
        if ((r.force[i] - f0) * (span > 0 ? 1 : -1) > (r.force[peak] - f0) * (span > 0 ? 1 : -1))
            peak = i;
    const double overshoot = (r.force[peak] - ff) / span;
    if (overshoot > 0.02) {
        const double l = std::log(overshoot);
        p.xi = std::clamp(-l / std::sqrt(M_PI * M_PI + l * l), 0.05, 0.95);
        const double tp = std::max(r.timeS[peak] - t0, r.timeS[1] - r.timeS[0]);
        p.wnRadS = M_PI / (tp * std::sqrt(1 - p.xi * p.xi));
    } else {
        double t10 = NAN, t90 = NAN;
        for (std::size_t i = stepIndex; i < n; ++i) {
            const double frac = (r.force[i] - f0) / span;
            if (std::isnan(t10) && frac >= 0.1)
                t10 = r.timeS[i];
            if (std::isnan(t90) && frac >= 0.9) {
                t90 = r.timeS[i];
                break;
            }
        }
        p.xi = 1.0;
        const double rise = std::isfinite(t90 - t10) && t90 > t10 ? t90 - t10 : (r.timeS.back() - t0) / 4;
        p.wnRadS = 3.36 / rise;
    }
    return p;
}
} // namespace

std::vector<double> simulatePatientResponse(const Patient &p, const std::vector<double> &stimulus, double periodS)
{
    const auto ss = control::realize(plantTransferFunction(p));
    const control::StateSpace d = control::c2dZoh(*ss, periodS);
    std::vector<double> y(stimulus.size());
    Eigen::Vector2d x = Eigen::Vector2d::Zero();
    const Eigen::Matrix2d a = d.a;
    const Eigen::Vector2d b = d.b;
    const Eigen::RowVector2d c = d.c;
    for (std::size_t k = 0; k < stimulus.size(); ++k) {
        y[k] = c * x;
        x = a * x + b * stimulus[k];
    }
    return y;
}

IdentificationResult identifyPatient(const ForceRecording &r)
{
    IdentificationResult out;
    const std::size_t n = r.timeS.size();
    if (n != r.stimulus.size() || n != r.force.size()) {
        out.error = tr("The recording's columns have different lengths.");
        return out;
    }
    if (n < MinSamples) {
        out.error = tr("The recording has %1 samples; at least %2 are needed to fit the muscle model.").arg(n).arg(MinSamples);
        return out;
    }
    const double period = (r.timeS.back() - r.timeS.front()) / static_cast<double>(n - 1);
    for (std::size_t i = 1; i < n; ++i) {
        const double dt = r.timeS[i] - r.timeS[i - 1];
        if (!(dt > 0.0) || std::abs(dt - period) > 0.01 * period) {
            out.error = tr("The time column must increase in equal steps (row %1 breaks it); resample the recording.").arg(i + 1);
            return out;
        }
    }
    const auto [uLo, uHi] = std::minmax_element(r.stimulus.begin(), r.stimulus.end());
    if (!(*uHi - *uLo > 0.0)) {
        out.error = tr("The stimulus never changes: there is no step to identify the muscle from.");
        return out;
    }
    // The step: the first sample where the stimulus has moved half-way to its final value.
    const double uStart = r.stimulus.front();
    const double uEnd = r.stimulus.back();
    if (std::abs(uEnd - uStart) < 0.5 * (*uHi - *uLo)) {
        out.error = tr("The stimulus does not end away from where it started: record one step, held to the end.");
        return out;
    }
    std::size_t stepIndex = 0;
    while (stepIndex < n && std::abs(r.stimulus[stepIndex] - uStart) < 0.5 * std::abs(uEnd - uStart))
        ++stepIndex;
    if (n - stepIndex < MinSamples) {
        out.error = tr("The step comes too late in the recording: keep recording at least %1 samples after it.").arg(MinSamples);
        return out;
    }
    const double meanF = std::accumulate(r.force.begin(), r.force.end(), 0.0) / static_cast<double>(n);
    double varF = 0.0;
    for (double f : r.force)
        varF += (f - meanF) * (f - meanF);
    if (!(varF > 0.0)) {
        out.error = tr("The force is constant: the muscle did not respond, check the sensor and the electrodes.");
        return out;
    }

    out.initialGuess = initialGuess(r, stepIndex);
    Eigen::Vector3d q(std::log(out.initialGuess.beta), std::log(out.initialGuess.xi), std::log(out.initialGuess.wnRadS));
    std::vector<double> model = simulatePatientResponse(fromLog(q), r.stimulus, period);
    double cost = sumSquares(model, r.force);
    double lambda = 1e-3;
    for (out.iterations = 0; out.iterations < MaxIterations; ++out.iterations) {
        // Jacobian by central differences in the log-parameters.
        Eigen::MatrixXd jac(static_cast<Eigen::Index>(n), 3);
        for (int j = 0; j < 3; ++j) {
            const double h = 1e-6;
            Eigen::Vector3d qp = q, qm = q;
            qp(j) += h;
            qm(j) -= h;
            const auto yp = simulatePatientResponse(fromLog(qp), r.stimulus, period);
            const auto ym = simulatePatientResponse(fromLog(qm), r.stimulus, period);
            for (std::size_t i = 0; i < n; ++i)
                jac(static_cast<Eigen::Index>(i), j) = (yp[i] - ym[i]) / (2 * h);
        }
        Eigen::VectorXd res(static_cast<Eigen::Index>(n));
        for (std::size_t i = 0; i < n; ++i)
            res(static_cast<Eigen::Index>(i)) = r.force[i] - model[i];
        const Eigen::Matrix3d jtj = jac.transpose() * jac;
        const Eigen::Vector3d jtr = jac.transpose() * res;
        bool improved = false;
        for (int tries = 0; tries < 20 && !improved; ++tries) {
            Eigen::Matrix3d m = jtj;
            m.diagonal() *= 1.0 + lambda;
            const Eigen::Vector3d step = m.ldlt().solve(jtr);
            const Eigen::Vector3d candidate = q + step.cwiseMax(-1.0).cwiseMin(1.0);
            const Patient cp = fromLog(candidate);
            if (validatePatient(cp)) {
                lambda *= 10;
                continue;
            }
            const auto y = simulatePatientResponse(cp, r.stimulus, period);
            const double c = sumSquares(y, r.force);
            if (c < cost) {
                const double gain = (cost - c) / cost;
                q = candidate;
                model = y;
                cost = c;
                lambda = std::max(1e-9, lambda / 10);
                improved = true;
                if (gain < 1e-12)
                    out.iterations = MaxIterations; // converged
            } else {
                lambda *= 10;
            }
        }
        if (!improved)
            break;
    }
    Patient fitted = fromLog(q);
    if (auto e = validatePatient(fitted)) {
        out.error = tr("The fit left the model's valid range (%1): the recording does not look like a muscle's step "
                       "response.")
                        .arg(*e);
        return out;
    }
    out.model = model;
    out.residuals.resize(n);
    for (std::size_t i = 0; i < n; ++i)
        out.residuals[i] = r.force[i] - model[i];
    out.nrmsePct = 100.0 * std::sqrt(cost / varF);
    out.fitPct = 100.0 - out.nrmsePct;
    fitted.id = QStringLiteral("identified");
    out.patient = fitted;
    return out;
}

} // namespace rehab::eenm
