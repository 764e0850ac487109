// SPDX-License-Identifier: GPL-3.0-or-later
// One EENM-PID study: design, timer, sizing and the simulated digital loop, as the UI, CLI and report show it.
#pragma once

#include "core/control/loop_simulator.h"
#include "core/control/margin_rules.h"
#include "core/control/margins.h"
#include "core/control/step_metrics.h"
#include "core/eenm/isr_budget.h"
#include "core/eenm/patient.h"
#include "core/eenm/pic_timer.h"
#include "core/eenm/pid_design.h"
#include "core/eenm/sizing.h"
#include "core/eenm/stimulation.h"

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
    /// The controller's computation and conversion time: the output computed from sample k reaches the stimulator
    /// at t_k + delay (control::c2dZohDelayed). Unset: none. Kept by every preset.
    std::optional<double> computationDelayS;
    /// With computationDelayS unset, the delay is the PIC18F4520 interrupt routine's own (picIsrBudget at the study's
    /// clock): set by the firmware preset, not by the ideal one.
    bool interruptTimeAsDelay = false;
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

/// The computation delay a loop was simulated with, and where it came from.
struct ComputationDelay {
    enum class Source { None, Entered, InterruptRoutine };
    double seconds = 0.0;
    Source source = Source::None;
    double clockMHz = 0.0; ///< for InterruptRoutine
    QString sourceKey() const; ///< "none", "entered", "interrupt-routine"
    QString describe() const;  ///< translated: "entered", "interrupt routine at 40 MHz", "none"
};
/// The delay `o` asks for: the entered one, else the interrupt routine's at `clockMHz` for the firmware preset, else 0.
ComputationDelay computationDelayFor(const SimulationOptions &o, double clockMHz);

struct StudySpec {
    Patient patient;
    DesignSpec design;
    double clockMHz = 40.0;
    double precisionFraction = 0.01; ///< output precision wanted, as a fraction of the setpoint (thesis: 1 %)
    SimulationOptions simulation = idealSimulation();
    /// The stimulator, recruitment curve and safety envelope of the patient file (absent in files without them);
    /// not used by runStudy.
    std::optional<StimulationSettings> stimulation;
};

/// What the stimulator will do with a design, whatever preset the user looks at: the firmware (PIC18F4520)
/// preset's simulation of the same gains, and every check of the device — D/A range and wrap-around, the
/// clinical output limit, values the 11-character fields or the 32-bit float cannot hold, Timer 0.
struct DeviceCheck {
    std::vector<Diagnostic> findings;       ///< each with its severity, Danger first
    std::optional<control::LoopResult> loop; ///< the firmware run (absent when it could not run)
    control::StepMetrics metrics;
    control::Range uRange;                  ///< what the firmware's controller asks for [V]
    ComputationDelay delay;                 ///< the firmware run's computation delay (and the margins')
    IsrBudget isrBudget;                    ///< the interrupt routine at the study's clock
    IsrFit isrFit;                          ///< how it fits the timer's period
    bool canBeSent = false;                 ///< no finding of severity Danger or Warning
};

/// The firmware preset with what is not part of a preset kept from `o`: duration, setpoint, metric definitions,
/// the clinician's output limit and overridden gains.
SimulationOptions deviceSimulationFor(const SimulationOptions &o);
/// The ideal preset with the same kept fields: the loop the design assumes, drawn for comparison.
SimulationOptions idealSimulationFor(const SimulationOptions &o);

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
    ComputationDelay delay;               ///< the displayed loop's computation delay and its source
    /// Everything the user should read, Danger first: the design's, the device check's (whatever the preset
    /// shown) and the displayed simulation's that the device check does not already say.
    std::vector<Diagnostic> warnings;
    DeviceCheck device;                    ///< the firmware preset's run of the same gains and its checks
    /// L(z) = C(z) G(z): the firmware's PID law with the gains sent, on the ZOH plant at the design's Ts with the
    /// computation delay, the loop broken at the plant input.
    control::TransferFunction openLoop;
    /// How far from unstable: the margins of openLoop.
    control::StabilityMargins margins;
    std::optional<control::LoopResult> idealLoop; ///< the ideal preset's run of the same gains, for comparison
    QString error;                         ///< set when nothing could be computed

    bool ok() const { return error.isEmpty(); }
    /// True only when the firmware preset of this design passes every device check.
    bool canBeSent() const { return ok() && device.canBeSent; }
};

/// Validates, designs, sizes and simulates. Never throws; errors come back in StudyResult::error.
StudyResult runStudy(const StudySpec &spec);
/// The same study for a long run: the displayed loop's samples go to `stream` as they are simulated and no run keeps
/// its trace (loop->trace and the device run's stay empty; no idealLoop), so memory does not grow with the duration.
/// Each loop runs twice (the metrics need the final value first); metrics, ranges, events and warnings are those of
/// runStudy.
StudyResult runStudy(const StudySpec &spec, control::LoopSampleSink &stream);

/// Runs the firmware preset of `spec` with gains (the design's unless overridden) and every device check.
DeviceCheck checkOnDevice(const StudySpec &spec, const control::PidGains &gains, const PicTimerResult &timer,
                          const control::TransferFunction &plant);

/// Builds the loop configuration the study would simulate (for batch runs and for the device simulator).
control::LoopConfig loopConfigFor(const StudySpec &spec, const control::PidGains &gains, double timerPeriodS);

} // namespace rehab::eenm
