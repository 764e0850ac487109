// SPDX-License-Identifier: GPL-3.0-or-later
// The recruitment curve (threshold, saturation, plateau force) from an isometric recording of a pulse-width ramp.
#include "core/eenm/recruitment_identification.h"

#include "core/eenm/patient_identification.h"

#include <QCoreApplication>
#include <QLocale>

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
constexpr int MaxIterations = 200;
/// The plateau must be held for this share of the recording (and at least MinPlateauSamples) to be identified.
constexpr double MinPlateauShare = 0.05;
constexpr std::size_t MinPlateauSamples = 10;

double activationOf(const RecruitmentFit &f, double pw)
{
    if (pw <= f.thresholdUs)
        return 0.0;
    if (pw >= f.saturationUs)
        return 1.0;
    return (pw - f.thresholdUs) / (f.saturationUs - f.thresholdUs);
}

double sumSquares(const std::vector<double> &a, const std::vector<double> &b)
{
    double s = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i)
        s += (a[i] - b[i]) * (a[i] - b[i]);
    return s;
}

RecruitmentFit fromVector(const Eigen::Vector3d &p)
{
    return {p[0], p[1], p[2]};
}

QString number(double v)
{
    QLocale loc; // the user's language: a decimal comma in pt_BR
    loc.setNumberOptions(QLocale::OmitGroupSeparator);
    return loc.toString(v, 'g', 4);
}
} // namespace

std::vector<double> simulateRecruitment(const RecruitmentFit &fit, const Patient &dynamics,
                                        const std::vector<double> &pulseWidthUs, double periodS)
{
    Patient unit = dynamics;
    unit.beta = 1.0; // H(s) of unit static gain
    std::vector<double> a(pulseWidthUs.size());
    for (std::size_t i = 0; i < a.size(); ++i)
        a[i] = activationOf(fit, pulseWidthUs[i]);
    std::vector<double> y = simulatePatientResponse(unit, a, periodS);
    for (double &v : y)
        v *= fit.maxForceN;
    return y;
}

