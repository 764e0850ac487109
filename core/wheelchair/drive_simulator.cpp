// SPDX-License-Identifier: GPL-3.0-or-later
// The drive simulation: commands -> (V, W) -> wheel references -> digital PI/PID per motor with PWM limits -> motors -> trajectory.
#include "core/wheelchair/drive_simulator.h"

#include "core/control/stability_region.h"
#include "core/wheelchair/motor_loop.h"

#include <QCoreApplication>
#include <QLocale>

#include <algorithm>
#include <cmath>

namespace rehab::wheelchair {

namespace {
QString tr(const char *text)
{
    return QCoreApplication::translate("rehab::wheelchair", text);
}

double rampTowards(double current, double target, double maxStep)
{
    return current + std::clamp(target - current, -maxStep, maxStep);
}

/// The faster drive wheel's ground speed [m/s].
double rimSpeedMS(const ChairGeometry &g, const WheelSpeeds &w)
{
    return std::max(std::abs(w.leftRadS), std::abs(w.rightRadS)) * g.wheelRadiusM;
}

} // namespace

double rampSpeed(double current, double target, double accelStep, double decelStep)
{
    const bool shrinking = current != 0.0 && (current > 0.0) != (target > current);
    return rampTowards(current, target, shrinking ? decelStep : accelStep);
}

control::PidGains defaultSpeedGains(const MotorModel &m, double ts, double settlingTimeS)
{
    control::FirstOrderDesignSpec spec;
    spec.controller = control::ControllerKind::PI;
    spec.settlingTimeS = settlingTimeS;
    spec.damping = 1.0;
    spec.samplingTimeS = ts;
    const auto r = control::designFirstOrderPid(m.gainRadSPerV, m.timeConstantS, spec);
    return r.design ? r.design->gains : control::PidGains{};
}

std::optional<QString> validateDriveSimParams(const DriveSimParams &p)
{
    if (auto e = validateChairParams(p.chair))
        return e;
    if (!(p.samplingTimeS > 0.0 && p.samplingTimeS <= 0.1))
        return tr("The control period must be between 0 and 0.1 s (the paper's DSP runs at 1 ms).");
    if (!(p.durationS > 0.0 && p.durationS <= 3600.0))
        return tr("The simulated duration must be between 0 and 3600 s.");
    if (p.durationS / p.samplingTimeS > 2e7)
        return tr("The simulation would take more than 20 million steps: shorten it or use a longer period.");
    if (!(p.recordEveryS >= 0.0) || !std::isfinite(p.recordEveryS))
        return tr("The trace spacing must be at least 0 s.");
    const CommandSpeeds &s = p.speeds;
    if (!(s.cruiseSpeedMS >= 0.0 && s.reverseSpeedMS >= 0.0 && s.turnRateRadS >= 0.0) || !std::isfinite(s.cruiseSpeedMS)
        || !std::isfinite(s.reverseSpeedMS) || !std::isfinite(s.turnRateRadS))
        return tr("The cruise speed, reverse speed and turn rate must be at least 0.");
    for (const auto &g : {p.leftGains, p.rightGains})
        if (g && !(std::isfinite(g->kp) && std::isfinite(g->ki) && std::isfinite(g->kd)))
            return tr("The speed-loop gains must be finite numbers.");
    for (const double d : {p.leftComputationDelayS, p.rightComputationDelayS})
        if (auto e = control::computationDelayProblem(d, p.samplingTimeS))
            return e;
    for (const auto &a : {p.accelerationMS2, p.decelerationMS2})
        if (a && !(*a > 0.0 && *a <= MaxRampMS2))
            return tr("The acceleration and deceleration must be above 0 and at most %1 m/s².").arg(MaxRampMS2);
    if (!(p.tremorDampingPercent >= 0.0 && p.tremorDampingPercent <= 100.0))
        return tr("The tremor damping must be between 0 and 100 %.");
    return std::nullopt;
}

DriveSimResult simulateDrive(const DriveSimParams &p, const std::vector<TimedCommand> &commandsIn)
{
    DriveSimResult r;
    if (auto e = validateDriveSimParams(p)) {
        r.error = *e;
        return r;
    }
    std::vector<TimedCommand> commands = commandsIn;
    std::stable_sort(commands.begin(), commands.end(), [](const TimedCommand &a, const TimedCommand &b) { return a.tS < b.tS; });
    r.commands = commands;
    const ChairParams &c = p.chair;
    const double ts = p.samplingTimeS;
    r.leftGains = p.leftGains.value_or(defaultSpeedGains(c.left, ts));
    r.rightGains = p.rightGains.value_or(defaultSpeedGains(c.right, ts));
    SpeedLoop left{r.leftGains, ts, c.pwmLimitV};
    SpeedLoop right{r.rightGains, ts, c.pwmLimitV};
    MotorStepper leftMotor(c.left, ts, p.leftComputationDelayS), rightMotor(c.right, ts, p.rightComputationDelayS);

    const std::size_t steps = static_cast<std::size_t>(std::llround(p.durationS / ts));
    const std::size_t every = std::max<std::size_t>(1, static_cast<std::size_t>(std::llround(p.recordEveryS / ts)));
    const double accel = p.accelerationMS2.value_or(c.maxAccelerationMS2);
    const double decel = p.decelerationMS2.value_or(accel);
    const double tremorTau = p.tremorDampingPercent / 100.0 * TremorDampingFullScaleS;
    const double tremorAlpha = tremorTau > 0.0 ? 1.0 - std::exp(-ts / tremorTau) : 1.0; // exact for a held command
    std::size_t next = 0;
    BodySpeed target, damped, ref;
    Pose pose;
    std::optional<StopDistance> stop; // the stop being measured
    const auto endStop = [&](double t, bool reached) {
        stop->standstillTimeS = t;
        stop->stoppingTimeS = t - stop->commandTimeS;
        stop->poseAtStandstill = pose;
        stop->reached = reached;
        r.stops.push_back(*stop);
        stop.reset();
    };
    for (std::size_t k = 0; k <= steps; ++k) {
        const double t = static_cast<double>(k) * ts;
        const WheelSpeeds wheel{leftMotor.speed() / c.gearRatio, rightMotor.speed() / c.gearRatio};
        const BodySpeed measured = forwardKinematics(c.geometry, wheel);
        // Standstill: both wheels, and the reference they follow, below 1 mm/s at the rim (ref is the last period's).
        const bool still = rimSpeedMS(c.geometry, wheel) < StandstillSpeedMS
                           && rimSpeedMS(c.geometry, inverseKinematics(c.geometry, ref)) < StandstillSpeedMS;
        if (stop && still)
            endStop(t, true);
        while (next < commands.size() && commands[next].tS <= t + 1e-12) {
            if (stop)
                endStop(t, false); // a later command ends the stop before standstill
            target = setPointFor(commands[next].command, p.speeds, target);
            if (commands[next].command == DriveCommand::Stop) {
                stop = StopDistance{};
                stop->commandTimeS = t;
                stop->speedAtCommandMS = measured.vMS;
                stop->poseAtCommand = pose;
                if (still)
                    endStop(t, true); // already standing
            }
            ++next;
        }
        const BodySpeed limited{std::clamp(target.vMS, -c.maxSpeedMS, c.maxSpeedMS),
                                std::clamp(target.wRadS, -c.maxTurnRateRadS, c.maxTurnRateRadS)};
        if (tremorTau > 0.0) {
            damped.vMS += tremorAlpha * (limited.vMS - damped.vMS);
            damped.wRadS += tremorAlpha * (limited.wRadS - damped.wRadS);
        } else {
            damped = limited;
        }
        ref.vMS = rampSpeed(ref.vMS, damped.vMS, accel * ts, decel * ts);
        // Turning while moving not allowed: a turn given while V's reference is not (yet) 0 waits for it (the chair
        // first stops at the deceleration, then turns on the spot); docs/driving-profiles.md.
        const bool mayTurn = p.speeds.turnWhileMoving || std::abs(ref.vMS) < StandstillSpeedMS;
        ref.wRadS = rampTowards(ref.wRadS, mayTurn ? damped.wRadS : 0.0, c.maxAngularAccelerationRadS2 * ts);
        const WheelSpeeds wheelRef = inverseKinematics(c.geometry, ref);
        const auto [ul, satL] = left.update(wheelRef.leftRadS * c.gearRatio, leftMotor.speed());
        const auto [ur, satR] = right.update(wheelRef.rightRadS * c.gearRatio, rightMotor.speed());
        if (k % every == 0 || k == steps)
            r.trace.push_back({t, pose, ref, measured, wheelRef, wheel, ul, ur});
        if (k == steps)
            break;
        r.leftSaturatedS += satL ? ts : 0.0;
        r.rightSaturatedS += satR ? ts : 0.0;
        leftMotor.step(ul);
        rightMotor.step(ur);
        // The chair moves with the mean of the wheel speeds over the period (trapezoidal).
        const WheelSpeeds after{leftMotor.speed() / c.gearRatio, rightMotor.speed() / c.gearRatio};
        const BodySpeed b2 = forwardKinematics(c.geometry, after);
        const BodySpeed mean{0.5 * (measured.vMS + b2.vMS), 0.5 * (measured.wRadS + b2.wRadS)};
        pose = integratePose(pose, mean, ts);
        r.distanceM += std::abs(mean.vMS) * ts;
        if (stop)
            stop->stoppingDistanceM += std::abs(mean.vMS) * ts;
        if (!std::isfinite(pose.xM) || !std::isfinite(pose.yM)) {
            r.error = tr("The simulation diverged at t = %1 s: the speed-loop gains are unstable.").arg(QLocale().toString(t, 'g', 6));
            return r;
        }
    }
    if (stop)
        endStop(static_cast<double>(steps) * ts, false); // the run ended before standstill
    r.finalPose = pose;
    return r;
}

} // namespace rehab::wheelchair
