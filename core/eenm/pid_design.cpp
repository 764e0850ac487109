// SPDX-License-Identifier: GPL-3.0-or-later
// PID design for the muscle model: the thesis's z-plane pole-zero cancellation and analog pole placement.
#include "core/eenm/pid_design.h"

#include "core/control/digital_loop.h"
#include "core/control/discretize.h"
#include "core/control/eigenvalues.h"
#include "core/control/state_space.h"

#include <QCoreApplication>

#include <cmath>
#include <limits>
#include <numbers>

namespace rehab::eenm {

using control::Polynomial;
using control::TransferFunction;

namespace {
QString tr(const char *text)
{
    return QCoreApplication::translate("rehab::eenm", text);
}

constexpr double MinSamplesPerSettling = 10.0;

void checkSigns(PidDesign &d)
{
    const auto &g = d.gains;
    d.gainsNonNegative = g.kp >= 0.0 && g.ki >= 0.0 && g.kd >= 0.0;
    if (!d.gainsNonNegative) {
        d.warnings.push_back({QStringLiteral("negative-gain"),
                              tr("A gain came out negative (Kp %1, Ki %2, Kd %3): this patient's muscle responds "
                                 "faster than the settling time asked for, and pole placement cannot slow it down "
                                 "with positive gains. Ask for a shorter settling time or use "
                                 "the z-plane method.")
                                  .arg(g.kp, 0, 'g', 5)
                                  .arg(g.ki, 0, 'g', 5)
                                  .arg(g.kd, 0, 'g', 5),
                              Severity::Danger});
    }
}

/// Eigenvalues of the closed-loop state matrix: better conditioned than the roots of 1 + Gc Gp at small Ts.
std::vector<std::complex<double>> digitalLoopPoles(const PidDesign &d)
{
    const auto plant = control::realize(d.plantDiscrete);
    const auto pid = control::realize(d.controller);
    if (!plant || !pid)
        return d.controller.series(d.plantDiscrete).unityFeedback().den.roots();
    const int n = plant->order(), m = pid->order();
    Eigen::MatrixXd a(n + m, n + m);
    // x+ = A x + B (Cc xc - Dc C x), xc+ = Ac xc - Bc C x  (e = -y for the poles)
    a.topLeftCorner(n, n) = plant->a - pid->d * plant->b * plant->c;
    a.topRightCorner(n, m) = plant->b * pid->c;
    a.bottomLeftCorner(m, n) = -pid->b * plant->c;
    a.bottomRightCorner(m, m) = pid->a;
    return control::eigenvalues(a);
}

DesignResult designZPlane(const Patient &patient, const DesignSpec &spec)
{
    PidDesign d;
    d.method = DesignMethod::ZPlane;
    d.plant = plantTransferFunction(patient);
    const auto gz = control::c2dZoh(d.plant, spec.samplingTimeS);
    if (!gz)
        return {std::nullopt, tr("The plant could not be discretized at Ts = %1 s.").arg(spec.samplingTimeS)};
    d.plantDiscrete = gz->normalized();
    const double ts = spec.samplingTimeS;
    const double a1 = d.plantDiscrete.den.coefficient(1);
    const double a0 = d.plantDiscrete.den.coefficient(0);

    d.damping = spec.psi;
    d.naturalFrequency = 4.6 / (spec.settlingTimeS * spec.psi);
    const double r = std::exp(-d.naturalFrequency * spec.psi * ts);
    d.targetPole = r;
    // 1 + K Np(r) / (r (r - 1)) = 0 puts a closed-loop pole at r once the PID zeros cancel the plant poles.
    const double np = d.plantDiscrete.num.evaluate(r);
    if (np == 0.0 || !std::isfinite(np))
        return {std::nullopt, tr("The discretized plant has a zero at the target pole; change Ts or the settling time.")};
    const double k = -r * (r - 1.0) / np;
    d.loopGainK = k;
    const double kd = k * a0 * ts;
    const double kp = -k * a1 - 2.0 * kd / ts;
    const double ki = (k - kp - kd / ts) / ts;
    d.gains = {kp, ki, kd};
    d.controller = TransferFunction::discrete(Polynomial::fromDescending({k, k * a1, k * a0}),
                                              Polynomial::fromDescending({1.0, -1.0, 0.0}), ts);
    // The reduced loop (plant poles cancelled): z (z - 1) + K Np(z).
    const Polynomial reduced = Polynomial::fromDescending({1.0, -1.0, 0.0}) + d.plantDiscrete.num * k;
    d.closedLoopPoles = reduced.roots();
    for (const auto &p : d.plantDiscrete.poles())
        d.closedLoopPoles.push_back(p);
    fillTimeConstants(d);
    checkSigns(d);
    return {d, {}};
}

DesignResult designAnalog(const Patient &patient, const DesignSpec &spec)
{
    PidDesign d;
    d.method = DesignMethod::AnalogPolePlacement;
    d.plant = plantTransferFunction(patient);
    const auto gz = control::c2dZoh(d.plant, spec.samplingTimeS);
    if (!gz)
        return {std::nullopt, tr("The plant could not be discretized at Ts = %1 s.").arg(spec.samplingTimeS)};
    d.plantDiscrete = gz->normalized();

    // Damping from the overshoot (thesis eq. 3.9), frequency from the 2 % settling time (eq. 3.10).
    double xi = 1.0;
    if (spec.overshootPct > 0.0) {
        const double l = std::log(spec.overshootPct / 100.0);
        xi = -l / std::sqrt(std::numbers::pi * std::numbers::pi + l * l);
    }
    const double w = 4.0 / (xi * spec.settlingTimeS);
    d.damping = xi;
    d.naturalFrequency = w;
    const double b = patient.beta * patient.wnRadS * patient.wnRadS;
    const double a1 = 2.0 * patient.xi * patient.wnRadS;
    const double a0 = patient.wnRadS * patient.wnRadS;
    const double alpha = spec.alpha;
    // (s + alpha w)(s^2 + 2 xi w s + w^2) = s^3 + (a1 + b Kd) s^2 + (a0 + b Kp) s + b Ki
    const double kp = (w * w * (1.0 + 2.0 * xi * alpha) - a0) / b;
    const double ki = alpha * w * w * w / b;
    const double kd = (w * (alpha + 2.0 * xi) - a1) / b;
    d.gains = {kp, ki, kd};
    d.controller = control::digitalPid(d.gains, spec.samplingTimeS);
    d.closedLoopPoles = digitalLoopPoles(d);
    fillTimeConstants(d);
    checkSigns(d);
    return {d, {}};
}
} // namespace

QString designMethodKey(DesignMethod m)
{
    return m == DesignMethod::ZPlane ? QStringLiteral("zplane") : QStringLiteral("analog");
}

std::optional<DesignMethod> designMethodFromKey(const QString &key)
{
    if (key == QLatin1String("zplane"))
        return DesignMethod::ZPlane;
    if (key == QLatin1String("analog"))
        return DesignMethod::AnalogPolePlacement;
    return std::nullopt;
}

std::optional<QString> validateDesignSpec(const DesignSpec &s)
{
    if (!std::isfinite(s.samplingTimeS) || s.samplingTimeS <= 0.0 || s.samplingTimeS > 10.0)
        return tr("Ts must be a sampling time above 0 and at most 10 s (got %1).").arg(s.samplingTimeS);
    if (!std::isfinite(s.settlingTimeS) || s.settlingTimeS <= 0.0 || s.settlingTimeS > 1e4)
        return tr("The settling time must be above 0 and at most 10000 s (got %1).").arg(s.settlingTimeS);
    if (s.settlingTimeS < MinSamplesPerSettling * s.samplingTimeS)
        return tr("The settling time %1 s is shorter than %2 samples of Ts = %3 s; ask for at least %4 s or a "
                  "shorter Ts.")
            .arg(s.settlingTimeS)
            .arg(MinSamplesPerSettling)
            .arg(s.samplingTimeS)
            .arg(MinSamplesPerSettling * s.samplingTimeS);
    if (!std::isfinite(s.psi) || s.psi <= 0.0 || s.psi > 10.0)
        return tr("psi must be above 0 and at most 10 (got %1).").arg(s.psi);
    if (!std::isfinite(s.overshootPct) || s.overshootPct < 0.0 || s.overshootPct >= 100.0)
        return tr("The overshoot must be at least 0 % and below 100 % (got %1).").arg(s.overshootPct);
    if (!std::isfinite(s.alpha) || s.alpha <= 0.0 || s.alpha > 1000.0)
        return tr("alpha must be above 0 and at most 1000 (got %1).").arg(s.alpha);
    return std::nullopt;
}

DesignResult designPid(const Patient &patient, const DesignSpec &spec)
{
    if (auto e = validatePatient(patient))
        return {std::nullopt, *e};
    if (auto e = validateDesignSpec(spec))
        return {std::nullopt, *e};
    return spec.method == DesignMethod::ZPlane ? designZPlane(patient, spec) : designAnalog(patient, spec);
}

void fillTimeConstants(PidDesign &d)
{
    const double nan = std::numeric_limits<double>::quiet_NaN();
    d.tiS = d.gains.ki != 0.0 ? d.gains.kp / d.gains.ki : nan;
    d.tdS = d.gains.kp != 0.0 ? d.gains.kd / d.gains.kp : nan;
}


} // namespace rehab::eenm
