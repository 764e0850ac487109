// SPDX-License-Identifier: GPL-3.0-or-later
// The chair's linear and angular motion responses to one command from rest (the paper's figures 12 and 13).
#include "core/wheelchair/motion_response.h"

#include <QCoreApplication>

#include <algorithm>
#include <cmath>

namespace rehab::wheelchair {

namespace {
QString tr(const char *text)
{
    return QCoreApplication::translate("rehab::wheelchair", text);
}
} // namespace

MotionStepResult simulateMotionStep(const ChairSetup &setup, const MotionStepSpec &spec)
{
    MotionStepResult r;
    if (spec.command == DriveCommand::Stop) {
        r.error = tr("Choose a moving command (forward, backward, left or right) for the motion response.");
        return r;
    }
    if (auto e = validateChairSetup(setup)) {
        r.error = *e;
        return r;
    }
    DriveSimParams p = driveSimParams(setup, spec.durationS);
    p.recordEveryS = spec.recordEveryS > 0.0 ? spec.recordEveryS : p.samplingTimeS;
    const DriveSimResult sim = simulateDrive(p, {{0.0, spec.command}});
    if (!sim.error.isEmpty()) {
        r.error = sim.error;
        return r;
    }
    const BodySpeed target = setPointFor(spec.command, setup.speeds, {});
    r.targetVMS = std::clamp(target.vMS, -setup.chair.maxSpeedMS, setup.chair.maxSpeedMS);
    r.targetWRadS = std::clamp(target.wRadS, -setup.chair.maxTurnRateRadS, setup.chair.maxTurnRateRadS);
    r.angular = spec.command == DriveCommand::Left || spec.command == DriveCommand::Right;
    const std::size_t n = sim.trace.size();
    for (auto *v : {&r.t, &r.vReferenceMS, &r.vMS, &r.wReferenceRadS, &r.wRadS, &r.leftWheelRadS, &r.rightWheelRadS,
                    &r.leftVoltageV, &r.rightVoltageV})
        v->reserve(n);
    for (const DriveSample &s : sim.trace) {
        r.t.push_back(s.tS);
        r.vReferenceMS.push_back(s.reference.vMS);
        r.vMS.push_back(s.measured.vMS);
        r.wReferenceRadS.push_back(s.reference.wRadS);
        r.wRadS.push_back(s.measured.wRadS);
        r.leftWheelRadS.push_back(s.wheel.leftRadS);
        r.rightWheelRadS.push_back(s.wheel.rightRadS);
        r.leftVoltageV.push_back(s.leftVoltage);
        r.rightVoltageV.push_back(s.rightVoltage);
        r.crossMotionPeak = std::max(r.crossMotionPeak, std::abs(r.angular ? s.measured.vMS : s.measured.wRadS));
    }
    r.metrics = r.angular ? control::computeStepMetrics(r.t, r.wRadS, r.targetWRadS, spec.metrics)
                          : control::computeStepMetrics(r.t, r.vMS, r.targetVMS, spec.metrics);
    r.leftSaturatedS = sim.leftSaturatedS;
    r.rightSaturatedS = sim.rightSaturatedS;
    return r;
}

} // namespace rehab::wheelchair
