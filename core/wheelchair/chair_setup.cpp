// SPDX-License-Identifier: GPL-3.0-or-later
// Everything the wheelchair tab edits: the chair, its two motors and speed loops, the command speeds, the decoder.
#include "core/wheelchair/chair_setup.h"

#include <QCoreApplication>

#include <cmath>

namespace rehab::wheelchair {

namespace {
QString tr(const char *text)
{
    return QCoreApplication::translate("rehab::wheelchair", text);
}
} // namespace

ChairSetup defaultChairSetup()
{
    ChairSetup s;
    s.name = tr("Default chair"); // in the language of the user who starts a new chair; a file keeps what they saved
    s.leftLoop.gains = defaultSpeedGains(s.chair.left, s.leftLoop.samplingTimeS);
    s.rightLoop.gains = defaultSpeedGains(s.chair.right, s.rightLoop.samplingTimeS);
    applyProfile(s, s.profiles.activeProfile()); // today's defaults: nothing moves
    return s;
}

void applyProfile(ChairSetup &s, const DrivingProfile &p)
{
    s.speeds = commandSpeedsOf(p);
    s.chair.maxAccelerationMS2 = p.accelerationMS2;
    s.chair.maxAngularAccelerationRadS2 = p.turnAccelerationRadS2;
    s.sipPuff = sipPuffParamsOf(p, s.sipPuff);
}

DrivingProfile activeProfileOf(const ChairSetup &s)
{
    DrivingProfile p = s.profiles.activeProfile();
    p.maxForwardSpeedMS = s.speeds.cruiseSpeedMS;
    p.maxReverseSpeedMS = s.speeds.reverseSpeedMS;
    p.maxTurnRateRadS = s.speeds.turnRateRadS;
    p.turnWhileMoving = s.speeds.turnWhileMoving;
    p.accelerationMS2 = s.chair.maxAccelerationMS2;
    p.turnAccelerationRadS2 = s.chair.maxAngularAccelerationRadS2;
    // Read back only what differs, so that a profile's hPa values stay bit-exact when the setup was not edited.
    if (sipPuffParamsOf(p, s.sipPuff) != s.sipPuff) // (its full scale and baseline are the setup's own)
        setFromSipPuffParams(p, s.sipPuff);
    return p;
}

bool selectProfile(ChairSetup &s, int index)
{
    if (index < 0 || index >= int(s.profiles.profiles.size()))
        return false;
    s.profiles.activeProfile() = activeProfileOf(s);
    s.profiles.active = index;
    applyProfile(s, s.profiles.activeProfile());
    return true;
}

std::optional<QString> validateChairSetup(const ChairSetup &s)
{
    if (auto e = validateChairParams(s.chair))
        return e;
    if (auto e = validateSipPuffParams(s.sipPuff))
        return e;
    ChairProfiles profiles = s.profiles; // as the setup drives them: the active one with the setup's edits
    if (profiles.active >= 0 && profiles.active < int(profiles.profiles.size()))
        profiles.activeProfile() = activeProfileOf(s);
    if (auto e = validateChairProfiles(profiles))
        return e;
    for (const MotorLoopSetup *l : {&s.leftLoop, &s.rightLoop}) {
        if (!(l->samplingTimeS > 0.0 && l->samplingTimeS <= 0.1))
            return tr("The speed loop's sampling period must be between 0 and 0.1 s.");
        const control::PidGains g = l->effectiveGains();
        if (!(std::isfinite(g.kp) && std::isfinite(g.ki) && std::isfinite(g.kd)))
            return tr("The speed-loop gains must be finite numbers.");
        if (auto e = control::computationDelayProblem(l->computationDelayS, l->samplingTimeS))
            return e;
    }
    return std::nullopt;
}

DriveSimParams driveSimParams(const ChairSetup &s, double durationS)
{
    DriveSimParams p;
    p.chair = s.chair;
    p.speeds = s.speeds;
    p.samplingTimeS = s.leftLoop.samplingTimeS;
    p.durationS = durationS;
    p.leftGains = s.leftLoop.effectiveGains();
    p.rightGains = s.rightLoop.effectiveGains();
    p.leftComputationDelayS = s.leftLoop.computationDelayS;
    p.rightComputationDelayS = s.rightLoop.computationDelayS;
    return p;
}

double cruiseShaftSpeedRadS(const ChairSetup &s)
{
    return s.speeds.cruiseSpeedMS / s.chair.geometry.wheelRadiusM * s.chair.gearRatio;
}

} // namespace rehab::wheelchair
