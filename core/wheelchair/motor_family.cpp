// SPDX-License-Identifier: GPL-3.0-or-later
// One speed loop over a family of motors (K and T varied, grid or seeded Monte Carlo): envelope, worst case, unstable.
#include "core/wheelchair/motor_family.h"

#include "core/control/digital_loop.h"
#include "core/control/discretize.h"
#include "core/control/jury.h"

#include <QCoreApplication>

#include <algorithm>
#include <cmath>
#include <limits>

namespace rehab::wheelchair {

namespace {
QString tr(const char *text)
{
    return QCoreApplication::translate("rehab::wheelchair", text);
}

constexpr double Nan = std::numeric_limits<double>::quiet_NaN();
} // namespace

bool motorLoopStable(const MotorModel &motor, const MotorLoopSetup &loop)
{
    const double ts = loop.samplingTimeS;
    if (control::computationDelayProblem(loop.computationDelayS, ts))
        return false;
    const auto plant = control::c2dZohDelayed(motor.transferFunction(), ts, loop.computationDelayS);
    if (!plant)
        return false;
    // the controller the gains make, without common factors: digitalPid with Ki = Kd = 0 keeps its integrator pole at
    // z = 1 cancelled by a zero, and the characteristic polynomial would have a root on the circle
    const control::PidGains g = loop.effectiveGains();
    control::TransferFunction c = control::digitalPid(g, ts);
    if (g.ki == 0.0 && g.kd == 0.0)
        c = control::TransferFunction::discrete(control::Polynomial::fromAscending({g.kp}),
                                                control::Polynomial::fromAscending({1.0}), ts);
    else if (g.kd == 0.0) // Kp + Ki Ts z/(z - 1)
        c = control::TransferFunction::discrete(control::Polynomial::fromDescending({g.kp + g.ki * ts, -g.kp}),
                                                control::Polynomial::fromDescending({1.0, -1.0}), ts);
    const control::TransferFunction open = c.series(*plant);
    return control::isSchurStable(open.den + open.num); // 1 + N/D = 0
}

MotorFamilyResult runMotorFamily(const MotorFamilySpec &spec, const std::atomic<bool> *cancel)
{
    MotorFamilyResult r;
    for (const double pct : {spec.gainSpreadPct, spec.timeConstantSpreadPct})
        if (!(pct >= 0.0 && pct < 100.0)) {
            r.error = tr("The spreads of the motor gain K and the time constant T must be from 0 to less than 100 %.");
            return r;
        }
    const std::size_t size = spec.sampling == control::FamilySampling::Grid
                                 ? static_cast<std::size_t>(std::pow(std::max(1, spec.gridPoints), 2)) + 1
                                 : static_cast<std::size_t>(std::max(0, spec.samples));
    if (size == 0 || size > MaxMotorFamilySize) {
        r.error = tr("The family must have between 1 and %1 motors (asked for %2).").arg(MaxMotorFamilySize).arg(size);
        return r;
    }
    // the nominal first: its step is the one the view shows, so the envelope always holds it
    const MotorModel &m0 = spec.nominal;
    std::vector<MotorModel> motors{m0};
    const double k = spec.gainSpreadPct / 100.0, t = spec.timeConstantSpreadPct / 100.0;
    for (const std::vector<double> &v : control::sampleParameterFamily(
             {{m0.gainRadSPerV * (1 - k), m0.gainRadSPerV * (1 + k)},
              {m0.timeConstantS * (1 - t), m0.timeConstantS * (1 + t)}},
             spec.sampling, spec.gridPoints, spec.sampling == control::FamilySampling::Grid ? 0 : int(size) - 1,
             spec.seed))
        motors.push_back({v[0], v[1]});

    r.members.reserve(motors.size());
    control::LoopEnvelope &env = r.envelope;
    double worstOvershoot = -std::numeric_limits<double>::infinity();
    double worstSettling = -std::numeric_limits<double>::infinity();
    bool worstIsUnsettled = false;
    for (std::size_t i = 0; i < motors.size(); ++i) {
        if (cancel && i % MotorFamilyCancelChunk == 0 && cancel->load(std::memory_order_relaxed)) {
            r = MotorFamilyResult{};
            r.error = tr("Cancelled.");
            return r;
        }
        const MotorStepResult step = simulateMotorStep(motors[i], spec.loop, spec.step);
        if (!step.error.isEmpty()) {
            r = MotorFamilyResult{};
            r.error = step.error;
            return r;
        }
        MotorFamilyMember m;
        m.motor = motors[i];
        m.metrics = step.metrics;
        m.saturatedS = step.saturatedS;
        m.diverged = step.diverged;
        m.stable = !step.diverged && motorLoopStable(motors[i], spec.loop);
        if (!m.stable) {
            ++r.unstable;
            r.members.push_back(m);
            continue;
        }
        // the envelope of the stable members, sample by sample (a stable member runs the whole record)
        if (env.t.empty()) {
            env.t = step.t;
            env.yMin = env.yMax = step.speedRadS;
            env.uMin = env.uMax = step.voltageV;
        } else {
            for (std::size_t s = 0; s < env.t.size() && s < step.t.size(); ++s) {
                env.yMin[s] = std::min(env.yMin[s], step.speedRadS[s]);
                env.yMax[s] = std::max(env.yMax[s], step.speedRadS[s]);
                env.uMin[s] = std::min(env.uMin[s], step.voltageV[s]);
                env.uMax[s] = std::max(env.uMax[s], step.voltageV[s]);
            }
        }
        if (!m.metrics.settled) {
            ++r.unsettled;
            if (!worstIsUnsettled)
                r.worstSettling = i;
            worstIsUnsettled = true;
        } else if (!worstIsUnsettled && m.metrics.settlingTimeS > worstSettling) {
            worstSettling = m.metrics.settlingTimeS;
            r.worstSettling = i;
        }
        if (std::isfinite(m.metrics.overshootPct) && m.metrics.overshootPct > worstOvershoot) {
            worstOvershoot = m.metrics.overshootPct;
            r.worstOvershoot = i;
        }
        r.members.push_back(m);
    }
    // the longest settling time among the members that settled, also when an unsettled one is the worst
    r.worstSettlingS = Nan;
    for (const MotorFamilyMember &m : r.members)
        if (m.stable && m.metrics.settled && !(m.metrics.settlingTimeS <= r.worstSettlingS))
            r.worstSettlingS = m.metrics.settlingTimeS;
    r.worstOvershootPct = r.worstOvershoot ? worstOvershoot : Nan;
    return r;
}

} // namespace rehab::wheelchair
