// SPDX-License-Identifier: GPL-3.0-or-later
// One chair study: stable Kp sets and regions, margins, motor steps, motion responses, the decoder, the drive and braking.
#include "core/wheelchair/chair_study.h"

#include <QCoreApplication>
#include <QLocale>

#include <algorithm>
#include <cmath>
#include <limits>

namespace rehab::wheelchair {

using control::ControllerKind;
using control::GainInterval;
using control::GainSet;

namespace {
QString tr(const char *text)
{
    return QCoreApplication::translate("rehab::wheelchair", text);
}

/// Both maps over the window's Ki range (rows Ki rows) at the loop's Kd.
std::optional<QString> fillMaps(RegionWindow &v, const control::TransferFunction &plant, const MotorLoopSetup &loop,
                                int rows)
{
    control::RegionMapSpec spec;
    spec.controller = loop.controller;
    spec.kiValues = control::linearGrid(v.kiLo, v.kiHi, rows);
    spec.kd = loop.effectiveGains().kd;
    spec.samplingTimeS = 0.0;
    v.continuous = control::stabilityRegionMap(plant, spec);
    spec.samplingTimeS = loop.samplingTimeS;
    v.digital = control::stabilityRegionMap(plant, spec);
    if (!v.continuous.error.isEmpty())
        return v.continuous.error;
    if (!v.digital.error.isEmpty())
        return v.digital.error;
    return std::nullopt;
}

StopDistance brakeFrom(const ChairSetup &setup, const BrakingCheckSpec &spec, DriveCommand direction, QString &error)
{
    ChairStudySpec s;
    s.setup = setup;
    s.setup.speeds.cruiseSpeedMS = spec.forwardTopSpeedMS;
    s.setup.speeds.reverseSpeedMS = spec.reverseTopSpeedMS;
    s.accelerationMS2 = spec.accelerationMS2;
    s.decelerationMS2 = spec.decelerationMS2;
    s.tremorDampingPercent = spec.tremorDampingPercent;
    const double top = direction == DriveCommand::Forward ? spec.forwardTopSpeedMS : spec.reverseTopSpeedMS;
    const double accel = spec.accelerationMS2.value_or(setup.chair.maxAccelerationMS2);
    const double tau = spec.tremorDampingPercent / 100.0 * TremorDampingFullScaleS;
    // Steady at the top speed: the ramp, the tremor filter's 10 time constants and 2 s for the loops; then the
    // stop: the ramp down, the filter again and 5 s for the loops' tail.
    const double stopAt = top / accel + 10.0 * tau + 2.0;
    const double duration = stopAt + top / spec.decelerationMS2 + 10.0 * tau + 5.0;
    DriveSimParams p = driveParamsFor(s, duration);
    p.recordEveryS = duration; // only the stops are wanted
    const DriveSimResult r = simulateDrive(p, {{0.0, direction}, {stopAt, DriveCommand::Stop}});
    if (!r.error.isEmpty()) {
        error = r.error;
        return {};
    }
    if (r.stops.empty()) {
        error = tr("The braking test gave no stop.");
        return {};
    }
    return r.stops.front();
}

QString metres(double m)
{
    return QLocale().toString(m, 'f', m < 10.0 ? 2 : 1);
}
} // namespace

double digitalKiLimit(const control::PreparedPlant &plant, ControllerKind kind, double kd, double ts, double ki)
{
    auto stable = [&](double k) { return !control::stableKpSet(plant, {kind, k, kd, ts}).kp.empty(); };
    double lo = 0, hi = 0;
    const double probe = ki > 0.0 ? ki : 1.0;
    if (stable(probe)) {
        lo = probe;
        hi = 2 * probe;
        while (stable(hi)) {
            lo = hi;
            hi *= 2;
            if (hi > 1e12)
                return std::numeric_limits<double>::infinity();
        }
    } else {
        hi = probe;
        lo = probe / 2;
        while (!stable(lo)) {
            hi = lo;
            lo /= 2;
            if (lo < probe * 1e-9)
                return std::numeric_limits<double>::quiet_NaN();
        }
    }
    for (int i = 0; i < 40; ++i) {
        const double mid = 0.5 * (lo + hi);
        (stable(mid) ? lo : hi) = mid;
    }
    return hi;
}

SpeedLoopRegion speedLoopRegion(const MotorModel &motor, const MotorLoopSetup &loop)
{
    SpeedLoopRegion f;
    const control::PidGains g = loop.effectiveGains();
    f.kp = g.kp;
    f.ki = g.ki;
    const control::TransferFunction plant = motor.transferFunction();
    const control::PreparedPlant digitalPlant = control::preparePlant(plant, loop.samplingTimeS);
    if (!digitalPlant.error.isEmpty()) {
        f.error = digitalPlant.error;
        return f;
    }
    f.digitalKiLimit = digitalKiLimit(digitalPlant, loop.controller, g.kd, loop.samplingTimeS, g.ki);
    const double kiTop = std::isfinite(f.digitalKiLimit) ? 1.12 * f.digitalKiLimit : 3.0 * std::max(g.ki, 1.0);
    RegionWindow &w = f.whole;
    w.kiLo = 0.0;
    w.kiHi = std::max(kiTop, 1.25 * g.ki);
    if (auto e = fillMaps(w, plant, loop, 161)) {
        f.error = *e;
        return f;
    }
    // Kp: the digital region's finite bounds, the continuous lower bound, zero and the current Kp, with a margin.
    double lo = std::min(0.0, g.kp), hi = std::max(0.0, g.kp);
    bool finiteTop = false;
    for (const control::RegionMap *m : {&w.digital, &w.continuous})
        for (const GainSet &set : m->rowSets)
            for (const GainInterval &i : set.intervals) {
                if (std::isfinite(i.lo))
                    lo = std::min(lo, i.lo);
                if (std::isfinite(i.hi) && m == &w.digital) {
                    hi = std::max(hi, i.hi);
                    finiteTop = true;
                }
            }
    if (!finiteTop)
        hi = std::max(3.0 * std::abs(g.kp), 1.0);
    const double span = hi - lo > 0 ? hi - lo : 1.0;
    w.kpLo = lo - 0.06 * span;
    w.kpHi = hi + 0.08 * span;

    RegionWindow &n = f.near;
    const double kpHalf = g.kp != 0.0 ? 1.6 * std::abs(g.kp) : 1.0;
    n.kpLo = g.kp - kpHalf;
    n.kpHi = g.kp + kpHalf;
    n.kiLo = 0.0;
    n.kiHi = g.ki > 0.0 ? 2.5 * g.ki : 1.0;
    if (auto e = fillMaps(n, plant, loop, 121))
        f.error = *e;
    return f;
}

double nearestBoundary(const GainSet &s, double kp)
{
    for (const GainInterval &i : s.intervals)
        if (i.contains(kp)) {
            const double below = std::isfinite(i.lo) ? kp - i.lo : std::numeric_limits<double>::infinity();
            const double above = std::isfinite(i.hi) ? i.hi - kp : std::numeric_limits<double>::infinity();
            if (!std::isfinite(below) && !std::isfinite(above))
                return std::numeric_limits<double>::quiet_NaN();
            return below <= above ? i.lo : i.hi;
        }
    return std::numeric_limits<double>::quiet_NaN();
}

QString BrakingCheckResult::confirmationText() const
{
    if (!overLimit())
        return {};
    const bool fwd = forwardOverLimit && (!reverseOverLimit || forward.stoppingDistanceM >= reverse.stoppingDistanceM);
    const StopDistance &s = fwd ? forward : reverse;
    return (fwd ? tr("The chair needs %1 m to stop from its top forward speed of %2 m/s, more than the %3 m allowed. "
                     "Push this profile anyway?")
                : tr("The chair needs %1 m to stop from its top reverse speed of %2 m/s, more than the %3 m allowed. "
                     "Push this profile anyway?"))
        .arg(metres(s.stoppingDistanceM), QLocale().toString(std::abs(s.speedAtCommandMS), 'f', 2), metres(limitM));
}

BrakingCheckSpec brakingSpecFor(const ChairStudySpec &spec, std::optional<double> limitM)
{
    const ChairSetup &s = spec.setup;
    BrakingCheckSpec b;
    b.forwardTopSpeedMS = std::min(s.speeds.cruiseSpeedMS, s.chair.maxSpeedMS);
    b.reverseTopSpeedMS = std::min(s.speeds.reverseSpeedMS, s.chair.maxSpeedMS);
    b.decelerationMS2 = spec.decelerationMS2.value_or(s.chair.maxAccelerationMS2);
    b.accelerationMS2 = spec.accelerationMS2;
    b.tremorDampingPercent = spec.tremorDampingPercent;
    b.limitM = limitM.value_or(std::numeric_limits<double>::max());
    return b;
}

BrakingCheckSpec brakingSpecOf(const ChairSetup &setup, const DrivingProfile &profile)
{
    ChairStudySpec s;
    s.setup = setup;
    applyProfile(s, profile);
    return *s.braking;
}

BrakingCheckResult profileBrakingCheck(const ChairSetup &setup, const DrivingProfile &profile)
{
    ChairSetup applied = setup;
    applyProfile(applied, profile);
    return brakingCheck(applied, brakingSpecOf(setup, profile));
}

void applyProfile(ChairStudySpec &spec, const DrivingProfile &profile)
{
    applyProfile(spec.setup, profile);
    spec.accelerationMS2 = profile.accelerationMS2;
    spec.decelerationMS2 = profile.decelerationMS2;
    spec.tremorDampingPercent = profile.tremorDampingPercent;
    spec.braking = brakingSpecFor(spec, profile.brakingLimitM);
}

BrakingCheckResult brakingCheck(const ChairSetup &setup, const BrakingCheckSpec &spec)
{
    BrakingCheckResult r;
    r.limitM = spec.limitM;
    if (!(spec.forwardTopSpeedMS > 0.0 && spec.reverseTopSpeedMS > 0.0 && std::isfinite(spec.forwardTopSpeedMS)
          && std::isfinite(spec.reverseTopSpeedMS) && spec.forwardTopSpeedMS <= 10.0 && spec.reverseTopSpeedMS <= 10.0)) {
        r.error = tr("The top speeds must be above 0 and at most 10 m/s.");
        return r;
    }
    if (!(spec.decelerationMS2 > 0.0 && spec.decelerationMS2 <= MaxRampMS2)) {
        r.error = tr("The acceleration and deceleration must be above 0 and at most %1 m/s².").arg(MaxRampMS2);
        return r;
    }
    if (!(spec.limitM > 0.0 && std::isfinite(spec.limitM))) {
        r.error = tr("The braking-distance limit must be above 0 m.");
        return r;
    }
    r.forward = brakeFrom(setup, spec, DriveCommand::Forward, r.error);
    if (r.ok())
        r.reverse = brakeFrom(setup, spec, DriveCommand::Backward, r.error);
    if (!r.ok())
        return r;
    if (!r.forward.reached || !r.reverse.reached) {
        r.error = tr("The chair did not come to a standstill in the braking test: check the speed-loop gains.");
        return r;
    }
    r.worstDistanceM = std::max(r.forward.stoppingDistanceM, r.reverse.stoppingDistanceM);
    r.forwardOverLimit = r.forward.stoppingDistanceM > spec.limitM;
    r.reverseOverLimit = r.reverse.stoppingDistanceM > spec.limitM;
    return r;
}

LoopStudy studyLoop(const ChairSetup &s, MotorSide side, double stepDurationS, const control::StepMetricsSpec &metrics,
                    bool regions)
{
    LoopStudy l;
    l.side = side;
    const MotorLoopSetup &loop = s.loop(side);
    const MotorModel &motor = s.motor(side);
    l.gains = loop.effectiveGains();
    const control::TransferFunction plant = motor.transferFunction();
    l.continuousKp = control::stableKpSet(plant, loop.family(false));
    l.digitalKp = control::stableKpSet(plant, loop.family(true));
    l.nearestDigitalBoundaryKp = nearestBoundary(l.digitalKp.kp, l.gains.kp);
    l.margins = speedLoopMargins(motor, loop,
                                 side == MotorSide::Left ? control::LoopSubject::LeftMotorSpeedLoop
                                                         : control::LoopSubject::RightMotorSpeedLoop);
    l.budget = dspSpeedLoopBudget({loop.controller});
    l.budgetFit = dspSpeedLoopFit(l.budget, loop.samplingTimeS);
    if (regions && loop.controller != ControllerKind::P)
        l.region = speedLoopRegion(motor, loop);
    l.stepSpec.stepRadS = cruiseShaftSpeedRadS(s);
    l.stepSpec.durationS = stepDurationS;
    l.stepSpec.pwmLimitV = s.chair.pwmLimitV;
    l.stepSpec.metrics = metrics;
    l.step = simulateMotorStep(motor, loop, l.stepSpec);
    return l;
}

DriveSimParams driveParamsFor(const ChairStudySpec &spec, double durationS)
{
    DriveSimParams p = driveSimParams(spec.setup, durationS);
    p.accelerationMS2 = spec.accelerationMS2;
    p.decelerationMS2 = spec.decelerationMS2;
    p.tremorDampingPercent = spec.tremorDampingPercent;
    return p;
}

ChairStudyResult runChairStudy(const ChairStudySpec &spec)
{
    ChairStudyResult r;
    std::vector<TimedCommand> commands = spec.commands;
    double duration = 0.0;
    for (const TimedCommand &c : commands)
        duration = std::max(duration, c.tS + 5.0);
    if (!spec.flowTimeS.empty())
        duration = spec.flowTimeS.back() + 2.0;
    r.driveDurationS = spec.driveDurationS.value_or(duration);
    const bool drive = !commands.empty() || !spec.flowTimeS.empty();
    // The decoder needs only its own parameters: its commands are shown even when the chair cannot be simulated.
    if (!spec.flowTimeS.empty()) {
        r.decoded = decodeSipPuff(spec.flowTimeS, spec.flow, spec.setup.sipPuff);
        commands = r.decoded->timedCommands();
    }
    // The drive's own checks first: they name the drive's fields (the control period, the duration, the ramps).
    if (auto e = drive ? validateDriveSimParams(driveParamsFor(spec, r.driveDurationS)) : std::nullopt) {
        r.error = *e;
        return r;
    }
    if (auto e = validateChairSetup(spec.setup)) {
        r.error = *e;
        return r;
    }
    if (spec.loops) {
        r.left = studyLoop(spec.setup, MotorSide::Left, spec.motorStepDurationS, spec.metrics, spec.regions);
        r.right = studyLoop(spec.setup, MotorSide::Right, spec.motorStepDurationS, spec.metrics, spec.regions);
    }
    for (const DriveCommand c : spec.motionCommands) {
        MotionStepSpec m;
        m.command = c;
        m.durationS = spec.motionDurationS;
        m.recordEveryS = spec.motionRecordEveryS;
        m.metrics = spec.metrics;
        r.motions.push_back(simulateMotionStep(spec.setup, m));
    }
    if (drive)
        r.drive = simulateDrive(driveParamsFor(spec, r.driveDurationS), commands);
    if (spec.braking)
        r.braking = brakingCheck(spec.setup, *spec.braking);
    return r;
}

} // namespace rehab::wheelchair
