// SPDX-License-Identifier: GPL-3.0-or-later
// One EENM-PID study: design, timer, sizing and the simulated digital loop, as the UI, CLI and report show it.
#pragma once

#include "core/control/loop_simulator.h"
#include "core/control/step_metrics.h"
#include "core/eenm/patient.h"
#include "core/eenm/pic_timer.h"
#include "core/eenm/pid_design.h"
#include "core/eenm/sizing.h"

#include <optional>
#include <vector>

namespace rehab::eenm {

/// How the loop is simulated. Start from idealSimulation() or firmwareSimulation() and change what differs.
struct SimulationOptions {
    double durationS = 10.0;
    double setpoint = 1.0;
    control::DerivativeOn derivative = control::DerivativeOn::Error;
    control::Arithmetic arithmetic = control::Arithmetic::Double;
    control::ConverterSpec adc;
    control::ConverterSpec dac;
    control::StepMetricsSpec metrics;
    bool gainsAsFirmwareReadsThem = false; ///< round the gains and Ts to the 11-character transfer format
    bool samplePeriodFromTimer = false;    ///< run the plant at the period Timer 0 really gives
    std::optional<control::PidGains> gainsOverride;
    std::optional<double> outputLimitV; ///< the largest stimulus the clinician allows (inside the D/A range)
    control::AntiWindup antiWindup = control::AntiWindup::ConditionalIntegration;
    /// The firmware knows no limit: the limit then acts on the stimulator after the D/A, and the integrator
    /// winds up. Otherwise the controller limits u itself, with the chosen anti-windup.
    bool limitOutsideController = false;
};

/// No quantization, double arithmetic, derivative on the error: the loop the z-plane design assumes.
SimulationOptions idealSimulation();
/// The PIC18F4520 program of appendix F: A/D 10 bits over -0.1 .. 1.1 V read as (code - 0x55) * 1.2/1024,
/// D/A 10 bits over -0.1 .. 0.1 V written as trunc(u * 1024/0.2) + 0x1FF with wrap-around, IEEE single
/// precision, derivative on the measurement, gains as parsed from their 11 characters, the timer's period.
SimulationOptions firmwareSimulation();

/// The converters of the firmware, for sizing and as defaults of the UI.
control::ConverterSpec firmwareAdc();
control::ConverterSpec firmwareDac();

struct StudySpec {
    Patient patient;
    DesignSpec design;
    double clockMHz = 40.0;
    double precisionFraction = 0.01; ///< output precision wanted, as a fraction of the setpoint (thesis: 1 %)
    SimulationOptions simulation = idealSimulation();
};

struct StudyResult {
    DesignResult design;
    PicTimerResult timer;
    ConverterSizing adcSizing;
    ConverterSizing dacSizing;
    WordLength wordLength;
    control::PidGains simulatedGains;     ///< what the simulated controller used
    std::optional<control::LoopResult> loop;
    control::StepMetrics metrics;
    control::Range yRange;
    control::Range uRange;
    control::Range uAppliedRange;
    std::vector<Diagnostic> warnings;      ///< everything the user should read, design and simulation
    QString error;                         ///< set when nothing could be computed

    bool ok() const { return error.isEmpty(); }
};

/// Validates, designs, sizes and simulates. Never throws; errors come back in StudyResult::error.
StudyResult runStudy(const StudySpec &spec);

/// Builds the loop configuration the study would simulate (for batch runs and for the device simulator).
control::LoopConfig loopConfigFor(const StudySpec &spec, const control::PidGains &gains, double timerPeriodS);

} // namespace rehab::eenm
