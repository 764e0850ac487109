// SPDX-License-Identifier: GPL-3.0-or-later
// The chair's linear and angular motion responses to one command from rest (the paper's figures 12 and 13).
#pragma once

#include "core/control/step_metrics.h"
#include "core/wheelchair/chair_setup.h"

#include <QString>

#include <vector>

namespace rehab::wheelchair {

/// One command at t = 0 from rest, simulated by simulateDrive with the setup's loops: forward or backward
/// give the linear response V(t) (figure 12), left or right the angular response W(t) (figure 13).
struct MotionStepSpec {
    DriveCommand command = DriveCommand::Forward;
    double durationS = 4.0;
    double recordEveryS = 0.0; ///< 0: every control period
    control::StepMetricsSpec metrics;
};

struct MotionStepResult {
    std::vector<double> t;
    std::vector<double> vReferenceMS;   ///< after the acceleration ramp
    std::vector<double> vMS;            ///< from the simulated wheel speeds
    std::vector<double> wReferenceRadS;
    std::vector<double> wRadS;
    std::vector<double> leftWheelRadS;  ///< at the wheel
    std::vector<double> rightWheelRadS;
    std::vector<double> leftVoltageV;
    std::vector<double> rightVoltageV;
    double targetVMS = 0.0;             ///< what the command asks for, within the chair's limits
    double targetWRadS = 0.0;
    /// Metrics of V against targetVMS (linear commands) or of W against targetWRadS (turns); the other
    /// motion should stay at 0 and its largest deviation is given.
    control::StepMetrics metrics;
    bool angular = false;
    double crossMotionPeak = 0.0;       ///< max |W| during a linear command, max |V| during a turn
    double leftSaturatedS = 0.0;
    double rightSaturatedS = 0.0;
    QString error;
};

MotionStepResult simulateMotionStep(const ChairSetup &setup, const MotionStepSpec &spec);

} // namespace rehab::wheelchair