RecruitmentIdentification identifyRecruitment(const RecruitmentRecording &r, const Patient &dynamics)
{
    RecruitmentIdentification out;
    const std::size_t n = r.timeS.size();
    if (r.pulseWidthUs.size() != n || r.force.size() != n) {
        out.error = tr("The recording's columns have different lengths.");
        return out;
    }
    if (n < MinSamples) {
        out.error = tr("The recording has %1 samples; at least %2 are needed to fit the recruitment curve.").arg(n).arg(MinSamples);
        return out;
    }
    if (auto e = validatePatient(dynamics)) {
        out.error = *e;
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
    for (std::size_t i = 0; i < n; ++i)
        if (!std::isfinite(r.pulseWidthUs[i]) || r.pulseWidthUs[i] < 0.0 || !std::isfinite(r.force[i])) {
            out.error = tr("Row %1 has a negative or non-numeric pulse width or force.").arg(i + 1);
            return out;
        }

    // the noise: robust spread of the sample-to-sample differences (steps of a staircase are outliers there)
    std::vector<double> diffs(n - 1);
    for (std::size_t i = 1; i < n; ++i)
        diffs[i - 1] = std::abs(r.force[i] - r.force[i - 1]);
    std::nth_element(diffs.begin(), diffs.begin() + diffs.size() / 2, diffs.end());
    out.noiseN = 1.4826 * diffs[diffs.size() / 2] / std::sqrt(2.0);

    // a moving average to read the guess off
    const std::size_t w = std::max<std::size_t>(1, n / 100);
    std::vector<double> smooth(n);
    double acc = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        acc += r.force[i];
        if (i >= w)
            acc -= r.force[i - w];
        smooth[i] = acc / static_cast<double>(std::min(i + 1, w));
    }
    const double base = *std::min_element(smooth.begin(), smooth.end());
    const double peak = *std::max_element(smooth.begin(), smooth.end());
    const double maxPw = *std::max_element(r.pulseWidthUs.begin(), r.pulseWidthUs.end());
    const double minPw = *std::min_element(r.pulseWidthUs.begin(), r.pulseWidthUs.end());
    if (peak - base <= 5.0 * out.noiseN || peak <= 0.0) {
        out.error = tr("The force never rises above the noise (at most %1 N, noise %2 N): the pulse width never reached "
                       "the recruitment threshold. The largest pulse width was %3 us; record up to a larger one, "
                       "within the patient's limits.")
                        .arg(number(peak), number(out.noiseN), number(maxPw));
        return out;
    }
    std::size_t i10 = n, i90 = n;
    for (std::size_t i = 0; i < n; ++i) {
        if (i10 == n && smooth[i] >= 0.1 * peak)
            i10 = i;
        if (i90 == n && smooth[i] >= 0.9 * peak)
            i90 = i;
    }
    const double pw10 = r.pulseWidthUs[i10], pw90 = r.pulseWidthUs[std::max(i90, i10)];
    const double span = std::max(pw90 - pw10, 0.05 * std::max(maxPw, 1.0));
    out.initialGuess = {std::max(0.0, pw10 - span / 8.0), pw10 + span * 9.0 / 8.0, peak};

    Eigen::Vector3d p(out.initialGuess.thresholdUs, out.initialGuess.saturationUs, out.initialGuess.maxForceN);
    auto feasible = [](Eigen::Vector3d q) {
        q[0] = std::max(0.0, q[0]);
        q[1] = std::max(q[1], q[0] + 1e-3);
        return q;
    };
    std::vector<double> model = simulateRecruitment(fromVector(p), dynamics, r.pulseWidthUs, period);
    double cost = sumSquares(r.force, model);
    double lambda = 1e-3;
    Eigen::MatrixXd jac(n, 3);
    Eigen::VectorXd res(n);
    for (out.iterations = 0; out.iterations < MaxIterations; ++out.iterations) {
        for (int j = 0; j < 3; ++j) {
            const double h = 1e-4 * std::max(1.0, std::abs(p[j]));
            Eigen::Vector3d qp = p, qm = p;
            qp[j] += h;
            qm[j] -= h;
            const auto yp = simulateRecruitment(fromVector(feasible(qp)), dynamics, r.pulseWidthUs, period);
            const auto ym = simulateRecruitment(fromVector(feasible(qm)), dynamics, r.pulseWidthUs, period);
            for (std::size_t i = 0; i < n; ++i)
                jac(static_cast<Eigen::Index>(i), j) = (yp[i] - ym[i]) / (2.0 * h);
        }
        for (std::size_t i = 0; i < n; ++i)
            res[static_cast<Eigen::Index>(i)] = r.force[i] - model[i];
        const Eigen::Matrix3d jtj = jac.transpose() * jac;
        const Eigen::Vector3d jtr = jac.transpose() * res;
        bool improved = false;
        for (int tries = 0; tries < 12 && !improved; ++tries) {
            Eigen::Matrix3d m = jtj;
            m.diagonal() *= 1.0 + lambda;
            m.diagonal().array() += 1e-12;
            const Eigen::Vector3d step = m.ldlt().solve(jtr);
            const Eigen::Vector3d cand = feasible(p + step);
            const auto y = simulateRecruitment(fromVector(cand), dynamics, r.pulseWidthUs, period);
            const double c = sumSquares(r.force, y);
            if (std::isfinite(c) && c < cost) {
                const bool converged = (cost - c) < 1e-10 * cost || step.norm() < 1e-9 * (p.norm() + 1.0);
                p = cand;
                model = y;
                cost = c;
                lambda = std::max(1e-9, lambda / 10);
                improved = true;
                if (converged)
                    tries = 100;
            } else {
                lambda *= 10;
            }
        }
        if (!improved)
            break;
    }

    const RecruitmentFit fit = fromVector(p);
    const double mean = std::accumulate(r.force.begin(), r.force.end(), 0.0) / static_cast<double>(n);
    double var = 0.0;
    for (double f : r.force)
        var += (f - mean) * (f - mean);
    out.nrmsePct = var > 0.0 ? 100.0 * std::sqrt(cost / var) : 0.0;
    out.model = model;
    out.residuals.resize(n);
    for (std::size_t i = 0; i < n; ++i)
        out.residuals[i] = r.force[i] - model[i];

    if (fit.thresholdUs <= minPw) {
        out.error = tr("The recording starts above the recruitment threshold: the muscle already gives force at the "
                       "smallest pulse width, %1 us, so the threshold cannot be placed. Start the ramp from a pulse "
                       "width that gives no force.")
                        .arg(number(minPw));
        return out;
    }
    const auto plateau = static_cast<std::size_t>(
        std::count_if(r.pulseWidthUs.begin(), r.pulseWidthUs.end(), [&](double pw) { return pw >= fit.saturationUs; }));
    if (fit.saturationUs >= maxPw || plateau < std::max(MinPlateauSamples, static_cast<std::size_t>(MinPlateauShare * double(n)))) {
        out.error = tr("The force never reaches its plateau: it still grows at the largest pulse width, %1 us (the fit "
                       "would put saturation at %2 us). Continue the ramp to a larger pulse width, within the "
                       "patient's limits, and hold it.")
                        .arg(number(maxPw), number(fit.saturationUs));
        return out;
    }
    out.fit = fit;
    return out;
}

} // namespace rehab::eenm
