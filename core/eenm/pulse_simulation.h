// SPDX-License-Identifier: GPL-3.0-or-later
// The loop at Ts and the pulses at the stimulation frequency: PID -> (linearization) -> D/A -> pulses -> muscle.
#pragma once

#include "core/control/loop_simulator.h"
#include "core/control/step_metrics.h"
#include "core/eenm/patient.h"
#include "core/eenm/stimulation.h"

#include <QString>

#include <optional>
#include <vector>

namespace rehab::eenm {

struct PulseSimulationSpec {
    Patient patient;          ///< xi and wn: the muscle's dynamics; beta: the linear model the PID was designed on
    control::PidGains gains;
    double samplingTimeS = 1e-3;
    double durationS = 10.0;
    double setpointN = 1.0;
    control::DerivativeOn derivative = control::DerivativeOn::Measurement; ///< the firmware's
    StimulatorSpec stimulator;
    RecruitmentCurve recruitment;
    SafetyEnvelope envelope;
    /// The controller output passes through the inverse of the recruitment curve and of the modulation law, so that
    /// the loop from the PID's output to the force has the linear model's static gain beta again.
    bool linearize = true;
    std::optional<double> stopAtS; ///< the immediate stop at this time (never rate-limited)
    control::StepMetricsSpec metrics;
};

/// The loop at Ts. u is the PID's output (with linearization: in the linear model's volts), uDac the D/A voltage
/// the stimulator receives; y the force sensor's sample at t.
struct PulseLoopTrace {
    std::vector<double> t, r, y, u, uDac;
};

/// The pulses at the stimulation frequency, as delivered (after the slew limit).
struct PulseTrain {
    std::vector<double> t, pulseWidthUs, currentMa, frequencyHz, chargeUc, activation;
};

struct PulseSimulationResult {
    PulseLoopTrace loop;
    PulseTrain pulses;
    control::StepMetrics metrics;
    double firstForceS = 0.0;        ///< the first pulse above the recruitment threshold (NaN: none)
    double meanForceLastSecondN = 0.0;
    double forceRippleN = 0.0;       ///< peak to peak of y over the last second
    std::size_t saturatedSamples = 0; ///< D/A above the stimulator's full scale, or activation asked above 1
    std::size_t slewLimitedPulses = 0;
    /// The first pulse outside the envelope stops the stimulation: its time and the limits it exceeded.
    std::optional<double> refusedAtS;
    EnvelopeCheck refusedPulse;
    EnvelopeCheck worstPulse;        ///< the delivered pulse closest to a limit (smallest margin), every margin
    std::optional<double> stoppedAtS;
    QString error;
    bool ok() const { return error.isEmpty(); }
};

/// Null when the spec can run; otherwise one line naming the field.
std::optional<QString> validatePulseSimulation(const PulseSimulationSpec &spec);

/// The PID (the firmware's law, double arithmetic, output held in 0 .. the stimulator's input range with
/// conditional integration) every Ts; the stimulator makes a pulse at every 1/f from the latest command (the
/// modulated parameter from the D/A voltage, the slew limit per pulse, the envelope checked per pulse); every pulse
/// delivers charge Q, activation a(Q) of the recruitment curve, and an impulse of area maxForce a / f_nominal into
/// the muscle's H(s) = wn^2 / (s^2 + 2 xi wn s + wn^2) (exact between events): at the nominal rate the mean force is
/// maxForce a, the force ripples at the stimulation frequency, and in frequency modulation it grows with the rate.
PulseSimulationResult simulatePulses(const PulseSimulationSpec &spec);

/// The loop configuration of the same gains on the linear model (no stimulator), for comparison.
control::LoopConfig linearLoopConfigFor(const PulseSimulationSpec &spec);

} // namespace rehab::eenm
